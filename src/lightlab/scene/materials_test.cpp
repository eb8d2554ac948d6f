#include "lightlab/scene/materials.h"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

TEST(Materials, TwentyNinePresets) {
  EXPECT_EQ(materialPresets().size(), 29u);
  EXPECT_EQ(materialPresetNames().size(), 29u);
  for (const MaterialPreset& p : materialPresets()) {
    EXPECT_FALSE(p.source.empty()) << p.name;
    EXPECT_GE(p.material.shininess(), 0.0f);
    EXPECT_LE(p.material.shininess(), 128.0f);
  }
}

TEST(Materials, BrassHasTheTableValues) {
  const MaterialPreset* brass = findMaterialPreset("brass");
  ASSERT_NE(brass, nullptr);
  EXPECT_EQ(brass->material.ambient(), glm::vec4(0.329412f, 0.223529f, 0.027451f, 1.0f));
  EXPECT_EQ(brass->material.diffuse(), glm::vec4(0.780392f, 0.568627f, 0.113725f, 1.0f));
  EXPECT_EQ(brass->material.specular(), glm::vec4(0.992157f, 0.941176f, 0.807843f, 1.0f));
  EXPECT_EQ(brass->material.emission(), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(brass->material.shininess(), 27.8974f);  // GL's [0, 128] scale, as in the table
  EXPECT_NE(brass->source.find("McReynolds"), std::string::npos);
}

TEST(Materials, LookupIgnoresCaseAndSpelling) {
  const MaterialPreset* a = findMaterialPreset("polished gold");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->name, "polished gold");
  EXPECT_EQ(findMaterialPreset("Polished_Gold"), a);
  EXPECT_EQ(findMaterialPreset("POLISHED GOLD"), a);
  EXPECT_EQ(findMaterialPreset("polished_gold"), a);
  EXPECT_EQ(findMaterialPreset("emerald")->material.diffuse().a, 0.55f);
  EXPECT_EQ(findMaterialPreset("red plastic")->material.shininess(), 32.0f);
}

TEST(Materials, UnknownIsNull) {
  EXPECT_EQ(findMaterialPreset("unobtainium"), nullptr);
  EXPECT_EQ(findMaterialPreset(""), nullptr);
  EXPECT_EQ(findMaterialPreset("polishedgold"), nullptr);
  EXPECT_EQ(findMaterialPreset("brass "), nullptr);
}

}  // namespace
}  // namespace lightlab
