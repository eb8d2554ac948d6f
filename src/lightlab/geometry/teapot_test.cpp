// The Utah teapot: the transcribed data (306 points, 32 patches), GLUT's placement and size, and
// consistent outward orientation (signed volume against the volume of revolution of the body and
// lid profiles; vertex normals agreeing with the faces around them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "lightlab/geometry/mesh_checks_test.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/geometry/teapot_data.h"

namespace lightlab {
namespace {

using geometry_detail::kTeapotPatches;
using geometry_detail::kTeapotVertices;

TEST(TeapotData, Has306PointsAnd32PatchesOfValidIndices) {
  EXPECT_EQ(std::size(kTeapotVertices), 306u);
  EXPECT_EQ(std::size(kTeapotPatches), 32u);
  std::vector<bool> used(306, false);
  for (const auto& patch : kTeapotPatches) {
    for (int i : patch) {
      ASSERT_GE(i, 0);
      ASSERT_LT(i, 306);
      used[static_cast<std::size_t>(i)] = true;
    }
  }
  // Newell's table carries three lid points no patch uses (0, ±0.002, 3.15) and (±0.002, 0, 3.15).
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 4);
  EXPECT_EQ(kTeapotVertices[0][0], 1.4f);
  EXPECT_EQ(kTeapotVertices[305][1], -0.798f);
}

TEST(Teapot, IsWellFormedWithUnitNormalsAndNoDegenerateTriangles) {
  for (int grid : {1, 2, 10, 14}) {
    const Mesh m = teapot(1.0f, grid);
    testing::expectWellFormed(m);
    testing::expectUnitNormals(m);
    EXPECT_EQ(testing::degenerateCount(m, 1e-12f), 0u) << grid;
    for (const glm::vec3& n : m.normals) ASSERT_FALSE(std::isnan(n.x + n.y + n.z));
  }
}

TEST(Teapot, HasGlutsPlacementAndSize) {
  // glutSolidTeapot: data z ∈ [0, 3.15] → y = 0.5·size·(z − 1.5); the handle reaches data
  // x = −3, the spout's tip about 3.45, the body's widest radius is 2 (→ z = ±size).
  for (float size : {1.0f, 2.5f}) {
    const testing::Box b = testing::boundingBox(teapot(size, 10));
    EXPECT_NEAR(b.lo.y, -0.75f * size, 1e-5f * size);
    EXPECT_NEAR(b.hi.y, 0.825f * size, 1e-5f * size);
    EXPECT_NEAR(b.hi.x, 0.5f * 3.45f * size, 0.05f * size);  // spout tip
    EXPECT_NEAR(b.lo.x, -0.5f * 3.0f * size, 1e-5f * size);  // handle's outer corner
    EXPECT_NEAR(b.hi.z, 1.0f * size, 1e-5f * size);          // body radius 2 data units
    EXPECT_NEAR(b.lo.z, -1.0f * size, 1e-5f * size);
  }
}

// π ∫ r² dz along a cubic Bézier profile (r, z), by Simpson's rule.
double revolvedVolume(const glm::dvec2 (&b)[4]) {
  const auto at = [&](double t) {
    const double s = 1 - t;
    return s * s * s * b[0] + 3 * s * s * t * b[1] + 3 * s * t * t * b[2] + t * t * t * b[3];
  };
  const auto dAt = [&](double t) {
    const double s = 1 - t;
    return 3 * s * s * (b[1] - b[0]) + 6 * s * t * (b[2] - b[1]) + 3 * t * t * (b[3] - b[2]);
  };
  constexpr int kSteps = 1000;
  double v = 0;
  for (int k = 0; k <= kSteps; ++k) {
    const double t = static_cast<double>(k) / kSteps;
    const double w = (k == 0 || k == kSteps) ? 1 : (k % 2 ? 4 : 2);
    const glm::dvec2 p = at(t);
    v += w * std::numbers::pi * p.x * p.x * dAt(t).y;
  }
  return v / (3.0 * kSteps);
}

TEST(Teapot, IsConsistentlyOrientedOutward) {
  // The outer profile (r, z) from the bottom centre up to the knob, in data units: the volume of
  // revolution the rotationally symmetric patches enclose (the lid–rim gap is horizontal and
  // adds nothing). Handle and spout add a few percent.
  const glm::dvec2 profiles[][4] = {
      {{0, 0}, {1.425, 0}, {1.5, 0.075}, {1.5, 0.15}},                 // bottom
      {{1.5, 0.15}, {1.5, 0.225}, {2.0, 0.45}, {2.0, 0.9}},            // lower body
      {{2.0, 0.9}, {2.0, 1.35}, {1.75, 1.875}, {1.5, 2.4}},            // upper body
      {{1.5, 2.4}, {1.4375, 2.53125}, {1.3375, 2.53125}, {1.4, 2.4}},  // rim
      {{1.3, 2.4}, {1.3, 2.55}, {0.4, 2.55}, {0.2, 2.7}},              // lid
      {{0.2, 2.7}, {0, 2.85}, {0.8, 3.15}, {0, 3.15}},                 // knob
  };
  double revolved = 0;
  for (const auto& p : profiles) revolved += revolvedVolume(p);
  const double size = 2.0, scale = 0.5 * size;
  const Mesh m = teapot(static_cast<float>(size), 10);
  const double volume = testing::signedVolume(m) / (scale * scale * scale);
  EXPECT_GT(volume, revolved);
  EXPECT_LT(volume, 1.1 * revolved);

  // Vertex normals agree with the counter-clockwise faces around them.
  EXPECT_GE(testing::windingAgreement(m), 0.95);
  EXPECT_GE(testing::windingAgreement(teapot(1.0f, 3)), 0.95);
}

TEST(Teapot, LidTopAndBottomCentreHaveAxialNormals) {
  const Mesh m = teapot(1.0f, 8);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec3& p = m.positions[v];
    if (p.x == 0 && p.z == 0 && p.y > 0.8f) {
      EXPECT_GT(m.normals[v].y, 0.99f);  // lid top
    }
    if (p.x == 0 && p.z == 0 && p.y < -0.74f) {
      EXPECT_LT(m.normals[v].y, -0.99f);  // bottom
    }
  }
}

}  // namespace
}  // namespace lightlab
