// Progressive radiosity: the furnace (a closed box of one reflectance emitting everywhere
// converges to B = E / (1 − ρ)), energy conservation, the first shot of an OpenGL light equal to
// the lighting core's diffuse term with its shadow, one bounce against the form factor's closed
// form, and the display scene drawn by the CPU rasterizer.
#include "lightlab/global/radiosity.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/global/form_factor.h"
#include "lightlab/global/hemicube.h"
#include "lightlab/global/radiosity_view.h"
#include "lightlab/image/hdr.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/render/render.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::global {
namespace {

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

// The inside of the unit cube [0, 1]³, every face facing in.
std::shared_ptr<Mesh> insideOfCube() {
  auto m = std::make_shared<Mesh>();
  const glm::vec3 o(0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  // Each listed counter-clockwise seen from inside the box.
  addQuad(*m, o, z, x + z, x);              // floor y = 0, facing +y
  addQuad(*m, y, y + x, y + x + z, y + z);  // ceiling, facing −y
  addQuad(*m, o, y, z + y, z);              // x = 0, facing +x
  addQuad(*m, x, x + z, x + y + z, x + y);  // x = 1, facing −x
  addQuad(*m, o, x, y + x, y);              // z = 0, facing +z
  addQuad(*m, z, z + y, z + x + y, z + x);  // z = 1, facing −z
  return m;
}

Scene furnace(float rho, float emission) {
  Scene s;
  s.lighting = LightingState(8);
  for (Light& l : s.lighting.lights) l.setEnabled(false);
  Object o;
  o.mesh = insideOfCube();
  o.front.setDiffuse(glm::vec4(rho, rho, rho, 1.0f));
  o.front.setEmission(glm::vec4(emission, emission, emission, 1.0f));
  o.back = o.front;
  s.objects.push_back(o);
  return s;
}

TEST(Radiosity, TheFurnaceConvergesToEmissionOverOneMinusReflectance) {
  for (const float rho : {0.3f, 0.8f}) {
    SCOPED_TRACE(rho);
    const Scene s = furnace(rho, 0.2f);
    RadiositySettings settings;
    settings.elementSize = 0.26f;
    settings.patchLevels = 1;
    settings.tolerance = 1e-6f;
    settings.ambient = false;
    const RadiositySolution r = solveRadiosity(s, settings);
    ASSERT_EQ(r.objects.size(), 1u);
    EXPECT_LT(r.stats.unshotFraction, 1e-6);
    EXPECT_GT(r.stats.patchShots, r.stats.patches);  // every patch shot, most more than once
    const double expected = 0.2 / (1.0 - double(rho));
    double worst = 0.0;
    for (const glm::vec3& b : r.objects[0].radiosity) {
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(b[c]) - expected));
    }
    EXPECT_LT(worst, 1e-3 * expected) << "expected " << expected;
    // Energy: at convergence what is emitted is absorbed, Σ A·E = Σ A·(1 − ρ)·B: with B uniform
    // that is B = E / (1 − ρ) again, which the worst vertex above bounds.
  }
}

// The furnace by hemicubes: right on average, and within the hemicube's error at every vertex
// (largest in the corners, where the shooters are as near as they are large: measured 6 % with
// four hemicubes per shot, 19 % with one).
TEST(Radiosity, TheFurnaceByHemicubes) {
  const Scene s = furnace(0.6f, 0.2f);
  RadiositySettings settings;
  settings.elementSize = 0.26f;
  settings.patchLevels = 1;
  settings.tolerance = 1e-4f;
  settings.ambient = false;
  settings.formFactors = FormFactorMethod::Hemicube;
  const RadiositySolution r = solveRadiosity(s, settings);
  double worst = 0.0, mean = 0.0;
  for (const glm::vec3& b : r.objects[0].radiosity) {
    worst = std::max(worst, std::abs(double(b.x) - 0.5));
    mean += double(b.x);
  }
  mean /= double(r.objects[0].radiosity.size());
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_LT(worst, 0.035);
  std::printf("furnace by hemicubes: mean %.5f, worst vertex off by %.5f (expected 0.5)\n", mean,
              worst);
}

// A closed room of reflectance 1 absorbs nothing: without max_shots the solver still stops, after
// 1000 shots a patch, with the power it has not shot.
TEST(Radiosity, ARoomThatAbsorbsNothingStillStops) {
  const Scene s = furnace(1.0f, 0.2f);
  RadiositySettings settings;
  settings.elementSize = 0.8f;
  settings.patchLevels = 0;
  const RadiositySolution r = solveRadiosity(s, settings);
  EXPECT_EQ(r.stats.shots, 1000 * r.stats.patches);
  EXPECT_GT(r.stats.unshotFraction, 0.5);
}

TEST(Radiosity, PartialSolutionsShowTheAmbientTerm) {
  const Scene s = furnace(0.5f, 0.2f);
  RadiositySettings settings;
  settings.elementSize = 0.5f;
  settings.patchLevels = 0;
  settings.maxShots = 3;
  const RadiositySolution partial = solveRadiosity(s, settings);
  EXPECT_EQ(partial.stats.shots, 3u);
  EXPECT_GT(partial.stats.unshotFraction, 0.5);
  // The ambient term stands in for what is unshot: B + ρ·ambient is near the converged 0.4.
  double mean = 0.0;
  for (const glm::vec3& b : partial.objects[0].radiosity)
    mean += double(b.x) + 0.5 * double(partial.ambient.x);
  mean /= double(partial.objects[0].radiosity.size());
  EXPECT_NEAR(mean, 0.4, 0.05);
  settings.ambient = false;
  EXPECT_EQ(solveRadiosity(s, settings).ambient, glm::vec3(0.0f));
}

// The studio's progressive display: stepping the solver shot by shot gives solveRadiosity's
// solution bit for bit (partial after 3 shots as max_shots = 3, and at the end), the unshot
// power falls with every shot of the furnace, and the last shooter is one of the box's patches.
TEST(Radiosity, SteppingTheSolverIsSolveRadiosityShotByShot) {
  const Scene s = furnace(0.5f, 0.2f);
  RadiositySettings settings;
  settings.elementSize = 0.5f;
  settings.patchLevels = 0;
  settings.tolerance = 1e-3f;
  RadiositySolver solver(s, settings);
  EXPECT_EQ(solver.shots(), 0u);
  EXPECT_FALSE(solver.lastShooter().has_value());
  EXPECT_DOUBLE_EQ(solver.unshotFraction(), 1.0);  // the furnace emits everywhere: none shot
  double before = solver.unshotFraction();
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(solver.step(1));
    EXPECT_LT(solver.unshotFraction(), before);
    before = solver.unshotFraction();
  }
  EXPECT_EQ(solver.shots(), 3u);
  const auto equal = [](const RadiositySolution& a, const RadiositySolution& b) {
    ASSERT_EQ(a.objects.size(), b.objects.size());
    EXPECT_EQ(a.ambient, b.ambient);
    EXPECT_EQ(a.stats.shots, b.stats.shots);
    EXPECT_EQ(a.stats.unshotFraction, b.stats.unshotFraction);
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      EXPECT_EQ(a.objects[i].radiosity, b.objects[i].radiosity);
      EXPECT_EQ(a.objects[i].mesh.positions, b.objects[i].mesh.positions);
      EXPECT_EQ(a.objects[i].mesh.indices, b.objects[i].mesh.indices);
    }
  };
  RadiositySettings three = settings;
  three.maxShots = 3;
  equal(solver.solution(), solveRadiosity(s, three));

  const std::optional<RadiosityShooter> shooter = solver.lastShooter();
  ASSERT_TRUE(shooter.has_value());
  EXPECT_EQ(shooter->object, 0u);
  // Its corners lie on one face of the unit cube (the scene's camera is the identity).
  int faces = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {0.0f, 1.0f}) {
      bool on = true;
      for (const glm::vec3& c : shooter->cornersWorld) on = on && std::abs(c[axis] - side) < 1e-6f;
      faces += on ? 1 : 0;
    }
  }
  EXPECT_EQ(faces, 1);
  EXPECT_EQ(shooter->cornersEye, shooter->cornersWorld);

  while (solver.step(7)) {
  }
  EXPECT_TRUE(solver.done());
  EXPECT_FALSE(solver.step(1));
  EXPECT_LT(solver.unshotFraction(), 1e-3);
  equal(solver.solution(), solveRadiosity(s, settings));
}

// A floor quad under a point light, and a small blocker between them: the first shot is the
// lighting core's diffuse term at each vertex, zero in the blocker's shadow.
TEST(Radiosity, TheFirstShotIsTheLightsDiffuseTermTimesItsVisibility) {
  Scene s;
  s.lighting = LightingState(8);
  Light& l = s.lighting.lights[0];
  l.setEnabled(true);
  l.setPosition(glm::vec4(0.0f, 2.0f, 0.0f, 1.0f));
  l.setQuadraticAttenuation(0.5f);
  l.setConstantAttenuation(0.0f);
  l.setDiffuse(glm::vec4(1.0f, 0.5f, 0.25f, 1.0f));
  s.lighting.model.setAmbient(glm::vec4(0.3f, 0.3f, 0.3f, 1.0f));  // not radiosity's: ignored
  Object floor;
  floor.mesh = std::make_shared<Mesh>();
  addQuad(const_cast<Mesh&>(*floor.mesh), {-2, 0, 2}, {2, 0, 2}, {2, 0, -2}, {-2, 0, -2});
  floor.front.setDiffuse(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  floor.front.setSpecular(glm::vec4(1.0f));  // specular is not diffuse interreflection
  floor.front.setShininess(10.0f);
  s.objects.push_back(floor);
  Object blocker;  // a small square at y = 1 above (0.5, 0, 0.5), facing down, black
  blocker.mesh = std::make_shared<Mesh>();
  addQuad(const_cast<Mesh&>(*blocker.mesh), {0.4f, 1, 0.4f}, {0.4f, 1, 0.6f}, {0.6f, 1, 0.6f},
          {0.6f, 1, 0.4f});
  blocker.front.setDiffuse(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  s.objects.push_back(blocker);

  RadiositySettings settings;
  settings.elementSize = 0.05f;
  settings.maxShots = 1;  // the floor's own shot cannot reach it again (it is flat)
  settings.ambient = false;
  const RadiositySolution r = solveRadiosity(s, settings);
  LightingState diffuseOnly = s.lighting;
  diffuseOnly.model.setAmbient(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  diffuseOnly.front = floor.front;
  diffuseOnly.front.setSpecular(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  diffuseOnly.front.setAmbient(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  int shadowed = 0, lit = 0;
  const Mesh& m = r.objects[0].mesh;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec3 p = m.positions[v];
    const glm::vec3 b = r.objects[0].radiosity[v];
    // The shadow of the blocker's square (light at height 2, blocker at 1): x, z in [0.8, 1.2].
    const bool inShadow = p.x > 0.81f && p.x < 1.19f && p.z > 0.81f && p.z < 1.19f;
    const bool nearEdge = p.x > 0.75f && p.x < 1.25f && p.z > 0.75f && p.z < 1.25f && !inShadow;
    if (nearEdge) continue;
    if (inShadow) {
      EXPECT_EQ(b, glm::vec3(0.0f)) << p.x << ", " << p.z;
      ++shadowed;
      continue;
    }
    const glm::vec3 expected =
        glm::vec3(shade(diffuseOnly, p, glm::vec3(0, 1, 0), glm::vec4(1.0f)).front.primary);
    EXPECT_NEAR(b.x, expected.x, 1e-5f);
    EXPECT_NEAR(b.y, expected.y, 1e-5f);
    EXPECT_NEAR(b.z, expected.z, 1e-5f);
    ++lit;
  }
  EXPECT_GT(shadowed, 20);
  EXPECT_GT(lit, 1000);
}

// Two parallel squares facing each other, one emitting: after one shot the other's centre has
// ρ·F·E with F the corner-rectangle closed form (four corners).
TEST(Radiosity, OneBounceIsReflectanceTimesFormFactorTimesEmission) {
  Scene s;
  s.lighting = LightingState(8);
  for (Light& l : s.lighting.lights) l.setEnabled(false);
  Object emitter, receiver;
  emitter.mesh = std::make_shared<Mesh>();
  addQuad(const_cast<Mesh&>(*emitter.mesh), {-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1});
  emitter.front.setDiffuse(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  emitter.front.setEmission(glm::vec4(2.0f, 2.0f, 2.0f, 1.0f));
  receiver.mesh = std::make_shared<Mesh>();
  addQuad(const_cast<Mesh&>(*receiver.mesh), {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1});
  receiver.front.setDiffuse(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  s.objects = {emitter, receiver};
  RadiositySettings settings;
  settings.elementSize = 2.0f;  // the emitter stays one patch per triangle
  settings.patchLevels = 2;
  settings.maxShots = 2;  // its two triangles
  settings.ambient = false;
  const RadiositySolution r = solveRadiosity(s, settings);
  EXPECT_EQ(r.stats.shots, 2u);
  const double x = 1.0;
  const double corner =
      (x / std::sqrt(1 + x * x) * std::atan(x / std::sqrt(1 + x * x))) * 2 / (2 * 3.14159265358979);
  const Mesh& m = r.objects[1].mesh;
  int checked = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    if (glm::length(m.positions[v]) > 1e-6f) continue;  // the centre
    EXPECT_NEAR(r.objects[1].radiosity[v].x, 0.5 * 4 * corner * 2.0, 2e-3);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(Radiosity, TheDisplaySceneDrawsTheSolution) {
  const Scene s = [] {
    Scene f = furnace(0.5f, 0.2f);
    f.width = 64;
    f.height = 64;
    f.camera.viewFromWorld = glm::lookAt(glm::vec3(0.5f, 0.5f, 0.9f), glm::vec3(0.5f, 0.5f, 0.0f),
                                         glm::vec3(0.0f, 1.0f, 0.0f));
    f.camera.fovyDegrees = 60.0f;
    return f;
  }();
  RadiositySettings settings;
  settings.elementSize = 0.26f;
  settings.tolerance = 1e-4f;
  const RadiositySolution r = solveRadiosity(s, settings);
  const Scene display = radiosityDisplayScene(s, r, settings);
  EXPECT_EQ(display.shading, Shading::Gouraud);
  const Image img = raster::render(display);
  // Every pixel is inside the box: B = 0.4 → 102.
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      ASSERT_NEAR(img.at(x, y).r, 102, 1) << x << ", " << y;
    }
  }
}

// The hemicube's delta form factors sum to the hemisphere's 1 (up to its discretization), and
// its form factor to a big parallel square agrees with the exact one.
TEST(Hemicube, DeltaFormFactorsSumToOneAndMatchTheExactFormFactor) {
  detail::Hemicube cube(128);
  EXPECT_NEAR(cube.totalDelta(), 1.0, 1e-3);
  // A ceiling square [−1, 1]² at height 1 over the centre, as one element of 2 triangles, facing
  // down; plus a far wall behind it that it hides in part.
  const std::vector<glm::vec3> corners{{-1, 1, -1}, {1, 1, -1}, {1, 1, 1},
                                       {-1, 1, -1}, {1, 1, 1},  {-1, 1, 1}};
  cube.setElements(corners);
  std::vector<double> F;
  cube.formFactors(glm::dvec3(0.0), glm::dvec3(0, 1, 0), 1e-3, 10.0, F);
  ASSERT_EQ(F.size(), 2u);
  const std::array<glm::dvec3, 4> square{glm::dvec3(-1, 1, -1), glm::dvec3(1, 1, -1),
                                         glm::dvec3(1, 1, 1), glm::dvec3(-1, 1, 1)};
  const double exact = pointToPolygonFormFactor(glm::dvec3(0.0), glm::dvec3(0, 1, 0), square);
  EXPECT_NEAR(F[0] + F[1], exact, 2e-3 * exact);
  // Seen from above, the same square is seen from behind: it receives nothing.
  cube.formFactors(glm::dvec3(0, 2, 0), glm::dvec3(0, -1, 0), 1e-3, 10.0, F);
  EXPECT_EQ(F[0] + F[1], 0.0);
}

// The two ways to the form factors solve the same scene alike: the Cornell-box-like room of the
// furnace with a blocker inside and one emitting wall (the hemicube's error is its aliasing).
TEST(Radiosity, HemicubeAndRayCastingAgree) {
  Scene s = furnace(0.6f, 0.0f);
  Object light;
  light.mesh = std::make_shared<Mesh>();
  addQuad(const_cast<Mesh&>(*light.mesh), {0.35f, 0.999f, 0.35f}, {0.65f, 0.999f, 0.35f},
          {0.65f, 0.999f, 0.65f}, {0.35f, 0.999f, 0.65f});
  light.front.setDiffuse(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  light.front.setEmission(glm::vec4(5.0f, 5.0f, 5.0f, 1.0f));
  s.objects.push_back(light);
  Object blocker;  // a square table top at y = 0.4, facing up, one-sided
  blocker.mesh = std::make_shared<Mesh>();
  addQuad(const_cast<Mesh&>(*blocker.mesh), {0.3f, 0.4f, 0.3f}, {0.3f, 0.4f, 0.7f},
          {0.7f, 0.4f, 0.7f}, {0.7f, 0.4f, 0.3f});
  blocker.front.setDiffuse(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  s.objects.push_back(blocker);
  RadiositySettings settings;
  settings.elementSize = 0.15f;
  settings.patchLevels = 1;
  // 2 % unshot: the difference is the one at 1 % (0.0279 both), with 17 % fewer hemicube shots
  // (2525 instead of 3041: this test's time under the sanitizers).
  settings.tolerance = 0.02f;
  settings.ambient = false;
  settings.visibilitySamples = 16;
  const RadiositySolution rays = solveRadiosity(s, settings);
  settings.formFactors = FormFactorMethod::Hemicube;
  settings.hemicubeResolution = 128;
  const RadiositySolution cube = solveRadiosity(s, settings);
  ASSERT_EQ(rays.objects[0].radiosity.size(), cube.objects[0].radiosity.size());
  double sumDiff = 0.0, sum = 0.0;
  const auto& a = rays.objects[0].radiosity;
  const auto& b = cube.objects[0].radiosity;
  for (std::size_t v = 0; v < a.size(); ++v) {
    sumDiff += std::abs(double(a[v].x) - double(b[v].x));
    sum += double(a[v].x);
  }
  EXPECT_LT(sumDiff / sum, 0.04) << "mean relative difference";  // measured 0.028
  RecordProperty("mean_relative_difference", std::to_string(sumDiff / sum));
  std::printf("hemicube vs ray casting: mean relative difference %.4f\n", sumDiff / sum);
}

// Groups of patches that shoot together (group_shooters): far fewer shots to the same tolerance,
// and a solution near the one shot patch by patch (a group shares its shadow rays).
TEST(Radiosity, GroupsOfPatchesShootInFewerShotsToNearlyTheSameSolution) {
  Scene s = furnace(0.6f, 0.0f);
  Object light;
  light.mesh = std::make_shared<Mesh>();
  addQuad(const_cast<Mesh&>(*light.mesh), {0.35f, 0.999f, 0.35f}, {0.65f, 0.999f, 0.35f},
          {0.65f, 0.999f, 0.65f}, {0.35f, 0.999f, 0.65f});
  light.front.setDiffuse(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  light.front.setEmission(glm::vec4(5.0f, 5.0f, 5.0f, 1.0f));
  s.objects.push_back(light);
  Object blocker;
  blocker.mesh = std::make_shared<Mesh>();
  addQuad(const_cast<Mesh&>(*blocker.mesh), {0.3f, 0.4f, 0.3f}, {0.3f, 0.4f, 0.7f},
          {0.7f, 0.4f, 0.7f}, {0.7f, 0.4f, 0.3f});
  blocker.front.setDiffuse(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  s.objects.push_back(blocker);
  RadiositySettings settings;
  settings.elementSize = 0.1f;
  settings.tolerance = 0.001f;
  settings.ambient = false;
  settings.groupShooters = false;
  const RadiositySolution single = solveRadiosity(s, settings);
  settings.groupShooters = true;
  const RadiositySolution grouped = solveRadiosity(s, settings);
  EXPECT_LT(grouped.stats.unshotFraction, 0.001);
  EXPECT_LT(2 * grouped.stats.shots, single.stats.shots);
  EXPECT_GT(grouped.stats.patchShots, grouped.stats.shots);
  double sumDiff = 0.0, total = 0.0;
  const auto& a = single.objects[0].radiosity;
  const auto& b = grouped.objects[0].radiosity;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t v = 0; v < a.size(); ++v) {
    sumDiff += std::abs(double(a[v].x) - double(b[v].x));
    total += double(a[v].x);
  }
  EXPECT_LT(sumDiff / total, 0.03);  // measured 0.022 (0.005 with elements of 0.04: 54 s)
  std::printf("groups: %zu shots (%zu patch shots) instead of %zu, mean relative difference %.4f\n",
              grouped.stats.shots, grouped.stats.patchShots, single.stats.shots, sumDiff / total);
}

// The room of the two tests above: the furnace's box of reflectance 0.6, not emitting, a light
// quad under its ceiling and a table top at y = 0.4 whose shadow on the floor has a penumbra
// from x = 0.07 to 0.27 (and 0.73 to 0.93), the umbra between.
Scene roomWithTable() {
  Scene s = furnace(0.6f, 0.0f);
  Object light;
  auto lightMesh = std::make_shared<Mesh>();
  addQuad(*lightMesh, {0.35f, 0.999f, 0.35f}, {0.65f, 0.999f, 0.35f}, {0.65f, 0.999f, 0.65f},
          {0.35f, 0.999f, 0.65f});
  light.mesh = lightMesh;
  light.front.setDiffuse(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  light.front.setEmission(glm::vec4(5.0f, 5.0f, 5.0f, 1.0f));
  s.objects.push_back(light);
  Object blocker;
  auto blockerMesh = std::make_shared<Mesh>();
  addQuad(*blockerMesh, {0.3f, 0.4f, 0.3f}, {0.3f, 0.4f, 0.7f}, {0.7f, 0.4f, 0.7f},
          {0.7f, 0.4f, 0.3f});
  blocker.mesh = blockerMesh;
  blocker.front.setDiffuse(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  s.objects.push_back(blocker);
  return s;
}

RadiositySettings adaptiveSettings() {
  RadiositySettings settings;
  settings.elementSize = 0.2f;
  settings.patchLevels = 1;
  settings.ambient = false;
  settings.adaptive = true;
  settings.adaptiveThreshold = 0.3f;
  settings.adaptiveLevels = 3;
  return settings;
}

// The mean area of the display triangles of `mesh` on the floor (y = 0) whose centroid lies in
// [x0, x1] × [z0, z1].
double meanFloorArea(const Mesh& mesh, float x0, float x1, float z0, float z1) {
  double area = 0.0;
  int count = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                    c = mesh.positions[mesh.indices[t + 2]];
    const glm::vec3 centre = (a + b + c) / 3.0f;
    if (std::abs(centre.y) > 1e-4f || centre.x < x0 || centre.x > x1 || centre.z < z0 ||
        centre.z > z1) {
      continue;
    }
    area += 0.5 * double(glm::length(glm::cross(b - a, c - a)));
    ++count;
  }
  return count > 0 ? area / count : 0.0;
}

// Adaptive subdivision: the table's penumbra on the floor gets elements several times finer than
// the floor's flat middle under the table (the umbra, lit only by the room); the uniform mesh
// has them alike.
TEST(Radiosity, AdaptiveSubdivisionRefinesTheShadowBoundary) {
  const Scene s = roomWithTable();
  RadiositySettings settings = adaptiveSettings();
  settings.adaptive = false;
  const RadiositySolution uniform = solveRadiosity(s, settings);
  settings.adaptive = true;
  const RadiositySolution adaptive = solveRadiosity(s, settings);
  const double penumbra = meanFloorArea(adaptive.objects[0].mesh, 0.1f, 0.25f, 0.35f, 0.65f);
  const double flat = meanFloorArea(adaptive.objects[0].mesh, 0.4f, 0.6f, 0.4f, 0.6f);
  std::printf(
      "adaptive: %zu elements (uniform %zu), %zu splits; mean floor triangle %.5f in the "
      "penumbra, %.5f in the umbra's middle (uniform %.5f, %.5f)\n",
      adaptive.stats.elements, uniform.stats.elements, adaptive.stats.splits, penumbra, flat,
      meanFloorArea(uniform.objects[0].mesh, 0.1f, 0.25f, 0.35f, 0.65f),
      meanFloorArea(uniform.objects[0].mesh, 0.4f, 0.6f, 0.4f, 0.6f));
  ASSERT_GT(penumbra, 0.0);
  EXPECT_LT(4.0 * penumbra, flat);
  EXPECT_GT(adaptive.stats.elements, uniform.stats.elements);
  EXPECT_EQ(uniform.stats.splits, 0u);
}

// Every display edge of the closed box is shared by exactly two triangles (no T-vertex: a split
// element's neighbour has its edge split too), and an edge of the open quads that only one
// triangle has lies on the quad's outline.
TEST(Radiosity, AdaptiveSubdivisionLeavesNoCracks) {
  const Scene s = roomWithTable();
  const RadiositySolution solution = solveRadiosity(s, adaptiveSettings());
  ASSERT_GT(solution.stats.splits, 0u);
  for (std::size_t oi = 0; oi < solution.objects.size(); ++oi) {
    const Mesh& mesh = solution.objects[oi].mesh;
    ASSERT_EQ(solution.objects[oi].radiosity.size(), mesh.positions.size());
    auto key = [](const glm::vec3& p) {
      return std::array<long, 3>{std::lround(p.x * 1e5f), std::lround(p.y * 1e5f),
                                 std::lround(p.z * 1e5f)};
    };
    std::map<std::pair<std::array<long, 3>, std::array<long, 3>>, int> edges;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      for (std::size_t k = 0; k < 3; ++k) {
        ASSERT_LT(mesh.indices[t + k], mesh.positions.size());
        auto a = key(mesh.positions[mesh.indices[t + k]]);
        auto b = key(mesh.positions[mesh.indices[t + (k + 1) % 3]]);
        if (b < a) std::swap(a, b);
        ++edges[{a, b}];
      }
    }
    int once = 0;
    for (const auto& [edge, count] : edges) {
      EXPECT_LE(count, 2);
      if (count == 2) continue;
      ++once;
      EXPECT_NE(oi, 0u) << "an edge of the closed box with one triangle: a crack";
      // The quads lie in y = const, their outline at x or z ∈ {0.3, 0.7} (table) or {0.35, 0.65}.
      const std::array<long, 3>&a = edge.first, &b = edge.second;
      const bool outline =
          (a[0] == b[0] && (a[0] == 30000 || a[0] == 70000 || a[0] == 35000 || a[0] == 65000)) ||
          (a[2] == b[2] && (a[2] == 30000 || a[2] == 70000 || a[2] == 35000 || a[2] == 65000));
      EXPECT_TRUE(outline) << "object " << oi << ": an inner edge with one triangle";
      if (!outline) break;
    }
    if (oi == 0) {
      EXPECT_EQ(once, 0);
    }
  }
}

// The Cornell box (its spot light off: the light quad is the area light), 128 × 128: against a
// uniform mesh twice as fine (element_size 15, 61,952 elements) as the reference, the adaptive
// mesh from elements of 60 (the same patches) has a smaller RMSE than the uniform mesh of
// element_size 30 (15,488 elements) with about half its elements: they went to the shadows and
// the light's surroundings. Measured: adaptive 8,093 elements, RMSE 0.0035 (worst 8 × 8 block
// 0.016); uniform 0.0049 (0.039); the adaptive base mesh alone (3,872) 0.0094.
TEST(Radiosity, CornellBoxAdaptiveMeshIsNearerTheFineMeshThanAUniformOne) {
  const Scene s = loadSceneFile(LIGHTLAB_EXAMPLES_DIR "/scenes/cornell_box.json",
                                {"lights[0].enabled=false", "width=128", "height=128"});
  RadiositySettings settings = s.radiosity;
  settings.tolerance = 0.002f;
  auto picture = [&](const RadiositySettings& r, RadiosityStats& stats) {
    const RadiositySolution solution = solveRadiosity(s, r);
    stats = solution.stats;
    return radiosityImage(s, solution, s.width, s.height);
  };
  RadiosityStats fineStats, uniformStats, adaptiveStats;
  settings.elementSize = 15.0f;
  const HdrImage fine = picture(settings, fineStats);
  settings.elementSize = 30.0f;
  const HdrImage uniform = picture(settings, uniformStats);
  settings.elementSize = 60.0f;
  settings.patchLevels = 1;  // the same patches (120) as the uniform mesh's
  settings.adaptive = true;
  settings.adaptiveThreshold = 0.25f;
  settings.adaptiveLevels = 2;
  const HdrImage adaptive = picture(settings, adaptiveStats);
  const HdrDifference du = compareHdr(uniform, fine, 8), da = compareHdr(adaptive, fine, 8);
  std::printf(
      "Cornell box against the fine mesh (%zu elements, %.2f s): uniform %zu elements "
      "RMSE %.5f (relative %.4f, worst 8x8 block %.4f, %.2f s), adaptive %zu elements "
      "(%zu splits) RMSE %.5f (relative %.4f, worst block %.4f, %.2f s)\n",
      fineStats.elements, fineStats.seconds, uniformStats.elements, du.rmse, du.relativeRmse(),
      du.largestBlockError, uniformStats.seconds, adaptiveStats.elements, adaptiveStats.splits,
      da.rmse, da.relativeRmse(), da.largestBlockError, adaptiveStats.seconds);
  EXPECT_LE(adaptiveStats.elements, uniformStats.elements);
  EXPECT_LT(da.rmse, du.rmse);
}

// The step API (the studio's interreflection demo) with adaptive subdivision: stepped shot by
// shot it is solveRadiosity bit for bit, its partial solutions are valid meshes, and the
// elements grow as the shots go.
TEST(Radiosity, TheSolverStepsWithAdaptiveSubdivision) {
  const Scene s = roomWithTable();
  RadiositySettings settings = adaptiveSettings();
  settings.tolerance = 0.02f;
  const RadiositySolution solved = solveRadiosity(s, settings);
  RadiositySolver solver(s, settings);
  const std::size_t first = solver.stats().elements;
  while (solver.step(1)) {
    const RadiositySolution partial = solver.solution();
    for (const ObjectRadiosity& o : partial.objects) {
      ASSERT_EQ(o.radiosity.size(), o.mesh.positions.size());
      for (std::uint32_t i : o.mesh.indices) ASSERT_LT(i, o.mesh.positions.size());
    }
  }
  const RadiositySolution stepped = solver.solution();
  EXPECT_GT(stepped.stats.elements, first);  // split between the steps
  EXPECT_EQ(stepped.stats.elements, solved.stats.elements);
  EXPECT_EQ(stepped.stats.shots, solved.stats.shots);
  for (std::size_t oi = 0; oi < solved.objects.size(); ++oi) {
    ASSERT_EQ(stepped.objects[oi].radiosity, solved.objects[oi].radiosity);
    ASSERT_EQ(stepped.objects[oi].mesh.indices, solved.objects[oi].mesh.indices);
  }
  EXPECT_LT(solved.stats.unshotFraction, 0.02);
}

// The furnace with adaptive subdivision on still converges to E / (1 − ρ) at every vertex:
// the new vertices' gathered shots and the patches' power bookkeeping keep the energy.
TEST(Radiosity, TheFurnaceWithAdaptiveSubdivision) {
  const Scene s = furnace(0.5f, 0.25f);
  RadiositySettings settings;
  settings.elementSize = 0.25f;
  settings.tolerance = 1e-4f;
  settings.ambient = false;
  settings.adaptive = true;
  settings.adaptiveThreshold = 0.05f;
  const RadiositySolution solution = solveRadiosity(s, settings);
  double worst = 0.0;
  for (const glm::vec3& b : solution.objects[0].radiosity) {
    worst = std::max(worst, std::abs(double(b.x) - 0.5) / 0.5);
  }
  std::printf("adaptive furnace: %zu splits, worst vertex %.2e off\n", solution.stats.splits,
              worst);
  EXPECT_LT(worst, 1e-3);
}

// hemicube_min: the late, weak shooters draw smaller hemicubes (the resolution halves as the
// shooter's power falls 16-fold), many fewer pixels for a solution near the fixed one.
TEST(Radiosity, HemicubeResolutionScalesWithTheShootersPower) {
  const Scene s = roomWithTable();
  RadiositySettings settings;
  settings.elementSize = 0.15f;
  settings.patchLevels = 1;
  settings.ambient = false;
  settings.formFactors = FormFactorMethod::Hemicube;
  settings.hemicubeResolution = 128;
  settings.hemicubesPerShooter = 1;
  const RadiositySolution fixed = solveRadiosity(s, settings);
  settings.hemicubeMin = 16;
  const RadiositySolution scaled = solveRadiosity(s, settings);
  const auto& a = fixed.objects[0].radiosity;
  const auto& b = scaled.objects[0].radiosity;
  ASSERT_EQ(a.size(), b.size());
  double sumDiff = 0.0, total = 0.0;
  for (std::size_t v = 0; v < a.size(); ++v) {
    sumDiff += std::abs(double(a[v].x) - double(b[v].x));
    total += double(a[v].x);
  }
  std::printf(
      "hemicube_min 16: %zu pixels instead of %zu (%.2f s instead of %.2f s), mean "
      "relative difference %.4f\n",
      scaled.stats.hemicubePixels, fixed.stats.hemicubePixels, scaled.stats.seconds,
      fixed.stats.seconds, sumDiff / total);
  EXPECT_EQ(fixed.stats.hemicubePixels, fixed.stats.shots * 128u * 128u);
  EXPECT_LT(4 * scaled.stats.hemicubePixels, fixed.stats.hemicubePixels);  // measured 8x
  EXPECT_LT(sumDiff / total, 0.01);                                        // measured 0.0038
}

TEST(Radiosity, SettingsOutOfRangeAreNamed) {
  const Scene s = furnace(0.5f, 0.2f);
  RadiositySettings bad;
  bad.patchLevels = 5;
  try {
    solveRadiosity(s, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "radiosity: patch_levels = 5 is invalid: expected [0, 4]");
  }
  bad = RadiositySettings{};
  bad.tolerance = 0.0f;
  EXPECT_THROW(solveRadiosity(s, bad), std::invalid_argument);
  bad = RadiositySettings{};
  bad.hemicubeResolution = 7;
  EXPECT_THROW(solveRadiosity(s, bad), std::invalid_argument);
  bad = RadiositySettings{};
  bad.visibilitySamples = 17;
  EXPECT_THROW(solveRadiosity(s, bad), std::invalid_argument);
  bad = RadiositySettings{};
  bad.adaptiveLevels = 7;
  EXPECT_THROW(solveRadiosity(s, bad), std::invalid_argument);
  bad = RadiositySettings{};
  bad.adaptiveThreshold = 0.0f;
  EXPECT_THROW(solveRadiosity(s, bad), std::invalid_argument);
  bad = RadiositySettings{};
  bad.hemicubeMin = 256;
  try {
    solveRadiosity(s, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "radiosity: hemicube_min = 256 is invalid: expected 0 or an even "
                 "number in [8, hemicube = 128]");
  }
  bad = RadiositySettings{};
  bad.adaptive = true;
  bad.formFactors = FormFactorMethod::Hemicube;
  EXPECT_THROW(solveRadiosity(s, bad), std::invalid_argument);
}

}  // namespace
}  // namespace lightlab::global
