// End-to-end tests of example scenes whose pictures have a closed form: the Cornell box
// (examples/scenes/cornell_box.json, written by scripts/cornell-box.py from the published data),
// whose floor is lit by one spot light standing in for the area light.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lightlab/image/hdr.h"
#include "lightlab/image/png.h"
#include "run_lightlab.h"
#include "temp_dir_test.h"

namespace {

namespace fs = std::filesystem;

class Examples : public TempDirTest {};

// The scene file's tone map ("tone_map": exposure, transfer; none: the identity), as the CLI
// applies it to the global renderers' linear pictures for the 8-bit formats.
lightlab::ToneMap sceneToneMap(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  lightlab::ToneMap t;
  if (j.contains("tone_map")) {
    const nlohmann::json& m = j["tone_map"];
    if (m.contains("exposure")) t.exposure = m["exposure"].get<float>();
    if (m.contains("transfer")) {
      t.transfer = lightlab::toneTransferFromName(m["transfer"].get<std::string>()).value();
    }
  }
  return t;
}

glm::vec3 vec3Of(const nlohmann::json& j) {
  return {j[0].get<float>(), j[1].get<float>(), j[2]};
}

// The floor of the Cornell box, lit by the scene's one light, is OpenGL's equation in closed form
// there (n = +y, a spot of exponent 1 pointing down, quadratic attenuation only, no specular):
//   c = a_cm · a_cs + d_cm · d_cl · cos²θ / (k₂ d²),  cos θ = (light.y − p.y) / d,
// where the material's ambient equals its diffuse reflectance (Lambertian). Every renderer must
// draw it, at floor points the camera sees and the light reaches unshadowed.
TEST_F(Examples, CornellBoxFloorIsLitAsTheEquationSays) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  std::ifstream in(scene);
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& light = j["lights"][0];
  const glm::vec3 lightPos = vec3Of(light["position"]);
  const float k2 = light["quadratic_attenuation"];
  ASSERT_EQ(light["spot_exponent"], 1);
  ASSERT_EQ(light["constant_attenuation"], 0);
  const glm::vec3 diffuseLight = vec3Of(light["diffuse"]);
  const glm::vec3 ambient = vec3Of(j["light_model"]["ambient"]);
  const glm::vec3 white = vec3Of(j["materials"]["white"]["diffuse"]);
  const nlohmann::json& cam = j["camera"];
  const int w = j["width"], h = j["height"];
  const glm::mat4 clipFromWorld =
      glm::perspective(glm::radians(cam["fovy_degrees"].get<float>()), float(w) / float(h),
                       cam["near"].get<float>(), cam["far"].get<float>()) *
      glm::lookAt(vec3Of(cam["eye"]), vec3Of(cam["center"]), vec3Of(cam["up"]));

  for (const char* renderer : {"cpu", "raytrace"}) {
    SCOPED_TRACE(renderer);
    const std::string png = out(std::string(renderer) + ".png");
    const Outcome r =
        lightlab({"render", scene, "--renderer", renderer, "--set", "shadows.mode=off", "--set",
                  "tone_map.transfer=linear", "-o", png});
    ASSERT_EQ(r.status, 0) << r.err;
    const lightlab::Image img = lightlab::readPng(png);
    ASSERT_EQ(img.width(), w);
    // Floor points in front of both blocks (x is the camera's left), each at a pixel centre.
    for (const glm::vec2 floor : {glm::vec2(450, 150), glm::vec2(500, 60), glm::vec2(60, 40),
                                  glm::vec2(300, 30), glm::vec2(420, 230)}) {
      const glm::vec4 clip = clipFromWorld * glm::vec4(floor.x, 0.0f, floor.y, 1.0f);
      const int px = int(std::floor((clip.x / clip.w + 1.0f) * 0.5f * float(w)));
      const int py = int(std::floor((1.0f - (clip.y / clip.w + 1.0f) * 0.5f) * float(h)));
      // The floor point under that pixel's centre: the ray through it meets y = 0.
      const glm::mat4 worldFromClip = glm::inverse(clipFromWorld);
      const glm::vec2 ndc((float(px) + 0.5f) / float(w) * 2.0f - 1.0f,
                          1.0f - (float(py) + 0.5f) / float(h) * 2.0f);
      glm::vec4 a = worldFromClip * glm::vec4(ndc, -1.0f, 1.0f),
                b = worldFromClip * glm::vec4(ndc, 1.0f, 1.0f);
      const glm::vec3 p0 = glm::vec3(a) / a.w, p1 = glm::vec3(b) / b.w;
      const glm::vec3 p = p0 + (p1 - p0) * (p0.y / (p0.y - p1.y));
      const glm::vec3 toLight = lightPos - p;
      const float d2 = glm::dot(toLight, toLight), cosTheta = toLight.y / std::sqrt(d2);
      const glm::vec3 expected =
          ambient * white + white * diffuseLight * (cosTheta * cosTheta / (k2 * d2));
      const glm::u8vec4 got = img.at(px, py);
      SCOPED_TRACE(testing::Message()
                   << "floor (" << p.x << ", " << p.z << ") at pixel (" << px << ", " << py << ")");
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(float(got[c]), std::min(expected[c], 1.0f) * 255.0f, 1.0f) << "channel " << c;
      }
    }
  }
}

// PCSS shadow maps on the box against the ray tracer's soft shadows (256 samples of the light's
// sphere, nearly noise-free): the box's light (radius 66 mm) hangs 12 mm in front of the tall
// block's front face and grazes it, and its wide kernels cross the red wall and the floor. Before
// the receiver-side, cone and horizon tests (docs/shadow-maps.md, PCSS) the maps drew false
// shadows there — a band across the front face, a spike on the red wall, streaks on the floor:
// mean differences of 3.1, 5.2 and 4.7 /255 in the windows below, 7 %, 27 % and 20 % of their
// pixels over 8/255, 4.2 % of the picture. Measured after: 0.14, 1.2 and 1.6 /255; 0 %, 1.4 % and
// 4.6 % (the floor's: a band at the foot of the tall block, whose face is edge-on in the map);
// 1.0 % of the picture. (Linear pictures, as measured: the scene's own tone map is sRGB.)
TEST_F(Examples, CornellBoxPcssShadowMapsAgreeWithRayTracedSoftShadows) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  const Outcome map = lightlab({"render", scene, "--size", "256x256", "--set", "shadows.mode=map",
                                "--set", "tone_map.transfer=linear", "-o", out("map.png")});
  ASSERT_EQ(map.status, 0) << map.err;
  const Outcome ray = lightlab({"render", scene, "--size", "256x256", "--renderer", "raytrace",
                                "--set", "lights[0].shadow.samples=256", "--set",
                                "tone_map.transfer=linear", "-o", out("ray.png")});
  ASSERT_EQ(ray.status, 0) << ray.err;
  const lightlab::Image a = lightlab::readPng(out("map.png")),
                        b = lightlab::readPng(out("ray.png"));
  ASSERT_EQ(a.width(), 256);
  ASSERT_EQ(b.width(), 256);
  struct Window {
    const char* name;
    int x0, y0, x1, y1;             // pixels [x0, x1) × [y0, y1), row 0 at the top
    double meanAtMost, overAtMost;  // mean |difference| (/255), fraction of pixels over 8/255
  };
  for (const Window& w :
       {Window{"the tall block's front face", 80, 112, 120, 160, 1.0, 0.01},
        Window{"the red wall beside the tall block", 15, 130, 50, 195, 2.0, 0.03},
        Window{"the floor in front of the tall block", 30, 222, 120, 250, 2.5, 0.10},
        Window{"the whole picture", 0, 0, 256, 256, 0.6, 0.02}}) {
    double sum = 0.0;
    int over = 0, n = 0;
    for (int y = w.y0; y < w.y1; ++y) {
      for (int x = w.x0; x < w.x1; ++x, ++n) {
        int d = 0;
        for (int c = 0; c < 3; ++c)
          d = std::max(d, std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])));
        sum += d;
        over += d > 8;
      }
    }
    EXPECT_LE(sum / n, w.meanAtMost) << w.name << ": mean difference (/255)";
    EXPECT_LE(double(over) / n, w.overAtMost)
        << w.name << ": " << over << " of " << n << " pixels differ by more than 8/255";
  }
}

// Radiosity on the same box, its area light the emissive quad (the spot light that stands in
// for it in the local model off): what the local model cannot show appears — the ceiling, which
// no light reaches directly, is lit by the floor and walls, and the red wall bleeds onto the
// white floor beside it.
TEST_F(Examples, CornellBoxByRadiosityBleedsColourAndLightsTheCeiling) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  const Outcome r =
      lightlab({"render", scene, "--renderer", "radiosity", "--size", "128x128", "--set",
                "radiosity.element_size=70", "--set", "lights[0].enabled=false", "--set",
                "tone_map.transfer=linear", "--json", "-o", out("radiosity.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json stats = nlohmann::json::parse(r.out);
  EXPECT_EQ(stats["renderer"], "radiosity");
  EXPECT_GT(stats["radiosity"]["shots"].get<int>(), 100);
  EXPECT_LE(stats["radiosity"]["unshot_fraction"].get<double>(), 0.01);
  const Outcome local = lightlab({"render", scene, "--size", "128x128", "--set",
                                  "light_model.ambient=[0,0,0,1]", "--set", "shadows.mode=off",
                                  "--set", "tone_map.transfer=linear", "-o", out("local.png")});
  ASSERT_EQ(local.status, 0) << local.err;
  const lightlab::Image rad = lightlab::readPng(out("radiosity.png")),
                        loc = lightlab::readPng(out("local.png"));
  // The ceiling, between the light and the back wall (the picture's top middle).
  const glm::u8vec4 ceilingLocal = loc.at(64, 8), ceiling = rad.at(64, 8);
  EXPECT_EQ(ceilingLocal.r, 0) << "no light reaches the ceiling directly";
  EXPECT_GT(ceiling.r, 40) << "interreflection lights it";
  // The floor beside the red wall (the picture's left) and beside the green one (its right):
  // its red-to-green ratio differs between the two far more than in the local model's picture.
  auto ratio = [](glm::u8vec4 p) { return float(p.r) / float(std::max<int>(p.g, 1)); };
  const float bleeding = ratio(rad.at(24, 118)) / ratio(rad.at(104, 118));
  const float localRatio = ratio(loc.at(24, 118)) / ratio(loc.at(104, 118));
  EXPECT_GT(bleeding, 1.3f * localRatio) << "radiosity " << bleeding << ", local " << localRatio;
}

// Adaptive subdivision from the command line: the same box with radiosity.adaptive on has its
// elements split (more of them than the uniform mesh's), and its picture near the uniform one.
TEST_F(Examples, CornellBoxByAdaptiveRadiosity) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  const std::vector<std::string> common{"render",     scene,
                                        "--renderer", "radiosity",
                                        "--size",     "64x64",
                                        "--set",      "radiosity.element_size=70",
                                        "--set",      "lights[0].enabled=false",
                                        "--json"};
  std::vector<std::string> adaptive = common, uniform = common;
  adaptive.insert(adaptive.end(), {"--set", "radiosity.adaptive=true", "--set",
                                   "radiosity.adaptive_levels=2", "-o", out("a.png")});
  uniform.insert(uniform.end(), {"-o", out("u.png")});
  const Outcome a = lightlab(adaptive), u = lightlab(uniform);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(u.status, 0) << u.err;
  const nlohmann::json sa = nlohmann::json::parse(a.out), su = nlohmann::json::parse(u.out);
  EXPECT_GT(sa["radiosity"]["splits"].get<int>(), 0);
  EXPECT_EQ(su["radiosity"]["splits"].get<int>(), 0);
  EXPECT_GT(sa["radiosity"]["elements"].get<int>(), su["radiosity"]["elements"].get<int>());
  EXPECT_LE(sa["radiosity"]["unshot_fraction"].get<double>(), 0.01);
  const lightlab::Image pa = lightlab::readPng(out("a.png")), pu = lightlab::readPng(out("u.png"));
  double diff = 0.0;
  for (int y = 0; y < pa.height(); ++y) {
    for (int x = 0; x < pa.width(); ++x) {
      for (int c = 0; c < 3; ++c) diff += std::abs(int(pa.at(x, y)[c]) - int(pu.at(x, y)[c]));
    }
  }
  EXPECT_LT(diff / (3.0 * pa.width() * pa.height()), 8.0) << "mean difference (/255)";
  const Outcome bad = lightlab({"render", scene, "--renderer", "radiosity", "--set",
                                "radiosity.adaptive_levels=9", "-o", out("x.png")});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--set radiosity.adaptive_levels=9: radiosity.adaptive_levels: expected "
                         "an integer in [1, 6], got 9"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(out("x.png")));
}

// The hemicube method (drawn by the software rasterizer) on the same box: the ceiling lit too,
// and the picture near the ray-cast one.
TEST_F(Examples, CornellBoxByHemicubeRadiosityIsNearTheRayCastOne) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  const std::vector<std::string> common{"render",     scene,
                                        "--renderer", "radiosity",
                                        "--size",     "64x64",
                                        "--set",      "radiosity.element_size=70",
                                        "--set",      "lights[0].enabled=false"};
  std::vector<std::string> hemicube = common, raycast = common;
  hemicube.insert(hemicube.end(), {"--set", "radiosity.form_factors=hemicube", "-o", out("h.png")});
  raycast.insert(raycast.end(), {"-o", out("r.png")});
  const Outcome h = lightlab(hemicube), r = lightlab(raycast);
  ASSERT_EQ(h.status, 0) << h.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const lightlab::Image a = lightlab::readPng(out("h.png")), b = lightlab::readPng(out("r.png"));
  EXPECT_GT(a.at(32, 4).r, 30) << "the ceiling";
  double diff = 0.0, sum = 0.0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        diff += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
        sum += b.at(x, y)[c];
      }
    }
  }
  EXPECT_LT(diff / sum, 0.08) << "mean relative difference " << diff / sum;  // measured 0.046
}

// The scene's tone map (image/hdr.h) is one function for every renderer: the rasterizer's sRGB
// picture is the linear one through toneMapValue, byte for byte; radiosity's exposure comes
// before the clamp (on the vertex radiosities), so half the exposure halves every unclamped byte
// and leaves the light quad white.
TEST_F(Examples, TheToneMapIsOneFunctionForEveryRenderer) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  auto render = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args{"render", scene, "--size", "96x96", "-o", out(name)};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = lightlab(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return lightlab::readPng(out(name));
  };
  const lightlab::Image linear = render("linear.png", {"--set", "tone_map.transfer=linear"});
  const lightlab::Image srgb = render("srgb.png", {});  // the scene's own: sRGB
  const lightlab::ToneMap toSrgb{1.0f, lightlab::ToneTransfer::Srgb};
  int changed = 0;
  for (int y = 0; y < linear.height(); ++y) {
    for (int x = 0; x < linear.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        const unsigned char want =
            lightlab::toneMapValue(float(linear.at(x, y)[c]) / 255.0f, toSrgb);
        ASSERT_EQ(srgb.at(x, y)[c], want) << x << "," << y << " channel " << c;
        changed += want != linear.at(x, y)[c];
      }
    }
  }
  EXPECT_GT(changed, 96 * 96) << "sRGB brightens the dark values";
  const std::vector<std::string> rad{"--renderer", "radiosity",
                                     "--set",      "radiosity.element_size=70",
                                     "--set",      "lights[0].enabled=false",
                                     "--set",      "tone_map.transfer=linear"};
  // Exposures 0.5 and 0.25, where nothing but the light quad reaches 1 (at exposure 1 the short
  // block's top does, and a vertex clamped there pulls the pixels around it).
  std::vector<std::string> half = rad, quarter = rad;
  half.insert(half.end(), {"--set", "tone_map.exposure=0.5"});
  quarter.insert(quarter.end(), {"--set", "tone_map.exposure=0.25"});
  const lightlab::Image full = render("full.png", half), halved = render("half.png", quarter);
  int compared = 0;
  for (int y = 0; y < full.height(); ++y) {
    for (int x = 0; x < full.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        if (full.at(x, y)[c] >= 250) continue;  // clamped: the light itself
        ++compared;
        ASSERT_NEAR(2.0 * halved.at(x, y)[c], full.at(x, y)[c], 2.0) << x << "," << y;
      }
    }
  }
  EXPECT_GT(compared, 96 * 96 * 2);
  // The light quad (emission 50): still white at a quarter of the exposure, which a tone map
  // after the clamp would make grey.
  EXPECT_EQ(full.at(48, 13), (glm::u8vec4{255, 255, 255, 255}));
  EXPECT_EQ(halved.at(48, 13), (glm::u8vec4{255, 255, 255, 255}));
}

TEST_F(Examples, LinearOutputIsRefusedWhereNoLinearPictureIsComputed) {
  const Outcome r = lightlab({"render", "-o", out("x.pfm")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a linear picture (.pfm, .exr) is what the global renderers compute"),
            std::string::npos)
      << r.err;
  const Outcome a = lightlab({"render", "--renderer", "radiosity", "--alpha", "-o", out("x.exr")});
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find("--alpha: .pfm and .exr hold RGB only"), std::string::npos) << a.err;
  EXPECT_FALSE(fs::exists(out("x.pfm")));
  EXPECT_FALSE(fs::exists(out("x.exr")));
}

TEST_F(Examples, RadiositySettingsOutOfRangeAreRefused) {
  const Outcome r = lightlab(
      {"render", "--renderer", "radiosity", "--set", "radiosity.tolerance=0", "-o", out("x.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.err.find(
          "--set radiosity.tolerance=0: radiosity.tolerance: expected a number in (0, 1], got 0"),
      std::string::npos)
      << r.err;
  const Outcome s = lightlab({"render", "--renderer", "radiosity", "--set",
                              "radiosity.form_factors=hemicub", "-o", out("x.png")});
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("did you mean \"hemicube\""), std::string::npos) << s.err;
  const std::string box = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  const Outcome t = lightlab({"render", box, "--renderer", "radiosity", "--set",
                              "radiosity.element_size=0.01", "-o", out("x.png")});
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("makes more than 2000000 elements: expected a larger element size"),
            std::string::npos)
      << t.err;
  EXPECT_FALSE(fs::exists(out("x.png")));
}

// Photon mapping on the box with the glass sphere, its area light the emissive quad: a linear
// .pfm in the shared units (the light quad shows its emission, 50 in red), its statistics, and
// a .png that is exactly its tone map (the same seed, the same picture).
TEST_F(Examples, CornellBoxWithTheGlassSphereByPhotonMapping) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box_glass.json";
  const std::vector<std::string> common{"render",     scene,
                                        "--renderer", "photon",
                                        "--size",     "64x48",
                                        "--set",      "lights[0].enabled=false",
                                        "--set",      "photon.global_photons=20000",
                                        "--set",      "photon.caustic_photons=20000",
                                        "--set",      "photon.gather_rays=4"};
  std::vector<std::string> pfm = common, png = common;
  pfm.insert(pfm.end(), {"--json", "-o", out("photon.pfm")});
  png.insert(png.end(), {"-o", out("photon.png")});
  const Outcome a = lightlab(pfm), b = lightlab(png);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const nlohmann::json stats = nlohmann::json::parse(a.out);
  EXPECT_EQ(stats["renderer"], "photon");
  EXPECT_EQ(stats["photon"]["emitted_global"].get<int>(), 20000);
  EXPECT_GT(stats["photon"]["stored_global"].get<int>(), 20000);  // several bounces a photon
  EXPECT_GT(stats["photon"]["stored_caustic"].get<int>(), 1000);
  const lightlab::HdrImage hdr = lightlab::readHdrImage(out("photon.pfm"));
  ASSERT_EQ(hdr.width(), 64);
  ASSERT_EQ(hdr.height(), 48);
  float brightest = 0.0f;
  for (const glm::vec3& v : hdr.pixels()) brightest = std::max(brightest, v.r);
  // The light quad shows its emission plus what its own diffuse reflectance (0.78) sends back.
  EXPECT_GE(brightest, 50.0f);
  EXPECT_LT(brightest, 52.0f);
  const lightlab::Image picture = lightlab::readPng(out("photon.png"));
  const lightlab::ToneMap tone = sceneToneMap(scene);  // sRGB
  int differ = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      for (int c = 0; c < 3; ++c) {
        differ += picture.at(x, y)[c] != lightlab::toneMapValue(hdr.at(x, y)[c], tone) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(differ, 0);
}

// Photon mapping against radiosity on the plain box (both Lambertian, both the emissive quad):
// the same picture within the noise of final gathering and the radiosity's elements.
TEST_F(Examples, CornellBoxByPhotonMappingIsNearTheRadiosityOne) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  const Outcome r = lightlab({"render", scene, "--renderer", "radiosity", "--size", "96x96",
                              "--set", "radiosity.element_size=35", "--set",
                              "lights[0].enabled=false", "-o", out("radiosity.pfm")});
  const Outcome p = lightlab({"render", scene, "--renderer", "photon", "--size", "96x96", "--set",
                              "lights[0].enabled=false", "-o", out("photon.pfm")});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(p.status, 0) << p.err;
  // Both linear (radiosity's linear view), clamped as an 8-bit picture would be: the light quad.
  lightlab::HdrImage reference = lightlab::readHdrImage(out("radiosity.pfm"));
  lightlab::HdrImage photon = lightlab::readHdrImage(out("photon.pfm"));
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      reference.at(x, y) = glm::min(reference.at(x, y), glm::vec3(1.0f));
      photon.at(x, y) = glm::min(photon.at(x, y), glm::vec3(1.0f));
    }
  }
  const lightlab::HdrDifference d = lightlab::compareHdr(photon, reference, 8);
  std::printf(
      "photon mapping vs radiosity, Cornell box 96x96: RMSE %.4f (%.1f %% of the mean "
      "%.4f), the largest 8x8 block error %.4f at (%d, %d)\n",
      d.rmse, 100.0 * d.relativeRmse(), d.referenceMean, d.largestBlockError, d.blockX, d.blockY);
  // Measured: RMSE 11 % of the mean (the final gather's noise, pixel by pixel), the largest
  // block error 0.037 (at the foot of the tall block, where radiosity's elements interpolate).
  EXPECT_LT(d.relativeRmse(), 0.18);
  EXPECT_LT(d.largestBlockError, 0.06);
}

TEST_F(Examples, PhotonSettingsOutOfRangeAreRefused) {
  const Outcome r =
      lightlab({"render", "--renderer", "photon", "--set", "photon.nearest=0", "-o", out("x.pfm")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--set photon.nearest=0: photon.nearest: expected an integer in [1, 4096], "
                       "got 0"),
            std::string::npos)
      << r.err;
  const Outcome s = lightlab({"render", "--renderer", "photon", "-o", out("x.hdr")});
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("unknown image format \".hdr\": expected .png, .jpg, .jpeg, .bmp, .tga, "
                       ".pfm, .exr"),
            std::string::npos)
      << s.err;
  EXPECT_FALSE(fs::exists(out("x.pfm")));
  EXPECT_FALSE(fs::exists(out("x.hdr")));
  const Outcome a =
      lightlab({"render", "--renderer", "photon", "--set", "photon.method=progressive", "--set",
                "photon.alpha=1", "-o", out("a.pfm")});
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find("--set photon.alpha=1: photon.alpha: expected a number in (0, 1), got 1"),
            std::string::npos)
      << a.err;
  EXPECT_FALSE(fs::exists(out("a.pfm")));
}

// Progressive photon mapping from the command line: the glass box's linear picture, and --json
// counts its passes, hit points and the photons of every pass.
TEST_F(Examples, CornellBoxWithTheGlassSphereByProgressivePhotonMapping) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box_glass.json";
  const Outcome r = lightlab({"render", scene, "--renderer", "photon", "--size", "32x24", "--set",
                              "lights[0].enabled=false", "--set", "photon.method=progressive",
                              "--set", "photon.passes=3", "--set", "photon.photons_per_pass=2000",
                              "-o", out("p.pfm"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["photon"]["passes"], 3);
  EXPECT_EQ(j["photon"]["emitted_global"], 6000);
  EXPECT_GT(j["photon"]["hit_points"].get<int>(), 32 * 24 / 2);
  EXPECT_EQ(j["photon"]["emitted_caustic"], 0);
  const lightlab::HdrImage image = lightlab::readHdrImage(out("p.pfm"));
  EXPECT_EQ(image.width(), 32);
  EXPECT_EQ(image.height(), 24);
}

// A byte of a tone-mapped picture back to the linear value it encodes (before the exposure).
float linearOfByte(unsigned char b, const lightlab::ToneMap& t) {
  const float c = float(b) / 255.0f;
  const float v = t.transfer == lightlab::ToneTransfer::Srgb
                      ? (c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f))
                      : c;
  return v / t.exposure;
}

// The path tracer on the box writes the linear picture as it is (.pfm, .exr: the same floats,
// read back by readHdrImage) and tone-maps it for .png; its --json counts its paths and rays.
TEST_F(Examples, CornellBoxByPathTracingWritesLinearPictures) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  const std::vector<std::string> common{"render",     scene,
                                        "--renderer", "pathtrace",
                                        "--size",     "32x32",
                                        "--set",      "lights[0].enabled=false",
                                        "--set",      "pathtrace.samples=16",
                                        "--threads",  "2"};
  auto run = [&](const std::string& file, bool json) {
    std::vector<std::string> args = common;
    if (json) args.push_back("--json");
    args.insert(args.end(), {"-o", out(file)});
    return lightlab(args);
  };
  const Outcome p = run("pt.pfm", true), e = run("pt.exr", false), g = run("pt.png", false);
  ASSERT_EQ(p.status, 0) << p.err;
  ASSERT_EQ(e.status, 0) << e.err;
  ASSERT_EQ(g.status, 0) << g.err;
  const nlohmann::json stats = nlohmann::json::parse(p.out);
  EXPECT_EQ(stats["renderer"], "pathtrace");
  EXPECT_EQ(stats["pathtrace"]["samples_per_pixel"], 16);
  EXPECT_EQ(stats["pathtrace"]["paths"], 32 * 32 * 16);
  EXPECT_EQ(stats["pathtrace"]["camera_rays"], 32 * 32 * 16);
  EXPECT_GT(stats["pathtrace"]["shadow_rays"].get<double>(), 32 * 32 * 16);
  EXPECT_GT(stats["pathtrace"]["rays_per_second"].get<double>(), 0.0);
  const lightlab::HdrImage pfm = lightlab::readHdrImage(out("pt.pfm"));
  const lightlab::HdrImage exr = lightlab::readHdrImage(out("pt.exr"));
  ASSERT_EQ(pfm.width(), 32);
  ASSERT_EQ(pfm.height(), 32);
  EXPECT_TRUE(pfm == exr) << "the same seed, the same floats in both files";
  // Linear: the light quad (top middle) shows its emission, far above 1 (50, 31.8, 8.8 plus
  // what it reflects), and the ceiling beside it is lit by the room.
  float brightest = 0.0f;
  for (const glm::vec3& v : pfm.pixels()) brightest = std::max(brightest, v.r);
  EXPECT_GT(brightest, 50.0f);
  EXPECT_GT(pfm.at(16, 1).r, 0.05f);
  // The .png is the scene's tone map of the same picture.
  const lightlab::Image png = lightlab::readPng(out("pt.png"));
  const lightlab::Image mapped = lightlab::toneMap(pfm, sceneToneMap(scene));
  EXPECT_TRUE(png == mapped);
}

// Radiosity's solution as a linear picture (-o x.pfm): the ray-cast view of the same vertex
// radiosities the rasterizer draws for .png, so the two agree where nothing clamps (compared in
// linear values: the .png's bytes decoded through the scene's tone map), and its mean is the path
// tracer's within their two errors.
TEST_F(Examples, RadiosityWritesItsLinearView) {
  const std::string scene = std::string(LIGHTLAB_EXAMPLES_DIR) + "/scenes/cornell_box.json";
  const std::vector<std::string> common{"render", scene,
                                        "--size", "64x64",
                                        "--set",  "radiosity.element_size=70",
                                        "--set",  "lights[0].enabled=false"};
  std::vector<std::string> pfmArgs = common, pngArgs = common, ptArgs = common;
  pfmArgs.insert(pfmArgs.end(), {"--renderer", "radiosity", "-o", out("rad.pfm")});
  pngArgs.insert(pngArgs.end(), {"--renderer", "radiosity", "-o", out("rad.png")});
  ptArgs.insert(ptArgs.end(),
                {"--renderer", "pathtrace", "--set", "pathtrace.samples=64", "-o", out("pt.pfm")});
  const Outcome a = lightlab(pfmArgs), b = lightlab(pngArgs), c = lightlab(ptArgs);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  ASSERT_EQ(c.status, 0) << c.err;
  const lightlab::HdrImage rad = lightlab::readHdrImage(out("rad.pfm"));
  const lightlab::Image drawn = lightlab::readPng(out("rad.png"));
  const lightlab::ToneMap t = sceneToneMap(scene);
  int close = 0, compared = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (rad.at(x, y).r * t.exposure >= 1.0f) continue;  // the light: clamped in both
      ++compared;
      bool near = true;
      for (int k = 0; k < 3; ++k) {
        near = near && std::abs(linearOfByte(drawn.at(x, y)[k], t) - rad.at(x, y)[k]) <=
                           3.0f / 255.0f / t.exposure;
      }
      close += near ? 1 : 0;
    }
  }
  EXPECT_GT(close, compared * 95 / 100) << close << " of " << compared;
  const lightlab::HdrDifference d =
      lightlab::compareHdr(rad, lightlab::readHdrImage(out("pt.pfm")));
  EXPECT_LT(d.relativeRmse(), 0.2);
}

TEST_F(Examples, LinearPicturesAndPathTraceSettingsAreChecked) {
  const Outcome r = lightlab({"render", "-o", out("x.pfm")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a linear picture (.pfm, .exr) is what the global renderers compute: use "
                       "--renderer radiosity"),
            std::string::npos)
      << r.err;
  const Outcome s = lightlab(
      {"render", "--renderer", "pathtrace", "--set", "pathtrace.max_depth=0", "-o", out("x.exr")});
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("pathtrace.max_depth: expected an integer in [1, 64], got 0"),
            std::string::npos)
      << s.err;
  const Outcome t = lightlab({"render", "--renderer", "pathtrace", "--alpha", "-o", out("x.exr")});
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("--alpha: .pfm and .exr hold RGB only"), std::string::npos) << t.err;
  EXPECT_FALSE(fs::exists(out("x.pfm")));
  EXPECT_FALSE(fs::exists(out("x.exr")));
}

}  // namespace
