// Photon mapping: the photons carry the lights' power, the global map's irradiance under a point
// light is OpenGL's I·att·cos, the furnace (a closed box of reflectance ρ emitting E) converges
// toward E / (1 − ρ), a glass sphere focuses a caustic on the floor, and one seed gives one
// picture on any number of threads. Progressive photon mapping converges to the path tracer on
// the Cornell box, past the final gather's bias, and shows the glass sphere's caustic.
#include "lightlab/global/photon.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/geometry/shapes.h"
#include "lightlab/global/pathtrace.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::global {
namespace {

constexpr double kPi = std::numbers::pi;

// One quad (two triangles) with its own normal, counter-clockwise seen from its front.
void addQuad(Mesh& m, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
             const glm::vec3& d) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  const auto base = std::uint32_t(m.positions.size());
  for (const glm::vec3& p : {a, b, c, d}) {
    m.positions.push_back(p);
    m.normals.push_back(n);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

// The floor y = 0, |x|, |z| ≤ half, facing +y, of reflectance rho.
Object floorQuad(float half, float rho) {
  auto m = std::make_shared<Mesh>();
  addQuad(*m, {-half, 0, -half}, {-half, 0, half}, {half, 0, half}, {half, 0, -half});
  Object o;
  o.mesh = m;
  o.front.setDiffuse(glm::vec4(rho, rho, rho, 1.0f));
  o.back = o.front;
  return o;
}

Scene darkScene() {
  Scene s;
  s.lighting = LightingState(8);
  for (Light& l : s.lighting.lights) l.setEnabled(false);
  return s;
}

Light& firstLight(Scene& s, const glm::vec4& position, const glm::vec3& intensity) {
  Light& l = s.lighting.lights[0];
  l.setEnabled(true);
  l.setPosition(position);
  l.setDiffuse(glm::vec4(intensity, 1.0f));
  return l;
}

double relative(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(PhotonMap, TheEmittedPhotonsCarryTheLightsPower) {
  const glm::vec3 i(0.5f, 0.3f, 0.2f);
  PhotonSettings settings;
  settings.globalPhotons = 5000;
  settings.causticPhotons = 0;
  settings.gatherRays = 0;
  auto check = [&](const Scene& s, const glm::dvec3& expected, const char* what) {
    SCOPED_TRACE(what);
    const PhotonMapper mapper(s, settings, 2);
    const glm::dvec3 p = mapper.emittedPower();
    for (int c = 0; c < 3; ++c) EXPECT_LT(relative(p[c], expected[c]), 1e-6) << c;
    EXPECT_EQ(mapper.stats().emittedGlobal, 5000u);
    // The stored photons, as the studio shows them: one per stored photon, each with power.
    const std::vector<PhotonMapper::StoredPhoton> stored = mapper.photons(PhotonMapKind::Global);
    EXPECT_EQ(stored.size(), mapper.stats().storedGlobal);
    EXPECT_GT(stored.size(), 0u);
    for (const PhotonMapper::StoredPhoton& ph : stored) {
      ASSERT_GT(ph.power.r + ph.power.g + ph.power.b, 0.0f);
    }
    EXPECT_TRUE(mapper.photons(PhotonMapKind::Caustic).empty());
  };
  {  // a point light: 4π·I
    Scene s = darkScene();
    s.objects.push_back(floorQuad(1.0f, 0.5f));
    firstLight(s, {0, 1, 0, 1}, i);
    check(s, glm::dvec3(i) * (4.0 * kPi), "point");
  }
  {  // a spot light, exponent 2, cutoff 45°: 2π·I·(1 − cos³ 45°)/3
    Scene s = darkScene();
    s.objects.push_back(floorQuad(1.0f, 0.5f));
    Light& l = firstLight(s, {0, 1, 0, 1}, i);
    l.setSpotDirection({0, -1, 0});
    l.setSpotExponent(2.0f);
    l.setSpotCutoff(45.0f);
    const double c = std::cos(kPi / 4.0);
    check(s, glm::dvec3(i) * (2.0 * kPi * (1.0 - c * c * c) / 3.0), "spot");
  }
  {  // a directional light: I over the disc of the scene's bounding sphere, radius √2
    Scene s = darkScene();
    s.objects.push_back(floorQuad(1.0f, 0.5f));
    firstLight(s, {0.3f, 1, 0, 0}, i);
    check(s, glm::dvec3(i) * (kPi * 2.0), "directional");
  }
  {  // an emissive quad of area 0.5 × 0.5: E·A
    Scene s = darkScene();
    s.objects.push_back(floorQuad(1.0f, 0.5f));
    Object light = floorQuad(0.25f, 0.0f);
    light.worldFromObject = glm::rotate(glm::translate(glm::mat4(1.0f), {0, 1, 0}), float(kPi),
                                        glm::vec3(1, 0, 0));  // facing down
    light.front.setEmission(glm::vec4(2.0f, 1.0f, 0.5f, 1.0f));
    s.objects.push_back(light);
    check(s, glm::dvec3(2.0, 1.0, 0.5) * 0.25, "area");
  }
}

// A point light over a plane that reflects into nowhere: the global map's cone-filtered estimate
// against OpenGL's I·att·cos θ at points from under the light to 60° off.
TEST(PhotonMap, APlaneUnderAPointLightHasOpenGLsIrradiance) {
  Scene s = darkScene();
  s.objects.push_back(floorQuad(6.0f, 0.5f));
  Light& l = firstLight(s, {0, 1, 0, 1}, {1.0f, 1.0f, 1.0f});
  l.setConstantAttenuation(0.5f);
  l.setQuadraticAttenuation(0.5f);
  PhotonSettings settings;
  settings.globalPhotons = 2000000;
  settings.causticPhotons = 0;
  settings.gatherRays = 0;
  settings.nearest = 4000;
  const PhotonMapper mapper(s, settings, 2);
  double worst = 0.0, sumSq = 0.0;
  int count = 0;
  for (const float x : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f, 1.25f, 1.5f, 1.75f}) {
    for (const float z : {0.0f, 0.3f}) {
      const glm::vec3 p(x, 0.0f, z);
      const double d2 = double(glm::dot(p - glm::vec3(0, 1, 0), p - glm::vec3(0, 1, 0)));
      const double exact = (1.0 / std::sqrt(d2)) / (0.5 + 0.5 * d2);  // cos θ · att
      const double e = mapper.irradiance(PhotonMapKind::Global, p, {0, 1, 0}).x;
      const double err = relative(e, exact);
      worst = std::max(worst, err);
      sumSq += err * err;
      ++count;
    }
  }
  const double rms = std::sqrt(sumSq / count);
  std::printf("point light over a plane: estimate vs exact, RMS %.2f %%, worst %.2f %%\n",
              100.0 * rms, 100.0 * worst);
  EXPECT_LT(rms, 0.03);
  EXPECT_LT(worst, 0.06);
}

// The inside of the unit cube [0, 1]³, every face facing in.
std::shared_ptr<Mesh> insideOfCube() {
  auto m = std::make_shared<Mesh>();
  const glm::vec3 o(0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  addQuad(*m, o, z, x + z, x);              // floor y = 0, facing +y
  addQuad(*m, y, y + x, y + x + z, y + z);  // ceiling, facing −y
  addQuad(*m, o, y, z + y, z);              // x = 0, facing +x
  addQuad(*m, x, x + z, x + y + z, x + y);  // x = 1, facing −x
  addQuad(*m, o, x, y + x, y);              // z = 0, facing +z
  addQuad(*m, z, z + y, z + x + y, z + x);  // z = 1, facing −z
  return m;
}

// A camera at the cube's centre looking at a wall sees B = E / (1 − ρ) everywhere: with final
// gathering (E direct from the emitting walls, ρ·B from the global map at the gather hits) and
// from the global map alone.
TEST(PhotonMap, TheFurnaceConvergesTowardEmissionOverOneMinusReflectance) {
  Scene s = darkScene();
  Object box;
  box.mesh = insideOfCube();
  box.front.setDiffuse(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  box.front.setEmission(glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
  box.back = box.front;
  s.objects.push_back(box);
  s.width = s.height = 24;
  s.camera.viewFromWorld = glm::translate(glm::mat4(1.0f), glm::vec3(-0.5f));
  s.camera.fovyDegrees = 80.0f;
  s.camera.nearPlane = 0.01f;
  s.camera.farPlane = 10.0f;
  const double expected = 0.2 / (1.0 - 0.5);
  for (const int gather : {64, 0}) {
    SCOPED_TRACE(gather);
    PhotonSettings settings;
    settings.globalPhotons = 100000;
    settings.causticPhotons = 0;
    settings.gatherRays = gather;
    settings.directSamples = 128;
    settings.nearest = 256;
    PhotonMapper mapper(s, settings, 2);
    const HdrImage image = mapper.render();
    double mean = 0.0;
    std::vector<double> errors;
    for (const glm::vec3& v : image.pixels()) {
      mean += double(v.x);
      errors.push_back(relative(v.x, expected));
    }
    mean /= double(image.pixels().size());
    std::sort(errors.begin(), errors.end());
    const double p90 = errors[errors.size() * 9 / 10];
    std::printf(
        "furnace, %d gather rays: mean %.4f (expected %.4f); 90 %% of the pixels within "
        "%.2f %%, the worst %.2f %% off (at the box's edges)\n",
        gather, mean, expected, 100.0 * p90, 100.0 * errors.back());
    EXPECT_LT(relative(mean, expected), 0.02);
    EXPECT_LT(p90, 0.08);
  }
}

// A glass ball (ior 1.5, radius 0.5) over the floor, a point light far above: a ball lens
// focuses near f = n·R / (2(n − 1)) = 0.75 from its centre, so with the centre 0.75 above the
// floor the caustic map's irradiance under the ball is many times the light's own (which the
// ball shadows), and there is next to none far from it.
TEST(PhotonMap, AGlassSphereFocusesACausticOnTheFloor) {
  Scene s = darkScene();
  s.objects.push_back(floorQuad(3.0f, 0.8f));
  Object ball;
  ball.mesh = std::make_shared<Mesh>(uvSphere(0.5f, 96, 48));
  ball.worldFromObject = glm::translate(glm::mat4(1.0f), {0.0f, 0.75f, 0.0f});
  ball.front.setDiffuse(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  ball.back = ball.front;
  ball.optics.reflectance = glm::vec3(1.0f);
  ball.optics.transmittance = glm::vec3(1.0f);
  ball.optics.ior = 1.5f;
  ball.optics.fresnel = true;
  s.objects.push_back(ball);
  firstLight(s, {0, 30, 0, 1}, {1.0f, 1.0f, 1.0f});  // att 1: the direct irradiance I·cos θ = 1
  PhotonSettings settings;
  settings.globalPhotons = 1000;
  settings.causticPhotons = 200000;
  settings.nearest = 64;
  settings.causticRadius = 0.1f;
  const PhotonMapper mapper(s, settings, 2);
  EXPECT_GT(mapper.stats().storedCaustic, 150000u);  // nearly every photon aimed at the ball
  // The mean over the disc of radius 0.1 under the ball, and the power the caustic brings to
  // the square of side 0.6 around it: at most what the ball intercepts, π R²·I (less what the
  // two surfaces reflect).
  double disc = 0.0, power = 0.0;
  int inDisc = 0;
  constexpr int kGrid = 60;
  constexpr double kCell = 0.6 / kGrid;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const glm::vec3 p(float(-0.3 + (i + 0.5) * kCell), 0.0f, float(-0.3 + (j + 0.5) * kCell));
      const double e = mapper.irradiance(PhotonMapKind::Caustic, p, {0, 1, 0}).x;
      power += e * kCell * kCell;
      if (glm::length(p) < 0.1f) disc += e, ++inDisc;
    }
  }
  disc /= inDisc;
  const double far = mapper.irradiance(PhotonMapKind::Caustic, {2.0f, 0, 1.0f}, {0, 1, 0}).x;
  std::printf(
      "caustic under the glass ball: %.2f × the direct light within 0.1 of the axis; "
      "power %.3f of the %.3f the ball intercepts; 2.2 away %.4f\n",
      disc, power, kPi * 0.25, far);
  EXPECT_GT(disc, 5.0);
  EXPECT_LT(power, kPi * 0.25);
  EXPECT_GT(power, 0.5 * kPi * 0.25);
  EXPECT_LT(far, 0.05);
}

// The mean of each block × block pixels: the picture with the Monte Carlo noise of both sides
// averaged down, so that what is compared is mostly each method's bias.
HdrImage blockMeans(const HdrImage& image, int block) {
  HdrImage out(image.width() / block, image.height() / block);
  for (int y = 0; y < out.height(); ++y) {
    for (int x = 0; x < out.width(); ++x) {
      glm::dvec3 sum(0.0);
      for (int j = 0; j < block; ++j) {
        for (int i = 0; i < block; ++i) sum += glm::dvec3(image.at(x * block + i, y * block + j));
      }
      out.at(x, y) = glm::vec3(sum / double(block * block));
    }
  }
  return out;
}

// The Cornell box (its light quad the area light), 48 × 48: progressive photon mapping against
// the path tracer (1024 paths a pixel), both clamped as the 8-bit picture clamps (the light quad)
// and averaged over 4 × 4 blocks, which leaves mostly each method's bias. The error falls as the
// passes grow (the radii shrink, the photons add up), and after 512 passes of 20,000 photons it
// is below what the final-gather method has at its defaults: the blur of its precomputed
// irradiance and of the global map's radius, which more gather rays barely reduce.
TEST(PhotonMap, ProgressiveConvergesToThePathTracerPastTheFinalGathersBias) {
  const Scene s = loadSceneFile(LIGHTLAB_EXAMPLES_DIR "/scenes/cornell_box.json",
                                {"lights[0].enabled=false", "width=48", "height=48"});
  auto clamped = [](HdrImage image) {
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x)
        image.at(x, y) = glm::min(image.at(x, y), glm::vec3(1));
    }
    return blockMeans(image, 4);
  };
  PathTraceSettings reference;
  reference.samples = 1024;
  const HdrImage truth = clamped(pathTrace(s, reference, {.threads = 2}));
  const HdrDifference bias = compareHdr(clamped(PhotonMapper(s, s.photon, 2).render()), truth, 1);
  std::printf(
      "final gather (defaults): RMSE %.4f (%.2f %% of the mean %.4f), the largest block "
      "error %.4f\n",
      bias.rmse, 100.0 * bias.relativeRmse(), bias.referenceMean, bias.largestBlockError);
  PhotonSettings settings = s.photon;
  settings.method = PhotonMethod::Progressive;
  settings.photonsPerPass = 20000;
  settings.passes = 512;
  std::vector<double> errors;
  PhotonMapper(s, settings, 2).render([&](int passes, const HdrImage& picture) {
    if (passes != 8 && passes != 32 && passes != 128 && passes != 512) return;
    const HdrDifference d = compareHdr(clamped(picture), truth, 1);
    std::printf(
        "progressive, %3d passes: RMSE %.4f (%.2f %% of the mean), the largest block "
        "error %.4f\n",
        passes, d.rmse, 100.0 * d.relativeRmse(), d.largestBlockError);
    errors.push_back(d.rmse);
  });
  ASSERT_EQ(errors.size(), 4u);
  for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]) << i;
  EXPECT_LT(errors.back(), bias.rmse);
}

// The Cornell box with the glass sphere: the floor at the sphere's foot, inside its shadow, is
// lit only through the glass. Progressive photon mapping shows the caustic there, many times
// the directly lit floor in front, close to what the final gather's caustic map shows.
TEST(PhotonMap, ProgressiveShowsTheGlassSpheresCaustic) {
  const Scene s = loadSceneFile(LIGHTLAB_EXAMPLES_DIR "/scenes/cornell_box_glass.json",
                                {"lights[0].enabled=false", "width=64", "height=64"});
  PhotonSettings settings = s.photon;
  settings.method = PhotonMethod::Progressive;
  settings.photonsPerPass = 50000;
  settings.passes = 32;
  const HdrImage progressive = PhotonMapper(s, settings, 2).render();
  const HdrImage gathered = PhotonMapper(s, s.photon, 2).render();
  // The red channel's mean over w × h pixels from (x0, y0).
  auto mean = [](const HdrImage& image, int x0, int y0, int w, int h) {
    double sum = 0.0;
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) sum += double(image.at(x, y).x);
    }
    return sum / double(w * h);
  };
  // At 64 × 64 the caustic at the sphere's foot is a streak of pixels (22..24, 53); the floor in
  // front of the sphere, lit directly, is at (14..16, 56..58) (both read from the pictures).
  const double caustic = mean(progressive, 22, 53, 3, 1);
  const double floor = mean(progressive, 14, 56, 3, 3);
  const double reference = mean(gathered, 22, 53, 3, 1);
  std::printf(
      "glass sphere's caustic: progressive %.3f, final gather's caustic map %.3f; the "
      "lit floor in front %.3f\n",
      caustic, reference, floor);
  EXPECT_GT(caustic, 3.0 * floor);
  EXPECT_LT(relative(caustic, reference), 0.3);
}

TEST(PhotonMap, OneSeedGivesOnePictureOnAnyNumberOfThreads) {
  Scene s = darkScene();
  s.objects.push_back(floorQuad(2.0f, 0.7f));
  Object wall = floorQuad(2.0f, 0.6f);
  wall.worldFromObject =
      glm::rotate(glm::translate(glm::mat4(1.0f), {0, 0, -1}), float(kPi / 2), glm::vec3(1, 0, 0));
  s.objects.push_back(wall);
  firstLight(s, {0.5f, 1.5f, 0, 1}, {1.0f, 0.9f, 0.8f});
  s.width = 40;
  s.height = 30;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 1, 3), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  PhotonSettings settings;
  settings.globalPhotons = 20000;
  settings.gatherRays = 8;
  const HdrImage one = PhotonMapper(s, settings, 1).render();
  const HdrImage two = PhotonMapper(s, settings, 2).render();
  EXPECT_TRUE(one == two);
  settings.seed = 2;
  const HdrImage other = PhotonMapper(s, settings, 2).render();
  EXPECT_FALSE(one == other);
  // Progressive photon mapping: the hit points' updates are per hit point, in pass order.
  settings.method = PhotonMethod::Progressive;
  settings.passes = 4;
  settings.photonsPerPass = 5000;
  const HdrImage progressiveOne = PhotonMapper(s, settings, 1).render();
  EXPECT_TRUE(progressiveOne == PhotonMapper(s, settings, 2).render());
  settings.seed = 3;
  EXPECT_FALSE(progressiveOne == PhotonMapper(s, settings, 2).render());
}

TEST(PhotonMap, SettingsOutOfRangeAreRefusedByName) {
  Scene s = darkScene();
  s.objects.push_back(floorQuad(1.0f, 0.5f));
  PhotonSettings settings;
  settings.nearest = 0;
  try {
    PhotonMapper mapper(s, settings);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "photon: nearest = 0 is invalid: expected [1, 4096]");
  }
  settings.nearest = 64;
  settings.alpha = 1.0f;
  try {
    PhotonMapper mapper(s, settings);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "photon: alpha = 1.000000 is invalid: expected (0, 1)");
  }
  settings.alpha = 0.5f;
  settings.passes = 0;
  try {
    PhotonMapper mapper(s, settings);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "photon: passes = 0 is invalid: expected [1, 1000000]");
  }
}

}  // namespace
}  // namespace lightlab::global
