// End-to-end tests of the drawing commands (render, compare, materials, info, profile): the real
// binary on real files, checking exit statuses, the images written and the exact error messages.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <glm/common.hpp>
#include <glm/vec4.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lightlab/image/png.h"
#include "run_lightlab.h"
#include "temp_dir_test.h"

namespace {

namespace fs = std::filesystem;

// A fresh output directory per test.
class Drawing : public TempDirTest {};

TEST_F(Drawing, RenderDefaultSceneWritesAPng) {
  const Outcome r = lightlab({"render", "-o", out("default.png"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const lightlab::Image img = lightlab::readPng(out("default.png"));
  EXPECT_EQ(img.width(), 512);
  EXPECT_EQ(img.height(), 384);
  const nlohmann::json stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["width"], 512);
  EXPECT_GT(stats["triangles_in"].get<int>(), 5000) << "the teapot and the spheres";
  EXPECT_EQ(stats["triangles_skipped"], 0) << "no culling in the default scene";
  // Something is lit: not one colour everywhere.
  EXPECT_NE(img.at(10, 10), img.at(256, 150));
  // With back faces culled, cluster culling skips some before the vertex stage: of those the
  // pipeline would not draw anyway.
  const Outcome c =
      lightlab({"render", "-o", out("culled.png"), "--json", "--set", "raster.cull=back"});
  ASSERT_EQ(c.status, 0) << c.err;
  const nlohmann::json culled = nlohmann::json::parse(c.out);
  const int in = culled["triangles_in"], drawn = culled["triangles_drawn"],
            skipped = culled["triangles_skipped"];
  EXPECT_GT(skipped, 0);
  EXPECT_LE(skipped, in - drawn);
}

TEST_F(Drawing, RenderedQuadHasTheHandComputedColour) {
  // quad.json: a plane facing the eye, light 0 along +z, OpenGL's default material: every pixel
  // is 0.2·0.2 (global ambient × ambient) + 0.8 (diffuse, n·L = 1) = 0.84 → 214.
  for (const char* shading : {"flat", "interpolated", "gouraud", "phong"}) {
    const Outcome r = lightlab({"render", "quad.json", "--shading", shading, "-o", out("q.png")});
    ASSERT_EQ(r.status, 0) << r.err;
    const lightlab::Image img = lightlab::readPng(out("q.png"));
    ASSERT_EQ(img.width(), 32);
    EXPECT_EQ(img.at(16, 12), glm::u8vec4(214, 214, 214, 255)) << shading;
    EXPECT_EQ(img.at(0, 0), glm::u8vec4(214, 214, 214, 255)) << shading;
  }
  // The textbook variant differs only in the specular term: same colour here.
  const Outcome t = lightlab({"render", "quad.json", "--variant", "textbook", "-o", out("t.png")});
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_EQ(lightlab::readPng(out("t.png")).at(5, 5), glm::u8vec4(214, 214, 214, 255));
}

TEST_F(Drawing, SizeAndSetOverrideTheFile) {
  // --set before the scene file: each --set takes exactly one KEY=VALUE.
  const Outcome r = lightlab({"render", "--set", "lights[0].diffuse=[0.5, 0.5, 0.5, 1]",
                              "quad.json", "--size", "20x10", "-o", out("s.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  const lightlab::Image img = lightlab::readPng(out("s.png"));
  EXPECT_EQ(img.width(), 20);
  EXPECT_EQ(img.height(), 10);
  EXPECT_EQ(img.at(10, 5), glm::u8vec4(112, 112, 112, 255));  // 0.04 + 0.8·0.5 = 0.44 → 112
}

TEST_F(Drawing, CompareMaterialsInfoAndProfile) {
  Outcome r = lightlab({"compare", "quad.json", "--size", "40x30", "-o", out("c.png"),
                        "--coarse-set", "objects[0].params.divisions_x=1"});
  ASSERT_EQ(r.status, 0) << r.err;
  lightlab::Image img = lightlab::readPng(out("c.png"));
  EXPECT_EQ(img.width(), 8 + 4 * (40 + 8));  // four panels a row, two rows
  EXPECT_EQ(img.height(), 30 + 8 + 2 * (30 + 22 + 8));

  r = lightlab({"materials", "--cell", "32", "--columns", "6", "-o", out("m.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  img = lightlab::readPng(out("m.png"));
  EXPECT_EQ(img.width(), 8 + 6 * (32 + 8));
  EXPECT_EQ(img.height(), 30 + 8 + 5 * (32 + 22 + 8));  // 29 presets in 5 rows

  r = lightlab({"info", "quad.json", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info["triangles"], 8);
  EXPECT_EQ(info["lights_by_type"]["directional"], 1);

  r = lightlab({"profile", "quad.json", "-o", out("p.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lightlab::readPng(out("p.png")).height(), 24 + 24 + 160);
}

TEST_F(Drawing, ErrorsNameThePlaceAndLeaveNoFile) {
  struct Case {
    std::vector<std::string> args;
    int status;
    std::string message;
  };
  const Case cases[] = {
      {{"render", "quad.json", "--size", "12"},
       2,
       "lightlab: --size: \"12\" is not a size: expected WIDTHxHEIGHT, e.g. 800x600\nRun "
       "'lightlab render --help' for usage.\n"},
      {{"render", "bad_scene_key.json"},
       2,
       "lightlab: bad_scene_key.json:2:3: unknown key \"widht\" at the top level (did you mean "
       "\"width\"?)\n"},
      {{"render", "bad_scene_range.json"},
       2,
       "lightlab: bad_scene_range.json:6:31: objects[0].material.shininess: GL_SHININESS = 200 is "
       "invalid: expected [0, 128]\n"},
      {{"render", "quad.json", "--set", "camera.fovy=3"},
       2,
       "lightlab: --set camera.fovy=3: unknown key \"fovy\" in camera (did you mean "
       "\"fovy_degrees\"?)\n"},
      {{"render", "bad_scene_model.json"},
       2,
       "lightlab: bad_scene_model.json:1:22: objects[0].model: cannot find model file "
       "\"nothere.obj\"\n"},
      {{"render", "no_such_scene.json"},
       2,
       "lightlab: no_such_scene.json: cannot open file: No such file or directory\n"},
      {{"profile", "quad.json", "--row", "9999"},
       2,
       "lightlab: --row: row 9999 is outside the image: expected [0, 23]\n"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"-o", out("x.png")});
    const Outcome r = lightlab(args);
    EXPECT_EQ(r.status, c.status) << args[1];
    EXPECT_EQ(r.err, c.message);
    EXPECT_FALSE(fs::exists(out("x.png"))) << "no output on error";
  }
  // An output in a directory that does not exist: refused before rendering, nothing left behind.
  const Outcome r = lightlab({"render", "quad.json", "-o", out("missing/dir/x.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("No such file or directory"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace

namespace {

// Every lecture figure's scene loads and renders (docs/gallery is made from them).
TEST_F(Drawing, EveryLectureSceneRenders) {
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(LIGHTLAB_EXAMPLES_DIR) / "lecture")) {
    if (entry.path().extension() != ".json") continue;
    ++scenes;
    const Outcome r =
        lightlab({"render", entry.path().string(), "--size", "64x48", "-o", out("l.png")});
    EXPECT_EQ(r.status, 0) << entry.path() << ": " << r.err;
  }
  EXPECT_GE(scenes, 20);
}

}  // namespace

namespace {

// --renderer gpu: the same scenes through OpenGL (headless EGL). Where no context can be made
// the command fails with exit status 1 and says why; the test then skips, unless
// LIGHTLAB_REQUIRE_GPU=1 (CI) makes that a failure.
bool gpuUnavailable(const Outcome& r) {
  if (r.status != 1 || r.err.find("--renderer gpu: no OpenGL") == std::string::npos) return false;
  const char* require = std::getenv("LIGHTLAB_REQUIRE_GPU");
  return require == nullptr || std::string(require).empty() || std::string(require) == "0";
}

// In a sanitizer build, LeakSanitizer's scan of the threads' dynamic TLS crashes its tracer
// ("Tracer caught signal 11") in a lightlab that drew with the GPU: once Embree and oneTBB take
// the static TLS surplus, Mesa's dlopened driver gets dynamic TLS. The GPU runs leave that scan out
// (use_tls=0; cmake/lsan.supp then names the one block ld.so holds). Elsewhere the variable is
// not read.
void skipDynamicTlsScan() {
  const char* old = std::getenv("LSAN_OPTIONS");
  const std::string value =
      (old != nullptr && *old != 0 ? std::string(old) + ":" : "") + "use_tls=0";
  setenv("LSAN_OPTIONS", value.c_str(), 1);
}

TEST_F(Drawing, RenderWithTheGpuRendererMatchesTheCpuRenderer) {
  skipDynamicTlsScan();
  for (const char* shading : {"flat", "interpolated", "gouraud", "phong"}) {
    const Outcome r = lightlab(
        {"render", "quad.json", "--renderer", "gpu", "--shading", shading, "-o", out("q.png")});
    if (gpuUnavailable(r)) GTEST_SKIP() << r.err;
    ASSERT_EQ(r.status, 0) << r.err;
    const lightlab::Image img = lightlab::readPng(out("q.png"));
    ASSERT_EQ(img.width(), 32);
    EXPECT_EQ(img.at(16, 12), glm::u8vec4(214, 214, 214, 255)) << shading;
    EXPECT_EQ(img.at(0, 0), glm::u8vec4(214, 214, 214, 255)) << shading;
  }
  // The default scene (teapot, spheres, texture) by both renderers: the same picture up to
  // llvmpipe's float approximations (colours within 2/255) and a few edge pixels.
  const Outcome g = lightlab({"render", "--renderer", "gpu", "--json", "-o", out("gpu.png")});
  ASSERT_EQ(g.status, 0) << g.err;
  const nlohmann::json stats = nlohmann::json::parse(g.out);
  EXPECT_EQ(stats["renderer"], "gpu");
  EXPECT_GT(stats["triangles_in"].get<int>(), 5000);
  EXPECT_NE(stats["device"].get<std::string>().find("EGL"), std::string::npos);
  const Outcome c = lightlab({"render", "-o", out("cpu.png")});
  ASSERT_EQ(c.status, 0) << c.err;
  const lightlab::Image gpu = lightlab::readPng(out("gpu.png"));
  const lightlab::Image cpu = lightlab::readPng(out("cpu.png"));
  ASSERT_EQ(gpu.width(), cpu.width());
  ASSERT_EQ(gpu.height(), cpu.height());
  long over = 0, exact = 0;
  int maxError = 0;
  for (int y = 0; y < gpu.height(); ++y) {
    for (int x = 0; x < gpu.width(); ++x) {
      const glm::ivec4 d = glm::abs(glm::ivec4(gpu.at(x, y)) - glm::ivec4(cpu.at(x, y)));
      const int e = std::max({d.r, d.g, d.b, d.a});
      over += e > 2;
      exact += e == 0;
      maxError = std::max(maxError, e);
    }
  }
  std::printf("default scene, gpu vs cpu: max error %d, %ld pixels over 2, %ld of %d exact\n",
              maxError, over, exact, gpu.width() * gpu.height());
  EXPECT_LE(over * 1000, long(gpu.width()) * gpu.height()) << over << " pixels differ by > 2";
}

// --renderer raytrace: the Whitted ray tracer draws the rasterizer's picture when nothing global
// (shadows, reflection, refraction) is on; --json counts its rays.
TEST_F(Drawing, RenderWithTheRayTracerMatchesTheCpuRenderer) {
  const Outcome t =
      lightlab({"render", "--renderer", "raytrace", "--json", "-o", out("traced.png")});
  ASSERT_EQ(t.status, 0) << t.err;
  const nlohmann::json stats = nlohmann::json::parse(t.out);
  EXPECT_EQ(stats["renderer"], "raytrace");
  EXPECT_EQ(stats["primary_rays"], 512 * 384);
  EXPECT_EQ(stats["shadow_rays"], 0);
  EXPECT_EQ(stats["secondary_rays"], 0);
  EXPECT_GT(stats["rays_per_second"].get<double>(), 0.0);
  EXPECT_GT(stats["triangles_in"].get<int>(), 5000);
  const Outcome c = lightlab({"render", "-o", out("cpu.png")});
  ASSERT_EQ(c.status, 0) << c.err;
  const lightlab::Image traced = lightlab::readPng(out("traced.png"));
  const lightlab::Image cpu = lightlab::readPng(out("cpu.png"));
  ASSERT_EQ(traced.width(), cpu.width());
  ASSERT_EQ(traced.height(), cpu.height());
  long over = 0;
  for (int y = 0; y < cpu.height(); ++y) {
    for (int x = 0; x < cpu.width(); ++x) {
      const glm::ivec4 d = glm::abs(glm::ivec4(traced.at(x, y)) - glm::ivec4(cpu.at(x, y)));
      over += std::max({d.r, d.g, d.b, d.a}) > 1;
    }
  }
  EXPECT_LE(over * 1000, long(cpu.width()) * cpu.height()) << over << " pixels differ by > 1";
}

// The scene's global settings reach the ray tracer through --set: shadow rays for every light,
// a mirror floor, 2×2 antialiasing.
TEST_F(Drawing, RenderWithTheRayTracerTakesShadowsMirrorsAndSamplesFromTheScene) {
  const Outcome plain = lightlab(
      {"render", "--renderer", "raytrace", "--size", "128x96", "--json", "-o", out("plain.png")});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const Outcome t = lightlab({"render", "--renderer", "raytrace", "--size", "128x96", "--json",
                              "-o", out("global.png"), "--set", "shadows.mode=\"ray\"", "--set",
                              "objects[1].optics.reflectance=[0.5,0.5,0.5]", "--set",
                              "trace.max_depth=1", "--set", "trace.samples=2"});
  ASSERT_EQ(t.status, 0) << t.err;
  const nlohmann::json stats = nlohmann::json::parse(t.out);
  EXPECT_EQ(stats["primary_rays"], 4 * 128 * 96) << "2×2 samples per pixel";
  EXPECT_GT(stats["shadow_rays"].get<long>(), 128 * 96);
  EXPECT_GT(stats["secondary_rays"].get<long>(), 1000) << "the floor reflects";
  EXPECT_NE(lightlab::readPng(out("global.png")), lightlab::readPng(out("plain.png")));
}

TEST_F(Drawing, UnknownRendererIsABadUsage) {
  const Outcome r = lightlab({"render", "--renderer", "vulkan", "-o", out("x.png")});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--renderer"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("x.png")));
}

TEST_F(Drawing, ShadowMapsFromTheSceneFileAndSet) {
  // shadow.json: a ball at (0, 1, 0) over a floor, seen from straight above, a directional light
  // from (1, 1, 0): the ball's shadow is centred on (−1, 0, 0), pixel (21, 32); pixel (48, 48),
  // the floor at (1.5, 0, 1.5), is lit.
  for (const char* shading : {"gouraud", "phong", "flat"}) {
    const Outcome off =
        lightlab({"render", "shadow.json", "--shading", shading, "-o", out("off.png")});
    ASSERT_EQ(off.status, 0) << off.err;
    const Outcome on = lightlab({"render", "shadow.json", "--shading", shading, "--set",
                                 "shadows.mode=map", "-o", out("on.png"), "--json"});
    ASSERT_EQ(on.status, 0) << on.err;
    const lightlab::Image a = lightlab::readPng(out("off.png")),
                          b = lightlab::readPng(out("on.png"));
    // In the shadow the light's diffuse term is gone: 0.2·0.2 + 0.2·0.7·0 (ambient only) against
    // 0.04 + 0.8·0.7·cos 45°.
    EXPECT_EQ(b.at(21, 32), glm::u8vec4(10, 10, 10, 255)) << shading;
    EXPECT_GT(a.at(21, 32).r, 100) << shading;
    EXPECT_EQ(b.at(48, 48), a.at(48, 48)) << shading;
  }
  // Per light: the light's own mode, and a map size out of range is refused with its place.
  const Outcome perLight = lightlab(
      {"render", "shadow.json", "--set", "lights[0].shadow.mode=map", "-o", out("light.png")});
  ASSERT_EQ(perLight.status, 0) << perLight.err;
  EXPECT_EQ(lightlab::readPng(out("light.png")).at(21, 32), glm::u8vec4(10, 10, 10, 255));
  const Outcome bad =
      lightlab({"render", "shadow.json", "--set", "shadows.map_size=4", "-o", out("bad.png")});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("map_size"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out("bad.png")));
}

// --renderer gpu draws the CPU's shadow maps: the lecture's "light from the left" slide (a point
// light's cube, PCF 3 × 3) by both renderers (measured: 8 of 120,000 pixels differ, by 1/255),
// and shadow.json's predicted shadow under --set.
TEST_F(Drawing, RenderWithTheGpuRendererDrawsTheCpusShadowMaps) {
  skipDynamicTlsScan();
  const std::string scene =
      std::string(LIGHTLAB_EXAMPLES_DIR) + "/lecture/16_light_from_the_left.json";
  for (const char* shading : {"phong", "gouraud"}) {
    const Outcome g = lightlab(
        {"render", scene, "--renderer", "gpu", "--shading", shading, "-o", out("gpu.png")});
    if (gpuUnavailable(g)) GTEST_SKIP() << g.err;
    ASSERT_EQ(g.status, 0) << g.err;
    const Outcome c = lightlab({"render", scene, "--shading", shading, "-o", out("cpu.png")});
    ASSERT_EQ(c.status, 0) << c.err;
    const Outcome off = lightlab({"render", scene, "--renderer", "gpu", "--shading", shading,
                                  "--set", "shadows.mode=off", "-o", out("off.png")});
    ASSERT_EQ(off.status, 0) << off.err;
    const lightlab::Image gpu = lightlab::readPng(out("gpu.png")),
                          cpu = lightlab::readPng(out("cpu.png")),
                          unshadowed = lightlab::readPng(out("off.png"));
    ASSERT_EQ(gpu.width(), cpu.width());
    ASSERT_EQ(gpu.height(), cpu.height());
    long over1 = 0, shadowed = 0;
    int maxError = 0;
    for (int y = 0; y < gpu.height(); ++y) {
      for (int x = 0; x < gpu.width(); ++x) {
        const glm::ivec4 d = glm::abs(glm::ivec4(gpu.at(x, y)) - glm::ivec4(cpu.at(x, y)));
        const int e = std::max({d.r, d.g, d.b, d.a});
        over1 += e > 1;
        maxError = std::max(maxError, e);
        const glm::ivec4 u = glm::abs(glm::ivec4(gpu.at(x, y)) - glm::ivec4(unshadowed.at(x, y)));
        shadowed += std::max({u.r, u.g, u.b}) > 8;
      }
    }
    EXPECT_LE(maxError, 2) << shading;
    EXPECT_LE(over1 * 1000, long(gpu.width()) * gpu.height()) << shading;
    EXPECT_GT(shadowed, 2000) << shading << ": the shadows are drawn";
  }
  const Outcome set = lightlab({"render", "shadow.json", "--renderer", "gpu", "--set",
                                "shadows.mode=map", "-o", out("set.png")});
  ASSERT_EQ(set.status, 0) << set.err;
  const lightlab::Image b = lightlab::readPng(out("set.png"));
  EXPECT_EQ(b.at(21, 32), glm::u8vec4(10, 10, 10, 255));
  EXPECT_GT(b.at(48, 48).r, 100);
}

TEST_F(Drawing, HardShadowMapsAgreeWithShadowRays) {
  // The lecture's "light from the left" slide (a ball and a box on a floor, a point light from
  // the left) with hard shadow maps (one tap) and with shadow rays: the same picture but for a
  // few pixels, nearly all on the shadows' edges (measured: 28 of 120,000 differ by more than
  // 2/255, 3 of them farther than 2 pixels from an edge).
  const std::string scene =
      std::string(LIGHTLAB_EXAMPLES_DIR) + "/lecture/16_light_from_the_left.json";
  const Outcome map =
      lightlab({"render", scene, "--set", "shadows.filter=none", "-o", out("map.png")});
  ASSERT_EQ(map.status, 0) << map.err;
  const Outcome ray = lightlab({"render", scene, "--renderer", "raytrace", "--set",
                                "shadows.mode=ray", "-o", out("ray.png")});
  ASSERT_EQ(ray.status, 0) << ray.err;
  const Outcome off =
      lightlab({"render", scene, "--set", "shadows.mode=off", "-o", out("off.png")});
  ASSERT_EQ(off.status, 0) << off.err;
  const lightlab::Image a = lightlab::readPng(out("map.png")),
                        b = lightlab::readPng(out("ray.png")),
                        c = lightlab::readPng(out("off.png"));
  auto differs = [](glm::u8vec4 p, glm::u8vec4 q) {
    return std::abs(int(p.r) - int(q.r)) > 2 || std::abs(int(p.g) - int(q.g)) > 2 ||
           std::abs(int(p.b) - int(q.b)) > 2;
  };
  int different = 0, shadowed = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      different += differs(a.at(x, y), b.at(x, y));
      shadowed += differs(b.at(x, y), c.at(x, y));
    }
  }
  EXPECT_GT(shadowed, 5000);  // the shadows are there (about 9,000 pixels)
  EXPECT_LT(different, a.width() * a.height() / 1000) << different;  // under 0.1 %
}

}  // namespace
