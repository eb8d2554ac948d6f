#include "lightlab/global/radiosity.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>

#include "lightlab/global/form_factor.h"
#include "lightlab/global/form_factor_batch.h"
#include "lightlab/global/hemicube.h"
#include "lightlab/lighting/shade.h"

namespace lightlab::global {

namespace {

void checkSettings(const RadiositySettings& s) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("radiosity: " + what); };
  if (!(s.elementSize >= 0.0f) || !std::isfinite(s.elementSize)) {
    bad("element_size = " + std::to_string(s.elementSize) + " is invalid: expected ≥ 0 (0: auto)");
  }
  if (s.patchLevels < 0 || s.patchLevels > 4) {
    bad("patch_levels = " + std::to_string(s.patchLevels) + " is invalid: expected [0, 4]");
  }
  if (!(s.tolerance > 0.0f && s.tolerance <= 1.0f)) {
    bad("tolerance = " + std::to_string(s.tolerance) + " is invalid: expected (0, 1]");
  }
  if (s.maxShots < 0)
    bad("max_shots = " + std::to_string(s.maxShots) + " is invalid: expected ≥ 0");
  if (s.hemicubeResolution < 8 || s.hemicubeResolution > 4096 || s.hemicubeResolution % 2 != 0) {
    bad("hemicube = " + std::to_string(s.hemicubeResolution) +
        " is invalid: expected an even number in [8, 4096]");
  }
  if (s.hemicubesPerShooter != 1 && s.hemicubesPerShooter != 4) {
    bad("hemicubes_per_shooter = " + std::to_string(s.hemicubesPerShooter) +
        " is invalid: expected 1 or 4");
  }
  if (s.visibilitySamples < 1 || s.visibilitySamples > 16) {
    bad("visibility_samples = " + std::to_string(s.visibilitySamples) +
        " is invalid: expected [1, 16]");
  }
  if (s.hemicubeMin != 0 &&
      (s.hemicubeMin < 8 || s.hemicubeMin % 2 != 0 || s.hemicubeMin > s.hemicubeResolution)) {
    bad("hemicube_min = " + std::to_string(s.hemicubeMin) +
        " is invalid: expected 0 or an even number in [8, hemicube = " +
        std::to_string(s.hemicubeResolution) + "]");
  }
  if (!(s.adaptiveThreshold > 0.0f && s.adaptiveThreshold <= 100.0f)) {
    bad("adaptive_threshold = " + std::to_string(s.adaptiveThreshold) +
        " is invalid: expected (0, 100]");
  }
  if (s.adaptiveLevels < 1 || s.adaptiveLevels > 6) {
    bad("adaptive_levels = " + std::to_string(s.adaptiveLevels) + " is invalid: expected [1, 6]");
  }
  if (s.adaptive && s.formFactors == FormFactorMethod::Hemicube) {
    bad("adaptive = true is invalid with form_factors = hemicube: expected raycast");
  }
}

struct Vertex {
  glm::dvec3 p, n;  ///< eye space, n unit
  /// Where it receives: p moved a thousandth of the way to its patch's centre, so that a vertex
  /// on an edge or in a corner sees its whole hemisphere (at p itself a neighbouring wall would
  /// be edge-on and half the hemisphere would look out of the room).
  glm::dvec3 q;
  glm::dvec3 rho;  ///< the object's diffuse reflectance
  glm::dvec3 b{0.0};
};

struct Patch {
  std::array<glm::dvec3, 3> corner;  ///< eye space, the object's winding
  glm::dvec3 normal;                 ///< unit, the front (counter-clockwise) side
  double area = 0.0;
  glm::dvec3 rho;
  glm::dvec3 unshot{0.0};  ///< unshot power: area × radiosity not yet shot
  /// Adaptive subdivision: Σ of the radiosity it has shot (every shot's unshot radiosity), so
  /// that a new vertex receives all its shots at once (gatherNew), and its emission.
  glm::dvec3 shot{0.0}, emission{0.0};
  std::size_t firstElement = 0, elementCount = 0;
  std::uint32_t object = 0;  ///< the scene object it is part of
  std::uint32_t node = 0;    ///< its leaf in the nodes
  bool emitter = false;      ///< its material emits (an area light)
};

constexpr std::uint32_t kNoParent = ~0u;
constexpr std::uint32_t kNone = ~0u;

/// A node of an object triangle's 1-to-4 split: the triangle itself, its quarters, ... down to
/// the patches (the leaves); its patches are [firstPatch, firstPatch + patchCount). A group of
/// patches whose unshot radiosity is nearly uniform shoots as one (the node's triangle).
struct Node {
  std::array<glm::dvec3, 3> corner;  ///< eye space, the object's winding
  glm::dvec3 normal;
  double area = 0.0;
  std::uint32_t parent = kNoParent;
  std::uint32_t firstPatch = 0, patchCount = 0;
};

/// Without max_shots, the shots a patch may make at most (a bound on time when the power is
/// never absorbed).
constexpr std::size_t kShotsPerPatch = 1000;

/// A bound on the solution's size (about 200 bytes an element with its vertex).
constexpr std::size_t kMaxElements = 2'000'000;

struct Element {
  std::array<std::uint32_t, 3> v;  ///< into the vertices
  double area = 0.0;
  std::uint32_t patch = 0;
  glm::dvec3 indirect{0.0};  ///< the hemicube's: radiosity received from shooters
  /// Adaptive subdivision: its 4 children (consecutive, from child) once split, its parent, and
  /// its level of splits below the patch's uniform elements.
  std::uint32_t child = kNone, parent = kNone;
  int level = 0;
};

/// An edge of a leaf element by its ends' positions (eye space, rounded to 10⁻⁵ of the scene's
/// diagonal: two object triangles compute one place a rounding apart), within one object; the
/// ends ordered.
struct EdgeKey {
  std::uint32_t object;
  std::array<std::int64_t, 3> a, b;
  bool operator==(const EdgeKey&) const = default;
};
struct EdgeHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::size_t h = k.object;
    for (std::int64_t c : {k.a[0], k.a[1], k.a[2], k.b[0], k.b[1], k.b[2]}) {
      h = h * 1000003u ^ std::hash<std::int64_t>()(c);
    }
    return h;
  }
};

double sum(const glm::dvec3& c) {
  return c.x + c.y + c.z;
}

// The scene's triangles in eye space, one Embree geometry per object (its mask: does it cast
// shadows), for the visibility of shooters and lights.
class Occluders {
 public:
  Occluders(const Scene& scene, const std::vector<glm::mat4>& eyeFromObject) {
    device_ = rtcNewDevice(nullptr);
    if (device_ == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const Mesh& mesh = *scene.objects[i].mesh;
      if (mesh.indices.empty()) continue;
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vertices = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                  3 * sizeof(float), mesh.positions.size()));
      auto* indices = static_cast<std::uint32_t*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(std::uint32_t), mesh.indices.size() / 3));
      if (vertices == nullptr || indices == nullptr) {
        rtcReleaseGeometry(g);
        throw std::runtime_error("Embree: rtcSetNewGeometryBuffer failed");
      }
      for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec4 e = eyeFromObject[i] * glm::vec4(mesh.positions[v], 1.0f);
        vertices[3 * v] = e.x / e.w;
        vertices[3 * v + 1] = e.y / e.w;
        vertices[3 * v + 2] = e.z / e.w;
      }
      std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
      rtcSetGeometryMask(g, scene.objects[i].castsShadows ? 1u : 0u);
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene_, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) {
      throw std::runtime_error("Embree: building the radiosity scene failed");
    }
  }
  ~Occluders() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  Occluders(const Occluders&) = delete;
  Occluders& operator=(const Occluders&) = delete;

  /// Whether the segment from `from` to `to` (both excluded: tnear and tfar are pulled in by a
  /// small fraction of its length) is free of casters.
  bool clear(const glm::dvec3& from, const glm::dvec3& to) const {
    return clearAlong(from, to - from, 1.0f - 1e-4f);
  }
  /// The segment from `from` to `to` as a ray for occludedAll (both ends pulled in as clear's).
  static RTCRay segment(const glm::dvec3& from, const glm::dvec3& to) {
    RTCRay ray{};
    ray.org_x = float(from.x);
    ray.org_y = float(from.y);
    ray.org_z = float(from.z);
    ray.dir_x = float(to.x - from.x);
    ray.dir_y = float(to.y - from.y);
    ray.dir_z = float(to.z - from.z);
    ray.tnear = 1e-4f;
    ray.tfar = 1.0f - 1e-4f;
    ray.mask = 1u;
    return ray;
  }
  /// Occlusion of many rays at once (Embree's stream: the rays from many vertices to one
  /// shooter are coherent); an occluded ray's tfar becomes −∞.
  void occludedAll(RTCRay* rays, std::size_t count) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcOccluded1M(scene_, &context, rays, unsigned(count), sizeof(RTCRay));
  }
  /// Whether the ray from `from` along `direction` up to t = tfar is free of casters.
  bool clearAlong(const glm::dvec3& from, const glm::dvec3& direction, float tfar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = float(from.x);
    ray.org_y = float(from.y);
    ray.org_z = float(from.z);
    ray.dir_x = float(direction.x);
    ray.dir_y = float(direction.y);
    ray.dir_z = float(direction.z);
    ray.tnear = 1e-4f;
    ray.tfar = tfar;
    ray.mask = 1u;
    ray.flags = 0;
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar >= 0.0f;  // Embree sets tfar to −∞ when the ray is occluded
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// A fixed, stratified set of points on a triangle (barycentric), the same for every shooter.
std::array<glm::dvec3, 16> samplePoints(int count) {
  std::array<glm::dvec3, 16> out{};
  for (int k = 0; k < count; ++k) {
    double u = (double(k) + 0.5) / double(count);
    // Van der Corput radical inverse in base 2.
    unsigned bits = unsigned(k);
    double v = 0.0, f = 0.5;
    for (; bits != 0; bits >>= 1, f *= 0.5) v += f * double(bits & 1u);
    v += 0.5 / double(std::max(1, count));
    v = std::fmod(v, 1.0);
    const double s = std::sqrt(u);
    out[std::size_t(k)] = {1.0 - s, s * (1.0 - v), s * v};
  }
  return out;
}

}  // namespace

class RadiositySolver::Impl {
 public:
  Impl(const Scene& scene, const RadiositySettings& settings);

  /// Whether the solution is done: converged, nothing emitted, or at the shot limit.
  bool done() const {
    return !(emitted_ > 0.0 && unshot_ > double(settings_.tolerance) * emitted_ &&
             shots_ < shotLimit_);
  }
  void shootOnce();
  RadiositySolution solution() const;
  RadiosityStats stats() const;
  std::optional<RadiosityShooter> lastShooter() const;

  double seconds_ = 0.0;

 private:
  void subdivide(const Scene& scene);
  void firstShot(const Scene& scene);
  void shoot(std::size_t node);
  std::size_t chooseShooter(std::size_t patch) const;
  void shootHemicube(std::size_t shooter);
  void gather(std::size_t skipFirst, std::size_t skipCount);
  glm::dvec3 ambient() const;
  void weldSeams(std::vector<glm::dvec3>& b) const;
  void fillReceivers(std::size_t first);

  // Adaptive subdivision (settings.adaptive).
  void startAdaptive();
  void refine();
  bool needsSplit(const Element& e) const;
  void split(std::uint32_t e);
  std::uint32_t midpoint(std::uint32_t a, std::uint32_t b, std::uint32_t patch);
  EdgeKey edgeKey(std::uint32_t object, std::uint32_t a, std::uint32_t b) const;
  void addEdges(std::uint32_t e);
  void removeEdges(std::uint32_t e);
  void touch(std::uint32_t patch);
  glm::dvec3 received(std::uint32_t patch) const;
  void rebuildWeights();
  void gatherNew(const std::vector<std::uint32_t>& fresh);
  glm::dvec3 directLight(const Vertex& v, std::uint32_t object) const;
  template <class Emit>
  void leafTriangles(std::uint32_t e, Emit&& emit) const;
  std::size_t leafCount() const;

  const RadiositySettings settings_;
  glm::mat4 worldFromEye_{1.0f};
  std::vector<glm::mat4> eyeFromObject_;
  std::vector<Mesh> meshes_;  ///< per object: its elements (object space)
  std::vector<Vertex> vertices_;
  /// The vertices' receiving points q and normals n as arrays for the SIMD form factors
  /// (form_factor_batch.h: kFormFactorPadding more than the vertices).
  std::vector<double> rx_, ry_, rz_, rnx_, rny_, rnz_;
  std::vector<glm::dvec3> delta_;  ///< per vertex: this shot's increment
  std::vector<Patch> patches_;
  std::vector<Node> nodes_;  ///< every object triangle's split, depth first (a parent first)
  /// Per patch p, its vertices with their weights (Σ of its elements' area / 3 at the vertex) in
  /// [patchVertexFirst_[p], patchVertexFirst_[p + 1]): a shot's increments in power.
  std::vector<std::size_t> patchVertexFirst_;
  std::vector<std::pair<std::uint32_t, double>> patchVertex_;
  std::vector<Element> elements_;
  /// Vertex ranges per object (the solution's vertices of object i are
  /// [objectFirst_[i], objectFirst_[i + 1])).
  std::vector<std::size_t> objectFirst_;
  std::unique_ptr<Occluders> occluders_;
  /// One hemicube (with its own rasterizer) per hemicube of a shot, drawn in parallel.
  std::vector<std::unique_ptr<detail::Hemicube>> hemicubes_;
  std::array<std::vector<double>, 4> hemicubeF_;
  std::vector<double> elementF_;
  double diagonal_ = 1.0;
  std::array<glm::dvec3, 16> samples_{};
  double epsilon_ = 0.0;
  std::atomic<std::size_t> rays_{0};
  double emitted_ = 0.0, unshot_ = 0.0;
  std::size_t shots_ = 0, patchShots_ = 0, shotLimit_ = 0;
  std::optional<std::size_t> lastShooter_;

  // The first shot's lighting, kept for the vertices adaptive subdivision adds later.
  LightingState lightState_;
  std::vector<LightingState> objectStates_;
  std::vector<glm::vec4> objectColors_;
  std::vector<std::size_t> lights_;
  // Adaptive subdivision: per vertex its object, its patch and its index in its object's mesh;
  // the vertices added to each object (after its first ones); the midpoint made for each pair of
  // vertices (an edge split, or a neighbour's edge closed for display); the leaves' edges; the
  // patches whose vertices changed in this pass, with their received power before it.
  std::vector<std::uint32_t> vertexObject_, vertexPatch_, vertexLocal_;
  std::vector<std::vector<std::uint32_t>> added_;
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints_;
  std::unordered_map<EdgeKey, std::vector<std::uint32_t>, EdgeHash> edges_;
  std::unordered_map<std::uint32_t, glm::dvec3> touched_;
  std::vector<std::uint32_t> fresh_;
  double totalArea_ = 0.0;
  std::size_t splits_ = 0;
  // Hemicube resolution per shooter (hemicube_min): the first shooter's power, and the hemicubes
  // of each resolution used (built on first use).
  double firstShooterPower_ = 0.0;
  std::unordered_map<int, std::vector<std::unique_ptr<detail::Hemicube>>> scaledHemicubes_;
  std::vector<glm::vec3> hemicubeCorners_;
  std::size_t hemicubePixels_ = 0;
};

// Each object triangle becomes 4^L patch triangles, each of them 4^patchLevels elements, L from
// the triangle's longest edge in eye space against the element size. The vertices of a patch are
// its own (a grid of (m+1)(m+2)/2), so patches share no vertex: two vertices at one place get the
// same radiosity.
void RadiositySolver::Impl::subdivide(const Scene& scene_) {
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  eyeFromObject_.clear();
  for (const Object& o : scene_.objects) {
    eyeFromObject_.push_back(scene_.camera.viewFromWorld * o.worldFromObject);
    for (const glm::vec3& p : o.mesh->positions) {
      const glm::vec4 e = eyeFromObject_.back() * glm::vec4(p, 1.0f);
      lo = glm::min(lo, glm::dvec3(e) / double(e.w));
      hi = glm::max(hi, glm::dvec3(e) / double(e.w));
    }
  }
  const double diagonal = scene_.objects.empty() ? 1.0 : glm::length(hi - lo);
  const double size = settings_.elementSize > 0.0f ? double(settings_.elementSize)
                                                   : std::max(diagonal, 1e-30) / 32.0;
  epsilon_ = std::max(diagonal, 1e-30) * 1e-5;
  diagonal_ = std::max(diagonal, 1e-30);
  const int m = 1 << settings_.patchLevels;

  std::size_t planned = 0;
  LightingState lit = scene_.lighting;
  meshes_.resize(scene_.objects.size());
  objectFirst_.assign(1, 0);
  for (std::size_t oi = 0; oi < scene_.objects.size(); ++oi) {
    const Object& o = scene_.objects[oi];
    const Mesh& mesh = *o.mesh;
    lit.front = o.front;
    lit.colorMaterial = o.colorMaterial;
    const MaterialColors material = effectiveMaterial(lit, Face::Front, o.color);
    const glm::dvec3 rho = glm::clamp(glm::dvec3(glm::vec3(material.diffuse)), 0.0, 1.0);
    const glm::dvec3 emission = glm::dvec3(glm::vec3(material.emission));
    const glm::mat3 normalEye = glm::transpose(glm::inverse(glm::mat3(eyeFromObject_[oi])));
    Mesh& em = meshes_[oi];
    const bool texcoords = mesh.texcoords.size() == mesh.positions.size();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const std::array<std::uint32_t, 3> idx{mesh.indices[t], mesh.indices[t + 1],
                                             mesh.indices[t + 2]};
      std::array<glm::dvec3, 3> eye;
      for (int k = 0; k < 3; ++k) {
        const glm::vec4 e =
            eyeFromObject_[oi] * glm::vec4(mesh.positions[idx[std::size_t(k)]], 1.0f);
        eye[std::size_t(k)] = glm::dvec3(e) / double(e.w);
      }
      const double longest = std::max({glm::length(eye[1] - eye[0]), glm::length(eye[2] - eye[1]),
                                       glm::length(eye[0] - eye[2])});
      const int levels =
          std::clamp(int(std::ceil(std::log2(std::max(longest / size, 1.0)))), 0, 12);
      const int patchLevel = std::clamp(levels - settings_.patchLevels, 0, 10);
      const int np = 1 << patchLevel;
      planned += std::size_t(np) * std::size_t(np) * std::size_t(m) * std::size_t(m);
      if (planned > kMaxElements) {
        throw std::invalid_argument("radiosity: element_size = " + std::to_string(size) +
                                    " makes more than " + std::to_string(kMaxElements) +
                                    " elements: expected a larger element size");
      }
      // Barycentric point (a, b) of the triangle (weights 1 − a − b, a, b).
      auto object = [&](double a, double b, auto get) {
        return get(idx[0]) * float(1.0 - a - b) + get(idx[1]) * float(a) + get(idx[2]) * float(b);
      };
      auto eyeAt = [&](double a, double b) {
        return eye[0] * (1.0 - a - b) + eye[1] * a + eye[2] * b;
      };
      const glm::dvec3 faceCross = glm::cross(eye[1] - eye[0], eye[2] - eye[0]);
      const double faceArea = 0.5 * glm::length(faceCross);
      if (!(faceArea > 0.0)) continue;  // degenerate: neither shoots nor receives
      const glm::dvec3 faceNormal = faceCross / (2.0 * faceArea);
      const glm::dvec3 faceCentre = (eye[0] + eye[1] + eye[2]) / 3.0;

      // The element grid over the whole triangle, n = np·m per side: vertex (i, j), i + j ≤ n,
      // shared by every element and patch that touches it.
      const int n = np * m;
      const std::size_t base = vertices_.size();
      const std::uint32_t objectBase = std::uint32_t(objectFirst_.back());
      auto vertexIndex = [&](int i, int j) {  // row i holds n + 1 − i vertices
        return std::uint32_t(base + std::size_t(i * (n + 1) - i * (i - 1) / 2 + j));
      };
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; i + j <= n; ++j) {
          const double a = double(i) / n, b = double(j) / n;
          Vertex v;
          v.p = eyeAt(a, b);
          v.q = v.p + (faceCentre - v.p) * 1e-3;
          const glm::vec3 normal = object(a, b, [&](std::uint32_t k) { return mesh.normals[k]; });
          const glm::dvec3 ne = glm::dvec3(normalEye * normal);
          const double len = glm::length(ne);
          v.n = len > 0.0 ? ne / len : faceNormal;
          v.rho = rho;
          v.b = emission;
          vertices_.push_back(v);
          em.positions.push_back(object(a, b, [&](std::uint32_t k) { return mesh.positions[k]; }));
          em.normals.push_back(normal);
          if (texcoords) {
            em.texcoords.push_back(
                object(a, b, [&](std::uint32_t k) { return mesh.texcoords[k]; }));
          }
        }
      }
      // The patches: the triangle split 1-to-4 patchLevel times (corners and edge midpoints;
      // every child keeps the winding), each leaf holding the m² elements inside it; the inner
      // nodes are the groups that may shoot together (shootOnce). Corners are on the element
      // grid (side n).
      const double elementArea = faceArea / double(n * n);
      auto split = [&](auto&& self, const std::array<glm::ivec2, 3>& c, int level,
                       std::uint32_t parent) -> void {
        const std::uint32_t node = std::uint32_t(nodes_.size());
        Node nd;
        nd.parent = parent;
        nd.firstPatch = std::uint32_t(patches_.size());
        nd.normal = faceNormal;
        nd.area = faceArea / double(std::size_t(1) << (2 * level));
        for (std::size_t k = 0; k < 3; ++k) {
          nd.corner[k] = eyeAt(double(c[k].x) / n, double(c[k].y) / n);
        }
        nodes_.push_back(nd);
        if (level < patchLevel) {
          const glm::ivec2 m01 = (c[0] + c[1]) / 2, m12 = (c[1] + c[2]) / 2,
                           m20 = (c[2] + c[0]) / 2;
          self(self, {c[0], m01, m20}, level + 1, node);
          self(self, {m01, c[1], m12}, level + 1, node);
          self(self, {m20, m12, c[2]}, level + 1, node);
          self(self, {m12, m20, m01}, level + 1, node);
          nodes_[node].patchCount = std::uint32_t(patches_.size()) - nodes_[node].firstPatch;
          return;
        }
        Patch patch;
        patch.rho = rho;
        patch.object = std::uint32_t(oi);
        patch.corner = nd.corner;
        patch.area = nd.area;
        patch.normal = faceNormal;
        patch.node = node;
        patch.firstElement = elements_.size();
        // Its elements: the m-grid of the affine map (a, b) → c0 + (a·(c1 − c0) + b·(c2 − c0)) / m,
        // up triangles (a, b), (a + 1, b), (a, b + 1) and down ones, in its winding.
        const glm::ivec2 e1 = (c[1] - c[0]) / m, e2 = (c[2] - c[0]) / m;
        for (int ea = 0; ea < m; ++ea) {
          for (int eb = 0; ea + eb < m; ++eb) {
            for (int d = 0; d < 2; ++d) {
              if (d == 1 && ea + eb + 2 > m) continue;
              const std::array<glm::ivec2, 3> local =
                  d == 0 ? std::array{glm::ivec2(ea, eb), glm::ivec2(ea + 1, eb),
                                      glm::ivec2(ea, eb + 1)}
                         : std::array{glm::ivec2(ea + 1, eb), glm::ivec2(ea + 1, eb + 1),
                                      glm::ivec2(ea, eb + 1)};
              Element e;
              for (std::size_t k = 0; k < 3; ++k) {
                const glm::ivec2 g = c[0] + e1 * local[k].x + e2 * local[k].y;
                e.v[k] = vertexIndex(g.x, g.y);
              }
              e.area = elementArea;
              e.patch = std::uint32_t(patches_.size());
              elements_.push_back(e);
              for (std::uint32_t k : e.v) em.indices.push_back(k - objectBase);
            }
          }
        }
        patch.elementCount = elements_.size() - patch.firstElement;
        patch.unshot = emission * patch.area;
        patch.emission = emission;
        patch.emitter = sum(emission) > 0.0;
        patches_.push_back(patch);
        nodes_[node].patchCount = 1;
      };
      split(split, {glm::ivec2(0, 0), glm::ivec2(n, 0), glm::ivec2(0, n)}, 0, kNoParent);
    }
    objectFirst_.push_back(vertices_.size());
  }
}

// The OpenGL lights' first shot: at each vertex, each light's diffuse term from the lighting
// core (its shares, unclamped: the light's ambient and specular, the global ambient and the
// emission set to zero) times the light's visibility by a shadow ray.
void RadiositySolver::Impl::firstShot(const Scene& scene_) {
  objectStates_.assign(scene_.objects.size(), LightingState{});
  objectColors_.clear();
  for (const Object& o : scene_.objects) objectColors_.push_back(o.color);
  LightingState state = scene_.lighting;
  eyeLighting(scene_, state);
  state.model.setAmbient(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  std::vector<std::size_t> lights;
  for (std::size_t i = 0; i < state.lights.size(); ++i) {
    Light& l = state.lights[i];
    l.setAmbient(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    l.setSpecular(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (l.enabled()) lights.push_back(i);
  }
  lightState_ = state;
  lights_ = lights;
  if (lights.empty()) return;
  std::atomic<std::size_t> rays{0};
  for (std::size_t oi = 0; oi < scene_.objects.size(); ++oi) {
    LightingState s = state;
    const Object& o = scene_.objects[oi];
    s.front = o.front;
    s.colorMaterial = o.colorMaterial;
    s.front.setAmbient(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    s.front.setSpecular(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    s.front.setEmission(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (s.colorMaterial.enabled && s.colorMaterial.mode != ColorMaterialMode::Diffuse &&
        s.colorMaterial.mode != ColorMaterialMode::AmbientAndDiffuse) {
      s.colorMaterial.enabled = false;  // it would track a term the radiosity does not use
    }
    objectStates_[oi] = s;
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(objectFirst_[oi], objectFirst_[oi + 1], 256),
        [&](const tbb::blocked_range<std::size_t>& range) {
          std::size_t cast = 0;
          for (std::size_t vi = range.begin(); vi != range.end(); ++vi) {
            Vertex& v = vertices_[vi];
            const PointShares shares =
                shadeShares(s, glm::vec3(v.p), glm::vec3(v.n), o.color, Face::Front, false);
            glm::dvec3 direct(0.0);
            for (std::size_t i : lights) {
              const glm::dvec3 share(shares.light[i]);
              if (sum(share) <= 0.0) continue;
              const glm::vec4& pos = state.lights[i].position();
              const glm::dvec3 from = v.q + v.n * epsilon_;
              ++cast;
              const bool clear =
                  pos.w == 0.0f
                      ? occluders_->clearAlong(from, glm::dvec3(glm::vec3(pos)),
                                               std::numeric_limits<float>::infinity())
                      : occluders_->clear(from, glm::dvec3(glm::vec3(pos)) / double(pos.w));
              if (clear) direct += share;
            }
            delta_[vi] = direct;
            v.b += direct;
          }
          rays += cast;
        });
  }
  rays_ += rays.load();
  gather(patches_.size(), 0);
}

// Each element's share of this shot's increments (the mean of its vertices') joins its patch's
// unshot power; the increments are then cleared.
void RadiositySolver::Impl::gather(std::size_t skipFirst, std::size_t skipCount) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, patches_.size(), 64),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t pi = range.begin(); pi != range.end(); ++pi) {
                        if (pi - skipFirst < skipCount) continue;  // the shooter's own
                        glm::dvec3 power(0.0);
                        for (std::size_t k = patchVertexFirst_[pi]; k < patchVertexFirst_[pi + 1];
                             ++k) {
                          power += delta_[patchVertex_[k].first] * patchVertex_[k].second;
                        }
                        patches_[pi].unshot += power;
                      }
                    });
  std::fill(delta_.begin(), delta_.end(), glm::dvec3(0.0));
}

void RadiositySolver::Impl::shoot(std::size_t node) {
  const Node& s = nodes_[node];
  // The node's patches that have something to shoot, each with its own unshot radiosity.
  std::vector<std::pair<std::size_t, glm::dvec3>> shooters;
  for (std::size_t p = s.firstPatch; p < s.firstPatch + s.patchCount; ++p) {
    if (sum(patches_[p].unshot) > 0.0) {
      shooters.emplace_back(p, patches_[p].unshot / patches_[p].area);
      patches_[p].shot += shooters.back().second;
    }
    patches_[p].unshot = glm::dvec3(0.0);
  }
  const int count = settings_.visibilitySamples;
  std::array<glm::dvec3, 16> points{};
  for (int k = 0; k < count; ++k) {
    const glm::dvec3& w = samples_[std::size_t(k)];
    points[std::size_t(k)] = s.corner[0] * w.x + s.corner[1] * w.y + s.corner[2] * w.z;
  }
  // Every sample ray for an emitter's patch and for a near shooter (F above kNear: its shadows
  // are the sharp ones); one ray, to the shooter's first sample point, for the far ones. A group
  // shares its rays: the visible fraction of its triangle.
  constexpr double kNear = 0.01;
  const bool emitter = patches_[s.firstPatch].emitter;
  const detail::ReceiverArrays receivers{rx_.data(),  ry_.data(),  rz_.data(),
                                         rnx_.data(), rny_.data(), rnz_.data()};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, vertices_.size(), 512),
      [&](const tbb::blocked_range<std::size_t>& range) {
        constexpr std::size_t kChunk = 256;
        std::array<RTCRay, kChunk> rays;
        struct Pending {
          std::size_t vertex;
          glm::dvec3 fb;  ///< Σ F · B over the shooting patches
          unsigned first, count;
        };
        std::array<Pending, kChunk> pending;
        alignas(64) std::array<double, kChunk + detail::kFormFactorPadding> F;
        std::array<double, kChunk> fSum;
        std::array<glm::dvec3, kChunk> fb;
        std::size_t rayCount = 0, pendingCount = 0, cast = 0;
        auto flush = [&] {
          occluders_->occludedAll(rays.data(), rayCount);
          cast += rayCount;
          for (std::size_t i = 0; i < pendingCount; ++i) {
            const Pending& p = pending[i];
            unsigned visible = 0;
            for (unsigned k = p.first; k < p.first + p.count; ++k) {
              visible += rays[k].tfar >= 0.0f ? 1u : 0u;
            }
            if (visible == 0) continue;
            Vertex& v = vertices_[p.vertex];
            const glm::dvec3 delta = v.rho * p.fb * (double(visible) / double(p.count));
            delta_[p.vertex] = delta;
            v.b += delta;
          }
          rayCount = pendingCount = 0;
        };
        for (std::size_t first = range.begin(); first < range.end(); first += kChunk) {
          const std::size_t n = std::min(kChunk, range.end() - first);
          const detail::ReceiverArrays at{receivers.x + first,  receivers.y + first,
                                          receivers.z + first,  receivers.nx + first,
                                          receivers.ny + first, receivers.nz + first};
          std::fill_n(fSum.begin(), n, 0.0);
          std::fill_n(fb.begin(), n, glm::dvec3(0.0));
          for (const auto& [patch, radiosity] : shooters) {
            const Patch& sp = patches_[patch];
            detail::triangleFormFactors(at, n, sp.corner, sp.normal, F.data());
            for (std::size_t i = 0; i < n; ++i) {
              double f = F[i];
              if (f == 0.0) continue;  // behind it, or below the vertex's horizon
              if (f < 0.0) {           // across the horizon: clipped
                const Vertex& v = vertices_[first + i];
                f = pointToPolygonFormFactor(v.q, v.n, sp.corner);
              }
              fSum[i] += f;
              fb[i] += f * radiosity;
            }
          }
          for (std::size_t i = 0; i < n; ++i) {
            if (!(fSum[i] > 0.0)) continue;
            const std::size_t vi = first + i;
            const Vertex& v = vertices_[vi];
            const unsigned samples = emitter || fSum[i] > kNear ? unsigned(count) : 1u;
            if (rayCount + samples > kChunk) flush();
            const glm::dvec3 from = v.q + v.n * epsilon_;
            pending[pendingCount++] = {vi, fb[i], unsigned(rayCount), samples};
            for (unsigned k = 0; k < samples; ++k) {
              rays[rayCount++] = Occluders::segment(from, points[k]);
            }
          }
        }
        flush();
        rays_ += cast;
      });
  gather(s.firstPatch, s.patchCount);
}

// Cohen & Greenberg's shot: the shooter's form factor to every element from a hemicube at its
// centre, and by reciprocity ΔB_j = ρ_j · F_ij · (A_i / A_j) · ΔB_i; the elements' received
// radiosity is spread to their vertices at the end (each vertex: the mean of its elements').
void RadiositySolver::Impl::shootHemicube(std::size_t shooter) {
  Patch& s = patches_[shooter];
  const glm::dvec3 radiosity = s.unshot / s.area;
  // hemicube_min: the resolution halves while (this shooter's power / the first shooter's)^¼ ×
  // hemicube stays at or below it, not below hemicube_min. A hemicube's aliasing misplaces about
  // a pixel's share of the shot's power, P / r², so the solution's error is about Σ P_i / r_i²;
  // for a given number of pixels Σ r_i², it is least with r_i² ∝ √P_i (Lagrange): the late, weak
  // shots get coarse hemicubes, the emitters' the full resolution.
  int resolution = settings_.hemicubeResolution;
  if (settings_.hemicubeMin > 0) {
    const double power = sum(s.unshot);
    if (firstShooterPower_ <= 0.0) firstShooterPower_ = power;
    const double target = double(resolution) * std::sqrt(std::sqrt(power / firstShooterPower_));
    for (;;) {
      const int next = (resolution / 2) & ~1;
      if (next < settings_.hemicubeMin || double(next) < target) break;
      resolution = next;
    }
  }
  std::vector<std::unique_ptr<detail::Hemicube>>* cubes = &hemicubes_;
  if (resolution != settings_.hemicubeResolution) {
    cubes = &scaledHemicubes_[resolution];
    if (cubes->empty()) {
      for (int k = 0; k < settings_.hemicubesPerShooter; ++k) {
        cubes->push_back(std::make_unique<detail::Hemicube>(resolution));
        cubes->back()->setElements(hemicubeCorners_);
      }
    }
  }
  hemicubePixels_ += std::size_t(settings_.hemicubesPerShooter) * std::size_t(resolution) *
                     std::size_t(resolution);
  s.unshot = glm::dvec3(0.0);
  // One hemicube at the centre of each quarter of the shooter (its 1-to-4 split), each for a
  // quarter of its area: a hemicube takes its shooter for a point, which is wrong for receivers
  // as near as the shooter is large (at the room's corners); four quarters make that error about
  // four times smaller (settings.hemicubesPerShooter = 1 keeps the classic single hemicube).
  const std::array<glm::dvec3, 3>& c = s.corner;
  const glm::dvec3 m01 = (c[0] + c[1]) * 0.5, m12 = (c[1] + c[2]) * 0.5, m20 = (c[2] + c[0]) * 0.5;
  const std::array<glm::dvec3, 4> quarters{(c[0] + m01 + m20) / 3.0, (m01 + c[1] + m12) / 3.0,
                                           (m20 + m12 + c[2]) / 3.0, (m01 + m12 + m20) / 3.0};
  const int count = settings_.hemicubesPerShooter;
  const glm::dvec3 centroid = (c[0] + c[1] + c[2]) / 3.0;
  // The hemicubes in parallel, one rasterizer each (TBB's threads); summed in their order, so
  // the result does not depend on the threads.
  tbb::parallel_for(0, count, [&](int k) {
    const glm::dvec3 centre =
        (count == 1 ? centroid : quarters[std::size_t(k)]) + s.normal * epsilon_;
    (*cubes)[std::size_t(k)]->formFactors(centre, s.normal, diagonal_ * 1e-3, diagonal_ * 2.0,
                                          hemicubeF_[std::size_t(k)]);
  });
  elementF_.assign(elements_.size(), 0.0);
  for (int k = 0; k < count; ++k) {
    const std::vector<double>& F = hemicubeF_[std::size_t(k)];
    for (std::size_t e = 0; e < elements_.size(); ++e) elementF_[e] += F[e] / count;
  }
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const double f = elementF_[e];
    if (f <= 0.0) continue;
    Element& el = elements_[e];
    if (el.patch == shooter) continue;
    Patch& p = patches_[el.patch];
    const glm::dvec3 delta = p.rho * radiosity * (f * s.area / el.area);
    el.indirect += delta;
    p.unshot += delta * el.area;
  }
}

// Vertices of one object at one place with one normal (two triangles' shared edge, each with
// vertices of its own) get the mean of their radiosities, so that no seam shows along the edge
// (their values differ by the hemicube's aliasing, or by where each receives).
void RadiositySolver::Impl::weldSeams(std::vector<glm::dvec3>& b) const {
  struct Key {
    glm::vec3 p, n;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 0;
      for (float f : {k.p.x, k.p.y, k.p.z, k.n.x, k.n.y, k.n.z}) {
        h = h * 1000003u ^ std::hash<float>()(f);
      }
      return h;
    }
  };
  for (std::size_t oi = 0; oi + 1 < objectFirst_.size(); ++oi) {
    std::unordered_map<Key, std::pair<glm::dvec3, int>, Hash> groups;
    auto forEach = [&](auto&& f) {
      for (std::size_t v = objectFirst_[oi]; v < objectFirst_[oi + 1]; ++v) f(v);
      if (oi < added_.size()) {
        for (std::uint32_t v : added_[oi]) f(std::size_t(v));
      }
    };
    forEach([&](std::size_t v) {
      auto& g = groups[Key{glm::vec3(vertices_[v].p), glm::vec3(vertices_[v].n)}];
      g.first += b[v];
      ++g.second;
    });
    forEach([&](std::size_t v) {
      const auto& g = groups[Key{glm::vec3(vertices_[v].p), glm::vec3(vertices_[v].n)}];
      if (g.second > 1) b[v] = g.first / double(g.second);
    });
  }
}

// Cohen et al. 1988: the unshot power spread over the scene's area, times the interreflection
// factor 1 / (1 − ρ_avg) of an enclosure of the average reflectance.
glm::dvec3 RadiositySolver::Impl::ambient() const {
  glm::dvec3 unshot(0.0), rhoArea(0.0);
  double area = 0.0;
  for (const Patch& p : patches_) {
    unshot += p.unshot;
    rhoArea += p.rho * p.area;
    area += p.area;
  }
  if (area <= 0.0) return glm::dvec3(0.0);
  const glm::dvec3 rhoAverage = glm::min(rhoArea / area, glm::dvec3(0.999));
  return unshot / area / (glm::dvec3(1.0) - rhoAverage);
}

// The receiver arrays and the increments for the vertices from `first` on (the others are
// kept: adaptive subdivision only adds vertices).
void RadiositySolver::Impl::fillReceivers(std::size_t first) {
  for (std::vector<double>* a : {&rx_, &ry_, &rz_, &rnx_, &rny_, &rnz_}) {
    a->resize(vertices_.size() + detail::kFormFactorPadding, 0.0);
  }
  for (std::size_t v = first; v < vertices_.size(); ++v) {
    rx_[v] = vertices_[v].q.x;
    ry_[v] = vertices_[v].q.y;
    rz_[v] = vertices_[v].q.z;
    rnx_[v] = vertices_[v].n.x;
    rny_[v] = vertices_[v].n.y;
    rnz_[v] = vertices_[v].n.z;
  }
  delta_.resize(vertices_.size(), glm::dvec3(0.0));
}

RadiositySolver::Impl::Impl(const Scene& scene, const RadiositySettings& settings)
    : settings_(settings) {
  const auto start = std::chrono::steady_clock::now();
  worldFromEye_ = glm::inverse(scene.camera.viewFromWorld);
  subdivide(scene);
  fillReceivers(0);
  patchVertexFirst_.assign(1, 0);
  for (const Patch& p : patches_) {
    const std::size_t first = patchVertex_.size();
    for (std::size_t e = p.firstElement; e < p.firstElement + p.elementCount; ++e) {
      for (std::uint32_t v : elements_[e].v) {
        auto it = std::find_if(patchVertex_.begin() + std::ptrdiff_t(first), patchVertex_.end(),
                               [v](const auto& w) { return w.first == v; });
        if (it == patchVertex_.end()) {
          patchVertex_.emplace_back(v, 0.0);
          it = patchVertex_.end() - 1;
        }
        it->second += elements_[e].area / 3.0;
      }
    }
    patchVertexFirst_.push_back(patchVertex_.size());
  }
  occluders_ = std::make_unique<Occluders>(scene, eyeFromObject_);
  samples_ = samplePoints(settings_.visibilitySamples);
  if (settings_.formFactors == FormFactorMethod::Hemicube) {
    for (int k = 0; k < settings_.hemicubesPerShooter; ++k) {
      hemicubes_.push_back(std::make_unique<detail::Hemicube>(settings_.hemicubeResolution));
    }
    std::vector<glm::vec3> corners;
    corners.reserve(3 * elements_.size());
    for (const Element& e : elements_) {
      for (std::uint32_t v : e.v) corners.push_back(glm::vec3(vertices_[v].p));
    }
    for (auto& h : hemicubes_) h->setElements(corners);
    if (settings_.hemicubeMin > 0) hemicubeCorners_ = std::move(corners);
  }
  firstShot(scene);
  for (const Patch& p : patches_) emitted_ += sum(p.unshot);
  if (settings_.adaptive) {
    startAdaptive();
    refine();  // the lights' first shot: their shadows and hot spots
    emitted_ = 0.0;
    for (const Patch& p : patches_) emitted_ += sum(p.unshot);
  }
  unshot_ = emitted_;
  // Without max_shots, still at most kShotsPerPatch shots a patch: a closed room of reflectance
  // 1 absorbs nothing, and its unshot power would never fall below the tolerance.
  shotLimit_ =
      settings_.maxShots > 0 ? std::size_t(settings_.maxShots) : kShotsPerPatch * patches_.size();
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The group that shoots for `patch` (the one with the most unshot power P): the largest node
// above it, of at most kMaxGroup patches, whose patches hold on average at least kWorth · P, so
// that a shot of the group (each patch with its own radiosity, the rays shared: shoot()) does the
// work of many shots at about the cost of one. Late in the solution, when the unshot power is
// spread thin and evenly, whole object triangles shoot in one shot.
std::size_t RadiositySolver::Impl::chooseShooter(std::size_t patch) const {
  std::size_t node = patches_[patch].node;
  // An emitter's patches shoot alone: their visibility rays are the direct light's shadows.
  if (!settings_.groupShooters || patches_[patch].emitter) return node;
  // Measured on the Cornell box at 0.1 % unshot, against the solution without groups: 4,162
  // shots; groups of up to 16: 444 shots, pictures 0.85 % apart on average (the most: 18 of 255,
  // on the floor around the blocks, where a group's shared rays see less of it than its patches
  // would); of up to 64: 301 shots, 1.4 %.
  constexpr double kWorth = 0.5;
  constexpr std::uint32_t kMaxGroup = 16;
  const double most = sum(patches_[patch].unshot);
  while (nodes_[node].parent != kNoParent) {
    const Node& up = nodes_[nodes_[node].parent];
    double power = 0.0;
    for (std::size_t p = up.firstPatch; p < up.firstPatch + up.patchCount; ++p) {
      power += sum(patches_[p].unshot);
    }
    if (up.patchCount > kMaxGroup) break;
    if (power < kWorth * most * double(up.patchCount)) break;
    node = nodes_[node].parent;
  }
  return node;
}

// The patch with the most unshot power shoots, or the group around it (chooseShooter).
void RadiositySolver::Impl::shootOnce() {
  std::size_t best = 0;
  double most = -1.0;
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    const double u = sum(patches_[i].unshot);
    if (u > most) {
      most = u;
      best = i;
    }
  }
  if (!hemicubes_.empty()) {
    shootHemicube(best);
    lastShooter_ = patches_[best].node;
    ++patchShots_;
  } else {
    lastShooter_ = chooseShooter(best);
    shoot(*lastShooter_);
    patchShots_ += nodes_[*lastShooter_].patchCount;
  }
  ++shots_;
  if (settings_.adaptive) refine();
  unshot_ = 0.0;
  for (const Patch& p : patches_) unshot_ += sum(p.unshot);
}

// Adaptive subdivision (substructuring; Cohen, Greenberg, Immel & Brock 1986): the patches
// shoot, the elements receive, and after every shot an element whose vertices' radiosities
// differ by more than adaptive_threshold × (emitted power / scene area) splits 1 -> 4 (corners
// and edge midpoints), adaptive_levels times at most. A new vertex receives every shot already
// made at once: each patch keeps the radiosity it has shot in total (Patch::shot), and since the
// shots add linearly, ρ · Σ_patches F · V · shot is what the vertex would hold had it been there
// from the start (gatherNew; with the lights' first shot and the emission). The elements stay a
// restricted quadtree (neighbours differ by one level at most), so a leaf has at most one vertex
// in the middle of each edge, and the display closes it (leafTriangles): no T-vertex, no seam.
void RadiositySolver::Impl::startAdaptive() {
  const std::size_t count = vertices_.size();
  vertexObject_.assign(count, 0);
  vertexPatch_.assign(count, 0);
  vertexLocal_.assign(count, 0);
  for (std::size_t oi = 0; oi + 1 < objectFirst_.size(); ++oi) {
    for (std::size_t v = objectFirst_[oi]; v < objectFirst_[oi + 1]; ++v) {
      vertexObject_[v] = std::uint32_t(oi);
      vertexLocal_[v] = std::uint32_t(v - objectFirst_[oi]);
    }
  }
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    for (std::uint32_t v : elements_[e].v) vertexPatch_[v] = elements_[e].patch;
    addEdges(std::uint32_t(e));
  }
  added_.assign(meshes_.size(), {});
  totalArea_ = 0.0;
  for (const Patch& p : patches_) totalArea_ += p.area;
}

EdgeKey RadiositySolver::Impl::edgeKey(std::uint32_t object, std::uint32_t a,
                                       std::uint32_t b) const {
  auto grid = [&](const glm::dvec3& p) {
    return std::array<std::int64_t, 3>{std::llround(p.x / epsilon_), std::llround(p.y / epsilon_),
                                       std::llround(p.z / epsilon_)};
  };
  std::array<std::int64_t, 3> pa = grid(vertices_[a].p), pb = grid(vertices_[b].p);
  if (pb < pa) std::swap(pa, pb);
  return {object, pa, pb};
}

void RadiositySolver::Impl::addEdges(std::uint32_t e) {
  const Element& x = elements_[e];
  const std::uint32_t object = patches_[x.patch].object;
  for (std::size_t k = 0; k < 3; ++k) {
    edges_[edgeKey(object, x.v[k], x.v[(k + 1) % 3])].push_back(e);
  }
}

void RadiositySolver::Impl::removeEdges(std::uint32_t e) {
  const Element& x = elements_[e];
  const std::uint32_t object = patches_[x.patch].object;
  for (std::size_t k = 0; k < 3; ++k) {
    auto it = edges_.find(edgeKey(object, x.v[k], x.v[(k + 1) % 3]));
    if (it == edges_.end()) continue;
    std::erase(it->second, e);
    if (it->second.empty()) edges_.erase(it);
  }
}

// The power a patch has received so far by its vertices' weights: Σ w · (B − emission).
glm::dvec3 RadiositySolver::Impl::received(std::uint32_t patch) const {
  glm::dvec3 power(0.0);
  for (std::size_t k = patchVertexFirst_[patch]; k < patchVertexFirst_[patch + 1]; ++k) {
    power +=
        (vertices_[patchVertex_[k].first].b - patches_[patch].emission) * patchVertex_[k].second;
  }
  return power;
}

// A patch whose vertices change in this pass: its received power before, so that the change in
// its estimate joins its unshot power (refine).
void RadiositySolver::Impl::touch(std::uint32_t patch) {
  if (!touched_.contains(patch)) touched_.emplace(patch, received(patch));
}

// The vertex in the middle of a and b (of one object triangle's grid), made once per pair; its
// radiosity is gathered at the end of the pass (gatherNew). Positions from the ends' float keys,
// so that two triangles' midpoints of one edge are at one place (weldSeams).
std::uint32_t RadiositySolver::Impl::midpoint(std::uint32_t a, std::uint32_t b,
                                              std::uint32_t patch) {
  const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  if (auto it = midpoints_.find(key); it != midpoints_.end()) return it->second;
  const Vertex va = vertices_[a], vb = vertices_[b];
  Vertex v;
  v.p = (glm::dvec3(glm::vec3(va.p)) + glm::dvec3(glm::vec3(vb.p))) * 0.5;
  v.q = (va.q + vb.q) * 0.5;
  const glm::dvec3 n = glm::dvec3(glm::vec3(va.n)) + glm::dvec3(glm::vec3(vb.n));
  v.n = glm::length(n) > 0.0 ? glm::normalize(n) : va.n;
  v.rho = va.rho;
  const std::uint32_t id = std::uint32_t(vertices_.size());
  vertices_.push_back(v);
  const std::uint32_t object = vertexObject_[a];
  Mesh& em = meshes_[object];
  const std::uint32_t la = vertexLocal_[a], lb = vertexLocal_[b];
  const bool texcoords = em.texcoords.size() == em.positions.size();
  em.positions.push_back((em.positions[la] + em.positions[lb]) * 0.5f);
  const glm::vec3 mn = em.normals[la] + em.normals[lb];
  em.normals.push_back(glm::length(mn) > 0.0f ? glm::normalize(mn) : em.normals[la]);
  if (texcoords) em.texcoords.push_back((em.texcoords[la] + em.texcoords[lb]) * 0.5f);
  vertexObject_.push_back(object);
  vertexPatch_.push_back(patch);
  vertexLocal_.push_back(std::uint32_t(em.positions.size() - 1));
  added_[object].push_back(id);
  fresh_.push_back(id);
  midpoints_.emplace(key, id);
  return id;
}

bool RadiositySolver::Impl::needsSplit(const Element& e) const {
  if (e.child != kNone || e.level >= settings_.adaptiveLevels) return false;
  const double limit = double(settings_.adaptiveThreshold) * emitted_ / totalArea_;
  for (std::size_t k = 0; k < 3; ++k) {
    const glm::dvec3 d = vertices_[e.v[k]].b - vertices_[e.v[(k + 1) % 3]].b;
    if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) > limit) return true;
  }
  return false;
}

// Splits leaf e 1 -> 4, after its coarser neighbours (a leaf one level up across an edge of its
// parent that e lies on), so that the quadtree stays restricted; then gives its neighbours of
// its own level their midpoint on the edge they share with it (the T-vertex closed).
void RadiositySolver::Impl::split(std::uint32_t e) {
  if (elements_[e].child != kNone || elements_.size() + 4 > kMaxElements) return;
  const std::uint32_t object = patches_[elements_[e].patch].object;
  if (elements_[e].parent != kNone) {
    const Element parent = elements_[elements_[e].parent];
    const Element x = elements_[e];
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t a = parent.v[k], b = parent.v[(k + 1) % 3];
      if (std::find(x.v.begin(), x.v.end(), a) == x.v.end() &&
          std::find(x.v.begin(), x.v.end(), b) == x.v.end()) {
        continue;  // not an edge e lies on
      }
      auto it = edges_.find(edgeKey(object, a, b));
      if (it == edges_.end()) continue;
      const std::vector<std::uint32_t> coarser = it->second;
      for (std::uint32_t y : coarser) {
        split(y);
        if (elements_[y].child == kNone) return;  // at the element limit: stay balanced
      }
    }
    if (elements_[e].child != kNone) return;
  }
  const Element x = elements_[e];
  touch(x.patch);
  const std::uint32_t m01 = midpoint(x.v[0], x.v[1], x.patch);
  const std::uint32_t m12 = midpoint(x.v[1], x.v[2], x.patch);
  const std::uint32_t m20 = midpoint(x.v[2], x.v[0], x.patch);
  removeEdges(e);
  const std::uint32_t child = std::uint32_t(elements_.size());
  using Corners = std::array<std::uint32_t, 3>;
  for (const Corners& c : {Corners{x.v[0], m01, m20}, Corners{m01, x.v[1], m12},
                           Corners{m20, m12, x.v[2]}, Corners{m12, m20, m01}}) {
    Element ce;
    ce.v = c;
    ce.area = x.area / 4.0;
    ce.patch = x.patch;
    ce.parent = e;
    ce.level = x.level + 1;
    elements_.push_back(ce);
    addEdges(std::uint32_t(elements_.size() - 1));
  }
  elements_[e].child = child;
  ++splits_;
  for (std::size_t k = 0; k < 3; ++k) {
    const EdgeKey key = edgeKey(object, x.v[k], x.v[(k + 1) % 3]);
    auto it = edges_.find(key);
    if (it == edges_.end()) continue;
    const std::vector<std::uint32_t> neighbours = it->second;
    for (std::uint32_t y : neighbours) {
      const Element ye = elements_[y];
      for (std::size_t j = 0; j < 3; ++j) {
        if (edgeKey(object, ye.v[j], ye.v[(j + 1) % 3]) == key) {
          touch(ye.patch);
          midpoint(ye.v[j], ye.v[(j + 1) % 3], ye.patch);
        }
      }
    }
  }
}

// The display triangles of element e's leaves, each leaf with the midpoints its neighbours
// gave its edges: 1 -> 2 triangles for one, 3 for two, the 4 children's shape for three.
// emit(a, b, c, area) in the element's winding; the areas are the leaf's shares (1/2, 1/4).
template <class Emit>
void RadiositySolver::Impl::leafTriangles(std::uint32_t e, Emit&& emit) const {
  const Element& x = elements_[e];
  if (x.child != kNone) {
    for (std::uint32_t c = 0; c < 4; ++c) leafTriangles(x.child + c, emit);
    return;
  }
  std::array<std::uint32_t, 3> m{kNone, kNone, kNone};  // m[k]: on the edge v[k] -> v[k + 1]
  int count = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::uint32_t a = x.v[k], b = x.v[(k + 1) % 3];
    const auto it = midpoints_.find((std::uint64_t(std::min(a, b)) << 32) | std::max(a, b));
    if (it != midpoints_.end()) {
      m[k] = it->second;
      ++count;
    }
  }
  const double area = x.area;
  if (count == 0) {
    emit(x.v[0], x.v[1], x.v[2], area);
  } else if (count == 3) {
    emit(x.v[0], m[0], m[2], area / 4.0);
    emit(m[0], x.v[1], m[1], area / 4.0);
    emit(m[2], m[1], x.v[2], area / 4.0);
    emit(m[1], m[2], m[0], area / 4.0);
  } else if (count == 1) {
    const std::size_t k = m[0] != kNone ? 0 : m[1] != kNone ? 1 : 2;
    const std::uint32_t c0 = x.v[k], c1 = x.v[(k + 1) % 3], c2 = x.v[(k + 2) % 3];
    emit(c0, m[k], c2, area / 2.0);
    emit(m[k], c1, c2, area / 2.0);
  } else {  // two: rotate so that the edge without one is c2 -> c0
    const std::size_t k = m[2] == kNone ? 0 : m[0] == kNone ? 1 : 2;
    const std::uint32_t c0 = x.v[k], c1 = x.v[(k + 1) % 3], c2 = x.v[(k + 2) % 3];
    const std::uint32_t m01 = m[k], m12 = m[(k + 1) % 3];
    emit(m01, c1, m12, area / 4.0);
    emit(c0, m01, m12, area / 4.0);
    emit(c0, m12, c2, area / 2.0);
  }
}

// The vertex weights (Σ of the display triangles' area / 3 at each vertex) of the touched
// patches anew, the others' kept.
void RadiositySolver::Impl::rebuildWeights() {
  const std::vector<std::size_t> oldFirst = std::move(patchVertexFirst_);
  const std::vector<std::pair<std::uint32_t, double>> old = std::move(patchVertex_);
  patchVertex_.clear();
  patchVertex_.reserve(old.size() + 8 * fresh_.size());
  patchVertexFirst_.assign(1, 0);
  std::vector<std::pair<std::uint32_t, double>> pairs;
  for (std::size_t pi = 0; pi < patches_.size(); ++pi) {
    const Patch& p = patches_[pi];
    if (!touched_.contains(std::uint32_t(pi))) {
      patchVertex_.insert(patchVertex_.end(), old.begin() + std::ptrdiff_t(oldFirst[pi]),
                          old.begin() + std::ptrdiff_t(oldFirst[pi + 1]));
      patchVertexFirst_.push_back(patchVertex_.size());
      continue;
    }
    pairs.clear();
    for (std::size_t e = p.firstElement; e < p.firstElement + p.elementCount; ++e) {
      leafTriangles(std::uint32_t(e),
                    [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, double area) {
                      for (std::uint32_t v : {a, b, c}) pairs.emplace_back(v, area / 3.0);
                    });
    }
    std::stable_sort(pairs.begin(), pairs.end(),
                     [](const auto& l, const auto& r) { return l.first < r.first; });
    for (const auto& [v, w] : pairs) {
      if (patchVertex_.size() > patchVertexFirst_.back() && patchVertex_.back().first == v) {
        patchVertex_.back().second += w;
      } else {
        patchVertex_.emplace_back(v, w);
      }
    }
    patchVertexFirst_.push_back(patchVertex_.size());
  }
}

// The OpenGL lights' first shot at a vertex added later (firstShot's, for one vertex).
glm::dvec3 RadiositySolver::Impl::directLight(const Vertex& v, std::uint32_t object) const {
  if (lights_.empty()) return glm::dvec3(0.0);
  const PointShares shares = shadeShares(objectStates_[object], glm::vec3(v.p), glm::vec3(v.n),
                                         objectColors_[object], Face::Front, false);
  glm::dvec3 direct(0.0);
  for (std::size_t i : lights_) {
    const glm::dvec3 share(shares.light[i]);
    if (sum(share) <= 0.0) continue;
    const glm::vec4& pos = lightState_.lights[i].position();
    const glm::dvec3 from = v.q + v.n * epsilon_;
    const bool clear = pos.w == 0.0f
                           ? occluders_->clearAlong(from, glm::dvec3(glm::vec3(pos)),
                                                    std::numeric_limits<float>::infinity())
                           : occluders_->clear(from, glm::dvec3(glm::vec3(pos)) / double(pos.w));
    if (clear) direct += share;
  }
  return direct;
}

// The new vertices' radiosity: their emission, the lights' first shot, and every patch's shots
// so far at once, ρ · F · V · (the radiosity it has shot): F the exact form factor from the
// vertex to the patch, V by shadow rays to the patch's own sample points (a group's shot cast
// them to its triangle's: the one difference from having been there).
void RadiositySolver::Impl::gatherNew(const std::vector<std::uint32_t>& fresh) {
  if (fresh.empty()) return;
  std::vector<std::uint32_t> shooters;
  for (std::size_t p = 0; p < patches_.size(); ++p) {
    if (sum(patches_[p].shot) > 0.0) shooters.push_back(std::uint32_t(p));
  }
  constexpr double kNear = 0.01;  // as shoot()'s
  const int count = settings_.visibilitySamples;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, fresh.size(), 64),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      const std::size_t n = range.size();
                      std::vector<double> r[6];
                      for (auto& a : r) a.assign(n + detail::kFormFactorPadding, 0.0);
                      for (std::size_t i = 0; i < n; ++i) {
                        const Vertex& v = vertices_[fresh[range.begin() + i]];
                        r[0][i] = v.q.x;
                        r[1][i] = v.q.y;
                        r[2][i] = v.q.z;
                        r[3][i] = v.n.x;
                        r[4][i] = v.n.y;
                        r[5][i] = v.n.z;
                      }
                      const detail::ReceiverArrays at{r[0].data(), r[1].data(), r[2].data(),
                                                      r[3].data(), r[4].data(), r[5].data()};
                      std::vector<double> F(n + detail::kFormFactorPadding);
                      std::vector<glm::dvec3> b(n);
                      for (std::size_t i = 0; i < n; ++i) {
                        const std::uint32_t id = fresh[range.begin() + i];
                        b[i] = patches_[vertexPatch_[id]].emission +
                               directLight(vertices_[id], vertexObject_[id]);
                      }
                      std::size_t cast = 0;
                      for (std::uint32_t p : shooters) {
                        const Patch& sp = patches_[p];
                        detail::triangleFormFactors(at, n, sp.corner, sp.normal, F.data());
                        for (std::size_t i = 0; i < n; ++i) {
                          double f = F[i];
                          if (f == 0.0) continue;
                          const Vertex& v = vertices_[fresh[range.begin() + i]];
                          if (f < 0.0) f = pointToPolygonFormFactor(v.q, v.n, sp.corner);
                          if (!(f > 0.0)) continue;
                          const int samples = sp.emitter || f > kNear ? count : 1;
                          const glm::dvec3 from = v.q + v.n * epsilon_;
                          int visible = 0;
                          for (int k = 0; k < samples; ++k) {
                            const glm::dvec3& w = samples_[std::size_t(k)];
                            const glm::dvec3 point =
                                sp.corner[0] * w.x + sp.corner[1] * w.y + sp.corner[2] * w.z;
                            visible += occluders_->clear(from, point) ? 1 : 0;
                          }
                          cast += std::size_t(samples);
                          b[i] += v.rho * sp.shot * (f * double(visible) / double(samples));
                        }
                      }
                      for (std::size_t i = 0; i < n; ++i)
                        vertices_[fresh[range.begin() + i]].b = b[i];
                      rays_ += cast;
                    });
}

// After a shot (and after the lights' first shot): split the elements that need it, pass by
// pass (a pass's new vertices gathered before the next decides), and let each changed patch's
// new estimate of the power it received join its unshot power (at least 0).
void RadiositySolver::Impl::refine() {
  if (!(emitted_ > 0.0) || !(totalArea_ > 0.0)) return;
  for (int pass = 0; pass < settings_.adaptiveLevels; ++pass) {
    const std::size_t count = elements_.size();
    std::vector<std::uint32_t> marked;
    for (std::size_t e = 0; e < count; ++e) {
      if (needsSplit(elements_[e])) marked.push_back(std::uint32_t(e));
    }
    if (marked.empty()) break;
    const std::size_t oldCount = vertices_.size();
    for (std::uint32_t e : marked) split(e);
    fillReceivers(oldCount);
    gatherNew(fresh_);
    rebuildWeights();
    fresh_.clear();
    for (const auto& [patch, before] : touched_) {
      Patch& p = patches_[patch];
      p.unshot = glm::max(p.unshot + received(patch) - before, glm::dvec3(0.0));
    }
    touched_.clear();
  }
}

std::size_t RadiositySolver::Impl::leafCount() const {
  return std::size_t(std::count_if(elements_.begin(), elements_.end(),
                                   [](const Element& e) { return e.child == kNone; }));
}

RadiosityStats RadiositySolver::Impl::stats() const {
  RadiosityStats s;
  s.patches = patches_.size();
  s.elements = settings_.adaptive ? leafCount() : elements_.size();
  s.vertices = vertices_.size();
  s.shots = shots_;
  s.patchShots = patchShots_;
  s.rays = rays_.load();
  s.emittedPower = emitted_;
  s.unshotFraction = emitted_ > 0.0 ? unshot_ / emitted_ : 0.0;
  s.seconds = seconds_;
  s.splits = splits_;
  s.hemicubePixels = hemicubePixels_;
  return s;
}

std::optional<RadiosityShooter> RadiositySolver::Impl::lastShooter() const {
  if (!lastShooter_) return std::nullopt;
  const Node& p = nodes_[*lastShooter_];
  RadiosityShooter out;
  out.object = patches_[p.firstPatch].object;
  out.patch = p.firstPatch;
  out.patches = p.patchCount;
  for (std::size_t k = 0; k < 3; ++k) {
    out.cornersEye[k] = glm::vec3(p.corner[k]);
    const glm::vec4 w = worldFromEye_ * glm::vec4(out.cornersEye[k], 1.0f);
    out.cornersWorld[k] = glm::vec3(w) / w.w;
  }
  return out;
}

RadiositySolution RadiositySolver::Impl::solution() const {
  const auto start = std::chrono::steady_clock::now();
  std::vector<glm::dvec3> b(vertices_.size());
  for (std::size_t v = 0; v < vertices_.size(); ++v) b[v] = vertices_[v].b;
  if (!hemicubes_.empty()) {  // each vertex: the mean of its elements' received radiosity
    std::vector<glm::dvec3> received(vertices_.size(), glm::dvec3(0.0));
    std::vector<int> count(vertices_.size(), 0);
    for (const Element& e : elements_) {
      for (std::uint32_t v : e.v) {
        received[v] += e.indirect;
        ++count[v];
      }
    }
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
      if (count[v] > 0) b[v] += received[v] / double(count[v]);
    }
  }
  weldSeams(b);
  RadiositySolution out;
  const glm::dvec3 amb = settings_.ambient ? ambient() : glm::dvec3(0.0);
  out.ambient = glm::vec3(amb);
  out.objects.resize(meshes_.size());
  for (std::size_t oi = 0; oi < out.objects.size(); ++oi) {
    out.objects[oi].mesh = meshes_[oi];
    auto& r = out.objects[oi].radiosity;
    r.reserve(objectFirst_[oi + 1] - objectFirst_[oi]);
    for (std::size_t vi = objectFirst_[oi]; vi < objectFirst_[oi + 1]; ++vi) {
      r.push_back(glm::vec3(b[vi]));
    }
    if (settings_.adaptive) {
      for (std::uint32_t vi : added_[oi]) r.push_back(glm::vec3(b[vi]));
      out.objects[oi].mesh.indices.clear();
    }
  }
  if (settings_.adaptive) {  // the leaves, their T-vertices closed (leafTriangles)
    for (const Patch& p : patches_) {
      std::vector<std::uint32_t>& indices = out.objects[p.object].mesh.indices;
      for (std::size_t e = p.firstElement; e < p.firstElement + p.elementCount; ++e) {
        leafTriangles(std::uint32_t(e),
                      [&](std::uint32_t a, std::uint32_t b2, std::uint32_t c, double) {
                        for (std::uint32_t v : {a, b2, c}) indices.push_back(vertexLocal_[v]);
                      });
      }
    }
  }
  out.stats = stats();
  out.stats.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

RadiositySolver::RadiositySolver(const Scene& scene, const RadiositySettings& settings) {
  checkSettings(settings);
  impl_ = std::make_unique<Impl>(scene, settings);
}

RadiositySolver::~RadiositySolver() = default;
RadiositySolver::RadiositySolver(RadiositySolver&&) noexcept = default;
RadiositySolver& RadiositySolver::operator=(RadiositySolver&&) noexcept = default;

bool RadiositySolver::step(std::size_t shots) {
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < shots && !impl_->done(); ++k) impl_->shootOnce();
  impl_->seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return !impl_->done();
}

bool RadiositySolver::done() const {
  return impl_->done();
}

std::size_t RadiositySolver::shots() const {
  return impl_->stats().shots;
}

double RadiositySolver::unshotFraction() const {
  return impl_->stats().unshotFraction;
}

RadiosityStats RadiositySolver::stats() const {
  return impl_->stats();
}

std::optional<RadiosityShooter> RadiositySolver::lastShooter() const {
  return impl_->lastShooter();
}

RadiositySolution RadiositySolver::solution() const {
  return impl_->solution();
}

RadiositySolution solveRadiosity(const Scene& scene, const RadiositySettings& settings) {
  RadiositySolver solver(scene, settings);
  while (solver.step(std::numeric_limits<std::size_t>::max())) {
  }
  return solver.solution();
}

Scene radiosityDisplayScene(const Scene& scene, const RadiositySolution& solution,
                            const RadiositySettings& settings) {
  if (solution.objects.size() != scene.objects.size()) {
    throw std::invalid_argument("radiosityDisplayScene: the solution is not of this scene");
  }
  Scene out = scene;
  const glm::vec4 black(0.0f, 0.0f, 0.0f, 1.0f);
  out.lighting.model.setAmbient(black);
  out.shading = Shading::Gouraud;
  out.shadows.mode = ShadowMode::Off;
  out.lightShadows.clear();
  for (Light& l : out.lighting.lights) {
    l.setAmbient(black);
    l.setDiffuse(black);
    if (!settings.specular) l.setEnabled(false);
  }
  LightingState lit = scene.lighting;
  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    Object& o = out.objects[i];
    const ObjectRadiosity& r = solution.objects[i];
    lit.front = o.front;
    lit.colorMaterial = o.colorMaterial;
    const MaterialColors m = effectiveMaterial(lit, Face::Front, o.color);
    const glm::vec3 rho = glm::clamp(glm::vec3(m.diffuse), 0.0f, 1.0f);
    auto mesh = std::make_shared<Mesh>(r.mesh);
    mesh->colors.resize(mesh->positions.size());
    for (std::size_t v = 0; v < mesh->positions.size(); ++v) {
      mesh->colors[v] = glm::vec4(r.radiosity[v] + rho * solution.ambient, m.diffuse.a);
    }
    o.mesh = std::move(mesh);
    for (Material* side : {&o.front, &o.back}) {
      const float alpha = side->diffuse().a;
      side->setAmbient(black);
      side->setDiffuse(glm::vec4(0.0f, 0.0f, 0.0f, alpha));
      side->setEmission(black);
      if (!settings.specular) side->setSpecular(black);
    }
    o.colorMaterial = {true, Face::FrontAndBack, ColorMaterialMode::Emission};
    o.texture.reset();
    o.optics = Optics{};
  }
  return out;
}

}  // namespace lightlab::global

namespace lightlab::global {

void exposeRadiosity(RadiositySolution& solution, float exposure) {
  if (exposure == 1.0f) return;
  for (ObjectRadiosity& obj : solution.objects) {
    for (glm::vec3& b : obj.radiosity) b *= exposure;
  }
  solution.ambient *= exposure;
}

}  // namespace lightlab::global
