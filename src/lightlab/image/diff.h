// Image comparison for differential tests (our renderers against Mesa) and golden images.
// Two equally sized Images come in, optionally with a coverage mask; out come error metrics
// (ImageDiff: max error, PSNR, counts over a tolerance, fraction exact, worst pixel), a one-line
// description for test failure messages, and an amplified difference picture to look at.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "lightlab/image/image.h"

namespace lightlab {

struct ImageDiff {
  int width = 0;
  int height = 0;
  /// The tolerance the counts below were taken with (channel levels, 0–255).
  int tolerance = 0;
  /// Pixels compared: width·height, or the number of true entries of the mask.
  long comparedPixels = 0;
  /// max |a − b| over the compared pixels and all four channels, 0–255.
  int maxError = 0;
  /// 10·log10(255² / MSE) in dB, MSE over the R, G and B channels of the compared pixels
  /// (alpha is not part of it); +infinity when RGB is identical (or nothing was compared).
  double psnr = 0.0;
  /// Compared pixels where any channel (alpha included) differs.
  long differingPixels = 0;
  /// Compared pixels where any channel differs by more than tolerance.
  long pixelsOverTolerance = 0;
  /// Compared pixels with all four channels equal.
  long exactPixels = 0;
  /// exactPixels / comparedPixels; 1 when nothing was compared.
  double fractionExact = 1.0;
  /// (x, y), y = 0 the top row: the first compared pixel in row-major order whose largest
  /// channel error equals maxError; (-1, -1) when nothing was compared.
  glm::ivec2 worstPixel{-1, -1};

  /// No compared pixel differs by more than the tolerance.
  bool withinTolerance() const { return pixelsOverTolerance == 0; }
};

/// Compares every pixel of a and b. tolerance in [0, 255]. Throws std::invalid_argument if the
/// sizes differ or tolerance is out of range.
ImageDiff compareImages(const Image& a, const Image& b, int tolerance = 1);

/// Compares only the pixels where mask is true (e.g. the pixels a triangle covers; coverage
/// itself is compared separately). mask holds width·height entries, row-major, top row first.
/// Throws std::invalid_argument if the sizes differ, mask has the wrong size or tolerance is
/// outside [0, 255].
ImageDiff compareImages(const Image& a, const Image& b, int tolerance,
                        const std::vector<bool>& mask);

/// A picture of the difference: per channel min(|a − b| · amplify, 255) for R, G and B, alpha
/// 255 (the alpha difference is not shown). amplify ≥ 0. Throws std::invalid_argument if the
/// sizes differ or amplify is negative.
Image diffImage(const Image& a, const Image& b, int amplify = 16);

/// One line for test failure messages, e.g. "64x64: max error 3 at (1, 2), PSNR 48.13 dB,
/// 0.10% (4 of 4096) over tolerance 1, 99.61% exact (4080 of 4096)".
std::string describe(const ImageDiff& diff);

}  // namespace lightlab
