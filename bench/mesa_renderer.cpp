#include "mesa_renderer.h"

#define GL_GLEXT_PROTOTYPES 1  // libOSMesa exports the GL 1.5 buffer and GL 2.0 shader entry points
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include "gl_state.h"
#include "osmesa_context.h"
#include "phong_glsl.h"

namespace lightlab::bench {
namespace {

// Phong's fragment stage: lighting/shade.cpp's equation (GL 2.1 §2.14.1 per fragment, Blinn
// half vector) over N_LIGHTS enabled lights held in uniform arrays (the fixed-function
// gl_LightSource[] stops at 8), then the texture environment and the colour sum as
// raster/pipeline.cpp applies them, after phong_glsl.h (shared with mesa_phong_test.cpp).
constexpr const char* kFragmentShader = R"(
uniform vec4 lightPosition[N_LIGHTS];
uniform vec3 lightAmbient[N_LIGHTS];
uniform vec3 lightDiffuse[N_LIGHTS];
uniform vec3 lightSpecular[N_LIGHTS];
uniform vec3 lightSpotDirection[N_LIGHTS];
uniform float lightSpotCutoff[N_LIGHTS];     // degrees; 180 = not a spot
uniform float lightSpotCosCutoff[N_LIGHTS];
uniform float lightSpotExponent[N_LIGHTS];
uniform vec3 lightAttenuation[N_LIGHTS];     // constant, linear, quadratic
uniform vec3 globalAmbient;
uniform bool localViewer;
uniform bool twoSide;
uniform bool separateSpecular;
uniform bool textured;
uniform int texEnv;  // 0 modulate, 1 replace, 2 decal
uniform sampler2D tex;
uniform Mat frontMaterial;
uniform Mat backMaterial;

// Primary (rgb, alpha = diffuse alpha) and secondary colour of one side, each clamped.
void lightSide(Mat m, vec3 n, out vec4 primaryOut, out vec3 secondaryOut) {
  vec3 primary = m.emission.rgb + m.ambient.rgb * globalAmbient;
  vec3 secondary = vec3(0.0);
  vec3 toEye = localViewer ? safeNormalize(-pEye) : vec3(0.0, 0.0, 1.0);
  for (int i = 0; i < N_LIGHTS; ++i) {
    vec4 lp = lightPosition[i];
    vec3 vp;
    float att = 1.0;
    if (lp.w == 0.0) {
      vp = safeNormalize(lp.xyz);
    } else {
      vec3 toLight = lp.xyz / lp.w - pEye;
      float d = length(toLight);
      vp = d > 0.0 ? toLight / d : vec3(0.0);
      att = 1.0 / (lightAttenuation[i].x + lightAttenuation[i].y * d +
                   lightAttenuation[i].z * d * d);
    }
    float spot = 1.0;
    if (lightSpotCutoff[i] != 180.0) {  // directional lights too
      float cosAngle = dot(-vp, safeNormalize(lightSpotDirection[i]));
      spot = cosAngle >= lightSpotCosCutoff[i]
                 ? powLimit(max(cosAngle, 0.0), lightSpotExponent[i])
                 : 0.0;
    }
    float nDotL = max(dot(n, vp), 0.0);
    float specularDot = max(dot(n, safeNormalize(vp + toEye)), 0.0);
    float f = nDotL != 0.0 ? powLimit(specularDot, m.shininess) : 0.0;
    float scale = att * spot;
    if (scale == 0.0) continue;  // contributes nothing, not even 0 * inf
    primary += scale * m.ambient.rgb * lightAmbient[i];
    primary += scale * nDotL * m.diffuse.rgb * lightDiffuse[i];
    vec3 s = scale * f * m.specular.rgb * lightSpecular[i];
    if (separateSpecular) secondary += s; else primary += s;
  }
  primaryOut = vec4(clamp01(primary), clamp01(m.diffuse.a));
  secondaryOut = clamp01(secondary);
}

void main() {
  float len = length(nEye);
  vec3 n = len > 0.0 ? nEye / len : nEye;
  vec4 primary;
  vec3 secondary;
  if (twoSide && !gl_FrontFacing) lightSide(backMaterial, -n, primary, secondary);
  else lightSide(frontMaterial, n, primary, secondary);
  if (textured) {
    vec4 t = texture2D(tex, st);
    if (texEnv == 0) primary *= t;
    else if (texEnv == 1) primary = t;
    else primary = vec4(primary.rgb * (1.0 - t.a) + t.rgb * t.a, primary.a);
  }
  gl_FragColor = vec4(clamp01(primary.rgb + secondary), clamp01(primary.a));
}
)";

struct MeshBuffers {
  GLuint positions = 0, normals = 0, texcoords = 0, colors = 0, indices = 0;
  GLsizei indexCount = 0;
};

template <typename T>
GLuint upload(GLenum target, const std::vector<T>& data) {
  if (data.empty()) return 0;
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(target, b);
  glBufferData(target, GLsizeiptr(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
  return b;
}

struct MaterialLocations {
  GLint ambient, diffuse, specular, emission, shininess;
};

}  // namespace

struct MesaRenderer::Impl {
  explicit Impl(const Scene& s) : scene(s), context(s.width, s.height) {
    if (s.shading == Shading::Interpolated) {
      throw std::runtime_error("the Mesa side draws Flat, Gouraud and Phong, not Interpolated");
    }
    phong = s.shading == Shading::Phong;
    if (phong && s.fog) throw std::runtime_error("the Phong program does not implement fog");
    if (phong) {
      testing::setFrame(s);
      makeProgram();
    } else {
      if (s.lighting.lights.size() > 8) {
        throw std::runtime_error("fixed-function lighting has 8 lights; this scene has more");
      }
      testing::setFixedFunction(s);
      if (s.fog) {
        const GLint modes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, modes[int(s.fog->mode)]);
        glFogf(GL_FOG_DENSITY, s.fog->density);
        glFogf(GL_FOG_START, s.fog->start);
        glFogf(GL_FOG_END, s.fog->end);
        glFogfv(GL_FOG_COLOR, glm::value_ptr(s.fog->color));
      }
    }
    if (s.blend.enabled) {  // the scene's blending, as glBlendFunc / glBlendEquation set it
      static constexpr GLenum kFactors[] = {GL_ZERO,
                                            GL_ONE,
                                            GL_SRC_COLOR,
                                            GL_ONE_MINUS_SRC_COLOR,
                                            GL_DST_COLOR,
                                            GL_ONE_MINUS_DST_COLOR,
                                            GL_SRC_ALPHA,
                                            GL_ONE_MINUS_SRC_ALPHA,
                                            GL_DST_ALPHA,
                                            GL_ONE_MINUS_DST_ALPHA,
                                            GL_CONSTANT_COLOR,
                                            GL_ONE_MINUS_CONSTANT_COLOR,
                                            GL_CONSTANT_ALPHA,
                                            GL_ONE_MINUS_CONSTANT_ALPHA,
                                            GL_SRC_ALPHA_SATURATE};
      static constexpr GLenum kEquations[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT,
                                              GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
      glEnable(GL_BLEND);
      glBlendFunc(kFactors[int(s.blend.src)], kFactors[int(s.blend.dst)]);
      glBlendEquation(kEquations[int(s.blend.equation)]);
      glBlendColor(float(s.blend.color[0]) / 255.0f, float(s.blend.color[1]) / 255.0f,
                   float(s.blend.color[2]) / 255.0f, float(s.blend.color[3]) / 255.0f);
    }
    for (const Object& o : s.objects) {
      if (phong && o.colorMaterial.enabled) {
        throw std::runtime_error("the Phong program does not implement colour material");
      }
      const Mesh* m = o.mesh.get();
      if (buffers.count(m) == 0) {
        MeshBuffers b;
        b.positions = upload(GL_ARRAY_BUFFER, m->positions);
        b.normals = upload(GL_ARRAY_BUFFER, m->normals);
        b.texcoords = upload(GL_ARRAY_BUFFER, m->texcoords);
        b.colors = upload(GL_ARRAY_BUFFER, m->colors);
        b.indices = upload(GL_ELEMENT_ARRAY_BUFFER, m->indices);
        b.indexCount = GLsizei(m->indices.size());
        buffers[m] = b;
      }
      GLuint texture = 0;
      if (o.texture) {
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        testing::setTextureImage(*o.texture);
      }
      textures.push_back(texture);
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    check("setup");
  }

  void check(const char* where) const {
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
      throw std::runtime_error(fmt::format("GL error {:#x} in {}", e, where));
    }
  }

  void makeProgram() {
    // The enabled lights only; at least one array element (a black light adds nothing).
    std::vector<Light> lights;
    for (const Light& l : eyeLighting(scene).lights) {
      if (l.enabled()) lights.push_back(l);
    }
    if (lights.empty()) lights.push_back(Light());
    const int n = int(lights.size());
    program = testing::linkProgram(testing::kPhongVertexShader,
                                   fmt::format("#version 120\n#define N_LIGHTS {}\n{}\n{}", n,
                                               testing::kPhongFragmentCommon, kFragmentShader));
    glUseProgram(program);
    auto loc = [&](const std::string& name) { return glGetUniformLocation(program, name.c_str()); };
    std::vector<glm::vec4> position;
    std::vector<glm::vec3> ambient, diffuse, specular, spotDirection, attenuation;
    std::vector<float> cutoff, cosCutoff, exponent;
    for (const Light& l : lights) {
      position.push_back(l.position());
      ambient.emplace_back(l.ambient());
      diffuse.emplace_back(l.diffuse());
      specular.emplace_back(l.specular());
      spotDirection.push_back(l.spotDirection());
      attenuation.emplace_back(l.constantAttenuation(), l.linearAttenuation(),
                               l.quadraticAttenuation());
      cutoff.push_back(l.spotCutoff());
      cosCutoff.push_back(l.cosSpotCutoff());
      exponent.push_back(l.spotExponent());
    }
    glUniform4fv(loc("lightPosition"), n, glm::value_ptr(position[0]));
    glUniform3fv(loc("lightAmbient"), n, glm::value_ptr(ambient[0]));
    glUniform3fv(loc("lightDiffuse"), n, glm::value_ptr(diffuse[0]));
    glUniform3fv(loc("lightSpecular"), n, glm::value_ptr(specular[0]));
    glUniform3fv(loc("lightSpotDirection"), n, glm::value_ptr(spotDirection[0]));
    glUniform3fv(loc("lightAttenuation"), n, glm::value_ptr(attenuation[0]));
    glUniform1fv(loc("lightSpotCutoff"), n, cutoff.data());
    glUniform1fv(loc("lightSpotCosCutoff"), n, cosCutoff.data());
    glUniform1fv(loc("lightSpotExponent"), n, exponent.data());
    const LightModel& lm = scene.lighting.model;
    glUniform3fv(loc("globalAmbient"), 1, glm::value_ptr(glm::vec3(lm.ambient())));
    glUniform1i(loc("localViewer"), lm.localViewer);
    glUniform1i(loc("twoSide"), lm.twoSide);
    glUniform1i(loc("separateSpecular"), lm.colorControl == ColorControl::SeparateSpecularColor);
    glUniform1i(loc("normalizeNormal"), scene.raster.normalize);
    glUniform1i(loc("rescaleNormal"), scene.raster.rescaleNormal);
    glUniform1i(loc("tex"), 0);
    for (auto [name, m] : {std::pair{"frontMaterial", &front}, std::pair{"backMaterial", &back}}) {
      const std::string p = name;
      *m = {loc(p + ".ambient"), loc(p + ".diffuse"), loc(p + ".specular"), loc(p + ".emission"),
            loc(p + ".shininess")};
    }
    textured = loc("textured");
    texEnv = loc("texEnv");
    check("program");
  }

  static void setUniformMaterial(const MaterialLocations& l, const Material& m) {
    glUniform4fv(l.ambient, 1, glm::value_ptr(m.ambient()));
    glUniform4fv(l.diffuse, 1, glm::value_ptr(m.diffuse()));
    glUniform4fv(l.specular, 1, glm::value_ptr(m.specular()));
    glUniform4fv(l.emission, 1, glm::value_ptr(m.emission()));
    glUniform1f(l.shininess, m.shininess());
  }

  void renderFrame() {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
      const Object& o = scene.objects[oi];
      if (phong) {
        setUniformMaterial(front, o.front);
        setUniformMaterial(back, o.back);
        glUniform1i(textured, textures[oi] != 0);
        glUniform1i(texEnv, o.texEnv == TexEnvMode::Modulate  ? 0
                            : o.texEnv == TexEnvMode::Replace ? 1
                                                              : 2);
      } else {
        testing::setObjectMaterials(o);
      }
      if (textures[oi] != 0) {
        glBindTexture(GL_TEXTURE_2D, textures[oi]);
        if (!phong) testing::enableTexturing(o.texEnv);
      } else if (!phong) {
        glDisable(GL_TEXTURE_2D);
      }
      testing::loadModelview(scene, o);
      const MeshBuffers& b = buffers.at(o.mesh.get());
      glBindBuffer(GL_ARRAY_BUFFER, b.positions);
      glVertexPointer(3, GL_FLOAT, 0, nullptr);
      glEnableClientState(GL_VERTEX_ARRAY);
      glBindBuffer(GL_ARRAY_BUFFER, b.normals);
      glNormalPointer(GL_FLOAT, 0, nullptr);
      glEnableClientState(GL_NORMAL_ARRAY);
      if (b.texcoords != 0) {
        glBindBuffer(GL_ARRAY_BUFFER, b.texcoords);
        glTexCoordPointer(2, GL_FLOAT, 0, nullptr);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      } else {
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
      }
      if (b.colors != 0) {
        glBindBuffer(GL_ARRAY_BUFFER, b.colors);
        glColorPointer(4, GL_FLOAT, 0, nullptr);
        glEnableClientState(GL_COLOR_ARRAY);
      } else {
        glDisableClientState(GL_COLOR_ARRAY);
        glColor4fv(glm::value_ptr(o.color));
      }
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);
      glDrawElements(GL_TRIANGLES, b.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    glFinish();
  }

  const Scene& scene;
  testing::OsMesaContext context;
  bool phong = false;
  GLuint program = 0;
  MaterialLocations front{}, back{};
  GLint textured = -1, texEnv = -1;
  std::map<const Mesh*, MeshBuffers> buffers;
  std::vector<GLuint> textures;  // per object; 0 = none
};

MesaRenderer::MesaRenderer(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {}
MesaRenderer::~MesaRenderer() = default;

void MesaRenderer::renderFrame() {
  impl_->renderFrame();
  impl_->check("frame");
}

Image MesaRenderer::image() const {
  return Image::fromBottomUp(impl_->context.pixels().data(), impl_->context.width(),
                             impl_->context.height());
}

std::string MesaRenderer::rendererString() const {
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}
std::string MesaRenderer::versionString() const {
  return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

}  // namespace lightlab::bench
