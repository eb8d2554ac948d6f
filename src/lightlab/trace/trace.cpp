// The per-target part of this file (between HWY_BEFORE_NAMESPACE and HWY_AFTER_NAMESPACE, the
// Tracer and the tiles, where a frame's time goes) is compiled once for each Highway target:
// hwy/foreach_target.h includes this file again for each, under GCC's target pragma (AVX-512,
// AVX2 with BMI2 and FMA, or no pragma: the baseline x86-64), in its own namespace, so that no
// inline function of a header is compiled for a target the CPU may lack. The module builds with
// -ffp-contract=off, so no target fuses a multiply and an add: every one gives the same bits
// (TraceRenderer.SameBitsOnEverySimdTargetAndForAnyThreadCount).
#include "lightlab/trace/trace.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "lightlab/image/unset_allocator.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/lighting/shade_viewer.h"
#include "lightlab/raster/texture.h"
#include "lightlab/trace/frame.h"
#include "lightlab/trace/tiles.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/trace/trace.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace lightlab::trace::detail {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

// Pixels per tile side: a tile is one task, its rays go to Embree as streams (RayStream).
constexpr int kTile = 32;
constexpr int kTilePixels = kTile * kTile;

// GL 2.1 §2.14.9: clamp, then round to nearest (ties to even, as the framebuffer's conversion).
std::uint8_t toUnorm8(float c) {
  if (!(c > 0.0f)) return 0;  // also NaN, as the rasterizer's conversion gives
  // std::lrint of x in [0, 255] without the library call: x + 2²³ rounds x to an integer in the
  // current rounding mode (to nearest, ties to even), exactly as lrint; − 2²³ is then exact
  // (IEEE arithmetic: the compiler may not fold the two, there is no -ffast-math).
  constexpr float kShift = 8388608.0f;
  const float x = std::min(c, 1.0f) * 255.0f;
  return static_cast<std::uint8_t>((x + kShift) - kShift);
}

// a0 + (a1 − a0)·b1 + (a2 − a0)·b2, in the rasterizer's order (Fragments::interp): b1, b2 are
// Embree's u, v — barycentrics on the eye-space triangle, which are exactly the
// perspective-correct weights the rasterizer interpolates with (GL 2.1 eq. 3.7).
// (Forced inline, as unit(): under the AVX2 and AVX-512 targets' pragma GCC left both out of line,
// called from every per-hit loop.)
template <class T>
[[gnu::always_inline]] inline T interp(const T& a0, const T& a1, const T& a2, float b1, float b2) {
  T r = a0;
  r = r + (a1 - a0) * b1;
  r = r + (a2 - a0) * b2;
  return r;
}

// glm::normalize's arithmetic, v·(1/√(v·v)) (so the same bits), forced inline.
[[gnu::always_inline]] inline glm::vec3 unit(const glm::vec3& v) {
  return v * (1.0f / std::sqrt(glm::dot(v, v)));
}

// A scratch buffer that grows back to a batch's size is not first zeroed (each element is
// written before it is read: glm's vectors, floats, indices).
template <class T>
using Scratch = std::vector<T, UnsetAllocator<T>>;

// One hit of the depth test in draw order.
struct HitRecord {
  unsigned object, prim;
  float u, v;
};

// How the primary rays resolve the depth test.
enum class DepthMode {
  Nearest,    // the nearest hit wins if it passes against the clear depth (Less with near < far…)
  DrawOrder,  // every hit, then GL's depth test in submission order (object, then triangle)
  Nothing,    // every face culled, or GL_NEVER
};

struct RayContext : RTCIntersectContext {
  const Frame* frame = nullptr;
  CullMode cull = CullMode::None;
  FrontFace frontFace = FrontFace::CounterClockwise;
  // DrawOrder: every hit the filter accepts lands here (and is rejected, so the ray goes on).
  std::vector<HitRecord>* hits = nullptr;
};

// Which side of triangle `prim` of `o` a ray along `dir` sees: GL decides by the window-space
// winding (GL 2.1 §2.14.1), which for a ray from the eye is the sign of dir · n_ccw.
bool seesBack(const ObjectData& o, unsigned prim, const glm::vec3& dir, FrontFace front) {
  const bool clockwise = glm::dot(o.faceNormal[prim], dir) > 0.0f;
  return front == FrontFace::CounterClockwise ? clockwise : !clockwise;
}

bool culled(CullMode cull, bool back) {
  return cull == CullMode::FrontAndBack || (cull == CullMode::Back && back) ||
         (cull == CullMode::Front && !back);
}

void contextFilter(const RTCFilterFunctionNArguments* args) {
  const auto& c = *static_cast<const RayContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const unsigned object = RTCHitN_geomID(args->hit, args->N, i);
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const glm::vec3 dir(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                        RTCRayN_dir_z(args->ray, args->N, i));
    if (c.cull != CullMode::None &&
        culled(c.cull, seesBack(c.frame->objects[object], prim, dir, c.frontFace))) {
      args->valid[i] = 0;
      continue;
    }
    if (c.hits != nullptr) {
      // Every layer, however many (the list is the tracer's, reused from ray to ray).
      c.hits->push_back(
          {object, prim, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i)});
      args->valid[i] = 0;
    }
  }
}

// Rays (and their hits) in Embree's pointer-SoA layout, for the streams rtcIntersectNp and
// rtcOccludedNp: a tile's rays go to Embree in one call, which traces them in packets of its
// native width (coherent: the camera's rays along a tile's rows, a mirror's reflections, one
// light's shadow rays from neighbouring hits).
struct RayStream {
  Scratch<float> orgX, orgY, orgZ, tnear, dirX, dirY, dirZ, time, tfar, ngX, ngY, ngZ, u, v;
  Scratch<unsigned> mask, id, flags, primID, geomID, instID;

  // Every ray of one stream has the same mask (`rayMask`, fixed for the stream's life).
  void resize(std::size_t n, unsigned rayMask) {
    const std::size_t had = tnear.size();
    for (auto* plane : {&orgX, &orgY, &orgZ, &tnear, &dirX, &dirY, &dirZ, &time, &tfar, &ngX, &ngY,
                        &ngZ, &u, &v}) {
      plane->resize(n);
    }
    for (auto* plane : {&mask, &id, &flags, &primID, &geomID, &instID}) plane->resize(n);
    // What Embree reads and never writes stays as set once.
    for (std::size_t i = had; i < n; ++i) {
      time[i] = 0.0f, id[i] = unsigned(i), flags[i] = 0, mask[i] = rayMask;
    }
  }
  // Ray i: o + t·d, t in [near, far] (a ray with near > far is inactive).
  void set(std::size_t i, const glm::vec3& o, const glm::vec3& d, float far, float near = 0.0f) {
    orgX[i] = o.x, orgY[i] = o.y, orgZ[i] = o.z;
    dirX[i] = d.x, dirY[i] = d.y, dirZ[i] = d.z;
    tnear[i] = near, tfar[i] = far;
    geomID[i] = RTC_INVALID_GEOMETRY_ID, instID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  // Ray i for rtcOccluded, which reads no hit fields.
  void setRay(std::size_t i, const glm::vec3& o, const glm::vec3& d, float far, float near) {
    orgX[i] = o.x, orgY[i] = o.y, orgZ[i] = o.z;
    dirX[i] = d.x, dirY[i] = d.y, dirZ[i] = d.z;
    tnear[i] = near, tfar[i] = far;
  }
  RTCRayNp rays() {
    return {orgX.data(), orgY.data(), orgZ.data(), tnear.data(), dirX.data(), dirY.data(),
            dirZ.data(), time.data(), tfar.data(), mask.data(),  id.data(),   flags.data()};
  }
  RTCRayHitNp rayHits() {
    RTCRayHitNp rh{rays(),
                   {ngX.data(),
                    ngY.data(),
                    ngZ.data(),
                    u.data(),
                    v.data(),
                    primID.data(),
                    geomID.data(),
                    {instID.data()}}};
    return rh;
  }
};

// One ray's visible surface.
struct PixelHit {
  int object = -1;  // -1: nothing (the clear colour)
  unsigned prim = 0;
  float u = 0.0f, v = 0.0f;
  bool back = false;  // lit and coloured as the back side (two-sided lighting)
};

// A ray of a reflection/refraction wave: which sample it adds to, with what weight.
// (Trivial, as a Scratch element: every one is made with its three values.)
struct Path {
  int sample;
  glm::vec3 weight;
  int depth;
};

float maxAbs(const glm::vec3& p) {
  return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

// Traces samples: primary rays, then waves of reflection and refraction rays, every hit lit by
// the lighting core. One per thread at a time (its scratch buffers are its own).
class Tracer {
 public:
  explicit Tracer(const Frame& frame) : f_(frame), s_(*frame.scene), g_(frame.globals) {
    const RasterState& r = s_.raster;
    const bool increasing = r.depthNear < r.depthFar;
    const bool decreasing = r.depthNear > r.depthFar;
    if (r.cull == CullMode::FrontAndBack || (r.depthTest && r.depthFunc == DepthFunc::Never)) {
      mode_ = DepthMode::Nothing;
    } else if (r.depthTest &&
               (((r.depthFunc == DepthFunc::Less || r.depthFunc == DepthFunc::LessEqual) &&
                 increasing) ||
                ((r.depthFunc == DepthFunc::Greater || r.depthFunc == DepthFunc::GreaterEqual) &&
                 decreasing))) {
      mode_ = DepthMode::Nearest;
    } else {
      mode_ = DepthMode::DrawOrder;
    }
    lightCount_ = f_.eyeLights.lights.size();
    spots_.resize(lightCount_);
    for (std::size_t l = 0; l < lightCount_; ++l) {
      const Light& light = f_.eyeLights.lights[l];
      const float length = glm::length(light.spotDirection());
      if (!light.isSpot() || !(length > 0.0f)) continue;
      const glm::vec4& lp = light.position();
      spots_[l] = {true, lp.w == 0.0f, lp.w == 0.0f ? glm::vec3(lp) : glm::vec3(lp) / lp.w,
                   light.spotDirection() / length, light.cosSpotCutoff() - 1e-4f};
    }
    lightMatters_.resize(f_.objects.size() * 2 * lightCount_);
    for (std::size_t i = 0; i < f_.objects.size(); ++i) {
      for (int side = 0; side < 2; ++side) {
        for (std::size_t l = 0; l < lightCount_; ++l) {
          lightMatters_[(i * 2 + std::size_t(side)) * lightCount_ + l] = lightCanMatter(
              f_.objects[i].lighting, side == 1 ? Face::Back : Face::Front, l, g_.scalesAmbient);
        }
      }
    }
    // The same, light-major as int32 for the lanes of phongRays.
    const std::size_t keys = f_.objects.size() * 2;
    mattersByLight_.resize(lightCount_ * keys);
    for (std::size_t l = 0; l < lightCount_; ++l) {
      for (std::size_t k = 0; k < keys; ++k) {
        mattersByLight_[l * keys + k] = lightMatters_[k * lightCount_ + l] ? -1 : 0;
      }
    }
    for (const ObjectOptics& o : g_.optics) {
      optics_ = optics_ || o.any();
      hasOptics_.push_back(o.any() ? 1 : 0);
    }
    optics_ = optics_ && g_.maxDepth > 0;
  }

  std::uint64_t primaryRays = 0, secondaryRays = 0, shadowRays = 0;
  // A tile's sample positions and colours (Renderer::Impl::tile's scratch).
  std::vector<glm::dvec2> tilePos = std::vector<glm::dvec2>(kTilePixels);
  std::vector<glm::vec4> tileColour = std::vector<glm::vec4>(kTilePixels);

  // The colours of samples at window positions pos[0 … n): RGB the local colour (texturing
  // and the colour sum applied) plus what mirrors and glass add, unclamped; A the visible
  // surface's alpha, or the clear colour's where nothing is hit.
  void samples(const glm::dvec2* pos, std::size_t n, glm::vec4* out) {
    for (std::size_t first = 0; first < n; first += kBatch) {
      batch(pos + first, std::min(kBatch, n - first), out + first);
    }
  }

 private:
  static constexpr std::size_t kBatch = kTilePixels;

  void batch(const glm::dvec2* pos, std::size_t n, glm::vec4* out) {
    hits_.assign(n, PixelHit{});
    points_.resize(n);
    orgs_.resize(n);
    dirs_.resize(n);
    f_.camera.raysInline(pos, n, orgs_.data(), dirs_.data());
    primaryRays += n;
    if (mode_ != DepthMode::Nothing) {
      tracePrimary(orgs_.data(), dirs_.data(), n, hits_.data());
    }
    local_.resize(n);
    shadeHits(hits_.data(), dirs_.data(), n, local_.data(), false);
    for (std::size_t i = 0; i < n; ++i) out[i] = hits_[i].object >= 0 ? local_[i] : s_.clearColor;
    if (!optics_) return;
    paths_.resize(n);
    for (std::size_t i = 0; i < n; ++i) paths_[i] = {int(i), glm::vec3(1.0f), 0};
    // Whitted's recursion as waves: every ray of a wave is traced, its hits shaded together
    // (shadeBatch lanes), and their reflection and refraction rays make the next wave.
    while (spawn()) {
      const std::size_t m = paths_.size();
      hits_.assign(m, PixelHit{});
      points_.resize(m);
      secondaryRays += m;
      traceNearest(orgs_.data(), dirs_.data(), m, hits_.data());
      local_.resize(m);
      shadeHits(hits_.data(), dirs_.data(), m, local_.data(), true);
      for (std::size_t i = 0; i < m; ++i) {
        const glm::vec3 seen =
            hits_[i].object >= 0 ? glm::vec3(local_[i]) : glm::vec3(s_.clearColor);
        glm::vec4& o = out[paths_[i].sample];
        o = glm::vec4(glm::vec3(o) + paths_[i].weight * seen, o.a);
      }
    }
  }

  // The next wave from the hits of this one (hits_, orgs_, dirs_, paths_ replaced); false when
  // it is empty. I = I_local + k_r·I_reflected + k_t·I_refracted (Whitted 1980), with
  // k_r = reflectance, k_t = transmittance, under Fresnel k_r·F and k_t·(1 − F) (Schlick:
  // F = F0 + (1 − F0)(1 − cos θ)^5, F0 = ((n1 − n2)/(n1 + n2))², θ the angle on the side of the
  // lower index); total internal reflection sends k_t along the reflected ray.
  bool spawn() {
    // At most two rays a hit, written by index (no growth checks), trimmed at the end.
    std::size_t next = 0;
    nextOrgs_.resize(2 * paths_.size()), nextDirs_.resize(2 * paths_.size());
    nextPaths_.resize(2 * paths_.size());
    for (std::size_t i = 0; i < paths_.size(); ++i) {
      const PixelHit& h = hits_[i];
      const Path& path = paths_[i];
      if (h.object < 0 || path.depth >= g_.maxDepth) continue;
      if (!hasOptics_[std::size_t(h.object)]) continue;
      const ObjectOptics& optics = g_.optics[std::size_t(h.object)];
      const ObjectData& o = f_.objects[std::size_t(h.object)];
      const glm::vec3 p = points_[i];
      const glm::vec3 d = unit(dirs_[i]);
      glm::vec3 ng = o.faceUnit[h.prim];
      glm::vec3 ns = ng;
      if (s_.shading == Shading::Gouraud || s_.shading == Shading::Phong) {
        const glm::vec3 n = interp(o.nEye[o.attribute(h.prim, 0)], o.nEye[o.attribute(h.prim, 1)],
                                   o.nEye[o.attribute(h.prim, 2)], h.u, h.v);
        if (glm::length(n) > 0.0f) ns = unit(n);
      }
      // Front faces are the outside (counter-clockwise ones, or clockwise ones under
      // glFrontFace(GL_CW)): a ray against one enters the object.
      const float facing = glm::dot(ng, d);  // ng: the counter-clockwise normal
      const bool entering =
          s_.raster.frontFace == FrontFace::CounterClockwise ? facing < 0.0f : facing > 0.0f;
      if (!(facing < 0.0f)) ng = -ng;  // toward the side the ray comes from
      if (glm::dot(ns, d) > 0.0f) ns = -ns;
      const float n1 = entering ? 1.0f : optics.ior, n2 = entering ? optics.ior : 1.0f;
      const float eta = n1 / n2;
      const float cosI = std::min(1.0f, -glm::dot(ns, d));
      const float k = 1.0f - eta * eta * (1.0f - cosI * cosI);
      const bool total = k < 0.0f;
      glm::vec3 kr = optics.reflectance, kt = optics.transmittance;
      if (optics.fresnel) {
        const float f0 = (n1 - n2) / (n1 + n2) * ((n1 - n2) / (n1 + n2));
        const float c = n1 <= n2 ? cosI : std::sqrt(std::max(k, 0.0f));
        const float fr = total ? 1.0f : f0 + (1.0f - f0) * std::pow(1.0f - c, 5.0f);
        kr *= fr;
        kt *= 1.0f - fr;
      }
      if (total) kr += optics.transmittance, kt = glm::vec3(0.0f);
      const float eps = 1e-4f * std::max(1.0f, maxAbs(p));
      auto add = [&](const glm::vec3& org, const glm::vec3& dir, const glm::vec3& k2) {
        const glm::vec3 w = path.weight * k2;
        if (std::max({w.r, w.g, w.b}) <= 0.0f) return;
        nextOrgs_[next] = org;
        nextDirs_[next] = dir;
        nextPaths_[next] = {path.sample, w, path.depth + 1};
        ++next;
      };
      add(p + ng * eps, d + 2.0f * cosI * ns, kr);
      // (No refraction where k_t is zero: add() would drop it, its weight being 0.)
      if (!total && kt != glm::vec3(0.0f)) {
        add(p - ng * eps, eta * d + (eta * cosI - std::sqrt(k)) * ns, kt);
      }
    }
    nextOrgs_.resize(next), nextDirs_.resize(next), nextPaths_.resize(next);
    orgs_.swap(nextOrgs_), dirs_.swap(nextDirs_), paths_.swap(nextPaths_);
    return !paths_.empty();
  }

  // Camera rays (culled by the scene's raster state) are coherent; reflection, refraction and
  // shadow rays (not culled) are not.
  RayContext context(std::vector<HitRecord>* collect, CullMode cull, bool coherent) const {
    RayContext c;
    rtcInitIntersectContext(&c);
    c.flags =
        coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    c.filter = cull != CullMode::None || collect != nullptr ? &contextFilter : nullptr;
    c.frame = &f_;
    c.cull = cull;
    c.frontFace = s_.raster.frontFace;
    c.hits = collect;
    return c;
  }

  // The eye-space point of a hit: its triangle's corners interpolated (the one computation of
  // it; points_ keeps it per hit for the shadow rays, Phong's inputs and the next wave).
  [[gnu::always_inline]] static glm::vec3 pointOf(const ObjectData& o, unsigned prim, float u,
                                                  float v) {
    return interp(o.pEye[o.vertex(prim, 0)], o.pEye[o.vertex(prim, 1)], o.pEye[o.vertex(prim, 2)],
                  u, v);
  }

  // Window depth of a hit at eye-space point p (GL 2.1 §2.11.1: z_w = n + (f − n)·(z_ndc + 1)/2).
  float windowDepth(const glm::vec3& p) const {
    const glm::vec4 clip = f_.camera.clipFromView * glm::vec4(p, 1.0f);
    const float zNdc = clip.z / clip.w;
    const float n = std::clamp(s_.raster.depthNear, 0.0f, 1.0f);
    const float fa = std::clamp(s_.raster.depthFar, 0.0f, 1.0f);
    return n + (fa - n) * (zNdc + 1.0f) * 0.5f;
  }

  void resolve(PixelHit& h, unsigned object, unsigned prim, float u, float v,
               const glm::vec3& dir) const {
    const ObjectData& o = f_.objects[object];
    h.object = int(object);
    h.prim = prim;
    h.u = u;
    h.v = v;
    h.back = s_.lighting.model.twoSide && seesBack(o, prim, dir, s_.raster.frontFace);
  }

  // Rays org[i] + t·dir[i], t in [0, tfar], as one stream (rtcIntersectNp): the nearest hit
  // each lands in stream_ (Embree's filter culls under `cull`).
  void intersect(const glm::vec3* org, const glm::vec3* dir, std::size_t n, float tfar,
                 CullMode cull) {
    stream_.resize(n, kSeenMask);
    // RayStream::set, a vector of rays at a time.
    const DF df;
    const hn::RebindToUnsigned<DF> du;
    const std::size_t lanes = hn::Lanes(df);
    const VF zero = hn::Zero(df), far = hn::Set(df, tfar);
    const auto invalid = hn::Set(du, RTC_INVALID_GEOMETRY_ID);
    RayStream& st = stream_;
    std::size_t i = 0;
    for (; i + lanes <= n; i += lanes) {
      VF x, y, z;
      hn::LoadInterleaved3(df, &org[i].x, x, y, z);
      hn::StoreU(x, df, &st.orgX[i]), hn::StoreU(y, df, &st.orgY[i]),
          hn::StoreU(z, df, &st.orgZ[i]);
      hn::LoadInterleaved3(df, &dir[i].x, x, y, z);
      hn::StoreU(x, df, &st.dirX[i]), hn::StoreU(y, df, &st.dirY[i]),
          hn::StoreU(z, df, &st.dirZ[i]);
      hn::StoreU(zero, df, &st.tnear[i]), hn::StoreU(far, df, &st.tfar[i]);
      hn::StoreU(invalid, du, &st.geomID[i]), hn::StoreU(invalid, du, &st.instID[i]);
    }
    for (; i < n; ++i) stream_.set(i, org[i], dir[i], tfar);
    RayContext c = context(nullptr, cull, true);
    const RTCRayHitNp rh = stream_.rayHits();
    rtcIntersectNp(f_.rtc, &c, &rh, unsigned(n));
  }

  // Reflection and refraction rays: the nearest surface, either side (no culling).
  void traceNearest(const glm::vec3* org, const glm::vec3* dir, std::size_t n, PixelHit* out) {
    intersect(org, dir, n, std::numeric_limits<float>::infinity(), CullMode::None);
    for (std::size_t k = 0; k < n; ++k) {
      if (stream_.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
      resolve(out[k], stream_.geomID[k], stream_.primID[k], stream_.u[k], stream_.v[k], dir[k]);
      points_[k] =
          pointOf(f_.objects[stream_.geomID[k]], stream_.primID[k], stream_.u[k], stream_.v[k]);
    }
  }

  // Camera rays: the surface GL's depth test keeps, within the view volume (t ∈ [0, 1]).
  void tracePrimary(const glm::vec3* org, const glm::vec3* dir, std::size_t n, PixelHit* out) {
    const float clearDepth = s_.raster.clearDepth;
    if (mode_ == DepthMode::DrawOrder) {
      std::vector<HitRecord>& list = scratch_;
      for (std::size_t k = 0; k < n; ++k) {
        RTCRayHit rh{};
        rh.ray.org_x = org[k].x, rh.ray.org_y = org[k].y, rh.ray.org_z = org[k].z;
        rh.ray.dir_x = dir[k].x, rh.ray.dir_y = dir[k].y, rh.ray.dir_z = dir[k].z;
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = 1.0f;
        rh.ray.mask = kSeenMask;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        list.clear();
        RayContext c = context(&list, s_.raster.cull, true);
        rtcIntersect1(f_.rtc, &c, &rh);
        // GL draws object after object, each triangle in index order; a fragment replaces the
        // pixel when it passes the depth test against what is stored (no test: the last wins).
        std::sort(list.begin(), list.end(), [](const HitRecord& a, const HitRecord& b) {
          return a.object != b.object ? a.object < b.object : a.prim < b.prim;
        });
        // A triangle may be reported twice (two BVH leaves): one fragment each.
        list.erase(std::unique(list.begin(), list.end(),
                               [](const HitRecord& a, const HitRecord& b) {
                                 return a.object == b.object && a.prim == b.prim;
                               }),
                   list.end());
        float stored = clearDepth;
        const HitRecord* winner = nullptr;
        for (const HitRecord& r : list) {
          const float z = windowDepth(pointOf(f_.objects[r.object], r.prim, r.u, r.v));
          if (s_.raster.depthTest && !depthPasses(s_.raster.depthFunc, z, stored)) continue;
          winner = &r;
          stored = z;
        }
        if (winner != nullptr) {
          resolve(out[k], winner->object, winner->prim, winner->u, winner->v, dir[k]);
          points_[k] = pointOf(f_.objects[winner->object], winner->prim, winner->u, winner->v);
        }
      }
      return;
    }
    intersect(org, dir, n, 1.0f, s_.raster.cull);
    // The hits' points, then GL's depth test against the clear depth for all of them (a vector
    // at a time), then the hits that pass.
    for (std::size_t k = 0; k < n; ++k) {
      points_[k] = glm::vec3(0.0f);
      if (stream_.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
      points_[k] =
          pointOf(f_.objects[stream_.geomID[k]], stream_.primID[k], stream_.u[k], stream_.v[k]);
    }
    passes_.resize(n);
    depthTests(n, clearDepth);
    for (std::size_t k = 0; k < n; ++k) {
      if (stream_.geomID[k] == RTC_INVALID_GEOMETRY_ID || passes_[k] == 0.0f) continue;
      resolve(out[k], stream_.geomID[k], stream_.primID[k], stream_.u[k], stream_.v[k], dir[k]);
    }
  }

  // passes_[k] = depthPasses(func, windowDepth(points_[k]), stored) ? 1 : 0 for k < n, a vector
  // at a time for the functions DepthMode::Nearest uses (windowDepth's operations in its order:
  // glm's M·v is (M[0]·x + M[1]·y) + (M[2]·z + M[3]·w)); the others one by one.
  void depthTests(std::size_t n, float stored) {
    const DepthFunc func = s_.raster.depthFunc;
    const DF df;
    const std::size_t lanes = hn::Lanes(df);
    std::size_t k = 0;
    if (func == DepthFunc::Less || func == DepthFunc::LessEqual || func == DepthFunc::Greater ||
        func == DepthFunc::GreaterEqual) {
      const glm::mat4& m = f_.camera.clipFromView;
      const float dn = std::clamp(s_.raster.depthNear, 0.0f, 1.0f);
      const float fa = std::clamp(s_.raster.depthFar, 0.0f, 1.0f);
      const VF z0 = hn::Set(df, m[0].z), z1 = hn::Set(df, m[1].z), z2 = hn::Set(df, m[2].z),
               z3 = hn::Set(df, m[3].z);
      const VF w0 = hn::Set(df, m[0].w), w1 = hn::Set(df, m[1].w), w2 = hn::Set(df, m[2].w),
               w3 = hn::Set(df, m[3].w);
      const VF nearV = hn::Set(df, dn), range = hn::Set(df, fa - dn);
      const VF one = hn::Set(df, 1.0f), half = hn::Set(df, 0.5f), storedV = hn::Set(df, stored);
      for (; k + lanes <= n; k += lanes) {
        VF x, y, z;
        hn::LoadInterleaved3(df, &points_[k].x, x, y, z);
        const VF cz = hn::Add(hn::Add(hn::Mul(z0, x), hn::Mul(z1, y)), hn::Add(hn::Mul(z2, z), z3));
        const VF cw = hn::Add(hn::Add(hn::Mul(w0, x), hn::Mul(w1, y)), hn::Add(hn::Mul(w2, z), w3));
        const VF zw = hn::Add(nearV, hn::Mul(hn::Mul(range, hn::Add(hn::Div(cz, cw), one)), half));
        const MF pass = func == DepthFunc::Less        ? hn::Lt(zw, storedV)
                        : func == DepthFunc::LessEqual ? hn::Le(zw, storedV)
                        : func == DepthFunc::Greater   ? hn::Gt(zw, storedV)
                                                       : hn::Ge(zw, storedV);
        hn::StoreU(hn::IfThenElseZero(pass, one), df, &passes_[k]);
      }
    }
    for (; k < n; ++k)
      passes_[k] = depthPasses(func, windowDepth(points_[k]), stored) ? 1.0f : 0.0f;
  }

  // Each light's visibility from each hit (vis_[l·n + i], a plane per light), by shadow rays
  // toward the light (rtcOccludedNp, one stream): 1 for a light without shadow rays, and for a
  // light behind the surface as the ray sees it (the equation's n·L darkens that side already);
  // for a light with a radius the fraction of `samples` rays to stratified points of its sphere
  // that reach it. Shadow rays see only the objects that cast shadows, both sides of them, start
  // an epsilon off the surface on the side the ray came from and skip their first `bias` (the
  // shadow maps' bias: along the ray to the light). No ray is cast where the light's terms are
  // zero whatever its visibility (contributes()); the rays go light by light, so that a packet
  // holds neighbouring hits toward one light (coherent, as Embree's packet traversal wants).
  void visibility(const PixelHit* hits, const glm::vec3* dirs, std::size_t n) {
    const std::vector<Light>& lights = f_.eyeLights.lights;
    const std::size_t lightCount = lights.size();
    vis_.assign(n * lightCount, 1.0f);
    visCount_ = n;

    // At most every light's rays from every hit; whether a light has a radius (many rays a hit).
    std::size_t most = 0;
    bool sampled = false;
    for (std::size_t l = 0; l < lightCount; ++l) {
      if (g_.shadows[l].on)
        most += g_.shadows[l].radius > 0.0f ? std::size_t(g_.shadows[l].samples) : 1;
      sampled = sampled || (g_.shadows[l].on && g_.shadows[l].radius > 0.0f);
    }
    // (phongRays' compressed stores may write a vector's lanes past the last ray.)
    const std::size_t slack = hn::Lanes(DF());
    shadowStream_.resize(n * most + slack, detail::kShadowMask);
    slotIndex_.resize(n * most + slack), slotWeight_.resize(n * most + slack);  // as the stream
    std::size_t m = 0;
    const bool phong = s_.shading == Shading::Phong;
    // Each hit's unit geometric normal on the side its ray came from (zero: none), and the
    // origin of its shadow rays: off the surface by a self-intersection epsilon, along that
    // normal (then `bias` along the ray to the light is skipped, tnear, as the shadow maps' bias
    // counts the receiver this much closer to the light).
    hitN_.resize(n), hitOrg_.resize(n);
    lit_.clear();  // the hits with a normal, in order: the only ones that cast shadow rays
    for (std::size_t i = 0; i < n; ++i) {
      const PixelHit& h = hits[i];
      hitN_[i] = glm::vec3(0.0f);
      if (h.object < 0) continue;
      const ObjectData& o = f_.objects[std::size_t(h.object)];
      glm::vec3 ng = o.faceNormal[h.prim];
      if (glm::dot(ng, dirs[i]) > 0.0f) ng = -ng;
      const float len = glm::length(ng);
      if (!(len > 0.0f)) continue;
      hitN_[i] = ng / len;
      const glm::vec3& p = points_[i];
      const float epsilon = 1e-4f * std::max(1.0f, maxAbs(p));
      hitOrg_[i] = p + hitN_[i] * epsilon;
      lit_.push_back(std::uint32_t(i));
    }
    if (phong) litPlanes(hits);
    for (std::size_t l = 0; l < lightCount; ++l) {
      const detail::LightRays& rays = g_.shadows[l];
      if (!rays.on) continue;
      const glm::vec4 lp = lights[l].position();
      const bool directional = lp.w == 0.0f;
      const glm::vec3 centre = directional ? glm::vec3(lp) : glm::vec3(lp) / lp.w;
      // The ray parameter of `bias` along a ray of direction d.
      auto nearOf = [&](const glm::vec3& d) {
        const float length = glm::length(d);
        return length > 0.0f ? rays.bias / length : 0.0f;
      };
      const float directionalNear = directional ? nearOf(centre) : 0.0f;
      float* vis = &vis_[l * n];
      if (directional || rays.radius <= 0.0f) {
        // One ray a hit, toward the light's point (up to just short of it) or along its
        // direction. Without branches on the hit: every hit's ray is written at the stream's
        // end, which moves past it only where the ray is needed (the next one overwrites it
        // otherwise), so that facing and cone tests that change from pixel to pixel cost no
        // mispredictions.
        const float far = directional ? std::numeric_limits<float>::infinity() : 0.9999f;
        if (phong) {
          m = phongRays(l, n, centre, directional, far, directionalNear, rays.bias, m);
          continue;
        }
        for (const std::uint32_t i : lit_) {
          const glm::vec3& p = points_[i];
          const glm::vec3 toLight = directional ? centre : centre - p;
          const bool needed =
              (glm::dot(toLight, hitN_[i]) > 0.0f) &
              (phong ? phongContributes(hits[i], l, p) : contributes(hits[i], l, p));
          const glm::vec3& org = hitOrg_[i];
          const glm::vec3 dir = directional ? centre : centre - org;
          shadowStream_.setRay(m, org, dir, far, directional ? directionalNear : nearOf(dir));
          slotIndex_[m] = std::int32_t(l * n + i), slotWeight_[m] = 1.0f;
          vis[i] = needed ? 0.0f : 1.0f;
          m += needed ? 1 : 0;
        }
        continue;
      }
      for (const std::uint32_t i : lit_) {
        const PixelHit& h = hits[i];
        const glm::vec3 ng = hitN_[i];
        const glm::vec3& p = points_[i];
        const glm::vec3 toLight = centre - p;
        if (!(glm::dot(toLight, ng) > 0.0f)) continue;
        if (!contributes(h, l, p)) continue;
        const glm::vec3& org = hitOrg_[i];
        const int count = rays.samples;
        vis[i] = 0.0f;
        // Stratified over the sphere (z = 1 − 2u, φ = 2πv in a k×⌈count/k⌉ grid), the grid
        // turned by a hash of the hit so that neighbours do not share one pattern.
        const int columns = std::max(1, int(std::sqrt(float(count))));
        const int rows = (count + columns - 1) / columns;
        const float turn = hash01(h);
        for (int k = 0; k < count; ++k) {
          glm::vec3 target = centre;
          const float u = (float(k / columns) + 0.5f) / float(rows);
          const float v = (float(k % columns) + 0.5f + turn) / float(columns);
          const float z = 1.0f - 2.0f * u, r = std::sqrt(std::max(0.0f, 1.0f - z * z));
          const float phi = 6.2831853f * v;
          target += rays.radius * glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
          // Toward a point of the light: up to just short of it.
          const glm::vec3 dir = target - org;
          slotIndex_[m] = std::int32_t(l * n + i), slotWeight_[m] = 1.0f / float(count);
          shadowStream_.setRay(m++, org, dir, 0.9999f, nearOf(dir));
        }
      }
    }
    shadowRays += m;
    {
      RayContext c = context(nullptr, CullMode::None, true);
      const RTCRayNp rays = shadowStream_.rays();
      rtcOccludedNp(f_.rtc, &c, &rays, unsigned(m));
    }
    // rtcOccluded sets tfar to −∞ for a ray that hit something (adding 0 changes no value).
    for (std::size_t j = 0; j < m; ++j) {
      vis_[slotIndex_[j]] += shadowStream_.tfar[j] >= 0.0f ? slotWeight_[j] : 0.0f;
    }
    if (sampled) {
      for (float& v : vis_) v = std::min(v, 1.0f);  // 16 × 1/16 may round above 1
    }
  }

  // Phong's lit hits as planes for phongRays (lit_ order, padded to whole vectors with hits of
  // key 0 — object 0's front, a valid table index — that no lane uses).
  void litPlanes(const PixelHit* hits) {
    const std::size_t count = lit_.size(), lanes = hn::Lanes(DF());
    const std::size_t padded = (count + lanes - 1) / lanes * lanes;
    for (auto* plane : {&litP_[0], &litP_[1], &litP_[2], &litN_[0], &litN_[1], &litN_[2], &litO_[0],
                        &litO_[1], &litO_[2]}) {
      plane->resize(padded);
    }
    litKey_.resize(padded), litIndex_.resize(padded);
    for (std::size_t j = 0; j < count; ++j) {
      const std::uint32_t i = lit_[j];
      const PixelHit& h = hits[i];
      for (int k = 0; k < 3; ++k) {
        litP_[k][j] = points_[i][k], litN_[k][j] = hitN_[i][k], litO_[k][j] = hitOrg_[i][k];
      }
      litKey_[j] = h.object * 2 + (h.back ? 1 : 0);
      litIndex_[j] = std::int32_t(i);
    }
    for (std::size_t j = count; j < padded; ++j) {
      for (auto* plane : {&litP_[0], &litP_[1], &litP_[2], &litN_[0], &litN_[1], &litN_[2],
                          &litO_[0], &litO_[1], &litO_[2]}) {
        (*plane)[j] = 0.0f;
      }
      litKey_[j] = 0, litIndex_[j] = 0;
    }
  }

  // The shadow rays of light l (a point, or a direction, without radius) from Phong's lit hits,
  // a vector of hits at a time: the scalar loop of visibility() (phongContributes' tests, the
  // same operations in the same order, so the same rays), the rays needed compressed into the
  // stream from m on. Sets vis_ to 0 where a ray is cast; returns the stream's new end.
  std::size_t phongRays(std::size_t l, std::size_t n, const glm::vec3& centre, bool directional,
                        float far, float directionalNear, float bias, std::size_t m) {
    const DF df;
    const DI di;
    const std::size_t lanes = hn::Lanes(df), count = lit_.size();
    const std::size_t start = m;
    auto dot = [](VF ax, VF ay, VF az, VF bx, VF by, VF bz) {
      return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
    };
    const VF zero = hn::Zero(df);
    const VF cx = hn::Set(df, centre.x), cy = hn::Set(df, centre.y), cz = hn::Set(df, centre.z);
    const SpotTest& spot = spots_[l];
    const VF sx = hn::Set(df, spot.point.x), sy = hn::Set(df, spot.point.y),
             sz = hn::Set(df, spot.point.z);
    const VF ax = hn::Set(df, spot.axis.x), ay = hn::Set(df, spot.axis.y),
             az = hn::Set(df, spot.axis.z);
    const VF cc = hn::Set(df, spot.cut * spot.cut);  // c·c·vv is (c·c)·vv
    const VF biasV = hn::Set(df, bias), nearDir = hn::Set(df, directionalNear);
    const VF farV = hn::Set(df, far), one = hn::Set(df, 1.0f);
    const VI slotBase = hn::Set(di, std::int32_t(l * n));
    const std::int32_t* matters = &mattersByLight_[l * f_.objects.size() * 2];
    RayStream& st = shadowStream_;
    for (std::size_t j = 0; j < count; j += lanes) {
      const VF px = hn::LoadU(df, &litP_[0][j]), py = hn::LoadU(df, &litP_[1][j]),
               pz = hn::LoadU(df, &litP_[2][j]);
      const VF tx = directional ? cx : hn::Sub(cx, px), ty = directional ? cy : hn::Sub(cy, py),
               tz = directional ? cz : hn::Sub(cz, pz);
      const MF facing = hn::Gt(dot(tx, ty, tz, hn::LoadU(df, &litN_[0][j]),
                                   hn::LoadU(df, &litN_[1][j]), hn::LoadU(df, &litN_[2][j])),
                               zero);
      MF needed = hn::And(
          facing,
          hn::RebindMask(
              df, hn::Ne(hn::GatherIndex(di, matters, hn::LoadU(di, &litKey_[j])), hn::Zero(di))));
      if (spot.on) {
        const VF vx = spot.directional ? sx : hn::Sub(sx, px),
                 vy = spot.directional ? sy : hn::Sub(sy, py),
                 vz = spot.directional ? sz : hn::Sub(sz, pz);
        const VF d = hn::Neg(dot(vx, vy, vz, ax, ay, az)), vv = dot(vx, vy, vz, vx, vy, vz);
        const VF dd = hn::Mul(d, d), ccvv = hn::Mul(cc, vv);
        const MF outside = spot.cut > 0.0f ? hn::Or(hn::Le(d, zero), hn::Lt(dd, ccvv))
                                           : hn::And(hn::Lt(d, zero), hn::Gt(dd, ccvv));
        needed = hn::AndNot(hn::And(hn::Gt(vv, zero), outside), needed);
      }
      needed = hn::And(needed, hn::FirstN(df, count - j));
      const VF ox = hn::LoadU(df, &litO_[0][j]), oy = hn::LoadU(df, &litO_[1][j]),
               oz = hn::LoadU(df, &litO_[2][j]);
      const VF dx = directional ? cx : hn::Sub(cx, ox), dy = directional ? cy : hn::Sub(cy, oy),
               dz = directional ? cz : hn::Sub(cz, oz);
      VF nearV = nearDir;
      if (!directional) {
        const VF length = hn::Sqrt(dot(dx, dy, dz, dx, dy, dz));
        nearV = hn::IfThenElseZero(hn::Gt(length, zero), hn::Div(biasV, length));
      }
      const std::size_t k = hn::CountTrue(df, needed);
      if (k == 0) continue;
      hn::CompressStore(ox, needed, df, &st.orgX[m]);
      hn::CompressStore(oy, needed, df, &st.orgY[m]);
      hn::CompressStore(oz, needed, df, &st.orgZ[m]);
      hn::CompressStore(dx, needed, df, &st.dirX[m]);
      hn::CompressStore(dy, needed, df, &st.dirY[m]);
      hn::CompressStore(dz, needed, df, &st.dirZ[m]);
      hn::CompressStore(nearV, needed, df, &st.tnear[m]);
      hn::CompressStore(farV, needed, df, &st.tfar[m]);
      hn::CompressStore(one, needed, df, &slotWeight_[m]);
      hn::CompressStore(hn::Add(slotBase, hn::LoadU(di, &litIndex_[j])), hn::RebindMask(di, needed),
                        di, &slotIndex_[m]);
      m += k;
    }
    for (std::size_t k = start; k < m; ++k) vis_[slotIndex_[k]] = 0.0f;
    return m;
  }

  // Whether light l's terms at hit h (at eye position p) can be anything but zero, so that its
  // visibility matters. Exact where it says no: under the per-vertex models where the shares of
  // the triangle's attributes (the provoking one's under flat shading) are all zero (their
  // interpolation is then zero, and v·0 adds nothing); under Phong where the material and the
  // light share no channel of diffuse or specular (nor ambient, where visibility scales it), or
  // the hit is outside the spot's cone by more than float rounding (the spot factor is then 0,
  // which zeroes the light's every term).
  bool contributes(const PixelHit& h, std::size_t l, const glm::vec3& p) const {
    const ObjectData& o = f_.objects[std::size_t(h.object)];
    if (o.perVertexLighting) {
      if (l >= 64) return true;
      const std::vector<std::uint64_t>& lit = o.sharesLit[h.back ? 1 : 0];
      if (lit.empty()) return true;
      const std::uint64_t bit = std::uint64_t(1) << l;
      if (s_.shading == Shading::Flat) return (lit[o.attribute(h.prim, 2)] & bit) != 0;
      return ((lit[o.attribute(h.prim, 0)] | lit[o.attribute(h.prim, 1)] |
               lit[o.attribute(h.prim, 2)]) &
              bit) != 0;
    }
    if (!lightMatters_[(std::size_t(h.object) * 2 + (h.back ? 1 : 0)) * lightCount_ + l]) {
      return false;
    }
    const SpotTest& spot = spots_[l];
    if (spot.on) {
      // As the lighting core: the cosine of the angle between −VP and the spot direction,
      // cos = d/|VP| with d = −VP·ŝ, against the cutoff's c (lowered by a margin far above the
      // rounding of either computation, a few ulps of 1); squared, so no root or division.
      const glm::vec3 vp = spot.directional ? spot.point : spot.point - p;
      const float d = -glm::dot(vp, spot.axis), vv = glm::dot(vp, vp), c = spot.cut;
      if (vv > 0.0f) {
        if (c > 0.0f ? d <= 0.0f || d * d < c * c * vv : d < 0.0f && d * d > c * c * vv) {
          return false;
        }
      }
    }
    return true;
  }

  // contributes() for a Phong object, its tests combined without branches (the same answer).
  bool phongContributes(const PixelHit& h, std::size_t l, const glm::vec3& p) const {
    bool matters =
        lightMatters_[(std::size_t(h.object) * 2 + (h.back ? 1 : 0)) * lightCount_ + l] != 0;
    const SpotTest& spot = spots_[l];
    if (spot.on) {
      const glm::vec3 vp = spot.directional ? spot.point : spot.point - p;
      const float d = -glm::dot(vp, spot.axis), vv = glm::dot(vp, vp), c = spot.cut;
      const bool outside =
          c > 0.0f ? (d <= 0.0f) | (d * d < c * c * vv) : (d < 0.0f) & (d * d > c * c * vv);
      matters = matters & !((vv > 0.0f) & outside);
    }
    return matters;
  }

  // A spot light's cone for contributes(): its point (or direction), unit axis and cutoff.
  struct SpotTest {
    bool on = false, directional = false;
    glm::vec3 point{0.0f}, axis{0.0f};
    float cut = 0.0f;  // cos(cutoff) − 1e-4
  };

  // Phong: whether light l can light side `back` of object i at all (lightMatters_).
  static bool lightCanMatter(const LightingState& st, Face side, std::size_t l,
                             bool scalesAmbient) {
    const Light& light = st.lights[l];
    if (!light.enabled()) return false;
    const Material& m = st.material(side);
    const ColorMaterial& cm = st.colorMaterial;
    const bool tracked = cm.enabled && (cm.face == Face::FrontAndBack || cm.face == side);
    const bool ambientTracked = tracked && (cm.mode == ColorMaterialMode::Ambient ||
                                            cm.mode == ColorMaterialMode::AmbientAndDiffuse);
    const bool diffuseTracked = tracked && (cm.mode == ColorMaterialMode::Diffuse ||
                                            cm.mode == ColorMaterialMode::AmbientAndDiffuse);
    const bool specularTracked = tracked && cm.mode == ColorMaterialMode::Specular;
    auto shares = [](const glm::vec4& material, bool byVertex, const glm::vec4& lightColour) {
      for (int c = 0; c < 3; ++c) {
        if ((byVertex || material[c] != 0.0f) && lightColour[c] != 0.0f) return true;
      }
      return false;
    };
    return shares(m.diffuse(), diffuseTracked, light.diffuse()) ||
           shares(m.specular(), specularTracked, light.specular()) ||
           (scalesAmbient && shares(m.ambient(), ambientTracked, light.ambient()));
  }

  static float hash01(const PixelHit& h) {
    std::uint32_t u, v;
    std::memcpy(&u, &h.u, sizeof u);
    std::memcpy(&v, &h.v, sizeof v);
    std::uint32_t x = (u * 0x9e3779b1u) ^ (v + 0x7f4a7c15u) ^ (h.prim * 0x85ebca6bu) ^
                      std::uint32_t(h.object) * 0xc2b2ae35u;
    x ^= x >> 16, x *= 0x7feb352du, x ^= x >> 15, x *= 0x846ca68bu, x ^= x >> 16;
    return float(x >> 8) * (1.0f / 16777216.0f);
  }

  // The local colours of n hits: the lighting core per hit (Phong) in batches of one object
  // and side, or the lit vertex colours; then texturing and the colour sum (as fragments.h).
  // `secondary`: the hits of reflected and refracted rays, whose viewer is where the ray comes
  // from (Phong lights them from there: shadeGroup).
  void shadeHits(const PixelHit* hits, const glm::vec3* dirs, std::size_t n, glm::vec4* out,
                 bool secondary) {
    viewerDirs_ = secondary ? dirs : nullptr;
    if (g_.anyShadows) visibility(hits, dirs, n);
    primary_.resize(n);
    secondary_.resize(n);
    st_.resize(n);
    // Hits grouped by (object, side): the batches of shadeBatch.
    // (A counting sort on object·2 + back: stable, and no allocation.)
    auto key = [&](const PixelHit& h) { return std::size_t(h.object) * 2 + (h.back ? 1 : 0); };
    groupStart_.assign(f_.objects.size() * 2 + 1, 0);
    std::size_t hitCount = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (hits[i].object >= 0) ++groupStart_[key(hits[i]) + 1], ++hitCount;
    }
    for (std::size_t k = 1; k < groupStart_.size(); ++k) groupStart_[k] += groupStart_[k - 1];
    order_.resize(hitCount);
    for (std::size_t i = 0; i < n; ++i) {
      if (hits[i].object >= 0) order_[groupStart_[key(hits[i])]++] = std::uint32_t(i);
    }
    for (std::size_t first = 0; first < order_.size();) {
      std::size_t last = first + 1;
      const PixelHit& h0 = hits[order_[first]];
      while (last < order_.size() && last - first < kBatch &&
             hits[order_[last]].object == h0.object && hits[order_[last]].back == h0.back) {
        ++last;
      }
      const ObjectData& o = f_.objects[std::size_t(h0.object)];
      shadeGroup(o, h0.back, hits, &order_[first], int(last - first));
      // GL 2.1 §3.9: texturing combines with the primary colour, the colour sum adds the
      // secondary one after it.
      if (o.obj->texture) {
        raster::textureInPlace(*o.obj->texture, o.obj->texEnv, st_.data(), primary_.data(),
                               &order_[first], last - first);
      }
      first = last;
    }
    if (s_.lighting.model.colorControl == ColorControl::SeparateSpecularColor) {
      for (const std::uint32_t i : order_) out[i] = primary_[i] + glm::vec4(secondary_[i], 0.0f);
    } else {
      for (const std::uint32_t i : order_) out[i] = primary_[i];
    }
  }

  // Shadowed Gouraud, flat and interpolated shading: the shares of the triangle's vertices
  // (the provoking vertex's under flat shading) interpolated to the hit and combined with its
  // visibility (combineShares: clamp01(base + Σ v_i·share_i)).
  void shareGroup(const ObjectData& o, bool back, const PixelHit* hits, const std::uint32_t* index,
                  int n) {
    const std::size_t lightCount = o.lighting.lights.size();
    const std::vector<float>& planes = o.shares[back ? 1 : 0];
    const std::size_t count = o.attributes();
    const bool separate = o.lighting.model.colorControl == ColorControl::SeparateSpecularColor;
    shares_.light.resize(lightCount);
    shares_.lightSecondary.resize(lightCount);
    visOfHit_.resize(lightCount);
    for (int i = 0; i < n; ++i) {
      const PixelHit& h = hits[index[i]];
      const std::size_t a0 = o.attribute(h.prim, 0), a1 = o.attribute(h.prim, 1),
                        a2 = o.attribute(h.prim, 2);
      const bool flat = s_.shading == Shading::Flat;
      auto value = [&](std::size_t k) {
        const float* p = &planes[k * count];
        return flat ? p[a2] : interp(p[a0], p[a1], p[a2], h.u, h.v);
      };
      shares_.base = {value(0), value(1), value(2), value(3)};
      for (std::size_t l = 0; l < lightCount; ++l) {
        shares_.light[l] = {value(4 + 3 * l), value(5 + 3 * l), value(6 + 3 * l)};
        const std::size_t k2 = 4 + 3 * lightCount + 3 * l;
        shares_.lightSecondary[l] = {value(k2), value(k2 + 1), value(k2 + 2)};
      }
      for (std::size_t l = 0; l < lightCount; ++l) visOfHit_[l] = vis_[l * visCount_ + index[i]];
      const SideColors c =
          combineShares(shares_, std::span<const float>(visOfHit_.data(), lightCount), separate);
      primary_[index[i]] = c.primary;
      secondary_[index[i]] = glm::vec3(c.secondary);
      if (o.obj->texture != nullptr) {
        st_[index[i]] = interp(o.st(o.vertex(h.prim, 0)), o.st(o.vertex(h.prim, 1)),
                               o.st(o.vertex(h.prim, 2)), h.u, h.v);
      }
    }
  }

  void shadeGroup(const ObjectData& o, bool back, const PixelHit* hits, const std::uint32_t* index,
                  int n) {
    const bool textured = o.obj->texture != nullptr;
    const Shading shading = s_.shading;
    if (shading != Shading::Phong && g_.anyShadows) {
      shareGroup(o, back, hits, index, n);
      return;
    }
    if (shading != Shading::Phong) {
      const std::vector<glm::vec4>& colors = back ? o.back : o.front;
      const std::vector<glm::vec3>& second = back ? o.backSecondary : o.frontSecondary;
      for (int i = 0; i < n; ++i) {
        const PixelHit& h = hits[index[i]];
        const std::uint32_t a0 = o.attribute(h.prim, 0), a1 = o.attribute(h.prim, 1),
                            a2 = o.attribute(h.prim, 2);
        glm::vec4& c = primary_[index[i]];
        glm::vec3& c2 = secondary_[index[i]];
        if (shading == Shading::Flat) {
          // GL's provoking vertex: the triangle's last (GL 2.1 §2.14.7).
          c = colors[a2];
          c2 = second.empty() ? glm::vec3(0.0f) : second[a2];
        } else {
          c = interp(colors[a0], colors[a1], colors[a2], h.u, h.v);
          c2 = second.empty() ? glm::vec3(0.0f)
                              : interp(second[a0], second[a1], second[a2], h.u, h.v);
        }
        if (textured) {
          st_[index[i]] = interp(o.st(o.vertex(h.prim, 0)), o.st(o.vertex(h.prim, 1)),
                                 o.st(o.vertex(h.prim, 2)), h.u, h.v);
        }
      }
      return;
    }
    // Phong: the rasterizer's per-pixel inputs (perpixel.cpp) — eye position, normal and colour
    // interpolated, the normal renormalized — lit in lanes of shadeBatch.
    float in[10][kBatch];
    float out[8][kBatch];
    for (int i = 0; i < n; ++i) {
      const PixelHit& h = hits[index[i]];
      const std::uint32_t v0 = o.vertex(h.prim, 0), v1 = o.vertex(h.prim, 1),
                          v2 = o.vertex(h.prim, 2);
      const glm::vec3& pEye = points_[index[i]];
      glm::vec3 nrm = interp(o.nEye[o.attribute(h.prim, 0)], o.nEye[o.attribute(h.prim, 1)],
                             o.nEye[o.attribute(h.prim, 2)], h.u, h.v);
      const float len = glm::length(nrm);
      if (len > 0.0f) nrm /= len;
      const glm::vec4 color = interp(o.color(v0), o.color(v1), o.color(v2), h.u, h.v);
      const float values[10] = {pEye.x, pEye.y,  pEye.z,  nrm.x,   nrm.y,
                                nrm.z,  color.r, color.g, color.b, color.a};
      for (int k = 0; k < 10; ++k) in[k][i] = values[k];
      if (textured) st_[index[i]] = interp(o.st(v0), o.st(v1), o.st(v2), h.u, h.v);
    }
    VertexBatch vb{std::size_t(n), in[0], in[1], in[2], in[3], in[4],
                   in[5],          in[6], in[7], in[8], in[9]};
    // Shadows: the visibility planes of the group's hits, one per light.
    const std::size_t lightCount = o.lighting.lights.size();
    if (g_.anyShadows) {
      visPlanes_.resize(lightCount * kBatch);
      visPointers_.resize(lightCount);
      for (std::size_t l = 0; l < lightCount; ++l) {
        float* plane = &visPlanes_[l * kBatch];
        const float* vis = &vis_[l * visCount_];
        for (int i = 0; i < n; ++i) plane[i] = vis[index[i]];
        visPointers_[l] = g_.shadows[l].on ? plane : nullptr;
      }
      vb.visibility = visPointers_.data();
      vb.visibilityScalesAmbient = g_.scalesAmbient;
    }
    ShadedBatch shaded;
    (back ? shaded.back : shaded.front) = {out[0], out[1], out[2], out[3]};
    (back ? shaded.backSecondary : shaded.frontSecondary) = {out[4], out[5], out[6], out[7]};
    if (viewerDirs_ != nullptr) {
      // A reflected or refracted ray's hit is seen from the ray's origin (the mirror's or the
      // glass's point): its viewer is back along the ray, −d̂, whatever GL's viewer model (which
      // places the viewer at the eye, or at infinity along +z, for what the eye sees directly).
      for (int i = 0; i < n; ++i) {
        const glm::vec3 v = -unit(viewerDirs_[index[i]]);
        viewer_[0][i] = v.x, viewer_[1][i] = v.y, viewer_[2][i] = v.z;
      }
      shadeBatchFromViewers(o.lighting, vb, {viewer_[0], viewer_[1], viewer_[2]}, shaded,
                            s_.variant);
    } else {
      shadeBatch(o.lighting, vb, shaded, s_.variant);
    }
    for (int i = 0; i < n; ++i) {
      primary_[index[i]] = {out[0][i], out[1][i], out[2][i], out[3][i]};
      secondary_[index[i]] = {out[4][i], out[5][i], out[6][i]};
    }
  }

  const Frame& f_;
  const Scene& s_;
  const detail::Globals& g_;
  DepthMode mode_ = DepthMode::Nearest;
  bool optics_ = false;                   // some object reflects or refracts, and maxDepth > 0
  std::vector<unsigned char> hasOptics_;  // per object: ObjectOptics::any()
  std::vector<HitRecord> scratch_;
  std::vector<PixelHit> hits_;
  Scratch<glm::vec3> points_;  // per hit of hits_: its eye-space point (pointOf)
  Scratch<float> passes_;      // tracePrimary: per hit 1 where it passes the depth test, else 0
  Scratch<glm::vec3> orgs_, dirs_, nextOrgs_, nextDirs_;
  Scratch<Path> paths_, nextPaths_;
  Scratch<glm::vec4> local_, primary_;
  Scratch<glm::vec3> secondary_;
  Scratch<glm::vec2> st_;
  Scratch<std::uint32_t> order_;
  std::vector<std::size_t> groupStart_;
  // Shadows: visibility per hit and light, the shadow rays of a batch, Phong's planes, shares.
  std::vector<float> vis_, visPlanes_, visOfHit_;
  std::size_t visCount_ = 0;  // the hits vis_ has planes of
  Scratch<glm::vec3> hitN_, hitOrg_;
  std::vector<std::uint32_t> lit_;
  RayStream stream_, shadowStream_;
  // Phong: lightMatters_[(object·2 + back)·lights + l] (lightCanMatter).
  std::vector<unsigned char> lightMatters_;
  // The same per light: mattersByLight_[l·objects·2 + object·2 + back], −1 or 0.
  Scratch<std::int32_t> mattersByLight_;
  // Phong's lit hits for phongRays (litPlanes): point, normal, shadow-ray origin, (object·2 +
  // back) and hit index, per lit_ entry.
  Scratch<float> litP_[3], litN_[3], litO_[3];
  Scratch<std::int32_t> litKey_, litIndex_;
  std::vector<SpotTest> spots_;
  // shadeHits' rays under `secondary` (else null), and Phong's viewer planes for them.
  const glm::vec3* viewerDirs_ = nullptr;
  float viewer_[3][kBatch];
  std::size_t lightCount_ = 0;
  std::vector<const float*> visPointers_;
  // Per shadow ray: the vis_ entry it adds to and its weight.
  Scratch<std::int32_t> slotIndex_;
  Scratch<float> slotWeight_;
  PointShares shares_;
};

float clamp01(float c) {
  return c > 0.0f ? std::min(c, 1.0f) : 0.0f;
}  // NaN: 0
glm::vec4 clamp01(const glm::vec4& c) {
  return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)};
}

glm::u8vec4 toBytes(const glm::vec4& c) {
  return {toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a)};
}

// toBytes of pixels c[0 … n) into out[0 … n), a vector of channels at a time: toUnorm8's
// operations (0 unless c > 0, min(c, 1)·255 rounded by ± 2²³), so the same bytes.
void toBytes(const glm::vec4* c, std::size_t n, glm::u8vec4* out) {
  const DF df;
  const hn::Rebind<std::uint8_t, DF> d8;
  const std::size_t lanes = hn::Lanes(df), count = 4 * n;
  const float* in = &c[0].r;
  std::uint8_t* bytes = &out[0].r;
  const VF one = hn::Set(df, 1.0f), scale = hn::Set(df, 255.0f), shift = hn::Set(df, 8388608.0f);
  std::size_t i = 0;
  for (; i + lanes <= count; i += lanes) {
    const VF v = hn::LoadU(df, in + i);
    const VF x = hn::Mul(hn::Min(v, one), scale);
    const VF r = hn::IfThenElseZero(hn::Gt(v, hn::Zero(df)), hn::Sub(hn::Add(x, shift), shift));
    hn::StoreU(hn::DemoteTo(d8, hn::ConvertTo(DI(), r)), d8, bytes + i);
  }
  for (; i < count; ++i) bytes[i] = toUnorm8(in[i]);
}

float maxDifference(const glm::vec4& a, const glm::vec4& b) {
  const glm::vec4 d = glm::abs(a - b);
  return std::max({d.r, d.g, d.b, d.a});
}

// One pass's tiles: each writes its own pixels of the picture (and of the grid's sums).
struct Tiles {
  const Frame& frame;
  Image& image;
  std::vector<glm::vec4>& sum;
  int gridPasses;

  void tile(Tracer& tracer, Pass pass, int gridIndex, int n, int x0, int y0) {
    const Scene& scene = *frame.scene;
    const int x1 = std::min(x0 + kTile, scene.width), y1 = std::min(y0 + kTile, scene.height);
    const int w = x1 - x0, h = y1 - y0;
    glm::dvec2* pos = tracer.tilePos.data();
    glm::vec4* colour = tracer.tileColour.data();
    auto put = [&](int x, int y, const glm::vec4& c) {
      image.at(x, scene.height - 1 - y) = toBytes(c);
    };
    if (pass == Pass::Centres || pass == Pass::Grid) {
      // Pixel centres, or the centre of cell (i, j) of the pixel's n×n grid.
      const double ox = pass == Pass::Centres ? 0.5 : (double(gridIndex % n) + 0.5) / double(n);
      const double oy = pass == Pass::Centres ? 0.5 : (double(gridIndex / n) + 0.5) / double(n);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) pos[y * w + x] = {double(x0 + x) + ox, double(y0 + y) + oy};
      }
      tracer.samples(pos, std::size_t(w * h), colour);
      if (pass == Pass::Centres) {
        for (int y = 0; y < h; ++y) {
          toBytes(colour + y * w, std::size_t(w), &image.at(x0, scene.height - 1 - (y0 + y)));
        }
        return;
      }
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const glm::vec4& c = colour[y * w + x];
          glm::vec4& total =
              sum[std::size_t(y0 + y) * std::size_t(scene.width) + std::size_t(x0 + x)];
          total += clamp01(c);
          put(x0 + x, y0 + y, total / float(gridPasses + 1));
        }
      }
      return;
    }
    // Whitted's adaptive subdivision: the pixel's corners first; a square whose corners differ
    // by more than the threshold (any channel) is split in four, down to adaptiveDepth levels;
    // a square's colour is its corners' mean, a pixel's the mean of its squares.
    const int cw = w + 1;
    std::vector<glm::dvec2> corners(std::size_t(cw * (h + 1)));
    std::vector<glm::vec4> cornerColour(corners.size());
    for (int y = 0; y <= h; ++y) {
      for (int x = 0; x <= w; ++x)
        corners[std::size_t(y * cw + x)] = {double(x0 + x), double(y0 + y)};
    }
    tracer.samples(corners.data(), corners.size(), cornerColour.data());
    for (auto& c : cornerColour) c = clamp01(c);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const glm::vec4 c00 = cornerColour[std::size_t(y * cw + x)],
                        c10 = cornerColour[std::size_t(y * cw + x + 1)],
                        c01 = cornerColour[std::size_t((y + 1) * cw + x)],
                        c11 = cornerColour[std::size_t((y + 1) * cw + x + 1)];
        put(x0 + x, y0 + y,
            subdivide(tracer, glm::dvec2(x0 + x, y0 + y), 1.0, c00, c10, c01, c11, 0));
      }
    }
  }

  glm::vec4 subdivide(Tracer& tracer, glm::dvec2 p, double size, const glm::vec4& c00,
                      const glm::vec4& c10, const glm::vec4& c01, const glm::vec4& c11,
                      int depth) const {
    const glm::vec4 mean = (c00 + c10 + c01 + c11) * 0.25f;
    const float spread =
        std::max({maxDifference(c00, c10), maxDifference(c00, c01), maxDifference(c00, c11),
                  maxDifference(c10, c01), maxDifference(c10, c11), maxDifference(c01, c11)});
    if (depth >= frame.globals.adaptiveDepth || spread <= frame.globals.threshold) return mean;
    const double hs = size * 0.5;
    // The square's centre and its four edge midpoints.
    const glm::dvec2 pos[5] = {p + glm::dvec2(hs, hs), p + glm::dvec2(hs, 0.0),
                               p + glm::dvec2(0.0, hs), p + glm::dvec2(size, hs),
                               p + glm::dvec2(hs, size)};
    glm::vec4 c[5];
    tracer.samples(pos, 5, c);
    for (glm::vec4& x : c) x = clamp01(x);
    const glm::vec4 &m = c[0], &bottom = c[1], &left = c[2], &right = c[3], &top = c[4];
    return (subdivide(tracer, p, hs, c00, bottom, left, m, depth + 1) +
            subdivide(tracer, p + glm::dvec2(hs, 0.0), hs, bottom, c10, m, right, depth + 1) +
            subdivide(tracer, p + glm::dvec2(0.0, hs), hs, left, m, c01, top, depth + 1) +
            subdivide(tracer, p + glm::dvec2(hs, hs), hs, m, right, top, c11, depth + 1)) *
           0.25f;
  }
};

}  // namespace

RayCounts TraceTiles(const TileJob& job) {
  const Frame& frame = *job.frame;
  const Scene& scene = *frame.scene;
  const int tilesX = (scene.width + kTile - 1) / kTile;
  const int tilesY = (scene.height + kTile - 1) / kTile;
  const int n = std::max(1, frame.globals.samples);
  Tiles tiles{frame, *job.image, *job.sum, job.gridPasses};
  // One Tracer per thread, its scratch buffers reused from tile to tile.
  tbb::enumerable_thread_specific<Tracer> tracers([&] { return Tracer(frame); });
  job.arena->execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY, 1),
                      [&](const tbb::blocked_range<int>& r) {
                        Tracer& tracer = tracers.local();
                        for (int i = r.begin(); i < r.end(); ++i) {
                          const int x0 = (i % tilesX) * kTile, y0 = (i / tilesX) * kTile;
                          tiles.tile(tracer, job.pass, job.gridIndex, n, x0, y0);
                        }
                      });
  });
  RayCounts counts;
  for (const Tracer& tracer : tracers) {
    counts.primary += tracer.primaryRays;
    counts.secondary += tracer.secondaryRays;
    counts.shadow += tracer.shadowRays;
  }
  return counts;
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::trace::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::trace {
namespace detail {

HWY_EXPORT(TraceTiles);

RayCounts traceTiles(const TileJob& job) {
  return HWY_DYNAMIC_DISPATCH(TraceTiles)(job);
}

}  // namespace detail

namespace {

using detail::Frame;
using detail::Pass;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

double TraceStats::raysPerSecond() const {
  const double rays = double(primaryRays + shadowRays + secondaryRays);
  return traceSeconds > 0.0 ? rays / traceSeconds : 0.0;
}

struct Renderer::Impl {
  explicit Impl(const TraceOptions& o)
      : options(o),
        arena(o.threads > 0 ? std::min(o.threads, tbb::info::default_concurrency())
                            : tbb::task_arena::automatic) {}

  TraceOptions options;
  tbb::task_arena arena;
  detail::Device device;
  Frame frame;
  Image image{1, 1};
  // Antialiasing: the sum of the clamped colours of the grid passes done, per pixel (window
  // rows, bottom first), and how many; the next pass.
  std::vector<glm::vec4> sum;
  int gridPasses = 0;
  int nextPass = 0;  // 0: pixel centres; 1 … n²: grid position pass − 1; n² + 1: done
  bool adaptiveDone = false;

  int gridSize() const { return std::max(1, frame.globals.samples); }
  bool antialiased() const { return frame.globals.adaptive || gridSize() > 1; }
  bool converged() const {
    if (nextPass == 0) return false;
    if (!antialiased()) return true;
    return frame.globals.adaptive ? adaptiveDone : nextPass > gridSize() * gridSize();
  }

  void start(const Scene& scene, TraceStats& st) {
    validateScene(scene);
    const Clock::time_point t = Clock::now();
    frame.build(device, scene);
    st.buildSeconds = secondsSince(t);
    st.bvhReused = frame.bvhReused;
    if (image.width() != scene.width || image.height() != scene.height) {
      image = Image::unset(scene.width, scene.height);  // every pass writes every pixel
    }
    sum.clear();  // allocated by the first grid pass
    gridPasses = 0;
    nextPass = 0;
    adaptiveDone = false;
  }

  // One pass over every tile (on the arena's threads; tiles write disjoint pixels).
  void run(Pass pass, int gridIndex, TraceStats& st) {
    const Clock::time_point t = Clock::now();
    const detail::RayCounts rays =
        detail::traceTiles({&frame, &arena, &image, &sum, gridPasses, pass, gridIndex});
    device.check("tracing");
    st.traceSeconds += secondsSince(t);
    st.primaryRays += rays.primary;
    st.secondaryRays += rays.secondary;
    st.shadowRays += rays.shadow;
  }

  // The next pass; false when converged (nothing done).
  bool step(TraceStats& st, bool skipCentres) {
    if (converged()) return false;
    if (nextPass == 0) {
      nextPass = 1;
      if (!skipCentres || !antialiased()) {
        run(Pass::Centres, 0, st);
        return true;
      }
    }
    if (frame.globals.adaptive) {
      run(Pass::Adaptive, 0, st);
      adaptiveDone = true;
      return true;
    }
    if (sum.empty()) {
      sum.assign(std::size_t(frame.scene->width) * std::size_t(frame.scene->height),
                 glm::vec4(0.0f));
    }
    run(Pass::Grid, nextPass - 1, st);
    ++gridPasses;
    ++nextPass;
    return true;
  }
};

Renderer::Renderer(const TraceOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

const Image& Renderer::render(const Scene& scene, TraceStats* stats) {
  TraceStats st;
  impl_->start(scene, st);
  impl_->step(st, false);
  if (stats != nullptr) *stats = st;
  return impl_->image;
}

bool Renderer::refine(TraceStats* stats) {
  TraceStats st;
  const bool did = impl_->frame.scene != nullptr && impl_->step(st, false);
  if (stats != nullptr) *stats = st;
  return did;
}

bool Renderer::converged() const {
  return impl_->frame.scene == nullptr || impl_->converged();
}

const Image& Renderer::image() const {
  return impl_->image;
}

Image render(const Scene& scene, const TraceOptions& options, TraceStats* stats) {
  Renderer renderer(options);
  TraceStats st;
  Renderer::Impl& impl = *renderer.impl_;
  impl.start(scene, st);
  while (impl.step(st, true)) {
  }
  if (stats != nullptr) *stats = st;
  return std::move(impl.image);
}

}  // namespace lightlab::trace
#endif  // HWY_ONCE
