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

}  // namespace
}  // namespace lightlab::studio
