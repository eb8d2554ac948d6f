// Every shape against the invariants (indices in range, non-degenerate triangles, unit normals,
// outward normals, winding agreeing with normals, closed where the solid is closed) and against
// GLUT's sizes (bounding boxes, radii), plus makeShape and the parameter errors.
#include "lightlab/geometry/shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab/geometry/mesh_checks_test.h"

namespace lightlab {
namespace {

const float kPi = std::numbers::pi_v<float>;

// How a shape's outward direction at p is defined: away from the origin (convex, centred), away
// from the torus's tube centre line, or straight up (the plane).
enum class Outward { FromOrigin, FromCentroid, FromTube, Up };

struct Case {
  std::string name;
  std::function<Mesh()> make;
  bool closed;
  Outward outward;
  glm::vec3 lo, hi;  // expected bounding box
  float boxEps;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class EveryShape : public ::testing::TestWithParam<Case> {};

TEST_P(EveryShape, IsWellFormedWithUnitNormalsAndNoDegenerateTriangles) {
  const Mesh m = GetParam().make();
  testing::expectWellFormed(m);
  testing::expectUnitNormals(m);
  EXPECT_EQ(testing::degenerateCount(m, 1e-9f), 0u);
  for (const glm::vec2& uv : m.texcoords) {
    EXPECT_TRUE(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1);
  }
}

TEST_P(EveryShape, NormalsPointOutward) {
  const Case& c = GetParam();
  const Mesh m = c.make();
  glm::vec3 centroid(0);
  for (const glm::vec3& p : m.positions) centroid += p / static_cast<float>(m.positions.size());
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec3& p = m.positions[v];
    glm::vec3 away;
    switch (c.outward) {
      case Outward::FromOrigin:
        away = p;
        break;
      case Outward::FromCentroid:
        away = p - centroid;
        break;
      case Outward::FromTube:
        away = p - glm::normalize(glm::vec3(p.x, p.y, 0));
        break;
      case Outward::Up:
        away = glm::vec3(0, 1, 0);
        break;
    }
    ASSERT_GT(glm::dot(m.normals[v], away), 0.0f) << "vertex " << v;
  }
}

TEST_P(EveryShape, CounterClockwiseWindingAgreesWithTheNormals) {
  EXPECT_DOUBLE_EQ(testing::windingAgreement(GetParam().make()), 1.0);
}

TEST_P(EveryShape, IsClosedWhereTheSolidIsClosed) {
  const Case& c = GetParam();
  const Mesh m = c.make();
  EXPECT_EQ(testing::isClosedAndOriented(m), c.closed);
  if (c.closed) {
    EXPECT_GT(testing::signedVolume(m), 0.0);
  }
}

TEST_P(EveryShape, HasGlutsSize) {
  const Case& c = GetParam();
  const testing::Box b = testing::boundingBox(c.make());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.lo[k], c.lo[k], c.boxEps) << "axis " << k;
    EXPECT_NEAR(b.hi[k], c.hi[k], c.boxEps) << "axis " << k;
  }
}

// Every name makeShape knows builds a mesh with its default parameters (the parameterized
// cases above also hold variants such as the open cylinder, which have no name of their own).
TEST(MakeShape, EveryNameBuildsWithTheDefaults) {
  for (const std::string& name : shapeNames()) {
    EXPECT_FALSE(makeShape(name, ShapeParams{}).indices.empty()) << name;
  }
  EXPECT_EQ(shapeNames().size(), 12u);
}

// Bounding boxes of the defaults-sized shapes as GLUT draws them; tessellations chosen so that
// the extremes are vertices (slices a multiple of 4).
const float kT = 1.0f / 3.0f, kR2 = std::sqrt(2.0f), kR6 = std::sqrt(6.0f);
const float kPhi = std::numbers::phi_v<float>;
const float kIcoX = 1.0f, kIcoR = 2.0f / std::sqrt(5.0f);
INSTANTIATE_TEST_SUITE_P(
    Shapes, EveryShape,
    ::testing::Values(Case{"uvSphere", [] { return uvSphere(2.0f, 32, 16); }, true,
                           Outward::FromOrigin, glm::vec3(-2), glm::vec3(2), 1e-5f},
                      Case{"icosphere", [] { return icosphere(2.0f, 3); }, true,
                           Outward::FromOrigin, glm::vec3(-2), glm::vec3(2), 2e-2f},
                      Case{"cube", [] { return cube(3.0f); }, true, Outward::FromOrigin,
                           glm::vec3(-1.5f), glm::vec3(1.5f), 0},
                      Case{"cylinder", [] { return cylinder(1.0f, 3.0f, 32, 4); }, true,
                           Outward::FromCentroid, glm::vec3(-1, -1, 0), glm::vec3(1, 1, 3), 1e-6f},
                      Case{"cylinderOpen", [] { return cylinder(1.0f, 3.0f, 32, 4, false); }, false,
                           Outward::FromCentroid, glm::vec3(-1, -1, 0), glm::vec3(1, 1, 3), 1e-6f},
                      Case{"cone", [] { return cone(1.0f, 2.0f, 32, 4); }, true,
                           Outward::FromCentroid, glm::vec3(-1, -1, 0), glm::vec3(1, 1, 2), 1e-6f},
                      Case{"torus", [] { return torus(0.25f, 1.0f, 16, 32); }, true,
                           Outward::FromTube, glm::vec3(-1.25f, -1.25f, -0.25f),
                           glm::vec3(1.25f, 1.25f, 0.25f), 1e-6f},
                      Case{"planeGrid", [] { return planeGrid(2.0f, 4.0f, 3, 5); }, false,
                           Outward::Up, glm::vec3(-1, 0, -2), glm::vec3(1, 0, 2), 1e-6f},
                      Case{"tetrahedron", [] { return tetrahedron(); }, true, Outward::FromOrigin,
                           glm::vec3(-kT, -kR2 / 3, -kR6 / 3), glm::vec3(1, 2 * kR2 / 3, kR6 / 3),
                           1e-6f},
                      Case{"octahedron", [] { return octahedron(); }, true, Outward::FromOrigin,
                           glm::vec3(-1), glm::vec3(1), 0},
                      Case{"dodecahedron", [] { return dodecahedron(); }, true, Outward::FromOrigin,
                           glm::vec3(-kPhi), glm::vec3(kPhi), 1e-6f},
                      Case{"icosahedron", [] { return icosahedron(); }, true, Outward::FromOrigin,
                           glm::vec3(-kIcoX, -kIcoR, -kIcoR* std::sin(0.4f * kPi)),
                           glm::vec3(kIcoX, kIcoR, kIcoR* std::sin(0.4f * kPi)), 1e-6f}),
    [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

TEST(Shapes, PolyhedraHaveGlutsRadiiAndFaceCounts) {
  const struct {
    Mesh mesh;
    float radius;
    std::size_t triangles;
  } solids[] = {{tetrahedron(), 1.0f, 4},
                {octahedron(), 1.0f, 8},
                {icosahedron(), 1.0f, 20},
                {dodecahedron(), std::sqrt(3.0f), 36}};
  for (const auto& s : solids) {
    EXPECT_EQ(testing::triangleCount(s.mesh), s.triangles);
    for (const glm::vec3& p : s.mesh.positions) EXPECT_NEAR(glm::length(p), s.radius, 1e-5f);
  }
}

TEST(Shapes, CubeHas24VerticesWithFaceNormals) {
  const Mesh m = cube(1.0f);
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(testing::triangleCount(m), 12u);
  EXPECT_NEAR(testing::signedVolume(m), 1.0, 1e-6);
  for (const glm::vec3& n : m.normals) {
    EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
  }
}

TEST(Shapes, SpheresApproachTheirVolumeAndHaveAnalyticNormals) {
  const double exact = 4.0 / 3.0 * std::numbers::pi * 8.0;
  const Mesh uv = uvSphere(2.0f, 128, 64), ico = icosphere(2.0f, 5);
  EXPECT_NEAR(testing::signedVolume(uv) / exact, 1.0, 2e-3);
  EXPECT_NEAR(testing::signedVolume(ico) / exact, 1.0, 2e-3);
  EXPECT_EQ(ico.positions.size(), 10u * 1024u + 2u);
  for (std::size_t v = 0; v < uv.positions.size(); ++v) {
    EXPECT_NEAR(glm::distance(uv.normals[v], uv.positions[v] / 2.0f), 0.0f, 1e-6f);
  }
  // GLUT's sphere has its poles on z.
  const testing::Box b = testing::boundingBox(uvSphere(1.0f, 3, 2));
  EXPECT_FLOAT_EQ(b.hi.z, 1.0f);
  EXPECT_FLOAT_EQ(b.lo.z, -1.0f);
}

TEST(Shapes, ConeNormalsAreAnalytic) {
  const Mesh m = cone(1.0f, 2.0f, 16, 2);
  // Side normal ∝ (h cosφ, h sinφ, r): at φ = 0, (2, 0, 1)/√5.
  EXPECT_NEAR(glm::distance(m.normals[0], glm::vec3(2, 0, 1) / std::sqrt(5.0f)), 0.0f, 1e-6f);
}

TEST(Shapes, TorusNormalsPointAwayFromTheTubeCentre) {
  const Mesh m = torus(0.5f, 2.0f, 8, 16);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec3& p = m.positions[v];
    const glm::vec3 centre = 2.0f * glm::normalize(glm::vec3(p.x, p.y, 0));
    EXPECT_NEAR(glm::distance(m.normals[v], (p - centre) / 0.5f), 0.0f, 1e-5f);
  }
  const double exact = 2.0 * std::numbers::pi * std::numbers::pi * 2.0 * 0.25;  // 2π²Rr²
  EXPECT_NEAR(testing::signedVolume(torus(0.5f, 2.0f, 64, 128)) / exact, 1.0, 5e-3);
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Shapes, RejectParametersNamingValueAndRange) {
  EXPECT_EQ(messageOf([] { uvSphere(1, 2, 8); }),
            "uvSphere: slices = 2 is invalid: expected [3, 4096]");
  EXPECT_EQ(messageOf([] { uvSphere(-1, 8, 8); }),
            "uvSphere: radius = -1 is invalid: expected a finite value > 0");
  EXPECT_EQ(messageOf([] { icosphere(1, 9); }),
            "icosphere: subdivisions = 9 is invalid: expected [0, 8]");
  EXPECT_EQ(messageOf([] { torus(1, 1, 8, 8); }),
            "torus: innerRadius = 1 is invalid: expected (0, outerRadius = 1)");
  EXPECT_EQ(messageOf([] { planeGrid(1, 1, 0, 1); }),
            "planeGrid: divisionsX = 0 is invalid: expected [1, 4096]");
  EXPECT_EQ(messageOf([] { teapot(1, 0); }), "teapot: grid = 0 is invalid: expected [1, 256]");
  EXPECT_THROW(cube(std::nanf("")), std::invalid_argument);
  EXPECT_THROW(cylinder(1, std::numeric_limits<float>::infinity(), 8, 1), std::invalid_argument);
  EXPECT_THROW(cone(1, 1, 8, 0), std::invalid_argument);
}

TEST(Shapes, MakeShapeKnowsEveryNameAndListsThemForUnknownOnes) {
  const std::vector<std::string> names = shapeNames();
  EXPECT_EQ(names.size(), 12u);
  for (const std::string& name : names) EXPECT_NO_THROW(makeShape(name, ShapeParams{}));
  ShapeParams p;
  p.size = 3;
  EXPECT_EQ(testing::boundingBox(makeShape("cube", p)).hi, glm::vec3(1.5f));
  EXPECT_EQ(messageOf([] { makeShape("sphere", ShapeParams{}); }),
            "makeShape: name = \"sphere\" is invalid: expected one of uvSphere, icosphere, cube, "
            "cylinder, cone, torus, planeGrid, teapot, tetrahedron, octahedron, dodecahedron, "
            "icosahedron");
  p.slices = 1;
  EXPECT_THROW(makeShape("uvSphere", p), std::invalid_argument);
}

}  // namespace
}  // namespace lightlab

namespace lightlab {
namespace {

TEST(MakeShape, RejectsTessellationsOverTheVertexBudget) {
  ShapeParams p;
  p.slices = 4096;
  p.stacks = 4096;  // each in range, together 16.8M vertices
  try {
    makeShape("uvSphere", p);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 4194304 vertices"), std::string::npos)
        << e.what();
  }
  p.slices = 1024;
  p.stacks = 512;
  EXPECT_NO_THROW(makeShape("uvSphere", p));
}

}  // namespace
}  // namespace lightlab
