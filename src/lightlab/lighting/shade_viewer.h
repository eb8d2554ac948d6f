// shadeBatchFromViewers(): shadeBatch with the viewer given per vertex, for renderers whose
// points are not seen from the eye: the ray tracer's reflected and refracted rays reach a
// surface from a mirror or through glass, and its highlight is the one that point of view sees.
// In: the batch and one unit viewer direction per vertex (eye space). Out: shadeBatch's planes.
#pragma once

#include "lightlab/lighting/shade.h"

namespace lightlab {

/// Per vertex i, the unit eye-space direction from the vertex toward its viewer:
/// (x[i], y[i], z[i]). Null planes: OpenGL's viewer (−p̂ under the local viewer, (0, 0, 1)
/// otherwise, GL 2.1 §2.14.1).
struct ViewerPlanes {
  const float* x = nullptr;
  const float* y = nullptr;
  const float* z = nullptr;
};

/// shadeBatch, with the viewer of vertex i given by `viewers` instead of OpenGL's: the half
/// vector ĥ = normalize(VP + v) (textbook: R·v) uses it; nothing else depends on the viewer.
/// With null planes the same bits as shadeBatch.
void shadeBatchFromViewers(const LightingState& state, const VertexBatch& in,
                           const ViewerPlanes& viewers, const ShadedBatch& out,
                           LightingVariant variant = LightingVariant::OpenGL);

}  // namespace lightlab
