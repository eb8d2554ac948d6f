#include "lightlab/raster/shadow_map.h"

#include "lightlab/raster/shadow_lookup.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace lightlab::raster {
namespace {

std::array<glm::vec3, 8> boxCorners(const ShadowBox& b) {
  std::array<glm::vec3, 8> c;
  for (int k = 0; k < 8; ++k) {
    c[std::size_t(k)] = {(k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y,
                         (k & 4) ? b.max.z : b.min.z};
  }
  return c;
}

// An up vector not parallel to `forward`.
glm::vec3 upFor(const glm::vec3& forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

// The NDC depth mapping of a GL projection (column-major P[col][row]): clip z = P[2][2]·z_v +
// P[3][2] with z_v = −a; perspective w = a.
void depthMapping(ShadowView& v, const glm::mat4& proj) {
  if (v.projection == ShadowProjection::Perspective) {
    v.zA = -proj[2][2];
    v.zB = proj[3][2];
  } else {
    v.zA = proj[3][2];
    v.zB = -proj[2][2];
  }
}

// The PCF kernel's half-width in texels plus one: the margin a view keeps around what it must
// cover, so that every tap of a receiver inside lands on the map.
float marginTexels(const ShadowFilterParams& f) {
  return float(std::max(f.pcfSize, 1)) * 0.5f + 1.0f;
}

// The near and far planes of views from `position` that see all of `casters`: far beyond its
// farthest corner, near before the box (at least far/1000).
void depthRange(const glm::vec3& position, const ShadowBox& casters, float& near, float& far) {
  far = 0.0f;
  for (const glm::vec3& c : boxCorners(casters)) far = std::max(far, glm::length(c - position));
  far = std::max(far * 1.01f, 1e-3f);
  // The distance to the box: 0 inside.
  const glm::vec3 d = glm::max(glm::max(casters.min - position, position - casters.max), 0.0f);
  near = std::max(far * 1e-3f, glm::length(d) * 0.99f);
}

ShadowView perspectiveView(const glm::vec3& position, const glm::vec3& forward, const glm::vec3& up,
                           float tanHalf, float near, float far, int size) {
  ShadowView v;
  v.projection = ShadowProjection::Perspective;
  v.size = size;
  v.near = near;
  v.far = far;
  const glm::mat4 view = glm::lookAt(position, position + forward, up);
  const glm::mat4 proj = glm::perspective(2.0f * std::atan(tanHalf), 1.0f, near, far);
  v.clipFromWorld = proj * view;
  depthMapping(v, proj);
  v.texel = 2.0f * tanHalf / float(size);
  return v;
}

}  // namespace

int automaticCascades(float near, float far) {
  if (!(near > 0.0f) || !(far > near)) return 1;
  const float ratio = far / near;
  if (ratio <= 16.0f) return 1;
  return std::min(4, 1 + int(std::ceil(std::log(ratio / 16.0f) / std::log(8.0f))));
}

std::array<glm::vec3, 8> frustumCorners(const glm::mat4& worldFromView,
                                        const glm::mat4& clipFromView, float near, float far) {
  // Points at eye depths near and far on the NDC corner rays: unproject the NDC corners at
  // both clip planes, then slide along each ray to the wanted depths.
  const glm::mat4 viewFromClip = glm::inverse(clipFromView);
  std::array<glm::vec3, 8> out;
  for (int k = 0; k < 4; ++k) {
    const float x = (k & 1) ? 1.0f : -1.0f, y = (k & 2) ? 1.0f : -1.0f;
    glm::vec4 a = viewFromClip * glm::vec4(x, y, -1.0f, 1.0f);
    glm::vec4 b = viewFromClip * glm::vec4(x, y, 1.0f, 1.0f);
    const glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w;
    const float da = -pa.z, db = -pb.z;
    auto at = [&](float depth) {
      const float t = db != da ? (depth - da) / (db - da) : 0.0f;
      return pa + (pb - pa) * t;
    };
    out[std::size_t(k)] = glm::vec3(worldFromView * glm::vec4(at(near), 1.0f));
    out[std::size_t(k) + 4] = glm::vec3(worldFromView * glm::vec4(at(far), 1.0f));
  }
  return out;
}

LightShadowMap directionalShadowMap(const glm::vec3& towardLight, const ShadowBox& casters,
                                    std::span<const glm::vec3> viewCorners, float viewNear,
                                    float viewFar, int cascades, int size,
                                    const ShadowFilterParams& filter) {
  LightShadowMap m;
  m.type = ShadowLightType::Directional;
  m.world = glm::normalize(towardLight);
  m.filter = filter;
  const glm::vec3 center = (casters.min + casters.max) * 0.5f;
  const float radius = std::max(glm::length(casters.max - casters.min) * 0.5f, 1e-3f);
  // The light's view: from beyond the box, looking along −towardLight.
  const glm::mat4 view = glm::lookAt(center + m.world * (2.0f * radius), center, upFor(-m.world));
  // The casters' box in the light's view: x, y to fit, z (depth) always all of it, so that a
  // caster outside the view still shadows what the view sees.
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& c : boxCorners(casters)) {
    const glm::vec3 l = glm::vec3(view * glm::vec4(c, 1.0f));
    lo = glm::min(lo, l), hi = glm::max(hi, l);
  }
  const bool fitView = viewCorners.size() == 8;
  int n = fitView ? (cascades > 0 ? cascades : automaticCascades(viewNear, viewFar)) : 1;
  n = std::clamp(n, 1, 4);
  // Stable cascades (fitted to the view): each view's size and texel grid do not follow the
  // camera's small moves, so that a shadow's edge stays where it is (no shimmer) and a map whose
  // view is unchanged is kept. A cascade's square is the casters' (fixed), or where the view sees
  // less, the square around the sphere through its slice's corners (whose radius does not change
  // as the camera turns), its half-width rounded up to a power of 2^(1/8); it is moved inside the
  // casters' square and its centre snapped to whole texels of the light's view.
  const glm::vec2 boxMid = (glm::vec2(lo) + glm::vec2(hi)) * 0.5f;
  const float boxHalf = std::max(std::max(hi.x - lo.x, hi.y - lo.y) * 0.5f, 1e-4f);
  // The margin: the kernel's, and (fitted to the view) half a texel for the snapped centre.
  const float margin = marginTexels(filter) + (fitView ? 0.5f : 0.0f);
  const float widen = float(size) / (float(size) - 2.0f * margin);
  for (int k = 0; k < n; ++k) {
    glm::vec2 mid = boxMid;
    float half = boxHalf;
    float sliceEnd = std::numeric_limits<float>::max();
    if (fitView) {
      // The practical split: log and uniform blended.
      auto split = [&](int i) {
        const float t = float(i) / float(n);
        const float logSplit = viewNear * std::pow(viewFar / viewNear, t);
        const float uniform = viewNear + (viewFar - viewNear) * t;
        return 0.75f * logSplit + 0.25f * uniform;
      };
      const float s0 = k == 0 ? viewNear : split(k), s1 = k == n - 1 ? viewFar : split(k + 1);
      sliceEnd = k == n - 1 ? std::numeric_limits<float>::max() : s1;
      // The slice's corners on the frustum's edges (viewCorners: near face, far face), in the
      // light's view.
      std::array<glm::vec3, 8> slice;
      glm::vec3 centre(0.0f);
      for (int c = 0; c < 4; ++c) {
        const glm::vec3 a = viewCorners[std::size_t(c)], b = viewCorners[std::size_t(c) + 4];
        for (int e = 0; e < 2; ++e) {
          const float t =
              viewFar != viewNear ? ((e == 0 ? s0 : s1) - viewNear) / (viewFar - viewNear) : 0.0f;
          slice[std::size_t(c + 4 * e)] = glm::vec3(view * glm::vec4(a + (b - a) * t, 1.0f));
          centre += slice[std::size_t(c + 4 * e)] * 0.125f;
        }
      }
      float sliceRadius = 0.0f;
      for (const glm::vec3& c : slice) sliceRadius = std::max(sliceRadius, glm::length(c - centre));
      const float stepped =
          std::exp2(std::ceil(std::log2(std::max(sliceRadius, 1e-4f)) * 8.0f) / 8.0f);
      if (stepped < boxHalf) {
        half = stepped;
        // Inside the casters' square along each axis where it is wider than this one.
        for (int a = 0; a < 2; ++a) {
          mid[a] = hi[a] - lo[a] > 2.0f * half
                       ? std::clamp(glm::vec2(centre)[a], lo[a] + half, hi[a] - half)
                       : boxMid[a];
        }
      }
    }
    half *= widen;
    const float texel = 2.0f * half / float(size);
    if (fitView) mid = glm::round(mid / texel) * texel;
    ShadowView v;
    v.projection = ShadowProjection::Orthographic;
    v.size = size;
    // Depth: a little beyond the box each way (view z is negative ahead).
    const float depthPad = std::max(hi.z - lo.z, 1e-3f) * 0.01f;
    v.near = -hi.z - depthPad;
    v.far = -lo.z + depthPad;
    const glm::mat4 proj =
        glm::ortho(mid.x - half, mid.x + half, mid.y - half, mid.y + half, v.near, v.far);
    v.clipFromWorld = proj * view;
    depthMapping(v, proj);
    v.texel = texel;
    m.views.push_back(std::move(v));
    m.cascadeEnd.push_back(sliceEnd);
  }
  return m;
}

LightShadowMap spotShadowMap(const glm::vec3& position, const glm::vec3& direction,
                             float cutoffDegrees, const ShadowBox& casters, int size,
                             const ShadowFilterParams& filter) {
  LightShadowMap m;
  m.type = ShadowLightType::Spot;
  m.world = position;
  m.filter = filter;
  const glm::vec3 forward = glm::normalize(direction);
  float near, far;
  depthRange(position, casters, near, far);
  // The cone's square, widened by the kernel's margin.
  const float tanHalf = std::tan(glm::radians(std::min(cutoffDegrees, kMaxSpotMapCutoff))) *
                        float(size) / (float(size) - 2.0f * marginTexels(filter));
  m.views.push_back(perspectiveView(position, forward, upFor(forward), tanHalf, near, far, size));
  return m;
}

LightShadowMap pointShadowMap(const glm::vec3& position, const ShadowBox& casters, int size,
                              const ShadowFilterParams& filter) {
  LightShadowMap m;
  m.type = ShadowLightType::Point;
  m.world = position;
  m.filter = filter;
  float near, far;
  depthRange(position, casters, near, far);
  // A little more than 90°: a tap near a face's edge stays on the face.
  const float tanHalf = float(size) / (float(size) - 2.0f * marginTexels(filter));
  static const glm::vec3 kForward[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                        {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  static const glm::vec3 kUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                   {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  for (int f = 0; f < 6; ++f) {
    m.views.push_back(perspectiveView(position, kForward[f], kUp[f], tanHalf, near, far, size));
  }
  return m;
}

void ShadowFrame::bind(std::size_t light, const LightShadowMap* map,
                       const glm::mat4& viewFromWorld) {
  if (lights.size() <= light) lights.resize(light + 1);
  LightShadowLookup& l = lights[light];
  l.map = map;
  l.clipFromEye.clear();
  if (map == nullptr) return;
  const glm::mat4 worldFromEye = glm::inverse(viewFromWorld);
  for (const ShadowView& v : map->views) l.clipFromEye.push_back(v.clipFromWorld * worldFromEye);
  l.worldFromEye = glm::mat3(worldFromEye);
  l.eye = map->type == ShadowLightType::Directional
              ? glm::normalize(glm::mat3(viewFromWorld) * map->world)
              : glm::vec3(viewFromWorld * glm::vec4(map->world, 1.0f));
}

namespace {

// A point in a view's texel coordinates (x, y: texel i spans [i, i + 1)) and window depth.
struct MapPoint {
  float x, y, z, w;
};

inline MapPoint toMap(const glm::mat4& m, const glm::vec3& p, int size) {
  const glm::vec4 q = m * glm::vec4(p, 1.0f);
  const float inv = 1.0f / q.w;
  return {(q.x * inv * 0.5f + 0.5f) * float(size), (q.y * inv * 0.5f + 0.5f) * float(size),
          q.z * inv * 0.5f + 0.5f, q.w};
}

// The light depth a of NDC depth z, and back.
inline float ndcOfDepth(const ShadowView& v, float a) {
  return v.projection == ShadowProjection::Perspective ? v.zA + v.zB / a : v.zA + v.zB * a;
}
inline float depthOfWindow(const ShadowView& v, float window) {
  const float ndc = 2.0f * window - 1.0f;
  return v.projection == ShadowProjection::Perspective ? v.zB / (ndc - v.zA) : (ndc - v.zA) / v.zB;
}

constexpr int kMaxSearch = 128;  // texels: PCSS's blocker search and kernel radius at most

// Which of the light's views holds eye-space point p.
std::size_t viewOf(const LightShadowLookup& light, const glm::vec3& pEye) {
  const LightShadowMap& map = *light.map;
  std::size_t k = 0;
  switch (map.type) {
    case ShadowLightType::Directional:
      while (k + 1 < map.views.size() && -pEye.z > map.cascadeEnd[k]) ++k;
      break;
    case ShadowLightType::Spot:
      break;
    case ShadowLightType::Point: {
      const glm::vec3 d = light.worldFromEye * (pEye - light.eye);
      const glm::vec3 a = glm::abs(d);
      if (a.x >= a.y && a.x >= a.z) {
        k = d.x >= 0.0f ? 0 : 1;
      } else if (a.y >= a.z) {
        k = d.y >= 0.0f ? 2 : 3;
      } else {
        k = d.z >= 0.0f ? 4 : 5;
      }
      break;
    }
  }
  return k;
}

// The receiver plane's window depth per texel right (gx) and up (gy) in view m: from two points
// one texel away on the plane through pEye with unit normal nEye (a plane's window depth is
// affine in window x and y, under perspective too: one slope serves a whole triangle). Unset
// where the plane is seen edge on.
struct Slope {
  float gx = 0.0f, gy = 0.0f;
  bool known = false;  // computed
  bool edgeOn = true;
};
Slope planeSlope(const glm::mat4& m, const ShadowView& v, const glm::vec3& pEye, const MapPoint& p,
                 const glm::vec3& nEye) {
  Slope s;
  s.known = true;
  if (!(glm::length(nEye) > 0.0f)) return s;
  const float a = v.projection == ShadowProjection::Perspective ? p.w : 1.0f;
  const float h = v.texel * a;
  const glm::vec3 t1 = glm::normalize(
      glm::cross(nEye, std::abs(nEye.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 t2 = glm::cross(nEye, t1);
  const MapPoint p1 = toMap(m, pEye + t1 * h, v.size);
  const MapPoint p2 = toMap(m, pEye + t2 * h, v.size);
  const float j00 = p1.x - p.x, j01 = p2.x - p.x, j10 = p1.y - p.y, j11 = p2.y - p.y;
  const float dz1 = p1.z - p.z, dz2 = p2.z - p.z;
  const float det = j00 * j11 - j01 * j10;
  if (!(std::abs(det) > 1e-6f) || !(p1.w > 0.0f) || !(p2.w > 0.0f)) return s;
  s.gx = (dz1 * j11 - dz2 * j10) / det;
  s.gy = (dz2 * j00 - dz1 * j01) / det;
  s.edgeOn = !(std::isfinite(s.gx) && std::isfinite(s.gy));
  return s;
}

// Whether p lies on view v's map and within its depth range.
inline bool onMap(const MapPoint& p, int size) {
  return p.w > 0.0f && p.x >= 0.0f && p.x < float(size) && p.y >= 0.0f && p.y < float(size) &&
         p.z >= 0.0f && p.z <= 1.0f;
}

// The receiver's side of its plane, for PCSS's wide kernels: the plane's light depth at each
// texel as an affine function of the texel position — perspective 1/a (a plane's 1/depth is affine
// in screen space), orthographic a — from the fragment and two points 16 texels away on its plane
// (planeSlope's construction, in light depth instead of window depth: it stays exact where the
// plane is seen nearly edge on, where the window-depth slope is clamped). Unset where the plane is
// seen exactly edge on (it holds the light: n·L = 0 there).
struct ReceiverSide {
  float f0 = 0.0f, fx = 0.0f, fy = 0.0f;
  bool known = false;
};
ReceiverSide receiverSide(const glm::mat4& m, const ShadowView& v, const glm::vec3& pEye,
                          const MapPoint& p, const glm::vec3& nEye) {
  ReceiverSide s;
  if (!(glm::length(nEye) > 0.0f)) return s;
  const bool perspective = v.projection == ShadowProjection::Perspective;
  // 16 texels away: a plane seen nearly edge on moves a fraction of a texel across the map along
  // one of them, which texel coordinates (up to the map's size) must resolve.
  const float h = 16.0f * v.texel * (perspective ? p.w : 1.0f);
  const glm::vec3 t1 = glm::normalize(
      glm::cross(nEye, std::abs(nEye.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 t2 = glm::cross(nEye, t1);
  const MapPoint p1 = toMap(m, pEye + t1 * h, v.size);
  const MapPoint p2 = toMap(m, pEye + t2 * h, v.size);
  if (!(p1.w > 0.0f) || !(p2.w > 0.0f)) return s;
  auto depthOf = [&](const MapPoint& q) {
    return perspective ? 1.0f / q.w : (2.0f * q.z - 1.0f - v.zA) / v.zB;
  };
  const float j00 = p1.x - p.x, j01 = p2.x - p.x, j10 = p1.y - p.y, j11 = p2.y - p.y;
  const float det = j00 * j11 - j01 * j10;
  if (!(std::abs(det) > 1e-6f)) return s;
  s.f0 = depthOf(p);
  const float d1 = depthOf(p1) - s.f0, d2 = depthOf(p2) - s.f0;
  s.fx = (d1 * j11 - d2 * j10) / det;
  s.fy = (d2 * j00 - d1 * j01) / det;
  s.known = std::isfinite(s.fx) && std::isfinite(s.fy);
  return s;
}

float lookup(const LightShadowLookup& light, const ShadowView& v, const glm::mat4& m,
             const glm::vec3& pEye, const glm::vec3& nEye, const MapPoint& p, const Slope& slope) {
  const LightShadowMap* map = light.map;
  const int size = v.size;
  const bool perspective = v.projection == ShadowProjection::Perspective;
  // The receiver's light depth a, moved `bias` towards the light along the ray.
  const float a = perspective ? p.w : (2.0f * p.z - 1.0f - v.zA) / v.zB;
  const float bias = map->filter.bias;
  float aBiased = a - bias;
  if (perspective) {
    const float r = glm::length(pEye - light.eye);
    aBiased = r > 0.0f ? a * (1.0f - bias / r) : a;
  }
  aBiased = std::max(aBiased, v.near);
  const float zBiased = ndcOfDepth(v, aBiased) * 0.5f + 0.5f;
  const float texelWorld = perspective ? v.texel * a : v.texel;
  // One texel's depth along the light's axis, and the steepest slope kept: 10 of it per texel
  // (84°); a plane seen edge on takes that.
  const float depthPerTexel =
      perspective ? 0.5f * std::abs(v.zB) * v.texel / a : 0.5f * std::abs(v.zB) * v.texel;
  const float maxSlope = 10.0f * depthPerTexel;
  float gx = maxSlope, gy = maxSlope;
  if (!slope.edgeOn) {
    gx = std::clamp(slope.gx, -maxSlope, maxSlope);
    gy = std::clamp(slope.gy, -maxSlope, maxSlope);
  }
  const float slopeTerm = map->filter.slopeBias * std::max(std::abs(gx), std::abs(gy));
  const float zRef = zBiased - slopeTerm;
  const float* depth = v.depth.data();
  if (v.depth.size() != std::size_t(size) * std::size_t(size)) return 1.0f;  // not drawn
  // The receiver's depth at texel (i, j)'s centre against the depth stored there.
  auto texelDepth = [&](int i, int j) {
    i = std::clamp(i, 0, size - 1), j = std::clamp(j, 0, size - 1);
    return depth[std::size_t(j) * std::size_t(size) + std::size_t(i)];
  };
  auto receiverAt = [&](int i, int j) {
    return zRef + gx * (float(i) + 0.5f - p.x) + gy * (float(j) + 0.5f - p.y);
  };
  const ShadowFilterParams& f = map->filter;
  const int n = std::max(f.pcfSize, 1);
  if (!(f.pcss && f.radius > 0.0f)) {
    // PCF: n × n taps one texel apart from the first's texel (shadow_lookup.cpp's order of
    // operations).
    const float start = 0.5f * float(n - 1);
    const int i0 = int(std::floor(p.x - start)), j0 = int(std::floor(p.y - start));
    int lit = 0;
    for (int b = 0; b < n; ++b) {
      for (int c = 0; c < n; ++c) {
        lit += receiverAt(i0 + c, j0 + b) <= texelDepth(i0 + c, j0 + b) ? 1 : 0;
      }
    }
    return float(lit) / float(n * n);
  }
  // PCSS (Fernando 2005): the blockers' mean depth over the region of the map from which they
  // could hide part of the light, the penumbra's width from it, then PCF over that width. Its
  // kernels reach up to 128 texels, where the receiver plane's clamped window-depth slope says
  // nothing of a plane seen nearly edge on (a wall or a block's side under a light above it):
  // there the surface behind the plane — the block's own top, the wall's corner — would count as
  // blockers. So a texel occludes only if it lies on the light's side of the receiver's plane,
  // a margin nearer the light along its ray than the plane: its light depth a_q below the plane's
  // on that texel's ray (a point behind the plane cannot hide a light in front of it; one beside
  // the plane on the light's side can). The plane's depth per texel is exact (ReceiverSide).
  const ReceiverSide side = receiverSide(m, v, pEye, p, nEye);
  // The margin along the texel's ray: `bias` and a texel's width at the receiver (the receiver's
  // own texels lie on its plane only to the rounding of the depths and of the plane's
  // extrapolation across the kernel, and a curved receiver's neighbours off it), as a fraction of
  // the distance to the light under perspective.
  const float margin = bias + texelWorld;
  const float front =
      perspective ? std::max(1.0f - margin / std::max(glm::length(pEye - light.eye), margin), 0.0f)
                  : margin;
  const float coneScale = perspective ? f.radius / (a * v.texel) : f.radius / v.texel;
  auto occludes = [&](int i, int j, float d) {
    if (!(d < receiverAt(i, j))) return false;
    const float aq = depthOfWindow(v, d);
    const float dx = float(i) + 0.5f - p.x, dy = float(j) + 0.5f - p.y;
    // Within the cone from the receiver to the light's sphere at the texel's depth: R(a − a_q)/a
    // world units around the receiver's ray, (a_q · texel) per texel under perspective; half a
    // texel more for the texel's own width. (A wall beside a floor point, at the floor's depth,
    // is not: its cone there is a point.)
    const float cone = perspective ? coneScale * (a - aq) / aq : coneScale * (a - aq);
    if (!(std::max(std::abs(dx), std::abs(dy)) <= cone + 0.5f)) return false;
    if (!side.known) return true;
    const float plane = side.f0 + side.fx * dx + side.fy * dy;
    // Perspective: a_q < (1 − margin/r) / plane(1/a), written without dividing (1/a ≤ 0 on the
    // texel's ray: the ray does not meet the plane in front of the light, all of it is on the
    // light's side). Orthographic: a_q < plane(a) − margin.
    return perspective ? aq * plane < front : aq < plane - front;
  };
  float search = perspective ? f.radius * (a - v.near) / (a * v.near * v.texel)
                             : f.radius * (a - v.near) / v.texel;
  search = std::clamp(search, 1.0f, float(kMaxSearch));
  constexpr int kSearchTaps = 6;
  float blockerSum = 0.0f;
  int blockers = 0;
  const float step = 2.0f * search / float(kSearchTaps - 1);
  for (int b = 0; b < kSearchTaps; ++b) {
    const int j = int(std::floor(p.y - search + step * float(b)));
    for (int c = 0; c < kSearchTaps; ++c) {
      const int i = int(std::floor(p.x - search + step * float(c)));
      const float d = texelDepth(i, j);
      if (occludes(i, j, d)) blockerSum += depthOfWindow(v, d), ++blockers;
    }
  }
  // The part of a sphere light behind the receiver's plane cannot light it (the receiver hides
  // it: the ray tracer's shadow rays towards it meet the receiver): of a sphere of radius R whose
  // centre lies s from the plane, the fraction (R + |s|) / (2R) of its surface is on the centre's
  // side (Archimedes: a spherical zone's area is proportional to its height), what the ray
  // tracer's samples, uniform over the sphere, see in expectation. It matters only where the
  // light grazes the receiver (|s| < R: a block's side under a light just in front of it).
  float horizon = 1.0f;
  if (perspective && glm::length(nEye) > 0.0f) {
    const float s = std::abs(glm::dot(nEye, light.eye - pEye));
    horizon = std::min(1.0f, (f.radius + s) / (2.0f * f.radius));
  }
  if (blockers == 0) return horizon;
  const float aBlocker = blockerSum / float(blockers);
  // The penumbra's half-width at the receiver, in world units, then in texels there.
  const float penumbra = perspective ? f.radius * (a - aBlocker) / std::max(aBlocker, v.near)
                                     : f.radius * (a - aBlocker);
  const float kernel = std::clamp(penumbra / texelWorld, 0.5f, float(kMaxSearch));
  // PCF over ±kernel texels: ⌈kernel/4⌉ + 1 taps per side, at least max(n, 4), at most 12.
  const int taps = std::clamp(int(std::ceil(kernel * 0.25f)) + 1, std::max(n, 4), 12);
  const float tapStep = 2.0f * kernel / float(taps - 1);
  const float start = -0.5f * tapStep * float(taps - 1);
  int lit = 0;
  for (int b = 0; b < taps; ++b) {
    const int j = int(std::floor(p.y + start + tapStep * float(b)));
    for (int c = 0; c < taps; ++c) {
      const int i = int(std::floor(p.x + start + tapStep * float(c)));
      lit += occludes(i, j, texelDepth(i, j)) ? 0 : 1;
    }
  }
  return float(lit) / float(taps * taps) * horizon;
}

}  // namespace

float shadowVisibility(const LightShadowLookup& light, const glm::vec3& pEye,
                       const glm::vec3& nEye) {
  if (light.map == nullptr || light.map->views.empty()) return 1.0f;
  const std::size_t k = viewOf(light, pEye);
  const ShadowView& v = light.map->views[k];
  const MapPoint p = toMap(light.clipFromEye[k], pEye, v.size);
  if (!onMap(p, v.size)) return 1.0f;  // outside the map: nothing drawn there shadows it
  return lookup(light, v, light.clipFromEye[k], pEye, nEye, p,
                planeSlope(light.clipFromEye[k], v, pEye, p, nEye));
}

namespace {

// ShadowLightParams::slope: the plane's slope in one view.
void viewSlope(detail::ShadowViewParams& q, const float* point, const float* normal,
               const float* planePoint) {
  glm::mat4 m;
  std::copy_n(q.m, 16, &m[0][0]);
  ShadowView v;
  v.projection = q.perspective ? ShadowProjection::Perspective : ShadowProjection::Orthographic;
  v.size = q.size;
  v.texel = q.texel;
  glm::vec3 p(point[0], point[1], point[2]);
  q.slopeAtPlanePoint = false;
  if (planePoint != nullptr) {
    // The same point whatever fragments come first (the same bits with and without SIMD
    // rasterization), unless it is behind the view.
    const glm::vec3 o(planePoint[0], planePoint[1], planePoint[2]);
    if (toMap(m, o, q.size).w > 0.0f) p = o, q.slopeAtPlanePoint = true;
  }
  const Slope slope = planeSlope(m, v, p, toMap(m, p, q.size), {normal[0], normal[1], normal[2]});
  q.gx = slope.gx, q.gy = slope.gy, q.edgeOn = slope.edgeOn;
}

}  // namespace

namespace {

// PCSS (or a map not drawn): one point at a time.
void pointVisibilities(const LightShadowLookup& light, const ShadowFragments& f,
                       const glm::vec3& nPlane, float* out) {
  const LightShadowMap& map = *light.map;
  Slope slopes[6];
  for (std::size_t i = 0; i < f.count; ++i) {
    const glm::vec3 p(f.x[i], f.y[i], f.z[i]);
    const std::size_t k = viewOf(light, p);
    const ShadowView& v = map.views[k];
    const MapPoint q = toMap(light.clipFromEye[k], p, v.size);
    if (!onMap(q, v.size)) {
      out[i] = 1.0f;
      continue;
    }
    if (!slopes[k].known) {
      glm::vec3 o = p;
      if (f.planePoint != nullptr && toMap(light.clipFromEye[k], *f.planePoint, v.size).w > 0.0f) {
        o = *f.planePoint;
      }
      slopes[k] =
          planeSlope(light.clipFromEye[k], v, o, toMap(light.clipFromEye[k], o, v.size), nPlane);
    }
    out[i] = lookup(light, v, light.clipFromEye[k], p, nPlane, q, slopes[k]);
  }
}

}  // namespace

void prepareShadowReceiver(const LightShadowLookup& light, const ShadowFragments& f,
                           const glm::vec3& nPlane, ShadowReceiver& r) {
  r.light = &light;
  r.fragments = f;
  r.nPlane = nPlane;
  r.hasPlanePoint = f.planePoint != nullptr;
  if (r.hasPlanePoint) r.planePoint = *f.planePoint;
  r.mode = ShadowReceiver::Mode::Unshadowed;
  if (light.map == nullptr || light.map->views.empty()) return;
  const LightShadowMap& map = *light.map;
  const bool drawn = std::all_of(map.views.begin(), map.views.end(), [](const ShadowView& v) {
    return v.depth.size() == std::size_t(v.size) * std::size_t(v.size);
  });
  if ((map.filter.pcss && map.filter.radius > 0.0f) || !drawn || map.views.size() > 6) {
    r.mode = ShadowReceiver::Mode::Points;
    return;
  }
  r.mode = ShadowReceiver::Mode::Lanes;
  detail::ShadowLightParams& q = r.params;
  // (Each field that is read set here, rather than the whole 1 KB cleared and copied per
  // triangle and light.)
  std::fill_n(q.slopeKnown, 6, false);
  q.reachSpot = q.reachFacing = q.directional = false;
  q.sign = 1.0f;
  q.cos2 = 0.0f;
  q.planePoint = nullptr;
  q.viewCount = int(map.views.size());
  for (int k = 0; k < q.viewCount; ++k) {
    const ShadowView& v = map.views[std::size_t(k)];
    detail::ShadowViewParams& d = q.view[k];
    std::copy_n(&light.clipFromEye[std::size_t(k)][0][0], 16, d.m);
    d.size = v.size;
    d.zA = v.zA, d.zB = v.zB, d.near = v.near, d.texel = v.texel;
    d.perspective = v.projection == ShadowProjection::Perspective;
    d.light[0] = light.eye.x, d.light[1] = light.eye.y, d.light[2] = light.eye.z;
    d.bias = map.filter.bias;
    d.slopeBias = map.filter.slopeBias;
    d.gx = d.gy = 0.0f;
    d.edgeOn = true;
    d.taps = std::max(map.filter.pcfSize, 1);
    d.depth = v.depth.data();
  }
  q.select = map.type == ShadowLightType::Point ? detail::ShadowLightParams::Select::Cube
             : q.viewCount > 1                  ? detail::ShadowLightParams::Select::Cascades
                                                : detail::ShadowLightParams::Select::Single;
  for (std::size_t c = 0; c < 4; ++c) {
    q.cascadeEnd[c] = c < map.cascadeEnd.size() ? map.cascadeEnd[c] : 0.0f;
  }
  std::copy_n(&light.worldFromEye[0][0], 9, q.worldFromEye);
  q.light[0] = light.eye.x, q.light[1] = light.eye.y, q.light[2] = light.eye.z;
  q.plane[0] = nPlane.x, q.plane[1] = nPlane.y, q.plane[2] = nPlane.z;
  q.slope = &viewSlope;
  q.padded = f.padded;
  // Which fragments the light reaches: outside a spot's cone, and (unless the visibility scales
  // its ambient term) facing away from it, its terms are zero whatever its visibility.
  if (const Light* l = f.light) {
    q.directional = l->isDirectional();
    const glm::vec4 p = l->position();
    const glm::vec3 towards = q.directional ? glm::normalize(glm::vec3(p)) : glm::vec3(0.0f);
    q.towards[0] = towards.x, q.towards[1] = towards.y, q.towards[2] = towards.z;
    if (!q.directional) {
      const glm::vec3 at = glm::vec3(p) / p.w;
      q.light[0] = at.x, q.light[1] = at.y, q.light[2] = at.z;
    }
    q.reachSpot = l->isSpot() && !q.directional;
    if (q.reachSpot) {
      const glm::vec3 d = glm::normalize(l->spotDirection());
      q.spotDir[0] = d.x, q.spotDir[1] = d.y, q.spotDir[2] = d.z;
      q.cos2 = l->cosSpotCutoff() * l->cosSpotCutoff();
    }
    q.reachFacing = !f.ambientScales && f.nx != nullptr;
    q.sign = f.back ? -1.0f : 1.0f;
  }
}

void shadowVisibilities(ShadowReceiver& r, std::size_t count, const float* x, const float* y,
                        const float* z, const float* nx, const float* ny, const float* nz,
                        float* out) {
  switch (r.mode) {
    case ShadowReceiver::Mode::Unshadowed:
      std::fill_n(out, count, 1.0f);
      return;
    case ShadowReceiver::Mode::Points: {
      ShadowFragments f = r.fragments;
      f.count = count, f.x = x, f.y = y, f.z = z, f.nx = nx, f.ny = ny, f.nz = nz;
      f.planePoint = r.hasPlanePoint ? &r.planePoint : nullptr;
      pointVisibilities(*r.light, f, r.nPlane, out);
      return;
    }
    case ShadowReceiver::Mode::Lanes:
      r.params.planePoint = r.hasPlanePoint ? &r.planePoint.x : nullptr;
      detail::shadowLookup(r.params, count, x, y, z, nx, ny, nz, out);
      r.params.endBatch();
      return;
  }
}

void shadowVisibilities(const LightShadowLookup& light, const ShadowFragments& f,
                        const glm::vec3& nPlane, float* out) {
  ShadowReceiver r;
  prepareShadowReceiver(light, f, nPlane, r);
  shadowVisibilities(r, f.count, f.x, f.y, f.z, f.nx, f.ny, f.nz, out);
}

}  // namespace lightlab::raster
