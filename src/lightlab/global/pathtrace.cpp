#include "lightlab/global/pathtrace.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "lightlab/global/sampling.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/raster/texture.h"
#include "lightlab/scene/camera_rays.h"

namespace lightlab::global {

void checkPathTraceSettings(const PathTraceSettings& s) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("pathtrace: " + what); };
  if (s.samples < 1 || s.samples > (1 << 20)) {
    bad("samples = " + std::to_string(s.samples) + " is invalid: expected [1, 1048576]");
  }
  if (s.maxDepth < 1 || s.maxDepth > 64) {
    bad("max_depth = " + std::to_string(s.maxDepth) + " is invalid: expected [1, 64]");
  }
  if (s.rouletteDepth < 1 || s.rouletteDepth > 64) {
    bad("roulette_depth = " + std::to_string(s.rouletteDepth) + " is invalid: expected [1, 64]");
  }
  if (s.seed < 0) bad("seed = " + std::to_string(s.seed) + " is invalid: expected [0, 2^31 - 1]");
}

namespace {

constexpr int kTile = 16;
constexpr int kWaveSamples = 4;  // a tile's paths traced together: kTile² × this

float maxAbs(const glm::vec3& p) {
  return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}
float mean(const glm::vec3& c) {
  return (c.r + c.g + c.b) / 3.0f;
}
float maxOf(const glm::vec3& c) {
  return std::max({c.r, c.g, c.b});
}

// A surface point's scattering: Lambert ρ/π + the normalised Blinn-Phong lobe
// s·(e + 8)/(8π)·(n·h)^e (OpenGL's specular term, its half vector and exponent) + the ray
// tracer's mirror k_r and glass k_t (Schlick's Fresnel as trace/ applies it).
struct Surface {
  glm::vec3 rho{0.0f}, spec{0.0f};
  float shininess = 0.0f;
  glm::vec3 kr{0.0f}, kt{0.0f};
  glm::vec3 reflected{0.0f}, refracted{0.0f};
  // Lobe choice: non-delta (diffuse or specular), mirror, glass.
  float pNonDelta = 0.0f, pMirror = 0.0f, pGlass = 0.0f;
  float pDiffuse = 1.0f;  // within the non-delta lobes
  bool nonDelta() const { return pNonDelta > 0.0f; }

  // f(wo, wi) of the non-delta lobes; n the shading normal on wo's side, wi above it.
  glm::vec3 eval(const glm::vec3& n, const glm::vec3& wo, const glm::vec3& wi) const {
    glm::vec3 f = rho * (1.0f / kPi);
    if (spec != glm::vec3(0.0f)) {
      const glm::vec3 h = glm::normalize(wo + wi);
      const float nh = std::max(glm::dot(n, h), 0.0f);
      f += spec * ((shininess + 8.0f) / (8.0f * kPi) * std::pow(nh, shininess));
    }
    return f;
  }
  // The density per solid angle with which sample() draws wi through the non-delta lobes
  // (including the lobe choice).
  float pdf(const glm::vec3& n, const glm::vec3& wo, const glm::vec3& wi) const {
    const float cosI = glm::dot(n, wi);
    if (!(cosI > 0.0f) || !nonDelta()) return 0.0f;
    float p = pDiffuse * cosI * (1.0f / kPi);
    if (pDiffuse < 1.0f) {
      const glm::vec3 h = glm::normalize(wo + wi);
      const float nh = std::max(glm::dot(n, h), 0.0f), oh = glm::dot(wo, h);
      if (oh > 0.0f) {
        p += (1.0f - pDiffuse) * (shininess + 1.0f) / (2.0f * kPi) * std::pow(nh, shininess) /
             (4.0f * oh);
      }
    }
    return pNonDelta * p;
  }
};

// One object in eye space with what its surface does to light.
struct ObjectData {
  std::vector<glm::vec3> p;  // per vertex, eye space
  std::vector<glm::vec3> n;  // per vertex, eye space (GL's normal matrix), not normalised
  std::vector<std::uint32_t> indices;
  std::vector<glm::vec3> faceNormal;  // per triangle: unit, counter-clockwise; 0 if degenerate
  bool smooth = true;                 // interpolated normals (Gouraud, Phong); else the face normal
  // The material after colour material: per vertex where it tracks the mesh's colours (then
  // vertexDiffuse / vertexSpecular hold one per vertex), else these.
  glm::vec3 diffuse{0.0f}, specular{0.0f};
  std::vector<glm::vec3> vertexDiffuse, vertexSpecular;
  float shininess = 0.0f;
  Optics optics;
  // The texture (with texture coordinates) applied to the diffuse reflectance by its texture
  // environment, as the rasterizer applies it to the lit colour.
  std::shared_ptr<const Texture> texture;
  TexEnvMode texEnv = TexEnvMode::Modulate;
  std::vector<glm::vec2> st;
  // Where nothing varies over the surface (no per-vertex material, no texture, no mirror or
  // glass), its scattering, made once.
  bool uniform = false;
  Surface uniformSurface;
};

class Tracer;

}  // namespace

struct PathTracer::Impl {
  PathTraceSettings settings;
  PathTraceOptions options;
  int width = 0, height = 0;
  glm::vec3 clear{0.0f};
  FrontFace frontFace = FrontFace::CounterClockwise;
  CameraRays camera;
  std::vector<ObjectData> objects;
  Emitters emitters;
  RTCDevice device = nullptr;
  RTCScene rtc = nullptr;
  std::vector<glm::dvec3> sums;
  int samples = 0;
  PathTraceStats stats;

  ~Impl() {
    if (rtc != nullptr) rtcReleaseScene(rtc);
    if (device != nullptr) rtcReleaseDevice(device);
  }
  void build(const Scene& scene);
  Surface surface(const ObjectData& o, std::uint32_t prim, float u, float v, const glm::vec3& d,
                  const glm::vec3& ns, bool entering) const;
};

void PathTracer::Impl::build(const Scene& scene) {
  width = scene.width;
  height = scene.height;
  clear = glm::vec3(scene.clearColor);
  frontFace = scene.raster.frontFace;
  camera.width = width;
  camera.height = height;
  camera.setProjection(scene.camera.clipFromView(float(width) / float(height)));
  emitters = Emitters(scene);

  device = rtcNewDevice(nullptr);
  if (device == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
  rtc = rtcNewScene(device);
  rtcSetSceneFlags(rtc, RTC_SCENE_FLAG_ROBUST);
  LightingState lit = scene.lighting;
  objects.resize(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& so = scene.objects[i];
    const Mesh& mesh = *so.mesh;
    ObjectData& o = objects[i];
    const glm::mat4 eyeFromObject = scene.camera.viewFromWorld * so.worldFromObject;
    const glm::mat3 normalEye = glm::transpose(glm::inverse(glm::mat3(eyeFromObject)));
    o.p.resize(mesh.positions.size());
    o.n.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec4 e = eyeFromObject * glm::vec4(mesh.positions[v], 1.0f);
      o.p[v] = glm::vec3(e) / e.w;
      o.n[v] = normalEye * mesh.normals[v];
    }
    o.indices = mesh.indices;
    o.faceNormal.resize(mesh.indices.size() / 3);
    for (std::size_t t = 0; t < o.faceNormal.size(); ++t) {
      const glm::vec3 a = o.p[mesh.indices[3 * t]], b = o.p[mesh.indices[3 * t + 1]],
                      c = o.p[mesh.indices[3 * t + 2]];
      const glm::vec3 n = glm::cross(b - a, c - a);
      const float len = glm::length(n);
      o.faceNormal[t] = len > 0.0f ? n / len : glm::vec3(0.0f);
    }
    o.smooth = scene.shading == Shading::Gouraud || scene.shading == Shading::Phong;
    lit.front = so.front;
    lit.colorMaterial = so.colorMaterial;
    auto clamp01 = [](const glm::vec4& c) { return glm::clamp(glm::vec3(c), 0.0f, 1.0f); };
    const MaterialColors m = effectiveMaterial(lit, Face::Front, so.color);
    o.diffuse = clamp01(m.diffuse);
    o.specular = clamp01(m.specular);
    o.shininess = m.shininess;
    if (so.colorMaterial.enabled && !mesh.colors.empty()) {
      o.vertexDiffuse.resize(mesh.colors.size());
      o.vertexSpecular.resize(mesh.colors.size());
      for (std::size_t v = 0; v < mesh.colors.size(); ++v) {
        const MaterialColors mv = effectiveMaterial(lit, Face::Front, mesh.colors[v]);
        o.vertexDiffuse[v] = clamp01(mv.diffuse);
        o.vertexSpecular[v] = clamp01(mv.specular);
      }
    }
    o.optics = so.optics;
    if (so.texture != nullptr && mesh.texcoords.size() == mesh.positions.size()) {
      o.texture = so.texture;
      o.texEnv = so.texEnv;
      o.st = mesh.texcoords;
    }
    if (o.vertexDiffuse.empty() && o.texture == nullptr &&
        o.optics.reflectance == glm::vec3(0.0f) && o.optics.transmittance == glm::vec3(0.0f)) {
      o.uniformSurface = surface(o, 0, 0.0f, 0.0f, glm::vec3(0.0f, 0.0f, -1.0f),
                                 glm::vec3(0.0f, 0.0f, 1.0f), true);
      o.uniform = true;
    }
    if (mesh.indices.empty()) continue;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), o.p.size()));
    auto* idx = static_cast<std::uint32_t*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(std::uint32_t), mesh.indices.size() / 3));
    if (vertices == nullptr || idx == nullptr) {
      rtcReleaseGeometry(g);
      throw std::runtime_error("Embree: rtcSetNewGeometryBuffer failed");
    }
    for (std::size_t v = 0; v < o.p.size(); ++v) {
      vertices[3 * v] = o.p[v].x;
      vertices[3 * v + 1] = o.p[v].y;
      vertices[3 * v + 2] = o.p[v].z;
    }
    std::copy(mesh.indices.begin(), mesh.indices.end(), idx);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(rtc, g, unsigned(i));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(rtc);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) {
    throw std::runtime_error("Embree: building the path tracer's scene failed");
  }
}

// The scattering at barycentric (u, v) of triangle prim, for a ray along unit d; ns the shading
// normal on the ray's side; entering: the ray meets the outside (front) of a glass.
Surface PathTracer::Impl::surface(const ObjectData& o, std::uint32_t prim, float u, float v,
                                  const glm::vec3& d, const glm::vec3& ns, bool entering) const {
  if (o.uniform) return o.uniformSurface;
  Surface s;
  if (o.vertexDiffuse.empty()) {
    s.rho = o.diffuse;
    s.spec = o.specular;
  } else {
    const std::uint32_t* t = &o.indices[3 * std::size_t(prim)];
    const float w0 = 1.0f - u - v;
    s.rho = o.vertexDiffuse[t[0]] * w0 + o.vertexDiffuse[t[1]] * u + o.vertexDiffuse[t[2]] * v;
    s.spec = o.vertexSpecular[t[0]] * w0 + o.vertexSpecular[t[1]] * u + o.vertexSpecular[t[2]] * v;
  }
  if (o.texture != nullptr) {
    const std::uint32_t* t = &o.indices[3 * std::size_t(prim)];
    const glm::vec2 st = o.st[t[0]] * (1.0f - u - v) + o.st[t[1]] * u + o.st[t[2]] * v;
    const glm::vec4 c = raster::applyTexEnv(o.texEnv, glm::vec4(s.rho, 1.0f),
                                            raster::sampleTexture(*o.texture, st));
    s.rho = glm::clamp(glm::vec3(c), 0.0f, 1.0f);
  }
  s.shininess = o.shininess;
  const Optics& op = o.optics;
  if (op.reflectance != glm::vec3(0.0f) || op.transmittance != glm::vec3(0.0f)) {
    // As trace/ (docs/global.md "The equation"): Snell with η = n1/n2, Schlick's F on the side
    // of the lower index, total internal reflection sending k_t along the reflected ray.
    const float n1 = entering ? 1.0f : op.ior, n2 = entering ? op.ior : 1.0f;
    const float eta = n1 / n2;
    const float cosI = std::min(1.0f, -glm::dot(ns, d));
    const float k = 1.0f - eta * eta * (1.0f - cosI * cosI);
    const bool total = k < 0.0f;
    s.kr = op.reflectance;
    s.kt = op.transmittance;
    if (op.fresnel) {
      const float f0 = (n1 - n2) / (n1 + n2) * ((n1 - n2) / (n1 + n2));
      const float c = n1 <= n2 ? cosI : std::sqrt(std::max(k, 0.0f));
      const float fr = total ? 1.0f : f0 + (1.0f - f0) * std::pow(1.0f - c, 5.0f);
      s.kr *= fr;
      s.kt *= 1.0f - fr;
    }
    if (total) s.kr += op.transmittance, s.kt = glm::vec3(0.0f);
    s.reflected = glm::normalize(d + 2.0f * cosI * ns);
    if (!total) s.refracted = glm::normalize(eta * d + (eta * cosI - std::sqrt(k)) * ns);
  }
  const float wd = mean(s.rho), ws = mean(s.spec), wr = mean(s.kr), wt = mean(s.kt);
  const float total = wd + ws + wr + wt;
  if (total > 0.0f) {
    s.pNonDelta = (wd + ws) / total;
    s.pMirror = wr / total;
    s.pGlass = wt / total;
    s.pDiffuse = wd + ws > 0.0f ? wd / (wd + ws) : 1.0f;
  }
  return s;
}

namespace {

// One thread's paths, traced as a wave: every path of a tile for a few samples advances one
// vertex at a time, and each step's rays go to Embree as one stream (rtcIntersect1M, coherent,
// for the camera's rays and for the bounces sorted by octant and object; rtcOccluded1M, which
// sorts by octant itself, for the shadow rays). A path's arithmetic is the same as one path
// traced alone, in the same order: its emission at vertex k, then its light samples at k (once
// their shadow rays are answered), then vertex k + 1.
class Tracer {
 public:
  explicit Tracer(const PathTracer::Impl& f) : f_(f) {
    rtcInitIntersectContext(&incoherent_);
    incoherent_.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    rtcInitIntersectContext(&coherent_);
    coherent_.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  }
  std::uint64_t cameraRays = 0, bounceRays = 0, shadowRays = 0;

  /// Samples [k0, k1) of every pixel of the tile [x0, x1) × [y0, y1), added to sums (row-major,
  /// the picture's width) sample by sample.
  void traceTile(int x0, int x1, int y0, int y1, int k0, int k1, glm::dvec3* sums);
  /// The camera's rays of the tile [x0, x1) × [y0, y1), row by row, for the traceTile calls
  /// that follow.
  void cameraRaysOf(int x0, int x1, int y0, int y1);

 private:
  struct Path {
    glm::vec3 l{0.0f}, throughput{1.0f};
    glm::vec3 dir{0.0f};  // of the ray that found the current hit (the camera's: not unit)
    glm::vec3 prevX{0.0f};
    float prevPdf = 0.0f;   // the non-delta BSDF density of the ray that found this hit
    bool prevDelta = true;  // the camera's ray counts as a delta: emission seen fully
    int depth = 1;
    Pcg32 rng;
    std::size_t pixel = 0;
  };
  struct Hit {
    unsigned object = 0, prim = 0;
    float u = 0.0f, v = 0.0f;
  };
  // A path's vertex, between the steps that shade it.
  struct Vertex {
    unsigned path = 0, object = 0;
    const Surface* s = nullptr;
    glm::vec3 x{0.0f}, wo{0.0f}, ng{0.0f}, ns{0.0f}, above{0.0f};
    float eps = 0.0f;
    bool last = false;
  };
  // Vertex p.depth of path p at hit, shaded in three steps, each over every path of the wave
  // (short loops whose paths' latencies overlap): vertexAt adds its emission and finds its
  // surface (false: the path ends there), lightSamples queues its shadow rays, nextRay its
  // bounce (or ends the path).
  bool vertexAt(Path& p, const Hit& hit, Vertex& v);
  void lightSamples(const Vertex& v);
  void nextRay(const Vertex& v);
  void queueShadow(unsigned path, const glm::vec3& org, const glm::vec3& dir, float tfar,
                   const glm::vec3& c) {
    RTCRay& ray = shadow_.emplace_back();
    ray = RTCRay{};
    ray.org_x = org.x, ray.org_y = org.y, ray.org_z = org.z;
    ray.dir_x = dir.x, ray.dir_y = dir.y, ray.dir_z = dir.z;
    ray.tnear = 0.0f;
    ray.tfar = tfar;
    ray.mask = 1u;
    shadowOf_.push_back({path, c});
  }
  // key: the ray's group for sortRays, below kRayGroups.
  void queueRay(unsigned path, const glm::vec3& org, const glm::vec3& dir, float tfar,
                unsigned key) {
    RTCRayHit& rh = rays_.emplace_back();
    rh = RTCRayHit{};
    rh.ray.org_x = org.x, rh.ray.org_y = org.y, rh.ray.org_z = org.z;
    rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = tfar;
    rh.ray.mask = 1u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayOf_.push_back(path);
    rayKey_.push_back(key);
  }
  // The group of a bounce from object `object` along dir: its direction's octant and the
  // object (modulo 8).
  static unsigned rayGroup(const glm::vec3& dir, unsigned object) {
    return (unsigned(dir.x < 0.0f) | unsigned(dir.y < 0.0f) << 1u | unsigned(dir.z < 0.0f) << 2u) *
               8u +
           (object & 7u);
  }
  static constexpr unsigned kRayGroups = 64;
  // Orders rays_ (and rayOf_) by their groups, stably (a counting sort), so that Embree's
  // coherent stream traversal finds rays of one octant leaving one object side by side.
  void sortRays();

  struct Shadow {
    unsigned path;
    glm::vec3 c;  // what the light adds where the segment is clear
  };
  const PathTracer::Impl& f_;
  RTCIntersectContext incoherent_, coherent_;
  std::vector<glm::vec3> cameraOrg_, cameraDir_;
  std::vector<Path> paths_;
  std::vector<Vertex> vertices_;
  std::vector<Surface> varying_;         // the surfaces of this step's vertices where they vary
  std::vector<RTCRayHit> rays_, hits_;   // the next step's rays; the step's answered rays
  std::vector<unsigned> rayOf_, hitOf_;  // the path of each
  std::vector<unsigned> rayKey_;         // the group of each of rays_
  std::vector<RTCRayHit> sorted_;
  std::vector<unsigned> sortedOf_;
  std::vector<RTCRay> shadow_;
  std::vector<Shadow> shadowOf_;
};

void Tracer::cameraRaysOf(int x0, int x1, int y0, int y1) {
  cameraOrg_.clear();
  cameraDir_.clear();
  for (int y = y0; y < y1; ++y) {
    // Row 0 is the top; window y is from the bottom, pixel centres at half integers.
    const double yw = double(f_.height - 1 - y) + 0.5;
    for (int x = x0; x < x1; ++x) {
      f_.camera.ray(double(x) + 0.5, yw, cameraOrg_.emplace_back(), cameraDir_.emplace_back());
    }
  }
}

void Tracer::traceTile(int x0, int x1, int y0, int y1, int k0, int k1, glm::dvec3* sums) {
  paths_.clear();
  rays_.clear();
  rayOf_.clear();
  rayKey_.clear();
  for (int k = k0; k < k1; ++k) {
    unsigned c = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x, ++c) {
        const auto i = unsigned(paths_.size());
        Path& p = paths_.emplace_back();
        p.pixel = std::size_t(y) * std::size_t(f_.width) + std::size_t(x);
        p.rng = sampleRng(std::uint64_t(f_.settings.seed), p.pixel, std::uint64_t(k));
        p.dir = cameraDir_[c];
        queueRay(i, cameraOrg_[c], p.dir, 1.0f, 0);  // the view volume: t ∈ [0, 1]
      }
    }
  }
  cameraRays += rays_.size();
  rtcIntersect1M(f_.rtc, &coherent_, rays_.data(), unsigned(rays_.size()), sizeof(RTCRayHit));
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    if (rays_[i].hit.geomID == RTC_INVALID_GEOMETRY_ID) paths_[rayOf_[i]].l = f_.clear;
  }
  std::vector<RTCRayHit>& hits = hits_;
  std::vector<unsigned>& hitOf = hitOf_;
  while (!rays_.empty()) {
    hits.swap(rays_);
    hitOf.swap(rayOf_);
    rays_.clear();
    rayOf_.clear();
    rayKey_.clear();
    shadow_.clear();
    shadowOf_.clear();
    vertices_.clear();
    varying_.clear();
    varying_.reserve(hits.size());  // vertices_ point into it
    for (std::size_t i = 0; i < hits.size(); ++i) {
      const RTCHit& h = hits[i].hit;
      if (h.geomID == RTC_INVALID_GEOMETRY_ID) continue;  // the scene's outside is black
      Vertex& v = vertices_.emplace_back();
      v.path = hitOf[i];
      if (!vertexAt(paths_[v.path], {h.geomID, h.primID, h.u, h.v}, v)) vertices_.pop_back();
    }
    for (const Vertex& v : vertices_) lightSamples(v);
    for (const Vertex& v : vertices_) nextRay(v);
    if (!shadow_.empty()) {
      shadowRays += shadow_.size();
      rtcOccluded1M(f_.rtc, &incoherent_, shadow_.data(), unsigned(shadow_.size()), sizeof(RTCRay));
      for (std::size_t i = 0; i < shadow_.size(); ++i) {
        if (shadow_[i].tfar >= 0.0f) paths_[shadowOf_[i].path].l += shadowOf_[i].c;
      }
    }
    if (!rays_.empty()) {
      bounceRays += rays_.size();
      sortRays();
      rtcIntersect1M(f_.rtc, &coherent_, rays_.data(), unsigned(rays_.size()), sizeof(RTCRayHit));
    }
  }
  for (const Path& p : paths_) sums[p.pixel] += glm::dvec3(p.l);
}

void Tracer::sortRays() {
  std::array<unsigned, kRayGroups + 1> start{};
  for (unsigned key : rayKey_) ++start[key + 1];
  for (unsigned k = 0; k < kRayGroups; ++k) start[k + 1] += start[k];
  sorted_.resize(rays_.size());
  sortedOf_.resize(rays_.size());
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    const unsigned to = start[rayKey_[i]]++;
    sorted_[to] = rays_[i];
    sortedOf_[to] = rayOf_[i];
  }
  rays_.swap(sorted_);
  rayOf_.swap(sortedOf_);
}

bool Tracer::vertexAt(Path& p, const Hit& hit, Vertex& v) {
  const PathTraceSettings& st = f_.settings;
  const LightStrategy strategy = f_.options.strategy;
  const Emitters& em = f_.emitters;
  const int depth = p.depth;
  glm::vec3& l = p.l;
  const glm::vec3& throughput = p.throughput;
  const ObjectData& o = f_.objects[hit.object];
  const std::uint32_t* t = &o.indices[3 * std::size_t(hit.prim)];
  const float w0 = 1.0f - hit.u - hit.v;
  const glm::vec3 x = o.p[t[0]] * w0 + o.p[t[1]] * hit.u + o.p[t[2]] * hit.v;
  const glm::vec3 d = glm::normalize(p.dir);
  const glm::vec3 wo = -d;
  glm::vec3 ng = o.faceNormal[hit.prim];
  if (ng == glm::vec3(0.0f)) return false;  // degenerate
  const float facing = glm::dot(ng, d);
  const bool entering = f_.frontFace == FrontFace::CounterClockwise ? facing < 0.0f : facing > 0.0f;

  // Emission: the emitting (counter-clockwise) side seen.
  if (const EmissiveTriangle* e = em.triangleOf(hit.object, hit.prim);
      e != nullptr && facing < 0.0f) {
    float w = 1.0f;
    if (!p.prevDelta) {
      if (strategy == LightStrategy::LightOnly) {
        w = 0.0f;
      } else if (strategy == LightStrategy::Mis) {
        const float pl = em.areaPdf(hit.object, hit.prim, p.prevX, x);
        w = p.prevPdf * p.prevPdf / (p.prevPdf * p.prevPdf + pl * pl);
      }
    }
    l += throughput * e->emission * w;
  }
  if (depth > st.maxDepth) return false;

  if (!(facing < 0.0f)) ng = -ng;  // toward the side the ray comes from
  glm::vec3 ns = ng;
  if (o.smooth) {
    const glm::vec3 n = o.n[t[0]] * w0 + o.n[t[1]] * hit.u + o.n[t[2]] * hit.v;
    const float len = glm::length(n);
    if (len > 0.0f) ns = n * (1.0f / len);
    if (glm::dot(ns, wo) < 0.0f) ns = -ns;
  }
  v.s = o.uniform ? &o.uniformSurface
                  : &varying_.emplace_back(f_.surface(o, hit.prim, hit.u, hit.v, d, ns, entering));
  v.object = hit.object;
  v.x = x;
  v.wo = wo;
  v.ng = ng;
  v.ns = ns;
  v.eps = 1e-4f * std::max(1.0f, maxAbs(x));
  v.above = x + ng * v.eps;
  v.last = depth == st.maxDepth;
  return true;
}

// The vertex's light samples: their shadow rays queued with what they add.
void Tracer::lightSamples(const Vertex& v) {
  const LightStrategy strategy = f_.options.strategy;
  const Emitters& em = f_.emitters;
  Path& p = paths_[v.path];
  const glm::vec3& throughput = p.throughput;
  Pcg32& rng = p.rng;
  const Surface& s = *v.s;
  const glm::vec3 &x = v.x, &wo = v.wo, &ng = v.ng, &ns = v.ns, &above = v.above;
  const bool last = v.last;
  const unsigned index = v.path;

  // Next-event estimation through the non-delta lobes.
  if (s.nonDelta()) {
    LightSample ls;
    for (std::size_t i = 0; i < em.lights().size(); ++i) {
      if (!em.sampleLight(i, x, ls)) continue;
      const float cosI = glm::dot(ns, ls.wi);
      if (!(cosI > 0.0f) || !(glm::dot(ng, ls.wi) > 0.0f)) continue;
      const glm::vec3 c = throughput * s.eval(ns, wo, ls.wi) * cosI * ls.li;
      if (maxOf(c) <= 0.0f) continue;
      if (std::isinf(ls.distance)) {
        queueShadow(index, above, ls.wi, std::numeric_limits<float>::infinity(), c);
      } else {
        queueShadow(index, above, ls.wi * ls.distance, 1.0f - 1e-4f, c);
      }
    }
    if (em.hasArea() && strategy != LightStrategy::BsdfOnly) {
      const float u = rng.uniform();
      const glm::vec2 uv = rng.uniform2();
      if (em.sampleArea(x, u, uv, ls)) {
        const float cosI = glm::dot(ns, ls.wi);
        if (cosI > 0.0f && glm::dot(ng, ls.wi) > 0.0f) {
          float w = 1.0f;
          if (strategy == LightStrategy::Mis && !last) {
            const float pb = s.pdf(ns, wo, ls.wi);
            w = ls.pdf * ls.pdf / (ls.pdf * ls.pdf + pb * pb);
          }
          const glm::vec3 c = throughput * s.eval(ns, wo, ls.wi) * (cosI * w / ls.pdf) * ls.li;
          if (maxOf(c) > 0.0f) {
            const glm::vec3 target = x + ls.wi * ls.distance;
            queueShadow(index, above, target - above, 1.0f - 1e-4f, c);
          }
        }
      }
    }
  }
}

// The vertex's next direction: the bounce queued, or the path ended.
void Tracer::nextRay(const Vertex& v) {
  const PathTraceSettings& st = f_.settings;
  const LightStrategy strategy = f_.options.strategy;
  const Emitters& em = f_.emitters;
  Path& p = paths_[v.path];
  const int depth = p.depth;
  glm::vec3& throughput = p.throughput;
  Pcg32& rng = p.rng;
  const Surface& s = *v.s;
  const glm::vec3 &x = v.x, &wo = v.wo, &ng = v.ng, &ns = v.ns, &above = v.above;
  const float eps = v.eps;
  const bool last = v.last;
  const unsigned index = v.path;
  // The next direction.
  const float pick = rng.uniform();
  const glm::vec2 u2 = rng.uniform2();
  glm::vec3 wi;
  glm::vec3 origin;
  if (pick < s.pNonDelta) {
    // After the last vertex's light samples a non-delta bounce adds nothing more, unless the
    // area lights are found by BSDF sampling alone.
    if (last && (strategy != LightStrategy::BsdfOnly || !em.hasArea())) return;
    if (rng.uniform() < s.pDiffuse) {
      wi = Basis(ns).toWorld(cosineHemisphere(u2));
    } else {
      const float cosH = std::pow(u2.x, 1.0f / (s.shininess + 1.0f));
      const float sinH = std::sqrt(std::max(0.0f, 1.0f - cosH * cosH));
      const float phi = 2.0f * kPi * u2.y;
      const glm::vec3 h =
          Basis(ns).toWorld(glm::vec3(sinH * std::cos(phi), sinH * std::sin(phi), cosH));
      wi = 2.0f * glm::dot(wo, h) * h - wo;
    }
    const float cosI = glm::dot(ns, wi);
    if (!(cosI > 0.0f) || !(glm::dot(ng, wi) > 0.0f)) return;
    const float pdf = s.pdf(ns, wo, wi);
    if (!(pdf > 0.0f)) return;
    if (s.spec == glm::vec3(0.0f)) {
      // Lambert alone: f·cos/pdf = (ρ/π)·cos / (p_nonDelta·cos/π) = ρ / p_nonDelta.
      throughput *= s.pNonDelta == 1.0f ? s.rho : s.rho * (1.0f / s.pNonDelta);
    } else {
      throughput *= s.eval(ns, wo, wi) * (cosI / pdf);
    }
    p.prevPdf = pdf;
    p.prevDelta = false;
    origin = above;
  } else if (pick < s.pNonDelta + s.pMirror) {
    wi = s.reflected;
    throughput *= s.kr / s.pMirror;
    p.prevDelta = true;
    origin = above;
  } else if (s.pGlass > 0.0f) {
    wi = s.refracted;
    throughput *= s.kt / s.pGlass;
    p.prevDelta = true;
    origin = x - ng * eps;
  } else {
    return;  // black: absorbed
  }
  if (depth >= st.rouletteDepth) {
    const float q = std::min(0.95f, maxOf(throughput));
    if (!(rng.uniform() < q)) return;
    throughput /= q;
  }
  if (!std::isfinite(throughput.r + throughput.g + throughput.b)) return;
  p.prevX = x;
  p.dir = wi;
  p.depth = depth + 1;
  queueRay(index, origin, wi, std::numeric_limits<float>::infinity(), rayGroup(wi, v.object));
}

}  // namespace

PathTracer::PathTracer(const Scene& scene, const PathTraceSettings& settings,
                       const PathTraceOptions& options)
    : impl_(std::make_unique<Impl>()) {
  checkPathTraceSettings(settings);
  const auto start = std::chrono::steady_clock::now();
  impl_->settings = settings;
  impl_->options = options;
  impl_->build(scene);
  impl_->sums.assign(std::size_t(scene.width) * std::size_t(scene.height), glm::dvec3(0.0));
  impl_->stats.buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

PathTracer::~PathTracer() = default;

void PathTracer::addSamples(int count) {
  if (count <= 0) return;
  Impl& f = *impl_;
  const auto start = std::chrono::steady_clock::now();
  const int threads = f.options.threads > 0
                          ? f.options.threads
                          : int(std::max(1u, std::thread::hardware_concurrency()));
  const int first = f.samples;
  // One tracer per thread, its buffers reused from tile to tile.
  tbb::enumerable_thread_specific<Tracer> tracers([&f] { return Tracer(f); });
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, f.height, kTile, 0, f.width, kTile),
        [&](const tbb::blocked_range2d<int>& r) {
          Tracer& tracer = tracers.local();
          tracer.cameraRaysOf(r.cols().begin(), r.cols().end(), r.rows().begin(), r.rows().end());
          // kWaveSamples samples of the tile a wave: longer streams for Embree.
          for (int k = first; k < first + count; k += kWaveSamples) {
            tracer.traceTile(r.cols().begin(), r.cols().end(), r.rows().begin(), r.rows().end(), k,
                             std::min(k + kWaveSamples, first + count), f.sums.data());
          }
        },
        tbb::simple_partitioner());
  });
  f.samples += count;
  f.stats.samplesPerPixel = f.samples;
  f.stats.paths += std::uint64_t(count) * std::uint64_t(f.width) * std::uint64_t(f.height);
  for (const Tracer& t : tracers) {
    f.stats.cameraRays += t.cameraRays;
    f.stats.bounceRays += t.bounceRays;
    f.stats.shadowRays += t.shadowRays;
  }
  f.stats.traceSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

HdrImage PathTracer::image() const {
  const Impl& f = *impl_;
  HdrImage out(f.width, f.height);
  if (f.samples == 0) return out;
  const double inv = 1.0 / double(f.samples);
  for (int y = 0; y < f.height; ++y) {
    for (int x = 0; x < f.width; ++x) {
      out.at(x, y) =
          glm::vec3(f.sums[std::size_t(y) * std::size_t(f.width) + std::size_t(x)] * inv);
    }
  }
  return out;
}

int PathTracer::samples() const {
  return impl_->samples;
}

const PathTraceStats& PathTracer::stats() const {
  return impl_->stats;
}

HdrImage pathTrace(const Scene& scene, const PathTraceSettings& settings,
                   const PathTraceOptions& options, PathTraceStats* stats) {
  PathTracer tracer(scene, settings, options);
  tracer.addSamples(settings.samples);
  if (stats != nullptr) *stats = tracer.stats();
  return tracer.image();
}

}  // namespace lightlab::global
