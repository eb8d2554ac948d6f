#include "lightlab/raster/clip.h"

#include <algorithm>
#include <cstddef>

namespace lightlab::raster {
namespace {

// Sutherland–Hodgman against one plane d(v) ≥ 0.
template <class Dist>
void clipPolygon(std::vector<Vertex>& poly, std::vector<Vertex>& scratch, Dist dist) {
  scratch.clear();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vertex& a = poly[i];
    const Vertex& b = poly[(i + 1) % poly.size()];
    const float da = dist(a.clip), db = dist(b.clip);
    if (da >= 0.0f) scratch.push_back(a);
    if ((da >= 0.0f) != (db >= 0.0f)) scratch.push_back(lerp(a, b, da / (da - db)));
  }
  poly.swap(scratch);
}

}  // namespace

Vertex lerp(const Vertex& a, const Vertex& b, float t) {
  auto mix = [t](const auto& u, const auto& v) { return u + (v - u) * t; };
  Vertex v;
  v.clip = mix(a.clip, b.clip);
  v.front = mix(a.front, b.front);
  v.frontSecondary = mix(a.frontSecondary, b.frontSecondary);
  v.back = mix(a.back, b.back);
  v.backSecondary = mix(a.backSecondary, b.backSecondary);
  v.pEye = mix(a.pEye, b.pEye);
  v.nEye = mix(a.nEye, b.nEye);
  v.color = mix(a.color, b.color);
  v.st = mix(a.st, b.st);
  return v;
}

float viewVolumeDistance(const glm::vec4& c, int plane) {
  switch (plane) {
    case 0:
      return c.w + c.z;
    case 1:
      return c.w - c.z;
    case 2:
      return c.w - c.x;
    case 3:
      return c.w + c.x;
    case 4:
      return c.w - c.y;
    default:
      return c.w + c.y;
  }
}

void clipTriangle(std::vector<Vertex>& poly, std::vector<Vertex>& scratch) {
  clipPolygon(poly, scratch, [](const glm::vec4& c) { return c.z + c.w; });  // near
  clipPolygon(poly, scratch, [](const glm::vec4& c) { return c.w - c.z; });  // far
  clipPolygon(poly, scratch, [](const glm::vec4& c) { return kGuardBand * c.w - c.x; });
  clipPolygon(poly, scratch, [](const glm::vec4& c) { return kGuardBand * c.w + c.x; });
  clipPolygon(poly, scratch, [](const glm::vec4& c) { return kGuardBand * c.w - c.y; });
  clipPolygon(poly, scratch, [](const glm::vec4& c) { return kGuardBand * c.w + c.y; });
}

bool clipSegment(Vertex& a, Vertex& b) {
  float t0 = 0.0f, t1 = 1.0f;
  for (int plane = 0; plane < 6; ++plane) {
    const float da = viewVolumeDistance(a.clip, plane), db = viewVolumeDistance(b.clip, plane);
    if (da < 0.0f && db < 0.0f) return false;
    if (da < 0.0f) t0 = std::max(t0, da / (da - db));
    if (db < 0.0f) t1 = std::min(t1, da / (da - db));
  }
  if (t0 > t1) return false;
  const Vertex a0 = a;
  if (t0 > 0.0f) a = lerp(a0, b, t0);
  if (t1 < 1.0f) b = lerp(a0, b, t1);
  return true;
}

float userPlaneDistance(const glm::vec4& plane, const glm::vec4& c) {
  return c.x * plane.x + c.y * plane.y + c.z * plane.z + c.w * plane.w;
}

void clipToUserPlanes(std::vector<Vertex>& poly, std::vector<Vertex>& scratch, unsigned mask,
                      const glm::vec4* planes) {
  for (int i = 0; i < kMaxClipPlanes && poly.size() >= 3; ++i) {
    if ((mask & (1u << i)) == 0) continue;
    const glm::vec4& plane = planes[i];
    scratch.clear();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vertex& a = poly[k];
      const Vertex& b = poly[(k + 1) % poly.size()];
      const float da = userPlaneDistance(plane, a.clip), db = userPlaneDistance(plane, b.clip);
      if (da >= 0.0f) scratch.push_back(a);
      if ((da >= 0.0f) != (db >= 0.0f)) {
        // From the outside vertex, as draw_pipe_clip.c's interp(out, in).
        scratch.push_back(da < 0.0f ? lerp(a, b, da / (da - db)) : lerp(b, a, db / (db - da)));
      }
    }
    poly.swap(scratch);
  }
  if (poly.size() < 3) poly.clear();
}

bool clipSegmentToUserPlanes(Vertex& a, Vertex& b, unsigned mask, const glm::vec4* planes) {
  // t0: how far a moves toward b, t1: b toward a (draw_pipe_clip.c's do_clip_line).
  float t0 = 0.0f, t1 = 0.0f;
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if ((mask & (1u << i)) == 0) continue;
    const float da = userPlaneDistance(planes[i], a.clip),
                db = userPlaneDistance(planes[i], b.clip);
    // Both ends outside one plane: rejected before any division (da = db would divide by 0).
    if (da < 0.0f && db < 0.0f) return false;
    if (db < 0.0f) t1 = std::max(t1, db / (db - da));
    if (da < 0.0f) t0 = std::max(t0, da / (da - db));
    if (t0 + t1 >= 1.0f) return false;
  }
  const Vertex a0 = a;
  if (t0 > 0.0f) a = lerp(a0, b, t0);
  if (t1 > 0.0f) b = lerp(b, a0, t1);
  return true;
}

bool insideUserPlanes(const glm::vec4& c, unsigned mask, const glm::vec4* planes) {
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if ((mask & (1u << i)) != 0 && userPlaneDistance(planes[i], c) < 0.0f) return false;
  }
  return true;
}

bool insideClipPlanes(const PipelineState& s, const glm::vec4& c) {
  return insideUserPlanes(c, s.clipPlaneMask, s.clipPlanes.data());
}

}  // namespace lightlab::raster
