#include "lightlab/scene/model_import.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace lightlab {
namespace {

// LIGHTLAB_EXAMPLES_DIR is <repo>/examples; the model files live in <repo>/tests/data/models.
const std::filesystem::path kModels =
    std::filesystem::path(LIGHTLAB_EXAMPLES_DIR).parent_path() / "tests" / "data" / "models";

// The message of the InputError that importing `path` throws.
std::string errorOf(const std::filesystem::path& path) {
  try {
    importModel(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::size_t triangles(const ImportedModel& model) {
  std::size_t n = 0;
  for (const ImportedPart& part : model.parts) n += part.mesh->indices.size() / 3;
  return n;
}

void expectNear(const glm::vec4& a, const glm::vec4& b, float eps = 1e-5f) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], eps) << "component " << i;
}

// The Mesh contract: one normal per position, unit length; texcoords/colors empty or one per
// position; indices 3 per triangle, all in range.
void expectWellFormed(const Mesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  EXPECT_TRUE(mesh.texcoords.empty() || mesh.texcoords.size() == mesh.positions.size());
  EXPECT_TRUE(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size());
  EXPECT_EQ(mesh.indices.size() % 3, 0u);
  for (std::uint32_t i : mesh.indices) EXPECT_LT(i, mesh.positions.size());
  for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(ModelImport, ObjQuadsAreTriangulatedAndGetSmoothNormals) {
  const ImportedModel model = importModel(kModels / "cube.obj");
  ASSERT_EQ(model.parts.size(), 1u);
  EXPECT_EQ(triangles(model), 12u);
  const Mesh& mesh = *model.parts[0].mesh;
  expectWellFormed(mesh);
  EXPECT_EQ(mesh.positions.size(), 8u);  // identical corners joined
  // Smooth normals at a cube's corner point along the diagonal, away from the centre.
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_GT(glm::dot(mesh.normals[i], glm::normalize(mesh.positions[i])), 0.99f);
  }
  EXPECT_TRUE(model.lights.empty());
}

TEST(ModelImport, MtlValuesMapStraightOntoTheGlMaterial) {
  const ImportedModel model = importModel(kModels / "cube.obj");
  ASSERT_EQ(model.parts.size(), 1u);
  ASSERT_TRUE(model.parts[0].material.has_value());
  const Material& m = *model.parts[0].material;
  EXPECT_EQ(m.ambient(), glm::vec4(0.125f, 0.0625f, 0.25f, 1.0f));
  EXPECT_EQ(m.diffuse(), glm::vec4(0.75f, 0.5f, 0.25f, 0.75f));  // alpha from d
  EXPECT_EQ(m.specular(), glm::vec4(0.5f, 0.25f, 0.125f, 1.0f));
  EXPECT_EQ(m.emission(), glm::vec4(0.0f, 0.0f, 0.0625f, 1.0f));
  EXPECT_EQ(m.shininess(), 128.0f);  // Ns 500 clamped to GL_SHININESS's range
}

TEST(ModelImport, PlyPolygonWithNormalsAndColours) {
  const ImportedModel model = importModel(kModels / "quad.ply");
  EXPECT_EQ(triangles(model), 2u);
  ASSERT_EQ(model.parts.size(), 1u);
  const Mesh& mesh = *model.parts[0].mesh;
  expectWellFormed(mesh);
  ASSERT_EQ(mesh.positions.size(), 4u);
  // The file's normals are (0, 0, 2): normalized.
  for (const glm::vec3& n : mesh.normals) EXPECT_EQ(n, glm::vec3(0.0f, 0.0f, 1.0f));
  ASSERT_EQ(mesh.colors.size(), 4u);
  EXPECT_EQ(mesh.colors[0], glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(mesh.colors[3], glm::vec4(1.0f, 1.0f, 1.0f, 1.0f));
  // Counter-clockwise seen from +z, as the file's normals say the front is.
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                    c = mesh.positions[mesh.indices[t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
  }
}

TEST(ModelImport, StlFacetsKeepTheirNormals) {
  const ImportedModel model = importModel(kModels / "tetra.stl");
  EXPECT_EQ(triangles(model), 4u);
  ASSERT_EQ(model.parts.size(), 1u);
  const Mesh& mesh = *model.parts[0].mesh;
  expectWellFormed(mesh);
  // Each corner carries its facet's normal, which is also the counter-clockwise winding's.
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                    c = mesh.positions[mesh.indices[t + 2]];
    const glm::vec3 facet = glm::normalize(glm::cross(b - a, c - a));
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_GT(glm::dot(mesh.normals[mesh.indices[t + k]], facet), 0.9999f);
    }
  }
}

TEST(ModelImport, GltfNodeTransformsAreAccumulated) {
  const ImportedModel model = importModel(kModels / "triangle.gltf");
  ASSERT_EQ(model.parts.size(), 1u);
  EXPECT_EQ(triangles(model), 1u);
  const ImportedPart& part = model.parts[0];
  EXPECT_EQ(part.name, "triangle");
  expectWellFormed(*part.mesh);
  // moved (translate (1, 2, 3)) · scaled (2): (1, 0, 0) lands at (3, 2, 3).
  expectNear(part.worldFromObject * glm::vec4(1.0f, 0.0f, 0.0f, 1.0f),
             glm::vec4(3.0f, 2.0f, 3.0f, 1.0f));
  expectNear(part.worldFromObject * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f),
             glm::vec4(1.0f, 2.0f, 3.0f, 1.0f));
}

TEST(ModelImport, GltfPbrMaterialIsApproximated) {
  const ImportedModel model = importModel(kModels / "triangle.gltf");
  ASSERT_EQ(model.parts.size(), 1u);
  ASSERT_TRUE(model.parts[0].material.has_value());
  const Material& m = *model.parts[0].material;
  // base (1, 0.75, 0.25, 1), metallic 1, roughness 0.5.
  expectNear(m.diffuse(), glm::vec4(1.0f, 0.75f, 0.25f, 1.0f));
  expectNear(m.ambient(), glm::vec4(0.2f, 0.15f, 0.05f, 1.0f));
  expectNear(m.specular(), glm::vec4(0.5f, 0.375f, 0.125f, 1.0f));  // base · (1 − roughness)
  EXPECT_NEAR(m.shininess(), 32.0f, 1e-4f);                         // 128 · (1 − 0.5)²
}

TEST(ModelImport, ColladaLightsArePlacedByTheirNodes) {
  const ImportedModel model = importModel(kModels / "lamp.dae");
  EXPECT_EQ(triangles(model), 1u);
  ASSERT_EQ(model.lights.size(), 2u);

  const ImportedLight& lamp = model.lights[0];
  EXPECT_EQ(lamp.name, "lamp");
  const Light& point = lamp.light;
  EXPECT_TRUE(point.enabled());
  EXPECT_FALSE(point.isSpot());
  expectNear(point.position(), glm::vec4(0.0f, 0.0f, 5.0f, 1.0f));
  expectNear(point.diffuse(), glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  expectNear(point.specular(), glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_FLOAT_EQ(point.constantAttenuation(), 1.0f);
  EXPECT_FLOAT_EQ(point.linearAttenuation(), 0.5f);
  EXPECT_FLOAT_EQ(point.quadraticAttenuation(), 0.25f);

  const ImportedLight& spotLight = model.lights[1];
  EXPECT_EQ(spotLight.name, "spot");
  const Light& spot = spotLight.light;
  EXPECT_TRUE(spot.enabled());
  EXPECT_TRUE(spot.isSpot());
  expectNear(spot.position(), glm::vec4(0.0f, 4.0f, 0.0f, 1.0f));
  const glm::vec3 d = glm::normalize(spot.spotDirection());
  EXPECT_NEAR(d.x, 0.0f, 1e-5f);
  EXPECT_NEAR(d.y, -1.0f, 1e-5f);
  EXPECT_NEAR(d.z, 0.0f, 1e-5f);
  // Assimp reads falloff_angle 60° as the inner cone and, with falloff_exponent 1, puts the
  // outer cone acos(0.1) further out; the cutoff is half the outer (full) angle.
  const double inner = 60.0, outer = inner + std::acos(0.1) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(spot.spotCutoff(), outer / 2.0, 1e-3);
  const double mid = (inner + outer) / 4.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(std::pow(std::cos(mid), static_cast<double>(spot.spotExponent())), 0.5, 1e-4);
}

TEST(ModelImport, MissingFileIsNamed) {
  EXPECT_EQ(errorOf("/nonexistent/model.obj"),
            "/nonexistent/model.obj: cannot open model file: No such file or directory");
}

TEST(ModelImport, DirectoryIsRejected) {
  EXPECT_EQ(errorOf(kModels), kModels.string() + ": cannot read model file: it is a directory");
}

TEST(ModelImport, OnlyPointsAndLinesIsNoTriangles) {
  const std::filesystem::path path = kModels / "lines.obj";
  EXPECT_EQ(errorOf(path), path.string() + ": no triangles in model");
}

TEST(ModelImport, AssimpFailureCarriesAssimpsMessage) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("lightlab_model_import_test_bad-" + std::to_string(::getpid()) + ".ply");
  {
    std::ofstream out(path);
    out << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n";
  }
  const std::string message = errorOf(path);
  std::filesystem::remove(path);
  const std::string prefix = path.string() + ": ";
  ASSERT_EQ(message.substr(0, prefix.size()), prefix) << message;
  EXPECT_GT(message.size(), prefix.size()) << message;
  EXPECT_NE(message, prefix + "no triangles in model");
}

// Assimp 5.2.5 would never return on this header (no end_header line); importModel refuses it.
TEST(ModelImport, PlyHeaderWithoutEndIsRejected) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("lightlab_model_import_test_noend-" + std::to_string(::getpid()) + ".ply");
  {
    std::ofstream out(path);
    out << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_heder\n1\n";
  }
  const std::string message = errorOf(path);
  std::filesystem::remove(path);
  EXPECT_EQ(message, path.string() + ": PLY header has no end_header line");
}

}  // namespace
}  // namespace lightlab
