#include "params.h"

#include <gtest/gtest.h>

#include "lightlab/geometry/shapes.h"

namespace lightlab::studio {
namespace {

Scene oneObject() {
  Scene s;
  Object o;
  o.mesh = std::make_shared<const Mesh>(cube(1.0f));
  s.objects.push_back(o);
  return s;
}

void set(Scene& s, const std::string& path, std::vector<std::string> tokens) {
  const std::vector<Param> ps = lightingParams(s, 0);
  const Param* p = findParam(ps, path);
  ASSERT_NE(p, nullptr) << path;
  setFromTokens(s, *p, tokens);
}

std::string errorOf(Scene& s, const std::string& path, std::vector<std::string> tokens) {
  try {
    set(s, path, std::move(tokens));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(StudioParams, EveryLightAndMaterialParameterIsListed) {
  const Scene s = oneObject();
  const std::vector<Param> ps = lightingParams(s, 0);
  for (const char* path :
       {"shading", "variant", "light_model.ambient", "light_model.two_side", "lights[0].diffuse",
        "lights[7].quadratic_attenuation", "objects[0].front_material.shininess",
        "objects[0].back_material.emission", "objects[0].color_material.mode"}) {
    EXPECT_NE(findParam(ps, path), nullptr) << path;
  }
  EXPECT_EQ(findParam(ps, "lights[8].diffuse"), nullptr);
  for (const Param& p : ps) {
    EXPECT_FALSE(p.call.empty()) << p.path;
    EXPECT_FALSE(p.help.empty()) << p.path;
    EXPECT_EQ(p.get(s).size(), static_cast<std::size_t>(p.size)) << p.path;
  }
}

TEST(StudioParams, SetsTheSceneAsTheLightingClassesDo) {
  Scene s = oneObject();
  set(s, "lights[1].diffuse", {"1", "0", "0"});
  EXPECT_EQ(s.lighting.lights[1].diffuse(), glm::vec4(1, 0, 0, 1));
  set(s, "objects[0].front_material.shininess", {"64"});
  EXPECT_EQ(s.objects[0].front.shininess(), 64.0f);
  set(s, "shading", {"phong"});
  EXPECT_EQ(s.shading, Shading::Phong);
  set(s, "light_model.local_viewer", {"on"});
  EXPECT_TRUE(s.lighting.model.localViewer);
  set(s, "lights[2].type", {"spot"});
  EXPECT_TRUE(s.lighting.lights[2].isSpot());
  EXPECT_FALSE(s.lighting.lights[2].isDirectional());
  set(s, "lights[2].type", {"directional"});
  EXPECT_TRUE(s.lighting.lights[2].isDirectional());
  EXPECT_FALSE(s.lighting.lights[2].isSpot());
  const std::vector<Param> ps = lightingParams(s, 0);
  EXPECT_EQ(formatValue(s, *findParam(ps, "shading")), "phong");
  EXPECT_EQ(formatValue(s, *findParam(ps, "lights[1].diffuse")), "1 0 0 1");
}

TEST(StudioParams, RejectsOutOfRangeValuesAndLeavesTheSceneAlone) {
  Scene s = oneObject();
  EXPECT_EQ(errorOf(s, "objects[0].front_material.shininess", {"200"}),
            "objects[0].front_material.shininess: 200 is outside [0, 128]");
  EXPECT_EQ(s.objects[0].front.shininess(), 0.0f);
  EXPECT_EQ(errorOf(s, "lights[0].spot_cutoff", {"95"}),
            "lights[0].spot_cutoff: GL_SPOT_CUTOFF = 95 is invalid: expected [0, 90] or 180");
  EXPECT_EQ(s.lighting.lights[0].spotCutoff(), 180.0f);
  EXPECT_EQ(errorOf(s, "shading", {"gourad"}),
            "shading: \"gourad\" is not one of \"flat\", \"interpolated\", \"gouraud\", \"phong\"");
  EXPECT_EQ(errorOf(s, "lights[0].diffuse", {"1", "x", "0"}),
            "lights[0].diffuse: \"x\" is not a finite number");
  EXPECT_EQ(errorOf(s, "lights[0].position", {"1", "2"}),
            "lights[0].position: expected 4 numbers, got 2");
}

// A placed light takes its position in its placement's space, where the scene keeps it.
TEST(StudioParams, PlacedLightsTakeTheirSpace) {
  Scene s = oneObject();
  s.camera.viewFromWorld = glm::mat4(1.0f);
  s.camera.viewFromWorld[3] = glm::vec4(0, 0, -5, 1);  // the eye at z = 5
  s.lightPlacements.assign(1, LightPlacement{});
  s.lightPlacements[0].space = LightSpace::World;
  set(s, "lights[0].position", {"0", "1", "0", "1"});
  EXPECT_EQ(s.lighting.lights[0].position(), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(eyeLight(s, 0).position(), glm::vec4(0, 1, -5, 1));
  const std::vector<Param> ps = lightingParams(s, 0);
  EXPECT_EQ(formatValue(s, *findParam(ps, "lights[0].position")), "0 1 0 1");
  // Light 1 has no placement: eye space as stored.
  set(s, "lights[1].position", {"0", "1", "0", "1"});
  EXPECT_EQ(s.lighting.lights[1].position(), glm::vec4(0, 1, 0, 1));
}

// Switching a point light to spot aims the new spot at the model (the object's centre): the
// light at (2, 3, 4) in the world, the cube at (0, 1, 0) → direction (−2, −2, −4)/√24 in the
// light's (world) space; the spot factor at the cube's centre is then 1, not 0.
TEST(StudioParams, ANewSpotIsAimedAtTheModel) {
  Scene s = oneObject();
  s.objects[0].worldFromObject[3] = glm::vec4(0, 1, 0, 1);
  s.camera.viewFromWorld = glm::mat4(1.0f);
  s.camera.viewFromWorld[3] = glm::vec4(0, 0, -5, 1);
  s.lightPlacements.assign(1, LightPlacement{});
  s.lightPlacements[0].space = LightSpace::World;
  set(s, "lights[0].position", {"2", "3", "4", "1"});
  set(s, "lights[0].type", {"spot"});
  EXPECT_EQ(s.lighting.lights[0].spotCutoff(), 30.0f);
  const glm::vec3 d = s.lighting.lights[0].spotDirection();  // in the placement's space
  const glm::vec3 expected = glm::normalize(glm::vec3(-2, -2, -4));
  EXPECT_NEAR(d.x, expected.x, 1e-6f);
  EXPECT_NEAR(d.y, expected.y, 1e-6f);
  EXPECT_NEAR(d.z, expected.z, 1e-6f);
  // Eye space: the world direction turned by the (identity) view rotation.
  EXPECT_NEAR(eyeLight(s, 0).spotDirection().z, expected.z, 1e-6f);
  // An existing spot keeps its cutoff and direction when it becomes a directional spot.
  set(s, "lights[0].spot_cutoff", {"20"});
  set(s, "lights[0].type", {"directional_spot"});
  EXPECT_EQ(s.lighting.lights[0].spotCutoff(), 20.0f);
  EXPECT_EQ(s.lighting.lights[0].spotDirection(), d);
}

// w = 0 with a cutoff other than 180 is a directional spot, which OpenGL allows: the type reads
// so (not "directional"), and a directional light made one is aimed along −position.
TEST(StudioParams, TheTypeShowsDirectionalSpots) {
  Scene s = oneObject();
  const std::vector<Param> ps = lightingParams(s, 0);
  const Param& type = *findParam(ps, "lights[0].type");
  EXPECT_EQ(type.choices,
            (std::vector<std::string>{"directional", "point", "spot", "directional_spot"}));
  set(s, "lights[0].position", {"0", "0", "1", "0"});
  EXPECT_EQ(formatValue(s, type), "directional");
  set(s, "lights[0].spot_cutoff", {"35"});
  EXPECT_EQ(formatValue(s, type), "directional_spot");
  set(s, "lights[1].position", {"1", "2", "2", "0"});
  set(s, "lights[1].type", {"directional_spot"});
  EXPECT_TRUE(s.lighting.lights[1].isDirectional());
  EXPECT_EQ(s.lighting.lights[1].spotCutoff(), 30.0f);
  const glm::vec3 d = s.lighting.lights[1].spotDirection();
  EXPECT_NEAR(d.x, -1.0f / 3.0f, 1e-6f);
  EXPECT_NEAR(d.y, -2.0f / 3.0f, 1e-6f);
  EXPECT_NEAR(d.z, -2.0f / 3.0f, 1e-6f);
}

}  // namespace
}  // namespace lightlab::studio
