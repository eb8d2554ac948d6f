// Hand-computed checks of the lecture's normals: face normal orientation, the three averaging
// weights on a two-triangle fan, welding, crease splitting and flat shading.
#include "lightlab/geometry/normals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab/geometry/mesh_checks_test.h"
#include "lightlab/geometry/shapes.h"

namespace lightlab {
namespace {

constexpr float kEps = 1e-6f;

void expectVecNear(const glm::vec3& a, const glm::vec3& b, float eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(FaceNormal, CounterClockwiseInTheXyPlaneFacesPlusZ) {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  expectVecNear(faceNormal(a, b, c), glm::vec3(0, 0, 1));
  expectVecNear(faceNormal(a, c, b), glm::vec3(0, 0, -1));  // clockwise: the back
  expectVecNear(faceNormal(b, c, a), glm::vec3(0, 0, 1));   // rotating the corners keeps it
}

TEST(FaceNormal, IsUnitLengthWhateverTheSize) {
  expectVecNear(faceNormal({0, 0, 0}, {0, 5, 0}, {0, 0, 7}), glm::vec3(1, 0, 0));
  expectVecNear(faceNormal({0, 0, 0}, {0, 0, 1e-3f}, {1e-3f, 0, 0}), glm::vec3(0, 1, 0));
}

TEST(FaceNormal, DegenerateTrianglesGiveZero) {
  EXPECT_EQ(faceNormal({1, 2, 3}, {1, 2, 3}, {4, 5, 6}), glm::vec3(0));
  EXPECT_EQ(faceNormal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), glm::vec3(0));  // collinear
}

// A mesh's triangle t has the face normal of its three corners, bit for bit: the normal that
// interpolated shading lights with in the CPU and GPU renderers and generated C code, and the
// one flatNormals gives each corner (zero for a degenerate triangle).
TEST(FaceNormal, OfAMeshTriangleIsTheFlatNormalOfItsCorners) {
  Mesh m = makeShape("teapot", ShapeParams{});
  m.positions.push_back(glm::vec3(1, 2, 3));  // a degenerate last triangle: one corner thrice
  const auto last = std::uint32_t(m.positions.size() - 1);
  m.normals.push_back(glm::vec3(0, 0, 1));
  if (!m.texcoords.empty()) m.texcoords.emplace_back(0.0f, 0.0f);
  if (!m.colors.empty()) m.colors.emplace_back(1.0f);
  m.indices.insert(m.indices.end(), {last, last, last});
  const Mesh flat = flatNormals(m);
  const std::size_t triangles = m.indices.size() / 3;
  ASSERT_EQ(flat.normals.size(), 3 * triangles);
  std::size_t mismatches = 0;
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::vec3 n = faceNormal(m, t);
    for (std::size_t k = 0; k < 3; ++k) {
      mismatches += std::memcmp(&n, &flat.normals[3 * t + k], sizeof n) != 0;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(faceNormal(m, triangles - 1), glm::vec3(0.0f));
}

// Vertex 0 at the origin is shared by index by two triangles:
//   T1 = (o, (1,0,0), (0,1,0)): normal +z, area 1/2, angle at o 90°;
//   T2 = (o, (0,2,0), (0,2,2)): normal +x, area 2,   angle at o 45°.
Mesh fan() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 2, 2}};
  m.indices = {0, 1, 2, 0, 3, 4};
  return m;
}

TEST(VertexNormals, UniformAreaAndAngleWeightsDifferAsComputedByHand) {
  Mesh m = fan();
  computeVertexNormals(m, NormalWeighting::Uniform);
  ASSERT_EQ(m.normals.size(), 5u);
  expectVecNear(m.normals[0], glm::vec3(1, 0, 1) / std::sqrt(2.0f));  // z + x
  expectVecNear(m.normals[1], glm::vec3(0, 0, 1));                    // only T1
  expectVecNear(m.normals[3], glm::vec3(1, 0, 0));                    // only T2

  computeVertexNormals(m, NormalWeighting::Area);
  expectVecNear(m.normals[0], glm::vec3(4, 0, 1) / std::sqrt(17.0f));  // 2·x + 0.5·z

  computeVertexNormals(m, NormalWeighting::Angle);
  expectVecNear(m.normals[0], glm::vec3(1, 0, 2) / std::sqrt(5.0f));  // (π/4)·x + (π/2)·z
}

TEST(VertexNormals, DefaultWeightingIsAngle) {
  Mesh a = fan(), b = fan();
  computeVertexNormals(a);
  computeVertexNormals(b, NormalWeighting::Angle);
  EXPECT_EQ(a.normals, b.normals);
}

TEST(VertexNormals, VerticesAreSharedByIndexOnly) {
  // Two triangles meeting at a right angle along the edge x = 0..1, but with their own copies
  // of the edge's vertices: each keeps its face normal until welded.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
  m.indices = {0, 1, 2, 3, 4, 5};
  computeVertexNormals(m);
  expectVecNear(m.normals[0], glm::vec3(0, 0, 1));
  expectVecNear(m.normals[3], glm::vec3(0, 1, 0));

  Mesh welded = weldVertices(m);
  EXPECT_EQ(welded.positions.size(), 4u);
  computeVertexNormals(welded);
  // Both faces have angle 90° at (0,0,0) and 45° at (1,0,0): equal weights, so the diagonal.
  expectVecNear(welded.normals[welded.indices[0]], glm::vec3(0, 1, 1) / std::sqrt(2.0f));
}

TEST(VertexNormals, RejectsBrokenMeshes) {
  Mesh m = fan();
  m.indices.push_back(0);
  EXPECT_EQ(messageOf([&] { computeVertexNormals(m); }),
            "computeVertexNormals: mesh.indices.size() = 7 is invalid: expected a multiple of 3");
  m = fan();
  m.indices[4] = 9;
  EXPECT_EQ(messageOf([&] { computeVertexNormals(m); }),
            "computeVertexNormals: mesh.indices[4] = 9 is invalid: expected [0, 4]");
}

TEST(Weld, KeepsTexcoordSeamsAndDropsCollapsedTriangles) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  m.texcoords = {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.5f}};
  m.indices = {0, 1, 2, 3, 1, 2};
  EXPECT_EQ(weldVertices(m).positions.size(), 4u);  // texcoords differ: the seam stays
  m.texcoords.clear();
  const Mesh welded = weldVertices(m);
  EXPECT_EQ(welded.positions.size(), 3u);
  EXPECT_EQ(welded.indices.size(), 6u);
  EXPECT_EQ(welded.normals.size(), 3u);  // computed, as the input had none
  m.indices = {0, 1, 3};                 // collapses once 0 and 3 merge
  EXPECT_TRUE(weldVertices(m).indices.empty());
}

Mesh cubeWithoutTexcoords() {
  Mesh m = cube(2.0f);
  m.texcoords.clear();
  return m;
}

TEST(Crease, CubeAt30DegreesKeepsItsSharpEdges) {
  const Mesh m = splitByCreaseAngle(cubeWithoutTexcoords(), 30.0f);
  testing::expectWellFormed(m);
  EXPECT_EQ(m.positions.size(), 24u);
  for (std::size_t t = 0; t < testing::triangleCount(m); ++t) {
    const glm::vec3 f =
        faceNormal(testing::corner(m, t, 0), testing::corner(m, t, 1), testing::corner(m, t, 2));
    for (int j = 0; j < 3; ++j) expectVecNear(m.normals[m.indices[3 * t + j]], f, 1e-5f);
  }
}

TEST(Crease, CubeAt100DegreesIsSmoothWithDiagonalNormals) {
  const Mesh m = splitByCreaseAngle(cubeWithoutTexcoords(), 100.0f);
  testing::expectWellFormed(m);
  EXPECT_EQ(m.positions.size(), 8u);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    // Angle weighting: each face meets the corner with 90° in total, however it is triangulated.
    expectVecNear(m.normals[v], glm::normalize(m.positions[v]), 1e-5f);
  }
  EXPECT_TRUE(testing::isClosedAndOriented(m));
}

TEST(Crease, CubeWithTexcoordsKeepsItsFaceSeams) {
  // Faces meeting at a corner share a texcoord only sometimes, so more than 8 vertices remain.
  const Mesh m = splitByCreaseAngle(cube(1.0f), 100.0f);
  EXPECT_GT(m.positions.size(), 8u);
  EXPECT_EQ(m.texcoords.size(), m.positions.size());
}

TEST(Crease, SphereStaysSmooth) {
  const Mesh sphere = uvSphere(1.0f, 32, 16);
  const Mesh m = splitByCreaseAngle(sphere, 30.0f);
  testing::expectWellFormed(m);
  testing::expectUnitNormals(m);
  // Nothing is split: every vertex the triangles use survives once (the pole rows each have one
  // unused copy, which is dropped).
  std::vector<bool> used(sphere.positions.size(), false);
  for (std::uint32_t i : sphere.indices) used[i] = true;
  EXPECT_EQ(m.positions.size(),
            static_cast<std::size_t>(std::count(used.begin(), used.end(), true)));
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_GT(glm::dot(m.normals[v], glm::normalize(m.positions[v])), 0.999f) << v;
  }
}

TEST(Crease, ZeroDegreesIsFlatPerPlane) {
  const Mesh m = splitByCreaseAngle(uvSphere(1.0f, 8, 4), 0.0f);
  EXPECT_DOUBLE_EQ(testing::windingAgreement(m), 1.0);
  for (std::size_t t = 0; t < testing::triangleCount(m); ++t) {
    const glm::vec3 f =
        faceNormal(testing::corner(m, t, 0), testing::corner(m, t, 1), testing::corner(m, t, 2));
    for (int j = 0; j < 3; ++j) expectVecNear(m.normals[m.indices[3 * t + j]], f, 1e-5f);
  }
}

TEST(Crease, ValidatesTheAngle) {
  EXPECT_EQ(messageOf([] { splitByCreaseAngle(cube(1.0f), -1.0f); }),
            "splitByCreaseAngle: creaseDegrees = -1 is invalid: expected [0, 180]");
  EXPECT_EQ(messageOf([] { splitByCreaseAngle(cube(1.0f), 180.5f); }),
            "splitByCreaseAngle: creaseDegrees = 180.5 is invalid: expected [0, 180]");
  EXPECT_THROW(splitByCreaseAngle(cube(1.0f), std::nanf("")), std::invalid_argument);
}

TEST(Flat, EveryTriangleGetsItsOwnVerticesWithTheFaceNormal) {
  const Mesh sphere = icosphere(1.0f, 1);
  const Mesh m = flatNormals(sphere);
  testing::expectWellFormed(m);
  EXPECT_EQ(m.positions.size(), sphere.indices.size());
  EXPECT_EQ(m.texcoords.size(), m.positions.size());
  for (std::size_t t = 0; t < testing::triangleCount(m); ++t) {
    const glm::vec3 f =
        faceNormal(testing::corner(m, t, 0), testing::corner(m, t, 1), testing::corner(m, t, 2));
    for (int j = 0; j < 3; ++j) EXPECT_EQ(m.normals[3 * t + j], f);
  }
}

}  // namespace
}  // namespace lightlab
