#include "lightlab/image/image.h"

#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace lightlab {
namespace {

void requireSize(const char* parameter, int value) {
  if (value < 1 || value > Image::kMaxSize) {
    throw std::invalid_argument(fmt::format("Image: {} {} is outside the valid range [1, {}]",
                                            parameter, value, Image::kMaxSize));
  }
}

int validated(const char* parameter, int value) {
  requireSize(parameter, value);
  return value;
}

}  // namespace

Image::Image(int width, int height, glm::u8vec4 fill)
    : width_(validated("width", width)),
      height_(validated("height", height)),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {}

Image::Image(int width, int height, Unset)
    : width_(validated("width", width)),
      height_(validated("height", height)),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {}

Image Image::unset(int width, int height) {
  return Image(width, height, Unset{});
}

Image Image::fromBottomUp(const unsigned char* rgba, int width, int height) {
  Image image(width, height);
  if (rgba == nullptr) {
    throw std::invalid_argument("Image::fromBottomUp: rgba is null");
  }
  const std::size_t rowBytes = static_cast<std::size_t>(width) * sizeof(glm::u8vec4);
  for (int y = 0; y < height; ++y) {
    // Source row 0 is the bottom of the picture: it becomes our last row.
    const unsigned char* src = rgba + static_cast<std::size_t>(height - 1 - y) * rowBytes;
    std::memcpy(&image.at(0, y), src, rowBytes);
  }
  return image;
}

}  // namespace lightlab
