// Shadows' one new factor: a light's visibility (LightVisibility, VertexBatch::visibility), and
// the shares that let a renderer apply it per fragment to colours lit per vertex (shadeShares).
#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <stdexcept>
#include <vector>

#include "lightlab/lighting/shade.h"

namespace lightlab {
namespace {

// Two lights that each add ambient, diffuse and specular terms, a spot among them.
LightingState twoLights(ColorControl control = ColorControl::SingleColor) {
  LightingState s;
  s.model.colorControl = control;
  s.model.localViewer = true;
  s.front.setSpecular(glm::vec4(0.6f));
  s.front.setShininess(16.0f);
  s.front.setEmission(glm::vec4(0.05f, 0.0f, 0.1f, 1.0f));
  s.lights[0].setEnabled(true);
  s.lights[0].setAmbient(glm::vec4(0.1f, 0.2f, 0.05f, 1));
  s.lights[0].setDiffuse(glm::vec4(0.3f, 0.25f, 0.2f, 1));
  s.lights[0].setSpecular(glm::vec4(0.3f));
  s.lights[1].setEnabled(true);
  s.lights[1].setPosition(glm::vec4(1, 2, 3, 1));
  s.lights[1].setAmbient(glm::vec4(0.2f, 0.1f, 0.1f, 1));
  s.lights[1].setDiffuse(glm::vec4(0.4f, 0.3f, 0.5f, 1));
  s.lights[1].setSpecular(glm::vec4(0.5f));
  s.lights[1].setSpotCutoff(70.0f);
  s.lights[1].setSpotDirection(glm::vec3(-1, -2, -3));
  s.lights[1].setQuadraticAttenuation(0.05f);
  return s;
}

const glm::vec3 kP(0.2f, -0.1f, -0.5f);
const glm::vec3 kN(0.1f, 0.2f, 1.0f);

TEST(Visibility, OneChangesNoBit) {
  for (const ColorControl control :
       {ColorControl::SingleColor, ColorControl::SeparateSpecularColor}) {
    const LightingState s = twoLights(control);
    const float ones[] = {1.0f, 1.0f};
    for (const bool ambientToo : {false, true}) {
      const ShadeResult a = shade(s, kP, kN);
      const ShadeResult b =
          shade(s, kP, kN, kDefaultVertexColor, LightingVariant::OpenGL, {ones, ambientToo});
      EXPECT_EQ(a.front.primary, b.front.primary);
      EXPECT_EQ(a.front.secondary, b.front.secondary);
    }
  }
}

TEST(Visibility, ZeroRemovesTheLightsDiffuseAndSpecularButNotItsAmbient) {
  const LightingState s = twoLights();
  LightingState dark = s;  // light 1 with black diffuse and specular: its ambient stays
  dark.lights[1].setDiffuse(glm::vec4(0, 0, 0, 1));
  dark.lights[1].setSpecular(glm::vec4(0, 0, 0, 1));
  const float vis[] = {1.0f, 0.0f};
  const ShadeResult shadowed =
      shade(s, kP, kN, kDefaultVertexColor, LightingVariant::OpenGL, {vis});
  EXPECT_EQ(shadowed.front.primary, shade(dark, kP, kN).front.primary);
  EXPECT_NE(shadowed.front.primary, shade(s, kP, kN).front.primary);
}

TEST(Visibility, ScalesAmbientTooOnRequest) {
  const LightingState s = twoLights();
  LightingState off = s;  // no light at all: emission and global ambient
  off.lights[0].setEnabled(false);
  off.lights[1].setEnabled(false);
  const float zeros[] = {0.0f, 0.0f};
  const ShadeResult r =
      shade(s, kP, kN, kDefaultVertexColor, LightingVariant::OpenGL, {zeros, true});
  EXPECT_EQ(r.front.primary, shade(off, kP, kN).front.primary);
}

TEST(Visibility, ExplainShowsTheFactorAndTheScaledTerms) {
  const LightingState s = twoLights();
  const float vis[] = {0.25f};  // light 1 unlisted: visible
  const ShadeBreakdown full = explainShade(s, kP, kN);
  const ShadeBreakdown b =
      explainShade(s, kP, kN, kDefaultVertexColor, LightingVariant::OpenGL, {vis});
  ASSERT_EQ(b.front.lights.size(), 2u);
  EXPECT_EQ(b.front.lights[0].visibility, 0.25f);
  EXPECT_EQ(b.front.lights[1].visibility, 1.0f);
  EXPECT_EQ(b.front.lights[0].diffuse, 0.25f * full.front.lights[0].diffuse);
  EXPECT_EQ(b.front.lights[0].specular, 0.25f * full.front.lights[0].specular);
  EXPECT_EQ(b.front.lights[0].ambient, full.front.lights[0].ambient);
  EXPECT_EQ(b.front.lights[1].diffuse, full.front.lights[1].diffuse);
  // shade() runs the same code.
  EXPECT_EQ(shade(s, kP, kN, kDefaultVertexColor, LightingVariant::OpenGL, {vis}).front.primary,
            b.front.colors.primary);
}

// Random points, normals and visibilities, not a multiple of any lane width.
struct Points {
  static constexpr std::size_t n = 29;
  std::vector<float> in[6];
  std::vector<float> vis[2];
  Points() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1, 1);
    for (auto& v : in) v.resize(n);
    for (auto& v : vis) v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 6; ++k) in[k][i] = u(rng);
      in[5][i] += 1.5f;  // mostly facing the lights
      vis[0][i] = 0.5f + 0.5f * u(rng);
      vis[1][i] = i % 3 == 0 ? 0.0f : 0.5f + 0.5f * u(rng);
    }
  }
  glm::vec3 p(std::size_t i) const { return {in[0][i], in[1][i], in[2][i] - 2.0f}; }
  glm::vec3 normal(std::size_t i) const { return {in[3][i], in[4][i], in[5][i]}; }
};

TEST(Visibility, BatchPlanesEqualTheScalarFactorBitForBit) {
  const LightingState s = twoLights(ColorControl::SeparateSpecularColor);
  const Points pts;
  std::vector<float> pz(pts.n);
  for (std::size_t i = 0; i < pts.n; ++i) pz[i] = pts.p(i).z;
  const float* planes[8] = {pts.vis[0].data(), pts.vis[1].data()};  // lights 2..7: null
  VertexBatch batch{pts.n,           pts.in[0].data(), pts.in[1].data(),
                    pz.data(),       pts.in[3].data(), pts.in[4].data(),
                    pts.in[5].data()};
  batch.visibility = planes;
  std::vector<float> out[8];
  for (auto& v : out) v.resize(pts.n);
  shadeBatch(s, batch,
             {{out[0].data(), out[1].data(), out[2].data(), out[3].data()},
              {},
              {out[4].data(), out[5].data(), out[6].data(), out[7].data()},
              {}});
  for (std::size_t i = 0; i < pts.n; ++i) {
    const float vis[] = {pts.vis[0][i], pts.vis[1][i]};
    const ShadeResult r =
        shade(s, pts.p(i), pts.normal(i), kDefaultVertexColor, LightingVariant::OpenGL, {vis});
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(out[c][i], r.front.primary[c]) << i;
      EXPECT_EQ(out[4 + c][i], r.front.secondary[c]) << i;
    }
  }
}

// Combined shares give shade()'s colour (to float rounding) for any visibility, both colour
// controls, with and without the ambient scaled, on both sides under two-sided lighting.
TEST(Shares, CombineToTheShadowedColour) {
  const Points pts;
  for (const ColorControl control :
       {ColorControl::SingleColor, ColorControl::SeparateSpecularColor}) {
    LightingState s = twoLights(control);
    s.model.twoSide = true;
    s.back.setDiffuse(glm::vec4(0.9f, 0.1f, 0.2f, 0.5f));
    const bool separate = control == ColorControl::SeparateSpecularColor;
    for (const bool ambientToo : {false, true}) {
      for (std::size_t i = 0; i < pts.n; ++i) {
        const float vis[] = {pts.vis[0][i], pts.vis[1][i]};
        const ShadeResult r = shade(s, pts.p(i), pts.normal(i), kDefaultVertexColor,
                                    LightingVariant::OpenGL, {vis, ambientToo});
        for (const Face side : {Face::Front, Face::Back}) {
          const PointShares sh =
              shadeShares(s, pts.p(i), pts.normal(i), kDefaultVertexColor, side, ambientToo);
          const SideColors c = combineShares(sh, vis, separate);
          const SideColors& expected = side == Face::Front ? r.front : r.back;
          for (int k = 0; k < 4; ++k) {
            EXPECT_NEAR(c.primary[k], expected.primary[k], 2e-6f) << i;
            EXPECT_NEAR(c.secondary[k], expected.secondary[k], 2e-6f) << i;
          }
        }
      }
    }
  }
}

TEST(Shares, BatchEqualsPointBitForBit) {
  const LightingState s = twoLights(ColorControl::SeparateSpecularColor);
  const Points pts;
  std::vector<float> pz(pts.n);
  for (std::size_t i = 0; i < pts.n; ++i) pz[i] = pts.p(i).z;
  const VertexBatch batch{pts.n,           pts.in[0].data(), pts.in[1].data(),
                          pz.data(),       pts.in[3].data(), pts.in[4].data(),
                          pts.in[5].data()};
  const std::size_t lights = s.lights.size();
  std::vector<std::vector<float>> planes(4 + 6 * lights, std::vector<float>(pts.n, -7.0f));
  std::vector<float*> light(3 * lights, nullptr), secondary(3 * lights, nullptr);
  for (std::size_t k = 0; k < 3 * lights; ++k) {
    light[k] = planes[4 + k].data();
    secondary[k] = planes[4 + 3 * lights + k].data();
  }
  shadeShares(
      s, batch, Face::Front, false,
      {{planes[0].data(), planes[1].data(), planes[2].data(), planes[3].data()}, light, secondary});
  for (std::size_t i = 0; i < pts.n; ++i) {
    const PointShares sh =
        shadeShares(s, pts.p(i), pts.normal(i), kDefaultVertexColor, Face::Front, false);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(planes[std::size_t(c)][i], sh.base[c]);
    for (std::size_t l = 0; l < 2; ++l) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(light[3 * l + c][i], sh.light[l][c]);
        EXPECT_EQ(secondary[3 * l + c][i], sh.lightSecondary[l][c]);
      }
    }
    EXPECT_EQ(light[3 * 2][i], -7.0f);  // a disabled light's planes are not written
  }
}

TEST(Shares, RefuseTooFewPlanes) {
  const LightingState s = twoLights();
  float x = 0, y = 0, z = 0;
  const VertexBatch batch{1, &x, &y, &z, &x, &y, &z};
  std::vector<float*> three(3, &x);
  EXPECT_THROW(shadeShares(s, batch, Face::Front, false, {{&x, &y, &z, &x}, three, {}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace lightlab
