// The path tracer against closed forms: the furnace (a closed box of reflectance ρ emitting E
// everywhere shows E / (1 − ρ)), the direct light of an OpenGL point light equal to the lighting
// core's diffuse term, an area light's irradiance by light sampling, BSDF sampling and MIS each
// equal to Howell's form factor; its determinism (threads, progressive batches); and the Cornell
// box: radiosity's linear view against it at increasing paths per pixel.
#include "lightlab/global/pathtrace.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/global/radiosity_view.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::global {
namespace {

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

Scene emptyScene(int size) {
  Scene s;
  s.width = s.height = size;
  s.lighting = LightingState(8);
  for (Light& l : s.lighting.lights) l.setEnabled(false);
  return s;
}

// The inside of the unit cube, every face facing in, seen from its centre.
Scene furnace(float rho, float emission) {
  Scene s = emptyScene(24);
  auto m = std::make_shared<Mesh>();
  const glm::vec3 o(0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  addQuad(*m, o, z, x + z, x);
  addQuad(*m, y, y + x, y + x + z, y + z);
  addQuad(*m, o, y, z + y, z);
  addQuad(*m, x, x + z, x + y + z, x + y);
  addQuad(*m, o, x, y + x, y);
  addQuad(*m, z, z + y, z + x + y, z + x);
  Object obj;
  obj.mesh = m;
  obj.front.setDiffuse(glm::vec4(rho, rho, rho, 1.0f));
  obj.front.setSpecular(glm::vec4(0, 0, 0, 1));
  obj.front.setEmission(glm::vec4(emission, emission, emission, 1.0f));
  s.objects.push_back(obj);
  s.camera.viewFromWorld =
      glm::lookAt(glm::vec3(0.5f, 0.5f, 0.5f), glm::vec3(0.3f, 0.4f, 0.0f), glm::vec3(0, 1, 0));
  s.camera.fovyDegrees = 100.0f;
  s.camera.nearPlane = 0.01f;
  s.camera.farPlane = 10.0f;
  return s;
}

// Every pixel is a mean of 256 paths with the same expected value E / (1 − ρ): the image's mean
// (576 pixels) within 0.5 %, the pixels' spread σ under 6 %, no pixel beyond 6 σ.
TEST(PathTrace, TheFurnaceShowsEmissionOverOneMinusReflectance) {
  for (const float rho : {0.3f, 0.5f, 0.8f}) {
    SCOPED_TRACE(rho);
    const Scene s = furnace(rho, 0.2f);
    PathTraceSettings settings;
    settings.samples = 256;
    settings.maxDepth = 64;
    settings.rouletteDepth = 3;
    PathTraceStats stats;
    const HdrImage image = pathTrace(s, settings, {}, &stats);
    const double expected = 0.2 / (1.0 - double(rho));
    double sum = 0.0, worst = 0.0, squares = 0.0;
    for (const glm::vec3& p : image.pixels()) {
      sum += double(p.x);
      squares += (double(p.x) - expected) * (double(p.x) - expected);
      worst = std::max(worst, std::abs(double(p.x) - expected) / expected);
    }
    const double mean = sum / double(image.pixels().size());
    // sigma: the pixels' spread about the expected value, relative (measured 1.0 %, 2.1 % and
    // 5.0 % at ρ = 0.3, 0.5, 0.8; Russian roulette and the longer paths add the variance).
    const double sigma = std::sqrt(squares / double(image.pixels().size())) / expected;
    EXPECT_NEAR(mean, expected, 5e-3 * expected);  // 576 pixels: σ/24, at most 0.2 %
    EXPECT_LT(sigma, 0.06);
    EXPECT_LT(worst, 6.0 * sigma);  // a single pixel off by 6 σ is a bias, not noise
    std::printf(
        "furnace rho %.1f: mean %.5f (expected %.5f), sigma %.2f %%, worst pixel %.2f %% "
        "off, %.1f M rays/s\n",
        double(rho), mean, expected, 100.0 * sigma, 100.0 * worst, stats.raysPerSecond() * 1e-6);
  }
}

// A floor plane seen straight down by an orthographic camera, so that pixel (x, y)'s centre is
// the floor point ((2(x + ½)/W − 1)·h, 0, (2(y + ½)/H − 1)·h) (up in the picture is −z), without
// the tracer's camera.
Scene floorScene(int size, float half) {
  Scene s = emptyScene(size);
  auto m = std::make_shared<Mesh>();
  const float r = 4.0f;
  addQuad(*m, glm::vec3(-r, 0, -r), glm::vec3(-r, 0, r), glm::vec3(r, 0, r), glm::vec3(r, 0, -r));
  Object obj;
  obj.mesh = m;
  obj.front.setDiffuse(glm::vec4(0.6f, 0.4f, 0.9f, 1.0f));
  obj.front.setSpecular(glm::vec4(0, 0, 0, 1));
  s.objects.push_back(obj);
  s.camera.projection = Projection::Orthographic;
  s.camera.orthoHalfHeight = half;
  s.camera.nearPlane = 0.1f;
  s.camera.farPlane = 20.0f;
  s.camera.viewFromWorld =
      glm::lookAt(glm::vec3(0.0f, 10.0f, 0.0f), glm::vec3(0.0f), glm::vec3(0, 0, -1));
  return s;
}
glm::vec3 floorPoint(const Scene& s, int x, int y) {
  const float h = s.camera.orthoHalfHeight;
  return {(2.0f * (float(x) + 0.5f) / float(s.width) - 1.0f) * h, 0.0f,
          (2.0f * (float(y) + 0.5f) / float(s.height) - 1.0f) * h};
}

// Direct light alone (max_depth 1) under an attenuated spot light is OpenGL's diffuse term:
// no randomness is left (one shadow ray to a delta light), so within float rounding.
TEST(PathTrace, DirectLightOfAPointLightIsOpenGlsDiffuseTerm) {
  Scene s = floorScene(32, 3.0f);
  Light& l = s.lighting.lights[0];
  l.setEnabled(true);
  l.setPosition(glm::vec4(0.5f, 2.0f, 0.3f, 1.0f), s.camera.viewFromWorld);
  l.setSpotDirection(glm::vec3(-0.2f, -1.0f, 0.1f), s.camera.viewFromWorld);
  l.setSpotCutoff(60.0f);
  l.setSpotExponent(2.0f);
  l.setDiffuse(glm::vec4(0.9f, 0.8f, 0.5f, 1.0f));
  l.setConstantAttenuation(0.3f);
  l.setLinearAttenuation(0.2f);
  l.setQuadraticAttenuation(0.1f);
  PathTraceSettings settings;
  settings.samples = 2;
  settings.maxDepth = 1;
  const HdrImage image = pathTrace(s, settings);
  LightingState state = eyeLighting(s);
  state.front = s.objects[0].front;
  state.model.setAmbient(glm::vec4(0, 0, 0, 1));
  state.lights[0].setAmbient(glm::vec4(0, 0, 0, 1));
  state.lights[0].setSpecular(glm::vec4(0, 0, 0, 1));
  int lit = 0;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const glm::vec3 pEye = glm::vec3(s.camera.viewFromWorld * glm::vec4(floorPoint(s, x, y), 1));
      const glm::vec3 nEye = glm::mat3(s.camera.viewFromWorld) * glm::vec3(0, 1, 0);
      const glm::vec3 expected = glm::vec3(shade(state, pEye, nEye).front.primary);
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(image.at(x, y)[c], expected[c], 1e-4f + 1e-4f * expected[c]) << x << " " << y;
      }
      lit += expected.r > 0.0f ? 1 : 0;
    }
  }
  EXPECT_GT(lit, 100);
  EXPECT_LT(lit, s.width * s.height);  // the cone's edge is in the picture
}

// Howell's point-to-parallel-rectangle form factor for a rectangle a × b at height c with a corner
// above the point, and by superposition for any rectangle [x0, x1] × [z0, z1] above (px, pz).
double cornerFormFactor(double a, double b, double c) {
  const double X = a / c, Y = b / c;
  return (X / std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) +
          Y / std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y))) /
         (2.0 * M_PI);
}
double rectangleFormFactor(double x0, double x1, double z0, double z1, double c, double px,
                           double pz) {
  auto g = [&](double a, double b) {
    const double s = (a < 0 ? -1.0 : 1.0) * (b < 0 ? -1.0 : 1.0);
    return s * cornerFormFactor(std::abs(a), std::abs(b), c);
  };
  return g(x1 - px, z1 - pz) - g(x0 - px, z1 - pz) - g(x1 - px, z0 - pz) + g(x0 - px, z0 - pz);
}

// A square area light above the floor, direct light only: light sampling, BSDF sampling and
// their MIS each estimate ρ·E·F (F Howell's form factor) — all unbiased — and MIS has the least
// error of the three here.
TEST(PathTrace, LightSamplingBsdfSamplingAndMisAgreeForAnAreaLight) {
  Scene s = floorScene(32, 2.0f);
  auto light = std::make_shared<Mesh>();
  const float c = 1.0f;
  // [−0.5, 0.5] × [−0.5, 0.5] at height c, facing down.
  addQuad(*light, glm::vec3(-0.5f, c, -0.5f), glm::vec3(0.5f, c, -0.5f), glm::vec3(0.5f, c, 0.5f),
          glm::vec3(-0.5f, c, 0.5f));
  Object lamp;
  lamp.mesh = light;
  lamp.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  lamp.front.setEmission(glm::vec4(3.0f, 3.0f, 3.0f, 1.0f));
  lamp.worldFromObject = glm::mat4(1.0f);
  s.objects.push_back(lamp);
  // Seen from above the lamp hides the floor below it: look from below the lamp's plane with a
  // near plane past it instead (the camera at y = 10 looking down, near 9.5 from it).
  s.camera.nearPlane = 9.5f;
  PathTraceSettings settings;
  settings.samples = 256;
  settings.maxDepth = 2;  // (depth 1 is light sampling under MIS too: nothing follows it)
  const glm::vec3 rho(0.6f, 0.4f, 0.9f);
  HdrImage expected(s.width, s.height);
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const glm::vec3 p = floorPoint(s, x, y);
      const double f = rectangleFormFactor(-0.5, 0.5, -0.5, 0.5, c, p.x, p.z);
      expected.at(x, y) = rho * float(3.0 * f);
    }
  }
  double rmse[3];
  int i = 0;
  for (const LightStrategy strategy :
       {LightStrategy::LightOnly, LightStrategy::BsdfOnly, LightStrategy::Mis}) {
    const HdrImage image = pathTrace(s, settings, {.threads = 0, .strategy = strategy});
    const HdrDifference d = compareHdr(image, expected, 8);
    rmse[i++] = d.relativeRmse();
    std::printf("strategy %d: relative RMSE %.4f, largest 8x8 block error %.5f (RMSE %.5f)\n",
                int(strategy), d.relativeRmse(), d.largestBlockError, d.rmse);
    // An 8×8 block's mean has a standard error of about RMSE / 8 (64 pixels of independent
    // noise): a block off by the RMSE, 8 standard errors, is a bias. (A double-counting MIS
    // weight, or a missing cosine, is off by far more: 20 % to 100 % of the value.)
    EXPECT_LT(d.largestBlockError, d.rmse);
  }
  EXPECT_LT(rmse[2], rmse[1]);  // MIS beats BSDF sampling alone
  EXPECT_LT(rmse[2], 1.05 * rmse[0]);
}

// A quad of emission E facing +z (or −z) at depth z, large enough to fill the view.
Object emitterQuad(float z, bool facingPlusZ, float e) {
  auto m = std::make_shared<Mesh>();
  const float r = 50.0f;
  if (facingPlusZ) {
    addQuad(*m, glm::vec3(-r, -r, z), glm::vec3(r, -r, z), glm::vec3(r, r, z), glm::vec3(-r, r, z));
  } else {
    addQuad(*m, glm::vec3(-r, -r, z), glm::vec3(-r, r, z), glm::vec3(r, r, z), glm::vec3(r, -r, z));
  }
  Object o;
  o.mesh = m;
  o.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  o.front.setSpecular(glm::vec4(0, 0, 0, 1));
  o.front.setEmission(glm::vec4(e, e, e, 1));
  return o;
}

// The camera at the origin looking down −z with a narrow view (every ray within 1° of the axis).
Scene axisScene() {
  Scene s = emptyScene(8);
  s.camera.fovyDegrees = 2.0f;
  s.camera.nearPlane = 0.1f;
  s.camera.farPlane = 100.0f;
  return s;
}

// The ray tracer's optics: a mirror of reflectance 0.7 shows 0.7 × the emitter behind the camera;
// a glass slab (ior 1.5, Fresnel on, transmittance 1) in front of an emitter passes
// (1 − F)², F = ((1.5 − 1)/(1.5 + 1))² = 0.04 at normal incidence, on the way in and out.
// Both paths are deterministic (one lobe each), so within float rounding.
TEST(PathTrace, MirrorAndGlassAreTheRayTracersOptics) {
  {
    Scene s = axisScene();
    auto m = std::make_shared<Mesh>();
    addQuad(*m, glm::vec3(-5, -5, -2), glm::vec3(5, -5, -2), glm::vec3(5, 5, -2),
            glm::vec3(-5, 5, -2));
    Object mirror;
    mirror.mesh = m;
    mirror.front.setDiffuse(glm::vec4(0, 0, 0, 1));
    mirror.front.setSpecular(glm::vec4(0, 0, 0, 1));
    mirror.optics.reflectance = glm::vec3(0.7f, 0.5f, 0.3f);
    s.objects.push_back(mirror);
    s.objects.push_back(emitterQuad(5.0f, false, 2.0f));  // behind the camera, facing it
    PathTraceSettings settings;
    settings.samples = 2;
    settings.rouletteDepth = 64;
    const HdrImage image = pathTrace(s, settings);
    for (const glm::vec3& p : image.pixels()) {
      EXPECT_NEAR(p.r, 1.4f, 1e-5f);
      EXPECT_NEAR(p.g, 1.0f, 1e-5f);
      EXPECT_NEAR(p.b, 0.6f, 1e-5f);
    }
  }
  {
    Scene s = axisScene();
    auto m = std::make_shared<Mesh>();
    const float r = 10.0f;
    // The slab's two faces, counter-clockwise seen from outside: z = −2 facing +z, z = −3 facing
    // −z.
    addQuad(*m, glm::vec3(-r, -r, -2), glm::vec3(r, -r, -2), glm::vec3(r, r, -2),
            glm::vec3(-r, r, -2));
    addQuad(*m, glm::vec3(-r, -r, -3), glm::vec3(-r, r, -3), glm::vec3(r, r, -3),
            glm::vec3(r, -r, -3));
    Object glass;
    glass.mesh = m;
    glass.front.setDiffuse(glm::vec4(0, 0, 0, 1));
    glass.front.setSpecular(glm::vec4(0, 0, 0, 1));
    glass.optics.transmittance = glm::vec3(1.0f);
    glass.optics.ior = 1.5f;
    glass.optics.fresnel = true;
    s.objects.push_back(glass);
    s.objects.push_back(emitterQuad(-5.0f, true, 2.0f));
    PathTraceSettings settings;
    settings.samples = 2;
    settings.rouletteDepth = 64;
    const HdrImage image = pathTrace(s, settings);
    const float expected = 2.0f * 0.96f * 0.96f;
    for (const glm::vec3& p : image.pixels()) EXPECT_NEAR(p.g, expected, 2e-4f);
    // Without Fresnel the slab passes all of it.
    s.objects[0].optics.fresnel = false;
    const HdrImage clear = pathTrace(s, settings);
    for (const glm::vec3& p : clear.pixels()) EXPECT_NEAR(p.g, 2.0f, 1e-5f);
  }
}

TEST(PathTrace, IsTheSameForAnyThreadCountAndAnyBatches) {
  const Scene s = furnace(0.5f, 0.2f);
  PathTraceSettings settings;
  settings.samples = 6;
  settings.seed = 11;
  const HdrImage one = pathTrace(s, settings, {.threads = 1});
  const HdrImage two = pathTrace(s, settings, {.threads = 2});
  EXPECT_TRUE(one == two);
  PathTracer progressive(s, settings, {.threads = 2});
  progressive.addSamples(2);
  EXPECT_EQ(progressive.samples(), 2);
  progressive.addSamples(4);
  EXPECT_EQ(progressive.samples(), 6);
  EXPECT_TRUE(progressive.image() == one);
  settings.seed = 12;
  EXPECT_FALSE(pathTrace(s, settings, {.threads = 1}) == one);
}

TEST(PathTrace, RejectsSettingsOutOfRange) {
  const Scene s = furnace(0.5f, 0.2f);
  PathTraceSettings settings;
  settings.maxDepth = 0;
  try {
    PathTracer t(s, settings);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "pathtrace: max_depth = 0 is invalid: expected [1, 64]");
  }
}

// The Cornell box (examples/scenes/cornell_box.json, its spot light off: the light quad is the
// area light), 128 × 128: radiosity's linear view against the path tracer at 16, 64 and 256 paths
// per pixel (docs/pathtrace.md has the table, with 1024). The RMSE falls with the path tracer's
// noise toward what is left: radiosity's own error (its mesh, its interpolation, its 1 % unshot
// power), shown by the largest 8 × 8 block error.
TEST(PathTrace, CornellBoxRadiosityAgainstThePathTracer) {
  Scene s = loadSceneFile(LIGHTLAB_EXAMPLES_DIR "/scenes/cornell_box.json",
                          {"lights[0].enabled=false", "width=128", "height=128"});
  const RadiositySolution solution = solveRadiosity(s, s.radiosity);
  const HdrImage radiosity = radiosityImage(s, solution, s.width, s.height);
  PathTraceSettings settings;
  PathTracer tracer(s, settings, {.threads = 2});
  std::printf("| paths/pixel | RMSE | relative RMSE | largest 8x8 block error | at block |\n");
  double previous = 1e30;
  for (int spp = 16; spp <= 256; spp *= 4) {
    tracer.addSamples(spp - tracer.samples());
    const HdrDifference d = compareHdr(radiosity, tracer.image(), 8);
    std::printf("| %d | %.4f | %.4f | %.4f | (%d, %d) |\n", spp, d.rmse, d.relativeRmse(),
                d.largestBlockError, d.blockX, d.blockY);
    EXPECT_LT(d.rmse, previous);
    previous = d.rmse;
  }
  std::printf("path tracer: %.1f M rays/s on 2 threads (%llu rays)\n",
              tracer.stats().raysPerSecond() * 1e-6,
              static_cast<unsigned long long>(tracer.stats().rays()));
  // At 256 paths the two are within 5 % RMSE of each other (measured 4.8 %).
  EXPECT_LT(previous, 0.055 * compareHdr(radiosity, tracer.image(), 8).referenceMean);
}

}  // namespace
}  // namespace lightlab::global
