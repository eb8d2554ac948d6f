// The SIMD vertex transform of raster::render's vertex stage: object-space positions and
// normals to eye space and clip space, several vertices at a time, with the operations of the
// one-vertex code (glm's mat4 · vec4 and mat3 · vec3, then transformNormal) in their order, so
// that the results are the same bits.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>

namespace lightlab::raster::detail {

/// The matrices, column-major as glm stores them, and the normal transform's options.
struct TransformParams {
  float modelview[16];   ///< eye ← object
  float projection[16];  ///< clip ← eye
  float normal[9];       ///< NormalTransform::matrix
  float rescale;         ///< NormalTransform::rescale
  bool normalize;        ///< NormalTransform::normalize
};

/// Per vertex: eye-space position and normal, clip-space position. A null plane is not written;
/// with nx null the normals are not read (and may be null), nor is ny or nz written.
struct TransformPlanes {
  float *ex, *ey, *ez, *nx, *ny, *nz, *cx, *cy, *cz, *cw;
};

/// Vertices [0, n): `positions` and `normals` hold x, y, z per vertex (glm::vec3 arrays); each
/// plane gets n values.
void transformVertices(const TransformParams& params, const float* positions, const float* normals,
                       std::size_t n, const TransformPlanes& out);

}  // namespace lightlab::raster::detail
