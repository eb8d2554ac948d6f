// The framebuffer and the storage of the pipeline's large buffers.
#include <algorithm>
#include <cstdint>
#include <new>
#include <stdexcept>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <fmt/format.h>

#include "lightlab/raster/fragments.h"
#include "lightlab/raster/frame.h"

namespace lightlab::raster {

namespace detail {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::align_val_t kCacheLine{64}, kHugeAlignment{kHugePage};
std::size_t hugeRounded(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}
}  // namespace

void* allocateBuffer(std::size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes, kCacheLine);
  const std::size_t rounded = hugeRounded(bytes);
  void* p = ::operator new(rounded, kHugeAlignment);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  (void)madvise(p, rounded, MADV_HUGEPAGE);  // advice: without it the pages are ordinary ones
#endif
  return p;
}

void freeBuffer(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePage) {
    ::operator delete(p, kCacheLine);
  } else {
    ::operator delete(p, kHugeAlignment);
  }
}
}  // namespace detail

Framebuffer::Framebuffer(int w, int h) : width(w), height(h) {
  if (w < 1 || h < 1 || w > 16384 || h > 16384) {
    throw std::invalid_argument(
        fmt::format("framebuffer {}x{} is invalid: expected sizes in [1, 16384]", w, h));
  }
  color.assign(std::size_t(w) * std::size_t(h), glm::u8vec4(0));
  depth.assign(color.size(), 1.0f);
}

void Framebuffer::clearStencil(std::uint8_t value, std::optional<PixelRect> rect,
                               std::uint8_t writeMask) {
  if (stencil.empty()) return;
  const ClampedRect s = clampRect(*this, rect);
  for (int y = s.y0; y < s.y1; ++y) {
    const std::size_t row = std::size_t(y) * std::size_t(width);
    for (int x = s.x0; x < s.x1; ++x) {
      std::uint8_t& v = stencil[row + std::size_t(x)];
      v = std::uint8_t((v & ~writeMask) | (value & writeMask));
    }
  }
}

ClampedRect clampRect(const Framebuffer& fb, const std::optional<PixelRect>& rect) {
  if (!rect) return {0, 0, fb.width, fb.height};
  const PixelRect& r = *rect;
  const auto x1 = std::int64_t{r.x} + std::max(r.width, 0);
  const auto y1 = std::int64_t{r.y} + std::max(r.height, 0);
  return {std::clamp(r.x, 0, fb.width), std::clamp(r.y, 0, fb.height),
          int(std::clamp<std::int64_t>(x1, 0, fb.width)),
          int(std::clamp<std::int64_t>(y1, 0, fb.height))};
}

void Framebuffer::clearColor(const glm::vec4& rgba, std::optional<PixelRect> rect,
                             glm::bvec4 mask) {
  const glm::u8vec4 c(toUnorm8(rgba.r), toUnorm8(rgba.g), toUnorm8(rgba.b), toUnorm8(rgba.a));
  const ClampedRect s = clampRect(*this, rect);
  for (int y = s.y0; y < s.y1; ++y) {
    const std::size_t row = std::size_t(y) * std::size_t(width);
    if (glm::all(mask)) {
      std::fill_n(color.begin() + std::ptrdiff_t(row + std::size_t(s.x0)), std::max(s.x1 - s.x0, 0),
                  c);
      continue;
    }
    for (int x = s.x0; x < s.x1; ++x) {
      glm::u8vec4& p = color[row + std::size_t(x)];
      for (int k = 0; k < 4; ++k) {
        if (mask[k]) p[k] = c[k];
      }
    }
  }
}

void Framebuffer::clearDepth(float value, std::optional<PixelRect> rect, bool mask) {
  if (!mask) return;
  const float d = std::clamp(value, 0.0f, 1.0f);
  const ClampedRect s = clampRect(*this, rect);
  for (int y = s.y0; y < s.y1; ++y) {
    std::fill_n(
        depth.begin() + std::ptrdiff_t(std::size_t(y) * std::size_t(width) + std::size_t(s.x0)),
        std::max(s.x1 - s.x0, 0), d);
  }
}

Image Framebuffer::toImage() const {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at(x, height - 1 - y) = color[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
  }
  return image;
}

Frame::Frame(Framebuffer& framebuffer)
    : fb(framebuffer),
      tilesX((framebuffer.width + kTileSize - 1) / kTileSize),
      tilesY((framebuffer.height + kTileSize - 1) / kTileSize) {
  states.push_back(PipelineState{});
  bins.resize(std::size_t(tilesX) * std::size_t(tilesY));
  listed.assign(bins.size(), 0);
  tileVotes.assign(bins.size() * kOwners, 0);
}

void Frame::mergeBins(int tile) {
  std::vector<std::uint32_t>& bin = bins[std::size_t(tile)];
  for (int s = 1; s < binSets; ++s) {
    std::vector<std::uint32_t>& later =
        laterBins[std::size_t(s - 1) * bins.size() + std::size_t(tile)];
    bin.insert(bin.end(), later.begin(), later.end());
    later.clear();
  }
}

void Frame::mergeVotes(int tile) {
  std::uint32_t* const first = &tileVotes[std::size_t(tile) * kOwners];
  for (int s = 1; s < binSets; ++s) {
    std::uint32_t* const v = first + std::size_t(s) * bins.size() * kOwners;
    for (std::uint32_t k = 0; k < kOwners; ++k) first[k] += v[k], v[k] = 0;
  }
}

void Frame::mergeAllBins() {
  if (binSets == 1) return;
  for (int tile : busyTiles) mergeBins(tile), mergeVotes(tile);
  binSets = 1;
}

std::size_t Frame::growPool(std::size_t n) {
  const std::size_t base = poolUsed;
  poolUsed += n;
  if (vertexPool.size() < poolUsed) vertexPool.resize(poolUsed);
  if (projected.size() < poolUsed) projected.resize(poolUsed);
  if (outcodes.size() < poolUsed) outcodes.resize(poolUsed);
  if (rasterVertices.size() < poolUsed) rasterVertices.resize(poolUsed);
  return base;
}

}  // namespace lightlab::raster
