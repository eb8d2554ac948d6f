#include "lightlab/image/diff.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace lightlab {
namespace {

void requireSameSize(const char* function, const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) {
    throw std::invalid_argument(fmt::format("{}: sizes differ: {}x{} vs {}x{}", function, a.width(),
                                            a.height(), b.width(), b.height()));
  }
}

int absDiff(std::uint8_t p, std::uint8_t q) {
  return std::abs(int{p} - int{q});
}

// mask == nullptr compares every pixel.
ImageDiff compare(const Image& a, const Image& b, int tolerance, const std::vector<bool>* mask) {
  requireSameSize("compareImages", a, b);
  if (tolerance < 0 || tolerance > 255) {
    throw std::invalid_argument(
        fmt::format("compareImages: tolerance {} is outside the valid range [0, 255]", tolerance));
  }
  const std::size_t count = a.pixels().size();
  if (mask != nullptr && mask->size() != count) {
    throw std::invalid_argument(
        fmt::format("compareImages: mask has {} entries, the {}x{} images have {} pixels",
                    mask->size(), a.width(), a.height(), count));
  }

  ImageDiff d;
  d.width = a.width();
  d.height = a.height();
  d.tolerance = tolerance;
  d.maxError = -1;  // so the first compared pixel becomes the worst one
  // Fits easily: at most 16384² · 3 · 255² ≈ 5.2e13.
  std::int64_t sumSquaredRgb = 0;
  const auto pa = a.pixels();
  const auto pb = b.pixels();
  for (std::size_t i = 0; i < count; ++i) {
    if (mask != nullptr && !(*mask)[i]) continue;
    ++d.comparedPixels;
    int pixelMax = 0;
    for (int c = 0; c < 4; ++c) {
      const int e = absDiff(pa[i][c], pb[i][c]);
      pixelMax = std::max(pixelMax, e);
      if (c < 3) sumSquaredRgb += e * e;
    }
    if (pixelMax == 0) ++d.exactPixels;
    if (pixelMax > 0) ++d.differingPixels;
    if (pixelMax > tolerance) ++d.pixelsOverTolerance;
    if (pixelMax > d.maxError) {
      d.maxError = pixelMax;
      const int w = a.width();
      d.worstPixel = glm::ivec2(static_cast<int>(i % static_cast<std::size_t>(w)),
                                static_cast<int>(i / static_cast<std::size_t>(w)));
    }
  }

  if (d.comparedPixels == 0) {
    d.maxError = 0;
    d.psnr = std::numeric_limits<double>::infinity();
    d.fractionExact = 1.0;
    return d;
  }
  d.fractionExact = static_cast<double>(d.exactPixels) / static_cast<double>(d.comparedPixels);
  if (sumSquaredRgb == 0) {
    d.psnr = std::numeric_limits<double>::infinity();
  } else {
    const double mse =
        static_cast<double>(sumSquaredRgb) / (3.0 * static_cast<double>(d.comparedPixels));
    d.psnr = 10.0 * std::log10(255.0 * 255.0 / mse);
  }
  return d;
}

double percent(long part, long whole) {
  return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

}  // namespace

ImageDiff compareImages(const Image& a, const Image& b, int tolerance) {
  return compare(a, b, tolerance, nullptr);
}

ImageDiff compareImages(const Image& a, const Image& b, int tolerance,
                        const std::vector<bool>& mask) {
  return compare(a, b, tolerance, &mask);
}

Image diffImage(const Image& a, const Image& b, int amplify) {
  requireSameSize("diffImage", a, b);
  if (amplify < 0) {
    throw std::invalid_argument(fmt::format("diffImage: amplify {} is negative", amplify));
  }
  Image out(a.width(), a.height());
  const auto pa = a.pixels();
  const auto pb = b.pixels();
  const auto po = out.pixels();
  for (std::size_t i = 0; i < po.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      // In 64 bits: 255 · amplify may overflow an int for huge amplify.
      const long long v = static_cast<long long>(absDiff(pa[i][c], pb[i][c])) * amplify;
      po[i][c] = static_cast<std::uint8_t>(std::min(v, 255LL));
    }
    po[i].a = 255;
  }
  return out;
}

std::string describe(const ImageDiff& d) {
  const std::string psnr = std::isinf(d.psnr) ? std::string("PSNR inf (RGB identical)")
                                              : fmt::format("PSNR {:.2f} dB", d.psnr);
  return fmt::format(
      "{}x{}: max error {} at ({}, {}), {}, {:.2f}% ({} of {}) over tolerance {}, {:.2f}% exact "
      "({} of {})",
      d.width, d.height, d.maxError, d.worstPixel.x, d.worstPixel.y, psnr,
      percent(d.pixelsOverTolerance, d.comparedPixels), d.pixelsOverTolerance, d.comparedPixels,
      d.tolerance, 100.0 * d.fractionExact, d.exactPixels, d.comparedPixels);
}

}  // namespace lightlab
