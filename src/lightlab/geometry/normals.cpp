#include "lightlab/geometry/normals.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab/geometry/check.h"

namespace lightlab {
namespace {

using geometry_detail::requireRange;
using geometry_detail::requireValidMesh;

std::size_t triangleCount(const Mesh& mesh) {
  return mesh.indices.size() / 3;
}

// The weight of triangle (p0, p1, p2) at its corner `corner` (0, 1 or 2).
float cornerWeight(NormalWeighting weighting, const glm::vec3& p0, const glm::vec3& p1,
                   const glm::vec3& p2, int corner) {
  switch (weighting) {
    case NormalWeighting::Uniform:
      return 1.0f;
    case NormalWeighting::Area:
      return 0.5f * glm::length(glm::cross(p1 - p0, p2 - p0));
    case NormalWeighting::Angle: {
      const glm::vec3& a = corner == 0 ? p0 : corner == 1 ? p1 : p2;
      const glm::vec3& b = corner == 0 ? p1 : corner == 1 ? p2 : p0;
      const glm::vec3& c = corner == 0 ? p2 : corner == 1 ? p0 : p1;
      const glm::vec3 e1 = b - a, e2 = c - a;
      // atan2(|e1 × e2|, e1 · e2) stays accurate for angles near 0 and π, unlike acos.
      return std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
    }
  }
  return 1.0f;
}

glm::vec3 normalizeOrZero(const glm::vec3& v) {
  const float len = glm::length(v);
  return len > 0.0f ? v / len : glm::vec3(0.0f);
}

// Everything but the normal of vertex v, as a lexicographically ordered key (== on floats, so
// −0 and +0 compare equal).
using VertexKey = std::array<float, 12>;
VertexKey vertexKey(const Mesh& mesh, std::uint32_t v, const glm::vec3& normal) {
  VertexKey k{};
  const glm::vec3& p = mesh.positions[v];
  k[0] = p.x, k[1] = p.y, k[2] = p.z;
  if (!mesh.texcoords.empty()) k[3] = mesh.texcoords[v].x, k[4] = mesh.texcoords[v].y;
  if (!mesh.colors.empty()) {
    const glm::vec4& c = mesh.colors[v];
    k[5] = c.r, k[6] = c.g, k[7] = c.b, k[8] = c.a;
  }
  k[9] = normal.x, k[10] = normal.y, k[11] = normal.z;
  return k;
}

// Appends vertex v of `from` to `to` with the given normal; returns its new index.
std::uint32_t appendVertex(Mesh& to, const Mesh& from, std::uint32_t v, const glm::vec3& normal) {
  to.positions.push_back(from.positions[v]);
  to.normals.push_back(normal);
  if (!from.texcoords.empty()) to.texcoords.push_back(from.texcoords[v]);
  if (!from.colors.empty()) to.colors.push_back(from.colors[v]);
  return static_cast<std::uint32_t>(to.positions.size() - 1);
}

}  // namespace

void computeVertexNormals(Mesh& mesh, NormalWeighting weighting) {
  requireValidMesh("computeVertexNormals", mesh, false);
  std::vector<glm::vec3> sums(mesh.positions.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t < triangleCount(mesh); ++t) {
    const std::uint32_t* tri = &mesh.indices[3 * t];
    const glm::vec3 &p0 = mesh.positions[tri[0]], &p1 = mesh.positions[tri[1]],
                    &p2 = mesh.positions[tri[2]];
    const glm::vec3 n = faceNormal(p0, p1, p2);
    if (n == glm::vec3(0.0f)) continue;
    for (int j = 0; j < 3; ++j) sums[tri[j]] += cornerWeight(weighting, p0, p1, p2, j) * n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < sums.size(); ++v) mesh.normals[v] = normalizeOrZero(sums[v]);
}

Mesh weldVertices(const Mesh& mesh) {
  requireValidMesh("weldVertices", mesh, false);
  const bool hasNormals = mesh.normals.size() == mesh.positions.size() && !mesh.positions.empty();
  Mesh out;
  std::map<VertexKey, std::uint32_t> firstOf;
  std::vector<std::uint32_t> remap(mesh.positions.size(), UINT32_MAX);
  auto mapped = [&](std::uint32_t v) {
    if (remap[v] == UINT32_MAX) {
      const auto [it, inserted] =
          firstOf.try_emplace(vertexKey(mesh, v, glm::vec3(0.0f)), std::uint32_t{0});
      if (inserted) {
        it->second = appendVertex(out, mesh, v, hasNormals ? mesh.normals[v] : glm::vec3(0.0f));
      }
      remap[v] = it->second;
    }
    return remap[v];
  };
  for (std::size_t t = 0; t < triangleCount(mesh); ++t) {
    const std::uint32_t a = mapped(mesh.indices[3 * t]), b = mapped(mesh.indices[3 * t + 1]),
                        c = mapped(mesh.indices[3 * t + 2]);
    if (a == b || b == c || c == a) continue;
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  if (!hasNormals) computeVertexNormals(out, NormalWeighting::Angle);
  return out;
}

Mesh splitByCreaseAngle(const Mesh& mesh, float creaseDegrees, NormalWeighting weighting) {
  requireRange("splitByCreaseAngle", "creaseDegrees", creaseDegrees, 0.0f, 180.0f);
  requireValidMesh("splitByCreaseAngle", mesh, false);
  const std::size_t triangles = triangleCount(mesh);

  // Group vertices by position so that faces around a position see each other across seams.
  std::map<std::array<float, 3>, std::uint32_t> groupOf;
  std::vector<std::uint32_t> group(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3& p = mesh.positions[v];
    group[v] = groupOf.try_emplace({p.x, p.y, p.z}, static_cast<std::uint32_t>(groupOf.size()))
                   .first->second;
  }
  struct Corner {
    std::uint32_t triangle;
    float weight;
  };
  std::vector<std::vector<Corner>> around(groupOf.size());
  std::vector<glm::vec3> faceNormals(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t* tri = &mesh.indices[3 * t];
    const glm::vec3 &p0 = mesh.positions[tri[0]], &p1 = mesh.positions[tri[1]],
                    &p2 = mesh.positions[tri[2]];
    faceNormals[t] = faceNormal(p0, p1, p2);
    if (faceNormals[t] == glm::vec3(0.0f)) continue;
    for (int j = 0; j < 3; ++j) {
      around[group[tri[j]]].push_back(
          {static_cast<std::uint32_t>(t), cornerWeight(weighting, p0, p1, p2, j)});
    }
  }

  // Two unit normals are within the crease angle when their dot product is at least its cosine;
  // the small slack keeps coplanar faces together at creaseDegrees = 0 despite rounding.
  const float cosCrease = std::cos(creaseDegrees * std::numbers::pi_v<float> / 180.0f) - 1e-6f;
  Mesh out;
  std::map<VertexKey, std::uint32_t> vertexOf;
  out.indices.reserve(mesh.indices.size());
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::vec3& own = faceNormals[t];
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t v = mesh.indices[3 * t + static_cast<std::size_t>(j)];
      glm::vec3 sum(0.0f);
      for (const Corner& c : around[group[v]]) {
        const glm::vec3& n = faceNormals[c.triangle];
        if (own == glm::vec3(0.0f) || glm::dot(own, n) >= cosCrease) sum += c.weight * n;
      }
      glm::vec3 normal = normalizeOrZero(sum);
      if (normal == glm::vec3(0.0f)) normal = own;
      const auto [it, inserted] =
          vertexOf.try_emplace(vertexKey(mesh, v, normal), std::uint32_t{0});
      if (inserted) it->second = appendVertex(out, mesh, v, normal);
      out.indices.push_back(it->second);
    }
  }
  return out;
}

Mesh flatNormals(const Mesh& mesh) {
  requireValidMesh("flatNormals", mesh, false);
  Mesh out;
  out.indices.reserve(mesh.indices.size());
  for (std::size_t t = 0; t < triangleCount(mesh); ++t) {
    const std::uint32_t* tri = &mesh.indices[3 * t];
    const glm::vec3 n =
        faceNormal(mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]);
    for (int j = 0; j < 3; ++j) out.indices.push_back(appendVertex(out, mesh, tri[j], n));
  }
  return out;
}

}  // namespace lightlab
