#include "lightlab/scene/model_import.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <sys/stat.h>

#include <chrono>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace lightlab {
namespace {

// LIGHTLAB_EXAMPLES_DIR is <repo>/examples; the model files live in <repo>/tests/data/models.
const std::filesystem::path kModels =
    std::filesystem::path(LIGHTLAB_EXAMPLES_DIR).parent_path() / "tests" / "data" / "models";

// The message of the InputError that importing `path` throws.
std::string errorOf(const std::filesystem::path& path, double seconds = kModelImportSeconds) {
  try {
    importModel(path, seconds);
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

// A fresh directory in the temporary directory, removed again, for files a test writes.
class ModelFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("lightlab-models-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "model");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Writes `text` to dir/name (name may have a directory: "model/x.obj").
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  std::filesystem::path dir_;
};

// The same model comes back from the child process as from an import in this process: meshes
// (shared between parts as they were), materials, names, transforms, lights.
TEST(ModelImport, ImportInAChildProcessGivesTheModelAsReadHere) {
  for (const char* name : {"cube.obj", "quad.ply", "triangle.gltf", "lamp.dae"}) {
    const ImportedModel child = importModel(kModels / name);
    const ImportedModel here = importModel(kModels / name, 0.0);
    ASSERT_EQ(child.parts.size(), here.parts.size()) << name;
    for (std::size_t i = 0; i < child.parts.size(); ++i) {
      const ImportedPart &a = child.parts[i], &b = here.parts[i];
      EXPECT_EQ(a.mesh->positions, b.mesh->positions) << name;
      EXPECT_EQ(a.mesh->normals, b.mesh->normals) << name;
      EXPECT_EQ(a.mesh->texcoords, b.mesh->texcoords) << name;
      EXPECT_EQ(a.mesh->colors, b.mesh->colors) << name;
      EXPECT_EQ(a.mesh->indices, b.mesh->indices) << name;
      EXPECT_EQ(a.material, b.material) << name;
      EXPECT_EQ(a.name, b.name) << name;
      EXPECT_EQ(a.worldFromObject, b.worldFromObject) << name;
    }
    ASSERT_EQ(child.lights.size(), here.lights.size()) << name;
    for (std::size_t i = 0; i < child.lights.size(); ++i) {
      EXPECT_EQ(child.lights[i].light, here.lights[i].light) << name;
      EXPECT_EQ(child.lights[i].name, here.lights[i].name) << name;
    }
  }
}

// A reader that takes too long is stopped at the limit: here a 90,000-vertex OBJ, which takes
// well over 20 ms, against a limit of 20 ms.
TEST_F(ModelFiles, ImportThatTakesTooLongIsStoppedAtTheLimit) {
  std::string obj;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) obj += fmt::format("v {} {} {}\n", i, j, (i * j) % 7);
  }
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j + 1;
      obj += fmt::format("f {} {} {} {}\n", a, a + 1, a + n + 1, a + n);
    }
  }
  const std::filesystem::path path = write("model/grid.obj", obj);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(errorOf(path, 0.02),
            path.string() +
                ": importing the model took longer than 0.02 s (the limit); it was "
                "stopped");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(triangles(importModel(path)), 2u * (n - 1) * (n - 1)) << "in time it loads";
}

// Assimp 5.2.5 aborts on this file (an ai_assert in its triangulation; found by the fuzzer),
// which took the whole program with it. The child process that imports it dies instead.
TEST(ModelImport, AssimpCrashIsReportedNotInherited) {
  const std::filesystem::path path = kModels / "assimp_abort.ply";
  EXPECT_EQ(errorOf(path),
            path.string() + ": the importer crashed reading the model (signal 6, Aborted)");
}

// A 214-byte binary PLY claiming 1e9 vertices ran 50-60 s and peaked at 11.7 GB before "File
// corrupted"; ASCII ones failed with the bare "std::bad_alloc".
TEST_F(ModelFiles, PlyCountsTheFileCannotHoldAreRefusedBeforeAssimpReadsIt) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int "
      "vertex_indices\nend_header\n";
  const std::filesystem::path binary = write("model/huge.ply", header + std::string(49, '\0'));
  EXPECT_EQ(errorOf(binary), binary.string() +
                                 ": PLY header says 1000000000 \"vertex\" elements of at least "
                                 "12 bytes each, but the file has 49 bytes after end_header");
  const std::filesystem::path ascii =
      write("model/huge_ascii.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 2000000000\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(errorOf(ascii), ascii.string() +
                                ": PLY header says 2000000000 \"face\" elements of at least 2 "
                                "bytes each, but the file has 26 bytes after end_header");
  const std::filesystem::path count =
      write("model/count.ply", "ply\nformat ascii 1.0\nelement vertex 1e9\nend_header\n");
  EXPECT_EQ(errorOf(count), count.string() +
                                ": PLY header: element \"vertex\" has count \"1e9\" "
                                "(expected a whole number)");
  // A file that holds what it says loads (the quad's header counts 4 vertices and 1 face).
  EXPECT_EQ(triangles(importModel(kModels / "quad.ply")), 2u);
}

TEST_F(ModelFiles, NonRegularAndOversizedFilesAreRefused) {
  EXPECT_EQ(errorOf("/dev/zero"),
            "/dev/zero: cannot read model file: it is a character device (expected a regular "
            "file)");
  const std::filesystem::path fifo = dir_ / "model" / "fifo.obj";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf(fifo), fifo.string() +
                               ": cannot read model file: it is a FIFO (expected a "
                               "regular file)");
  const std::filesystem::path big = write("model/big.obj", "");
  std::filesystem::resize_file(big, (std::uintmax_t{256} << 20) + 1);  // sparse
  EXPECT_EQ(errorOf(big), big.string() +
                              ": model file is too large: 268435457 bytes (at most "
                              "268435456, 256 MiB)");
}

// A glTF buffer of "/etc/passwd" was read (and reported as "non-finite normal"); one of
// "../secret.bin" likewise. Files outside the model's directory are refused, also through a
// symbolic link inside it (the CLI test covers "/etc/passwd" itself).
TEST_F(ModelFiles, FilesOutsideTheModelsDirectoryAreRefused) {
  write("secret.bin", std::string(36, '\0'));
  std::filesystem::create_symlink("../secret.bin", dir_ / "model" / "link.bin");
  for (const std::string uri : {"../secret.bin", "link.bin"}) {
    const std::filesystem::path gltf =
        write("model/outside.gltf",
              R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" + uri +
                  R"(","byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
                  R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
                  R"("min":[0,0,0],"max":[1,1,1]}],"meshes":[{"primitives":[{"attributes":)"
                  R"({"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})");
    const std::string message = errorOf(gltf);
    const std::string expected = gltf.string() + ": it refers to \"";
    EXPECT_EQ(message.substr(0, expected.size()), expected) << message;
    EXPECT_NE(message.find("\", outside the model's directory"), std::string::npos) << message;
  }
  // Inside the directory it is read.
  write("model/inside.bin", std::string(36, '\0'));
  const std::filesystem::path ok =
      write("model/inside.gltf",
            R"({"asset":{"version":"2.0"},"buffers":[{"uri":"inside.bin","byteLength":36}],)"
            R"("bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,)"
            R"("componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[0,0,0]}],)"
            R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],)"
            R"("scenes":[{"nodes":[0]}],"scene":0})");
  EXPECT_EQ(errorOf(ok).find("outside"), std::string::npos) << errorOf(ok);
}

// Assimp said "No suitable reader found"; the syntax error is at line 3, column 32.
TEST_F(ModelFiles, GltfWithAJsonSyntaxErrorSaysWhere) {
  const std::filesystem::path gltf = write(
      "model/bad.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"scenes\": [ {} ],,\n}\n");
  EXPECT_EQ(errorOf(gltf), gltf.string() +
                               ":3:20: not valid JSON, so not a glTF file: syntax error while "
                               "parsing object key - unexpected ','; expected string literal");
}

// A missing MTL, or a usemtl naming no material, rendered grey without a word.
TEST_F(ModelFiles, MissingMaterialsAreWarnedAbout) {
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::filesystem::path missing =
      write("model/nomtl.obj", "mtllib nothere.mtl\n" + triangle + "usemtl red\nf 1 2 3\n");
  const ImportedModel a = importModel(missing);
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_EQ(a.warnings[0], missing.string() +
                               ": material library \"nothere.mtl\" not found: its materials are "
                               "Assimp's default grey");
  write("model/known.mtl", "newmtl red\nKd 1 0 0\n");
  const std::filesystem::path unknown =
      write("model/unknown.obj",
            "mtllib known.mtl\n" + triangle + "usemtl red\nf 1 2 3\nusemtl blue\nf 1 3 2\n");
  const ImportedModel b = importModel(unknown);
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_EQ(b.warnings[0], unknown.string() +
                               ":7: usemtl \"blue\" names no material of the model's material "
                               "libraries: its faces are Assimp's default grey");
  EXPECT_TRUE(importModel(kModels / "cube.obj").warnings.empty());
}

}  // namespace
}  // namespace lightlab
