// The POV-Ray export against the real POV-Ray 3.7 (Debian's povray): every differential scene
// it can draw covers the same pixels as raster::render except on silhouettes, and a diffuse-only
// scene (one directional light, Lambert on both sides) has the same colours. Also the mapping's
// pieces in the text: the mirrored camera, spot cones, fitted fades.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "differential_scenes.h"
#include "lightlab/codegen/pov.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/image/png.h"
#include "lightlab/render/render.h"

namespace lightlab::codegen {
namespace {

namespace fs = std::filesystem;

bool havePovray() {
  return std::system("command -v povray >/dev/null 2>&1") == 0;
}

// Writes povScene(scene) into a fresh directory, renders it with povArguments(scene) on one
// thread (povray reads and writes only in its working directory by default) and reads the PNG.
Image renderWithPovray(const Scene& scene, const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / fmt::format("lightlab-pov-test-{}-{}", ::getpid(), name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.pov") << povScene(scene);
  std::string command = fmt::format("cd '{}' && povray +Iscene.pov +Oscene.png +WT1", dir.string());
  for (const std::string& a : povArguments(scene)) command += " " + a;
  command += " >povray.log 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::ifstream log(dir / "povray.log");
    std::string text;
    for (std::string l; std::getline(log, l);) text += l + "\n";
    ADD_FAILURE() << command << "\n" << text;
    return Image(scene.width, scene.height);
  }
  Image image = readPng(dir / "scene.png");
  fs::remove_all(dir);
  return image;
}

bool covered(const Image& im, int x, int y) {
  return im.at(x, y).a != 0;
}

// A pixel on a silhouette: its 3×3 neighbourhood in `im` has covered and uncovered pixels.
bool onSilhouette(const Image& im, int x, int y) {
  bool in = false, out = false;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int u = x + dx, v = y + dy;
      if (u < 0 || v < 0 || u >= im.width() || v >= im.height()) continue;
      (covered(im, u, v) ? in : out) = true;
    }
  }
  return in && out;
}

struct Agreement {
  long covered = 0;          ///< by raster::render
  long coverageDiffers = 0;  ///< pixels covered in one picture only
  long offSilhouette = 0;    ///< of those, pixels not on a silhouette of raster::render's
  long compared = 0;         ///< covered in both, not on a silhouette
  int maxColorError = 0;     ///< over `compared`, RGB, 0–255
  long overOneLevel = 0;     ///< of `compared`, pixels with a channel off by more than 1
};

Agreement agreement(const Image& ours, const Image& pov) {
  Agreement a;
  for (int y = 0; y < ours.height(); ++y) {
    for (int x = 0; x < ours.width(); ++x) {
      const bool c = covered(ours, x, y);
      a.covered += c;
      const bool silhouette = onSilhouette(ours, x, y);
      if (c != covered(pov, x, y)) {
        ++a.coverageDiffers;
        a.offSilhouette += !silhouette;
      } else if (c && !silhouette) {
        ++a.compared;
        int e = 0;
        for (int k = 0; k < 3; ++k) e = std::max(e, std::abs(ours.at(x, y)[k] - pov.at(x, y)[k]));
        a.maxColorError = std::max(a.maxColorError, e);
        a.overOneLevel += e > 1;
      }
    }
  }
  return a;
}

std::string describe(const Agreement& a) {
  return fmt::format(
      "{} covered, {} differ in coverage ({} off silhouettes); {} compared: max colour error "
      "{}, {} over 1 level",
      a.covered, a.coverageDiffers, a.offSilhouette, a.compared, a.maxColorError, a.overOneLevel);
}

// POV-Ray has no near and far planes, no depth functions but the nearest hit and no face culling:
// the scenes that test those are not its pictures.
bool povCanDraw(const std::string& name) {
  for (const char* skip : {"clip", "near_plane", "depth_greater", "depth_range", "culled"}) {
    if (name.find(skip) != std::string::npos) return false;
  }
  return true;
}

// Every scene covers the same pixels. The per-pixel (Phong) scenes that POV-Ray can draw exactly
// (povApproximations empty) also have the same colours within 1 level: lights of every type with
// their attenuation and cones, materials, colour material with vertex colours. The viewer is
// local in all of them (POV-Ray has no infinite viewer; coverage does not depend on it).
TEST(Pov, DifferentialScenesCoverTheSamePixelsAndPhongOnesHaveTheSameColours) {
  if (!havePovray()) GTEST_SKIP() << "povray (Debian povray) is not installed";
  std::vector<testing::NamedScene> scenes = testing::rasterScenes();
  for (testing::NamedScene& s : testing::phongScenes()) scenes.push_back(std::move(s));
  long covered = 0, differs = 0;
  int colourChecked = 0;
  for (const testing::NamedScene& named : scenes) {
    if (!povCanDraw(named.name)) continue;
    SCOPED_TRACE(named.name);
    Scene scene = named.make();
    scene.lighting.model.localViewer = true;
    const Agreement a = agreement(raster::render(scene), renderWithPovray(scene, named.name));
    // Every pixel POV-Ray covers and we do not (or the reverse) is on a silhouette, and they are
    // few: a ray through the pixel centre against our top-left rule on the same triangles.
    EXPECT_EQ(a.offSilhouette, 0) << describe(a);
    EXPECT_LE(a.coverageDiffers, a.covered / 200) << describe(a);
    covered += a.covered;
    differs += a.coverageDiffers;
    // An open mesh's back faces under one-sided lighting are the one difference the notes cannot
    // see (it needs to know the mesh is open): OpenGL lights them facing away, POV-Ray towards.
    // phong_point_attenuated's attenuation has k1 and k2: fitted, exact at three distances, and
    // within a level between them too.
    const bool exact = povApproximations(scene).empty() || named.name == "phong_point_attenuated";
    if (scene.shading == Shading::Phong && exact && named.name != "phong_one_sided_open") {
      EXPECT_LE(a.maxColorError, 1) << describe(a);
      ++colourChecked;
    }
  }
  std::printf("coverage: %ld of %ld covered pixels differ (%.3f %%); colours of %d Phong scenes\n",
              differs, covered, 100.0 * double(differs) / double(covered), colourChecked);
  EXPECT_GE(colourChecked, 9);
}

// One directional light, diffuse only, no ambient, per-pixel lighting: POV-Ray's diffuse is
// Lambert's, so the colours agree but for rounding (POV-Ray computes in double).
TEST(Pov, DiffuseOnlySceneHasTheRasterizersColours) {
  if (!havePovray()) GTEST_SKIP() << "povray (Debian povray) is not installed";
  Scene scene = testing::base(Shading::Phong);
  scene.width = scene.height = 192;
  scene.lighting.model.setAmbient(glm::vec4(0, 0, 0, 1));
  Object o = testing::sphere(64, 32);
  o.front.setAmbient(glm::vec4(0, 0, 0, 1));
  o.front.setSpecular(glm::vec4(0, 0, 0, 1));
  scene.objects.push_back(o);
  Object left = testing::sphere(32, 16, glm::vec3(-1.6f, -0.6f, -0.5f), 0.5f);
  left.front = o.front;
  left.front.setDiffuse(glm::vec4(0.2f, 0.9f, 0.4f, 1));
  scene.objects.push_back(left);
  const Agreement a = agreement(raster::render(scene), renderWithPovray(scene, "diffuse"));
  std::printf("diffuse only: %s\n", describe(a).c_str());
  EXPECT_EQ(a.offSilhouette, 0) << describe(a);
  EXPECT_LE(a.maxColorError, 1) << describe(a);
}

TEST(Pov, MirrorsZAndKeepsTheFrustum) {
  Scene scene = testing::base(Shading::Phong);
  scene.width = 200;
  scene.height = 100;
  scene.camera.fovyDegrees = 90.0f;
  scene.objects.push_back(testing::sphere(8, 4, glm::vec3(0, 0, -2)));
  const std::string text = povScene(scene);
  // tan(45°) = 1: up spans 2, right twice that (aspect 2), both positive (POV-Ray's own axes).
  EXPECT_NE(text.find("right <4, 0, 0>"), std::string::npos) << text.substr(0, 2000);
  EXPECT_NE(text.find("up <0, 2, 0>"), std::string::npos);
  // The sphere at world z = -2 is at POV-Ray z = +2.
  EXPECT_NE(text.find("matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 2>"), std::string::npos);
  EXPECT_NE(text.find("no_shadow"), std::string::npos);
}

TEST(Pov, SpotConesAndFadesFollowOpenGL) {
  Scene scene = testing::base(Shading::Phong);
  scene.objects.push_back(testing::sphere(8, 4));
  Light& spot = scene.lighting.lights[1];
  spot.setEnabled(true);
  spot.setDiffuse(glm::vec4(1, 1, 1, 1));
  spot.setSpecular(glm::vec4(1, 1, 1, 1));
  spot.setPosition(glm::vec4(0, 0, 1, 1));
  spot.setSpotCutoff(30.0f);
  spot.setSpotExponent(5.0f);
  spot.setConstantAttenuation(2.0f);
  spot.setQuadraticAttenuation(0.5f);
  const std::string text = povScene(scene);
  EXPECT_NE(text.find("spotlight radius 30 falloff 30 tightness 5"), std::string::npos) << text;
  // 1/(2 + 0.5 d²) = (1/2)/(1 + (d/2)²) = POV-Ray's 2/(1 + (d/2)²) times 1/4: exact.
  EXPECT_NE(text.find("fade_distance 2 fade_power 2"), std::string::npos);
  EXPECT_NE(text.find("color rgb <0.25, 0.25, 0.25>"), std::string::npos);
  for (const std::string& note : povApproximations(scene)) {
    EXPECT_EQ(note.find("Light 1"), std::string::npos) << note;
  }
  spot.setLinearAttenuation(0.1f);  // both terms: fitted, and said so
  bool said = false;
  for (const std::string& note : povApproximations(scene)) said |= note.find("Light 1:") == 0;
  EXPECT_TRUE(said);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(Pov, ShadowsOpticsAndDepthBecomePovRays) {
  Scene scene = testing::base(Shading::Phong);
  scene.objects.push_back(testing::sphere(8, 4));
  scene.objects.push_back(testing::sphere(8, 4, glm::vec3(1, 0, 0)));
  // Shadows off (OpenGL's local model): no object casts one.
  EXPECT_EQ(count(povScene(scene), "no_shadow"), 2u);
  EXPECT_NE(povScene(scene).find("max_trace_level 6"), std::string::npos);  // 5 bounces + 1
  scene.shadows.mode = ShadowMode::Ray;
  scene.objects[1].castsShadows = false;
  scene.trace.maxDepth = 2;
  scene.objects[0].optics.reflectance = glm::vec3(0.5f, 0.25f, 0.0f);
  scene.objects[1].optics.transmittance = glm::vec3(0.8f);
  scene.objects[1].optics.ior = 1.33f;
  scene.lightShadows.resize(1);
  scene.lightShadows[0].radius = 0.5f;
  scene.lightShadows[0].samples = 16;
  const std::string text = povScene(scene);
  EXPECT_EQ(count(text, "no_shadow"), 1u) << "only the object that casts none";
  EXPECT_NE(text.find("max_trace_level 3"), std::string::npos);
  EXPECT_NE(text.find("reflection rgb <0.5, 0.25, 0>"), std::string::npos);
  EXPECT_NE(text.find("rgbt <0.7, 0.5, 0.3, 0.8>"), std::string::npos);
  EXPECT_NE(text.find("interior { ior 1.33 }"), std::string::npos);
  EXPECT_NE(text.find("area_light <1, 0, 0>, <0, 1, 0>, 4, 4 circular orient"), std::string::npos);
  scene.objects[0].optics.fresnel = true;
  EXPECT_NE(povScene(scene).find("reflection { rgb 0, rgb <0.5, 0.25, 0> fresnel on } "
                                 "conserve_energy"),
            std::string::npos);
}

TEST(Pov, ALightWithNoDirectionIsLeftOutNotWrittenAsNaN) {
  Scene scene = testing::base(Shading::Phong);
  scene.objects.push_back(testing::sphere(8, 4));
  scene.lighting.lights[0].setPosition(glm::vec4(0, 0, 0, 0));
  const std::string text = povScene(scene);
  EXPECT_NE(text.find("// light 0: a zero direction; left out"), std::string::npos);
  EXPECT_EQ(text.find("light_source"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
}

TEST(Pov, ADirectionalSpotLightKeepsItsConstantSpotFactor) {
  Scene scene = testing::base(Shading::Phong);
  scene.objects.push_back(testing::sphere(8, 4));
  Light& l = scene.lighting.lights[0];
  l.setPosition(glm::vec4(0, 0, 1, 0));
  l.setSpotDirection(glm::vec3(0, -1, -1));  // 45° from -VP = (0, 0, -1)
  l.setSpotCutoff(60.0f);
  l.setSpotExponent(2.0f);
  EXPECT_NE(povScene(scene).find("color rgb <0.49999997, 0.49999997, 0.49999997>"),
            std::string::npos)
      << "cos² 45° = 1/2";
  l.setSpotCutoff(30.0f);  // outside the cone: dark
  EXPECT_NE(povScene(scene).find("color rgb <0, 0, 0>"), std::string::npos);
}

TEST(Pov, ArgumentsAskForOneRayPerPixelCentreAndLinearOutput) {
  Scene scene = testing::base(Shading::Phong);  // clear alpha 0
  scene.width = 320;
  scene.height = 200;
  const std::vector<std::string> expected = {"+W320", "+H200", "-D", "-A", "File_Gamma=1.0", "+UA"};
  EXPECT_EQ(povArguments(scene), expected);
  scene.clearColor.a = 1.0f;
  scene.trace.samples = 3;
  const std::vector<std::string> supersampled = {"+W320", "+H200", "-D", "+AM1",
                                                 "+A0.0", "+R3",   "-J", "File_Gamma=1.0"};
  EXPECT_EQ(povArguments(scene), supersampled);
}

// The scene's tone map: an sRGB-encoded scene (the Cornell boxes) is written sRGB-encoded by
// POV-Ray too; an exposure POV-Ray cannot apply is said.
TEST(Pov, TheToneMapsTransferIsPovRaysFileGamma) {
  Scene scene = testing::base(Shading::Phong);
  scene.clearColor.a = 1.0f;
  scene.toneMap.transfer = ToneTransfer::Srgb;
  const std::vector<std::string> args = povArguments(scene);
  EXPECT_EQ(args.back(), "File_Gamma=srgb");
  const auto says = [](const std::vector<std::string>& notes) {
    return std::any_of(notes.begin(), notes.end(),
                       [](const std::string& n) { return n.starts_with("Tone map:"); });
  };
  EXPECT_FALSE(says(povApproximations(scene)));
  scene.toneMap.exposure = 2.0f;
  EXPECT_TRUE(says(povApproximations(scene)));
}

// PovOptions::radiosity: POV-Ray's radiosity block, no ambient light, and an emissive square
// lighting the floor below it in the real POV-Ray — black without radiosity (no lights, no
// ambient), lit with it.
TEST(Pov, RadiosityLetsAnEmissiveSquareLightTheFloor) {
  Scene scene;
  scene.width = 48;
  scene.height = 48;
  scene.lighting = LightingState(8);
  for (Light& l : scene.lighting.lights) l.setEnabled(false);
  scene.lighting.model.setAmbient(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  scene.camera.viewFromWorld =
      glm::lookAt(glm::vec3(0.0f, 3.0f, 3.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  scene.camera.fovyDegrees = 40.0f;
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 20.0f;
  auto quad = [](float y, float half, bool up) {
    auto m = std::make_shared<Mesh>();
    const glm::vec3 n(0.0f, up ? 1.0f : -1.0f, 0.0f);
    for (const glm::vec2 c :
         {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      m->positions.emplace_back(c.x * half, y, c.y * half);
      m->normals.push_back(n);
    }
    m->indices = up ? std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2}
                    : std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3};
    return m;
  };
  Object floor;
  floor.mesh = quad(0.0f, 1.0f, true);
  floor.front.setDiffuse(glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  floor.front.setAmbient(glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  Object light;
  light.mesh = quad(0.5f, 0.4f, false);
  light.front.setDiffuse(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  light.front.setEmission(glm::vec4(2.0f, 2.0f, 2.0f, 1.0f));
  light.castsShadows = false;
  scene.objects = {floor, light};

  const std::string text = povScene(scene, {.radiosity = true});
  EXPECT_NE(text.find("  radiosity {"), std::string::npos);
  EXPECT_NE(text.find("ambient_light 0\n"), std::string::npos);
  EXPECT_EQ(povScene(scene).find("radiosity"), std::string::npos);
  if (!havePovray()) GTEST_SKIP() << "povray (Debian povray) is not installed";
  // The floor around the square, seen from above at 45°.
  const auto floorAt = [&](const std::string& pov, const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / fmt::format("lightlab-pov-test-{}-{}", ::getpid(), name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "scene.pov") << pov;
    std::string command =
        fmt::format("cd '{}' && povray +Iscene.pov +Oscene.png +WT1", dir.string());
    for (const std::string& a : povArguments(scene)) command += " " + a;
    EXPECT_EQ(std::system((command + " >povray.log 2>&1").c_str()), 0) << command;
    const Image image = readPng(dir / "scene.png");
    fs::remove_all(dir);
    int lit = 0;  // pixels neither black nor the emitter's saturated white: the lit floor
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x)
        lit += image.at(x, y).g > 20 && image.at(x, y).g < 250;
    }
    return lit;
  };
  EXPECT_EQ(floorAt(povScene(scene), "local"), 0);
  EXPECT_GT(floorAt(text, "radiosity"), 300);
}

// PovOptions::photons: radiosity and POV-Ray's photons; the emissive square also an area light
// (photons leave only from light sources) with its power E·A as POV-Ray's fade gives it, left
// out of radiosity; the glass ball a photon target; and POV-Ray renders the file.
TEST(Pov, PhotonsMakeTheEmitterAnAreaLightAndTheGlassATarget) {
  Scene scene;
  scene.width = 24;
  scene.height = 24;
  scene.lighting = LightingState(8);
  for (Light& l : scene.lighting.lights) l.setEnabled(false);
  scene.camera.viewFromWorld =
      glm::lookAt(glm::vec3(0.0f, 3.0f, 3.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 20.0f;
  auto quad = [](float y, float half, bool up) {
    auto m = std::make_shared<Mesh>();
    for (const glm::vec2 c :
         {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      m->positions.emplace_back(c.x * half, y, c.y * half);
      m->normals.emplace_back(0.0f, up ? 1.0f : -1.0f, 0.0f);
    }
    m->indices = up ? std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2}
                    : std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3};
    return m;
  };
  Object floor;
  floor.mesh = quad(0.0f, 1.0f, true);
  floor.front.setDiffuse(glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  Object light;
  light.mesh = quad(1.0f, 0.25f, false);  // area 0.25, facing down
  light.front.setEmission(glm::vec4(8.0f, 8.0f, 8.0f, 1.0f));
  light.castsShadows = false;
  Object ball;
  ball.mesh = std::make_shared<Mesh>(uvSphere(0.3f, 16, 8));
  ball.worldFromObject = glm::translate(glm::mat4(1.0f), {0.0f, 0.5f, 0.0f});
  ball.optics.transmittance = glm::vec3(1.0f);
  ball.optics.ior = 1.5f;
  scene.objects = {floor, light, ball};
  const std::string text = povScene(scene, {.radiosity = true, .photons = true});
  EXPECT_NE(text.find("  radiosity {"), std::string::npos);
  EXPECT_NE(text.find("  photons { count 100000 gather 64, 64 media off }"), std::string::npos);
  // Its colour: E·A/(2π f²), f = 1e-3 of the emitter's box diagonal (√0.5).
  const std::size_t colour = text.find("  color rgb <", text.find("light_source {"));
  ASSERT_NE(colour, std::string::npos) << text.substr(0, 1500);
  const double f = std::sqrt(0.5) * 1e-3;
  EXPECT_NEAR(std::stod(text.substr(colour + 13)) * (2.0 * 3.14159265358979 * f * f), 8.0 * 0.25,
              1e-5);
  EXPECT_NE(text.find("  area_light <0, 0, -0.5>, <0.5, 0, 0>, 3, 3 jitter"), std::string::npos)
      << text.substr(text.find("light_source {"), 400);
  EXPECT_NE(text.find("  spotlight radius 89.9 falloff 89.9 tightness 1 point_at <0, 0, 0>"),
            std::string::npos);
  const std::size_t target = text.find("  photons { target refraction on reflection on }");
  EXPECT_GT(target, text.find("// object 2"));
  EXPECT_EQ(text.find("photons { target", target + 3), std::string::npos);
  const std::size_t noRadiosity = text.find("  no_radiosity");
  EXPECT_GT(noRadiosity, text.find("// object 1"));
  EXPECT_LT(noRadiosity, text.find("// object 2"));
  EXPECT_EQ(povScene(scene, {.radiosity = true}).find("photons"), std::string::npos);
  if (!havePovray()) GTEST_SKIP() << "povray (Debian povray) is not installed";
  const fs::path dir =
      fs::temp_directory_path() / fmt::format("lightlab-pov-test-{}-photons", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.pov") << text;
  std::string command = fmt::format("cd '{}' && povray +Iscene.pov +Oscene.png +WT1", dir.string());
  for (const std::string& a : povArguments(scene)) command += " " + a;
  EXPECT_EQ(std::system((command + " >povray.log 2>&1").c_str()), 0) << command;
  const Image image = readPng(dir / "scene.png");
  fs::remove_all(dir);
  int lit = 0;  // the floor lit by the area light (0.64 × 0.8 below it)
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) lit += image.at(x, y).g > 20 && image.at(x, y).g < 250;
  }
  EXPECT_GT(lit, 50);
}

}  // namespace
}  // namespace lightlab::codegen
