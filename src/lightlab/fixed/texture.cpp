#include "lightlab/fixed/texture.h"

#include <cstddef>
#include <stdexcept>

#include <fmt/format.h>

namespace lightlab {

Texture checkerTexture(int size, int squares, glm::u8vec4 a, glm::u8vec4 b) {
  if (size < 1 || size > 16384 || squares < 1 || squares > size) {
    throw std::invalid_argument(fmt::format(
        "checker texture size {} with {} squares is invalid: expected 1 <= squares <= size <= "
        "16384",
        size, squares));
  }
  Texture t;
  t.width = t.height = size;
  t.texels.resize(std::size_t(size) * std::size_t(size));
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const bool odd = ((i * squares / size) + (j * squares / size)) % 2 != 0;
      t.texels[std::size_t(j) * std::size_t(size) + std::size_t(i)] = odd ? b : a;
    }
  }
  return t;
}

Texture textureFromImage(const Image& image) {
  Texture t;
  t.width = image.width();
  t.height = image.height();
  t.texels.resize(std::size_t(t.width) * std::size_t(t.height));
  for (int y = 0; y < t.height; ++y) {
    for (int x = 0; x < t.width; ++x) {
      t.texels[std::size_t(t.height - 1 - y) * std::size_t(t.width) + std::size_t(x)] =
          image.at(x, y);
    }
  }
  return t;
}

}  // namespace lightlab
