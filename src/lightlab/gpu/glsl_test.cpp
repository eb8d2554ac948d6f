// GLSL generation without a GL context: the key captures what changes code (and nothing that
// does not), each dialect's header, the lighting code generated once per program, flat
// outputs for flat shading, the light count compiled in as the array size.
#include "lightlab/gpu/glsl.h"

#include <gtest/gtest.h>

#include <string>

#include "lightlab/gpu/uniforms.h"

namespace lightlab::gpu {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ShaderKey, CountsEnabledLightsAndIgnoresWhatIsNotCode) {
  Scene s;
  s.lighting = LightingState(12);
  for (std::size_t i = 0; i < 12; i += 2) s.lighting.lights[i].setEnabled(true);
  Object o;
  o.colorMaterial = {false, Face::Back, ColorMaterialMode::Emission};  // disabled: irrelevant
  o.texEnv = TexEnvMode::Decal;                                        // no texture: irrelevant
  const ShaderKey k = makeShaderKey(s, o);
  EXPECT_EQ(k.lightCount, 6);
  EXPECT_EQ(k.colorMaterial, ColorMaterial{});
  EXPECT_EQ(k.texEnv, TexEnvMode::Modulate);
  Object other;
  EXPECT_EQ(makeShaderKey(s, other), k);
  // Values are uniforms: a different light colour or material gives the same key.
  s.lighting.lights[0].setDiffuse(glm::vec4(0.1f, 0.2f, 0.3f, 1));
  other.front.setShininess(99.0f);
  EXPECT_EQ(makeShaderKey(s, other), k);
  s.lighting.model.twoSide = true;
  EXPECT_NE(makeShaderKey(s, other), k);
  EXPECT_LT(k, makeShaderKey(s, other));
}

TEST(Glsl, DialectHeaders) {
  ShaderKey k;
  k.lightCount = 2;
  const ShaderSource core = generateShaders(k, GlslDialect::Gl330Core);
  const ShaderSource es = generateShaders(k, GlslDialect::Es300);
  EXPECT_EQ(core.vertex.rfind("#version 330 core\n", 0), 0u);
  EXPECT_EQ(core.fragment.rfind("#version 330 core\n", 0), 0u);
  EXPECT_EQ(es.vertex.rfind("#version 300 es\nprecision highp float;", 0), 0u);
  EXPECT_EQ(es.fragment.rfind("#version 300 es\nprecision highp float;", 0), 0u);
}

TEST(Glsl, TheLightingCodeIsGeneratedOnceInTheStageThatLights) {
  for (Shading shading : {Shading::Flat, Shading::Interpolated, Shading::Gouraud, Shading::Phong}) {
    ShaderKey k;
    k.shading = shading;
    k.lightCount = 3;
    k.twoSide = true;
    const ShaderSource src = generateShaders(k, GlslDialect::Gl330Core);
    const std::string lighting = lightingFunctions(k);
    const std::string& lit = shading == Shading::Phong ? src.fragment : src.vertex;
    const std::string& other = shading == Shading::Phong ? src.vertex : src.fragment;
    EXPECT_EQ(count(lit, lighting), 1u);
    EXPECT_EQ(count(other, "lightSide("), 0u);
    EXPECT_EQ(count(lit, "Light lights[3];"), 1u);
    EXPECT_EQ(count(lit, "shadeBack("), 2u);  // defined and called
  }
  ShaderKey k;
  k.lightCount = 1;
  EXPECT_EQ(count(generateLightingProbe(k, GlslDialect::Es300).vertex, lightingFunctions(k)), 1u);
}

TEST(Glsl, FlatShadingUsesFlatOutputs) {
  ShaderKey k;
  k.shading = Shading::Flat;
  k.lightCount = 1;
  k.twoSide = true;
  const ShaderSource src = generateShaders(k, GlslDialect::Gl330Core);
  EXPECT_EQ(count(src.vertex, "flat out vec4"), 4u);
  EXPECT_EQ(count(src.fragment, "flat in vec4"), 4u);
  k.shading = Shading::Gouraud;
  EXPECT_EQ(count(generateShaders(k, GlslDialect::Gl330Core).vertex, "flat "), 0u);
}

TEST(Glsl, NoLightsMeansNoLightsBlock) {
  ShaderKey k;
  k.lightCount = 0;
  const std::string lighting = lightingFunctions(k);
  EXPECT_EQ(count(lighting, "uniform Lights"), 0u);
  EXPECT_EQ(count(lighting, "uniform Materials"), 1u);
}

TEST(Glsl, VariantsAndSwitchesChangeTheCode) {
  ShaderKey k;
  k.lightCount = 1;
  const std::string opengl = lightingFunctions(k);
  k.variant = LightingVariant::Textbook;
  const std::string textbook = lightingFunctions(k);
  EXPECT_NE(count(opengl, "safeNormalize(vp + toEye)"), 0u);
  EXPECT_EQ(count(textbook, "safeNormalize(vp + toEye)"), 0u);
  EXPECT_NE(count(textbook, "min(att, 1.0)"), 0u);
  k.separateSpecular = true;
  EXPECT_NE(count(lightingFunctions(k), "secondary += "), 0u);
  k.colorMaterial = {true, Face::Back, ColorMaterialMode::Specular};
  k.twoSide = true;
  const std::string cm = lightingFunctions(k);
  EXPECT_EQ(count(cm, "m.specular = color;"), 1u);  // the back side only
}

TEST(Uniforms, PackersCopyTheLightingState) {
  Light l = Light::makeDefault(0);
  l.setPosition(glm::vec4(1, 2, 3, 1));
  l.setSpotCutoff(30.0f);
  l.setSpotExponent(5.0f);
  l.setQuadraticAttenuation(0.25f);
  const LightStd140 p = packLight(l);
  EXPECT_EQ(p.position, glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(p.spotDirection.w, 5.0f);
  EXPECT_EQ(p.attenuation.z, 0.25f);
  EXPECT_EQ(p.attenuation.w, l.cosSpotCutoff());
  EXPECT_EQ(p.spot, 1);
  LightingState s(4);
  s.lights[1].setEnabled(true);
  s.lights[3].setEnabled(true);
  s.lights[3].setDiffuse(glm::vec4(0.5f));
  const auto packed = packEnabledLights(s);
  ASSERT_EQ(packed.size(), 2u);
  EXPECT_EQ(packed[1].diffuse, glm::vec4(0.5f));
  Material m;
  m.setShininess(7.0f);
  EXPECT_EQ(packMaterials(Material{}, m).back.shininess, 7.0f);
}

TEST(Glsl, ShadowMapCodeOnlyForTheLightsThatCastThem) {
  Scene s;
  s.lighting = LightingState(4);
  for (std::size_t i : {0u, 2u, 3u}) s.lighting.lights[i].setEnabled(true);
  Object o;
  // Shadows off: no key bit, and no shadow code at all (today's programs).
  for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    s.shading = shading;
    const ShaderKey k = makeShaderKey(s, o);
    EXPECT_EQ(k.shadowLights, 0u);
    const ShaderSource src = generateShaders(k, GlslDialect::Gl330Core);
    EXPECT_EQ(count(src.vertex + src.fragment, "hadow"), 0u);
  }
  // Light 2 (the second enabled one) casts maps: bit 1.
  s.lightShadows.resize(4);
  s.lightShadows[2].mode = ShadowMode::Map;
  s.shading = Shading::Phong;
  const ShaderKey phong = makeShaderKey(s, o);
  EXPECT_EQ(phong.shadowLights, 0b10u);
  EXPECT_EQ(phong.shadowCount(), 1);
  EXPECT_NE(describe(phong).find("shadow-maps:1"), std::string::npos) << describe(phong);
  const ShaderSource p = generateShaders(phong, GlslDialect::Es300);
  EXPECT_EQ(count(p.fragment, "uniform highp sampler2DArray shadowMap0;"), 1u);
  EXPECT_EQ(count(p.fragment, "shadowMap1"), 0u);
  EXPECT_EQ(count(p.fragment, "lightVisibility[1] = shadowVis0;"), 1u);
  EXPECT_EQ(count(p.fragment, "lightVisibility[0] = 1.0;"), 1u);
  EXPECT_EQ(count(p.vertex, "hadow"), 0u);
  EXPECT_EQ(shareVaryingVectors(phong), 0);
  // Gouraud: shares in the vertex stage, the light without a map in the base.
  s.shading = Shading::Gouraud;
  const ShaderKey gouraud = makeShaderKey(s, o);
  const ShaderSource g = generateShaders(gouraud, GlslDialect::Gl330Core);
  EXPECT_EQ(count(g.vertex, "const int kShadowSlot[3] = int[3](-1, 0, -1);"), 1u);
  EXPECT_EQ(count(g.vertex, "lightSide("), 0u);
  EXPECT_EQ(count(g.fragment, "sum += shadowVis0 * "), 1u);
  EXPECT_EQ(shareVaryingVectors(gouraud), 3);  // pEye, base RGBA + one light's RGB (2)
  // Flat: the shares are flat, the eye position (the lookup's) is not.
  s.shading = Shading::Flat;
  s.lighting.model.twoSide = true;
  const ShaderSource f = generateShaders(makeShaderKey(s, o), GlslDialect::Gl330Core);
  EXPECT_EQ(count(f.vertex, "flat out vec4 vFrontShares"), 2u);
  EXPECT_EQ(count(f.vertex, "flat out vec4 vBackShares"), 2u);
  EXPECT_EQ(count(f.vertex, "\nout vec3 vShadowPEye;"), 1u);
  EXPECT_EQ(shareVaryingVectors(makeShaderKey(s, o)), 5);
}

}  // namespace
}  // namespace lightlab::gpu
