// Image: an RGBA8 colour framebuffer, the common currency of every renderer and test here.
// Rows are stored top-down (row 0 is the top of the picture, as PNG and screens have it), texels
// as glm::u8vec4 in one row-major std::vector. OpenGL/OSMesa bottom-up buffers come in through
// Image::fromBottomUp. Only colour lives here: depth belongs to the renderers.
#pragma once

#include <cassert>
#include <cstddef>
#include <new>
#include <span>
#include <utility>
#include <vector>

#include <glm/ext/vector_uint4_sized.hpp>

#include "lightlab/image/unset_allocator.h"

namespace lightlab {

class Image {
 public:
  /// The largest width and height accepted (16384², 1 GiB of texels).
  static constexpr int kMaxSize = 16384;

  /// A width × height image with every texel set to fill. width and height must each be in
  /// [1, kMaxSize]; otherwise throws std::invalid_argument naming the parameter, its value and
  /// the valid range.
  Image(int width, int height, glm::u8vec4 fill = {0, 0, 0, 0});
  /// A width × height image whose texels are left unset, for a renderer that writes every one
  /// before any is read: no pass over the memory first, so that the pages are first touched by
  /// the renderer's own (parallel) writes. Sizes are validated as by the constructor.
  static Image unset(int width, int height);

  /// Adopts a tightly packed RGBA8 buffer whose first row is the bottom of the picture (what
  /// glReadPixels and OSMesa produce), flipping it to top-down. rgba must hold
  /// width·height·4 bytes; sizes are validated as by the constructor; throws
  /// std::invalid_argument if rgba is null.
  static Image fromBottomUp(const unsigned char* rgba, int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  /// The texel in column x (0 = left) of row y (0 = top). x in [0, width), y in [0, height);
  /// checked by assert in debug builds only.
  const glm::u8vec4& at(int x, int y) const {
    assert(x >= 0 && x < width_ && y >= 0 && y < height_);
    return pixels_[index(x, y)];
  }
  glm::u8vec4& at(int x, int y) {
    assert(x >= 0 && x < width_ && y >= 0 && y < height_);
    return pixels_[index(x, y)];
  }

  /// width·height texels, row-major, top row first; as bytes, tightly packed R,G,B,A.
  const glm::u8vec4* data() const { return pixels_.data(); }
  glm::u8vec4* data() { return pixels_.data(); }
  std::span<const glm::u8vec4> pixels() const { return pixels_; }
  std::span<glm::u8vec4> pixels() { return pixels_; }

  /// Same size and every texel equal (all four channels).
  bool operator==(const Image&) const = default;

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }

  struct Unset {};
  Image(int width, int height, Unset);

  // Texel memory (image.cpp): a picture of 2 MiB or more on memory aligned to 2 MiB that the
  // kernel is asked to back with transparent huge pages (madvise MADV_HUGEPAGE), so that a new
  // 1920×1080 picture's first touch costs 4 page faults, not 2,025 (measured: 7 % of a ray-traced
  // frame's CPU time); smaller ones as operator new.
  static void* allocateTexels(std::size_t bytes);
  static void freeTexels(void* p, std::size_t bytes) noexcept;

  // UnsetAllocator with allocateTexels' memory: a texel made without a value is left unset
  // (glm::u8vec4's default constructor is trivial), which unset() relies on.
  template <class T>
  struct TexelAllocator : UnsetAllocator<T> {
    template <class U>
    struct rebind {
      using other = TexelAllocator<U>;
    };
    TexelAllocator() = default;
    template <class U>
    TexelAllocator(const TexelAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
      if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
      return static_cast<T*>(allocateTexels(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { freeTexels(p, n * sizeof(T)); }
  };

  int width_;
  int height_;
  std::vector<glm::u8vec4, TexelAllocator<glm::u8vec4>> pixels_;
};

// The byte layout data() promises: four unsigned bytes per texel, no padding.
static_assert(sizeof(glm::u8vec4) == 4);

}  // namespace lightlab
