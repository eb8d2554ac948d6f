#include "lightlab/trace/trace.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "differential_scenes.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "lightlab/lighting/simd.h"
#include "lightlab/render/render.h"
#include "lightlab/render/test_shapes.h"
#include "lightlab/scene/camera_rays.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::trace {
namespace {

// The measure of "the ray-traced picture equals the rasterized one".
struct Agreement {
  long covered = 0;          // pixels either picture covers (alpha ≠ 0; the clear alpha is 0)
  long coverageDiffers = 0;  // covered in one picture only
  long offSilhouette = 0;    // of those, pixels with no 8-neighbour of the other coverage in the
                             // rasterized picture: not on a silhouette
  long compared = 0;         // covered in both
  long within1 = 0;          // of those, every channel within 1/255
  int maxError = 0;
  glm::ivec2 worst{-1, -1};  // a pixel with the largest error (top row 0)

  double coverageFraction() const {
    return covered > 0 ? double(coverageDiffers) / double(covered) : 0.0;
  }
  double within1Fraction() const { return compared > 0 ? double(within1) / double(compared) : 1.0; }
  /// Coverage differs only on silhouette pixels, on at most 0.05 % of the covered ones, and at
  /// least 99.9 % of the pixels both cover are within 1/255.
  bool equal() const {
    return offSilhouette == 0 && coverageDiffers * 2000 <= covered && within1Fraction() >= 0.999;
  }
  std::string describe() const {
    return fmt::format(
        "covered {:6}, coverage differs {:3} ({:.3f} %, {} off silhouettes), within 1/255 "
        "{:.3f} % of {}, max error {} at ({}, {})",
        covered, coverageDiffers, 100.0 * coverageFraction(), offSilhouette,
        100.0 * within1Fraction(), compared, maxError, worst.x, worst.y);
  }
};

Agreement agreement(const Image& traced, const Image& rasterized) {
  Agreement a;
  const int w = traced.width(), h = traced.height();
  std::vector<bool> both(std::size_t(w) * std::size_t(h));
  auto covers = [](const Image& im, int x, int y) { return im.at(x, y).a != 0; };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool t = covers(traced, x, y), r = covers(rasterized, x, y);
      a.covered += t || r;
      both[std::size_t(y) * std::size_t(w) + std::size_t(x)] = t && r;
      if (t == r) continue;
      ++a.coverageDiffers;
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < w && ny < h && covers(rasterized, nx, ny) != r)
            edge = true;
        }
      }
      a.offSilhouette += !edge;
    }
  }
  const ImageDiff d = compareImages(traced, rasterized, 1, both);
  a.compared = d.comparedPixels;
  a.within1 = d.comparedPixels - d.pixelsOverTolerance;
  a.maxError = d.maxError;
  a.worst = d.worstPixel;
  return a;
}

struct Case {
  testing::NamedScene scene;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene.name;
}

std::vector<Case> equalityCases() {
  std::vector<Case> v;
  for (testing::NamedScene& s : testing::rasterScenes()) v.push_back({std::move(s)});
  for (testing::NamedScene& s : testing::phongScenes()) v.push_back({std::move(s)});
  v.push_back({{"default_scene", [] {
                  Scene s = loadDefaultScene();
                  s.clearColor.a = 0.0f;  // alpha 0 marks uncovered pixels
                  return s;
                }}});
  return v;
}

class RayTracedEqualsRasterized : public ::testing::TestWithParam<Case> {};

TEST_P(RayTracedEqualsRasterized, WithShadowsReflectionAndRefractionOff) {
  const Scene s = GetParam().scene.make();
  const Image traced = render(s);
  const Image rasterized = raster::render(s);
  const Agreement a = agreement(traced, rasterized);
  std::printf("%-36s %s\n", GetParam().scene.name.c_str(), a.describe().c_str());
  if (const char* dir = std::getenv("LIGHTLAB_TRACE_IMAGES")) {
    writePng(traced, fmt::format("{}/{}_traced.png", dir, GetParam().scene.name));
    writePng(rasterized, fmt::format("{}/{}_raster.png", dir, GetParam().scene.name));
    writePng(diffImage(traced, rasterized),
             fmt::format("{}/{}_diff.png", dir, GetParam().scene.name));
  }
  EXPECT_GT(a.compared, 0);
  EXPECT_TRUE(a.equal()) << a.describe();
}

INSTANTIATE_TEST_SUITE_P(Scenes, RayTracedEqualsRasterized, ::testing::ValuesIn(equalityCases()),
                         [](const auto& p) { return p.param.scene.name; });

// The measure sees a camera that is off by a little: the equality above is not vacuous.
TEST(RayTracedEqualsRasterized, FailsForACameraOffByOneDegree) {
  for (const char* name : {"gouraud_directional_fine", "phong_directional_fine"}) {
    Scene s;
    for (const Case& c : equalityCases()) {
      if (c.scene.name == name) s = c.scene.make();
    }
    ASSERT_FALSE(s.objects.empty()) << name;
    Scene wrong = s;
    wrong.camera.fovyDegrees += 1.0f;
    const Agreement a = agreement(render(wrong), raster::render(s));
    EXPECT_FALSE(a.equal()) << name << ": " << a.describe();
    // And a light moved by a little: colours, not coverage.
    Scene moved = s;
    moved.lighting.lights[0].setPosition(glm::vec4(1.1f, 1, 1, 0));
    const Agreement b = agreement(render(moved), raster::render(s));
    EXPECT_EQ(b.coverageDiffers, 0) << name;
    EXPECT_FALSE(b.equal()) << name << ": " << b.describe();
  }
}

TEST(RayTracedEqualsRasterized, InDrawOrderThroughAnyNumberOfLayers) {
  // 100 squares one behind the other, the depth test off: GL keeps the last one drawn, here the
  // farthest (red; the others green). The tracer gathers every layer a ray crosses and runs the
  // test in draw order; it used to stop at 64 hits, in the order Embree found them (nearest
  // first, mostly), and so missed the last square.
  Scene s;
  s.width = s.height = 32;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
  s.raster.depthTest = false;
  s.shading = Shading::Flat;
  constexpr int kLayers = 100;
  for (int i = 0; i < kLayers; ++i) {
    Object o;
    o.mesh = testing::grid(0.5f, 1);
    o.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -0.01f * float(i)));
    o.front.setAmbient(glm::vec4(0, 0, 0, 1));
    o.front.setDiffuse(glm::vec4(0, 0, 0, 1));
    o.front.setEmission(i == kLayers - 1 ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 1, 0, 1));
    s.objects.push_back(o);
  }
  const Image traced = render(s), rasterized = raster::render(s);
  EXPECT_EQ(rasterized.at(16, 16), glm::u8vec4(255, 0, 0, 255));
  EXPECT_EQ(traced.at(16, 16), rasterized.at(16, 16));
  EXPECT_TRUE(agreement(traced, rasterized).equal()) << agreement(traced, rasterized).describe();
}

TEST(TraceRenderer, GivesTheSameImageForAnyThreadCount) {
  const Scene s = loadDefaultScene();
  const Image one = render(s, {.threads = 1});
  EXPECT_EQ(render(s, {.threads = 2}), one);
  EXPECT_EQ(render(s, {.threads = 3}), one);
}

TEST(TraceRenderer, SameBitsOnEverySimdTargetAndForAnyThreadCount) {
  // The tiles are compiled for each SIMD target (trace.cpp): the default scene with ray-traced
  // shadows (light 0 a sphere light, sampled), a mirror floor and a glass sphere (Fresnel), two
  // bounces, under each shading model, must give one picture on every target for 1 and 3 threads.
  for (const Shading shading :
       {Shading::Phong, Shading::Gouraud, Shading::Interpolated, Shading::Flat}) {
    Scene s = loadDefaultScene();
    s.width = 96;
    s.height = 72;
    s.shading = shading;
    s.shadows.mode = ShadowMode::Ray;
    s.lightShadows.resize(1);
    s.lightShadows[0].radius = 0.2f;
    s.lightShadows[0].samples = 4;
    s.trace.maxDepth = 2;
    for (Object& o : s.objects) {
      if (o.name == "floor") o.optics.reflectance = glm::vec3(0.25f);
      if (o.name == "specular sphere") {
        o.optics.transmittance = glm::vec3(0.8f);
        o.optics.fresnel = true;
      }
    }
    const Image reference = render(s, {.threads = 2});
    for (const std::int64_t target : simd::targets()) {
      const simd::ForceTarget force(target);
      for (const int threads : {1, 3}) {
        EXPECT_EQ(render(s, {.threads = threads}), reference)
            << simd::targetName(target) << ", " << threads << " threads, shading " << int(shading);
      }
    }
  }
}

TEST(TraceRenderer, CountsOnePrimaryRayPerPixel) {
  Scene s = testing::base(Shading::Gouraud);
  s.width = 37;  // not a multiple of the tile or packet
  s.height = 19;
  s.objects.push_back(testing::sphere(16, 8));
  TraceStats stats;
  Renderer renderer;
  renderer.render(s, &stats);
  EXPECT_EQ(stats.primaryRays, 37u * 19u);
  EXPECT_EQ(stats.shadowRays, 0u);
  EXPECT_EQ(stats.secondaryRays, 0u);
  EXPECT_GT(stats.raysPerSecond(), 0.0);
}

TEST(TraceRenderer, KeepsItsBvhWhenOnlyLightsOrMaterialsChange) {
  Scene s = loadDefaultScene();
  s.width = 160;
  s.height = 120;
  Renderer r;
  TraceStats stats;
  r.render(s, &stats);
  EXPECT_FALSE(stats.bvhReused);
  s.lighting.lights[0].setPosition(glm::vec4(-0.4f, 1, 0.6f, 0));
  s.objects[2].front.setDiffuse(glm::vec4(0.1f, 0.9f, 0.1f, 1));
  EXPECT_EQ(r.render(s, &stats), render(s));
  EXPECT_TRUE(stats.bvhReused);
  // An object moved, the camera moved, a mesh replaced: built again, and right.
  s.objects[3].worldFromObject =
      glm::translate(s.objects[3].worldFromObject, glm::vec3(0.3f, 0, 0));
  EXPECT_EQ(r.render(s, &stats), render(s));
  EXPECT_FALSE(stats.bvhReused);
  s.camera.viewFromWorld = glm::translate(s.camera.viewFromWorld, glm::vec3(0.1f, 0, 0));
  EXPECT_EQ(r.render(s, &stats), render(s));
  EXPECT_FALSE(stats.bvhReused);
  s.objects[4].mesh = testing::sphere(12, 6).mesh;
  EXPECT_EQ(r.render(s, &stats), render(s));
  EXPECT_FALSE(stats.bvhReused);
  EXPECT_EQ(r.render(s, &stats), render(s));
  EXPECT_TRUE(stats.bvhReused);
}

TEST(TraceRenderer, RejectsBadScenesAsTheRasterizerDoes) {
  Scene s = testing::base(Shading::Gouraud);
  s.width = 0;
  EXPECT_THROW(render(s), std::invalid_argument);
  s = testing::base(Shading::Gouraud);
  Object o = testing::sphere(8, 4);
  auto bad = std::make_shared<Mesh>(*o.mesh);
  bad->indices.push_back(0);
  o.mesh = bad;
  s.objects.push_back(o);
  EXPECT_THROW(render(s), std::invalid_argument);
}

TEST(TraceRenderer, DrawsAnEmptySceneInTheClearColour) {
  Scene s = testing::base(Shading::Phong);
  s.clearColor = {0.2f, 0.4f, 0.6f, 1.0f};
  auto empty = std::make_shared<Mesh>();
  Object o;
  o.mesh = empty;
  s.objects.push_back(o);
  const Image image = render(s);
  EXPECT_EQ(image.at(5, 7), glm::u8vec4(51, 102, 153, 255));
  EXPECT_EQ(image, raster::render(s));
}

}  // namespace
}  // namespace lightlab::trace

namespace lightlab {
namespace {

// The tracer's camera rays come from CameraRays::rays (a tile's positions at once); they must be
// CameraRays::ray's, bit for bit, whatever the projection and the positions' order.
TEST(CameraRays, BatchedRaysAreTheSingleRaysBitForBit) {
  const glm::mat4 projections[] = {
      glm::perspective(glm::radians(40.0f), 1920.0f / 1080.0f, 0.1f, 100.0f),
      glm::frustum(-0.3f, 0.5f, -0.2f, 0.25f, 0.5f, 40.0f),  // off-axis
      glm::ortho(-3.0f, 2.0f, -1.5f, 1.0f, -5.0f, 7.0f)};
  for (const glm::mat4& projection : projections) {
    CameraRays camera;
    camera.width = 37;
    camera.height = 23;
    camera.setProjection(projection);
    std::vector<glm::dvec2> pos;
    for (int y = 0; y < 23; ++y) {
      for (int x = 0; x < 37; ++x) pos.push_back({x + 0.5, y + 0.5});  // rows: y repeats
    }
    std::srand(7);
    for (int i = 0; i < 101; ++i) {  // a chunk-crossing run of arbitrary positions
      pos.push_back({37.0 * std::rand() / RAND_MAX, 23.0 * std::rand() / RAND_MAX});
    }
    std::vector<glm::vec3> org(pos.size()), dir(pos.size());
    camera.rays(pos.data(), pos.size(), org.data(), dir.data());
    for (std::size_t i = 0; i < pos.size(); ++i) {
      glm::vec3 o, d;
      camera.ray(pos[i].x, pos[i].y, o, d);
      ASSERT_EQ(0, std::memcmp(&o, &org[i], sizeof o)) << "ray " << i;
      ASSERT_EQ(0, std::memcmp(&d, &dir[i], sizeof d)) << "ray " << i;
    }
  }
}

}  // namespace
}  // namespace lightlab
