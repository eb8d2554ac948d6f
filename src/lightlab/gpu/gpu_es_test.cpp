// The GLSL ES 3.00 dialect: every kind of generated program compiles and links in an OpenGL
// ES 3.0 context, and a scene drawn there matches the same scene drawn in the core profile.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "differential_scenes.h"
#include "gpu_test_support.h"
#include "lightlab/gpu/renderer.h"

namespace lightlab::gpu {
namespace {

// Keys covering every generated branch: each shading model × variant, with and without two-side,
// separate specular, local viewer, colour material, each texture mode, no lights and many.
std::vector<ShaderKey> coverageKeys() {
  std::vector<ShaderKey> keys;
  int i = 0;
  for (Shading shading : {Shading::Flat, Shading::Interpolated, Shading::Gouraud, Shading::Phong}) {
    for (LightingVariant variant : {LightingVariant::OpenGL, LightingVariant::Textbook}) {
      for (int combo = 0; combo < 3; ++combo, ++i) {
        ShaderKey k;
        k.shading = shading;
        k.variant = variant;
        k.lightCount = combo == 0 ? 0 : combo == 1 ? 1 : 12;
        k.twoSide = combo != 1;
        k.localViewer = combo == 2;
        k.separateSpecular = combo == 1;
        k.normalize = combo != 0;
        if (combo != 0) {
          k.colorMaterial = {true, Face(i % 3), ColorMaterialMode(i % 5)};
        }
        k.texture = combo != 2;
        k.texEnv = TexEnvMode(i % 3);
        keys.push_back(k);
      }
    }
  }
  return keys;
}

TEST(GlslEs300, EveryKindOfProgramCompilesAndLinks) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGLES30);
  for (const ShaderKey& key : coverageKeys()) {
    SCOPED_TRACE(describe(key));
    GLuint program = 0;
    EXPECT_NO_THROW(program =
                        compileProgram(generateShaders(key, GlslDialect::Es300), describe(key)));
    glDeleteProgram(program);
  }
}

TEST(GlslGl330, EveryKindOfProgramCompilesAndLinks) {
  LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
  for (const ShaderKey& key : coverageKeys()) {
    SCOPED_TRACE(describe(key));
    GLuint program = 0;
    EXPECT_NO_THROW(
        program = compileProgram(generateShaders(key, GlslDialect::Gl330Core), describe(key)));
    glDeleteProgram(program);
  }
}

lightlab::testing::NamedScene sceneNamed(const std::string& name) {
  for (auto list : {lightlab::testing::rasterScenes(), lightlab::testing::phongScenes()}) {
    for (auto& s : list) {
      if (s.name == name) return s;
    }
  }
  throw std::invalid_argument("no scene " + name);
}

TEST(GlslEs300, DrawsTheSameImageAsTheCoreProfile) {
  for (const char* name :
       {"phong_two_sided_open", "texture_linear_clamp_replace", "flat_depth_range_reversed"}) {
    const lightlab::testing::NamedScene named = sceneNamed(name);
    SCOPED_TRACE(named.name);
    const Scene s = named.make();
    Image core(1, 1), es(1, 1);
    {
      LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGL33Core);
      Renderer renderer(GlslDialect::Gl330Core);
      core = renderer.render(s);
    }
    {
      LIGHTLAB_GPU_CONTEXT(ContextApi::OpenGLES30);
      Renderer renderer(GlslDialect::Es300);
      es = renderer.render(s);
    }
    testing::expectImagesMatch("es300/" + named.name, es, core, 0, 0, 1.0);
  }
}

}  // namespace
}  // namespace lightlab::gpu
