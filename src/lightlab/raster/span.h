// The inner loop of triangle rasterization in SIMD lanes (Highway, dispatched per CPU): per-row
// coverage runs from the exact edge functions, early depth test against the depth plane,
// perspective-correct colours from per-triangle planes, colour sum, fog and the 8-bit colour write
// (blended, or by the logical operation, when the state says), for flat and Gouraud triangles
// without texturing, colour masks, alpha or stencil test. It computes exactly what the
// pipeline's one-pixel path computes (the same IEEE operations in the same order, lane by lane, no
// fused multiply-add), so either may draw any pixel.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "lightlab/fixed/fragment_ops.h"
#include "lightlab/fixed/raster_state.h"
#include "lightlab/raster/setup.h"

namespace lightlab::raster {
struct FogConstants;  // fog.h
}  // namespace lightlab::raster

namespace lightlab::raster::detail {

/// Colours across a smooth-shaded triangle as planes over pixels (x, y), from the reference pixel
/// (refX, refY) (fx = x − refX, fy = y − refY; row terms row_c = dy_c·fy + c_c):
///  - affine (the three w equal): colour_c = dx_c·fx + row_c;
///  - perspective (GL 2.1 eq. 3.6): colour_c = base_c + (dx_c·fx + row_c) · (1 / D),
///    D = ddx·fx + (ddy·fy + dc), base_c = the channel at vertex 0.
/// A channel equal at all three vertices comes out exactly. Channels: primary RGBA, then the
/// secondary RGB when it is added (colour sum).
struct SmoothColors {
  static constexpr int kMaxChannels = 7;
  bool perspective = false;
  int channels = 4;
  int refX = 0, refY = 0;
  float dx[kMaxChannels], dy[kMaxChannels], c[kMaxChannels], base[kMaxChannels];
  float ddx = 0.0f, ddy = 0.0f, dc = 1.0f;

  float denominatorRow(int fy) const { return ddy * float(fy) + dc; }
  float row(int channel, int fy) const { return dy[channel] * float(fy) + c[channel]; }
  /// Channel values at (fx, fy) into out[channels], as the SIMD kernel computes them.
  void at(int fx, int fy, float* out) const {
    if (perspective) {
      const float r = 1.0f / (ddx * float(fx) + denominatorRow(fy));
      for (int k = 0; k < channels; ++k) out[k] = base[k] + (dx[k] * float(fx) + row(k, fy)) * r;
    } else {
      for (int k = 0; k < channels; ++k) out[k] = dx[k] * float(fx) + row(k, fy);
    }
  }
};

struct SpanJob {
  int x0, y0, x1, y1;             ///< the pixels to visit (inclusive)
  const FixedTriangle* triangle;  ///< coverage (its covered runs: CoveredRunsKernel)
  DepthPlane depthPlane;
  /// Perspective-correct weights b_k = (plane_k · (x + ½, y + ½, 1)) · invW_k, renormalized
  /// (per-pixel lighting and fog only).
  glm::vec3 plane[3];
  float invW[3];
  bool flat;                ///< every covered pixel gets flatColor
  std::uint32_t flatColor;  ///< RGBA8, little-endian
  SmoothColors colors;      ///< when not flat
  /// Fog (fog.h), when not null: each pixel's colour — flatSum when flat (the provoking
  /// vertex's colours, summed), else `colors` with the secondary colour added — is clamped and
  /// fogged toward fogColor by the factor of its fog coordinate |fogZ[0] + (fogZ[1] − fogZ[0])·b1
  /// + (fogZ[2] − fogZ[0])·b2| (the perspective weights: `plane` and `invW` must be set), as
  /// Fragments::writeColor fogs a fragment.
  const FogConstants* fog = nullptr;
  float fogZ[3];
  float fogColor[3];
  float flatSum[4];
  bool depthTest, depthWrite;
  DepthFunc depthFunc;
  float* depth;          ///< row y starts at depth + y·stride
  std::uint32_t* color;  ///< RGBA8 as one little-endian word per pixel, rows as depth
  std::size_t stride;
  /// Blending or the logical operation of the colours written (rasterizeSpan only; neither the
  /// alpha nor the stencil test: fragments.h's writeColor); null: the colours replace the pixels'.
  const FragmentOps* ops = nullptr;
  /// Per-pixel lighting only: when not null, a pixel passes when it is covered and
  /// owner[(y − ownerY0)·ownerStride + x − ownerX0] is ownerId (the fragment a depth pre-pass
  /// found visible there), in place of the depth test and write.
  const std::uint32_t* owner = nullptr;
  int ownerX0 = 0, ownerY0 = 0;
  std::size_t ownerStride = 0;
  std::uint32_t ownerId = 0;
};

/// Draws the job; returns the number of covered pixels (before the depth test).
std::size_t rasterizeSpan(const SpanJob& job);

/// coveredRuns as the span kernels find them (their own, vectorized form): the same runs on
/// every SIMD target (tests hold them equal).
int kernelCoveredRuns(const FixedTriangle& t, int x0, int y0, int x1, int y1, CoveredRun* runs);

/// The depth test and write of the job, and its ownerId at owner's entry of each pixel that
/// passed (owner must be set; no colour is written). Returns the covered pixels.
std::size_t markOwnersSpan(const SpanJob& job);

/// Per-pixel lighting: the fragments that pass the depth test (whose depth is written) are
/// appended to `sink` with their interpolated eye-space position, unit normal (n/|n|, or n when
/// |n| = 0), vertex colour and (when `textured`) texture coordinates, as the one-pixel path
/// computes them; `sink.full()` is called whenever fewer than a vector's lanes are left, and the
/// caller shades and writes what the sink holds.
struct FragmentSink {
  static constexpr std::size_t kCapacity = 64;
  static constexpr std::size_t kPadding = 64;  ///< room a vector store may write past the end
  std::size_t count = 0;
  std::uint32_t pixel[kCapacity + kPadding];  ///< y·stride + x
  float in[10][kCapacity + kPadding];         ///< pEye xyz, nEye xyz, colour rgba
  float st[2][kCapacity + kPadding];
  /// The window depth (the one-pixel path only: under the alpha or stencil test, which it alone
  /// draws, the fragment stage tests the depth after the colour is known).
  float z[kCapacity + kPadding];
  void (*full)(void* context) = nullptr;
  void* context = nullptr;
};
struct PerPixelJob {
  SpanJob span;  ///< coverage, depth and weights; its colour fields are unused
  /// Per vertex: pEye (3), nEye (3), colour (4), st (2).
  float attributes[3][12];
  bool textured;
};
std::size_t rasterizePerPixelSpan(const PerPixelJob& job, FragmentSink& sink);

/// The plain write of n ≤ FragmentSink::kCapacity fragments (Fragments::writePlain of an
/// untextured, or already textured, colour): color[pixel[i]] = the RGBA8 word of primary's
/// planes (r, g, b, a) plus, under colorSum, secondary's (r, g, b), converted as toUnorm8 does,
/// in SIMD lanes with the same bytes.
void writePlainSpan(const float* const primary[4], const float* const secondary[3], bool colorSum,
                    const std::uint32_t* pixel, std::size_t n, std::uint32_t* color);

}  // namespace lightlab::raster::detail
