// Closed-form checks of every term of the lighting equation (GL 2.1 §2.14.1).
#include "lightlab/lighting/shade.h"
#include "lightlab/lighting/shade_viewer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/placement.h"
#include "lightlab/lighting/simd.h"

namespace lightlab {
namespace {

constexpr float kEps = 1e-6f;
const float kPi = std::numbers::pi_v<float>;

float radians(float degrees) {
  return degrees * kPi / 180.0f;
}

// A state with one white light 0 of the given position, a white diffuse material and every
// other contribution (ambient, specular, emission) zero: only Lambert's term remains.
LightingState diffuseOnly(const glm::vec4& lightPosition) {
  LightingState s;
  s.model.setAmbient(glm::vec4(0, 0, 0, 1));
  s.front.setAmbient(glm::vec4(0, 0, 0, 1));
  s.front.setDiffuse(glm::vec4(1));
  s.lights[0].setPosition(lightPosition);
  s.lights[0].setEnabled(true);
  return s;
}

TEST(Shade, OpenGLDefaultsGiveTheClassicGrey) {
  // Defaults: global ambient 0.2 × material ambient 0.2, plus light 0 (white, along +z) ×
  // material diffuse 0.8 × n·L = 1. Material specular is black by default.
  LightingState s;
  s.lights[0].setEnabled(true);
  const ShadeResult r = shade(s, glm::vec3(3, -2, -5), glm::vec3(0, 0, 1));
  EXPECT_NEAR(r.front.primary.r, 0.04f + 0.8f, kEps);
  EXPECT_NEAR(r.front.primary.g, 0.84f, kEps);
  EXPECT_NEAR(r.front.primary.b, 0.84f, kEps);
  EXPECT_FLOAT_EQ(r.front.primary.a, 1.0f);
  EXPECT_EQ(r.front.secondary, glm::vec4(0.0f));
}

TEST(Shade, NoEnabledLightLeavesEmissionPlusGlobalAmbient) {
  LightingState s;  // every light disabled by default
  s.front.setEmission(glm::vec4(0.1f, 0.2f, 0.3f, 1));
  const ShadeResult r = shade(s, glm::vec3(0), glm::vec3(0, 0, 1));
  EXPECT_NEAR(r.front.primary.r, 0.1f + 0.04f, kEps);
  EXPECT_NEAR(r.front.primary.g, 0.2f + 0.04f, kEps);
  EXPECT_NEAR(r.front.primary.b, 0.3f + 0.04f, kEps);
}

TEST(Shade, LambertAt60DegreesGivesHalf) {
  const float a = radians(60.0f);
  LightingState s = diffuseOnly(glm::vec4(std::sin(a), 0, std::cos(a), 0));
  const ShadeResult r = shade(s, glm::vec3(0, 0, -4), glm::vec3(0, 0, 1));
  EXPECT_NEAR(r.front.primary.r, 0.5f, kEps);
  EXPECT_NEAR(r.front.primary.g, 0.5f, kEps);
}

TEST(Shade, LambertClampsBackLitToZero) {
  LightingState s = diffuseOnly(glm::vec4(0, 0, -1, 0));  // light behind the surface
  EXPECT_EQ(glm::vec3(shade(s, glm::vec3(0), glm::vec3(0, 0, 1)).front.primary), glm::vec3(0));
}

TEST(Shade, NormalLengthIsUsedAsGiven) {
  // Without GL_NORMALIZE, OpenGL lights with the normal as it is: twice the length, twice n·L.
  LightingState s = diffuseOnly(glm::vec4(0, 0, 1, 0));
  s.front.setDiffuse(glm::vec4(0.25f, 0.25f, 0.25f, 1));
  EXPECT_NEAR(shade(s, glm::vec3(0), glm::vec3(0, 0, 2)).front.primary.r, 0.5f, kEps);
}

TEST(Shade, AttenuationAtKnownDistances) {
  LightingState s = diffuseOnly(glm::vec4(0, 0, 0, 1));  // point light at the eye
  Light& l = s.lights[0];
  l.setConstantAttenuation(1.0f);
  l.setLinearAttenuation(0.5f);
  l.setQuadraticAttenuation(0.25f);
  for (float d : {1.0f, 2.0f, 4.0f}) {
    const ShadeBreakdown b = explainShade(s, glm::vec3(0, 0, -d), glm::vec3(0, 0, 1));
    ASSERT_EQ(b.front.lights.size(), 1u);
    EXPECT_NEAR(b.front.lights[0].distance, d, kEps);
    const float expected = 1.0f / (1.0f + 0.5f * d + 0.25f * d * d);
    EXPECT_NEAR(b.front.lights[0].attenuation, expected, kEps) << "d = " << d;
    EXPECT_NEAR(b.front.colors.primary.r, expected, kEps);
  }
}

TEST(Shade, OpenGLAttenuationIsUnclampedAndTextbookClampsToOne) {
  LightingState s = diffuseOnly(glm::vec4(0, 0, 0, 1));
  s.lights[0].setConstantAttenuation(0.25f);  // 1/0.25 = 4
  s.front.setDiffuse(glm::vec4(0.1f, 0.1f, 0.1f, 1));
  const glm::vec3 p(0, 0, -3), n(0, 0, 1);
  const auto gl = explainShade(s, p, n, kDefaultVertexColor, LightingVariant::OpenGL);
  const auto tb = explainShade(s, p, n, kDefaultVertexColor, LightingVariant::Textbook);
  EXPECT_NEAR(gl.front.lights[0].attenuation, 4.0f, kEps);
  EXPECT_NEAR(gl.front.colors.primary.r, 0.4f, kEps);
  EXPECT_NEAR(tb.front.lights[0].attenuation, 1.0f, kEps);
  EXPECT_NEAR(tb.front.colors.primary.r, 0.1f, kEps);
}

TEST(Shade, DirectionalLightsAreNotAttenuated) {
  LightingState s = diffuseOnly(glm::vec4(0, 0, 1, 0));
  s.lights[0].setConstantAttenuation(4.0f);
  EXPECT_NEAR(shade(s, glm::vec3(0, 0, -10), glm::vec3(0, 0, 1)).front.primary.r, 1.0f, kEps);
}

TEST(Shade, HomogeneousPositionIsDividedByW) {
  LightingState a = diffuseOnly(glm::vec4(1, 2, 3, 1));
  LightingState b = diffuseOnly(glm::vec4(2, 4, 6, 2));
  a.lights[0].setLinearAttenuation(0.3f);
  b.lights[0].setLinearAttenuation(0.3f);
  const glm::vec3 p(0.5f, -1, -2), n = glm::normalize(glm::vec3(1, 1, 1));
  EXPECT_EQ(shade(a, p, n).front.primary, shade(b, p, n).front.primary);
}

// A spot light at the eye looking down −z with a 30° cutoff and exponent 2.
LightingState spotState() {
  LightingState s = diffuseOnly(glm::vec4(0, 0, 0, 1));
  s.lights[0].setSpotDirection(glm::vec3(0, 0, -1));
  s.lights[0].setSpotCutoff(30.0f);
  s.lights[0].setSpotExponent(2.0f);
  return s;
}

TEST(Shade, SpotIsCosPowerInsideTheCone) {
  const LightingState s = spotState();
  const float a = radians(20.0f);
  const glm::vec3 p(std::sin(a), 0, -std::cos(a));  // 20° off the axis, at distance 1
  const ShadeBreakdown b = explainShade(s, p, -glm::normalize(p));
  EXPECT_NEAR(b.front.lights[0].spot, std::pow(std::cos(a), 2.0f), kEps);
  EXPECT_NEAR(b.front.colors.primary.r, std::pow(std::cos(a), 2.0f), kEps);
}

TEST(Shade, SpotIsZeroOutsideTheCone) {
  const LightingState s = spotState();
  const float a = radians(40.0f);
  const glm::vec3 p(std::sin(a), 0, -std::cos(a));
  const ShadeBreakdown b = explainShade(s, p, -glm::normalize(p));
  EXPECT_EQ(b.front.lights[0].spot, 0.0f);
  EXPECT_EQ(glm::vec3(b.front.colors.primary), glm::vec3(0));
}

TEST(Shade, SpotAppliesToDirectionalLights) {
  // GL 2.1 §2.14.1 applies the spot factor whatever w is; a directional light along +z seen
  // through a spot aimed along +x is outside its 45° cone.
  LightingState s = diffuseOnly(glm::vec4(0, 0, 1, 0));
  s.lights[0].setSpotDirection(glm::vec3(1, 0, 0));
  s.lights[0].setSpotCutoff(45.0f);
  EXPECT_EQ(glm::vec3(shade(s, glm::vec3(0), glm::vec3(0, 0, 1)).front.primary), glm::vec3(0));
  // Aimed against the light's travel (−z), the light is on axis: spot factor 1.
  s.lights[0].setSpotDirection(glm::vec3(0, 0, -1));
  EXPECT_NEAR(shade(s, glm::vec3(0), glm::vec3(0, 0, 1)).front.primary.r, 1.0f, kEps);
}

TEST(Shade, AttenuationAndSpotScaleTheLightsAmbientTerm) {
  LightingState s;
  s.model.setAmbient(glm::vec4(0, 0, 0, 1));
  s.front.setAmbient(glm::vec4(1));
  s.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  Light& l = s.lights[0];
  l.setEnabled(true);
  l.setAmbient(glm::vec4(0.5f, 0.5f, 0.5f, 1));
  l.setPosition(glm::vec4(0, 0, 0, 1));
  l.setConstantAttenuation(2.0f);  // attenuation 1/2
  EXPECT_NEAR(shade(s, glm::vec3(0, 0, -1), glm::vec3(0, 0, 1)).front.primary.r, 0.25f, kEps);
  l.setSpotDirection(glm::vec3(0, 0, 1));  // pointing away from the vertex: spot 0
  l.setSpotCutoff(10.0f);
  EXPECT_EQ(shade(s, glm::vec3(0, 0, -1), glm::vec3(0, 0, 1)).front.primary.r, 0.0f);
}

// Specular only: white light, black diffuse and ambient, white specular, shininess s.
LightingState specularOnly(const glm::vec4& lightPosition, float shininess) {
  LightingState s = diffuseOnly(lightPosition);
  s.front.setDiffuse(glm::vec4(0, 0, 0, 1));
  s.front.setSpecular(glm::vec4(1));
  s.front.setShininess(shininess);
  return s;
}

TEST(Shade, InfiniteViewerUsesHalfVectorWithZAxis) {
  // L at 45° in the xz plane, viewer along +z: ĥ is at 22.5°, n·ĥ = cos 22.5°.
  const LightingState s = specularOnly(glm::vec4(1, 0, 1, 0), 8.0f);
  const float expected = std::pow(std::cos(radians(22.5f)), 8.0f);
  EXPECT_NEAR(shade(s, glm::vec3(5, 5, -5), glm::vec3(0, 0, 1)).front.primary.r, expected, 1e-5f);
}

TEST(Shade, LocalViewerUsesDirectionToTheEye) {
  // Light along +z; vertex at (1, 0, −1) sees the eye at 45°: ĥ at 22.5° from n = +z.
  LightingState s = specularOnly(glm::vec4(0, 0, 1, 0), 8.0f);
  s.model.localViewer = true;
  const float expected = std::pow(std::cos(radians(22.5f)), 8.0f);
  EXPECT_NEAR(shade(s, glm::vec3(1, 0, -1), glm::vec3(0, 0, 1)).front.primary.r, expected, 1e-5f);
  s.model.localViewer = false;  // infinite viewer: ĥ = n, full highlight
  EXPECT_NEAR(shade(s, glm::vec3(1, 0, -1), glm::vec3(0, 0, 1)).front.primary.r, 1.0f, 1e-6f);
}

TEST(Shade, TextbookUsesReflectionVector) {
  // L at 45°: R at −45°, viewer along +z: R·V = cos 45°.
  const LightingState s = specularOnly(glm::vec4(1, 0, 1, 0), 8.0f);
  const auto b = explainShade(s, glm::vec3(0), glm::vec3(0, 0, 1), kDefaultVertexColor,
                              LightingVariant::Textbook);
  EXPECT_NEAR(b.front.lights[0].specularDot, std::cos(radians(45.0f)), 1e-6f);
  EXPECT_NEAR(b.front.colors.primary.r, std::pow(std::cos(radians(45.0f)), 8.0f), 1e-6f);
}

TEST(Shade, NoSpecularWhenTheLightIsBehindTheSurface) {
  // f_i = 0 when n·L ≤ 0, even where n·ĥ > 0.
  const LightingState s = specularOnly(glm::vec4(1, 0, -0.2f, 0), 1.0f);
  const auto b = explainShade(s, glm::vec3(0), glm::vec3(0, 0, 1));
  EXPECT_GT(glm::dot(glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 0, 0.8f))), 0.0f);
  EXPECT_EQ(b.front.lights[0].specularFactor, 0.0f);
}

// (n·ĥ)^s for whole and fractional shininess, against pow in double of the same n·ĥ: within the
// rounding that s multiplications (or exp2 of s·log2) can gather, (s + 2) float ulps.
TEST(Shade, SpecularPowerIsPowWithinTheExponentsUlps) {
  for (const float shininess :
       {1.0f, 2.0f, 3.0f, 7.0f, 8.0f, 24.0f, 40.0f, 64.0f, 101.0f, 128.0f, 0.5f, 12.5f, 99.9f}) {
    for (int k = 1; k < 40; ++k) {
      const float a = radians(2.0f * float(k));
      const LightingState s = specularOnly(glm::vec4(std::sin(a), 0, std::cos(a), 0), shininess);
      const auto b = explainShade(s, glm::vec3(0), glm::vec3(0, 0, 1));
      const LightContribution& l = b.front.lights[0];
      const double expected = std::pow(double(l.specularDot), double(shininess));
      EXPECT_NEAR(l.specularFactor, expected, (double(shininess) + 2.0) * 0x1p-24 * expected)
          << "shininess " << shininess << ", n·h " << l.specularDot;
    }
  }
}

TEST(Shade, ShininessZeroMeansFactorOneWhereLit) {
  // 0^0 = 1 (the spec's limit): n·ĥ ≤ 0 but n·L > 0 still gives the full specular colour.
  LightingState s = specularOnly(glm::vec4(1, 0, 0.05f, 0), 0.0f);
  s.model.localViewer = true;
  const glm::vec3 p(-100, 0, -0.1f);  // the eye is far off along +x: ĥ leans to −n
  const auto b = explainShade(s, p, glm::vec3(0, 0, 1));
  EXPECT_GT(b.front.lights[0].nDotL, 0.0f);
  EXPECT_EQ(b.front.lights[0].specularFactor, 1.0f);
}

TEST(Shade, SeparateSpecularGoesToSecondaryColor) {
  LightingState s = specularOnly(glm::vec4(0, 0, 1, 0), 10.0f);
  s.front.setDiffuse(glm::vec4(0.5f, 0.25f, 0.0f, 0.7f));
  const glm::vec3 p(0), n(0, 0, 1);
  const ShadeResult single = shade(s, p, n);
  EXPECT_NEAR(single.front.primary.r, 1.0f, kEps);  // 0.5 diffuse + 1 specular, clamped
  EXPECT_NEAR(single.front.primary.g, 1.0f, kEps);
  EXPECT_EQ(single.front.secondary, glm::vec4(0.0f));
  s.model.colorControl = ColorControl::SeparateSpecularColor;
  const ShadeResult separate = shade(s, p, n);
  EXPECT_NEAR(separate.front.primary.r, 0.5f, kEps);
  EXPECT_NEAR(separate.front.primary.g, 0.25f, kEps);
  EXPECT_NEAR(separate.front.primary.a, 0.7f, kEps);
  EXPECT_EQ(separate.front.secondary, glm::vec4(1, 1, 1, 0));
}

TEST(Shade, ResultsAreClampedButInputsAreNot) {
  LightingState s = diffuseOnly(glm::vec4(0, 0, 1, 0));
  s.lights[0].setDiffuse(glm::vec4(2.0f, -1.0f, 0.25f, 1));  // legal: OpenGL clamps results
  s.front.setEmission(glm::vec4(0, 0.5f, 0, 1));
  const glm::vec4 c = shade(s, glm::vec3(0), glm::vec3(0, 0, 1)).front.primary;
  EXPECT_EQ(c.r, 1.0f);  // 2 → 1
  EXPECT_EQ(c.g, 0.0f);  // 0.5 − 1 → 0
  EXPECT_NEAR(c.b, 0.25f, kEps);
  const auto b = explainShade(s, glm::vec3(0), glm::vec3(0, 0, 1));
  EXPECT_NEAR(b.front.sumPrimary.r, 2.0f, kEps);  // the breakdown keeps the unclamped sum
  EXPECT_NEAR(b.front.sumPrimary.g, -0.5f, kEps);
}

TEST(Shade, AlphaIsTheDiffuseAlpha) {
  LightingState s;
  s.front.setDiffuse(glm::vec4(0.8f, 0.8f, 0.8f, 0.3f));
  s.front.setAmbient(glm::vec4(0.2f, 0.2f, 0.2f, 0.9f));
  EXPECT_NEAR(shade(s, glm::vec3(0), glm::vec3(0, 0, 1)).front.primary.a, 0.3f, kEps);
}

TEST(Shade, TwoSidedLightsBackWithNegatedNormalAndBackMaterial) {
  LightingState s = diffuseOnly(glm::vec4(0, 0, -1, 0));  // light behind the front face
  s.back.setAmbient(glm::vec4(0, 0, 0, 1));
  s.back.setDiffuse(glm::vec4(0, 0.5f, 0, 1));
  const glm::vec3 p(0), n(0, 0, 1);
  ShadeResult r = shade(s, p, n);
  EXPECT_EQ(r.back.primary, r.front.primary) << "two-side off: back faces get the front colour";
  EXPECT_EQ(glm::vec3(r.front.primary), glm::vec3(0));
  s.model.twoSide = true;
  r = shade(s, p, n);
  EXPECT_EQ(glm::vec3(r.front.primary), glm::vec3(0));
  EXPECT_NEAR(r.back.primary.g, 0.5f, kEps);
  EXPECT_EQ(r.back.primary.r, 0.0f);
  const auto b = explainShade(s, p, n);
  ASSERT_TRUE(b.back.has_value());
  EXPECT_EQ(b.back->normal, -n);
}

struct ColorMaterialCase {
  ColorMaterialMode mode;
  glm::vec3 expected;  // with vertex colour (0.1, 0.2, 0.3, 0.4)
};

TEST(Shade, EachColorMaterialModeTracksTheVertexColor) {
  // Material: ambient 0.25, diffuse 0.125, specular 0.0625, emission 0.03125 (grey); light 0 white
  // along n (ambient 1): each term then equals its material value (n·L = n·ĥ = 1).
  LightingState s;
  s.model.setAmbient(glm::vec4(0, 0, 0, 1));
  s.front.setAmbient(glm::vec4(glm::vec3(0.25f), 1));
  s.front.setDiffuse(glm::vec4(glm::vec3(0.125f), 1));
  s.front.setSpecular(glm::vec4(glm::vec3(0.0625f), 1));
  s.front.setEmission(glm::vec4(glm::vec3(0.03125f), 1));
  s.front.setShininess(1.0f);
  s.lights[0].setEnabled(true);
  s.lights[0].setAmbient(glm::vec4(1));
  const glm::vec4 color(0.1f, 0.2f, 0.3f, 0.4f);
  const glm::vec3 c(color);
  const float base = 0.25f + 0.125f + 0.0625f + 0.03125f;  // sums stay below 1: no clamping
  const ColorMaterialCase cases[] = {
      {ColorMaterialMode::Emission, c + glm::vec3(base - 0.03125f)},
      {ColorMaterialMode::Ambient, c + glm::vec3(base - 0.25f)},
      {ColorMaterialMode::Diffuse, c + glm::vec3(base - 0.125f)},
      {ColorMaterialMode::Specular, c + glm::vec3(base - 0.0625f)},
      {ColorMaterialMode::AmbientAndDiffuse, 2.0f * c + glm::vec3(base - 0.375f)},
  };
  for (const auto& k : cases) {
    s.colorMaterial = {true, Face::FrontAndBack, k.mode};
    const glm::vec4 r = shade(s, glm::vec3(0), glm::vec3(0, 0, 1), color).front.primary;
    EXPECT_NEAR(r.r, k.expected.r, 1e-6f) << int(k.mode);
    EXPECT_NEAR(r.g, k.expected.g, 1e-6f) << int(k.mode);
    EXPECT_NEAR(r.b, k.expected.b, 1e-6f) << int(k.mode);
    const bool tracksDiffuse =
        k.mode == ColorMaterialMode::Diffuse || k.mode == ColorMaterialMode::AmbientAndDiffuse;
    EXPECT_FLOAT_EQ(r.a, tracksDiffuse ? 0.4f : 1.0f) << "alpha follows the diffuse alpha";
  }
  s.colorMaterial.enabled = false;  // disabled: the colour is ignored
  EXPECT_NEAR(shade(s, glm::vec3(0), glm::vec3(0, 0, 1), color).front.primary.r, base, 1e-6f);
}

TEST(Shade, ColorMaterialFaceSelectsTheSide) {
  LightingState s;
  s.model.twoSide = true;
  s.colorMaterial = {true, Face::Back, ColorMaterialMode::Emission};
  const glm::vec4 color(0.5f, 0.0f, 0.0f, 1.0f);
  const MaterialColors front = effectiveMaterial(s, Face::Front, color);
  const MaterialColors back = effectiveMaterial(s, Face::Back, color);
  EXPECT_EQ(front.emission, s.front.emission());
  EXPECT_EQ(back.emission, color);
}

TEST(Shade, ThirtyTwoLightsAllContribute) {
  LightingState s(32);
  s.model.setAmbient(glm::vec4(0, 0, 0, 1));
  s.front.setAmbient(glm::vec4(0, 0, 0, 1));
  s.front.setDiffuse(glm::vec4(1));
  for (Light& l : s.lights) {
    l.setDiffuse(glm::vec4(0.01f, 0.02f, 0.03f, 1));
    l.setEnabled(true);
  }
  const ShadeBreakdown b = explainShade(s, glm::vec3(0), glm::vec3(0, 0, 1));
  EXPECT_EQ(b.front.lights.size(), 32u);
  EXPECT_NEAR(b.front.colors.primary.r, 0.32f, 1e-5f);
  EXPECT_NEAR(b.front.colors.primary.b, 0.96f, 1e-5f);
}

// The kernel prepares the first 64 enabled lights once per call and evaluates the rest as it
// meets them: 120 lights, every third disabled, all count, in order, with their own indices.
TEST(Shade, LightsPastTheSixtyFourPreparedOnesContribute) {
  LightingState s(120);
  s.model.setAmbient(glm::vec4(0, 0, 0, 1));
  s.front.setAmbient(glm::vec4(0, 0, 0, 1));
  s.front.setDiffuse(glm::vec4(1));
  std::vector<std::size_t> enabled;
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    s.lights[i].setDiffuse(glm::vec4(0.0001f * float(i + 1), 0.005f, 0.0f, 1));
    s.lights[i].setEnabled(i % 3 != 2);
    if (i % 3 != 2) enabled.push_back(i);
  }
  ASSERT_GT(enabled.size(), 64u);
  const ShadeBreakdown b = explainShade(s, glm::vec3(0), glm::vec3(0, 0, 1));
  ASSERT_EQ(b.front.lights.size(), enabled.size());
  float red = 0.0f;
  for (std::size_t k = 0; k < enabled.size(); ++k) {
    EXPECT_EQ(b.front.lights[k].index, enabled[k]);
    EXPECT_FLOAT_EQ(b.front.lights[k].diffuse.r, 0.0001f * float(enabled[k] + 1));
    red += 0.0001f * float(enabled[k] + 1);
  }
  EXPECT_NEAR(b.front.colors.primary.r, std::min(red, 1.0f), 1e-4f);
  EXPECT_NEAR(b.front.colors.primary.g, 0.005f * float(enabled.size()), 1e-4f);
  // shade() takes the same path: the same colours.
  EXPECT_EQ(shade(s, glm::vec3(0), glm::vec3(0, 0, 1)).front.primary, b.front.colors.primary);
}

// A state that exercises every branch of the kernel, and random inputs for it.
struct BatchCase {
  LightingState state;
  static constexpr std::size_t n = 37;  // not a multiple of any lane width
  std::vector<float> in[10];

  BatchCase() {
    LightingState& s = state;
    s.model.twoSide = true;
    s.model.localViewer = true;
    s.model.colorControl = ColorControl::SeparateSpecularColor;
    s.colorMaterial = {true, Face::Front, ColorMaterialMode::Diffuse};
    s.front.setSpecular(glm::vec4(0.7f));
    s.front.setShininess(20.0f);
    s.back.setDiffuse(glm::vec4(0.1f, 0.9f, 0.4f, 1));
    s.lights[0].setEnabled(true);
    s.lights[1].setEnabled(true);
    s.lights[1].setPosition(glm::vec4(1, 2, 0, 1));
    s.lights[1].setDiffuse(glm::vec4(0.5f, 0.2f, 0.9f, 1));
    s.lights[1].setSpecular(glm::vec4(1));
    s.lights[1].setSpotCutoff(60.0f);
    s.lights[1].setSpotDirection(glm::vec3(0, -1, -1));
    s.lights[1].setLinearAttenuation(0.2f);
    // Directional: oblique (its x −0: the half vector's x + 0 gives +0), and one with a spot
    // (its attenuation stays 1, its spot does not).
    s.lights[2].setEnabled(true);
    s.lights[2].setPosition(glm::vec4(-0.0f, 0.6f, 0.3f, 0));
    s.lights[2].setSpecular(glm::vec4(0.8f, 0.9f, 1, 1));
    s.lights[3].setEnabled(true);
    s.lights[3].setPosition(glm::vec4(0.5f, -0.4f, 1, 0));
    s.lights[3].setSpotCutoff(80.0f);
    s.lights[3].setSpotDirection(glm::vec3(-0.5f, 0.4f, -1));
    s.lights[3].setSpotExponent(3.0f);
    s.lights[3].setSpecular(glm::vec4(0.6f));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    for (auto& v : in) v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 6; ++k) in[k][i] = u(rng) * (k < 3 ? 3.0f : 1.0f);
      for (int k = 6; k < 10; ++k) in[k][i] = 0.5f + 0.5f * u(rng);
    }
  }

  // The 16 output planes: front/back primary, front/back secondary, RGBA each.
  std::vector<std::vector<float>> shadeBatch(const ShadePlan* plan = nullptr) const {
    std::vector<std::vector<float>> out(16, std::vector<float>(n));
    shadeInto(state, in, n, out, plan);
    return out;
  }

  // shadeBatch of `state` over the first `count` vertices of ten input planes (`in`: px, py, pz,
  // nx, ny, nz, RGBA) into the 16 planes of `out`.
  static void shadeInto(const LightingState& state, const std::vector<float>* in, std::size_t count,
                        std::vector<std::vector<float>>& out, const ShadePlan* plan = nullptr) {
    const VertexBatch batch{count,        in[0].data(), in[1].data(), in[2].data(),
                            in[3].data(), in[4].data(), in[5].data(), in[6].data(),
                            in[7].data(), in[8].data(), in[9].data()};
    auto planes = [&](int k) {
      return ColorPlanes{out[k].data(), out[k + 1].data(), out[k + 2].data(), out[k + 3].data()};
    };
    const ShadedBatch planesOut{planes(0), planes(4), planes(8), planes(12)};
    if (plan != nullptr) {
      lightlab::shadeBatch(state, *plan, batch, planesOut);
    } else {
      lightlab::shadeBatch(state, batch, planesOut);
    }
  }
};

// A ShadePlan (the per-pixel rasterizer's constants, once per state) gives the bits of
// shadeBatch without one: every branch of BatchCase, lights past the 64 prepared ones with
// fractional spot exponents and shininess, and a plan rebuilt after the state changed.
TEST(Shade, APlanGivesTheBitsOfShadeBatchWithoutOne) {
  BatchCase b;
  EXPECT_EQ(b.shadeBatch(), b.shadeBatch(std::make_unique<ShadePlan>(b.state).get()));

  BatchCase many;
  LightingState& s = many.state;
  s = LightingState(100);
  s.model.twoSide = true;
  s.front.setSpecular(glm::vec4(0.5f));
  s.front.setShininess(12.5f);
  s.back.setShininess(3.0f);
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    Light& l = s.lights[i];
    l.setEnabled(i % 4 != 1);
    l.setPosition(i % 3 == 0 ? glm::vec4(0.3f, 1, 0.5f, 0)
                             : glm::vec4(float(i % 7) - 3.0f, 2, 1, 0.5f + float(i % 2)));
    l.setDiffuse(glm::vec4(0.004f * float(i % 5), 0.003f, 0.002f * float(i % 3), 1));
    l.setSpecular(glm::vec4(0.01f));
    if (i % 5 == 0) {
      l.setSpotCutoff(70.0f);
      l.setSpotExponent(2.5f + float(i % 3));
      l.setSpotDirection(glm::vec3(0, -1, -0.5f));
    }
    l.setQuadraticAttenuation(0.01f * float(i % 4));
  }
  ShadePlan plan(s);
  ASSERT_GT(plan.lights.size(), 64u);
  const auto expected = many.shadeBatch();
  EXPECT_EQ(expected, many.shadeBatch(&plan));
  // A change the plan does not know of shows (plans hold copies), and rebuilding catches up.
  s.lights[0].setDiffuse(glm::vec4(1, 0, 0, 1));
  const auto changed = many.shadeBatch();
  ASSERT_NE(changed, expected);
  EXPECT_EQ(many.shadeBatch(&plan), expected);
  plan.rebuild(s);
  EXPECT_EQ(many.shadeBatch(&plan), changed);
}

// A light's terms are its products with the material (a_cm·a_cli, d_cm·d_cli, s_cm·s_cli, as
// Mesa's light products) times the vertex's factors, each rounded as written: the order of the
// products shows in the bits (the test first checks these inputs tell the two orders apart).
TEST(Shade, TermsAreTheLightProductsTimesTheFactors) {
  LightingState s;
  s.front.setAmbient(glm::vec4(0.37f, 0.61f, 0.29f, 1));
  s.front.setDiffuse(glm::vec4(0.83f, 0.47f, 0.71f, 1));
  s.front.setSpecular(glm::vec4(0.53f, 0.91f, 0.67f, 1));
  s.front.setShininess(7.0f);
  Light& l = s.lights[0];
  l.setEnabled(true);
  l.setPosition(glm::vec4(0.7f, 1.3f, 0.4f, 1));
  l.setAmbient(glm::vec4(0.73f, 0.19f, 0.43f, 1));
  l.setDiffuse(glm::vec4(0.31f, 0.87f, 0.59f, 1));
  l.setSpecular(glm::vec4(0.97f, 0.23f, 0.79f, 1));
  l.setLinearAttenuation(0.37f);
  l.setSpotDirection(glm::vec3(-0.3f, -1, -0.6f));
  l.setSpotCutoff(70.0f);
  l.setSpotExponent(3.0f);
  // Colour material off, then tracking every material colour of the front with the colour the
  // material has: the plan's products and those formed per vertex must agree.
  for (const bool tracked : {false, true}) {
    s.colorMaterial = {tracked, Face::Front, ColorMaterialMode::AmbientAndDiffuse};
    const glm::vec4 color = s.front.diffuse();
    if (tracked) s.front.setAmbient(color);
    const ShadeBreakdown b =
        explainShade(s, glm::vec3(0.1f, -0.2f, -2), glm::vec3(0.3f, 0.8f, 0.52f), color);
    ASSERT_EQ(b.front.lights.size(), 1u);
    const LightContribution& c = b.front.lights[0];
    ASSERT_GT(c.spot, 0.0f);
    ASSERT_GT(c.nDotL, 0.0f);
    ASSERT_GT(c.specularFactor, 0.0f);
    const float scale = c.attenuation * c.spot;
    const glm::vec3 ma(s.front.ambient()), md(s.front.diffuse()), ms(s.front.specular());
    const glm::vec3 la(l.ambient()), ld(l.diffuse()), ls(l.specular());
    const glm::vec3 ambient = scale * (ma * la);
    const glm::vec3 diffuse = (scale * c.nDotL) * (md * ld);
    const glm::vec3 specular = (scale * c.specularFactor) * (ms * ls);
    // The other order, the material first scaled by the factor, differs in some channel here.
    ASSERT_TRUE(ambient != (scale * ma) * la || diffuse != ((scale * c.nDotL) * md) * ld ||
                specular != ((scale * c.specularFactor) * ms) * ls);
    EXPECT_EQ(c.ambient, ambient) << tracked;
    EXPECT_EQ(c.diffuse, diffuse) << tracked;
    EXPECT_EQ(c.specular, specular) << tracked;
  }
}

// The colour material's products, formed lane by lane from the vertex colours, are the plan's:
// tracking a colour equal to the material's gives the bits of not tracking it, past the 64
// prepared lights too, with and without a plan.
TEST(Shade, TrackedColoursFormTheProductsThePlanHolds) {
  BatchCase b;
  LightingState& s = b.state;
  s = LightingState(70);
  s.model.twoSide = true;
  s.model.colorControl = ColorControl::SeparateSpecularColor;
  s.front.setAmbient(glm::vec4(0.37f, 0.61f, 0.29f, 1));
  s.front.setSpecular(glm::vec4(0.53f, 0.91f, 0.67f, 1));
  s.front.setShininess(9.0f);
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    Light& l = s.lights[i];
    l.setEnabled(true);
    l.setPosition(glm::vec4(float(i % 5) - 2.0f, 1.5f, 0.5f, float(i % 2)));
    l.setAmbient(glm::vec4(0.011f * float(i % 7), 0.007f, 0.013f, 1));
    l.setDiffuse(glm::vec4(0.017f, 0.009f * float(i % 3), 0.019f, 1));
    l.setSpecular(glm::vec4(0.023f, 0.029f, 0.003f * float(i % 4), 1));
  }
  const ColorMaterialMode modes[] = {ColorMaterialMode::Ambient, ColorMaterialMode::Specular,
                                     ColorMaterialMode::AmbientAndDiffuse};
  for (const ColorMaterialMode mode : modes) {
    // The vertex colours: the material's colours that the mode tracks (AmbientAndDiffuse: the
    // front's ambient set to its diffuse).
    s.front.setDiffuse(glm::vec4(0.83f, 0.47f, 0.71f, 1));
    if (mode == ColorMaterialMode::AmbientAndDiffuse) s.front.setAmbient(s.front.diffuse());
    const glm::vec4 tracked =
        mode == ColorMaterialMode::Specular ? s.front.specular() : s.front.ambient();
    for (std::size_t i = 0; i < b.n; ++i) {
      for (int k = 0; k < 4; ++k) b.in[6 + k][i] = tracked[k];
    }
    s.colorMaterial = {false, Face::Front, mode};
    const auto expected = b.shadeBatch();
    s.colorMaterial.enabled = true;
    EXPECT_EQ(b.shadeBatch(), expected) << int(mode);
    const ShadePlan plan(s);
    EXPECT_EQ(b.shadeBatch(&plan), expected) << int(mode);
  }
}

// Every entry point forms a tracked side's products from the vertex colour, whichever side the
// colour material tracks: explainShade gives shade()'s bits, and the shares combine to its
// colours (up to the sum's order), for a vertex colour unlike either material. (A side whose
// fixed products were used although tracked would be off by far more.)
TEST(Shade, EveryEntryPointTracksTheVertexColour) {
  LightingState s;
  s.model.twoSide = true;
  s.front.setAmbient(glm::vec4(0.2f, 0.3f, 0.1f, 1));
  s.front.setDiffuse(glm::vec4(0.3f, 0.2f, 0.4f, 1));
  s.front.setSpecular(glm::vec4(0.4f, 0.4f, 0.3f, 1));
  s.front.setShininess(12.0f);
  s.back.setDiffuse(glm::vec4(0.1f, 0.5f, 0.2f, 1));
  s.back.setSpecular(glm::vec4(0.3f, 0.1f, 0.2f, 1));
  s.lights[0].setEnabled(true);  // directional, along +z
  s.lights[1].setEnabled(true);
  s.lights[1].setPosition(glm::vec4(0.5f, -2.0f, 1.0f, 1));
  s.lights[1].setDiffuse(glm::vec4(0.6f, 0.7f, 0.5f, 1));
  s.lights[1].setSpecular(glm::vec4(0.8f, 0.6f, 0.9f, 1));
  s.lights[1].setLinearAttenuation(0.3f);
  const glm::vec4 color(0.9f, 0.05f, 0.6f, 1.0f);
  const glm::vec3 p(0.2f, -0.4f, -2.0f);
  const ColorMaterialMode modes[] = {ColorMaterialMode::AmbientAndDiffuse,
                                     ColorMaterialMode::Specular};
  for (const Face face : {Face::Front, Face::Back, Face::FrontAndBack}) {
    for (const ColorMaterialMode mode : modes) {
      s.colorMaterial = {true, face, mode};
      for (const glm::vec3& n : {glm::vec3(0.1f, -0.6f, 0.79f), glm::vec3(-0.2f, 0.7f, -0.68f)}) {
        const ShadeResult r = shade(s, p, n, color);
        const ShadeBreakdown e = explainShade(s, p, n, color);
        const auto what = ::testing::Message() << int(face) << " " << int(mode) << " n.z " << n.z;
        EXPECT_EQ(e.front.colors.primary, r.front.primary) << what;
        ASSERT_TRUE(e.back.has_value());
        EXPECT_EQ(e.back->colors.primary, r.back.primary) << what;
        for (const Face side : {Face::Front, Face::Back}) {
          const SideColors c = combineShares(shadeShares(s, p, n, color, side, false), {}, false);
          const SideColors& expected = side == Face::Front ? r.front : r.back;
          for (int k = 0; k < 4; ++k) EXPECT_NEAR(c.primary[k], expected.primary[k], 2e-6f) << what;
        }
      }
    }
  }
}

TEST(Shade, BatchEqualsScalarBitForBit) {
  const BatchCase b;
  const std::vector<std::vector<float>> out = b.shadeBatch();
  for (std::size_t i = 0; i < b.n; ++i) {
    const auto& in = b.in;
    const ShadeResult r =
        shade(b.state, {in[0][i], in[1][i], in[2][i]}, {in[3][i], in[4][i], in[5][i]},
              {in[6][i], in[7][i], in[8][i], in[9][i]});
    const glm::vec4 expected[4] = {r.front.primary, r.back.primary, r.front.secondary,
                                   r.back.secondary};
    for (int p = 0; p < 4; ++p) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(out[std::size_t(4 * p + c)][i], expected[p][c]) << "vertex " << i;
      }
    }
  }
}

// shadeBatchFromViewers: given OpenGL's own viewer (−p̂ under the local viewer, (0, 0, 1) under
// the infinite one) it gives shadeBatch's bits; another viewer moves only the highlights. (Under
// the infinite viewer shadeBatch takes a directional light's half vector from its plan,
// halfInfinite; with viewer planes it is worked out at every vertex.)
TEST(Shade, ViewerPlanesGiveShadeBatchForGLsViewerAndMoveOnlyHighlights) {
  BatchCase b;
  auto withViewers = [&](const ViewerPlanes& viewers) {
    std::vector<std::vector<float>> out(16, std::vector<float>(b.n));
    const VertexBatch batch{b.n,
                            b.in[0].data(),
                            b.in[1].data(),
                            b.in[2].data(),
                            b.in[3].data(),
                            b.in[4].data(),
                            b.in[5].data(),
                            b.in[6].data(),
                            b.in[7].data(),
                            b.in[8].data(),
                            b.in[9].data()};
    auto planes = [&](int k) {
      return ColorPlanes{out[k].data(), out[k + 1].data(), out[k + 2].data(), out[k + 3].data()};
    };
    shadeBatchFromViewers(b.state, batch, viewers, {planes(0), planes(4), planes(8), planes(12)});
    return out;
  };
  std::vector<float> vx(b.n), vy(b.n), vz(b.n);
  for (std::size_t i = 0; i < b.n; ++i) {
    // As the kernel normalizes −p: v·(1/|v|).
    const glm::vec3 p(b.in[0][i], b.in[1][i], b.in[2][i]);
    const float length = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    const glm::vec3 v = -p * (1.0f / length);
    vx[i] = v.x, vy[i] = v.y, vz[i] = v.z;
  }
  EXPECT_EQ(withViewers({vx.data(), vy.data(), vz.data()}), b.shadeBatch());
  EXPECT_EQ(withViewers({}), b.shadeBatch());
  b.state.model.localViewer = false;
  std::fill(vx.begin(), vx.end(), 0.0f);
  std::fill(vy.begin(), vy.end(), 0.0f);
  std::fill(vz.begin(), vz.end(), 1.0f);
  const std::vector<std::vector<float>> infinite = b.shadeBatch();
  EXPECT_EQ(withViewers({vx.data(), vy.data(), vz.data()}), infinite);
  // Another viewer: the same primary colours (no specular in them under separate specular),
  // other highlights (the secondary colours).
  std::fill(vz.begin(), vz.end(), -1.0f);
  const std::vector<std::vector<float>> other = withViewers({vx.data(), vy.data(), vz.data()});
  for (int k = 0; k < 8; ++k) EXPECT_EQ(other[std::size_t(k)], infinite[std::size_t(k)]) << k;
  EXPECT_NE(other[8], infinite[8]);
}

// Every SIMD target this build runs here (AVX-512, AVX2, the portable scalar one) gives the bits
// the portable one gives: the kernel uses only correctly rounded operations, no fused multiply-add.
TEST(Shade, SameBitsOnEveryTarget) {
  BatchCase b;
  // Degenerate normals too: a NaN component (max(n·VP, 0) keeps the NaN, and its channel then
  // clamps to 0, on every target alike) and signed zeros.
  b.in[3][5] = std::numeric_limits<float>::quiet_NaN();
  b.in[4][6] = -0.0f, b.in[3][6] = -0.0f;
  b.in[5][7] = -0.0f;
  const std::vector<std::int64_t> targets = simd::targets();
  ASSERT_FALSE(targets.empty());
  std::vector<std::vector<float>> reference;
  {
    const simd::ForceTarget portable(targets.back());
    reference = b.shadeBatch();
  }
  for (const std::int64_t t : targets) {
    const simd::ForceTarget force(t);
    EXPECT_EQ(simd::chosenTarget(), t);
    EXPECT_EQ(b.shadeBatch(), reference) << simd::targetName(t);
  }
}

// A batch of any count (every tail a vector leaves, on every target) reads its inputs and writes
// its outputs for its vertices only: planes longer than the count keep what was past it, and the
// vertices get the bits that batch of 37 gives them.
TEST(Shade, BatchesWriteNothingPastTheirCount) {
  const BatchCase b;
  const std::vector<std::vector<float>> whole = b.shadeBatch();
  constexpr float kSentinel = 7.0f;
  for (const std::int64_t t : simd::targets()) {
    const simd::ForceTarget force(t);
    for (std::size_t n = 1; n <= BatchCase::n; ++n) {
      std::vector<std::vector<float>> in(10), out(16, std::vector<float>(n + 16, kSentinel));
      for (int k = 0; k < 10; ++k) in[k].assign(b.in[k].begin(), b.in[k].begin() + n);
      BatchCase::shadeInto(b.state, in.data(), n, out);
      std::size_t wrong = 0, overwritten = 0;
      for (int k = 0; k < 16; ++k) {
        for (std::size_t i = 0; i < n; ++i) wrong += out[k][i] != whole[k][i];
        for (std::size_t i = n; i < n + 16; ++i) overwritten += out[k][i] != kSentinel;
      }
      EXPECT_EQ(wrong, 0u) << simd::targetName(t) << ", " << n << " vertices";
      EXPECT_EQ(overwritten, 0u) << simd::targetName(t) << ", " << n << " vertices";
    }
  }
}

// The batch kernel skips a light's powers and half vector where no lane of a batch would use them
// (all outside the spot cone, or all facing away); explainShade computes every term. Groups of 16
// vertices (a whole batch on every target) that are all out of the cone, all facing away, all
// lit, and mixed lanes give the bits explainShade gives.
TEST(Shade, SkippedTermsGiveTheBitsOfTheFullEvaluation) {
  LightingState s;
  s.model.localViewer = true;
  s.front.setSpecular(glm::vec4(0.8f));
  s.front.setShininess(30.0f);
  s.lights[0].setEnabled(true);  // directional, from +z
  s.lights[1].setEnabled(true);  // a narrow spot at (0, 0, 5) looking down −z
  s.lights[1].setPosition(glm::vec4(0, 0, 5, 1));
  s.lights[1].setSpotDirection(glm::vec3(0, 0, -1));
  s.lights[1].setSpotCutoff(10.0f);
  s.lights[1].setSpotExponent(4.0f);
  s.lights[1].setDiffuse(glm::vec4(0.6f, 0.3f, 0.9f, 1));
  s.lights[1].setSpecular(glm::vec4(1));
  constexpr std::size_t kGroup = 16, n = 4 * kGroup;
  std::vector<float> in[6];
  for (auto& v : in) v.resize(n);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t group = i / kGroup;
    // Group 0: far off the spot's axis and facing −z (away from both lights). Group 1: on the
    // axis, facing +z. Group 2: on the axis, facing away. Group 3: every other vertex on the axis,
    // any normal.
    const bool onAxis = group == 1 || group == 2 || (group == 3 && i % 2 == 0);
    const glm::vec3 p = onAxis ? glm::vec3(0.1f * u(rng), 0.1f * u(rng), 0.5f * u(rng))
                               : glm::vec3(4.0f + u(rng), 4.0f * u(rng), 2.0f * u(rng));
    glm::vec3 nrm(0.3f * u(rng), 0.3f * u(rng), 1.0f);
    if (group == 0 || group == 2) nrm.z = -1.0f;
    if (group == 3) nrm = glm::vec3(u(rng), u(rng), u(rng));
    const float values[6] = {p.x, p.y, p.z, nrm.x, nrm.y, nrm.z};
    for (int k = 0; k < 6; ++k) in[k][i] = values[k];
  }
  std::vector<float> out[4];
  for (auto& v : out) v.resize(n);
  const VertexBatch batch{
      n,       in[0].data(), in[1].data(), in[2].data(), in[3].data(), in[4].data(), in[5].data(),
      nullptr, nullptr,      nullptr,      nullptr};
  shadeBatch(s, batch, {{out[0].data(), out[1].data(), out[2].data(), out[3].data()}, {}, {}, {}});
  int lit = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const ShadeBreakdown b =
        explainShade(s, {in[0][i], in[1][i], in[2][i]}, {in[3][i], in[4][i], in[5][i]});
    for (int c = 0; c < 4; ++c) EXPECT_EQ(out[c][i], b.front.colors.primary[c]) << "vertex " << i;
    lit += b.front.lights[1].spot > 0.0f && b.front.lights[1].specularFactor > 0.0f;
  }
  EXPECT_GT(lit, 0);  // the spot's specular term did show somewhere
}

TEST(Shade, DegenerateInputsNeverGiveNaN) {
  LightingState s = specularOnly(glm::vec4(0, 0, 0, 1), 10.0f);  // light at the vertex
  s.model.localViewer = true;
  const glm::vec4 c = shade(s, glm::vec3(0), glm::vec3(0)).front.primary;  // eye there too
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(std::isnan(c[i]));
}

TEST(Normals, InverseTransposeUnderNonUniformScale) {
  // Scale x by 2: a 45° normal in the xy plane tilts towards y (the surface got flatter).
  const glm::mat4 m = glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1));
  const NormalTransform t = makeNormalTransform(m, false, false);
  const glm::vec3 n = transformNormal(t, glm::normalize(glm::vec3(1, 1, 0)));
  EXPECT_NEAR(n.x, 0.5f * std::sqrt(0.5f), kEps);
  EXPECT_NEAR(n.y, std::sqrt(0.5f), kEps);
}

TEST(Normals, RescaleUndoesUniformScaleAndNormalizeMakesUnit) {
  const glm::mat4 m = glm::rotate(glm::scale(glm::mat4(1.0f), glm::vec3(3)), 0.7f,
                                  glm::normalize(glm::vec3(1, 2, 3)));
  const glm::vec3 nObject = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
  EXPECT_NEAR(glm::length(transformNormal(makeNormalTransform(m, false, false), nObject)),
              1.0f / 3.0f, 1e-6f);
  EXPECT_NEAR(glm::length(transformNormal(makeNormalTransform(m, false, true), nObject)), 1.0f,
              1e-6f);
  const glm::mat4 skew = glm::scale(glm::mat4(1.0f), glm::vec3(1, 2, 5));
  EXPECT_NEAR(glm::length(transformNormal(makeNormalTransform(skew, true, false), nObject)), 1.0f,
              1e-6f);
  EXPECT_EQ(transformNormal(makeNormalTransform(m, true, false), glm::vec3(0)), glm::vec3(0));
}

TEST(Placement, EyeWorldAndObjectSpaces) {
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0));
  Light l;
  placeLight(l, glm::vec4(0, 0, 0, 1), glm::vec3(0, 0, -1), LightSpace::Eye, view, model);
  EXPECT_EQ(l.position(), glm::vec4(0, 0, 0, 1));  // moves with the eye
  placeLight(l, glm::vec4(0, 0, 0, 1), glm::vec3(0, 0, -1), LightSpace::World, view, model);
  EXPECT_EQ(l.position(), glm::vec4(0, 0, -5, 1));  // the world origin, 5 in front of the eye
  placeLight(l, glm::vec4(0, 0, 0, 1), glm::vec3(1, 0, 0), LightSpace::Object, view, model);
  EXPECT_EQ(l.position(), glm::vec4(1, 0, -5, 1));  // rides with the object
  EXPECT_EQ(l.spotDirection(), glm::vec3(1, 0, 0));
  // Directions (w = 0) ignore the translation.
  placeLight(l, glm::vec4(0, 1, 0, 0), glm::vec3(0, 0, -1), LightSpace::Object, view, model);
  EXPECT_EQ(l.position(), glm::vec4(0, 1, 0, 0));
}

}  // namespace
}  // namespace lightlab
