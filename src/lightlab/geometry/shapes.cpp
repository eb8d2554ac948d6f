#include "lightlab/geometry/shapes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <numbers>
#include <utility>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "lightlab/geometry/check.h"

namespace lightlab {
namespace {

using geometry_detail::kMaxDivisions;
using geometry_detail::requirePositive;
using geometry_detail::requireRange;

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

std::uint32_t vertexCount(const Mesh& m) {
  return static_cast<std::uint32_t>(m.positions.size());
}

void addVertex(Mesh& m, const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  m.texcoords.push_back(uv);
}

void addTriangle(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

// cos and sin of 2π·j/n for j in [0, n]; entry n repeats entry 0 exactly so that seams and caps
// produce bit-identical positions (which welding and closedness rely on).
struct Circle {
  std::vector<float> c, s;
  explicit Circle(int n, float offset = 0.0f) {
    for (int j = 0; j <= n; ++j) {
      const float a = kTwoPi * (static_cast<float>(j % n) + offset) / static_cast<float>(n);
      c.push_back(std::cos(a));
      s.push_back(std::sin(a));
    }
  }
};

float ratio(int i, int n) {
  return static_cast<float>(i) / static_cast<float>(n);
}

// Triangles of a (rows + 1) × (cols + 1) vertex grid starting at `first`, row-major. The grid's
// row direction × column direction must point outward; then (a, b, c), (a, c, d) with
// a = (i, j), b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1) are counter-clockwise outside.
// collapsedFirstRow / collapsedLastRow leave out the triangle that collapses where row 0 /
// row `rows` is a single point (a pole).
void gridTriangles(Mesh& m, std::uint32_t first, int rows, int cols, bool collapsedFirstRow,
                   bool collapsedLastRow) {
  const auto at = [&](int i, int j) {
    return first + static_cast<std::uint32_t>(i * (cols + 1) + j);
  };
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (!(collapsedLastRow && i == rows - 1)) addTriangle(m, a, b, c);
      if (!(collapsedFirstRow && i == 0)) addTriangle(m, a, c, d);
    }
  }
}

// A flat disc of the given radius at height z facing +z (up) or −z, as a fan around its centre.
void addDisc(Mesh& m, const Circle& circle, int slices, float radius, float z, bool up) {
  const glm::vec3 n(0.0f, 0.0f, up ? 1.0f : -1.0f);
  const std::uint32_t centre = vertexCount(m);
  addVertex(m, glm::vec3(0.0f, 0.0f, z), n, glm::vec2(0.5f));
  for (int j = 0; j <= slices; ++j) {
    const float c = circle.c[static_cast<std::size_t>(j)],
                s = circle.s[static_cast<std::size_t>(j)];
    // Seen from below the disc is mirrored, so flip s to keep the texture unmirrored.
    addVertex(m, glm::vec3(radius * c, radius * s, z), n,
              glm::vec2(0.5f + 0.5f * c, 0.5f + (up ? 0.5f : -0.5f) * s));
  }
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
    if (up) {
      addTriangle(m, centre, centre + 1 + j, centre + 2 + j);
    } else {
      addTriangle(m, centre, centre + 2 + j, centre + 1 + j);
    }
  }
}

// A convex polyhedron's faces, found from its vertices: every plane through three vertices that
// has all others on one side is a face; its vertices are sorted counter-clockwise about the
// outward normal. Exact enough in double for the Platonic solids.
struct HullFace {
  glm::dvec3 normal;
  std::vector<std::uint32_t> corners;
};

std::vector<HullFace> hullFaces(const std::vector<glm::dvec3>& v) {
  constexpr double kEps = 1e-9;
  std::vector<HullFace> faces;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        glm::dvec3 normal = glm::cross(v[j] - v[i], v[k] - v[i]);
        if (glm::length(normal) < kEps) continue;
        normal = glm::normalize(normal);
        double d = glm::dot(normal, v[i]);
        bool below = true, above = true;
        for (const glm::dvec3& p : v) {
          const double h = glm::dot(normal, p) - d;
          below = below && h <= kEps;
          above = above && h >= -kEps;
        }
        if (!below && !above) continue;
        if (!below) normal = -normal, d = -d;
        const bool known = std::any_of(faces.begin(), faces.end(), [&](const HullFace& f) {
          return glm::dot(f.normal, normal) > 1.0 - kEps;
        });
        if (known) continue;
        HullFace face{normal, {}};
        glm::dvec3 centre(0.0);
        for (std::size_t m = 0; m < n; ++m) {
          if (std::abs(glm::dot(normal, v[m]) - d) < kEps) {
            face.corners.push_back(static_cast<std::uint32_t>(m));
            centre += v[m];
          }
        }
        if (face.corners.size() < 3) continue;  // cannot happen: i, j, k lie on the plane
        centre /= static_cast<double>(face.corners.size());
        const glm::dvec3 e1 = glm::normalize(v[face.corners.front()] - centre);
        const glm::dvec3 e2 = glm::cross(normal, e1);  // e1 × e2 = normal: angles grow CCW
        const auto angle = [&](std::uint32_t m) {
          return std::atan2(glm::dot(v[m] - centre, e2), glm::dot(v[m] - centre, e1));
        };
        std::sort(face.corners.begin(), face.corners.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return angle(a) < angle(b); });
        faces.push_back(std::move(face));
      }
    }
  }
  return faces;
}

glm::vec3 toFloat(const glm::dvec3& p) {
  return glm::vec3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
}

// Flat-shaded polyhedron: each face its own vertices with the face normal, fanned into triangles.
Mesh flatPolyhedron(const std::vector<glm::dvec3>& vertices) {
  Mesh m;
  for (const HullFace& face : hullFaces(vertices)) {
    const std::uint32_t first = vertexCount(m);
    for (std::uint32_t c : face.corners) {
      addVertex(m, toFloat(vertices[c]), toFloat(face.normal), glm::vec2(0.0f));
    }
    for (std::uint32_t k = 1; k + 1 < face.corners.size(); ++k) {
      addTriangle(m, first, first + k, first + k + 1);
    }
  }
  return m;
}

// freeglut's icosahedron: vertices ±x and two pentagons at x = ±1/√5, radius 2/√5, the second
// turned by 36°.
std::vector<glm::dvec3> icosahedronVertices() {
  const double h = 1.0 / std::sqrt(5.0), r = 2.0 / std::sqrt(5.0);
  std::vector<glm::dvec3> v{{1.0, 0.0, 0.0}};
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 5.0;
    v.emplace_back(h, r * std::cos(a), r * std::sin(a));
  }
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + 0.5) / 5.0;
    v.emplace_back(-h, r * std::cos(a), r * std::sin(a));
  }
  v.emplace_back(-1.0, 0.0, 0.0);
  return v;
}

glm::vec2 sphericalTexcoord(const glm::vec3& unit) {
  const float s = std::atan2(unit.y, unit.x) / kTwoPi + 0.5f;
  const float t = 1.0f - std::acos(std::clamp(unit.z, -1.0f, 1.0f)) / std::numbers::pi_v<float>;
  return glm::vec2(s, t);
}

}  // namespace

Mesh uvSphere(float radius, int slices, int stacks) {
  requirePositive("uvSphere", "radius", radius);
  requireRange("uvSphere", "slices", slices, 3, kMaxDivisions);
  requireRange("uvSphere", "stacks", stacks, 2, kMaxDivisions);
  const Circle around(slices);
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    // Polar angle from +z; the poles are exact so that their vertices coincide.
    const float phi = std::numbers::pi_v<float> * ratio(i, stacks);
    const float sinPhi = (i == 0 || i == stacks) ? 0.0f : std::sin(phi);
    const float cosPhi = i == 0 ? 1.0f : i == stacks ? -1.0f : std::cos(phi);
    for (int j = 0; j <= slices; ++j) {
      const glm::vec3 n(sinPhi * around.c[static_cast<std::size_t>(j)],
                        sinPhi * around.s[static_cast<std::size_t>(j)], cosPhi);
      addVertex(m, radius * n, n, glm::vec2(ratio(j, slices), 1.0f - ratio(i, stacks)));
    }
  }
  // Rows run towards −z, columns counter-clockwise about z: south × east points outward.
  gridTriangles(m, 0, stacks, slices, true, true);
  return m;
}

Mesh icosphere(float radius, int subdivisions) {
  requirePositive("icosphere", "radius", radius);
  requireRange("icosphere", "subdivisions", subdivisions, 0, 8);
  const std::vector<glm::dvec3> base = icosahedronVertices();
  std::vector<glm::vec3> unit;
  for (const glm::dvec3& p : base) unit.push_back(toFloat(p));
  std::vector<std::uint32_t> tris;
  for (const HullFace& f : hullFaces(base))
    tris.insert(tris.end(), f.corners.begin(), f.corners.end());

  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t{0});
      if (inserted) {
        unit.push_back(glm::normalize(unit[a] + unit[b]));
        it->second = static_cast<std::uint32_t>(unit.size() - 1);
      }
      return it->second;
    };
    std::vector<std::uint32_t> next;
    next.reserve(tris.size() * 4);
    for (std::size_t t = 0; t < tris.size(); t += 3) {
      const std::uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    tris = std::move(next);
  }
  Mesh m;
  for (const glm::vec3& n : unit) addVertex(m, radius * n, n, sphericalTexcoord(n));
  m.indices = std::move(tris);
  return m;
}

Mesh cube(float size) {
  requirePositive("cube", "size", size);
  const float h = 0.5f * size;
  Mesh m;
  // Each face: outward normal n and tangents (u, v) with u × v = n, so the corners
  // −u−v, +u−v, +u+v, −u+v run counter-clockwise seen from outside.
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const glm::vec3 faces[6][3] = {{x, -z, y}, {-x, z, y}, {y, x, -z},
                                 {-y, x, z}, {z, x, y},  {-z, -x, y}};
  for (const auto& f : faces) {
    const glm::vec3 &n = f[0], &u = f[1], &v = f[2];
    const std::uint32_t first = vertexCount(m);
    const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k) {
      addVertex(m, h * (n + su[k] * u + sv[k] * v), n,
                glm::vec2(0.5f + 0.5f * su[k], 0.5f + 0.5f * sv[k]));
    }
    addTriangle(m, first, first + 1, first + 2);
    addTriangle(m, first, first + 2, first + 3);
  }
  return m;
}

Mesh cylinder(float radius, float height, int slices, int stacks, bool caps) {
  requirePositive("cylinder", "radius", radius);
  requirePositive("cylinder", "height", height);
  requireRange("cylinder", "slices", slices, 3, kMaxDivisions);
  requireRange("cylinder", "stacks", stacks, 1, kMaxDivisions);
  const Circle around(slices);
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    const float z = i == stacks ? height : height * ratio(i, stacks);
    for (int j = 0; j <= slices; ++j) {
      const glm::vec3 n(around.c[static_cast<std::size_t>(j)],
                        around.s[static_cast<std::size_t>(j)], 0.0f);
      addVertex(m, glm::vec3(radius * n.x, radius * n.y, z), n,
                glm::vec2(ratio(j, slices), ratio(i, stacks)));
    }
  }
  // Rows run up +z, columns counter-clockwise about z: up × east points inward, so the
  // triangles turn from the column direction (east) towards up instead.
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto at = [&](int r, int c) {
        return static_cast<std::uint32_t>(r * (slices + 1) + c);
      };
      const std::uint32_t a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      addTriangle(m, a, b, c);  // east × up = outward
      addTriangle(m, a, c, d);
    }
  }
  if (caps) {
    addDisc(m, around, slices, radius, 0.0f, false);
    addDisc(m, around, slices, radius, height, true);
  }
  return m;
}

Mesh cone(float base, float height, int slices, int stacks) {
  requirePositive("cone", "base", base);
  requirePositive("cone", "height", height);
  requireRange("cone", "slices", slices, 3, kMaxDivisions);
  requireRange("cone", "stacks", stacks, 1, kMaxDivisions);
  const Circle around(slices), middles(slices, 0.5f);
  // The side is r = base·(1 − z/height); the gradient of r − base·(1 − z/height) is
  // (cosφ, sinφ, base/height), i.e. ∝ (height·cosφ, height·sinφ, base).
  const auto sideNormal = [&](float c, float s) {
    return glm::normalize(glm::vec3(height * c, height * s, base));
  };
  Mesh m;
  for (int i = 0; i < stacks; ++i) {
    const float t = ratio(i, stacks);
    const float r = base * (1.0f - t), z = height * t;
    for (int j = 0; j <= slices; ++j) {
      const float c = around.c[static_cast<std::size_t>(j)],
                  s = around.s[static_cast<std::size_t>(j)];
      addVertex(m, glm::vec3(r * c, r * s, z), sideNormal(c, s), glm::vec2(ratio(j, slices), t));
    }
  }
  const std::uint32_t apex = vertexCount(m);
  for (int j = 0; j < slices; ++j) {
    const float c = middles.c[static_cast<std::size_t>(j)],
                s = middles.s[static_cast<std::size_t>(j)];
    addVertex(m, glm::vec3(0.0f, 0.0f, height), sideNormal(c, s),
              glm::vec2((static_cast<float>(j) + 0.5f) / static_cast<float>(slices), 1.0f));
  }
  const auto at = [&](int r, int c) { return static_cast<std::uint32_t>(r * (slices + 1) + c); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = at(i, j), b = at(i, j + 1);
      if (i == stacks - 1) {
        addTriangle(m, a, b, apex + static_cast<std::uint32_t>(j));
      } else {
        addTriangle(m, a, b, at(i + 1, j + 1));  // east × up = outward
        addTriangle(m, a, at(i + 1, j + 1), at(i + 1, j));
      }
    }
  }
  addDisc(m, around, slices, base, 0.0f, false);
  return m;
}

Mesh torus(float innerRadius, float outerRadius, int sides, int rings) {
  requirePositive("torus", "outerRadius", outerRadius);
  if (!(innerRadius > 0.0f && innerRadius < outerRadius)) {
    geometry_detail::fail("torus", "innerRadius", fmt::format("{}", innerRadius),
                          fmt::format("(0, outerRadius = {})", outerRadius));
  }
  requireRange("torus", "sides", sides, 3, kMaxDivisions);
  requireRange("torus", "rings", rings, 3, kMaxDivisions);
  const Circle ring(rings), side(sides);
  Mesh m;
  for (int i = 0; i <= rings; ++i) {
    const float cp = ring.c[static_cast<std::size_t>(i)], sp = ring.s[static_cast<std::size_t>(i)];
    for (int j = 0; j <= sides; ++j) {
      const float ct = side.c[static_cast<std::size_t>(j)],
                  st = side.s[static_cast<std::size_t>(j)];
      const glm::vec3 n(ct * cp, ct * sp, st);
      const glm::vec3 centre(outerRadius * cp, outerRadius * sp, 0.0f);
      addVertex(m, centre + innerRadius * n, n, glm::vec2(ratio(i, rings), ratio(j, sides)));
    }
  }
  // Rows go counter-clockwise about z, columns around the tube (outward, then +z): ∂p/∂φ × ∂p/∂θ
  // points away from the tube's centre line.
  gridTriangles(m, 0, rings, sides, false, false);
  return m;
}

Mesh planeGrid(float width, float depth, int divisionsX, int divisionsZ) {
  requirePositive("planeGrid", "width", width);
  requirePositive("planeGrid", "depth", depth);
  requireRange("planeGrid", "divisionsX", divisionsX, 1, kMaxDivisions);
  requireRange("planeGrid", "divisionsZ", divisionsZ, 1, kMaxDivisions);
  Mesh m;
  for (int k = 0; k <= divisionsZ; ++k) {
    for (int i = 0; i <= divisionsX; ++i) {
      const float s = ratio(i, divisionsX), t = ratio(k, divisionsZ);
      addVertex(m, glm::vec3(width * (s - 0.5f), 0.0f, depth * (t - 0.5f)), glm::vec3(0, 1, 0),
                glm::vec2(s, 1.0f - t));
    }
  }
  // Rows run +z, columns +x: +z × +x = +y.
  gridTriangles(m, 0, divisionsZ, divisionsX, false, false);
  return m;
}

Mesh tetrahedron() {
  const double r2 = std::sqrt(2.0), r6 = std::sqrt(6.0);
  return flatPolyhedron({{1.0, 0.0, 0.0},
                         {-1.0 / 3.0, 2.0 * r2 / 3.0, 0.0},
                         {-1.0 / 3.0, -r2 / 3.0, r6 / 3.0},
                         {-1.0 / 3.0, -r2 / 3.0, -r6 / 3.0}});
}

Mesh octahedron() {
  return flatPolyhedron({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}});
}

Mesh dodecahedron() {
  // (±1, ±1, ±1) and the cyclic permutations of (0, ±φ, ±1/φ): circumradius √3.
  const double phi = std::numbers::phi, inv = 1.0 / std::numbers::phi;
  std::vector<glm::dvec3> v;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) v.emplace_back(sx, sy, sz);
      v.emplace_back(0.0, sx * phi, sy * inv);
      v.emplace_back(sy * inv, 0.0, sx * phi);
      v.emplace_back(sx * phi, sy * inv, 0.0);
    }
  }
  return flatPolyhedron(v);
}

Mesh icosahedron() {
  return flatPolyhedron(icosahedronVertices());
}

std::vector<std::string> shapeNames() {
  return {"uvSphere",  "icosphere", "cube",        "cylinder",   "cone",         "torus",
          "planeGrid", "teapot",    "tetrahedron", "octahedron", "dodecahedron", "icosahedron"};
}

Mesh makeShape(std::string_view name, const ShapeParams& p) {
  using Maker = std::function<Mesh(const ShapeParams&)>;
  static const std::map<std::string_view, Maker> makers = {
      {"uvSphere", [](const ShapeParams& q) { return uvSphere(q.radius, q.slices, q.stacks); }},
      {"icosphere", [](const ShapeParams& q) { return icosphere(q.radius, q.subdivisions); }},
      {"cube", [](const ShapeParams& q) { return cube(q.size); }},
      {"cylinder",
       [](const ShapeParams& q) {
         return cylinder(q.radius, q.height, q.slices, q.stacks, q.caps);
       }},
      {"cone", [](const ShapeParams& q) { return cone(q.radius, q.height, q.slices, q.stacks); }},
      {"torus",
       [](const ShapeParams& q) { return torus(q.innerRadius, q.outerRadius, q.sides, q.rings); }},
      {"planeGrid",
       [](const ShapeParams& q) {
         return planeGrid(q.width, q.depth, q.divisionsX, q.divisionsZ);
       }},
      {"teapot", [](const ShapeParams& q) { return teapot(q.size, q.grid); }},
      {"tetrahedron", [](const ShapeParams&) { return tetrahedron(); }},
      {"octahedron", [](const ShapeParams&) { return octahedron(); }},
      {"dodecahedron", [](const ShapeParams&) { return dodecahedron(); }},
      {"icosahedron", [](const ShapeParams&) { return icosahedron(); }},
  };
  const auto it = makers.find(name);
  if (it == makers.end()) {
    geometry_detail::fail("makeShape", "name", fmt::format("\"{}\"", name),
                          fmt::format("one of {}", fmt::join(shapeNames(), ", ")));
  }
  // A budget on the tessellation, so that a scene file cannot ask for gigabytes (every count is
  // in range on its own, but 4096 × 4096 slices and stacks would be 16.8M vertices).
  const auto grid = [](int a, int b) { return (std::int64_t{a} + 1) * (std::int64_t{b} + 1); };
  std::int64_t vertices = 0;
  if (name == "uvSphere" || name == "cylinder" || name == "cone") {
    vertices = grid(p.slices, p.stacks);
  } else if (name == "torus") {
    vertices = grid(p.sides, p.rings);
  } else if (name == "planeGrid") {
    vertices = grid(p.divisionsX, p.divisionsZ);
  } else if (name == "teapot") {
    vertices = 32 * grid(p.grid, p.grid);
  }
  if (vertices > kMaxShapeVertices) {
    geometry_detail::fail("makeShape", "tessellation",
                          fmt::format("{} vertices for {}", vertices, name),
                          fmt::format("at most {} vertices", kMaxShapeVertices));
  }
  return it->second(p);
}

}  // namespace lightlab
