// User clip planes (GL 2.1 §2.12): glClipPlane (the plane transformed by the inverse of the
// modelview matrix when it is given, as Mesa does in float), glGetClipPlane, the switches'
// rows of the glEnable table and GL_MAX_CLIP_PLANES; the draw's planes in clip space.
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

void toClipSpace(const ClipPlaneState& planes, const glm::mat4& projection,
                 raster::PipelineState& state) {
  state.clipPlaneMask = planes.enabled;
  if (planes.enabled == 0) return;
  // p_eye · plane ≥ 0 ⇔ p_clip · (plane · P⁻¹) ≥ 0, with p_clip = P · p_eye: the pipeline tests
  // the clip-space position, as llvmpipe tests it against Mesa's _ClipUserPlane.
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(projection));
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if ((planes.enabled & (1u << i)) == 0) continue;
    const auto k = static_cast<std::size_t>(i);
    state.clipPlanes[k] = glm::vec4(glm::dvec4(planes.eye[k]) * inverse);
  }
}

std::vector<CapabilityEntry> Context::clipCapabilities() {
  using C = const Context&;
  std::vector<CapabilityEntry> t;
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    t.push_back({static_cast<GLenum>(GL_CLIP_PLANE0 + i),
                 [](C c, GLenum cap) {
                   return (c.clipPlanes_.enabled & (1u << (cap - GL_CLIP_PLANE0))) != 0;
                 },
                 [](Context& c, GLenum cap, bool on) {
                   const auto bit = static_cast<std::uint8_t>(1u << (cap - GL_CLIP_PLANE0));
                   c.clipPlanes_.enabled = static_cast<std::uint8_t>(
                       on ? c.clipPlanes_.enabled | bit : c.clipPlanes_.enabled & ~bit);
                 }});
  }
  return t;
}

void Context::clipPlane(GLenum plane, const glm::vec4& equation) {
  const GLenum last = GL_CLIP_PLANE0 + kMaxClipPlanes - 1;
  if (refuses(plane < GL_CLIP_PLANE0 || plane > last)) return;
  // GL 2.1 §2.12: (p1 p2 p3 p4) M⁻¹, M the modelview matrix now — a row vector times the
  // inverse, in float as Mesa's _mesa_transform_vector with its inverse.
  clipPlanes_.eye[plane - GL_CLIP_PLANE0] = equation * glm::inverse(modelview());
}

bool Context::getClipPlane(GLenum plane, glm::dvec4& out) {
  const GLenum last = GL_CLIP_PLANE0 + kMaxClipPlanes - 1;
  if (refuses(plane < GL_CLIP_PLANE0 || plane > last)) return false;
  out = glm::dvec4(clipPlanes_.eye[plane - GL_CLIP_PLANE0]);
  return true;
}

}  // namespace lightlab::gl
