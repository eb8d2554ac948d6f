// User clip planes (GL 1.1 §2.11, GL 2.1 §2.12): the planes glClipPlane stores in eye space and
// their switches GL_CLIP_PLANE0..7 — the state Context keeps as one member. A draw hands the
// enabled planes to the raster pipeline in clip space (PipelineState::clipPlanes), which clips
// triangles, lines and points against them as Mesa's draw module does (raster/clip.h).
#pragma once

#include <array>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "lightlab/raster/pipeline.h"

namespace lightlab::gl {

/// GL_MAX_CLIP_PLANES: Mesa's 8 (GL asks for at least 6).
inline constexpr int kMaxClipPlanes = raster::kMaxClipPlanes;

struct ClipPlaneState {
  /// Plane i in eye space: the eye-space points p with eye[i] · p ≥ 0 are inside (initially
  /// (0, 0, 0, 0): everything is).
  std::array<glm::vec4, kMaxClipPlanes> eye{};
  std::uint8_t enabled = 0;  ///< bit i: GL_CLIP_PLANEi
};

/// The enabled planes of `planes` in clip space (plane_eye · projection⁻¹, computed in double)
/// into state.clipPlanes, with state.clipPlaneMask.
void toClipSpace(const ClipPlaneState& planes, const glm::mat4& projection,
                 raster::PipelineState& state);

}  // namespace lightlab::gl
