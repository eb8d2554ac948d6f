// OpenGL's defaults, and the validation of every parameter (GL_INVALID_VALUE as an error that
// names the parameter, the value and the valid range, leaving the object unchanged).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "lightlab/lighting/errors.h"
#include "lightlab/lighting/lighting_state.h"

namespace lightlab {
namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

TEST(Defaults, MaterialIsOpenGLs) {
  const Material m;
  EXPECT_EQ(m.ambient(), glm::vec4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_EQ(m.diffuse(), glm::vec4(0.8f, 0.8f, 0.8f, 1));
  EXPECT_EQ(m.specular(), glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(m.emission(), glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(m.shininess(), 0.0f);
}

TEST(Defaults, LightZeroIsWhiteAndTheOthersBlack) {
  const Light l0 = Light::makeDefault(0);
  EXPECT_EQ(l0.diffuse(), glm::vec4(1));
  EXPECT_EQ(l0.specular(), glm::vec4(1));
  for (int i = 1; i < 8; ++i) {
    const Light l = Light::makeDefault(i);
    EXPECT_EQ(l.diffuse(), glm::vec4(0, 0, 0, 1)) << i;
    EXPECT_EQ(l.specular(), glm::vec4(0, 0, 0, 1)) << i;
  }
  for (int i = 0; i < 8; ++i) {
    const Light l = Light::makeDefault(i);
    EXPECT_EQ(l.ambient(), glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(l.position(), glm::vec4(0, 0, 1, 0));
    EXPECT_EQ(l.spotDirection(), glm::vec3(0, 0, -1));
    EXPECT_EQ(l.spotExponent(), 0.0f);
    EXPECT_EQ(l.spotCutoff(), 180.0f);
    EXPECT_FALSE(l.isSpot());
    EXPECT_TRUE(l.isDirectional());
    EXPECT_EQ(l.constantAttenuation(), 1.0f);
    EXPECT_EQ(l.linearAttenuation(), 0.0f);
    EXPECT_EQ(l.quadraticAttenuation(), 0.0f);
    EXPECT_FALSE(l.enabled());
  }
}

TEST(Defaults, LightModelAndColorMaterial) {
  const LightingState s;
  EXPECT_EQ(s.lights.size(), 8u);  // GL_MAX_LIGHTS
  EXPECT_EQ(s.model.ambient(), glm::vec4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_FALSE(s.model.localViewer);
  EXPECT_FALSE(s.model.twoSide);
  EXPECT_EQ(s.model.colorControl, ColorControl::SingleColor);
  EXPECT_FALSE(s.colorMaterial.enabled);
  EXPECT_EQ(s.colorMaterial.face, Face::FrontAndBack);
  EXPECT_EQ(s.colorMaterial.mode, ColorMaterialMode::AmbientAndDiffuse);
  EXPECT_EQ(s.front, Material());
  EXPECT_EQ(s.back, Material());
  EXPECT_EQ(LightingState(32).lights.size(), 32u);
}

// Runs `set` on a copy of `object`, expects a ParameterError with `message`, and checks the
// object was left as it was.
template <class T, class F>
void expectRejected(const T& object, F set, const std::string& message) {
  T copy = object;
  try {
    set(copy);
    ADD_FAILURE() << "accepted; expected: " << message;
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
  EXPECT_EQ(copy, object) << "state changed by a rejected value: " << message;
}

TEST(Validation, Shininess) {
  const Material m;
  expectRejected(
      m, [](Material& x) { x.setShininess(-0.5f); },
      "GL_SHININESS = -0.5 is invalid: expected [0, 128]");
  expectRejected(
      m, [](Material& x) { x.setShininess(128.5f); },
      "GL_SHININESS = 128.5 is invalid: expected [0, 128]");
  expectRejected(
      m, [](Material& x) { x.setShininess(kNaN); },
      "GL_SHININESS = nan is invalid: expected [0, 128]");
  Material ok;
  ok.setShininess(0.0f);
  ok.setShininess(128.0f);
  EXPECT_EQ(ok.shininess(), 128.0f);
}

TEST(Validation, MaterialColorsMustBeFinite) {
  const Material m;
  expectRejected(
      m,
      [](Material& x) {
        x.setAmbient({kNaN, 0, 0, 1});
      },
      "GL_AMBIENT = (nan, 0, 0, 1) is invalid: expected finite values");
  expectRejected(
      m,
      [](Material& x) {
        x.setDiffuse({0, kInf, 0, 1});
      },
      "GL_DIFFUSE = (0, inf, 0, 1) is invalid: expected finite values");
  expectRejected(
      m,
      [](Material& x) {
        x.setSpecular({0, 0, -kInf, 1});
      },
      "GL_SPECULAR = (0, 0, -inf, 1) is invalid: expected finite values");
  expectRejected(
      m,
      [](Material& x) {
        x.setEmission({0, 0, 0, kNaN});
      },
      "GL_EMISSION = (0, 0, 0, nan) is invalid: expected finite values");
  expectRejected(
      m,
      [](Material& x) {
        x.setAmbientAndDiffuse({kNaN, 0, 0, 1});
      },
      "GL_AMBIENT_AND_DIFFUSE = (nan, 0, 0, 1) is invalid: expected finite values");
  Material ok;  // negative and > 1 colours are legal
  ok.setDiffuse({-1, 2, 0.5f, 1});
  EXPECT_EQ(ok.diffuse(), glm::vec4(-1, 2, 0.5f, 1));
}

TEST(Validation, SpotCutoff) {
  const Light l;
  for (float bad : {-1.0f, 90.5f, 95.0f, 179.0f, 181.0f, kNaN}) {
    expectRejected(
        l, [bad](Light& x) { x.setSpotCutoff(bad); },
        "GL_SPOT_CUTOFF = " + fmt::format("{}", bad) + " is invalid: expected [0, 90] or 180");
  }
  Light ok;
  ok.setSpotCutoff(0.0f);
  ok.setSpotCutoff(90.0f);
  EXPECT_NEAR(ok.cosSpotCutoff(), 0.0f, 1e-7f);
  ok.setSpotCutoff(180.0f);
  EXPECT_FALSE(ok.isSpot());
}

TEST(Validation, SpotExponentAndAttenuation) {
  const Light l;
  expectRejected(
      l, [](Light& x) { x.setSpotExponent(129.0f); },
      "GL_SPOT_EXPONENT = 129 is invalid: expected [0, 128]");
  expectRejected(
      l, [](Light& x) { x.setSpotExponent(-1.0f); },
      "GL_SPOT_EXPONENT = -1 is invalid: expected [0, 128]");
  expectRejected(
      l, [](Light& x) { x.setConstantAttenuation(-0.25f); },
      "GL_CONSTANT_ATTENUATION = -0.25 is invalid: expected [0, +inf) (finite)");
  expectRejected(
      l, [](Light& x) { x.setLinearAttenuation(kInf); },
      "GL_LINEAR_ATTENUATION = inf is invalid: expected [0, +inf) (finite)");
  expectRejected(
      l, [](Light& x) { x.setQuadraticAttenuation(kNaN); },
      "GL_QUADRATIC_ATTENUATION = nan is invalid: expected [0, +inf) (finite)");
}

TEST(Validation, LightVectorsAndColors) {
  const Light l;
  expectRejected(
      l,
      [](Light& x) {
        x.setPosition({0, kNaN, 0, 1});
      },
      "GL_POSITION = (0, nan, 0, 1) is invalid: expected finite values");
  expectRejected(
      l,
      [](Light& x) {
        x.setSpotDirection({kInf, 0, 0});
      },
      "GL_SPOT_DIRECTION = (inf, 0, 0) is invalid: expected finite values");
  expectRejected(
      l,
      [](Light& x) {
        x.setAmbient({kNaN, 0, 0, 1});
      },
      "GL_AMBIENT = (nan, 0, 0, 1) is invalid: expected finite values");
  expectRejected(
      l,
      [](Light& x) {
        x.setDiffuse({kNaN, 0, 0, 1});
      },
      "GL_DIFFUSE = (nan, 0, 0, 1) is invalid: expected finite values");
  expectRejected(
      l,
      [](Light& x) {
        x.setSpecular({kNaN, 0, 0, 1});
      },
      "GL_SPECULAR = (nan, 0, 0, 1) is invalid: expected finite values");
  glm::mat4 huge(1.0f);
  huge[0][0] = 3e38f;
  expectRejected(
      l,
      [&](Light& x) {
        x.setPosition({10, 0, 0, 1}, huge);
      },
      "GL_POSITION (after the modelview) = (inf, 0, 0, 1) is invalid: expected "
      "finite values");
}

TEST(Validation, LightModelAmbient) {
  const LightModel m;
  expectRejected(
      m,
      [](LightModel& x) {
        x.setAmbient({kNaN, 0, 0, 1});
      },
      "GL_LIGHT_MODEL_AMBIENT = (nan, 0, 0, 1) is invalid: expected finite values");
}

TEST(Validation, ErrorCarriesItsParts) {
  try {
    Light().setSpotCutoff(100.0f);
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "GL_SPOT_CUTOFF");
    EXPECT_EQ(e.value(), "100");
    EXPECT_EQ(e.validRange(), "[0, 90] or 180");
  }
}

}  // namespace
}  // namespace lightlab
