#include "lightlab/render/render.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/simd.h"
#include "lightlab/raster/clusters.h"
#include "lightlab/raster/project.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/stage.h"
#include "lightlab/raster/texture.h"
#include "lightlab/raster/transform.h"
#include "lightlab/render/test_shapes.h"

namespace lightlab::raster {
namespace {

using testing::sphereScene;

TEST(Raster, OutputIsIdenticalForAnyThreadCount) {
  for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    const Scene s = sphereScene(shading, 150);  // several tiles, partial ones at the border
    const Image one = render(s, {.threads = 1, .progress = {}});
    for (int threads : {2, 3, 8})
      EXPECT_EQ(render(s, {.threads = threads, .progress = {}}), one) << threads << " threads";
  }
}

// Objects under rotation, non-uniform and uniform scale, with GL_NORMALIZE and
// GL_RESCALE_NORMAL on and off, lit per vertex and per pixel (which reads the eye-space
// position and normal of every vertex): the SIMD vertex transform gives the image of the
// one-vertex glm code, bit for bit, on every SIMD target.
TEST(Raster, SimdTransformEqualsTheOneVertexTransform) {
  for (const Shading shading : {Shading::Gouraud, Shading::Phong}) {
    for (const bool normalize : {false, true}) {
      for (const bool rescale : {false, true}) {
        Scene s = sphereScene(shading, 120);
        s.raster.normalize = normalize;
        s.raster.rescaleNormal = rescale;
        s.objects[0].mesh = testing::uvSphere(1.0f, 23, 13);  // 336 vertices: a partial batch
        s.objects[0].worldFromObject =
            glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-0.3f, 0.1f, 0.0f)),
                                   0.6f, glm::vec3(1.0f, 1.0f, 0.0f)),
                       glm::vec3(0.9f, 0.5f, 0.7f));
        Object small = s.objects[0];
        small.worldFromObject = glm::scale(
            glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, -0.4f, 0.8f)), glm::vec3(0.35f));
        s.objects.push_back(small);
        const Image reference = render(s, {.threads = 2, .progress = {}, .simd = false});
        std::size_t lit = 0;
        for (const glm::u8vec4& p : reference.pixels()) lit += p.r + p.g + p.b > 0;
        EXPECT_GT(lit, reference.pixels().size() / 4);
        for (const std::int64_t t : simd::targets()) {
          const simd::ForceTarget force(t);
          EXPECT_EQ(render(s, {.threads = 2, .progress = {}, .simd = true}), reference)
              << simd::targetName(t) << " shading " << int(shading) << " normalize " << normalize
              << " rescale " << rescale;
        }
      }
    }
  }
}

// Thirty objects: whole objects go to the threads (each transforms, stages and lights its own),
// and the image is the one thread's, bit for bit, under every shading model.
TEST(Raster, ManyObjectsRenderTheSameForAnyThreadCount) {
  for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Interpolated}) {
    Scene s = sphereScene(shading, 160);
    const Object sphere = s.objects[0];
    s.objects.clear();
    for (int i = 0; i < 30; ++i) {
      Object o = sphere;
      o.worldFromObject =
          glm::scale(glm::translate(glm::mat4(1.0f),
                                    glm::vec3(float(i % 6) * 0.45f - 1.1f,
                                              float(i / 6) * 0.45f - 0.9f, 0.1f * float(i % 3))),
                     glm::vec3(0.3f));
      o.front.setDiffuse(glm::vec4(float(i % 5) * 0.2f, 0.5f, 1.0f - float(i % 4) * 0.2f, 1.0f));
      s.objects.push_back(o);
    }
    s.raster.cull = shading == Shading::Gouraud ? CullMode::Back : CullMode::None;
    const Image one = render(s, {.threads = 1, .progress = {}});
    std::size_t lit = 0;
    for (const glm::u8vec4& p : one.pixels()) lit += p.r + p.g + p.b > 0;
    EXPECT_GT(lit, one.pixels().size() / 4);
    for (int threads : {2, 3, 8}) {
      EXPECT_EQ(render(s, {.threads = threads, .progress = {}}), one)
          << threads << " threads, shading " << int(shading);
    }
  }
}

// Cluster culling skips only triangles that the pipeline drops: with and without it, the same
// colour and depth bits, the same triangles drawn and fragments shaded — over closed and open
// meshes, mirrored transforms, cameras inside objects and through the near plane, orthographic
// views, every culling mode and front face, every shading model, one thread and two.
TEST(Raster, ClusterCullingChangesNoPixel) {
  std::mt19937 rng(20261215);
  auto uniform = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const std::vector<std::shared_ptr<const Mesh>> meshes = {
      std::make_shared<const Mesh>(uvSphere(0.8f, 64, 32)),
      std::make_shared<const Mesh>(torus(0.3f, 0.9f, 48, 24)),
      std::make_shared<const Mesh>(teapot(1.0f, 10)),
      std::make_shared<const Mesh>(planeGrid(2.0f, 2.0f, 24, 24)),
      std::make_shared<const Mesh>(cylinder(0.5f, 1.5f, 48, 8))};
  std::size_t skipped = 0, in = 0;
  for (int trial = 0; trial < 36; ++trial) {
    Scene s = sphereScene(Shading(pick(4)), 96);
    s.width = 120 + pick(80);
    s.height = 80 + pick(60);
    s.objects.clear();
    for (int k = 0; k < 6; ++k) {
      Object o;
      o.mesh = meshes[std::size_t(pick(int(meshes.size())))];
      glm::mat4 m = glm::translate(
          glm::mat4(1.0f),
          glm::vec3(uniform(-2.5f, 2.5f), uniform(-2.0f, 2.0f), uniform(-3.0f, 1.0f)));
      m = glm::rotate(m, uniform(0.0f, 6.3f),
                      glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(0.1f, 1))));
      const float mirror = pick(4) == 0 ? -1.0f : 1.0f;  // a reflection turns the winding around
      m = glm::scale(
          m, glm::vec3(mirror * uniform(0.4f, 1.5f), uniform(0.4f, 1.5f), uniform(0.4f, 1.5f)));
      o.worldFromObject = m;
      s.objects.push_back(o);
    }
    // Sometimes from inside an object, or close enough that the near plane cuts through.
    const float distance = trial % 5 == 0 ? uniform(0.0f, 1.0f) : uniform(1.5f, 9.0f);
    const glm::vec3 eye =
        distance * glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(0.2f, 1)));
    s.camera.viewFromWorld =
        glm::lookAt(eye, glm::vec3(uniform(-1, 1), uniform(-1, 1), 0.0f), glm::vec3(0, 1, 0));
    s.camera.fovyDegrees = uniform(20.0f, 100.0f);
    s.camera.nearPlane = uniform(0.05f, 1.5f);
    s.camera.farPlane = s.camera.nearPlane + uniform(2.0f, 20.0f);
    if (trial % 7 == 3) {
      s.camera.projection = Projection::Orthographic;
      s.camera.orthoHalfHeight = uniform(1.0f, 4.0f);
    }
    const CullMode culls[] = {CullMode::Back, CullMode::Back, CullMode::Front, CullMode::None,
                              CullMode::FrontAndBack};
    s.raster.cull = culls[pick(5)];
    s.raster.frontFace = pick(3) == 0 ? FrontFace::Clockwise : FrontFace::CounterClockwise;
    s.lighting.model.twoSide = pick(2) == 0;
    for (int threads : {1, 2}) {
      Renderer culling({.threads = threads, .progress = {}, .simd = true, .cullClusters = true});
      Renderer all({.threads = threads, .progress = {}, .simd = true, .cullClusters = false});
      RenderStats a, b;
      const Framebuffer& fa = culling.render(s, &a);
      const Framebuffer& fb = all.render(s, &b);
      const auto what = fmt::format("trial {}, {} threads", trial, threads);
      EXPECT_TRUE(fa.color == fb.color) << what;
      EXPECT_TRUE(fa.depth == fb.depth) << what;
      EXPECT_EQ(a.trianglesDrawn, b.trianglesDrawn) << what;
      EXPECT_EQ(a.fragmentsShaded, b.fragmentsShaded) << what;
      EXPECT_EQ(b.trianglesSkipped, 0u);
      skipped += a.trianglesSkipped;
      in += a.trianglesIn;
    }
  }
  // It does cull: a good share of these scenes' triangles face away or lie outside the view.
  EXPECT_GT(skipped, in / 10);
}

// A flat grid turned almost edge-on, facing away by a hair, far from the window's origin: the
// pipeline's float area calls a few of its slivers front-facing and draws them, so a cluster
// test without its rounding margin would skip what the pipeline draws (it did, here, with the
// margin set to zero: 11 triangles at a 0.003 tilt).
TEST(Raster, ClusterCullingLeavesTheSliversTheFloatAreaDraws) {
  for (const float tilt : {0.01f, 0.003f, 0.001f, 0.0003f, 0.0001f}) {
    Scene s;
    s.width = s.height = 2048;
    const glm::vec3 eye(0, 0, 5), centre(2.5f, 2.5f, 0.0f);
    s.camera.viewFromWorld = glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
    s.camera.fovyDegrees = 60.0f;
    s.camera.nearPlane = 0.5f;
    s.camera.farPlane = 20.0f;
    s.raster.cull = CullMode::Back;
    s.lighting.lights[0].setEnabled(true);
    // planeGrid's normal +y becomes n: perpendicular to the line of sight, then tilted away.
    const glm::vec3 toEye = glm::normalize(eye - centre);
    const glm::vec3 n =
        glm::normalize(glm::normalize(glm::cross(toEye, glm::vec3(1, 0, 0))) + tilt * toEye);
    const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(t, 0.0f);
    m[1] = glm::vec4(n, 0.0f);
    m[2] = glm::vec4(-glm::cross(t, n), 0.0f);
    m[3] = glm::vec4(centre, 1.0f);
    Object o;
    o.mesh = std::make_shared<const Mesh>(planeGrid(1.0f, 1.0f, 64, 64));
    o.worldFromObject = m;
    s.objects.push_back(o);
    RenderStats a, b;
    const Image culled =
        render(s, {.threads = 1, .progress = {}, .simd = true, .cullClusters = true}, &a);
    const Image all =
        render(s, {.threads = 1, .progress = {}, .simd = true, .cullClusters = false}, &b);
    EXPECT_EQ(a.trianglesDrawn, b.trianglesDrawn) << "tilt " << tilt;
    EXPECT_EQ(culled, all) << "tilt " << tilt;
  }
}

// On the benchmark's kind of scene, a grid of spheres, a quarter or more of the triangles are
// skipped before the vertex stage, and the image is the one without.
TEST(Raster, ClusterCullingSkipsTheBackOfASphereGrid) {
  Scene s = sphereScene(Shading::Gouraud, 96);
  s.width = 480;
  s.height = 270;
  s.raster.cull = CullMode::Back;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 22), glm::vec3(0), glm::vec3(0, 1, 0));
  s.camera.fovyDegrees = 45.0f;
  s.camera.nearPlane = 1.0f;
  s.camera.farPlane = 60.0f;
  const auto mesh = std::make_shared<const Mesh>(uvSphere(0.9f, 64, 32));
  s.objects.clear();
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) {
      Object o;
      o.mesh = mesh;
      o.worldFromObject = glm::translate(
          glm::mat4(1.0f), glm::vec3((float(i) - 4.5f) * 3.2f, (float(j) - 4.5f) * 1.8f, 0.0f));
      s.objects.push_back(o);
    }
  }
  for (int threads : {1, 2}) {
    RenderStats a, b;
    const Image culled =
        render(s, {.threads = threads, .progress = {}, .simd = true, .cullClusters = true}, &a);
    const Image all =
        render(s, {.threads = threads, .progress = {}, .simd = true, .cullClusters = false}, &b);
    EXPECT_EQ(culled, all);
    EXPECT_EQ(a.trianglesDrawn, b.trianglesDrawn);
    EXPECT_GT(a.trianglesSkipped, a.trianglesIn / 4) << threads << " threads";
  }
}

// A mesh changed in place between frames is culled by its new positions (the clusters of a
// mesh are rebuilt when its positions or indices change).
TEST(Raster, ClusterCullingFollowsAMeshChangedInPlace) {
  Scene s = sphereScene(Shading::Gouraud, 128);
  s.raster.cull = CullMode::Back;
  auto mesh = std::make_shared<Mesh>(uvSphere(1.0f, 64, 32));
  s.objects[0].mesh = mesh;
  Renderer culling({.threads = 2, .progress = {}, .simd = true, .cullClusters = true});
  RenderStats before;
  culling.render(s, &before);
  EXPECT_GT(before.trianglesSkipped, 0u);
  // Mirrored through the origin: the back of the sphere now faces the eye (with inverted
  // winding, what was culled is drawn).
  for (glm::vec3& p : mesh->positions) p = -p;
  for (glm::vec3& n : mesh->normals) n = -n;
  RenderStats after, reference;
  const Image image = culling.render(s, &after).toImage();
  const Image expected =
      render(s, {.threads = 2, .progress = {}, .simd = true, .cullClusters = false}, &reference);
  EXPECT_EQ(image, expected);
  EXPECT_EQ(after.trianglesDrawn, reference.trianglesDrawn);
}

TEST(Raster, FacingQuadHasTheAnalyticColour) {
  // A square filling the view, light 0 along +z, default material: 0.2·0.2 + 0.8 = 0.84 grey.
  Scene s;
  s.width = s.height = 16;
  s.camera.projection = Projection::Orthographic;
  s.camera.nearPlane = -1.0f;
  s.camera.farPlane = 1.0f;
  s.lighting.lights[0].setEnabled(true);
  Object o;
  o.mesh = testing::grid(1.0f, 2);
  s.objects.push_back(o);
  for (Shading shading : {Shading::Flat, Shading::Interpolated, Shading::Gouraud, Shading::Phong}) {
    s.shading = shading;
    const Image img = render(s);
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 16; ++x) {
        ASSERT_EQ(img.at(x, y), glm::u8vec4(214, 214, 214, 255)) << x << "," << y;  // 0.84·255
      }
    }
  }
}

TEST(Raster, NearPlaneClippingKeepsVisiblePixels) {
  // A floor grid running from behind the camera to far ahead: clipped at the near plane, the
  // visible part still reaches the bottom of the image.
  Scene s;
  s.width = s.height = 64;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 1, 0), glm::vec3(0, 1, -1), glm::vec3(0, 1, 0));
  s.lighting.lights[0].setEnabled(true);
  s.lighting.lights[0].setPosition(glm::vec4(0, 1, 0, 0));
  Object o;
  o.mesh = testing::grid(20.0f, 4);
  o.worldFromObject = glm::rotate(glm::mat4(1.0f), -glm::half_pi<float>(), glm::vec3(1, 0, 0));
  s.objects.push_back(o);
  const Image img = render(s);
  EXPECT_NE(img.at(32, 63), glm::u8vec4(0, 0, 0, 255)) << "floor under the camera is drawn";
  EXPECT_EQ(img.at(32, 0), glm::u8vec4(0, 0, 0, 255)) << "sky stays clear";
}

// Under fog, per-vertex lit draws are given by their clip positions alone (lean draws: the fog
// coordinate, each corner's eye z, comes with the lighting): a sphere and a floor through the
// near plane (clipped), back faces culled, flat and Gouraud, one and two threads, draw what the
// full vertex records draw (the SIMD transform off), and the fog shows. Each renderer first
// draws the scene per pixel from farther away, so that its stored vertices hold other eye-space
// positions: a corner whose fog coordinate the lighting did not store would show.
TEST(Raster, FoggedLeanDrawsEqualFullOnes) {
  for (const Shading shading : {Shading::Flat, Shading::Gouraud}) {
    Scene s = sphereScene(shading, 96);
    // (Back faces culled: at the sphere's outline a flat triangle's other corners are then the
    // provoking vertex of no drawn triangle.)
    s.raster.cull = CullMode::Back;
    Object floor;
    floor.mesh = testing::grid(20.0f, 24);
    floor.worldFromObject =
        glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.0f, 0.0f)) *
        glm::rotate(glm::mat4(1.0f), -glm::half_pi<float>(), glm::vec3(1, 0, 0));
    s.objects.push_back(floor);
    const Image clear = render(s, {.threads = 1, .progress = {}});
    s.fog = Fog{FogMode::Linear, 1.0f, 1.5f, 5.0f, glm::vec4(0.6f, 0.7f, 0.8f, 1.0f)};
    const Image full = render(s, {.threads = 1, .progress = {}, .simd = false});
    EXPECT_GT(compareImages(full, clear, 0).differingPixels, 96 * 96 / 4) << "the fog shows";
    Scene before = s;
    before.shading = Shading::Phong;
    before.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 9), glm::vec3(0), glm::vec3(0, 1, 0));
    for (const int threads : {1, 2}) {
      Renderer r({.threads = threads, .progress = {}, .cullClusters = false});
      r.render(before);
      EXPECT_EQ(r.render(s).toImage(), full) << int(shading) << ", " << threads << " threads";
    }
  }
}

TEST(Raster, BadInputIsRejectedOrDefined) {
  Scene s = sphereScene(Shading::Gouraud, 32);
  s.width = 0;
  EXPECT_THROW(
      {
        try {
          render(s);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "scene width = 0 is invalid: expected [1, 16384]");
          throw;
        }
      },
      std::invalid_argument);
  s = sphereScene(Shading::Gouraud, 32);
  auto bad = std::make_shared<Mesh>(*s.objects[0].mesh);
  bad->indices.push_back(999999);
  bad->indices.push_back(0);
  bad->indices.push_back(1);
  s.objects[0].mesh = bad;
  EXPECT_THROW(render(s), std::invalid_argument);
  // NaN positions and zero normals: a defined picture, no crash.
  s = sphereScene(Shading::Phong, 32);
  auto odd = std::make_shared<Mesh>(*s.objects[0].mesh);
  odd->positions[5] = glm::vec3(std::nanf(""), 0, 0);
  odd->normals[7] = glm::vec3(0);
  s.objects[0].mesh = odd;
  const Image img = render(s);
  EXPECT_EQ(img.width(), 32);
  // An empty scene is the clear colour.
  Scene empty;
  empty.width = empty.height = 8;
  empty.clearColor = glm::vec4(0, 0, 1, 1);
  EXPECT_EQ(render(empty).at(3, 3), glm::u8vec4(0, 0, 255, 255));
}

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

// Golden images of the four shading models on a coarse and a fine sphere (tests/golden/raster,
// 96×96). Flat, interpolated and Gouraud are also held equal to Mesa by tests/mesa; the golden
// files catch any change, Phong included. After an intended change, regenerate with
// LIGHTLAB_UPDATE_GOLDEN=1 and review every updated picture before committing it:
//   LIGHTLAB_UPDATE_GOLDEN=1 build/release/src/lightlab/render/render_test
//   --gtest_filter='RasterGolden*'
TEST(RasterGolden, ShadingModelsOnCoarseAndFineSpheres) {
  const bool update = std::getenv("LIGHTLAB_UPDATE_GOLDEN") != nullptr;
  // The README's picture: the eight images in a 4 × 2 sheet (docs/gallery/shading-models.png).
  Image sheet(4 * 96, 2 * 96);
  int column = 0;
  for (const EnumName<Shading>& model : kShadingNames) {
    const Shading shading = model.value;
    const std::string_view name = model.name;  // the golden files' names
    for (auto [slices, stacks, res] : {std::tuple{10, 5, "coarse"}, std::tuple{48, 24, "fine"}}) {
      Scene s = sphereScene(shading, 96);
      s.objects[0].mesh = testing::uvSphere(1.0f, slices, stacks);
      const Image img = render(s);
      const int row = std::string_view(res) == "coarse" ? 0 : 1;
      for (int y = 0; y < 96; ++y) {
        for (int x = 0; x < 96; ++x) sheet.at(column * 96 + x, row * 96 + y) = img.at(x, y);
      }
      const std::filesystem::path path =
          std::filesystem::path(LIGHTLAB_GOLDEN_DIR) / fmt::format("{}_{}.png", name, res);
      if (update) {
        writePng(img, path);
        continue;
      }
      ASSERT_TRUE(std::filesystem::exists(path))
          << path << " missing: run with LIGHTLAB_UPDATE_GOLDEN=1";
      const Image golden = readPng(path);
      EXPECT_TRUE(img == golden) << path << ": " << describe(compareImages(img, golden, 0));
    }
    ++column;
  }
  const std::filesystem::path sheetPath = LIGHTLAB_GALLERY_DIR "/shading-models.png";
  if (update) {
    writePng(sheet, sheetPath);
  } else {
    EXPECT_TRUE(readPng(sheetPath) == sheet) << sheetPath << " is stale: regenerate it";
  }
}

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

// Random meshes with hostile values (NaN, ±Inf, 1e30, zero-area and enormous triangles, zero
// normals), random shading, culling, textures and thread counts: render must return an image of
// the right size and never crash. Bounded in time (≤ 4 s, or LIGHTLAB_FUZZ_SECONDS); the CI runs
// it under ASan and UBSan. Replay with LIGHTLAB_FUZZ_SEED.
TEST(RasterFuzz, RandomHostileMeshesNeverCrash) {
  const char* seedEnv = std::getenv("LIGHTLAB_FUZZ_SEED");
  const char* secondsEnv = std::getenv("LIGHTLAB_FUZZ_SECONDS");
  const unsigned seed = seedEnv != nullptr ? unsigned(std::strtoul(seedEnv, nullptr, 10)) : 1213u;
  const double seconds = secondsEnv != nullptr ? std::atof(secondsEnv) : 4.0;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  auto value = [&]() -> float {
    switch (pick(12)) {
      case 0:
        return std::numeric_limits<float>::quiet_NaN();
      case 1:
        return std::numeric_limits<float>::infinity();
      case 2:
        return -std::numeric_limits<float>::infinity();
      case 3:
        return 1e30f * u(rng);
      case 4:
        return 0.0f;
      case 5:
        return 1e4f * u(rng);
      default:
        return 3.0f * u(rng);
    }
  };
  const auto start = std::chrono::steady_clock::now();
  int iterations = 0;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
             seconds &&
         iterations < 20000) {
    ++iterations;
    Scene s;
    s.width = 1 + pick(48);
    s.height = 1 + pick(48);
    s.shading = Shading(pick(4));
    s.raster.cull = CullMode(pick(4));
    s.raster.depthFunc = DepthFunc(pick(8));
    s.lighting.model.twoSide = pick(2) != 0;
    s.lighting.lights[0].setEnabled(true);
    s.lighting.lights[1].setEnabled(pick(2) != 0);
    s.lighting.lights[1].setPosition(glm::vec4(u(rng), u(rng), u(rng), float(pick(2))));
    s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    s.camera.projection = Projection(pick(2));
    auto m = std::make_shared<Mesh>();
    const int n = pick(200);
    for (int i = 0; i < n; ++i) {
      m->positions.emplace_back(value(), value(), value());
      m->normals.emplace_back(value(), value(), value());
      m->texcoords.emplace_back(value(), value());
    }
    if (n > 0) {
      for (int i = pick(600); i > 0; --i) m->indices.push_back(std::uint32_t(pick(n)));
      m->indices.resize(m->indices.size() / 3 * 3);
    }
    Object o;
    o.mesh = m;
    if (pick(3) == 0) {
      o.texture = std::make_shared<Texture>(checkerTexture(4, 2, {255, 0, 0, 255}, {0, 0, 255, 0}));
      o.texEnv = TexEnvMode(pick(3));
    }
    s.objects.push_back(o);
    const Image img = render(s, {.threads = 1 + pick(3), .progress = {}});
    ASSERT_EQ(img.width(), s.width) << "iteration " << iterations << ", seed " << seed;
    ASSERT_EQ(img.height(), s.height);
  }
  std::printf("fuzzed %d random scenes in %.1f s (seed %u)\n", iterations,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              seed);
  EXPECT_GT(iterations, 10);
}

TEST(Raster, OversizedAndEnormousInput) {
  Scene s = sphereScene(Shading::Gouraud, 16);
  s.height = 16385;
  EXPECT_THROW(render(s), std::invalid_argument);
  // A huge triangle covering the view: clipped to the guard band, every pixel lit.
  s = sphereScene(Shading::Gouraud, 16);
  auto m = std::make_shared<Mesh>();
  m->positions = {{-1e5f, -1e5f, 0}, {1e5f, -1e5f, 0}, {0, 1e5f, 0}};
  m->normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m->indices = {0, 1, 2};
  s.objects[0].mesh = m;
  const Image img = render(s);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x)
      ASSERT_NE(img.at(x, y), glm::u8vec4(0, 0, 0, 255)) << x << "," << y;
  }
  // Near float's limit the clipped vertices lose all precision (as in any float pipeline): the
  // result is whatever survives clipping, but defined — no overflow in the fixed-point setup.
  m = std::make_shared<Mesh>(*m);
  m->positions = {{-1e30f, -1e30f, 0}, {1e30f, -1e30f, 0}, {0, 1e30f, 0}};
  s.objects[0].mesh = m;
  EXPECT_EQ(render(s).width(), 16);
  // Zero-area triangles draw nothing.
  m = std::make_shared<Mesh>(*m);
  m->positions = {{0, 0, 0}, {1, 1, 0}, {2, 2, 0}};
  s.objects[0].mesh = m;
  RenderStats stats;
  render(s, {}, &stats);
  EXPECT_EQ(stats.trianglesIn, 1u);
  EXPECT_EQ(stats.trianglesDrawn, 0u);
}

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

TEST(Raster, ProgressReportsEveryTileOnce) {
  const Scene s = sphereScene(Shading::Gouraud, 150);  // 3 × 3 tiles
  std::vector<int> seen;
  int total = 0;
  render(s, {.threads = 2, .progress = [&](int done, int all) {
               seen.push_back(done);
               total = all;
             }});
  EXPECT_EQ(total, 9);
  ASSERT_EQ(seen.size(), 9u);
  std::sort(seen.begin(), seen.end());
  for (int i = 0; i < 9; ++i) EXPECT_EQ(seen[std::size_t(i)], i + 1);
}

}  // namespace
}  // namespace lightlab::raster
