// The GPU renderer's shadow maps against the CPU renderer's (render/shadows.cpp): the same
// shadowed picture from scenes with a directional light (cascades), a spot light (PCF and PCSS)
// and a point light (a cube), under every shading model (Phong looks the visibility up per
// fragment; the others combine per-light shares), two-sided, separate specular and "scales
// ambient" too; the maps kept between frames; the limits the shares' varyings set.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gpu_test_support.h"
#include "lightlab/fixed/names.h"
#include "lightlab/gpu/renderer.h"
#include "lightlab/render/render.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::gpu {
namespace {

// A floor with a sphere and a box under one light (the lecture's "light from the left" slide,
// examples/lecture/16_light_from_the_left.json, smaller), the light given by the caller.
std::string sceneText(const std::string& lights, const std::string& extra = "") {
  return R"({
  "width": 200, "height": 150,
  "clear_color": [0, 0, 0, 0],
  "camera": {"eye": [0.6, 2.6, 6.2], "center": [0.2, -0.4, 0], "up": [0, 1, 0],
             "fovy_degrees": 40, "near": 0.5, "far": 40},
  "light_model": {"ambient": [0.15, 0.15, 0.15, 1]},
  "shadows": {"mode": "map", "map_size": 512, "filter": "pcf", "pcf_size": 3},
  "lights": [)" +
         lights +
         R"(],
  "objects": [
    {"name": "floor", "shape": "planeGrid",
     "params": {"width": 8, "depth": 8, "divisions_x": 8, "divisions_z": 8},
     "transform": {"translate": [0, -1, 0]}, "material": "pewter"},
    {"name": "ball", "shape": "uvSphere", "params": {"radius": 0.7, "slices": 32, "stacks": 16},
     "transform": {"translate": [-0.3, -0.3, 0.2]}, "material": "red plastic"},
    {"name": "box", "shape": "cube", "params": {"size": 0.9},
     "transform": {"translate": [1.4, -0.55, -0.5],
                   "rotate": {"angle_degrees": 30, "axis": [0, 1, 0]}},
     "material": "jade"}
  ])" + extra +
         "}";
}

const char* kPoint = R"({"position": [-4.0, 2.5, 0.8, 1], "diffuse": [1, 1, 0.95, 1],
  "specular": [1, 1, 1, 1]})";
const char* kSpot = R"({"position": [-1.5, 3.5, 1.5, 1], "spot_direction": [0.35, -1, -0.4],
  "spot_cutoff": 40, "spot_exponent": 2, "diffuse": [1, 0.95, 0.9, 1], "specular": [1, 1, 1, 1]})";
const char* kSun = R"({"position": [-0.6, 1, 0.35, 0], "diffuse": [0.9, 0.9, 1, 1],
  "specular": [0.6, 0.6, 0.6, 1]})";
// A large sphere light (radius 0.4) just in front of the box's +z face (0.05 from its plane), high
// above it: it grazes the face, straddles its plane, and PCSS's receiver-side, cone and horizon
// tests decide there (docs/shadow-maps.md, PCSS).
const char* kGrazing = R"({"position": [1.65, 1.5, -0.067, 1], "diffuse": [1, 1, 0.95, 1],
  "specular": [1, 1, 1, 1], "shadow": {"radius": 0.4}})";
// Unshadowed fill light: its terms go into the shares' base.
const char* kFill = R"({"position": [0.3, 1.0, 1.0, 0], "diffuse": [0.12, 0.12, 0.15, 1],
  "specular": [0, 0, 0, 1], "shadow": {"mode": "off"}})";

struct ShadowCase {
  std::string name;
  std::string text;
  std::vector<std::string> overrides;
};

std::vector<ShadowCase> cases() {
  std::vector<ShadowCase> v;
  const std::string fill = std::string(",") + kFill;
  v.push_back({"point_cube", sceneText(kPoint + fill), {}});
  v.push_back({"spot", sceneText(kSpot), {"shadows.pcf_size=5"}});
  v.push_back({"spot_pcss", sceneText(kSpot), {"lights[0].shadow.radius=0.15"}});
  v.push_back({"directional", sceneText(kSun + fill), {}});
  // A deep view over a long floor: the directional light's map in cascades.
  v.push_back(
      {"directional_cascades",
       sceneText(kSun),
       {"camera.eye=[0, 0.6, 9]", "camera.center=[0, -0.6, -6]", "camera.far=60", "camera.near=0.2",
        "objects[0].params.depth=30", "objects[0].params.divisions_z=30", "shadows.cascades=3"}});
  v.push_back({"three_lights", sceneText(std::string(kPoint) + "," + kSpot + "," + kSun), {}});
  v.push_back(
      {"two_sided_separate_specular_scales_ambient",
       sceneText(std::string(kSpot) + "," + kSun + fill),
       {"light_model.two_side=true", "light_model.color_control=\"separate_specular_color\"",
        "shadows.scales_ambient=true", "shadows.filter=\"none\""}});
  v.push_back({"default_scene",
               "",
               {"shadows.mode=map", "shadows.map_size=1024", "width=256", "height=192",
                "clear_color=[0,0,0,0]"}});
  v.push_back({"pcss_grazing", sceneText(kGrazing), {"shadows.map_size=1024"}});
  return v;
}

Scene load(const ShadowCase& c, Shading shading) {
  std::vector<std::string> o = c.overrides;
  o.push_back(fmt::format("shading={}", nameOf(kShadingNames, shading)));
  return c.text.empty() ? loadDefaultScene(o) : loadScene(c.text, c.name + ".json", o);
}

struct Param {
  std::size_t scene;
  Shading shading;
};

void PrintTo(const Param& p, std::ostream* os) {
  *os << cases()[p.scene].name << " " << nameOf(kShadingNames, p.shading);
}

class GpuShadowsVsCpu : public ::testing::TestWithParam<Param> {};

// The measured agreement (llvmpipe, Mesa 22.3.6, December 2026) over these 36 pictures: 0
// coverage differences, every pixel within 1/255 but one of the default scene's (2/255), ≥ 99.88 %
// exact (the printed numbers; docs/shadow-maps.md). Asserted: within 2/255, ≥ 98 % exact, at
// most 0.1 % over 1/255.
TEST_P(GpuShadowsVsCpu, DrawsTheCpusShadowedPicture) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  const ShadowCase c = cases()[GetParam().scene];
  const Scene scene = load(c, GetParam().shading);
  ASSERT_EQ(scene.shadows.mode, ShadowMode::Map);
  Renderer gpu;
  const Image g = gpu.render(scene);
  EXPECT_GT(gpu.shadowViewsDrawn(), 0u);
  if (c.name == "directional_cascades") {
    EXPECT_EQ(gpu.shadowViewsDrawn(), 3u);  // 3 cascades
  } else if (c.name == "point_cube") {
    EXPECT_EQ(gpu.shadowViewsDrawn(), 6u);  // 6 faces
  }
  const Image cpu = raster::render(scene);
  // The shadows are there: the picture without them differs.
  Scene off = scene;
  off.shadows.mode = ShadowMode::Off;
  const ImageDiff unshadowed = compareImages(gpu.render(off), g, 8);
  EXPECT_GT(unshadowed.pixelsOverTolerance, 100) << "no shadow drawn";
  const std::string name = fmt::format("{}_{}", c.name, nameOf(kShadingNames, scene.shading));
  testing::expectImagesMatch(name, g, cpu, 0, 2, 0.98);
  const ImageDiff d = compareImages(g, cpu, 1);
  std::printf("%-40s %ld of %ld pixels differ by more than 1/255\n", name.c_str(),
              d.pixelsOverTolerance, d.comparedPixels);
  EXPECT_LE(double(d.pixelsOverTolerance), 0.001 * double(d.comparedPixels)) << describe(d);
}

std::vector<Param> params() {
  std::vector<Param> v;
  for (std::size_t i = 0; i < cases().size(); ++i) {
    for (Shading s : {Shading::Flat, Shading::Interpolated, Shading::Gouraud, Shading::Phong}) {
      v.push_back({i, s});
    }
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(Scenes, GpuShadowsVsCpu, ::testing::ValuesIn(params()),
                         [](const ::testing::TestParamInfo<Param>& p) {
                           return fmt::format("{}_{}", cases()[p.param.scene].name,
                                              nameOf(kShadingNames, p.param.shading));
                         });

TEST(GpuShadows, EsContextDrawsTheSamePicture) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGLES30);
  for (Shading shading : {Shading::Gouraud, Shading::Phong}) {
    const Scene scene = load(cases()[5], shading);  // three lights: spot, point, directional
    Renderer gpu(GlslDialect::Es300);
    testing::expectImagesMatch(fmt::format("es_three_lights_{}", nameOf(kShadingNames, shading)),
                               gpu.render(scene), raster::render(scene), 0, 2, 0.98);
  }
}

TEST(GpuShadows, MapsAreKeptBetweenFramesAndRedrawnWhenTheirLightMoves) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  Scene scene = load(cases()[5], Shading::Phong);  // spot (1 view), point (6), sun (1 or more)
  Renderer gpu;
  const Image first = gpu.render(scene);
  const std::size_t all = gpu.shadowViewsDrawn();
  EXPECT_GE(all, 8u);
  EXPECT_EQ(gpu.render(scene), first);
  EXPECT_EQ(gpu.shadowViewsDrawn(), 0u);
  EXPECT_EQ(gpu.shadowViewsKept(), all);
  // The spot light moves: its one view is drawn again, the others kept.
  scene.lighting.lights[1].setPosition(glm::vec4(-1.2f, 3.5f, 1.5f, 1.0f));
  const Image moved = gpu.render(scene);
  EXPECT_EQ(gpu.shadowViewsDrawn(), 1u);
  EXPECT_EQ(gpu.shadowViewsKept(), all - 1);
  testing::expectImagesMatch("spot_moved", moved, raster::render(scene), 0, 2, 0.98);
  // The camera moves: the spot's and the point light's maps (1 + 6 views) stay; the
  // directional light's, fitted to the view, are refitted and redrawn where they changed.
  scene.camera.viewFromWorld =
      glm::lookAt(glm::vec3(1.0f, 2.8f, 6.0f), glm::vec3(0.2f, -0.4f, 0.0f), glm::vec3(0, 1, 0));
  const Image turned = gpu.render(scene);
  EXPECT_GE(gpu.shadowViewsKept(), 7u);
  EXPECT_EQ(gpu.shadowViewsKept() + gpu.shadowViewsDrawn(), all);
  testing::expectImagesMatch("camera_moved", turned, raster::render(scene), 0, 2, 0.98);
  // Shadows off: nothing drawn, and today's picture.
  scene.shadows.mode = ShadowMode::Off;
  const Image off = gpu.render(scene);
  EXPECT_EQ(gpu.shadowViewsDrawn() + gpu.shadowViewsKept(), 0u);
  Renderer fresh;
  EXPECT_EQ(off, fresh.render(scene));
}

TEST(GpuShadows, TooManySharesForTheVaryingsIsAnErrorThatSaysWhy) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  Scene scene = load(cases()[0], Shading::Gouraud);
  scene.lightShadows.clear();  // every light casts maps
  // 12 lights, two-sided, separate specular: 2 sides × (7 + 12 · 6) floats, 41 vectors (llvmpipe
  // passes 32; every GL 3.3 / ES 3.0 context at least 15).
  scene.lighting = LightingState(12);
  for (std::size_t i = 0; i < 12; ++i) {
    scene.lighting.lights[i].setEnabled(true);
    scene.lighting.lights[i].setPosition(glm::vec4(float(i) - 4.0f, 3.0f, 1.0f, 1.0f));
  }
  scene.lighting.model.twoSide = true;
  scene.lighting.model.colorControl = ColorControl::SeparateSpecularColor;
  scene.lightPlacements.clear();
  Renderer gpu;
  try {
    gpu.render(scene);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("12 lights casting shadow maps, two-sided, separate specular needs 41"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("GL_MAX_VARYING_COMPONENTS"), std::string::npos) << what;
  }
  // Phong needs no shares: the same lights draw.
  scene.shading = Shading::Phong;
  EXPECT_NO_THROW(gpu.render(scene));
}

}  // namespace
}  // namespace lightlab::gpu
