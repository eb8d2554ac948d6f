#include "lightlab/trace/trace.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "lightlab/lighting/shade.h"
#include "lightlab/raster/texture.h"
#include "lightlab/trace/frame.h"

namespace lightlab::trace {
namespace {

using detail::Frame;
using detail::ObjectData;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Pixels per tile side: a tile is one task, its rays go in packets of 8 along its rows.
constexpr int kTile = 16;
constexpr int kPacket = 8;
constexpr int kTilePixels = kTile * kTile;
// The depth test in draw order keeps this many hits per ray (the nearest ones Embree finds).
constexpr int kMaxHits = 64;

// GL 2.1 §2.14.9: clamp, then round to nearest (ties to even, as the framebuffer's conversion).
std::uint8_t toUnorm8(float c) {
  if (!(c > 0.0f)) return 0;  // also NaN, as the rasterizer's conversion gives
  return static_cast<std::uint8_t>(std::lrint(std::min(c, 1.0f) * 255.0f));
}

bool depthPasses(DepthFunc f, float z, float stored) {
  switch (f) {
    case DepthFunc::Never:
      return false;
    case DepthFunc::Less:
      return z < stored;
    case DepthFunc::Equal:
      return z == stored;
    case DepthFunc::LessEqual:
      return z <= stored;
    case DepthFunc::Greater:
      return z > stored;
    case DepthFunc::NotEqual:
      return z != stored;
    case DepthFunc::GreaterEqual:
      return z >= stored;
    case DepthFunc::Always:
      return true;
  }
  return true;
}

// a0 + (a1 − a0)·b1 + (a2 − a0)·b2, in the rasterizer's order (Fragments::interp): b1, b2 are
// Embree's u, v — barycentrics on the eye-space triangle, which are exactly the
// perspective-correct weights the rasterizer interpolates with (GL 2.1 eq. 3.7).
template <class T>
T interp(const T& a0, const T& a1, const T& a2, float b1, float b2) {
  T r = a0;
  r = r + (a1 - a0) * b1;
  r = r + (a2 - a0) * b2;
  return r;
}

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
      if (c.hits->size() < std::size_t(kMaxHits)) {
        c.hits->push_back(
            {object, prim, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i)});
      }
      args->valid[i] = 0;
    }
  }
}

// One pixel's visible surface.
struct PixelHit {
  int object = -1;  // -1: the clear colour
  unsigned prim = 0;
  float u = 0.0f, v = 0.0f;
  bool back = false;  // lit and coloured as the back side (two-sided lighting)
};

class Tracer {
 public:
  Tracer(const Frame& frame, Image& image) : f_(frame), s_(*frame.scene), image_(image) {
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
    const glm::vec4& c = s_.clearColor;
    clear_ = {toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a)};
  }

  DepthMode mode() const { return mode_; }

  // Traces and shades the tile whose lower-left window pixel is (x0, y0); returns its rays.
  std::uint64_t tile(int x0, int y0) {
    const int x1 = std::min(x0 + kTile, s_.width), y1 = std::min(y0 + kTile, s_.height);
    PixelHit hits[kTilePixels];
    std::uint64_t rays = 0;
    if (mode_ != DepthMode::Nothing) {
      for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; x += kPacket) {
          const int n = std::min(kPacket, x1 - x);
          rays += std::uint64_t(n);
          tracePrimary(x, y, n, &hits[(y - y0) * kTile + (x - x0)]);
        }
      }
    }
    shadeTile(x0, y0, x1, y1, hits);
    return rays;
  }

 private:
  RayContext context(std::vector<HitRecord>* collect) const {
    RayContext c;
    rtcInitIntersectContext(&c);
    c.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    const bool filter = s_.raster.cull != CullMode::None || collect != nullptr;
    c.filter = filter ? &contextFilter : nullptr;
    c.frame = &f_;
    c.cull = s_.raster.cull;
    c.frontFace = s_.raster.frontFace;
    c.hits = collect;
    return c;
  }

  // Window depth of a hit (GL 2.1 §2.11.1: z_w = n + (f − n)·(z_ndc + 1)/2).
  float windowDepth(const ObjectData& o, unsigned prim, float u, float v) const {
    const glm::vec3 p = interp(o.pEye[o.vertex(prim, 0)], o.pEye[o.vertex(prim, 1)],
                               o.pEye[o.vertex(prim, 2)], u, v);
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

  // Primary rays for window pixels (x … x + n − 1, y), one packet.
  void tracePrimary(int x, int y, int n, PixelHit* out) {
    const float clearDepth = s_.raster.clearDepth;
    if (mode_ == DepthMode::DrawOrder) {
      std::vector<HitRecord>& list = scratch_;
      for (int k = 0; k < n; ++k) {
        glm::vec3 org, dir;
        f_.camera.ray(double(x + k) + 0.5, double(y) + 0.5, org, dir);
        RTCRayHit rh{};
        rh.ray.org_x = org.x, rh.ray.org_y = org.y, rh.ray.org_z = org.z;
        rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = 1.0f;
        rh.ray.mask = ~0u;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        list.clear();
        RayContext c = context(&list);
        rtcIntersect1(f_.rtc, &c, &rh);
        // GL draws object after object, each triangle in index order; a fragment replaces the
        // pixel when it passes the depth test against what is stored (no test: the last wins).
        std::sort(list.begin(), list.end(), [](const HitRecord& a, const HitRecord& b) {
          return a.object != b.object ? a.object < b.object : a.prim < b.prim;
        });
        float stored = clearDepth;
        const HitRecord* winner = nullptr;
        for (const HitRecord& r : list) {
          const float z = windowDepth(f_.objects[r.object], r.prim, r.u, r.v);
          if (s_.raster.depthTest && !depthPasses(s_.raster.depthFunc, z, stored)) continue;
          winner = &r;
          stored = z;
        }
        if (winner != nullptr)
          resolve(out[k], winner->object, winner->prim, winner->u, winner->v, dir);
      }
      return;
    }
    alignas(32) RTCRayHit8 rh;
    alignas(32) int valid[kPacket];
    glm::vec3 dirs[kPacket];
    for (int k = 0; k < kPacket; ++k) {
      valid[k] = k < n ? -1 : 0;
      glm::vec3 org(0.0f), dir(0.0f, 0.0f, -1.0f);
      if (k < n) f_.camera.ray(double(x + k) + 0.5, double(y) + 0.5, org, dir);
      dirs[k] = dir;
      rh.ray.org_x[k] = org.x, rh.ray.org_y[k] = org.y, rh.ray.org_z[k] = org.z;
      rh.ray.dir_x[k] = dir.x, rh.ray.dir_y[k] = dir.y, rh.ray.dir_z[k] = dir.z;
      rh.ray.tnear[k] = 0.0f;
      rh.ray.tfar[k] = 1.0f;
      rh.ray.time[k] = 0.0f;
      rh.ray.mask[k] = ~0u;
      rh.ray.id[k] = unsigned(k);
      rh.ray.flags[k] = 0;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    RayContext c = context(nullptr);
    rtcIntersect8(valid, f_.rtc, &c, &rh);
    for (int k = 0; k < n; ++k) {
      if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
      const unsigned object = rh.hit.geomID[k], prim = rh.hit.primID[k];
      const float u = rh.hit.u[k], v = rh.hit.v[k];
      if (!depthPasses(s_.raster.depthFunc, windowDepth(f_.objects[object], prim, u, v),
                       clearDepth)) {
        continue;
      }
      resolve(out[k], object, prim, u, v, dirs[k]);
    }
  }

  // The colours of the tile's hits: the lighting core per hit (Phong) in batches of one
  // object and side, or the lit vertex colours; then texturing, the colour sum and 8 bits.
  void shadeTile(int x0, int y0, int x1, int y1, const PixelHit* hits) {
    glm::vec4 primary[kTilePixels];
    glm::vec3 secondary[kTilePixels];
    glm::vec2 st[kTilePixels];
    // Pixels with a hit, grouped by (object, side): the batches of shadeBatch.
    std::uint32_t order[kTilePixels];
    int count = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const int p = (y - y0) * kTile + (x - x0);
        if (hits[p].object >= 0) order[count++] = std::uint32_t(p);
      }
    }
    std::stable_sort(order, order + count, [&](std::uint32_t a, std::uint32_t b) {
      const PixelHit &ha = hits[a], &hb = hits[b];
      return ha.object != hb.object ? ha.object < hb.object : ha.back < hb.back;
    });
    for (int first = 0; first < count;) {
      int last = first + 1;
      const PixelHit& h0 = hits[order[first]];
      while (last < count && hits[order[last]].object == h0.object &&
             hits[order[last]].back == h0.back) {
        ++last;
      }
      shadeGroup(f_.objects[std::size_t(h0.object)], h0.back, hits, order + first, last - first,
                 primary, secondary, st);
      first = last;
    }
    const bool colorSum = s_.lighting.model.colorControl == ColorControl::SeparateSpecularColor;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const int p = (y - y0) * kTile + (x - x0);
        glm::u8vec4& out = image_.at(x, s_.height - 1 - y);
        const PixelHit& h = hits[p];
        if (h.object < 0) {
          out = clear_;
          continue;
        }
        const Object& obj = *f_.objects[std::size_t(h.object)].obj;
        glm::vec4 c = primary[p];
        // GL 2.1 §3.9: texturing combines with the primary colour, the colour sum adds the
        // secondary one after it.
        if (obj.texture)
          c = raster::applyTexEnv(obj.texEnv, c, raster::sampleTexture(*obj.texture, st[p]));
        if (colorSum) c += glm::vec4(secondary[p], 0.0f);
        out = {toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a)};
      }
    }
  }

  void shadeGroup(const ObjectData& o, bool back, const PixelHit* hits, const std::uint32_t* pixels,
                  int n, glm::vec4* primary, glm::vec3* secondary, glm::vec2* st) {
    const bool textured = o.obj->texture != nullptr;
    const Shading shading = s_.shading;
    if (shading != Shading::Phong) {
      const std::vector<glm::vec4>& colors = back ? o.back : o.front;
      const std::vector<glm::vec3>& second = back ? o.backSecondary : o.frontSecondary;
      for (int i = 0; i < n; ++i) {
        const PixelHit& h = hits[pixels[i]];
        const std::uint32_t a0 = o.attribute(h.prim, 0), a1 = o.attribute(h.prim, 1),
                            a2 = o.attribute(h.prim, 2);
        glm::vec4& c = primary[pixels[i]];
        glm::vec3& c2 = secondary[pixels[i]];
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
          st[pixels[i]] = interp(o.st(o.vertex(h.prim, 0)), o.st(o.vertex(h.prim, 1)),
                                 o.st(o.vertex(h.prim, 2)), h.u, h.v);
        }
      }
      return;
    }
    // Phong: the rasterizer's per-pixel inputs (perpixel.cpp) — eye position, normal and colour
    // interpolated, the normal renormalized — lit in lanes of shadeBatch.
    constexpr int kBatch = kTilePixels;
    float in[10][kBatch];
    float out[8][kBatch];
    for (int i = 0; i < n; ++i) {
      const PixelHit& h = hits[pixels[i]];
      const std::uint32_t v0 = o.vertex(h.prim, 0), v1 = o.vertex(h.prim, 1),
                          v2 = o.vertex(h.prim, 2);
      const glm::vec3 pEye = interp(o.pEye[v0], o.pEye[v1], o.pEye[v2], h.u, h.v);
      glm::vec3 nrm = interp(o.nEye[o.attribute(h.prim, 0)], o.nEye[o.attribute(h.prim, 1)],
                             o.nEye[o.attribute(h.prim, 2)], h.u, h.v);
      const float len = glm::length(nrm);
      if (len > 0.0f) nrm /= len;
      const glm::vec4 color = interp(o.color(v0), o.color(v1), o.color(v2), h.u, h.v);
      const float values[10] = {pEye.x, pEye.y,  pEye.z,  nrm.x,   nrm.y,
                                nrm.z,  color.r, color.g, color.b, color.a};
      for (int k = 0; k < 10; ++k) in[k][i] = values[k];
      if (textured) st[pixels[i]] = interp(o.st(v0), o.st(v1), o.st(v2), h.u, h.v);
    }
    const VertexBatch vb{std::size_t(n), in[0], in[1], in[2], in[3], in[4],
                         in[5],          in[6], in[7], in[8], in[9]};
    ShadedBatch shaded;
    (back ? shaded.back : shaded.front) = {out[0], out[1], out[2], out[3]};
    (back ? shaded.backSecondary : shaded.frontSecondary) = {out[4], out[5], out[6], out[7]};
    shadeBatch(o.lighting, vb, shaded, s_.variant);
    for (int i = 0; i < n; ++i) {
      primary[pixels[i]] = {out[0][i], out[1][i], out[2][i], out[3][i]};
      secondary[pixels[i]] = {out[4][i], out[5][i], out[6][i]};
    }
  }

  const Frame& f_;
  const Scene& s_;
  Image& image_;
  DepthMode mode_ = DepthMode::Nearest;
  glm::u8vec4 clear_{0};
  std::vector<HitRecord> scratch_;
};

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

  const Image& render(const Scene& scene, TraceStats* stats) {
    validateScene(scene);
    TraceStats st;
    const Clock::time_point start = Clock::now();
    frame.build(device, scene);
    st.buildSeconds = secondsSince(start);
    if (image.width() != scene.width || image.height() != scene.height) {
      image = Image(scene.width, scene.height);
    }
    const Clock::time_point traceStart = Clock::now();
    const int tilesX = (scene.width + kTile - 1) / kTile;
    const int tilesY = (scene.height + kTile - 1) / kTile;
    std::atomic<std::uint64_t> primary{0};
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY, 1),
                        [&](const tbb::blocked_range<int>& r) {
                          Tracer tracer(frame, image);
                          std::uint64_t rays = 0;
                          for (int t = r.begin(); t < r.end(); ++t) {
                            rays += tracer.tile((t % tilesX) * kTile, (t / tilesX) * kTile);
                          }
                          primary.fetch_add(rays, std::memory_order_relaxed);
                        });
    });
    device.check("tracing");
    st.traceSeconds = secondsSince(traceStart);
    st.primaryRays = primary.load();
    if (stats != nullptr) *stats = st;
    return image;
  }
};

Renderer::Renderer(const TraceOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

const Image& Renderer::render(const Scene& scene, TraceStats* stats) {
  return impl_->render(scene, stats);
}

Image render(const Scene& scene, const TraceOptions& options, TraceStats* stats) {
  Renderer renderer(options);
  return renderer.render(scene, stats);
}

}  // namespace lightlab::trace
