#include "lightlab/image/text.h"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

TEST(Text, DrawsInkInsideItsBoxOnly) {
  Image img(80, 24, {0, 0, 0, 255});
  const int w = textWidth("Gouraud", 16.0f);
  EXPECT_GT(w, 30);
  EXPECT_LT(w, 80);
  drawText(img, 2, 2, "Gouraud", 16.0f, {255, 255, 255, 255});
  int ink = 0, outside = 0;
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 80; ++x) {
      if (img.at(x, y).r == 0) continue;
      ++ink;
      if (x > 2 + w + 1 || y > 2 + 17) ++outside;
    }
  }
  EXPECT_GT(ink, 60);
  EXPECT_EQ(outside, 0);
  Image edge(8, 8, {0, 0, 0, 255});
  drawText(edge, -20, -5, "clipped at the border", 16.0f, {255, 0, 0, 255});  // must not crash
  EXPECT_EQ(textWidth("", 16.0f), 0);
}

}  // namespace
}  // namespace lightlab
