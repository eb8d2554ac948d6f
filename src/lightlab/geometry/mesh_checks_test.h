// Test-only: invariants every mesh of this module must satisfy (indices in range, unit normals,
// winding agreeing with normals, closedness after welding) and the measures the tests compare
// with closed forms (bounding box, signed volume by the divergence theorem).
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "lightlab/geometry/mesh.h"
#include "lightlab/geometry/normals.h"

namespace lightlab::testing {

inline std::size_t triangleCount(const Mesh& m) {
  return m.indices.size() / 3;
}

inline glm::vec3 corner(const Mesh& m, std::size_t t, int j) {
  return m.positions[m.indices[3 * t + static_cast<std::size_t>(j)]];
}

inline float triangleArea(const Mesh& m, std::size_t t) {
  return 0.5f * glm::length(glm::cross(corner(m, t, 1) - corner(m, t, 0),
                                       corner(m, t, 2) - corner(m, t, 0)));
}

/// Sizes agree, every index addresses a vertex.
inline void expectWellFormed(const Mesh& m) {
  ASSERT_EQ(m.indices.size() % 3, 0u);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_TRUE(m.texcoords.empty() || m.texcoords.size() == m.positions.size());
  ASSERT_TRUE(m.colors.empty() || m.colors.size() == m.positions.size());
  ASSERT_GT(m.indices.size(), 0u);
  for (std::uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
}

/// |n| = 1 ± 1e-4 for every vertex normal.
inline void expectUnitNormals(const Mesh& m) {
  for (std::size_t v = 0; v < m.normals.size(); ++v) {
    ASSERT_NEAR(glm::length(m.normals[v]), 1.0f, 1e-4f) << "vertex " << v;
  }
}

/// Number of triangles whose area is below `minArea`.
inline std::size_t degenerateCount(const Mesh& m, float minArea) {
  std::size_t n = 0;
  for (std::size_t t = 0; t < triangleCount(m); ++t) n += triangleArea(m, t) < minArea ? 1 : 0;
  return n;
}

/// Fraction of triangle corners whose vertex normal lies on the side the counter-clockwise
/// winding faces (faceNormal · vertex normal > 0).
inline double windingAgreement(const Mesh& m) {
  std::size_t agree = 0, total = 0;
  for (std::size_t t = 0; t < triangleCount(m); ++t) {
    const glm::vec3 f = faceNormal(corner(m, t, 0), corner(m, t, 1), corner(m, t, 2));
    for (int j = 0; j < 3; ++j) {
      agree += glm::dot(f, m.normals[m.indices[3 * t + static_cast<std::size_t>(j)]]) > 0 ? 1 : 0;
      ++total;
    }
  }
  return static_cast<double>(agree) / static_cast<double>(total);
}

/// The mesh welded by position alone (texcoord and colour seams ignored).
inline Mesh weldedByPosition(Mesh m) {
  m.texcoords.clear();
  m.colors.clear();
  return weldVertices(m);
}

/// Closed and consistently oriented: after welding by position, every directed edge occurs once
/// and its reverse once (so every edge is shared by exactly two triangles that agree on winding).
inline bool isClosedAndOriented(const Mesh& mesh) {
  const Mesh m = weldedByPosition(mesh);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t < triangleCount(m); ++t) {
    for (std::size_t j = 0; j < 3; ++j) {
      ++directed[{m.indices[3 * t + j], m.indices[3 * t + (j + 1) % 3]}];
    }
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

/// Σ p0 · (p1 × p2) / 6: the enclosed volume of a closed, outward-wound mesh.
inline double signedVolume(const Mesh& m) {
  double v = 0;
  for (std::size_t t = 0; t < triangleCount(m); ++t) {
    v += static_cast<double>(
        glm::dot(corner(m, t, 0), glm::cross(corner(m, t, 1), corner(m, t, 2))));
  }
  return v / 6.0;
}

struct Box {
  glm::vec3 lo{1e30f}, hi{-1e30f};
};
inline Box boundingBox(const Mesh& m) {
  Box b;
  for (const glm::vec3& p : m.positions) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
  return b;
}

}  // namespace lightlab::testing
