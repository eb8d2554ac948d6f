// Image: size validation and its messages, texel addressing, the bottom-up flip.
#include "lightlab/image/image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <string>

namespace lightlab {
namespace {

using ::testing::HasSubstr;

std::string constructionError(int width, int height) {
  try {
    Image image(width, height);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Image, ConstructsFilled) {
  const glm::u8vec4 fill(10, 20, 30, 40);
  const Image image(3, 2, fill);
  EXPECT_EQ(image.width(), 3);
  EXPECT_EQ(image.height(), 2);
  ASSERT_EQ(image.pixels().size(), 6u);
  for (const glm::u8vec4& p : image.pixels()) EXPECT_EQ(p, fill);
  EXPECT_EQ(Image(1, 1).at(0, 0), glm::u8vec4(0, 0, 0, 0));
}

TEST(Image, AcceptsTheExtremeSizes) {
  EXPECT_NO_THROW(Image(1, 1));
  EXPECT_NO_THROW(Image(Image::kMaxSize, 1));
  EXPECT_NO_THROW(Image(1, Image::kMaxSize));
}

TEST(Image, RejectsSizesNamingParameterValueAndRange) {
  EXPECT_THAT(constructionError(0, 5), HasSubstr("width 0 is outside the valid range [1, 16384]"));
  EXPECT_THAT(constructionError(-3, 5), HasSubstr("width -3"));
  EXPECT_THAT(constructionError(16385, 5), HasSubstr("width 16385"));
  EXPECT_THAT(constructionError(5, 0), HasSubstr("height 0 is outside the valid range [1, 16384]"));
  EXPECT_THAT(constructionError(5, 16385), HasSubstr("height 16385"));
}

TEST(Image, UnsetHasTheSizeAndValidatesItAsTheConstructor) {
  Image image = Image::unset(3, 2);
  EXPECT_EQ(image.width(), 3);
  EXPECT_EQ(image.height(), 2);
  EXPECT_EQ(image.pixels().size(), 6u);
  for (glm::u8vec4& t : image.pixels()) t = glm::u8vec4(9, 8, 7, 6);  // written, then equal
  EXPECT_EQ(image, Image(3, 2, glm::u8vec4(9, 8, 7, 6)));
  try {
    (void)Image::unset(0, 5);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("width 0 is outside the valid range [1, 16384]"));
  }
  EXPECT_THROW((void)Image::unset(5, 16385), std::invalid_argument);
}

TEST(Image, AddressesRowMajorTopDown) {
  Image image(3, 2);
  image.at(2, 1) = glm::u8vec4(1, 2, 3, 4);
  // Row 1, column 2 is texel 1·3 + 2 = 5, i.e. bytes 20..23.
  EXPECT_EQ(image.data()[5], glm::u8vec4(1, 2, 3, 4));
  const auto* bytes = reinterpret_cast<const unsigned char*>(image.data());
  EXPECT_EQ(bytes[20], 1);
  EXPECT_EQ(bytes[23], 4);
  const Image& constImage = image;
  EXPECT_EQ(constImage.at(2, 1), glm::u8vec4(1, 2, 3, 4));
}

TEST(Image, EqualityComparesSizeAndEveryChannel) {
  Image a(2, 2, glm::u8vec4(5));
  Image b = a;
  EXPECT_TRUE(a == b);
  b.at(1, 1).a = 6;
  EXPECT_FALSE(a == b);
  // Same texel count, different shape.
  EXPECT_FALSE(Image(4, 1) == Image(1, 4));
  EXPECT_FALSE(Image(2, 2) == Image(2, 3));
}

TEST(Image, FromBottomUpFlipsRows) {
  // A 2×3 buffer as glReadPixels returns it: the first row is the bottom of the picture.
  // Texel (x, row) holds (x, row, 0, 255).
  std::array<unsigned char, 2 * 3 * 4> rgba{};
  for (int row = 0; row < 3; ++row) {
    for (int x = 0; x < 2; ++x) {
      unsigned char* p = &rgba[static_cast<std::size_t>((row * 2 + x) * 4)];
      p[0] = static_cast<unsigned char>(x);
      p[1] = static_cast<unsigned char>(row);
      p[2] = 0;
      p[3] = 255;
    }
  }
  const Image image = Image::fromBottomUp(rgba.data(), 2, 3);
  ASSERT_EQ(image.width(), 2);
  ASSERT_EQ(image.height(), 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 2; ++x) {
      EXPECT_EQ(image.at(x, y), glm::u8vec4(x, 2 - y, 0, 255)) << "x " << x << " y " << y;
    }
  }
}

TEST(Image, FromBottomUpValidates) {
  const unsigned char one[4] = {1, 2, 3, 4};
  EXPECT_THROW(Image::fromBottomUp(nullptr, 1, 1), std::invalid_argument);
  EXPECT_THROW(Image::fromBottomUp(one, 0, 1), std::invalid_argument);
  EXPECT_EQ(Image::fromBottomUp(one, 1, 1).at(0, 0), glm::u8vec4(1, 2, 3, 4));
}

#ifndef NDEBUG
TEST(ImageDeathTest, AtAssertsBoundsInDebug) {
  Image image(4, 4);
  EXPECT_DEATH(image.at(4, 0), "");
  EXPECT_DEATH(image.at(0, -1), "");
}
#endif

}  // namespace
}  // namespace lightlab
