#include "lightlab/global/photon.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <nanoflann.hpp>

#include "lightlab/lighting/shade.h"

namespace lightlab::global {

namespace {

constexpr double kPi = std::numbers::pi;
/// Jensen's cone filter constant (1996): w = 1 − d / (k·r).
constexpr double kCone = 1.1;
/// Bounces a photon or a gather path makes at most (Russian roulette ends them long before).
constexpr int kMaxBounces = 64;
/// Photons traced per task: the unit of parallel work, and of the order photons are stored in.
constexpr std::size_t kChunk = 2048;
/// Every kIrradianceStride-th global photon gets a precomputed irradiance (Christensen 1999).
constexpr std::size_t kIrradianceStride = 4;
/// Eye paths of less weight than this use the global map's estimate instead of the full
/// computation (Jensen: the accurate evaluation only where it matters).
constexpr float kImportant = 0.25f;
/// A photon counts for a query when its surface normal is within about 45° of the query's.
constexpr float kNormalAgreement = 0.7f;

void checkSettings(const PhotonSettings& s) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("photon: " + what); };
  auto range = [&](const char* name, long long v, long long lo, long long hi) {
    if (v < lo || v > hi) {
      bad(std::string(name) + " = " + std::to_string(v) + " is invalid: expected [" +
          std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  };
  range("global_photons", s.globalPhotons, 0, 100000000);
  range("caustic_photons", s.causticPhotons, 0, 100000000);
  range("nearest", s.nearest, 1, 4096);
  range("gather_rays", s.gatherRays, 0, 4096);
  range("direct_samples", s.directSamples, 1, 256);
  range("seed", s.seed, 0, 2147483647);
  range("passes", s.passes, 1, 1000000);
  range("photons_per_pass", s.photonsPerPass, 1, 100000000);
  if (!(s.alpha > 0.0f && s.alpha < 1.0f)) {
    bad("alpha = " + std::to_string(s.alpha) + " is invalid: expected (0, 1)");
  }
  for (auto [name, v] : {std::pair{"max_radius", s.maxRadius},
                         {"caustic_radius", s.causticRadius},
                         {"initial_radius", s.initialRadius}}) {
    if (!(v >= 0.0f && v <= 1e9f)) {
      bad(std::string(name) + " = " + std::to_string(v) + " is invalid: expected [0, 1e9]");
    }
  }
}

/// PCG32 (O'Neill 2014): one stream per photon and per pixel, so that the result does not
/// depend on which thread traced what.
class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) : inc_((stream << 1u) | 1u) {
    next();
    state_ += seed * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull;
    next();
  }
  std::uint32_t next() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const auto xorshifted = std::uint32_t(((old >> 18u) ^ old) >> 27u);
    const auto rot = std::uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  /// Uniform in [0, 1).
  double uniform() { return double(next()) * (1.0 / 4294967296.0); }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t inc_;
};

/// An orthonormal frame (t, b, n) around unit n (Duff et al. 2017).
void frame(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

/// A cosine-distributed direction about unit n, from (u1, u2) ∈ [0, 1)².
glm::dvec3 cosineHemisphere(const glm::dvec3& n, double u1, double u2) {
  const double r = std::sqrt(u1), phi = 2.0 * kPi * u2;
  glm::dvec3 t, b;
  frame(n, t, b);
  return t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + n * std::sqrt(std::max(0.0, 1.0 - u1));
}

/// A direction about unit axis whose cosine to it is mu, azimuth 2π·u.
glm::dvec3 aroundAxis(const glm::dvec3& axis, double mu, double u) {
  const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu)), phi = 2.0 * kPi * u;
  glm::dvec3 t, b;
  frame(axis, t, b);
  return t * (s * std::cos(phi)) + b * (s * std::sin(phi)) + axis * mu;
}

double mean(const glm::dvec3& c) {
  return (c.x + c.y + c.z) / 3.0;
}
double sum(const glm::dvec3& c) {
  return c.x + c.y + c.z;
}

/// One surface of the scene: an object's triangles in eye space with what light does there.
struct Surface {
  const Mesh* mesh = nullptr;
  std::vector<glm::vec3> p;      ///< per mesh vertex, eye space
  std::vector<glm::vec3> n;      ///< per mesh vertex, eye space, unit (empty: flat)
  std::vector<glm::vec3> front;  ///< per triangle, unit: the front (outside) side
  std::vector<double> area;      ///< per triangle
  glm::dvec3 rho{0.0};           ///< the material's diffuse reflectance, clamped to [0, 1]
  glm::dvec3 emission{0.0};      ///< exitance from the front side
  Optics optics;
  bool specular = false;  ///< optics.any()
  glm::dvec3 centre{0.0};
  double radius = 0.0;  ///< the bounding sphere (caustic photons aim at it)
};

/// Where a ray hit and what it sees there.
struct Hit {
  int object = -1;
  unsigned prim = 0;
  glm::dvec3 p{0.0};
  glm::dvec3 ng{0.0};  ///< the face normal toward the ray's origin
  glm::dvec3 ns{0.0};  ///< the shading normal toward the ray's origin
  bool frontSeen = false;
};

/// What one specular interaction does (Whitted's k_r, k_t with Schlick's Fresnel, as trace/).
struct Specular {
  glm::dvec3 kr{0.0}, kt{0.0};
  glm::dvec3 reflected{0.0}, refracted{0.0};
  bool total = false;
};

Specular specularAt(const Surface& s, const Hit& h, const glm::dvec3& d) {
  Specular out;
  // The front face is the outside (index 1), the inside has optics.ior.
  const bool entering = h.frontSeen;
  const double ior = s.optics.ior;
  const double n1 = entering ? 1.0 : ior, n2 = entering ? ior : 1.0;
  const double eta = n1 / n2;
  const double cosI = std::min(1.0, -glm::dot(h.ns, d));
  const double k = 1.0 - eta * eta * (1.0 - cosI * cosI);
  out.total = k < 0.0;
  out.kr = glm::dvec3(s.optics.reflectance);
  out.kt = glm::dvec3(s.optics.transmittance);
  if (s.optics.fresnel) {
    const double f0 = (n1 - n2) / (n1 + n2) * ((n1 - n2) / (n1 + n2));
    const double c = n1 <= n2 ? cosI : std::sqrt(std::max(k, 0.0));
    const double fr = out.total ? 1.0 : f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0);
    out.kr *= fr;
    out.kt *= 1.0 - fr;
  }
  if (out.total) out.kr += glm::dvec3(s.optics.transmittance), out.kt = glm::dvec3(0.0);
  out.reflected = d + 2.0 * cosI * h.ns;
  if (!out.total) out.refracted = eta * d + (eta * cosI - std::sqrt(k)) * h.ns;
  return out;
}

/// What a traced photon is for: the global map (stored at every diffuse hit), the caustic map
/// (L S+ D paths, stored at their first diffuse hit) or a pass of progressive photon mapping
/// (stored at every diffuse hit but the first one straight from the light: the eye pass's shadow
/// rays count that one).
enum class PhotonPaths { Global, Caustic, Progressive };

struct Photon {
  glm::vec3 p;
  glm::vec3 n;    ///< the surface normal on the side the photon came from
  glm::vec3 dir;  ///< the photon's direction of travel, unit
  glm::vec3 power;
};

/// nanoflann's view of a vector of points.
struct PhotonCloud {
  const std::vector<Photon>* photons = nullptr;
  std::size_t kdtree_get_point_count() const { return photons->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*photons)[i].p[int(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PhotonCloud>,
                                                   PhotonCloud, 3, std::uint32_t>;

/// A photon map: the photons and their kd-tree.
struct PhotonMap {
  std::vector<Photon> photons;
  PhotonCloud cloud;
  std::unique_ptr<KdTree> tree;
  float radius = 1.0f;
  void build() {
    cloud.photons = &photons;
// GCC 12 sees a null dereference in nanoflann's std::vector<unsigned>::resize (a false positive of
// -Wnull-dereference on the inlined library code).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
    tree = std::make_unique<KdTree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(12));
    tree->buildIndex();
#pragma GCC diagnostic pop
  }
  /// The k nearest within radius: their count; indices and squared distances, nearest first.
  std::size_t nearest(const glm::vec3& p, std::size_t k, float bound, std::uint32_t* index,
                      float* dist2) const {
    if (photons.empty()) return 0;
    nanoflann::KNNResultSet<float, std::uint32_t, std::size_t> result(k);
    result.init(index, dist2);
    dist2[k - 1] = bound * bound;  // the search's bound until k are found
    tree->findNeighbors(result, &p.x, nanoflann::SearchParams());
    return result.size();
  }
};

/// An emitter: an OpenGL light or all of the scene's emissive triangles together.
struct Emitter {
  enum class Kind { Area, Point, Directional } kind = Kind::Point;
  glm::dvec3 power{0.0};  ///< RGB, the units above
  // Point and directional lights.
  std::size_t light = 0;
  glm::dvec3 position{0.0};   ///< point: eye space
  glm::dvec3 direction{0.0};  ///< directional: the direction light travels, unit
  glm::dvec3 intensity{0.0};  ///< the light's diffuse colour
  bool spot = false;
  glm::dvec3 spotDirection{0.0, 0.0, -1.0};
  double spotExponent = 0.0, cosCutoff = -1.0;
  double k0 = 1.0, k1 = 0.0, k2 = 0.0;  ///< attenuation
  // Area lights: the emissive triangles, chosen by power (Σ of RGB).
  struct Triangle {
    std::uint32_t object, prim;
  };
  std::vector<Triangle> triangles;
  std::vector<double> cdf;  ///< cumulative, last = 1
  double totalSum = 0.0;    ///< Σ_t sum(E_t)·A_t

  /// OpenGL's spot factor for light travelling along `toward` (unit) from the light.
  double spotFactor(const glm::dvec3& toward) const {
    if (!spot) return 1.0;
    const double c = glm::dot(toward, spotDirection);
    if (c < cosCutoff) return 0.0;
    return spotExponent == 0.0 ? 1.0 : std::pow(std::max(c, 0.0), spotExponent);
  }
  double attenuation(double d) const {
    const double den = k0 + k1 * d + k2 * d * d;
    return den > 0.0 ? 1.0 / den : 0.0;
  }
  std::size_t pick(double u) const {
    const auto it = std::upper_bound(cdf.begin(), cdf.end(), u);
    return std::min(std::size_t(it - cdf.begin()), cdf.size() - 1);
  }
};

/// A point uniformly on triangle (a, b, c) from (u1, u2).
glm::dvec3 onTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double u1,
                      double u2) {
  const double s = std::sqrt(u1);
  return a * (1.0 - s) + b * (s * (1.0 - u2)) + c * (s * u2);
}

/// Progressive photon mapping's measurement point (Hachisuka, Ogaki & Jensen 2008): an eye path's
/// diffuse hit with its radius R, its photon count N and its flux τ, updated by every pass.
struct HitPoint {
  glm::vec3 p, n, ng;      ///< eye space; the shading and face normals on the eye's side
  glm::vec3 weight;        ///< the eye path's throughput times the surface's ρ
  std::uint32_t pixel;     ///< y · width + x
  double r2;               ///< R²
  double count = 0.0;      ///< N, the photons kept (a real number: α of each pass's)
  glm::dvec3 flux{0.0};    ///< τ, the power of the photons kept (RGB)
  glm::dvec3 direct{0.0};  ///< the shadow rays' irradiance, summed over the passes
};

/// One pass's photons bucketed in a hashed uniform grid of cells at least 2R wide, so that the
/// photons within R of a point are in the (at most) 2 × 2 × 2 cells its sphere overlaps.
class PhotonGrid {
 public:
  void build(const std::vector<Photon>& photons, double cell) {
    cell_ = cell;
    std::size_t size = 1;
    while (size < 2 * photons.size()) size <<= 1;
    mask_ = size - 1;
    start_.assign(size + 1, 0);
    std::vector<std::uint32_t> bucket(photons.size());
    for (std::size_t i = 0; i < photons.size(); ++i) {
      bucket[i] = std::uint32_t(
          bucketOf(cellOf(photons[i].p.x), cellOf(photons[i].p.y), cellOf(photons[i].p.z)));
      ++start_[bucket[i] + 1];
    }
    for (std::size_t b = 0; b < size; ++b) start_[b + 1] += start_[b];
    sorted_.resize(photons.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < photons.size(); ++i) sorted_[fill[bucket[i]]++] = photons[i];
  }
  /// Calls f(photon, d²) for every photon within √r2 of p (r2 ≤ (cell / 2)²), each once.
  template <class F>
  void within(const glm::vec3& p, double r2, F&& f) const {
    if (sorted_.empty()) return;
    const double r = std::sqrt(r2);
    std::array<std::size_t, 8> seen{};
    int n = 0;
    const glm::dvec3 q(p);
    const std::int64_t x0 = cellOf(q.x - r), x1 = cellOf(q.x + r), y0 = cellOf(q.y - r),
                       y1 = cellOf(q.y + r), z0 = cellOf(q.z - r), z1 = cellOf(q.z + r);
    for (std::int64_t x = x0; x <= x1; ++x) {
      for (std::int64_t y = y0; y <= y1; ++y) {
        for (std::int64_t z = z0; z <= z1; ++z) {
          // Cells that share a bucket share its photons: each bucket is read once.
          const std::size_t b = bucketOf(x, y, z);
          if (std::find(seen.begin(), seen.begin() + n, b) != seen.begin() + n) continue;
          if (n < int(seen.size())) seen[std::size_t(n++)] = b;
          for (std::uint32_t i = start_[b]; i < start_[b + 1]; ++i) {
            const Photon& ph = sorted_[i];
            const glm::vec3 d = ph.p - p;
            const double d2 = double(glm::dot(d, d));
            if (d2 < r2) f(ph, d2);
          }
        }
      }
    }
  }

 private:
  // Clamped so that a radius tiny beside the coordinates (initial_radius near 0) cannot overflow
  // the conversion.
  std::int64_t cellOf(double v) const {
    return std::int64_t(std::clamp(std::floor(v / cell_), -4e18, 4e18));
  }
  std::size_t bucketOf(std::int64_t x, std::int64_t y, std::int64_t z) const {
    const auto h = std::uint64_t(x) * 73856093ull ^ std::uint64_t(y) * 19349663ull ^
                   std::uint64_t(z) * 83492791ull;
    return std::size_t(h) & mask_;
  }
  double cell_ = 1.0;
  std::size_t mask_ = 0;
  std::vector<std::uint32_t> start_;
  std::vector<Photon> sorted_;
};

}  // namespace

struct PhotonMapper::Impl {
  const Scene& scene;
  PhotonSettings settings;
  int threads = 0;
  std::vector<Surface> surfaces;
  std::vector<Emitter> emitters;
  PhotonMap global, caustic;
  /// Christensen's precomputed irradiance: every kIrradianceStride-th global photon with the
  /// global map's estimate at it (power holds the irradiance).
  PhotonMap irradiancePoints;
  glm::dvec3 emitted{0.0};
  PhotonStats stats;
  glm::dvec3 lo{0.0}, hi{0.0};
  double diagonal = 1.0;
  int maxDepth = 5;
  RTCDevice device = nullptr;
  RTCScene rtc = nullptr;

  Impl(const Scene& s, const PhotonSettings& ps, int t) : scene(s), settings(ps), threads(t) {}
  ~Impl() {
    if (rtc != nullptr) rtcReleaseScene(rtc);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  template <class F>
  void inArena(F&& f) {
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute(f);
  }

  void prepareSurfaces();
  void buildEmbree();
  void findEmitters();
  bool intersect(const glm::dvec3& org, const glm::dvec3& dir, double tfar, Hit& hit) const;
  bool visible(const glm::dvec3& from, const glm::dvec3& to) const;
  bool visibleAlong(const glm::dvec3& from, const glm::dvec3& dir) const;
  double epsilon(const glm::dvec3& p) const {
    return 1e-4 * std::max({1.0, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  }
  void tracePhotons(bool causticMap, std::size_t count);
  std::size_t emitPhotons(PhotonPaths paths, std::size_t count, std::size_t pass,
                          std::vector<Photon>& out, glm::dvec3* emittedOut) const;
  void tracePhoton(PhotonPaths paths, glm::dvec3 org, glm::dvec3 dir, glm::dvec3 power,
                   const Emitter* attenuating, Rng& rng, std::vector<Photon>& out) const;
  bool emit(const Emitter& e, bool towardSpecular, double photons, Rng& rng, glm::dvec3& org,
            glm::dvec3& dir, glm::dvec3& power) const;
  glm::dvec3 estimate(const PhotonMap& map, const glm::vec3& p, const glm::vec3& n) const;
  glm::dvec3 precomputed(const glm::dvec3& p, const glm::dvec3& n) const;
  glm::dvec3 direct(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& ng, Rng& rng,
                    std::size_t& rays) const;
  glm::dvec3 gatherValue(glm::dvec3 org, glm::dvec3 dir, Rng& rng, std::size_t& rays) const;
  glm::dvec3 radiance(const glm::dvec3& org, const glm::dvec3& dir, double tfar, int depth,
                      double weight, Rng& rng, std::size_t& rays) const;
  void eyePath(const glm::dvec3& org, const glm::dvec3& dir, double tfar, int depth,
               const glm::dvec3& weight, std::uint32_t pixel, double r2, glm::dvec3& value,
               std::vector<HitPoint>& hits, std::size_t& rays) const;
  HdrImage renderProgressive(const PhotonMapper::PassCallback& afterPass);
};

void PhotonMapper::Impl::prepareSurfaces() {
  lo = glm::dvec3(std::numeric_limits<double>::max());
  hi = -lo;
  LightingState lit = scene.lighting;
  const bool cw = scene.raster.frontFace == FrontFace::Clockwise;
  surfaces.resize(scene.objects.size());
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    const Object& o = scene.objects[oi];
    Surface& s = surfaces[oi];
    s.mesh = o.mesh.get();
    const glm::mat4 eyeFromObject = scene.camera.viewFromWorld * o.worldFromObject;
    const glm::mat3 normalEye = glm::transpose(glm::inverse(glm::mat3(eyeFromObject)));
    for (const glm::vec3& v : s.mesh->positions) {
      const glm::vec4 e = eyeFromObject * glm::vec4(v, 1.0f);
      s.p.push_back(glm::vec3(e) / e.w);
      lo = glm::min(lo, glm::dvec3(s.p.back()));
      hi = glm::max(hi, glm::dvec3(s.p.back()));
    }
    if (scene.shading != Shading::Flat) {
      for (const glm::vec3& v : s.mesh->normals) {
        const glm::vec3 n = normalEye * v;
        const float len = glm::length(n);
        s.n.push_back(len > 0.0f ? n / len : glm::vec3(0.0f));
      }
    }
    glm::dvec3 olo(std::numeric_limits<double>::max()), ohi = -olo;
    for (std::size_t t = 0; t + 2 < s.mesh->indices.size(); t += 3) {
      const glm::dvec3 a(s.p[s.mesh->indices[t]]), b(s.p[s.mesh->indices[t + 1]]),
          c(s.p[s.mesh->indices[t + 2]]);
      const glm::dvec3 cr = glm::cross(b - a, c - a);
      const double len = glm::length(cr);
      s.area.push_back(0.5 * len);
      s.front.push_back(len > 0.0 ? glm::vec3(cr / len * (cw ? -1.0 : 1.0)) : glm::vec3(0.0f));
      for (const glm::dvec3& q : {a, b, c}) olo = glm::min(olo, q), ohi = glm::max(ohi, q);
    }
    if (!s.area.empty()) {  // the bounding sphere about the box's centre
      s.centre = (olo + ohi) * 0.5;
      for (std::size_t t = 0; t < s.mesh->indices.size(); ++t) {
        s.radius = std::max(s.radius, glm::length(glm::dvec3(s.p[s.mesh->indices[t]]) - s.centre));
      }
    }
    lit.front = o.front;
    lit.colorMaterial = o.colorMaterial;
    const MaterialColors m = effectiveMaterial(lit, Face::Front, o.color);
    s.rho = glm::clamp(glm::dvec3(glm::vec3(m.diffuse)), 0.0, 1.0);
    s.emission = glm::max(glm::dvec3(glm::vec3(m.emission)), 0.0);
    s.optics = o.optics;
    s.specular =
        o.optics.reflectance != glm::vec3(0.0f) || o.optics.transmittance != glm::vec3(0.0f);
  }
  diagonal = scene.objects.empty() || lo.x > hi.x ? 1.0 : std::max(glm::length(hi - lo), 1e-30);
  maxDepth = scene.trace.maxDepth;
  global.radius = settings.maxRadius > 0.0f ? settings.maxRadius : float(diagonal / 10.0);
  caustic.radius = settings.causticRadius > 0.0f ? settings.causticRadius : float(diagonal / 50.0);
  irradiancePoints.radius = global.radius;
}

// One Embree geometry per object (geomID = object index): mask 1 for every ray, 2 as well for
// the objects that cast shadows (shadow rays use mask 2).
void PhotonMapper::Impl::buildEmbree() {
  device = rtcNewDevice(nullptr);
  if (device == nullptr) throw std::runtime_error("Embree: rtcNewDevice failed");
  rtc = rtcNewScene(device);
  rtcSetSceneFlags(rtc, RTC_SCENE_FLAG_ROBUST);
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const Surface& s = surfaces[i];
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const std::size_t triangles = s.mesh->indices.size() / 3;
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), s.p.size()));
    auto* indices = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), triangles));
    if (vertices == nullptr || indices == nullptr) {
      rtcReleaseGeometry(g);
      throw std::runtime_error("Embree: rtcSetNewGeometryBuffer failed");
    }
    for (std::size_t v = 0; v < s.p.size(); ++v) {
      vertices[3 * v] = s.p[v].x, vertices[3 * v + 1] = s.p[v].y, vertices[3 * v + 2] = s.p[v].z;
    }
    std::copy(s.mesh->indices.begin(), s.mesh->indices.begin() + std::ptrdiff_t(3 * triangles),
              indices);
    rtcSetGeometryMask(g, scene.objects[i].castsShadows ? 3u : 1u);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(rtc, g, unsigned(i));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(rtc);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) {
    throw std::runtime_error("Embree: building the photon-mapping scene failed");
  }
}

void PhotonMapper::Impl::findEmitters() {
  const LightingState eye = eyeLighting(scene);
  const double radius = diagonal * 0.5;
  for (std::size_t i = 0; i < eye.lights.size(); ++i) {
    const Light& l = eye.lights[i];
    if (!l.enabled()) continue;
    Emitter e;
    e.light = i;
    e.intensity = glm::max(glm::dvec3(glm::vec3(l.diffuse())), 0.0);
    if (sum(e.intensity) <= 0.0) continue;
    e.spot = l.isSpot();
    e.spotDirection = glm::dvec3(l.spotDirection());
    if (glm::length(e.spotDirection) > 0.0) e.spotDirection = glm::normalize(e.spotDirection);
    e.spotExponent = l.spotExponent();
    e.cosCutoff = l.cosSpotCutoff();
    const glm::vec4 pos = l.position();
    if (pos.w == 0.0f) {
      e.kind = Emitter::Kind::Directional;
      const glm::dvec3 toLight = glm::dvec3(pos.x, pos.y, pos.z);
      if (!(glm::length(toLight) > 0.0)) continue;
      e.direction = -glm::normalize(toLight);
      // GL 2.1 §2.14.1: the spot applies to a directional light too, a constant factor.
      e.power = e.intensity * e.spotFactor(e.direction) * (kPi * radius * radius);
    } else {
      e.kind = Emitter::Kind::Point;
      e.position = glm::dvec3(glm::vec3(pos)) / double(pos.w);
      e.k0 = l.constantAttenuation(), e.k1 = l.linearAttenuation();
      e.k2 = l.quadraticAttenuation();
      // ∫ spot dω: 4π, or 2π ∫_c^1 μ^e dμ = 2π (1 − c^(e+1)) / (e + 1) inside the cutoff.
      const double c = std::max(0.0, e.cosCutoff);
      e.power = e.intensity * (e.spot ? 2.0 * kPi * (1.0 - std::pow(c, e.spotExponent + 1.0)) /
                                            (e.spotExponent + 1.0)
                                      : 4.0 * kPi);
    }
    emitters.push_back(e);
  }
  Emitter area;
  area.kind = Emitter::Kind::Area;
  for (std::size_t oi = 0; oi < surfaces.size(); ++oi) {
    const Surface& s = surfaces[oi];
    if (sum(s.emission) <= 0.0) continue;
    for (std::size_t t = 0; t < s.area.size(); ++t) {
      if (!(s.area[t] > 0.0)) continue;
      area.triangles.push_back({std::uint32_t(oi), std::uint32_t(t)});
      area.totalSum += sum(s.emission) * s.area[t];
      area.cdf.push_back(area.totalSum);
      area.power += s.emission * s.area[t];
    }
  }
  if (!area.triangles.empty()) {
    for (double& c : area.cdf) c /= area.totalSum;
    area.cdf.back() = 1.0;
    emitters.push_back(std::move(area));
  }
}

bool PhotonMapper::Impl::intersect(const glm::dvec3& org, const glm::dvec3& dir, double tfar,
                                   Hit& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = float(org.x), rh.ray.org_y = float(org.y), rh.ray.org_z = float(org.z);
  rh.ray.dir_x = float(dir.x), rh.ray.dir_y = float(dir.y), rh.ray.dir_z = float(dir.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = float(tfar);
  rh.ray.mask = 1u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(rtc, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  const Surface& s = surfaces[rh.hit.geomID];
  hit.object = int(rh.hit.geomID);
  hit.prim = rh.hit.primID;
  const double u = rh.hit.u, v = rh.hit.v;
  const std::uint32_t i0 = s.mesh->indices[3 * hit.prim], i1 = s.mesh->indices[3 * hit.prim + 1],
                      i2 = s.mesh->indices[3 * hit.prim + 2];
  hit.p = glm::dvec3(s.p[i0]) * (1.0 - u - v) + glm::dvec3(s.p[i1]) * u + glm::dvec3(s.p[i2]) * v;
  const glm::dvec3 front(s.front[hit.prim]);
  const glm::dvec3 d = glm::normalize(dir);
  hit.frontSeen = glm::dot(front, d) < 0.0;
  hit.ng = hit.frontSeen ? front : -front;
  hit.ns = hit.ng;
  if (!s.n.empty()) {
    const glm::dvec3 n =
        glm::dvec3(s.n[i0]) * (1.0 - u - v) + glm::dvec3(s.n[i1]) * u + glm::dvec3(s.n[i2]) * v;
    const double len = glm::length(n);
    if (len > 0.0) {
      hit.ns = n / len;
      if (glm::dot(hit.ns, d) > 0.0) hit.ns = -hit.ns;
    }
  }
  return true;
}

bool PhotonMapper::Impl::visible(const glm::dvec3& from, const glm::dvec3& to) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = float(from.x), ray.org_y = float(from.y), ray.org_z = float(from.z);
  ray.dir_x = float(to.x - from.x), ray.dir_y = float(to.y - from.y),
  ray.dir_z = float(to.z - from.z);
  ray.tnear = 0.0f;
  ray.tfar = 1.0f - 1e-4f;
  ray.mask = 2u;
  rtcOccluded1(rtc, &context, &ray);
  return ray.tfar >= 0.0f;
}

bool PhotonMapper::Impl::visibleAlong(const glm::dvec3& from, const glm::dvec3& dir) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = float(from.x), ray.org_y = float(from.y), ray.org_z = float(from.z);
  ray.dir_x = float(dir.x), ray.dir_y = float(dir.y), ray.dir_z = float(dir.z);
  ray.tnear = 0.0f;
  ray.tfar = std::numeric_limits<float>::infinity();
  ray.mask = 2u;
  rtcOccluded1(rtc, &context, &ray);
  return ray.tfar >= 0.0f;
}

// A photon's start: its origin, direction and power, one of `photons` from emitter e. For the
// global map the emitters are sampled as they emit (each photon: the power over the count).
// Toward the specular objects (the caustic map) directions are drawn uniformly from the cones
// (or discs, for a directional light) that cover their bounding spheres, one chosen at random,
// and the power is the emitted distribution over that mixture's density. False: nothing emitted.
bool PhotonMapper::Impl::emit(const Emitter& e, bool towardSpecular, double photons, Rng& rng,
                              glm::dvec3& org, glm::dvec3& dir, glm::dvec3& power) const {
  std::vector<const Surface*> targets;
  if (towardSpecular) {
    for (const Surface& s : surfaces) {
      if (s.specular && s.radius > 0.0) targets.push_back(&s);
    }
    if (targets.empty()) return false;
  }
  power = e.power / photons;
  if (e.kind == Emitter::Kind::Directional) {
    const glm::dvec3 centre = (lo + hi) * 0.5;
    double radius = diagonal * 0.5;
    glm::dvec3 c = centre;
    if (towardSpecular) {
      const Surface& s = *targets[std::min(targets.size() - 1,
                                           std::size_t(rng.uniform() * double(targets.size())))];
      c = s.centre, radius = s.radius;
    }
    glm::dvec3 t, b;
    frame(e.direction, t, b);
    const double r = radius * std::sqrt(rng.uniform()), phi = 2.0 * kPi * rng.uniform();
    org = c + (t * std::cos(phi) + b * std::sin(phi)) * r - e.direction * (diagonal * 2.0);
    dir = e.direction;
    if (towardSpecular) {
      // Power per area I·spot (the irradiance across the beam) over the point's density.
      double density = 0.0;  // of the point, per area, under the mixture of discs
      for (const Surface* s : targets) {
        const glm::dvec3 q = org - s->centre;
        const glm::dvec3 across = q - e.direction * glm::dot(q, e.direction);
        if (glm::length(across) <= s->radius) {
          density += 1.0 / (double(targets.size()) * kPi * s->radius * s->radius);
        }
      }
      if (!(density > 0.0)) return false;
      power = e.intensity * e.spotFactor(e.direction) / density / photons;
    }
    return true;
  }
  if (e.kind == Emitter::Kind::Point) {
    org = e.position;
    if (!towardSpecular) {
      if (!e.spot) {
        const double mu = 1.0 - 2.0 * rng.uniform();
        dir = aroundAxis(glm::dvec3(0.0, 0.0, 1.0), mu, rng.uniform());
      } else {
        // μ = cos θ ∝ μ^e on [c, 1]: μ = (c^(e+1) + u (1 − c^(e+1)))^(1/(e+1)).
        const double c = std::max(0.0, e.cosCutoff), a = e.spotExponent + 1.0;
        const double ca = std::pow(c, a);
        const double mu = std::pow(ca + rng.uniform() * (1.0 - ca), 1.0 / a);
        dir = aroundAxis(e.spotDirection, mu, rng.uniform());
      }
      return true;
    }
    // Uniform in one target's cone: I·spot / pdf per photon.
    const Surface& s =
        *targets[std::min(targets.size() - 1, std::size_t(rng.uniform() * double(targets.size())))];
    const glm::dvec3 toC = s.centre - org;
    const double dist = glm::length(toC);
    if (dist <= s.radius) {
      dir = aroundAxis(glm::dvec3(0.0, 0.0, 1.0), 1.0 - 2.0 * rng.uniform(), rng.uniform());
    } else {
      const double cosA = std::sqrt(std::max(0.0, 1.0 - s.radius * s.radius / (dist * dist)));
      dir = aroundAxis(toC / dist, 1.0 - rng.uniform() * (1.0 - cosA), rng.uniform());
    }
    double pdf = 0.0;
    for (const Surface* t : targets) {
      const glm::dvec3 tc = t->centre - org;
      const double td = glm::length(tc);
      if (td <= t->radius) {
        pdf += 1.0 / (double(targets.size()) * 4.0 * kPi);
        continue;
      }
      const double cosA = std::sqrt(std::max(0.0, 1.0 - t->radius * t->radius / (td * td)));
      if (glm::dot(dir, tc / td) >= cosA) {
        pdf += 1.0 / (double(targets.size()) * 2.0 * kPi * (1.0 - cosA));
      }
    }
    const double spot = e.spotFactor(dir);
    if (spot <= 0.0 || pdf <= 0.0) return false;
    power = e.intensity * (spot / pdf) / photons;
    return true;
  }
  // Area: a triangle by power, a point uniformly on it, a direction about its front normal.
  const Emitter::Triangle& tri = e.triangles[e.pick(rng.uniform())];
  const Surface& s = surfaces[tri.object];
  const std::uint32_t* idx = &s.mesh->indices[3 * std::size_t(tri.prim)];
  org = onTriangle(glm::dvec3(s.p[idx[0]]), glm::dvec3(s.p[idx[1]]), glm::dvec3(s.p[idx[2]]),
                   rng.uniform(), rng.uniform());
  const glm::dvec3 n(s.front[tri.prim]);
  org += n * epsilon(org);  // off the emitter, which the first ray must not hit
  if (!towardSpecular) {
    // The triangle's emission over the density it was chosen with (sum(E_t)·A_t / Σ, then 1/A_t).
    dir = cosineHemisphere(n, rng.uniform(), rng.uniform());
    power = s.emission * (e.totalSum / sum(s.emission)) / photons;
    return true;
  }
  const Surface& target =
      *targets[std::min(targets.size() - 1, std::size_t(rng.uniform() * double(targets.size())))];
  const glm::dvec3 toC = target.centre - org;
  const double dist = glm::length(toC);
  if (dist <= target.radius) {
    dir = cosineHemisphere(n, rng.uniform(), rng.uniform());
  } else {
    const double cosA =
        std::sqrt(std::max(0.0, 1.0 - target.radius * target.radius / (dist * dist)));
    dir = aroundAxis(toC / dist, 1.0 - rng.uniform() * (1.0 - cosA), rng.uniform());
  }
  const double cosL = glm::dot(dir, n);
  if (cosL <= 0.0) return false;
  double pdf = 0.0;  // the direction's, per steradian, under the mixture
  for (const Surface* t : targets) {
    const glm::dvec3 tc = t->centre - org;
    const double td = glm::length(tc);
    if (td <= t->radius) {
      pdf += cosL / kPi / double(targets.size());
      continue;
    }
    const double cosA = std::sqrt(std::max(0.0, 1.0 - t->radius * t->radius / (td * td)));
    if (glm::dot(dir, tc / td) >= cosA) {
      pdf += 1.0 / (double(targets.size()) * 2.0 * kPi * (1.0 - cosA));
    }
  }
  if (pdf <= 0.0) return false;
  // Flux = ∫∫ (E/π) cos θ dω dA: per photon (E_t/π)·cos θ / (p_A · pdf_ω), p_A = sum(E_t)/Σ.
  power = s.emission / kPi * cosL / pdf * (e.totalSum / sum(s.emission)) / photons;
  return true;
}

// Follows one photon: stored at every diffuse hit (global map) or at the diffuse hits of
// L S+ D paths (caustic map), then Russian roulette between the diffuse, mirror and refracted
// events by their mean reflectances, the survivor's power scaled by reflectance / probability.
void PhotonMapper::Impl::tracePhoton(PhotonPaths paths, glm::dvec3 org, glm::dvec3 dir,
                                     glm::dvec3 power, const Emitter* attenuating, Rng& rng,
                                     std::vector<Photon>& out) const {
  int specularBounces = 0;
  double tnear = 0.0;
  for (int bounce = 0; bounce < kMaxBounces; ++bounce) {
    Hit h;
    dir = glm::normalize(dir);
    if (!intersect(org + dir * tnear, dir, std::numeric_limits<double>::infinity(), h)) return;
    if (bounce == 0 && attenuating != nullptr) {
      // OpenGL's attenuation instead of the inverse square: the irradiance of the first hit is
      // I·att·spot·cos, as the local model's diffuse term.
      const double d = glm::length(h.p - org);
      power *= d * d * attenuating->attenuation(d);
    }
    const Surface& s = surfaces[std::size_t(h.object)];
    const bool causticMap = paths == PhotonPaths::Caustic;
    if (causticMap && bounce == 0 && !s.specular) return;  // not L S: the global map has it
    const bool store = paths == PhotonPaths::Global    ? true
                       : paths == PhotonPaths::Caustic ? specularBounces > 0
                                                       : bounce > 0;
    if (store && sum(s.rho) > 0.0) {
      out.push_back({glm::vec3(h.p), glm::vec3(h.ns), glm::vec3(dir), glm::vec3(power)});
    }
    Specular sp;
    if (s.specular) sp = specularAt(s, h, dir);
    double pd = mean(s.rho), pr = mean(sp.kr), pt = mean(sp.kt);
    const double total = pd + pr + pt;
    const double scale = total > 1.0 ? 1.0 / total : 1.0;
    pd *= scale, pr *= scale, pt *= scale;
    const double u = rng.uniform();
    const double eps = epsilon(h.p);
    if (u < pd) {
      if (causticMap) return;  // the caustic map ends at its first diffuse surface
      power *= s.rho / pd;
      org = h.p + h.ng * eps;
      dir = cosineHemisphere(h.ns, rng.uniform(), rng.uniform());
      if (glm::dot(dir, h.ng) <= 0.0) return;  // below the face: the shading normal's artefact
    } else if (u < pd + pr) {
      power *= sp.kr / pr;
      org = h.p + h.ng * eps;
      dir = sp.reflected;
      ++specularBounces;
    } else if (u < pd + pr + pt) {
      power *= sp.kt / pt;
      org = h.p - h.ng * eps;
      dir = sp.refracted;
      ++specularBounces;
    } else {
      return;  // absorbed
    }
    tnear = 0.0;
  }
}

void PhotonMapper::Impl::tracePhotons(bool causticMap, std::size_t count) {
  PhotonMap& map = causticMap ? caustic : global;
  (causticMap ? stats.emittedCaustic : stats.emittedGlobal) =
      emitPhotons(causticMap ? PhotonPaths::Caustic : PhotonPaths::Global, count, 0, map.photons,
                  causticMap ? nullptr : &emitted);
}

// `count` photons (of pass `pass`: each photon's stream is its index among all the passes'),
// appended to out in emission order; the power emitted added to *emittedOut. Returns the
// photons emitted.
std::size_t PhotonMapper::Impl::emitPhotons(PhotonPaths paths, std::size_t count, std::size_t pass,
                                            std::vector<Photon>& out,
                                            glm::dvec3* emittedOut) const {
  if (count == 0 || emitters.empty()) return 0;
  // Each emitter's photons in proportion to its power (Σ of RGB), at least one each; each
  // photon carries its emitter's power over its count (times its weight toward the targets).
  double total = 0.0;
  for (const Emitter& e : emitters) total += sum(e.power);
  if (!(total > 0.0)) return 0;
  std::vector<std::size_t> first{0};
  for (const Emitter& e : emitters) {
    first.push_back(
        first.back() +
        std::max<std::size_t>(1, std::size_t(std::llround(double(count) * sum(e.power) / total))));
  }
  const std::size_t photons = first.back();
  const std::size_t chunks = (photons + kChunk - 1) / kChunk;
  std::vector<std::vector<Photon>> stored(chunks);
  std::vector<glm::dvec3> emittedIn(chunks, glm::dvec3(0.0));
  const bool causticMap = paths == PhotonPaths::Caustic;
  const std::uint64_t stream = paths == PhotonPaths::Global ? 1 : causticMap ? 2 : 0;
  const std::uint64_t offset = std::uint64_t(pass) * std::uint64_t(photons);
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, chunks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t c = range.begin(); c != range.end(); ++c) {
            for (std::size_t i = c * kChunk; i < std::min(photons, (c + 1) * kChunk); ++i) {
              const std::size_t ei =
                  std::size_t(std::upper_bound(first.begin(), first.end(), i) - first.begin()) - 1;
              const Emitter& e = emitters[ei];
              Rng rng(std::uint64_t(settings.seed), ((offset + std::uint64_t(i)) << 2) | stream);
              glm::dvec3 org, dir, power;
              if (!emit(e, causticMap, double(first[ei + 1] - first[ei]), rng, org, dir, power)) {
                continue;
              }
              emittedIn[c] += power;
              tracePhoton(paths, org, dir, power, e.kind == Emitter::Kind::Point ? &e : nullptr,
                          rng, stored[c]);
            }
          }
        });
  });
  for (std::size_t c = 0; c < chunks; ++c) {
    out.insert(out.end(), stored[c].begin(), stored[c].end());
    if (emittedOut != nullptr) *emittedOut += emittedIn[c];
  }
  return photons;
}

glm::dvec3 PhotonMapper::Impl::estimate(const PhotonMap& map, const glm::vec3& p,
                                        const glm::vec3& n) const {
  const std::size_t k = std::size_t(settings.nearest);
  thread_local std::vector<std::uint32_t> index;
  thread_local std::vector<float> dist2;
  index.resize(k), dist2.resize(k);
  const std::size_t found = map.nearest(p, k, map.radius, index.data(), dist2.data());
  if (found == 0) return glm::dvec3(0.0);
  // r: the k-th photon's distance, or the search radius when fewer were found.
  const double r2 = found == k ? double(dist2[k - 1]) : double(map.radius) * double(map.radius);
  const double r = std::sqrt(r2);
  if (!(r > 0.0)) return glm::dvec3(0.0);
  glm::dvec3 e(0.0);
  for (std::size_t i = 0; i < found; ++i) {
    const Photon& ph = map.photons[index[i]];
    if (glm::dot(ph.n, n) < kNormalAgreement || glm::dot(ph.dir, n) >= 0.0f) continue;
    const double w = 1.0 - std::sqrt(double(dist2[i])) / (kCone * r);
    e += glm::dvec3(ph.power) * w;
  }
  // The cone filter's normalisation: ∫ w over the disc = (1 − 2/(3k)) π r².
  return e / ((1.0 - 2.0 / (3.0 * kCone)) * kPi * r2);
}

// Christensen's lookup: the irradiance precomputed at the nearest global photon on a surface
// facing the same way; the full estimate where there is none.
glm::dvec3 PhotonMapper::Impl::precomputed(const glm::dvec3& p, const glm::dvec3& n) const {
  constexpr std::size_t kCandidates = 8;
  std::array<std::uint32_t, kCandidates> index{};
  std::array<float, kCandidates> dist2{};
  const glm::vec3 pf(p), nf(n);
  // The nearest alone first: on a surface away from its edges it faces the same way.
  if (irradiancePoints.nearest(pf, 1, irradiancePoints.radius, index.data(), dist2.data()) == 1 &&
      glm::dot(irradiancePoints.photons[index[0]].n, nf) >= kNormalAgreement) {
    return glm::dvec3(irradiancePoints.photons[index[0]].power);
  }
  const std::size_t found = irradiancePoints.nearest(pf, kCandidates, irradiancePoints.radius,
                                                     index.data(), dist2.data());
  for (std::size_t i = 0; i < found; ++i) {
    const Photon& ph = irradiancePoints.photons[index[i]];
    if (glm::dot(ph.n, nf) >= kNormalAgreement) return glm::dvec3(ph.power);
  }
  return estimate(global, pf, nf);
}

// Next-event estimation: OpenGL's lights by their diffuse term times one shadow ray each; the
// area lights by direct_samples points on them (chosen by power, uniform on the triangle).
glm::dvec3 PhotonMapper::Impl::direct(const glm::dvec3& p, const glm::dvec3& n,
                                      const glm::dvec3& ng, Rng& rng, std::size_t& rays) const {
  glm::dvec3 e(0.0);
  const glm::dvec3 from = p + ng * epsilon(p);
  for (const Emitter& l : emitters) {
    if (l.kind == Emitter::Kind::Directional) {
      const double cosN = -glm::dot(n, l.direction);
      const double f = l.spotFactor(l.direction);
      if (cosN <= 0.0 || f <= 0.0) continue;
      ++rays;
      if (visibleAlong(from, -l.direction)) e += l.intensity * (f * cosN);
    } else if (l.kind == Emitter::Kind::Point) {
      const glm::dvec3 toLight = l.position - p;
      const double d = glm::length(toLight);
      if (!(d > 0.0)) continue;
      const glm::dvec3 L = toLight / d;
      const double cosN = glm::dot(n, L);
      const double f = l.spotFactor(-L) * l.attenuation(d);
      if (cosN <= 0.0 || f <= 0.0) continue;
      ++rays;
      if (visible(from, l.position)) e += l.intensity * (f * cosN);
    } else {
      const int count = settings.directSamples;
      glm::dvec3 area(0.0);
      for (int k = 0; k < count; ++k) {
        // Stratified: sample k's u in [k, k + 1) / count picks the triangle, and what is left
        // of it within the triangle's share of the CDF is the point's first coordinate.
        const double u = (k + rng.uniform()) / count;
        const std::size_t ti = l.pick(u);
        const double below = ti == 0 ? 0.0 : l.cdf[ti - 1];
        const double u1 = std::clamp((u - below) / std::max(l.cdf[ti] - below, 1e-300), 0.0, 1.0);
        const Emitter::Triangle& tri = l.triangles[ti];
        const Surface& s = surfaces[tri.object];
        const std::uint32_t* idx = &s.mesh->indices[3 * std::size_t(tri.prim)];
        const glm::dvec3 q = onTriangle(glm::dvec3(s.p[idx[0]]), glm::dvec3(s.p[idx[1]]),
                                        glm::dvec3(s.p[idx[2]]), u1, rng.uniform());
        const glm::dvec3 w = q - p;
        const double d2 = glm::dot(w, w);
        if (!(d2 > 0.0)) continue;
        const glm::dvec3 wn = w / std::sqrt(d2);
        const double cosX = glm::dot(n, wn), cosL = -glm::dot(glm::dvec3(s.front[tri.prim]), wn);
        if (cosX <= 0.0 || cosL <= 0.0) continue;
        ++rays;
        if (!visible(from, q)) continue;
        // E = ∫ (E_t/π) cos θ_x cos θ_l / d² dA, the point drawn with density sum(E_t)/Σ.
        area += s.emission * (cosX * cosL / (kPi * d2) * l.totalSum / sum(s.emission));
      }
      e += area / double(count);
    }
  }
  return e;
}

// What a final-gather ray brings back (π × radiance): at its first diffuse hit ρ times the
// global map's irradiance there; through mirrors and glass one path by Russian roulette. An
// emitter's own light is left out: the direct light and the caustics are counted elsewhere.
glm::dvec3 PhotonMapper::Impl::gatherValue(glm::dvec3 org, glm::dvec3 dir, Rng& rng,
                                           std::size_t& rays) const {
  glm::dvec3 weight(1.0), value(0.0);
  for (int depth = 0; depth <= maxDepth; ++depth) {
    Hit h;
    ++rays;
    if (!intersect(org, dir, std::numeric_limits<double>::infinity(), h)) break;
    const Surface& s = surfaces[std::size_t(h.object)];
    if (sum(s.rho) > 0.0) value += weight * s.rho * precomputed(h.p, h.ns);
    if (!s.specular) break;
    const glm::dvec3 d = glm::normalize(dir);
    const Specular sp = specularAt(s, h, d);
    const double pr = mean(sp.kr), pt = mean(sp.kt);
    if (pr + pt <= 0.0) break;
    const double u = rng.uniform() * (pr + pt);
    const double eps = epsilon(h.p);
    if (u < pr) {
      weight *= sp.kr * ((pr + pt) / pr);
      org = h.p + h.ng * eps, dir = sp.reflected;
    } else {
      weight *= sp.kt * ((pr + pt) / pt);
      org = h.p - h.ng * eps, dir = sp.refracted;
    }
  }
  return value;
}

glm::dvec3 PhotonMapper::Impl::radiance(const glm::dvec3& org, const glm::dvec3& dir, double tfar,
                                        int depth, double weight, Rng& rng,
                                        std::size_t& rays) const {
  Hit h;
  ++rays;
  if (!intersect(org, dir, tfar, h)) {
    return glm::dvec3(glm::vec3(scene.clearColor));  // as the ray tracer: the clear colour
  }
  const Surface& s = surfaces[std::size_t(h.object)];
  glm::dvec3 value = h.frontSeen ? s.emission : glm::dvec3(0.0);
  const double eps = epsilon(h.p);
  if (sum(s.rho) > 0.0) {
    glm::dvec3 e(0.0);
    if (weight >= double(kImportant)) {
      e += direct(h.p, h.ns, h.ng, rng, rays);
      if (!caustic.photons.empty()) e += estimate(caustic, glm::vec3(h.p), glm::vec3(h.ns));
      const int gathers = settings.gatherRays;
      if (gathers > 0) {
        // Stratified over (u1, u2): an m × ⌈n/m⌉ grid, m = ⌊√n⌋, jittered.
        const int m = std::max(1, int(std::sqrt(double(gathers))));
        glm::dvec3 indirect(0.0);
        const glm::dvec3 from = h.p + h.ng * eps;
        for (int g = 0; g < gathers; ++g) {
          const int rowsN = (gathers + m - 1) / m;
          const double u1 = (double(g % m) + rng.uniform()) / m;
          const double u2 = (double(g / m) + rng.uniform()) / rowsN;
          const glm::dvec3 w = cosineHemisphere(h.ns, u1, u2);
          if (glm::dot(w, h.ng) <= 0.0) continue;
          indirect += gatherValue(from, w, rng, rays);
        }
        // Cosine-distributed rays: E = π · mean(radiance) = mean(value).
        e += indirect / double(gathers);
      } else {
        // Without final gathering: the global map's estimate, less its direct and caustic
        // photons would be exact; the whole estimate replaces the three instead.
        e = estimate(global, glm::vec3(h.p), glm::vec3(h.ns));
      }
    } else {
      e = precomputed(h.p, h.ns);
    }
    value += s.rho * e;
  }
  if (s.specular && depth < maxDepth) {
    const glm::dvec3 d = glm::normalize(dir);
    const Specular sp = specularAt(s, h, d);
    const double wr = weight * std::max({sp.kr.x, sp.kr.y, sp.kr.z});
    const double wt = weight * std::max({sp.kt.x, sp.kt.y, sp.kt.z});
    if (wr > 1e-3) {
      value += sp.kr * radiance(h.p + h.ng * eps, sp.reflected,
                                std::numeric_limits<double>::infinity(), depth + 1, wr, rng, rays);
    }
    if (!sp.total && wt > 1e-3) {
      value += sp.kt * radiance(h.p - h.ng * eps, sp.refracted,
                                std::numeric_limits<double>::infinity(), depth + 1, wt, rng, rays);
    }
  }
  return value;
}

// Progressive photon mapping's eye pass: the eye ray followed through mirrors and glass as
// Whitted does (k_r·F and k_t·(1 − F) of each, to trace.max_depth bounces); at every surface
// with ρ > 0 a hit point of radius √r2 with the path's weight, what the path sees directly (the
// emission, the clear colour where it leaves) added to value.
void PhotonMapper::Impl::eyePath(const glm::dvec3& org, const glm::dvec3& dir, double tfar,
                                 int depth, const glm::dvec3& weight, std::uint32_t pixel,
                                 double r2, glm::dvec3& value, std::vector<HitPoint>& hits,
                                 std::size_t& rays) const {
  Hit h;
  ++rays;
  if (!intersect(org, dir, tfar, h)) {
    value += weight * glm::dvec3(glm::vec3(scene.clearColor));
    return;
  }
  const Surface& s = surfaces[std::size_t(h.object)];
  if (h.frontSeen) value += weight * s.emission;
  if (sum(s.rho) > 0.0) {
    HitPoint hp;
    hp.p = glm::vec3(h.p), hp.n = glm::vec3(h.ns), hp.ng = glm::vec3(h.ng);
    hp.weight = glm::vec3(weight * s.rho);
    hp.pixel = pixel;
    hp.r2 = r2;
    hits.push_back(hp);
  }
  if (s.specular && depth < maxDepth) {
    const glm::dvec3 d = glm::normalize(dir);
    const Specular sp = specularAt(s, h, d);
    const glm::dvec3 wr = weight * sp.kr, wt = weight * sp.kt;
    const double eps = epsilon(h.p);
    if (std::max({wr.x, wr.y, wr.z}) > 1e-3) {
      eyePath(h.p + h.ng * eps, sp.reflected, std::numeric_limits<double>::infinity(), depth + 1,
              wr, pixel, r2, value, hits, rays);
    }
    if (!sp.total && std::max({wt.x, wt.y, wt.z}) > 1e-3) {
      eyePath(h.p - h.ng * eps, sp.refracted, std::numeric_limits<double>::infinity(), depth + 1,
              wt, pixel, r2, value, hits, rays);
    }
  }
}

// Progressive photon mapping (Hachisuka, Ogaki & Jensen 2008): the hit points of the eye pass,
// then `passes` passes of photons_per_pass photons each. A pass's photons within a hit point's R
// (on a surface facing its way, arriving from its side), M of them with the power Φ, shrink it:
// N' = N + αM, R'² = R²·(N + αM)/(N + M), τ' = (τ + Φ)·R'²/R² — the density estimate's bias
// falls with R while its variance falls with N (the paper's eq. 10, 11 and 17). After k passes
// the irradiance is τ/(π R² k) (each pass's photons carry the lights' power). The direct light
// is not in the photons: each pass adds direct_samples shadow rays at each hit point, the
// photons start counting at their second hit, so the sum is the path tracer's.
HdrImage PhotonMapper::Impl::renderProgressive(const PhotonMapper::PassCallback& afterPass) {
  const auto start = std::chrono::steady_clock::now();
  stats = PhotonStats{};
  emitted = glm::dvec3(0.0);
  const int width = scene.width, height = scene.height;
  const glm::dmat4 viewFromClip =
      glm::inverse(glm::dmat4(scene.camera.clipFromView(float(width) / float(height))));
  const double r0 =
      settings.initialRadius > 0.0f ? double(settings.initialRadius) : diagonal / 100.0;
  std::vector<glm::dvec3> value(std::size_t(width) * std::size_t(height), glm::dvec3(0.0));
  std::vector<std::vector<HitPoint>> rowHits(std::size_t(std::max(height, 0)));
  std::atomic<std::size_t> rays{0};
  inArena([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, height, 1),
                      [&](const tbb::blocked_range<int>& range) {
                        std::size_t cast = 0;
                        for (int y = range.begin(); y != range.end(); ++y) {
                          for (int x = 0; x < width; ++x) {
                            // The pixel centre's ray from the near plane to the far plane, as
                            // render().
                            const double xNdc = 2.0 * (x + 0.5) / width - 1.0;
                            const double yNdc = 2.0 * (height - y - 0.5) / height - 1.0;
                            const glm::dvec4 n = viewFromClip * glm::dvec4(xNdc, yNdc, -1.0, 1.0);
                            const glm::dvec4 f = viewFromClip * glm::dvec4(xNdc, yNdc, 1.0, 1.0);
                            const glm::dvec3 pn = glm::dvec3(n) / n.w, pf = glm::dvec3(f) / f.w;
                            const auto pixel = std::uint32_t(y * width + x);
                            eyePath(pn, pf - pn, 1.0, 0, glm::dvec3(1.0), pixel, r0 * r0,
                                    value[pixel], rowHits[std::size_t(y)], cast);
                          }
                        }
                        rays += cast;
                      });
  });
  std::vector<HitPoint> hits;
  for (std::vector<HitPoint>& row : rowHits) {
    hits.insert(hits.end(), row.begin(), row.end());
    std::vector<HitPoint>().swap(row);
  }
  // The picture after k passes: what the eye paths see directly, and at each hit point its
  // weight times the shadow rays' mean and the photons' τ/(π R² k).
  auto picture = [&](int k) {
    std::vector<glm::dvec3> sum = value;
    for (const HitPoint& hp : hits) {
      sum[hp.pixel] += glm::dvec3(hp.weight) * ((hp.direct + hp.flux / (kPi * hp.r2)) / double(k));
    }
    HdrImage out(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) out.at(x, y) = glm::vec3(sum[std::size_t(y * width + x)]);
    }
    return out;
  };
  double traceMs = 0.0, buildMs = 0.0;
  std::vector<Photon> photons;
  PhotonGrid grid;
  const double alpha = settings.alpha;
  const int passes = settings.passes;
  for (int pass = 0; pass < passes; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    photons.clear();
    stats.emittedGlobal +=
        emitPhotons(PhotonPaths::Progressive, std::size_t(settings.photonsPerPass),
                    std::size_t(pass), photons, pass == 0 ? &emitted : nullptr);
    stats.storedGlobal += photons.size();
    const auto t1 = std::chrono::steady_clock::now();
    double r2max = 0.0;
    for (const HitPoint& hp : hits) r2max = std::max(r2max, hp.r2);
    grid.build(photons, std::max(2.0 * std::sqrt(r2max), 1e-30));
    const auto t2 = std::chrono::steady_clock::now();
    traceMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
    buildMs += std::chrono::duration<double, std::milli>(t2 - t1).count();
    inArena([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, hits.size(), 256),
          [&](const tbb::blocked_range<std::size_t>& range) {
            std::size_t cast = 0;
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
              HitPoint& hp = hits[i];
              Rng rng(std::uint64_t(settings.seed) | (std::uint64_t(pass) + 1) << 32,
                      (std::uint64_t(i) << 2) | 3u);
              hp.direct += direct(glm::dvec3(hp.p), glm::dvec3(hp.n), glm::dvec3(hp.ng), rng, cast);
              double m = 0.0;
              glm::dvec3 phi(0.0);
              grid.within(hp.p, hp.r2, [&](const Photon& ph, double) {
                if (glm::dot(ph.n, hp.n) < kNormalAgreement || glm::dot(ph.dir, hp.n) >= 0.0f) {
                  return;
                }
                m += 1.0;
                phi += glm::dvec3(ph.power);
              });
              if (m > 0.0) {
                const double ratio = (hp.count + alpha * m) / (hp.count + m);
                hp.flux = (hp.flux + phi) * ratio;
                hp.r2 *= ratio;
                hp.count += alpha * m;
              }
            }
            rays += cast;
          });
    });
    if (afterPass) afterPass(pass + 1, picture(pass + 1));
  }
  HdrImage image = picture(passes);
  stats.passes = passes;
  stats.hitPoints = hits.size();
  stats.rays = rays.load();
  stats.traceMilliseconds = traceMs;
  stats.buildMilliseconds = buildMs;
  stats.renderMilliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() -
      traceMs - buildMs;
  return image;
}

PhotonMapper::PhotonMapper(const Scene& scene, const PhotonSettings& settings, int threads)
    : impl_(std::make_unique<Impl>(scene, settings, threads)) {
  checkSettings(settings);
  Impl& m = *impl_;
  m.prepareSurfaces();
  m.buildEmbree();
  m.findEmitters();
  // Progressive photon mapping traces its photons pass by pass in render().
  if (settings.method == PhotonMethod::Progressive) return;
  const auto t0 = std::chrono::steady_clock::now();
  m.tracePhotons(false, std::size_t(settings.globalPhotons));
  m.tracePhotons(true, std::size_t(settings.causticPhotons));
  const auto t1 = std::chrono::steady_clock::now();
  m.global.build();
  m.caustic.build();
  // Christensen (1999): the irradiance at every kIrradianceStride-th global photon, once, for
  // the final gather's lookups (without final gathering, lookups use the full estimate).
  const std::size_t points =
      settings.gatherRays == 0
          ? 0
          : (m.global.photons.size() + kIrradianceStride - 1) / kIrradianceStride;
  m.irradiancePoints.photons.resize(points);
  m.inArena([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points, 256),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) {
                          Photon ph = m.global.photons[i * kIrradianceStride];
                          ph.power = glm::vec3(m.estimate(m.global, ph.p, ph.n));
                          m.irradiancePoints.photons[i] = ph;
                        }
                      });
  });
  m.irradiancePoints.build();
  const auto t2 = std::chrono::steady_clock::now();
  m.stats.storedGlobal = m.global.photons.size();
  m.stats.storedCaustic = m.caustic.photons.size();
  m.stats.irradiancePoints = points;
  m.stats.traceMilliseconds = std::chrono::duration<double, std::milli>(t1 - t0).count();
  m.stats.buildMilliseconds = std::chrono::duration<double, std::milli>(t2 - t1).count();
}

PhotonMapper::~PhotonMapper() = default;

glm::vec3 PhotonMapper::irradiance(PhotonMapKind map, const glm::vec3& pEye,
                                   const glm::vec3& nEye) const {
  return glm::vec3(
      impl_->estimate(map == PhotonMapKind::Global ? impl_->global : impl_->caustic, pEye, nEye));
}

glm::dvec3 PhotonMapper::emittedPower() const {
  return impl_->emitted;
}

std::vector<PhotonMapper::StoredPhoton> PhotonMapper::photons(PhotonMapKind map) const {
  const PhotonMap& m = map == PhotonMapKind::Global ? impl_->global : impl_->caustic;
  std::vector<StoredPhoton> out;
  out.reserve(m.photons.size());
  for (const Photon& ph : m.photons) out.push_back({ph.p, ph.power});
  return out;
}

const PhotonStats& PhotonMapper::stats() const {
  return impl_->stats;
}

HdrImage PhotonMapper::render(const PassCallback& afterPass) {
  Impl& m = *impl_;
  if (m.settings.method == PhotonMethod::Progressive) return m.renderProgressive(afterPass);
  const Scene& scene = m.scene;
  const auto start = std::chrono::steady_clock::now();
  HdrImage image(scene.width, scene.height);
  const glm::dmat4 viewFromClip =
      glm::inverse(glm::dmat4(scene.camera.clipFromView(float(scene.width) / float(scene.height))));
  std::atomic<std::size_t> rays{0};
  m.inArena([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, scene.height, 1), [&](const tbb::blocked_range<int>& range) {
          std::size_t cast = 0;
          for (int y = range.begin(); y != range.end(); ++y) {
            for (int x = 0; x < scene.width; ++x) {
              // The pixel centre's window position (GL: origin bottom left), from the near plane
              // (z_ndc = −1) to the far plane (+1): t ∈ [0, 1] is the view volume, as trace/.
              const double xNdc = 2.0 * (x + 0.5) / scene.width - 1.0;
              const double yNdc = 2.0 * (scene.height - y - 0.5) / scene.height - 1.0;
              const glm::dvec4 n = viewFromClip * glm::dvec4(xNdc, yNdc, -1.0, 1.0);
              const glm::dvec4 f = viewFromClip * glm::dvec4(xNdc, yNdc, 1.0, 1.0);
              const glm::dvec3 pn = glm::dvec3(n) / n.w, pf = glm::dvec3(f) / f.w;
              Rng rng(std::uint64_t(m.settings.seed),
                      (std::uint64_t(y) * std::uint64_t(scene.width) + std::uint64_t(x)) << 2 | 3u);
              image.at(x, y) = glm::vec3(m.radiance(pn, pf - pn, 1.0, 0, 1.0, rng, cast));
            }
          }
          rays += cast;
        });
  });
  m.stats.rays = rays.load();
  m.stats.renderMilliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (afterPass) afterPass(1, image);
  return image;
}

HdrImage renderPhotonMap(const Scene& scene, int threads, PhotonStats* stats) {
  PhotonMapper mapper(scene, scene.photon, threads);
  HdrImage image = mapper.render();
  if (stats != nullptr) *stats = mapper.stats();
  return image;
}

}  // namespace lightlab::global
