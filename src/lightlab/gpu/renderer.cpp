#include "lightlab/gpu/renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cstring>
#include <map>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/geometry/normals.h"
#include "lightlab/gpu/shadows.h"
#include "lightlab/gpu/uniforms.h"
#include "lightlab/lighting/normals.h"

namespace lightlab::gpu {
namespace {

// The same checks and messages as raster::render's, so both renderers reject the same scenes.

// The line numbers an info log points at: Mesa writes "0:12(5): error", others "0(12) :" or
// "ERROR: 0:12:". At most three, in order of appearance.
std::vector<int> logLines(const std::string& log) {
  std::vector<int> lines;
  for (std::size_t i = 0; i + 2 < log.size() && lines.size() < 3; ++i) {
    if (log[i] != '0' || (log[i + 1] != ':' && log[i + 1] != '(')) continue;
    if (i > 0 && std::isdigit(static_cast<unsigned char>(log[i - 1]))) continue;
    std::size_t j = i + 2;
    int n = 0;
    while (j < log.size() && std::isdigit(static_cast<unsigned char>(log[j])) && n < 1000000) {
      n = n * 10 + (log[j] - '0');
      ++j;
    }
    if (j == i + 2) continue;
    if (std::find(lines.begin(), lines.end(), n) == lines.end()) lines.push_back(n);
    i = j;
  }
  return lines;
}

std::string sourceLine(const std::string& source, int line) {
  std::istringstream in(source);
  std::string text;
  for (int i = 1; std::getline(in, text); ++i) {
    if (i == line) return text;
  }
  return "(no such line)";
}

GLuint compileShader(GLenum stage, const std::string& source, const std::string& what) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
  log.resize(std::strlen(log.c_str()));
  glDeleteShader(shader);
  std::string message = fmt::format("{} shader of {} failed to compile:\n{}",
                                    stage == GL_VERTEX_SHADER ? "vertex" : "fragment", what, log);
  for (const int line : logLines(log)) {
    message += fmt::format("\n  line {}: {}", line, sourceLine(source, line));
  }
  throw ShaderError(message);
}

struct Program {
  GLuint id = 0;
  GLint viewFromObject = -1, clipFromView = -1, normalMatrix = -1, normalScale = -1;
};

struct GpuMesh {
  std::weak_ptr<const Mesh> source;  // expired: the mesh is gone, its address may be reused
  GLuint vao = 0;
  std::array<GLuint, 5> buffers{};  // positions, normals, colours, texcoords, indices
  GLsizei count = 0;                // indices (indexed) or vertices (expanded)
  bool indexed = true;
  bool hasColors = false, hasTexcoords = false;
};

struct GpuTexture {
  std::weak_ptr<const Texture> source;
  GLuint id = 0;
};

// The state draw() changes that a caller (a UI drawn with the same context) cares about, read
// on construction and put back on destruction.
class SavedState {
 public:
  /// shadowUnits: the texture units after kShadowUnit whose 2D-array bindings draw() changes.
  SavedState(bool desktop, int shadowUnits) : desktop_(desktop) {
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer_);
    glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniformBuffer_);
    for (GLuint i = 0; i < ubo_.size(); ++i) {
      glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, i, &ubo_[i].buffer);
      GLint64 v = 0;
      glGetInteger64i_v(GL_UNIFORM_BUFFER_START, i, &v);
      ubo_[i].start = v;
      glGetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, i, &v);
      ubo_[i].size = v;
    }
    glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture0_);
    arrays_.resize(std::size_t(shadowUnits));
    for (int k = 0; k < shadowUnits; ++k) {
      glActiveTexture(GLenum(GL_TEXTURE0 + kShadowUnit + unsigned(k)));
      glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &arrays_[std::size_t(k)]);
    }
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer_);
    glGetIntegerv(GL_VIEWPORT, viewport_.data());
    glGetIntegerv(GL_SCISSOR_BOX, scissorBox_.data());
    glGetIntegerv(GL_DEPTH_FUNC, &depthFunc_);
    glGetIntegerv(GL_CULL_FACE_MODE, &cullFaceMode_);
    glGetIntegerv(GL_FRONT_FACE, &frontFace_);
    glGetFloatv(GL_DEPTH_RANGE, depthRange_.data());
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, &clearDepth_);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clearColor_.data());
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
    glGetBooleanv(GL_COLOR_WRITEMASK, colorMask_.data());
    for (std::size_t i = 0; i < kCaps.size(); ++i) enabled_[i] = glIsEnabled(kCaps[i]);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpackAlignment_);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &unpackRowLength_);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &unpackSkipRows_);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &unpackSkipPixels_);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpackBuffer_);
    if (desktop_) {
      // Desktop-only state a UI may leave set: wireframe, and sRGB encoding on write.
      glGetIntegerv(GL_POLYGON_MODE, polygonMode_.data());
      framebufferSrgb_ = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    }
  }
  ~SavedState() {
    glUseProgram(GLuint(program_));
    glBindVertexArray(GLuint(vao_));
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer_));
    for (GLuint i = 0; i < ubo_.size(); ++i) {
      const Binding& b = ubo_[i];
      if (b.size > 0) {
        glBindBufferRange(GL_UNIFORM_BUFFER, i, GLuint(b.buffer), GLintptr(b.start),
                          GLsizeiptr(b.size));
      } else {
        glBindBufferBase(GL_UNIFORM_BUFFER, i, GLuint(b.buffer));
      }
    }
    glBindBuffer(GL_UNIFORM_BUFFER, GLuint(uniformBuffer_));
    for (std::size_t k = 0; k < arrays_.size(); ++k) {
      glActiveTexture(GLenum(GL_TEXTURE0 + kShadowUnit + unsigned(k)));
      glBindTexture(GL_TEXTURE_2D_ARRAY, GLuint(arrays_[k]));
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFramebuffer_));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, GLuint(texture0_));
    glActiveTexture(GLenum(activeTexture_));
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    glScissor(scissorBox_[0], scissorBox_[1], scissorBox_[2], scissorBox_[3]);
    glDepthFunc(GLenum(depthFunc_));
    glCullFace(GLenum(cullFaceMode_));
    glFrontFace(GLenum(frontFace_));
    if (desktop_) {
      glDepthRange(double{depthRange_[0]}, double{depthRange_[1]});
      glClearDepth(double{clearDepth_});
    } else {
      glDepthRangef(depthRange_[0], depthRange_[1]);
      glClearDepthf(clearDepth_);
    }
    glClearColor(clearColor_[0], clearColor_[1], clearColor_[2], clearColor_[3]);
    glDepthMask(depthMask_);
    glColorMask(colorMask_[0], colorMask_[1], colorMask_[2], colorMask_[3]);
    for (std::size_t i = 0; i < kCaps.size(); ++i) {
      if (enabled_[i] == GL_TRUE) {
        glEnable(kCaps[i]);
      } else {
        glDisable(kCaps[i]);
      }
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpackAlignment_);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, unpackRowLength_);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, unpackSkipRows_);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, unpackSkipPixels_);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, GLuint(unpackBuffer_));
    if (desktop_) {
      glPolygonMode(GL_FRONT_AND_BACK, GLenum(polygonMode_[0]));
      if (framebufferSrgb_ == GL_TRUE) glEnable(GL_FRAMEBUFFER_SRGB);
    }
  }
  SavedState(const SavedState&) = delete;
  SavedState& operator=(const SavedState&) = delete;

 private:
  static constexpr std::array<GLenum, 6> kCaps = {GL_SCISSOR_TEST, GL_DEPTH_TEST,
                                                  GL_CULL_FACE,    GL_BLEND,
                                                  GL_STENCIL_TEST, GL_POLYGON_OFFSET_FILL};
  struct Binding {
    GLint buffer = 0;
    GLint64 start = 0, size = 0;
  };
  bool desktop_;
  GLint program_ = 0, vao_ = 0, arrayBuffer_ = 0, uniformBuffer_ = 0;
  std::array<Binding, 4> ubo_{};
  GLint activeTexture_ = GL_TEXTURE0, texture0_ = 0;
  std::vector<GLint> arrays_;  // units kShadowUnit…: GL_TEXTURE_BINDING_2D_ARRAY
  GLint drawFramebuffer_ = 0;
  std::array<GLint, 4> viewport_{}, scissorBox_{};
  GLint depthFunc_ = GL_LESS, cullFaceMode_ = GL_BACK, frontFace_ = GL_CCW;
  std::array<GLfloat, 2> depthRange_{};
  GLfloat clearDepth_ = 1.0f;
  std::array<GLfloat, 4> clearColor_{};
  GLboolean depthMask_ = GL_TRUE;
  std::array<GLboolean, 4> colorMask_{};
  std::array<GLboolean, kCaps.size()> enabled_{};
  GLint unpackAlignment_ = 4, unpackRowLength_ = 0, unpackSkipRows_ = 0, unpackSkipPixels_ = 0;
  GLint unpackBuffer_ = 0;
  std::array<GLint, 2> polygonMode_{GL_FILL, GL_FILL};
  GLboolean framebufferSrgb_ = GL_FALSE;
};

GLenum toGl(DepthFunc f) {
  constexpr GLenum kFuncs[] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                               GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  return kFuncs[int(f)];
}

// The scene's viewport at (viewportX, viewportY), scissored to it, with the state raster::render
// assumes (no blending, stencil, polygon offset or sRGB; filled polygons; all channels and depth
// written), the scene's depth range, then cleared to its clear colour and depth.
void clearViewport(const Scene& scene, bool desktop, int viewportX, int viewportY) {
  glViewport(viewportX, viewportY, scene.width, scene.height);
  glScissor(viewportX, viewportY, scene.width, scene.height);
  glEnable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_POLYGON_OFFSET_FILL);
  if (desktop) {
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_FRAMEBUFFER_SRGB);  // colours are written as computed, as raster::render does
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  const RasterState& r = scene.raster;
  // glDepthRange and glClearDepth clamp to [0, 1] themselves (GL 2.1 §2.11.1, §4.2.3).
  if (desktop) {
    glDepthRange(double{r.depthNear}, double{r.depthFar});
    glClearDepth(double{r.clearDepth});
  } else {
    glDepthRangef(r.depthNear, r.depthFar);
    glClearDepthf(r.clearDepth);
  }
  const glm::vec4& cc = scene.clearColor;
  glClearColor(cc.r, cc.g, cc.b, cc.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// The depth test, culling and front face of `r`.
void setRasterState(const RasterState& r) {
  if (r.depthTest) {
    glEnable(GL_DEPTH_TEST);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  glDepthFunc(toGl(r.depthFunc));
  if (r.cull == CullMode::None) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(r.cull == CullMode::Back    ? GL_BACK
               : r.cull == CullMode::Front ? GL_FRONT
                                           : GL_FRONT_AND_BACK);
  }
  glFrontFace(r.frontFace == FrontFace::CounterClockwise ? GL_CCW : GL_CW);
}

}  // namespace

unsigned compileProgram(const ShaderSource& source, const std::string& what,
                        const char* const* feedbackVaryings, int feedbackCount) {
  const GLuint vs = compileShader(GL_VERTEX_SHADER, source.vertex, what);
  GLuint fs = 0;
  try {
    fs = compileShader(GL_FRAGMENT_SHADER, source.fragment, what);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  if (feedbackVaryings != nullptr) {
    glTransformFeedbackVaryings(program, feedbackCount, feedbackVaryings, GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(program);
  glDetachShader(program, vs);
  glDetachShader(program, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(std::size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    glDeleteProgram(program);
    throw ShaderError(fmt::format("program {} failed to link:\n{}", what, log));
  }
  // GLSL 3.30 and ES 3.00 have no layout(binding = N): blocks get their binding points here.
  const std::pair<const char*, GLuint> blocks[] = {{"Lights", kLightsBinding},
                                                   {"Materials", kMaterialsBinding},
                                                   {"LightModel", kLightModelBinding},
                                                   {"Shadows", kShadowsBinding}};
  for (const auto& [blockName, binding] : blocks) {
    const GLuint index = glGetUniformBlockIndex(program, blockName);
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(program, index, binding);
  }
  return program;
}

struct Renderer::Impl {
  GlslDialect dialect;
  bool desktop = true;
  std::map<ShaderKey, Program> programs;
  std::map<std::pair<const Mesh*, bool>, GpuMesh> meshes;  // (mesh, expanded)
  std::map<const Texture*, GpuTexture> textures;
  GLuint lightsUbo = 0, materialsUbo = 0, lightModelUbo = 0, shadowsUbo = 0;
  ShadowMaps shadows;
  GLint maxVaryingComponents = 60, maxTextureUnits = 16;
  GLuint fbo = 0, colorRb = 0, depthRb = 0;
  int fboWidth = 0, fboHeight = 0;
  GLint maxUniformBlockSize = 16384;

  const Program& program(const ShaderKey& key) {
    auto it = programs.find(key);
    if (it != programs.end()) return it->second;
    // Shadow maps: a sampler per light with maps besides the texture's, and the shares' varyings.
    if (key.shadowCount() > 0 && key.shadowCount() + int(kShadowUnit) > maxTextureUnits) {
      throw std::invalid_argument(fmt::format(
          "{} lights cast shadow maps; this OpenGL context's fragment stage samples at most {} "
          "(GL_MAX_TEXTURE_IMAGE_UNITS {}, one kept for the object's texture)",
          key.shadowCount(), maxTextureUnits - int(kShadowUnit), maxTextureUnits));
    }
    if (const int vectors = shareVaryingVectors(key); 4 * vectors > maxVaryingComponents) {
      throw std::invalid_argument(fmt::format(
          "{} shading with {} lights casting shadow maps{}{} needs {} varying vectors; this "
          "OpenGL context passes {} (GL_MAX_VARYING_COMPONENTS {}): use fewer lights with "
          "shadows, or Phong shading",
          nameOf(kShadingNames, key.shading), key.shadowCount(), key.twoSide ? ", two-sided" : "",
          key.separateSpecular ? ", separate specular" : "", vectors, maxVaryingComponents / 4,
          maxVaryingComponents));
    }
    Program p;
    p.id = compileProgram(generateShaders(key, dialect), fmt::format("[{}]", describe(key)));
    p.viewFromObject = glGetUniformLocation(p.id, "viewFromObject");
    p.clipFromView = glGetUniformLocation(p.id, "clipFromView");
    p.normalMatrix = glGetUniformLocation(p.id, "normalMatrix");
    p.normalScale = glGetUniformLocation(p.id, "normalScale");
    if (const GLint tex = glGetUniformLocation(p.id, "tex"); tex >= 0) {
      glUseProgram(p.id);
      glUniform1i(tex, 0);
    }
    for (int k = 0; k < key.shadowCount(); ++k) {
      const GLint map = glGetUniformLocation(p.id, fmt::format("shadowMap{}", k).c_str());
      glUseProgram(p.id);
      if (map >= 0) glUniform1i(map, GLint(kShadowUnit) + k);
    }
    return programs.emplace(key, p).first->second;
  }

  // Per frame: the enabled lights (packed, eye space) and the light model into their uniform
  // blocks, the materials block bound (drawObject fills it), texture unit 0 active.
  void bindFrameUniforms(const std::vector<LightStd140>& lights, const LightModel& lightModel) {
    if (!lights.empty()) {
      glBindBuffer(GL_UNIFORM_BUFFER, lightsUbo);
      glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(lights.size() * sizeof(LightStd140)),
                   lights.data(), GL_STREAM_DRAW);
      glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lightsUbo);
    }
    const LightModelStd140 model = packLightModel(lightModel);
    glBindBuffer(GL_UNIFORM_BUFFER, lightModelUbo);
    glBufferData(GL_UNIFORM_BUFFER, sizeof model, &model, GL_STREAM_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightModelBinding, lightModelUbo);
    glBindBufferBase(GL_UNIFORM_BUFFER, kMaterialsBinding, materialsUbo);
    // Shadow maps: block Shadows and each light's depth texture on its unit.
    if (!shadows.textures().empty()) {
      const std::vector<unsigned char>& block = shadows.block();
      glBindBuffer(GL_UNIFORM_BUFFER, shadowsUbo);
      glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.size()), block.data(), GL_STREAM_DRAW);
      glBindBufferBase(GL_UNIFORM_BUFFER, kShadowsBinding, shadowsUbo);
      for (std::size_t k = 0; k < shadows.textures().size(); ++k) {
        glActiveTexture(GLenum(GL_TEXTURE0 + kShadowUnit + k));
        glBindTexture(GL_TEXTURE_2D_ARRAY, shadows.textures()[k]);
      }
    }
    glActiveTexture(GL_TEXTURE0);
  }

  // Draws one object (a non-empty mesh) of `scene` with its program, transforms, materials and
  // texture, after bindFrameUniforms.
  void drawObject(const Scene& scene, const Object& obj, const glm::mat4& clipFromView) {
    const RasterState& r = scene.raster;
    const ShaderKey key = makeShaderKey(scene, obj);
    const Program& p = program(key);
    glUseProgram(p.id);
    // The same float products as render.cpp, computed once on the CPU.
    const glm::mat4 viewFromObject = scene.camera.viewFromWorld * obj.worldFromObject;
    const NormalTransform nt = makeNormalTransform(viewFromObject, r.normalize, r.rescaleNormal);
    glUniformMatrix4fv(p.viewFromObject, 1, GL_FALSE, glm::value_ptr(viewFromObject));
    glUniformMatrix4fv(p.clipFromView, 1, GL_FALSE, glm::value_ptr(clipFromView));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(nt.matrix));
    glUniform1f(p.normalScale, nt.rescale);
    const MaterialsStd140 materials = packMaterials(obj.front, obj.back);
    glBindBuffer(GL_UNIFORM_BUFFER, materialsUbo);
    glBufferData(GL_UNIFORM_BUFFER, sizeof materials, &materials, GL_STREAM_DRAW);
    if (obj.texture) glBindTexture(GL_TEXTURE_2D, texture(obj.texture));

    const GpuMesh& m = mesh(obj.mesh, scene.shading == Shading::Interpolated);
    glBindVertexArray(m.vao);
    // Without per-vertex arrays, the current values: the object's colour, texcoord (0, 0).
    if (!m.hasColors) glVertexAttrib4fv(2, glm::value_ptr(obj.color));
    if (!m.hasTexcoords) glVertexAttrib4f(3, 0.0f, 0.0f, 0.0f, 1.0f);
    if (m.indexed) {
      glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
    } else {
      glDrawArrays(GL_TRIANGLES, 0, m.count);
    }
  }

  static void deleteMesh(GpuMesh& m) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(GLsizei(m.buffers.size()), m.buffers.data());
  }

  // Drops the GPU copies of meshes and textures that no longer exist.
  void prune() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (it->second.source.expired()) {
        deleteMesh(it->second);
        it = meshes.erase(it);
      } else {
        ++it;
      }
    }
    for (auto it = textures.begin(); it != textures.end();) {
      if (it->second.source.expired()) {
        glDeleteTextures(1, &it->second.id);
        it = textures.erase(it);
      } else {
        ++it;
      }
    }
  }

  const GpuMesh& mesh(const std::shared_ptr<const Mesh>& source, bool expanded) {
    const auto key = std::pair(source.get(), expanded);
    if (auto it = meshes.find(key); it != meshes.end()) return it->second;
    const Mesh& m = *source;
    GpuMesh g;
    g.source = source;
    g.indexed = !expanded;
    g.hasColors = !m.colors.empty();
    g.hasTexcoords = !m.texcoords.empty();
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec4> colors;
    std::vector<glm::vec2> texcoords;
    if (expanded) {
      // Interpolated shading: each corner carries its triangle's own normal (geometry's
      // faceNormal, in object space, zero for a degenerate triangle), as the CPU renderer.
      for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const std::uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
        const glm::vec3 n = faceNormal(m, t / 3);
        for (const std::uint32_t i : {i0, i1, i2}) {
          positions.push_back(m.positions[i]);
          normals.push_back(n);
          if (g.hasColors) colors.push_back(m.colors[i]);
          if (g.hasTexcoords) texcoords.push_back(m.texcoords[i]);
        }
      }
      g.count = GLsizei(positions.size());
    } else {
      g.count = GLsizei(m.indices.size());
    }
    const auto& p = expanded ? positions : m.positions;
    const auto& n = expanded ? normals : m.normals;
    const auto& c = expanded ? colors : m.colors;
    const auto& uv = expanded ? texcoords : m.texcoords;

    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(GLsizei(g.buffers.size()), g.buffers.data());
    auto attribute = [&](GLuint location, GLuint buffer, const void* data, std::size_t bytes,
                         GLint components) {
      glBindBuffer(GL_ARRAY_BUFFER, buffer);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
      glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
      glEnableVertexAttribArray(location);
    };
    attribute(0, g.buffers[0], p.data(), p.size() * sizeof(glm::vec3), 3);
    attribute(1, g.buffers[1], n.data(), n.size() * sizeof(glm::vec3), 3);
    if (g.hasColors) attribute(2, g.buffers[2], c.data(), c.size() * sizeof(glm::vec4), 4);
    if (g.hasTexcoords) attribute(3, g.buffers[3], uv.data(), uv.size() * sizeof(glm::vec2), 2);
    if (g.indexed) {
      // The element array binding is VAO state.
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.buffers[4]);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)),
                   m.indices.data(), GL_STATIC_DRAW);
    }
    glBindVertexArray(0);
    return meshes.emplace(key, g).first->second;
  }

  GLuint texture(const std::shared_ptr<const Texture>& source) {
    if (auto it = textures.find(source.get()); it != textures.end()) return it->second.id;
    const Texture& t = *source;
    GpuTexture g;
    g.source = source;
    glGenTextures(1, &g.id);
    glBindTexture(GL_TEXTURE_2D, g.id);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    // Row 0 of texels is t = 0, as glTexImage2D takes it. One level, no mipmaps: the
    // minification filter must not ask for any.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 t.texels.data());
    const GLint filter = t.filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    auto wrap = [](TextureWrap w) {
      return w == TextureWrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap(t.wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap(t.wrapT));
    return textures.emplace(source.get(), g).first->second.id;
  }
};

Renderer::Renderer(GlslDialect dialect) : impl_(std::make_unique<Impl>()), dialect_(dialect) {
  impl_->dialect = dialect;
  impl_->desktop = epoxy_is_desktop_gl();
  const int version = epoxy_gl_version();
  const int needed = impl_->desktop ? 33 : 30;
  if (version < needed) {
    throw std::runtime_error(fmt::format(
        "the GPU renderer needs OpenGL {} {}.{}; the context has {}.{}", impl_->desktop ? "" : "ES",
        needed / 10, needed % 10, version / 10, version % 10));
  }
  if (impl_->desktop != (dialect == GlslDialect::Gl330Core)) {
    throw std::runtime_error(fmt::format("GLSL dialect {} does not match the current context ({})",
                                         dialect == GlslDialect::Gl330Core ? "330 core" : "300 es",
                                         impl_->desktop ? "desktop OpenGL" : "OpenGL ES"));
  }
  glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &impl_->maxUniformBlockSize);
  GLint varyings = 0, fragmentInputs = 0;
  glGetIntegerv(GL_MAX_VARYING_COMPONENTS, &varyings);
  glGetIntegerv(GL_MAX_FRAGMENT_INPUT_COMPONENTS, &fragmentInputs);
  impl_->maxVaryingComponents = std::min(varyings, fragmentInputs);
  glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &impl_->maxTextureUnits);
  GLuint ubos[4];
  glGenBuffers(4, ubos);
  impl_->lightsUbo = ubos[0];
  impl_->materialsUbo = ubos[1];
  impl_->lightModelUbo = ubos[2];
  impl_->shadowsUbo = ubos[3];
}

Renderer::~Renderer() {
  for (auto& [key, p] : impl_->programs) glDeleteProgram(p.id);
  for (auto& [key, m] : impl_->meshes) Impl::deleteMesh(m);
  for (auto& [key, t] : impl_->textures) glDeleteTextures(1, &t.id);
  impl_->shadows.release();
  const GLuint ubos[4] = {impl_->lightsUbo, impl_->materialsUbo, impl_->lightModelUbo,
                          impl_->shadowsUbo};
  glDeleteBuffers(4, ubos);
  if (impl_->fbo != 0) {
    glDeleteFramebuffers(1, &impl_->fbo);
    glDeleteRenderbuffers(1, &impl_->colorRb);
    glDeleteRenderbuffers(1, &impl_->depthRb);
  }
}

std::size_t Renderer::programCount() const {
  return impl_->programs.size();
}
std::size_t Renderer::meshCount() const {
  return impl_->meshes.size();
}
std::size_t Renderer::textureCount() const {
  return impl_->textures.size();
}
std::size_t Renderer::shadowViewsDrawn() const {
  return impl_->shadows.viewsDrawn();
}
std::size_t Renderer::shadowViewsKept() const {
  return impl_->shadows.viewsKept();
}

void Renderer::draw(const Scene& scene, int viewportX, int viewportY) {
  validateScene(scene);
  drawValidated(scene, viewportX, viewportY);
}

void Renderer::drawValidated(const Scene& scene, int viewportX, int viewportY) {
  Impl& im = *impl_;
  const LightingState eyeLights = eyeLighting(scene);
  const std::vector<LightStd140> lights = packEnabledLights(eyeLights);
  if (lights.size() * sizeof(LightStd140) > std::size_t(im.maxUniformBlockSize)) {
    throw std::invalid_argument(fmt::format(
        "{} enabled lights need a {}-byte uniform block; this context allows {} bytes ({} lights)",
        lights.size(), lights.size() * sizeof(LightStd140), im.maxUniformBlockSize,
        std::size_t(im.maxUniformBlockSize) / sizeof(LightStd140)));
  }
  im.prune();
  const std::uint64_t shadowed = shadowMapLights(scene);
  const SavedState saved(im.desktop, std::popcount(shadowed));
  // The shadow maps that changed first, into their own framebuffer (then the caller's again).
  if (shadowed != 0 || !im.shadows.textures().empty()) {
    GLint drawFbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo);
    im.shadows.update(scene, eyeLights, im.desktop, [&](const std::shared_ptr<const Mesh>& mesh) {
      const GpuMesh& m = im.mesh(mesh, false);
      return std::pair<unsigned, int>(m.vao, int(m.count));
    });
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFbo));
  }
  clearViewport(scene, im.desktop, viewportX, viewportY);
  setRasterState(scene.raster);
  im.bindFrameUniforms(lights, scene.lighting.model);
  const float aspect = float(scene.width) / float(scene.height);
  const glm::mat4 clipFromView = scene.camera.clipFromView(aspect);
  for (const Object& obj : scene.objects) {
    if (!obj.mesh->indices.empty()) im.drawObject(scene, obj, clipFromView);
  }
}

Image Renderer::render(const Scene& scene) {
  validateScene(scene);
  Impl& im = *impl_;
  GLint maxRenderbuffer = 0;
  GLint maxViewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  const int limitX = std::min(maxRenderbuffer, maxViewport[0]);
  const int limitY = std::min(maxRenderbuffer, maxViewport[1]);
  if (scene.width > limitX || scene.height > limitY) {
    throw std::invalid_argument(
        fmt::format("scene size {}x{} exceeds what this OpenGL context renders: at most {}x{} "
                    "(GL_MAX_RENDERBUFFER_SIZE {}, GL_MAX_VIEWPORT_DIMS {}x{})",
                    scene.width, scene.height, limitX, limitY, maxRenderbuffer, maxViewport[0],
                    maxViewport[1]));
  }
  GLint drawFbo = 0, readFbo = 0, renderbuffer = 0, packAlignment = 4, packRowLength = 0,
        packBuffer = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFbo);
  glGetIntegerv(GL_RENDERBUFFER_BINDING, &renderbuffer);
  glGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
  glGetIntegerv(GL_PACK_ROW_LENGTH, &packRowLength);
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &packBuffer);
  struct Restore {
    GLint drawFbo, readFbo, renderbuffer, packAlignment, packRowLength, packBuffer;
    ~Restore() {
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFbo));
      glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(readFbo));
      glBindRenderbuffer(GL_RENDERBUFFER, GLuint(renderbuffer));
      glPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
      glPixelStorei(GL_PACK_ROW_LENGTH, packRowLength);
      glBindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(packBuffer));
    }
  } restore{drawFbo, readFbo, renderbuffer, packAlignment, packRowLength, packBuffer};

  if (im.fbo == 0 || im.fboWidth != scene.width || im.fboHeight != scene.height) {
    if (im.fbo == 0) {
      glGenFramebuffers(1, &im.fbo);
      glGenRenderbuffers(1, &im.colorRb);
      glGenRenderbuffers(1, &im.depthRb);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, im.colorRb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, scene.width, scene.height);
    glBindRenderbuffer(GL_RENDERBUFFER, im.depthRb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, scene.width, scene.height);
    glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, im.colorRb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, im.depthRb);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      im.fboWidth = im.fboHeight = 0;
      throw std::runtime_error(fmt::format(
          "the {}x{} RGBA8 + DEPTH24 framebuffer is incomplete (status {:#x}; out of memory?)",
          scene.width, scene.height, status));
    }
    im.fboWidth = scene.width;
    im.fboHeight = scene.height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  drawValidated(scene, 0, 0);
  std::vector<unsigned char> pixels(std::size_t(scene.width) * std::size_t(scene.height) * 4);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, scene.width, scene.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throw std::runtime_error(fmt::format("OpenGL error {:#x} while rendering", e));
  }
  return Image::fromBottomUp(pixels.data(), scene.width, scene.height);
}

}  // namespace lightlab::gpu
