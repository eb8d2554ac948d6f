// Image differential tests of the CPU rasterizer's per-pixel Phong shading against Mesa: each
// scene (tests/scenes: phongScenes(), shared with gpu_test) is drawn by lightlab::raster::render
// with Shading::Phong and by OSMesa (llvmpipe) with a GLSL 1.20 program that interpolates the
// eye-space position and normal and evaluates the GL 2.1 §2.14.1 equation per fragment exactly as
// lighting/shade.cpp does. Out come per-scene coverage and colour comparisons (tolerances below).
#define GL_GLEXT_PROTOTYPES 1  // libOSMesa exports the GL 2.0 shader entry points
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "differential_scenes.h"
#include "gl_state.h"
#include "image_match.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "lightlab/render/render.h"
#include "osmesa_context.h"
#include "phong_glsl.h"

namespace lightlab {
namespace {

// The fragment stage: lighting/shade.cpp line for line (same operation order, so the float
// results agree up to llvmpipe's own pow/rsqrt/division approximations).
constexpr const char* kFragmentShader = R"(
uniform bool lightEnabled[8];
uniform bool localViewer;
uniform bool twoSide;
uniform bool separateSpecular;
uniform bool colorMaterialFront;  // colour material enabled and tracking the front material
uniform bool colorMaterialBack;
uniform int colorMaterialMode;    // 0 emission, 1 ambient, 2 diffuse, 3 specular, 4 both

Mat material(bool front) {
  Mat m;
  if (front) {
    m = Mat(gl_FrontMaterial.ambient, gl_FrontMaterial.diffuse, gl_FrontMaterial.specular,
            gl_FrontMaterial.emission, gl_FrontMaterial.shininess);
  } else {
    m = Mat(gl_BackMaterial.ambient, gl_BackMaterial.diffuse, gl_BackMaterial.specular,
            gl_BackMaterial.emission, gl_BackMaterial.shininess);
  }
  // GL_COLOR_MATERIAL (GL 2.1 §2.14.3): the interpolated colour replaces the tracked terms.
  if (front ? colorMaterialFront : colorMaterialBack) {
    if (colorMaterialMode == 0) m.emission = color;
    if (colorMaterialMode == 1 || colorMaterialMode == 4) m.ambient = color;
    if (colorMaterialMode == 2 || colorMaterialMode == 4) m.diffuse = color;
    if (colorMaterialMode == 3) m.specular = color;
  }
  return m;
}

// One side's primary + secondary colour, each clamped, the sum clamped.
vec4 lightSide(Mat m, vec3 n) {
  vec3 primary = m.emission.rgb + m.ambient.rgb * gl_LightModel.ambient.rgb;
  vec3 secondary = vec3(0.0);
  for (int i = 0; i < 8; ++i) {
    if (!lightEnabled[i]) continue;
    vec4 lp = gl_LightSource[i].position;
    vec3 vp;
    float att = 1.0;
    if (lp.w == 0.0) {
      vp = safeNormalize(lp.xyz);
    } else {
      vec3 toLight = lp.xyz / lp.w - pEye;
      float d = length(toLight);
      vp = d > 0.0 ? toLight / d : vec3(0.0);
      att = 1.0 / (gl_LightSource[i].constantAttenuation +
                   gl_LightSource[i].linearAttenuation * d +
                   gl_LightSource[i].quadraticAttenuation * d * d);
    }
    float spot = 1.0;
    if (gl_LightSource[i].spotCutoff != 180.0) {  // directional lights too
      float cosAngle = dot(-vp, safeNormalize(gl_LightSource[i].spotDirection));
      spot = cosAngle >= gl_LightSource[i].spotCosCutoff
                 ? powLimit(max(cosAngle, 0.0), gl_LightSource[i].spotExponent)
                 : 0.0;
    }
    float nDotL = max(dot(n, vp), 0.0);
    vec3 toEye = localViewer ? safeNormalize(-pEye) : vec3(0.0, 0.0, 1.0);
    float specularDot = max(dot(n, safeNormalize(vp + toEye)), 0.0);
    float f = nDotL != 0.0 ? powLimit(specularDot, m.shininess) : 0.0;
    float scale = att * spot;
    if (scale == 0.0) continue;  // contributes nothing, not even 0 * inf
    primary += scale * m.ambient.rgb * gl_LightSource[i].ambient.rgb;
    primary += scale * nDotL * m.diffuse.rgb * gl_LightSource[i].diffuse.rgb;
    vec3 s = scale * f * m.specular.rgb * gl_LightSource[i].specular.rgb;
    if (separateSpecular) secondary += s; else primary += s;
  }
  return vec4(clamp01(clamp01(primary) + clamp01(secondary)), clamp01(m.diffuse.a));
}

void main() {
  float len = length(nEye);
  vec3 n = len > 0.0 ? nEye / len : nEye;
  bool back = twoSide && !gl_FrontFacing;
  gl_FragColor = back ? lightSide(material(false), -n) : lightSide(material(true), n);
}
)";

GLuint makeProgram() {
  // The compatibility built-ins (gl_LightSource[], gl_FrontMaterial, ...) need GLSL 1.20+.
  const auto* glsl = reinterpret_cast<const char*>(glGetString(GL_SHADING_LANGUAGE_VERSION));
  int major = 0, minor = 0;
  if (glsl == nullptr || std::sscanf(glsl, "%d.%d", &major, &minor) != 2 ||
      major * 100 + minor < 120) {
    throw std::runtime_error(fmt::format("need GLSL 1.20, have {}", glsl ? glsl : "none"));
  }
  const GLuint program = testing::linkProgram(
      testing::kPhongVertexShader,
      std::string("#version 120\n") + testing::kPhongFragmentCommon + kFragmentShader);
  return program;
}

using testing::setMaterial;

int modeIndex(ColorMaterialMode m) {
  switch (m) {
    case ColorMaterialMode::Emission:
      return 0;
    case ColorMaterialMode::Ambient:
      return 1;
    case ColorMaterialMode::Diffuse:
      return 2;
    case ColorMaterialMode::Specular:
      return 3;
    case ColorMaterialMode::AmbientAndDiffuse:
      return 4;
  }
  return 4;
}

// The GL state is set as mesa_raster_test's renderWithMesa sets it (lights in eye space under an
// identity modelview); the program reads it through the compatibility built-ins. Colour material
// stays disabled in GL (it would overwrite the material with each glColor) and is applied in the
// shader instead.
Image renderWithMesa(const Scene& s) {
  testing::OsMesaContext context(s.width, s.height);
  if (s.lighting.lights.size() > 8) throw std::invalid_argument("the shader handles 8 lights");
  const GLuint program = makeProgram();
  testing::setFrame(s);
  testing::setLighting(eyeLighting(s));
  // Lights are switched by a uniform (the program reads gl_LightSource[] whatever is enabled).
  std::array<GLint, 8> enabled{};
  for (std::size_t i = 0; i < s.lighting.lights.size(); ++i)
    enabled[i] = s.lighting.lights[i].enabled();
  const LightModel& lm = s.lighting.model;

  glUseProgram(program);
  auto uniform = [&](const char* name, GLint v) {
    glUniform1i(glGetUniformLocation(program, name), v);
  };
  glUniform1iv(glGetUniformLocation(program, "lightEnabled"), 8, enabled.data());
  uniform("normalizeNormal", s.raster.normalize);
  uniform("rescaleNormal", s.raster.rescaleNormal);
  uniform("localViewer", lm.localViewer);
  uniform("twoSide", lm.twoSide);
  uniform("separateSpecular", lm.colorControl == ColorControl::SeparateSpecularColor);

  for (const Object& o : s.objects) {
    setMaterial(GL_FRONT, o.front);
    setMaterial(GL_BACK, o.back);
    const ColorMaterial& cm = o.colorMaterial;
    uniform("colorMaterialFront", cm.enabled && cm.face != Face::Back);
    uniform("colorMaterialBack", cm.enabled && cm.face != Face::Front);
    uniform("colorMaterialMode", modeIndex(cm.mode));
    testing::loadModelview(s, o);
    const Mesh& m = *o.mesh;
    glBegin(GL_TRIANGLES);
    for (const std::uint32_t i : m.indices) {
      glColor4fv(glm::value_ptr(m.colors.empty() ? o.color : m.colors[i]));
      glNormal3fv(glm::value_ptr(m.normals[i]));
      glVertex3fv(glm::value_ptr(m.positions[i]));
    }
    glEnd();
  }
  glFinish();
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throw std::runtime_error(fmt::format("GL error {:#x}", e));
  }
  return Image::fromBottomUp(context.pixels().data(), s.width, s.height);
}

using testing::NamedScene;

class MesaPhong : public ::testing::TestWithParam<NamedScene> {};

TEST_P(MesaPhong, MatchesMesa) {
  const Scene s = GetParam().make();
  const Image ours = raster::render(s);
  const Image mesa = renderWithMesa(s);
  // 2/255: both sides evaluate the same float equation in the same order, but llvmpipe's
  // GLSL uses its own approximations (rsqrt for length/normalize, pow as exp2(e·log2 x) with
  // polynomial exp2/log2, rcp for divisions), so a colour near a rounding boundary lands one
  // level off, and the steep (n·ĥ)^30 highlight amplifies pow's relative error. Measured with
  // Mesa's llvmpipe: max error 1 in every scene, at least 99.9% of pixels exact; the 99% floor
  // below catches a systematic difference that stays within the tolerance.
  testing::expectImagesMatch(GetParam().name, ours, mesa, 2, 0.99);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MesaPhong, ::testing::ValuesIn(testing::phongScenes()),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace lightlab
