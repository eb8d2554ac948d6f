#include "lightlab/fixed/names.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "lightlab/fixed/texture.h"

namespace lightlab {
namespace {

// Every table: one entry per enum value, in enum order; names unique; a name and a GLenum (where
// there is one) lead back to their value.
template <class E, std::size_t N>
void expectConsistent(const std::array<EnumName<E>, N>& table, bool uniqueGl) {
  std::set<std::string_view> names;
  std::set<std::uint32_t> gls;
  for (std::size_t i = 0; i < N; ++i) {
    const EnumName<E>& e = table[i];
    EXPECT_EQ(int(e.value), int(i)) << e.name;
    EXPECT_TRUE(names.insert(e.name).second) << e.name;
    EXPECT_FALSE(e.display.empty()) << e.name;
    EXPECT_EQ(fromName(table, e.name), e.value) << e.name;
    EXPECT_EQ(nameOf(table, e.value), e.name);
    EXPECT_EQ(e.gl == 0, e.glName.empty()) << e.name;
    if (e.gl != 0 && uniqueGl) {
      EXPECT_TRUE(gls.insert(e.gl).second) << e.name;
      EXPECT_EQ(fromGl(table, e.gl), e.value) << e.name;
    }
  }
  EXPECT_EQ(fromName(table, "no such name"), std::nullopt);
  EXPECT_EQ(fromGl(table, 0), std::nullopt);
  EXPECT_EQ(namesOf(table).size(), N);
}

TEST(FixedNames, EveryTableNamesEachValueOnce) {
  expectConsistent(kShadingNames, false);
  expectConsistent(kCullNames, true);
  expectConsistent(kFrontFaceNames, true);
  expectConsistent(kDepthFuncNames, true);
  expectConsistent(kTextureFilterNames, true);
  expectConsistent(kTextureWrapNames, true);
  expectConsistent(kTexEnvNames, true);
  expectConsistent(kFaceNames, true);
  expectConsistent(kColorMaterialModeNames, true);
}

TEST(FixedNames, LookupsGiveEachColumn) {
  EXPECT_EQ(displayNameOf(kShadingNames, Shading::Gouraud), "Gouraud");
  EXPECT_EQ(displayNameOf(kShadingNames, Shading::Phong), "Phong");
  EXPECT_EQ(nameOf(kShadingNames, Shading::Gouraud), "gouraud");
  EXPECT_EQ(glNameOf(kDepthFuncNames, DepthFunc::LessEqual), "GL_LEQUAL");
  EXPECT_EQ(glOf(kCullNames, CullMode::None), 0u);
  EXPECT_EQ(glOf(kColorMaterialModeNames, ColorMaterialMode::AmbientAndDiffuse), 0x1602u);
  EXPECT_EQ(fromGl(kFrontFaceNames, 0x0900), FrontFace::Clockwise);
  // GL_SMOOTH selects the first model that GL draws smooth.
  EXPECT_EQ(fromGl(kShadingNames, 0x1D01), Shading::Interpolated);
  EXPECT_EQ(fromGl(kDepthFuncNames, 0x0208), std::nullopt);
  EXPECT_EQ(namesOf(kShadingNames),
            (std::vector<std::string>{"flat", "interpolated", "gouraud", "phong"}));
}

TEST(FixedTexture, CheckerStartsWithTheFirstColourAndAlternates) {
  const glm::u8vec4 a(255, 0, 0, 255), b(0, 0, 255, 255);
  const Texture t = checkerTexture(4, 2, a, b);
  ASSERT_EQ(t.texels.size(), 16u);
  EXPECT_EQ(t.texels[0], a);
  EXPECT_EQ(t.texels[2], b);
  EXPECT_EQ(t.texels[8], b);
  EXPECT_EQ(t.texels[10], a);
  EXPECT_THROW(checkerTexture(4, 5, a, b), std::invalid_argument);
  EXPECT_THROW(checkerTexture(0, 1, a, b), std::invalid_argument);
}

TEST(FixedTexture, ImagesBecomeBottomRowFirst) {
  Image img(2, 2);
  img.at(0, 0) = {1, 2, 3, 4};  // top left
  img.at(1, 1) = {5, 6, 7, 8};  // bottom right
  const Texture t = textureFromImage(img);
  EXPECT_EQ(t.width, 2);
  EXPECT_EQ(t.texels[2], glm::u8vec4(1, 2, 3, 4));
  EXPECT_EQ(t.texels[1], glm::u8vec4(5, 6, 7, 8));
}

}  // namespace
}  // namespace lightlab
