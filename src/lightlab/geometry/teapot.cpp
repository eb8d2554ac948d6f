#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "lightlab/geometry/check.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/geometry/teapot_data.h"

namespace lightlab {
namespace {

using geometry_detail::kTeapotPatchCount;
using geometry_detail::kTeapotPatches;
using geometry_detail::kTeapotVertices;

using Patch = std::array<glm::vec3, 16>;  // row-major: row = v, column = u

Patch loadPatch(int patch) {
  Patch p;
  for (std::size_t k = 0; k < 16; ++k) {
    const float* v = kTeapotVertices[kTeapotPatches[patch][k]];
    p[k] = glm::vec3(v[0], v[1], v[2]);
  }
  return p;
}

// A cubic Bézier curve and its derivative at t by de Casteljau's algorithm, which reproduces
// coincident control points exactly (lerping equal points gives the same point), so the rows the
// data collapses to a point (lid top, bottom centre) tessellate to exactly one position.
struct CurvePoint {
  glm::vec3 p, dp;
};
CurvePoint bezier(const glm::vec3& b0, const glm::vec3& b1, const glm::vec3& b2,
                  const glm::vec3& b3, float t) {
  const auto lerp = [t](const glm::vec3& a, const glm::vec3& b) { return a + t * (b - a); };
  const glm::vec3 c0 = lerp(b0, b1), c1 = lerp(b1, b2), c2 = lerp(b2, b3);
  const glm::vec3 d0 = lerp(c0, c1), d1 = lerp(c1, c2);
  return {lerp(d0, d1), 3.0f * (d1 - d0)};
}

struct SurfacePoint {
  glm::vec3 p, du, dv;
};
SurfacePoint evaluate(const Patch& b, float u, float v) {
  CurvePoint rows[4];
  for (std::size_t r = 0; r < 4; ++r) {
    rows[r] = bezier(b[4 * r], b[4 * r + 1], b[4 * r + 2], b[4 * r + 3], u);
  }
  const CurvePoint alongV = bezier(rows[0].p, rows[1].p, rows[2].p, rows[3].p, v);
  const CurvePoint duAlongV = bezier(rows[0].dp, rows[1].dp, rows[2].dp, rows[3].dp, v);
  return {alongV.p, duAlongV.p, alongV.dp};
}

// The unnormalized normal ∂p/∂u × ∂p/∂v. In Newell's data it points outward on every one of the
// 32 patches (the often-quoted mirroring concerns the 10-patch GLUT table, which reflects the rim,
// body, lid and bottom); geometry_test checks the orientation through the signed volume.
glm::vec3 rawNormal(const SurfacePoint& s) {
  return glm::cross(s.du, s.dv);
}

// GLUT's placement (glutSolidTeapot: glRotatef(270, 1, 0, 0); glScalef(0.5·size);
// glTranslatef(0, 0, −1.5)): the data's z axis becomes +y, its y axis −z.
glm::vec3 toGlut(const glm::vec3& v) {
  return glm::vec3(v.x, v.z, -v.y);
}

}  // namespace

Mesh teapot(float size, int grid) {
  geometry_detail::requirePositive("teapot", "size", size);
  geometry_detail::requireRange("teapot", "grid", grid, 1, 256);
  const float scale = 0.5f * size;
  const int n = grid + 1;
  const float step = 1.0f / static_cast<float>(grid);
  Mesh m;
  for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
    const Patch b = loadPatch(patch);
    const auto first = static_cast<std::uint32_t>(m.positions.size());
    std::vector<glm::vec3> normals;
    std::vector<std::size_t> missing;
    glm::vec3 average(0.0f);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        // The last sample is exactly 1 so that neighbouring patches share their edge points.
        const float u = j == grid ? 1.0f : static_cast<float>(j) * step;
        const float v = i == grid ? 1.0f : static_cast<float>(i) * step;
        const SurfacePoint s = evaluate(b, u, v);
        glm::vec3 normal = rawNormal(s);
        if (glm::length(normal) < 1e-6f) {
          // Where a row of control points collapses to a point, ∂p/∂u vanishes; the normal there
          // is the limit of its neighbours', so take it a little way towards the patch centre.
          constexpr float kNudge = 1e-3f;
          normal = rawNormal(evaluate(b, u + kNudge * (0.5f - u), v + kNudge * (0.5f - v)));
        }
        if (glm::length(normal) < 1e-12f) {
          missing.push_back(normals.size());
          normal = glm::vec3(0.0f);
        } else {
          normal = glm::normalize(normal);
          average += normal;
        }
        normals.push_back(normal);
        m.positions.push_back(scale * toGlut(s.p - glm::vec3(0.0f, 0.0f, 1.5f)));
        m.texcoords.emplace_back(u, v);
      }
    }
    for (std::size_t k : missing) normals[k] = glm::normalize(average);  // last resort
    for (const glm::vec3& normal : normals) m.normals.push_back(toGlut(normal));

    // Rows run along v, columns along u; (a, d, c) and (a, c, b) turn from ∂u towards ∂v, so they
    // are counter-clockwise seen from the side ∂p/∂u × ∂p/∂v points to.
    const auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * n + j); };
    const auto addUnlessCollapsed = [&](std::uint32_t p0, std::uint32_t p1, std::uint32_t p2) {
      const glm::vec3 &q0 = m.positions[p0], &q1 = m.positions[p1], &q2 = m.positions[p2];
      // Zero area where a row of control points collapses (lid top, bottom centre) and, at
      // grid 1, where a half-tube patch's four corners lie on one line.
      if (glm::length(glm::cross(q1 - q0, q2 - q0)) <= 1e-12f * scale * scale) return;
      m.indices.insert(m.indices.end(), {p0, p1, p2});
    };
    for (int i = 0; i < grid; ++i) {
      for (int j = 0; j < grid; ++j) {
        const std::uint32_t a = at(i, j), bb = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        addUnlessCollapsed(a, d, c);
        addUnlessCollapsed(a, c, bb);
      }
    }
  }
  return m;
}

}  // namespace lightlab
