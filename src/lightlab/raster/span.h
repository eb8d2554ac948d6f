// The inner loop of triangle rasterization in SIMD lanes (Highway, dispatched per CPU): coverage
// from exact edge values, early depth test, perspective-correct interpolation of per-vertex
// colours, colour sum and the 8-bit colour write, for flat and Gouraud triangles without
// texturing or colour masks. It computes exactly what the pipeline's one-pixel path computes
// (the same IEEE operations in the same order, lane by lane), so either may draw any pixel.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "lightlab/scene/scene.h"

namespace lightlab::raster::detail {

struct SpanJob {
  int x0, y0, x1, y1;  ///< the pixels to visit (inclusive), inside the triangle's bounds
  /// Edge k at the centre of pixel (x0, y0), and its change per pixel right and per pixel up:
  /// exact integers (below 2^53) held in doubles. A pixel is covered when every e_k + bias_k ≥ 0.
  double edge[3], stepX[3], stepY[3], bias[3];
  /// Depth: (float(e0)·z0 + float(e1)·z1 + float(e2)·z2) · invArea2.
  float z[3];
  float invArea2;
  /// Perspective-correct weights b_k = (plane_k · (x + ½, y + ½, 1)) · invW_k, renormalized.
  glm::vec3 plane[3];
  float invW[3];
  bool flat;  ///< colours are primary[0], secondary[0] everywhere (no interpolation)
  float primary[3][4];
  float secondary[3][3];
  bool colorSum;
  bool depthTest, depthWrite;
  DepthFunc depthFunc;
  float* depth;          ///< row y starts at depth + y·stride
  std::uint32_t* color;  ///< RGBA8 as one little-endian word per pixel, rows as depth
  std::size_t stride;
};

/// Draws the job; returns the number of covered pixels (before the depth test).
std::size_t rasterizeSpan(const SpanJob& job);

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
  void (*full)(void* context) = nullptr;
  void* context = nullptr;
};
struct PerPixelJob {
  SpanJob span;  ///< coverage and depth; its colour fields are unused
  /// Per vertex: pEye (3), nEye (3), colour (4), st (2).
  float attributes[3][12];
  bool textured;
};
std::size_t rasterizePerPixelSpan(const PerPixelJob& job, FragmentSink& sink);

}  // namespace lightlab::raster::detail
