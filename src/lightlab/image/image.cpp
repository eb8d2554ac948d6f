#include "lightlab/image/image.h"

#include <sys/mman.h>

#include <cstring>
#include <new>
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

// A transparent huge page (x86-64, and the size the kernel's THP uses on most other targets).
constexpr std::size_t kHugePage = std::size_t(2) << 20;

std::size_t hugeSize(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

}  // namespace

void* Image::allocateTexels(std::size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes);
  const std::size_t size = hugeSize(bytes);
  void* p = ::operator new(size, std::align_val_t(kHugePage));
#ifdef MADV_HUGEPAGE
  // Advice: where THP is off (or madvise fails) the memory is the same, in small pages.
  ::madvise(p, size, MADV_HUGEPAGE);
#endif
  return p;
}

// The unsized forms: clang (the fuzz build) declares the sized ones only with
// -fsized-deallocation.
void Image::freeTexels(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePage) {
    ::operator delete(p);
  } else {
    ::operator delete(p, std::align_val_t(kHugePage));
  }
}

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
