#include "lightlab/scene/camera_rays.h"

#include <algorithm>

#include <glm/matrix.hpp>

namespace lightlab {

void CameraRays::setProjection(const glm::mat4& projection) {
  clipFromView = projection;
  viewFromClip = glm::inverse(glm::dmat4(clipFromView));
  // GLM's M·v is (M[0]·x + M[1]·y) + (M[2]·z + M[3]·w): its second half, for z = ∓1 and w = 1,
  // is the same for every ray (exactly: the products by ±1 are exact).
  nearZw = viewFromClip[2] * -1.0 + viewFromClip[3] * 1.0;
  farZw = viewFromClip[2] * 1.0 + viewFromClip[3] * 1.0;
}

void CameraRays::ray(double xw, double yw, glm::vec3& org, glm::vec3& dir) const {
  // Window → normalized device coordinates (GL 2.1 §2.11.1, inverted), then through the inverse
  // projection at z_ndc = ∓1.
  const double xNdc = 2.0 * xw / double(width) - 1.0;
  const double yNdc = 2.0 * yw / double(height) - 1.0;
  const glm::dvec4 xy = viewFromClip[0] * xNdc + viewFromClip[1] * yNdc;
  const glm::dvec4 nearClip = xy + nearZw;
  const glm::dvec4 farClip = xy + farZw;
  const glm::dvec3 pNear = glm::dvec3(nearClip) / nearClip.w;
  const glm::dvec3 pFar = glm::dvec3(farClip) / farClip.w;
  org = glm::vec3(pNear);
  dir = glm::vec3(pFar - pNear);
}

void CameraRays::rays(const glm::dvec2* pos, std::size_t n, glm::vec3* org, glm::vec3* dir) const {
  raysInline(pos, n, org, dir);
}

}  // namespace lightlab
