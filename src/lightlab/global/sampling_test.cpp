// The Monte Carlo building blocks: the generator's determinism, the warps' densities (their
// moments against closed forms), and the emitters: an OpenGL light's sample times a Lambertian
// BRDF is the lighting core's diffuse term, an area light's density integrates to one.
#include "lightlab/global/sampling.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lightlab/lighting/shade.h"

namespace lightlab::global {
namespace {

TEST(Sampling, TheGeneratorIsAFunctionOfSeedPixelAndSample) {
  Pcg32 a = sampleRng(7, 123, 4), b = sampleRng(7, 123, 4), c = sampleRng(7, 123, 5),
        d = sampleRng(8, 123, 4);
  const std::uint32_t x = a.next();
  EXPECT_EQ(x, b.next());
  EXPECT_NE(x, c.next());
  EXPECT_NE(x, d.next());
  // PCG32's published first output for pcg32_srandom_r(42, 54): 0xa15c02b7.
  Pcg32 reference(42u, 54u);
  EXPECT_EQ(reference.next(), 0xa15c02b7u);
  for (int i = 0; i < 1000; ++i) {
    const float u = a.uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
  }
}

TEST(Sampling, CosineHemisphereHasTheMomentsOfCosOverPi) {
  Pcg32 rng(1, 2);
  double meanZ = 0.0, meanX = 0.0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    const glm::vec3 w = cosineHemisphere(rng.uniform2());
    ASSERT_NEAR(glm::length(w), 1.0f, 1e-5f);
    ASSERT_GE(w.z, 0.0f);
    meanZ += double(w.z);
    meanX += double(w.x);
  }
  // E[cos θ] under cos θ / π is ∫cos² dω / π = 2/3.
  EXPECT_NEAR(meanZ / kN, 2.0 / 3.0, 3e-3);
  EXPECT_NEAR(meanX / kN, 0.0, 3e-3);
}

TEST(Sampling, TheBasisIsOrthonormal) {
  for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(1, 0, 0),
                            glm::normalize(glm::vec3(0.3f, -0.5f, -0.8f))}) {
    const Basis b(n);
    EXPECT_NEAR(glm::dot(b.t, b.b), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(b.t, b.n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(b.b, b.n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(b.t), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(b.b), 1.0f, 1e-6f);
    const glm::vec3 v(0.2f, -0.4f, 0.7f);
    const glm::vec3 back = b.toWorld(b.toLocal(v));
    EXPECT_NEAR(glm::length(back - v), 0.0f, 1e-6f);
  }
}

TEST(Sampling, UniformTrianglePointsHaveTheCentroidAsMean) {
  Pcg32 rng(3, 4);
  glm::dvec3 mean(0.0);
  double meanW0Squared = 0.0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    const glm::vec3 w = uniformTriangle(rng.uniform2());
    ASSERT_NEAR(w.x + w.y + w.z, 1.0f, 1e-6f);
    ASSERT_GE(std::min({w.x, w.y, w.z}), -1e-6f);
    mean += glm::dvec3(w);
    meanW0Squared += double(w.x) * double(w.x);
  }
  mean /= double(kN);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], 1.0 / 3.0, 3e-3);
  EXPECT_NEAR(meanW0Squared / kN, 1.0 / 6.0, 3e-3);  // E[w²] = 1/6 for the uniform density
}

Scene oneLightScene() {
  Scene s;
  s.lighting = LightingState(8);
  for (Light& l : s.lighting.lights) l.setEnabled(false);
  Light& l = s.lighting.lights[0];
  l.setEnabled(true);
  l.setPosition(glm::vec4(0.5f, 2.0f, 1.0f, 1.0f));
  l.setDiffuse(glm::vec4(0.9f, 0.6f, 0.3f, 1.0f));
  l.setConstantAttenuation(0.5f);
  l.setLinearAttenuation(0.2f);
  l.setQuadraticAttenuation(0.1f);
  l.setSpotDirection(glm::vec3(-0.1f, -1.0f, -0.3f));
  l.setSpotCutoff(50.0f);
  l.setSpotExponent(3.0f);
  return s;
}

// A Lambertian point of reflectance ρ shows ρ/π · (n·wi) · li: OpenGL's diffuse term.
TEST(Sampling, AnOpenGlLightTimesLambertIsTheLightingCoresDiffuseTerm) {
  const Scene s = oneLightScene();
  const Emitters emitters(s);
  ASSERT_EQ(emitters.lights().size(), 1u);
  LightingState state = eyeLighting(s);
  state.model.setAmbient(glm::vec4(0, 0, 0, 1));
  state.lights[0].setAmbient(glm::vec4(0, 0, 0, 1));
  state.lights[0].setSpecular(glm::vec4(0, 0, 0, 1));
  const glm::vec4 rho(0.5f, 0.7f, 0.2f, 1.0f);
  state.front.setDiffuse(rho);
  state.front.setAmbient(glm::vec4(0, 0, 0, 1));
  int inside = 0, outside = 0;
  for (float x = -2.0f; x <= 2.0f; x += 0.25f) {
    for (float z = -2.0f; z <= 2.0f; z += 0.5f) {
      const glm::vec3 p(x, 0.0f, z), n(0.0f, 1.0f, 0.0f);
      const glm::vec3 expected = glm::vec3(shade(state, p, n).front.primary);
      LightSample ls;
      glm::vec3 got(0.0f);
      if (emitters.sampleLight(0, p, ls)) {
        EXPECT_TRUE(ls.delta);
        got = glm::vec3(rho) / kPi * std::max(0.0f, glm::dot(n, ls.wi)) * ls.li / ls.pdf;
        ++inside;
      } else {
        ++outside;
      }
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-5f) << x << " " << z;
    }
  }
  EXPECT_GT(inside, 10);
  EXPECT_GT(outside, 5);
}

// A unit square emitter above a point: the estimate of the irradiance Σ li·cos/pdf by light
// samples is E·F·π (F the point-to-rectangle form factor), and areaPdf is sampleArea's density.
TEST(Sampling, AreaLightSamplesEstimateTheFormFactor) {
  Scene s;
  s.lighting = LightingState(8);
  for (Light& l : s.lighting.lights) l.setEnabled(false);
  auto mesh = std::make_shared<Mesh>();
  // The square [0,1]² at height 1, facing down (counter-clockwise seen from below).
  for (const glm::vec3 p :
       {glm::vec3(0, 1, 0), glm::vec3(1, 1, 0), glm::vec3(1, 1, 1), glm::vec3(0, 1, 1)}) {
    mesh->positions.push_back(p);
    mesh->normals.push_back(glm::vec3(0, -1, 0));
  }
  mesh->indices = {0, 1, 2, 0, 2, 3};
  Object o;
  o.mesh = mesh;
  o.front.setEmission(glm::vec4(2.0f, 2.0f, 2.0f, 1.0f));
  s.objects.push_back(o);
  const Emitters emitters(s);
  ASSERT_TRUE(emitters.hasArea());
  ASSERT_EQ(emitters.triangles().size(), 2u);
  EXPECT_NEAR(emitters.triangles()[0].normal.y, -1.0f, 1e-6f);
  // Howell's point-to-parallel-rectangle form factor, the point below a corner, a = b = c = 1.
  const double a = 1.0, b = 1.0, c = 1.0;
  const double X = a / c, Y = b / c;
  const double F = (X / std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) +
                    Y / std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y))) /
                   (2.0 * M_PI);
  Pcg32 rng(5, 6);
  const glm::vec3 x(0.0f);
  double sum = 0.0;
  constexpr int kN = 200000;
  for (int i = 0; i < kN; ++i) {
    LightSample ls;
    const float u = rng.uniform();
    const glm::vec2 uv = rng.uniform2();
    if (!emitters.sampleArea(x, u, uv, ls)) continue;
    sum += double(ls.li.x) * double(ls.wi.y) / double(ls.pdf);
    const glm::vec3 y = x + ls.wi * ls.distance;
    const std::uint32_t prim = emitters.sampleAreaPoint(u, uv).triangle;
    ASSERT_NEAR(emitters.areaPdf(0, prim, x, y), ls.pdf, 1e-3f * ls.pdf);
  }
  EXPECT_NEAR(sum / kN, 2.0 * M_PI * F, 5e-3 * 2.0 * M_PI * F);
  // Seen from above, the square's back: nothing.
  LightSample ls;
  EXPECT_FALSE(emitters.sampleArea(glm::vec3(0.5f, 2.0f, 0.5f), 0.3f, glm::vec2(0.5f), ls));
}

}  // namespace
}  // namespace lightlab::global
