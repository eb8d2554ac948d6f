#include "lightlab/image/text.h"

#include <stb/stb_truetype.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace lightlab {
namespace {

struct Font {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
};

const Font& font() {
  static Font f;
  static std::once_flag once;
  std::call_once(once, [] {
    std::ifstream in(kLabelFontPath, std::ios::binary);
    if (!in) {
      throw std::runtime_error(fmt::format(
          "cannot read the label font {} (Debian package fonts-dejavu-core)", kLabelFontPath));
    }
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::size_t>(in.tellg());
    in.seekg(0);
    f.data.resize(size);
    in.read(reinterpret_cast<char*>(f.data.data()), static_cast<std::streamsize>(size));
    if (!in ||
        !stbtt_InitFont(&f.info, f.data.data(), stbtt_GetFontOffsetForIndex(f.data.data(), 0))) {
      throw std::runtime_error(fmt::format("cannot parse the label font {}", kLabelFontPath));
    }
  });
  return f;
}

int codepoint(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 32 && u < 127 ? u : '?';
}

}  // namespace

int textWidth(std::string_view text, float pixelHeight) {
  const Font& f = font();
  const float scale = stbtt_ScaleForPixelHeight(&f.info, pixelHeight);
  float x = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&f.info, codepoint(text[i]), &advance, &bearing);
    x += float(advance) * scale;
    if (i + 1 < text.size()) {
      x += scale * float(stbtt_GetCodepointKernAdvance(&f.info, codepoint(text[i]),
                                                       codepoint(text[i + 1])));
    }
  }
  return int(std::ceil(x));
}

void drawText(Image& image, int x, int y, std::string_view text, float pixelHeight,
              glm::u8vec4 color) {
  const Font& f = font();
  const float scale = stbtt_ScaleForPixelHeight(&f.info, pixelHeight);
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&f.info, &ascent, &descent, &gap);
  const int baseline = y + int(std::lround(float(ascent) * scale));
  float penX = float(x);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int cp = codepoint(text[i]);
    int w = 0, h = 0, xoff = 0, yoff = 0;
    const float shift = penX - std::floor(penX);
    unsigned char* bitmap = stbtt_GetCodepointBitmapSubpixel(&f.info, scale, scale, shift, 0.0f, cp,
                                                             &w, &h, &xoff, &yoff);
    const int gx = int(std::floor(penX)) + xoff, gy = baseline + yoff;
    for (int by = 0; by < h; ++by) {
      for (int bx = 0; bx < w; ++bx) {
        const int px = gx + bx, py = gy + by;
        if (px < 0 || py < 0 || px >= image.width() || py >= image.height()) continue;
        const int a = bitmap[by * w + bx] * color.a / 255;
        glm::u8vec4& d = image.at(px, py);
        for (int c = 0; c < 3; ++c)
          d[c] = static_cast<std::uint8_t>((color[c] * a + d[c] * (255 - a) + 127) / 255);
        d.a = static_cast<std::uint8_t>(std::max<int>(d.a, a));
      }
    }
    stbtt_FreeBitmap(bitmap, nullptr);
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&f.info, cp, &advance, &bearing);
    penX += float(advance) * scale;
    if (i + 1 < text.size()) {
      penX += scale * float(stbtt_GetCodepointKernAdvance(&f.info, cp, codepoint(text[i + 1])));
    }
  }
}

}  // namespace lightlab
