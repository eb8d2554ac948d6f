// Linear pictures: what the global renderers (radiosity, the path tracer, photon mapping) compute
// before an 8-bit picture is made of it — its tone mapping, stated once here (exposure, then the
// clamp to [0, 1], then the transfer: OpenGL's linear or sRGB), its files (.pfm and OpenEXR's
// .exr, linear floats, written atomically as output_file.h writes) and its differences (RMSE and
// the largest local error, for measuring a renderer against the path tracer).
//
// Units: a value is OpenGL's colour unit before the final clamp — π × radiance for the global
// renderers (docs/radiosity.md, "Units"): a Lambertian surface under a point light shows
// OpenGL's diffuse term, an emitter shows its emission.
#pragma once

#include <cassert>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "lightlab/image/image.h"

namespace lightlab {

/// An RGB float image, rows top-down as Image's.
class HdrImage {
 public:
  /// A width × height image with every pixel set to fill; width and height in
  /// [1, Image::kMaxSize], else std::invalid_argument naming the parameter and the range.
  HdrImage(int width, int height, glm::vec3 fill = glm::vec3(0.0f));
  int width() const { return width_; }
  int height() const { return height_; }
  const glm::vec3& at(int x, int y) const {
    assert(x >= 0 && x < width_ && y >= 0 && y < height_);
    return pixels_[index(x, y)];
  }
  glm::vec3& at(int x, int y) {
    assert(x >= 0 && x < width_ && y >= 0 && y < height_);
    return pixels_[index(x, y)];
  }
  std::span<const glm::vec3> pixels() const { return pixels_; }
  std::span<glm::vec3> pixels() { return pixels_; }
  bool operator==(const HdrImage&) const = default;

 private:
  std::size_t index(int x, int y) const {
    return std::size_t(y) * std::size_t(width_) + std::size_t(x);
  }
  int width_;
  int height_;
  std::vector<glm::vec3> pixels_;
};

/// How a value becomes a byte after the exposure and the clamp: as it is (OpenGL's framebuffer,
/// where 0.5 is byte 128) or by the sRGB transfer function (IEC 61966-2-1), for linear
/// reflectances such as the Cornell box's.
enum class ToneTransfer { Linear, Srgb };

/// The names of ToneTransfer in the scene format and the CLI: "linear", "srgb".
std::string_view toneTransferName(ToneTransfer transfer);
std::optional<ToneTransfer> toneTransferFromName(std::string_view name);

struct ToneMap {
  float exposure = 1.0f;  ///< a multiplier, > 0 and finite (the scene format's range)
  ToneTransfer transfer = ToneTransfer::Linear;
  bool identity() const { return exposure == 1.0f && transfer == ToneTransfer::Linear; }
  bool operator==(const ToneMap&) const = default;
};

/// One value's byte: round(255 · transfer(clamp(exposure · v, 0, 1))); NaN gives 0.
unsigned char toneMapValue(float v, const ToneMap& toneMap);

/// The 8-bit picture of a linear one, alpha 255.
Image toneMap(const HdrImage& image, const ToneMap& toneMap);

/// The tone map applied to an 8-bit picture that already holds clamped linear values (the local
/// renderers' framebuffers: OpenGL clamps before the tone map sees the value): each RGB byte b
/// becomes toneMapValue(b / 255); alpha is kept. The identity leaves the picture as it is.
void toneMapInPlace(Image& image, const ToneMap& toneMap);

/// The linear file formats, by extension (any case): .pfm (Portable Float Map, little-endian,
/// RGB) and .exr (OpenEXR, 32-bit float RGB scan lines, ZIP compression).
enum class HdrFormat { Pfm, Exr };
std::optional<HdrFormat> hdrFormatFor(const std::filesystem::path& path);
/// ".pfm, .exr", for messages.
std::string_view hdrExtensions();

/// The bytes of the file.
std::vector<unsigned char> encodeHdrImage(const HdrImage& image, HdrFormat format);
/// encodeHdrImage in the format of path's extension, written with writeFileAtomically.
/// std::invalid_argument for another extension; std::runtime_error naming the path on failure.
void writeHdrImage(const HdrImage& image, const std::filesystem::path& path);
/// Reads a .pfm (RGB or greyscale, either byte order) or an .exr (its R, G, B channels; a
/// missing one reads 0). std::runtime_error naming the path and what is wrong with the file.
HdrImage readHdrImage(const std::filesystem::path& path);

/// How far a picture is from a reference of the same size (std::invalid_argument otherwise),
/// over the three channels of every pixel.
struct HdrDifference {
  double rmse = 0.0;           ///< sqrt(mean((a − b)²))
  double referenceMean = 0.0;  ///< mean(b), to make rmse relative
  double relativeRmse() const { return referenceMean > 0.0 ? rmse / referenceMean : 0.0; }
  /// The largest |mean(a) − mean(b)| over any block × block pixels (aligned blocks; the last
  /// ones in a row or column may be smaller), per channel: a local error with the noise of a
  /// Monte Carlo reference averaged away.
  double largestBlockError = 0.0;
  int blockX = 0, blockY = 0;  ///< that block's top-left pixel
};
HdrDifference compareHdr(const HdrImage& image, const HdrImage& reference, int block = 8);

}  // namespace lightlab
