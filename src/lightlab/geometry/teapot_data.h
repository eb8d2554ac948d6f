// Internal: Newell's teapot as 32 bicubic Bézier patches over 306 control points (z up, data
// units: the body's widest radius is 2). Read by teapot(); see teapot_data.cpp for the source.
// Private to geometry/ (not installed).
#pragma once

namespace lightlab::geometry_detail {

inline constexpr int kTeapotVertexCount = 306;
inline constexpr int kTeapotPatchCount = 32;

/// Control points (x, y, z), z up.
extern const float kTeapotVertices[kTeapotVertexCount][3];
/// Per patch, 16 zero-based indices into kTeapotVertices, row-major 4 × 4 (row = v, column = u):
/// rim 0–3, body 4–11, handle 12–15, spout 16–19, lid 20–27, bottom 28–31.
extern const int kTeapotPatches[kTeapotPatchCount][16];

}  // namespace lightlab::geometry_detail
