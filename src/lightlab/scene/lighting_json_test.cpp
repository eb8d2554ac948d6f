#include "lightlab/scene/lighting_json.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace lightlab {
namespace {

const std::filesystem::path kExamples = LIGHTLAB_EXAMPLES_DIR;

LightingDocument load(std::string_view text) {
  return loadLightingState(text, "scene.json");
}

// The message of the InputError that loading `text` throws.
std::string errorOf(std::string_view text) {
  try {
    load(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

void expectNear(const glm::vec4& a, const glm::vec4& b, float eps = 1e-6f) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], eps) << "component " << i;
}
void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-6f) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], eps) << "component " << i;
}

TEST(LightingJson, EmptyDocumentHasOpenGLDefaults) {
  const LightingDocument doc = load("{}");
  EXPECT_EQ(doc.variant, LightingVariant::OpenGL);
  EXPECT_TRUE(doc.queries.empty());
  const LightingState& s = doc.state;
  ASSERT_EQ(s.lights.size(), 8u);  // GL_MAX_LIGHTS is at least 8
  // GL 2.1 Table 2.10: light 0 white, the rest black; all disabled; at (0,0,1,0); no spot.
  EXPECT_EQ(s.lights[0].diffuse(), glm::vec4(1.0f));
  EXPECT_EQ(s.lights[0].specular(), glm::vec4(1.0f));
  for (std::size_t i = 0; i < 8; ++i) {
    const Light& l = s.lights[i];
    EXPECT_FALSE(l.enabled());
    EXPECT_EQ(l.ambient(), glm::vec4(0, 0, 0, 1));
    if (i > 0) {
      EXPECT_EQ(l.diffuse(), glm::vec4(0, 0, 0, 1));
    }
    EXPECT_EQ(l.position(), glm::vec4(0, 0, 1, 0));
    EXPECT_EQ(l.spotDirection(), glm::vec3(0, 0, -1));
    EXPECT_EQ(l.spotCutoff(), 180.0f);
    EXPECT_EQ(l.constantAttenuation(), 1.0f);
  }
  EXPECT_EQ(s.front.ambient(), glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
  EXPECT_EQ(s.front.diffuse(), glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  EXPECT_EQ(s.back, s.front);
  EXPECT_EQ(s.model.ambient(), glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
  EXPECT_FALSE(s.model.localViewer);
  EXPECT_FALSE(s.model.twoSide);
  EXPECT_EQ(s.model.colorControl, ColorControl::SingleColor);
  EXPECT_EQ(s.colorMaterial, ColorMaterial{});
  EXPECT_EQ(s, LightingState());
}

TEST(LightingJson, ListedLightsAreEnabledWithTheirOwnDefaults) {
  const LightingDocument doc = load(R"({"lights": [{}, {}, {"enabled": false}]})");
  const auto& lights = doc.state.lights;
  ASSERT_EQ(lights.size(), 8u);
  EXPECT_TRUE(lights[0].enabled());
  EXPECT_EQ(lights[0].diffuse(), glm::vec4(1.0f));  // GL_LIGHT0 stays white
  EXPECT_TRUE(lights[1].enabled());
  EXPECT_EQ(lights[1].diffuse(), glm::vec4(0, 0, 0, 1));  // GL_LIGHT1 stays black
  EXPECT_FALSE(lights[2].enabled());
  EXPECT_FALSE(lights[3].enabled());
}

TEST(LightingJson, MoreThanEightLightsAreKept) {
  std::string text = R"({"lights": [)";
  for (int i = 0; i < 11; ++i) text += i == 0 ? "{}" : ", {}";
  text += "]}";
  const LightingDocument doc = load(text);
  ASSERT_EQ(doc.state.lights.size(), 11u);
  EXPECT_TRUE(doc.state.lights[10].enabled());
}

TEST(LightingJson, EveryKeyIsParsed) {
  const LightingDocument doc = load(R"({
    "variant": "textbook",
    "light_model": {"ambient": [0.1, 0.2, 0.3], "local_viewer": true, "two_side": true,
                    "color_control": "separate_specular_color"},
    "front_material": {"ambient": [0.1, 0.1, 0.1, 0.5], "diffuse": [0.5, 0.6, 0.7, 0.9],
                       "specular": [1, 1, 1, 1], "emission": [0.01, 0.02, 0.03, 1],
                       "shininess": 64},
    "back_material": {"ambient_and_diffuse": [0.3, 0.2, 0.1, 1]},
    "color_material": {"face": "back", "mode": "specular"},
    "lights": [
      {"enabled": false},
      {"position": [1, 2, 3, 1], "ambient": [0.1, 0.1, 0.1, 1], "diffuse": [0.9, 0.8, 0.7],
       "specular": [0.5, 0.5, 0.5, 1], "spot_direction": [0, -1, 0], "spot_exponent": 10,
       "spot_cutoff": 45, "constant_attenuation": 2, "linear_attenuation": 0.5,
       "quadratic_attenuation": 0.25}
    ],
    "points": [
      {"position": [1, 2, -3], "normal": [0, 2, 0], "color": [1, 0, 0, 0.5], "label": "a"},
      {"position": [0, 0, -1], "normal": [0, 0, 1]}
    ]
  })");
  EXPECT_EQ(doc.variant, LightingVariant::Textbook);
  const LightingState& s = doc.state;
  EXPECT_EQ(s.model.ambient(), glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));  // 3 values: alpha 1
  EXPECT_TRUE(s.model.localViewer);
  EXPECT_TRUE(s.model.twoSide);
  EXPECT_EQ(s.model.colorControl, ColorControl::SeparateSpecularColor);

  EXPECT_EQ(s.front.ambient(), glm::vec4(0.1f, 0.1f, 0.1f, 0.5f));
  EXPECT_EQ(s.front.diffuse(), glm::vec4(0.5f, 0.6f, 0.7f, 0.9f));
  EXPECT_EQ(s.front.specular(), glm::vec4(1.0f));
  EXPECT_EQ(s.front.emission(), glm::vec4(0.01f, 0.02f, 0.03f, 1.0f));
  EXPECT_EQ(s.front.shininess(), 64.0f);
  EXPECT_EQ(s.back.ambient(), glm::vec4(0.3f, 0.2f, 0.1f, 1.0f));
  EXPECT_EQ(s.back.diffuse(), glm::vec4(0.3f, 0.2f, 0.1f, 1.0f));
  EXPECT_EQ(s.back.shininess(), 0.0f);  // untouched: OpenGL's default

  EXPECT_TRUE(s.colorMaterial.enabled);  // listed: enabled
  EXPECT_EQ(s.colorMaterial.face, Face::Back);
  EXPECT_EQ(s.colorMaterial.mode, ColorMaterialMode::Specular);

  EXPECT_FALSE(s.lights[0].enabled());
  const Light& l = s.lights[1];
  EXPECT_TRUE(l.enabled());
  EXPECT_EQ(l.position(), glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(l.ambient(), glm::vec4(0.1f, 0.1f, 0.1f, 1.0f));
  EXPECT_EQ(l.diffuse(), glm::vec4(0.9f, 0.8f, 0.7f, 1.0f));
  EXPECT_EQ(l.specular(), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(l.spotDirection(), glm::vec3(0, -1, 0));
  EXPECT_EQ(l.spotExponent(), 10.0f);
  EXPECT_EQ(l.spotCutoff(), 45.0f);
  EXPECT_EQ(l.constantAttenuation(), 2.0f);
  EXPECT_EQ(l.linearAttenuation(), 0.5f);
  EXPECT_EQ(l.quadraticAttenuation(), 0.25f);

  ASSERT_EQ(doc.queries.size(), 2u);
  EXPECT_EQ(doc.queries[0].pEye, glm::vec3(1, 2, -3));
  EXPECT_EQ(doc.queries[0].nEye, glm::vec3(0, 2, 0));  // as given, not normalized
  EXPECT_EQ(doc.queries[0].color, glm::vec4(1, 0, 0, 0.5f));
  EXPECT_EQ(doc.queries[0].label, "a");
  EXPECT_EQ(doc.queries[1].color, kDefaultVertexColor);
  EXPECT_EQ(doc.queries[1].label, std::nullopt);
}

TEST(LightingJson, MaterialSetsBothFacesAndFaceMaterialsOverrideIt) {
  const LightingDocument doc = load(R"({
    "material": {"diffuse": [0.5, 0.5, 0.5, 1], "shininess": 10},
    "back_material": {"shininess": 20}
  })");
  EXPECT_EQ(doc.state.front.diffuse(), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(doc.state.front.shininess(), 10.0f);
  EXPECT_EQ(doc.state.back.diffuse(), glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(doc.state.back.shininess(), 20.0f);
}

// gluLookAt from (5, 0, 0) towards the origin: the eye looks down world −x, so world +x points
// back at the eye (eye +z), and the world origin is 5 in front of it.
TEST(LightingJson, WorldSpaceLightIsTransformedByTheLookAtView) {
  const LightingDocument doc = load(R"({
    "view": {"look_at": {"eye": [5, 0, 0], "center": [0, 0, 0], "up": [0, 1, 0]}},
    "lights": [
      {"space": "world", "position": [0, 0, 0, 1], "spot_direction": [1, 0, 0]},
      {"space": "world", "position": [1, 0, 0, 0]},
      {"space": "eye", "position": [1, 0, 0, 0]}
    ]
  })");
  const auto& lights = doc.state.lights;
  expectNear(lights[0].position(), glm::vec4(0, 0, -5, 1));
  expectNear(lights[0].spotDirection(), glm::vec3(0, 0, 1));
  expectNear(lights[1].position(), glm::vec4(0, 0, 1, 0));
  EXPECT_EQ(lights[2].position(), glm::vec4(1, 0, 0, 0));  // eye space: as given
}

TEST(LightingJson, WorldSpaceWithoutAViewIsEyeSpace) {
  const LightingDocument doc =
      load(R"({"lights": [{"space": "world", "position": [1, 2, 3, 1]}]})");
  EXPECT_EQ(doc.state.lights[0].position(), glm::vec4(1, 2, 3, 1));
}

TEST(LightingJson, ViewMatrixIsColumnMajor) {
  // glTranslatef(0, 0, -5) as glLoadMatrixf reads it: the translation is elements 12..14.
  const LightingDocument doc = load(R"({
    "view": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,-5,1]},
    "lights": [{"space": "world", "position": [0, 1, 0, 1]}]
  })");
  EXPECT_EQ(doc.state.lights[0].position(), glm::vec4(0, 1, -5, 1));
}

TEST(LightingJson, ObjectSpaceLightRidesWithItsObjectTransform) {
  // worldFromObject = translate(1,2,3) · rotate(90° about z) · scale(2): the object's +x axis
  // becomes world +y, and the object point (1,0,0) lands at (1,2,3) + 2·(0,1,0).
  const LightingDocument doc = load(R"({
    "view": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,-10,1]},
    "lights": [
      {"space": "object", "position": [1, 0, 0, 1], "spot_direction": [1, 0, 0],
       "object_transform": {"translate": [1, 2, 3], "rotate": {"angle_degrees": 90,
                            "axis": [0, 0, 1]}, "scale": [2, 2, 2]}},
      {"space": "object", "position": [0, 0, 0, 1],
       "object_transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 4,5,6,1]}
    ]
  })");
  const auto& lights = doc.state.lights;
  expectNear(lights[0].position(), glm::vec4(1, 4, -7, 1), 1e-5f);
  expectNear(lights[0].spotDirection(), glm::vec3(0, 2, 0), 1e-5f);  // 3×3 part, scale kept
  EXPECT_EQ(lights[1].position(), glm::vec4(4, 5, -4, 1));
}

TEST(LightingJson, DefaultExampleShadesItsFirstPointAsComputedByHand) {
  const LightingDocument doc = loadLightingStateFile(kExamples / "lighting/default.json");
  ASSERT_EQ(doc.queries.size(), 4u);
  const ShadeQuery& q = doc.queries[0];
  const ShadeResult r = shade(doc.state, q.pEye, q.nEye, q.color, doc.variant);
  // Only light 0 reaches this point: n·L = cos 60° = 1/2, and the half vector between L and the
  // viewer (0,0,1) is 30° from n, so (n·ĥ)^32 = (cos² 30°)^16 = (3/4)^16.
  const float spec = std::pow(0.75f, 16.0f);
  const glm::vec3 ambient(0.1f, 0.2f, 0.4f), diffuse(0.2f, 0.4f, 0.8f);
  const glm::vec3 expected = 0.2f * ambient + 0.5f * diffuse + spec * glm::vec3(0.6f);
  expectNear(r.front.primary, glm::vec4(expected, 1.0f), 1e-6f);
}

void expectRoundTrip(const LightingDocument& doc) {
  const nlohmann::json saved = saveLightingState(doc);
  const LightingDocument again = load(saved.dump(2));
  EXPECT_EQ(again, doc);
  EXPECT_EQ(saveLightingState(again), saved);
}

TEST(LightingJson, SaveThenLoadRoundTrips) {
  expectRoundTrip(load("{}"));
  expectRoundTrip(loadLightingStateFile(kExamples / "lighting/default.json"));
  expectRoundTrip(load(R"({
    "variant": "textbook",
    "light_model": {"ambient": [0.1, 0.2, 0.3, 0.4], "two_side": true, "local_viewer": true,
                    "color_control": "separate_specular_color"},
    "front_material": {"diffuse": [0.1, 0.7, 0.3, 0.9], "shininess": 12.5},
    "back_material": {"emission": [0.3, 0, 0, 1]},
    "color_material": {"enabled": false, "face": "front", "mode": "emission"},
    "view": {"look_at": {"eye": [1, 2, 3], "center": [0, 0, 0], "up": [0, 1, 0]}},
    "lights": [{"space": "world", "position": [0.3, 0.7, 0.1, 1], "spot_cutoff": 12.5,
                "spot_direction": [0.1, -1, 0.2]}, {"enabled": false, "diffuse": [1, 1, 0]},
               {}, {}, {}, {}, {}, {}, {"linear_attenuation": 0.125}],
    "points": [{"position": [0.1, 0.2, -3], "normal": [0, 1, 0], "label": "p"},
               {"position": [0, 0, -1], "normal": [0.3, 0.3, 0.3], "color": [0.5, 0.25, 1, 1]}]
  })"));
}

TEST(LightingJson, SaveWritesShortestDecimals) {
  const nlohmann::json saved =
      saveLightingState(load(R"({"material": {"diffuse": [0.1, 0.2, 0.3, 1]}})"));
  EXPECT_EQ(saved["material"]["diffuse"].dump(), "[0.1,0.2,0.3,1.0]");
}

TEST(LightingJsonErrors, SyntaxErrorsCarryNlohmannsLineAndColumn) {
  EXPECT_EQ(errorOf("{\n  \"variant\": \"opengl\",\n}"),
            "scene.json:3:1: syntax error while parsing object key - unexpected '}'; expected "
            "string literal");
  EXPECT_EQ(errorOf(""),
            "scene.json:1:1: syntax error while parsing value - unexpected end of input; "
            "expected '[', '{', or a literal");
}

TEST(LightingJsonErrors, TheDocumentMustBeAnObject) {
  EXPECT_EQ(errorOf("[1]"),
            "scene.json:1:1: the document: expected an object, got an array of 1 value");
}

TEST(LightingJsonErrors, UnknownKeysSuggestTheClosestValidKey) {
  EXPECT_EQ(errorOf("{\n  \"material\": {\n    \"difuse\": [1, 1, 1, 1]\n  }\n}"),
            "scene.json:3:5: unknown key \"difuse\" in material (did you mean \"diffuse\"?)");
  EXPECT_EQ(errorOf(R"({"ligths": []})"),
            "scene.json:1:2: unknown key \"ligths\" at the top level (did you mean \"lights\"?)");
  EXPECT_EQ(errorOf(R"({"lights": [{}, {"spotcutoff": 10}]})"),
            "scene.json:1:18: unknown key \"spotcutoff\" in lights[1] (did you mean "
            "\"spot_cutoff\"?)");
  EXPECT_EQ(errorOf(R"({"color_material": {"colour": 1}})"),
            "scene.json:1:21: unknown key \"colour\" in color_material (expected one of "
            "\"enabled\", \"face\", \"mode\")");
}

TEST(LightingJsonErrors, RepeatedKeysAreErrors) {
  EXPECT_EQ(errorOf("{\"material\": {\"shininess\": 1,\n \"shininess\": 2}}"),
            "scene.json:2:2: duplicate key \"shininess\" in material (first given at line 1, "
            "column 15)");
}

TEST(LightingJsonErrors, WrongTypesAndLengthsPointAtTheValue) {
  EXPECT_EQ(errorOf("{\"material\": {\n  \"diffuse\": [1, 1]}}"),
            "scene.json:2:14: material.diffuse: expected an array of 4 numbers [r, g, b, a] (or "
            "3: alpha = 1), got an array of 2 values");
  EXPECT_EQ(errorOf(R"({"material": {"diffuse": [1, "1", 1]}})"),
            "scene.json:1:30: material.diffuse[1]: expected a number, got a string");
  EXPECT_EQ(errorOf(R"({"light_model": {"two_side": 1}})"),
            "scene.json:1:30: light_model.two_side: expected true or false, got a number");
  EXPECT_EQ(errorOf(R"({"lights": [{"position": [0, 0, 1]}]})"),
            "scene.json:1:26: lights[0].position: expected an array of 4 numbers [x, y, z, w] "
            "(w = 0: directional), got an array of 3 values");
  EXPECT_EQ(errorOf(R"({"lights": {}})"),
            "scene.json:1:12: lights: expected an array, got an object");
  EXPECT_EQ(errorOf(R"({"points": [{"position": [0, 0, 0]}]})"),
            "scene.json:1:13: points[0]: missing key \"normal\" (expected an array of 3 numbers "
            "[x, y, z])");
  EXPECT_EQ(errorOf(R"({"material": {"shininess": 1e39}})"),
            "scene.json:1:28: material.shininess: 1e+39 is outside the float range (expected a "
            "magnitude <= 3.4e38)");
}

TEST(LightingJsonErrors, OutOfRangeValuesNameTheGLParameterAndItsRange) {
  EXPECT_EQ(errorOf("{\"lights\": [{}, {},\n  {\"spot_cutoff\": 95}]}"),
            "scene.json:2:19: lights[2].spot_cutoff: GL_SPOT_CUTOFF = 95 is invalid: expected "
            "[0, 90] or 180");
  EXPECT_EQ(errorOf(R"({"front_material": {"shininess": 200}})"),
            "scene.json:1:34: front_material.shininess: GL_SHININESS = 200 is invalid: expected "
            "[0, 128]");
  EXPECT_EQ(errorOf(R"({"lights": [{"linear_attenuation": -1}]})"),
            "scene.json:1:36: lights[0].linear_attenuation: GL_LINEAR_ATTENUATION = -1 is "
            "invalid: expected [0, +inf) (finite)");
  EXPECT_EQ(errorOf(R"({"lights": [{"spot_exponent": 129}]})"),
            "scene.json:1:31: lights[0].spot_exponent: GL_SPOT_EXPONENT = 129 is invalid: "
            "expected [0, 128]");
}

TEST(LightingJsonErrors, UnknownEnumSpellings) {
  EXPECT_EQ(errorOf(R"({"variant": "textbok"})"),
            "scene.json:1:13: variant: \"textbok\" is not one of \"opengl\", \"textbook\" (did "
            "you mean \"textbook\"?)");
  EXPECT_EQ(errorOf(R"({"color_material": {"mode": "shiny"}})"),
            "scene.json:1:29: color_material.mode: \"shiny\" is not one of \"emission\", "
            "\"ambient\", \"diffuse\", \"specular\", \"ambient_and_diffuse\"");
  EXPECT_EQ(errorOf(R"({"lights": [{"space": "model"}]})"),
            "scene.json:1:23: lights[0].space: \"model\" is not one of \"eye\", \"world\", "
            "\"object\"");
}

TEST(LightingJsonErrors, InconsistentKeys) {
  EXPECT_EQ(errorOf(R"({"material": {"ambient_and_diffuse": [1, 1, 1], "diffuse": [1, 1, 1]}})"),
            "scene.json:1:15: \"ambient_and_diffuse\" in material sets both ambient and diffuse "
            "(expected either it or \"ambient\"/\"diffuse\", not both)");
  EXPECT_EQ(errorOf(R"({"lights": [{"object_transform": [1]}]})"),
            "scene.json:1:14: \"object_transform\" in lights[0] applies only with \"space\": "
            "\"object\"");
  EXPECT_EQ(errorOf(R"({"view": {}})"),
            "scene.json:1:10: view: expected {\"look_at\": {...}} or {\"matrix\": [16 numbers]}");
  EXPECT_EQ(
      errorOf(R"({"view": {"look_at": {"eye": [0, 0, 1], "center": [0, 0, 1], "up": [0, 1, 0]}}})"),
      "scene.json:1:22: view.look_at: eye, center and up give no view (expected center != eye "
      "and up not parallel to center - eye)");
  EXPECT_EQ(errorOf(R"({"view": {"matrix": [1, 0]}})"),
            "scene.json:1:21: view.matrix: expected an array of 16 numbers (a 4x4 matrix, "
            "column-major as glLoadMatrixf reads it), got an array of 2 values");
  EXPECT_EQ(errorOf(R"({"lights": [{"space": "object", "object_transform":
                         {"rotate": {"angle_degrees": 9, "axis": [0, 0, 0]}}}]})"),
            "scene.json:2:66: lights[0].object_transform.rotate.axis: expected a non-zero axis");
}

TEST(LightingJsonErrors, UnreadableFilesNameThePath) {
  try {
    loadLightingStateFile("/nonexistent/scene.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.json: cannot open file: No such file or directory");
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(LightingJsonErrors, InputErrorKeepsItsParts) {
  try {
    load("{\"variant\": 3}");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scene.json");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 13);
    EXPECT_EQ(e.message(), "variant: expected a string, got a number");
  }
}

}  // namespace
}  // namespace lightlab
