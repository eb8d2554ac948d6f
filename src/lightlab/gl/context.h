// Context: the state machine of one OpenGL 1.x context over lightlab — current attributes,
// matrix stacks, lighting (the lighting core's LightingState), raster switches, textures, vertex
// arrays and display lists, with OpenGL's errors. glVertex runs the vertex stage (transform,
// shade() per vertex); glEnd assembles primitives (assembly.h) and hands them to a
// PrimitiveSink — normally a raster::Pipeline drawing into the context's Framebuffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <GL/gl.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/fixed/raster_state.h"
#include "lightlab/fixed/texture.h"
#include "lightlab/lighting/lighting_state.h"
#include "lightlab/lighting/normals.h"
#include "lightlab/raster/pipeline.h"

namespace lightlab::gl {

class Context;

/// A display-list entry: one recorded command, replayed against the context calling the list.
using Command = std::function<void(Context&)>;

/// Where assembled primitives go. The default sink is the context's raster::Pipeline; tests
/// install their own to count and inspect primitives.
class PrimitiveSink {
 public:
  virtual ~PrimitiveSink() = default;
  virtual void setState(const raster::PipelineState& state) = 0;
  virtual void triangle(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1,
                        const raster::PipelineVertex& v2, int provoking) = 0;
  virtual void line(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1) = 0;
  virtual void point(const raster::PipelineVertex& v) = 0;
};

/// A texture object (glBindTexture): level 0 as RGBA8 texels plus its parameters.
struct TextureObject {
  int width = 0;
  int height = 0;
  std::vector<glm::u8vec4> texels;  ///< row 0 at t = 0
  std::uint32_t levelsGiven = 0;    ///< bit i: glTexImage2D defined level i (completeness)
  GLenum minFilter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrapS = GL_REPEAT;
  GLenum wrapT = GL_REPEAT;
  /// What the pipeline samples, rebuilt after a change; null while the texture is incomplete.
  std::shared_ptr<const Texture> sampled;
  bool dirty = true;
  bool bound = false;  ///< glIsTexture: true once bound (glGenTextures only reserves the name)
};

/// The objects a share list shares between contexts (OSMesaCreateContext's sharelist).
struct SharedObjects {
  std::map<GLuint, std::vector<Command>> lists;
  std::map<GLuint, TextureObject> textures;  ///< name 0 is the default texture
  GLuint lastTextureName = 0;
};

/// glVertexPointer and friends: one client array.
struct ClientArray {
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
  bool enabled = false;
};

/// One array element read from the enabled client arrays (GL 2.1 §2.8, ArrayElement).
struct ArrayVertex {
  glm::vec4 position{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 color{1.0f};
  glm::vec4 texcoord{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  bool hasPosition = false, hasColor = false, hasTexcoord = false, hasNormal = false;
};

/// A glGet value before conversion to the caller's type (GL 2.1 §6.1.2).
struct QueryValue {
  enum class Kind { Boolean, Integer, Enum, Float, Normalized } kind = Kind::Integer;
  int count = 0;
  double v[16] = {};
};

inline constexpr int kMaxLights = 8;
inline constexpr int kMaxModelviewDepth = 32;   // Mesa's MAX_MODELVIEW_STACK_DEPTH
inline constexpr int kMaxProjectionDepth = 32;  // Mesa's MAX_PROJECTION_STACK_DEPTH
inline constexpr int kMaxTextureDepth = 10;     // Mesa's MAX_TEXTURE_STACK_DEPTH
inline constexpr int kMaxListNesting = 64;      // GL_MAX_LIST_NESTING (Mesa)
inline constexpr int kMaxTextureSize = 8192;
inline constexpr int kMaxViewport = 16384;

class Context {
 public:
  /// A context with OpenGL's initial state (GL 2.1 tables 6.5–6.35). depthBits 0: no depth
  /// buffer (the depth test then always passes, as GL specifies). shared: a share list's
  /// objects, or null for a fresh set.
  explicit Context(int depthBits = 24, std::shared_ptr<SharedObjects> shared = nullptr);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// Runs `command` now or, while a display list is being compiled (and not replayed), records
  /// it; under GL_COMPILE_AND_EXECUTE it also runs. Every command GL compiles into lists goes
  /// through here; the rest (glGet, client state, glGenLists ...) run directly.
  template <class F>
  void dispatch(F&& command) {
    if (compilingList_ != 0 && replayDepth_ == 0) {
      compiling_.emplace_back(command);
      if (listMode_ == GL_COMPILE) return;
    }
    command(*this);
  }

  // Errors ------------------------------------------------------------------------------------
  /// Records `e` unless an error is already pending (GL keeps the first until glGetError).
  void error(GLenum e);
  GLenum getError();
  bool insideBeginEnd() const { return inBegin_; }

  // Drawing surface ---------------------------------------------------------------------------
  /// Makes the colour/depth buffers width × height (each in [1, 16384]); keeps them when the
  /// size is unchanged. The first call sets the viewport to the whole surface (GL 2.1 §2.11.1).
  void bindSurface(int width, int height);
  bool hasSurface() const { return framebuffer_ != nullptr; }
  /// Flushes and gives the pipeline's framebuffer — the source of truth for pixels. Null
  /// before bindSurface.
  raster::Framebuffer* framebuffer();
  /// Called after glFlush/glFinish have rasterized everything (OSMesa copies out there).
  std::function<void()> onFlush;
  /// Test hook: primitives go here instead of the pipeline (null: back to the pipeline).
  void setSink(PrimitiveSink* sink) { testSink_ = sink; }
  /// Pipeline worker threads (0: every hardware thread); takes effect at the next bindSurface.
  void setThreads(int threads) { threads_ = threads; }
  raster::PipelineStats stats() const;
  /// Counts draws and clears that reached the framebuffer (to tell whether a copy is stale).
  std::uint64_t framebufferWrites() const { return framebufferWrites_; }

  // Begin/End and current attributes -----------------------------------------------------------
  void begin(GLenum mode);
  void end();
  void vertex(const glm::vec4& pObject);
  void normal(const glm::vec3& n) { normal_ = n; }
  void color(const glm::vec4& c);
  void texCoord(const glm::vec4& st) { texcoord_ = st; }
  const glm::vec4& currentColor() const { return color_; }
  const glm::vec3& currentNormal() const { return normal_; }

  // Lighting -----------------------------------------------------------------------------------
  /// glMaterialfv: params holds as many values as pname needs (paramCount).
  void material(GLenum face, GLenum pname, const GLfloat* params);
  void colorMaterial(GLenum face, GLenum mode);
  void light(GLenum light, GLenum pname, const GLfloat* params);
  void lightModel(GLenum pname, const GLfloat* params);
  /// False (and GL_INVALID_ENUM recorded) for a bad light, face or pname.
  bool getLight(GLenum light, GLenum pname, GLfloat* params);
  bool getMaterial(GLenum face, GLenum pname, GLfloat* params);
  /// Values pname takes (1, 3 or 4), 0 for an unknown pname: for copying caller arrays.
  static int lightParamCount(GLenum pname);
  static int materialParamCount(GLenum pname);
  static int lightModelParamCount(GLenum pname);
  const LightingState& lighting() const { return lighting_; }

  // Switches -----------------------------------------------------------------------------------
  void enable(GLenum cap, bool on);
  /// glIsEnabled; records GL_INVALID_ENUM and returns false for an unknown cap.
  bool isEnabled(GLenum cap);
  void shadeModel(GLenum mode);
  void frontFace(GLenum mode);
  void cullFace(GLenum mode);
  void depthFunc(GLenum func);
  void depthMask(bool on);
  void colorMask(bool r, bool g, bool b, bool a);
  void depthRange(double zNear, double zFar);
  void viewport(GLint x, GLint y, GLsizei width, GLsizei height);
  /// glPointSize / glLineWidth: stored and reported; points and lines draw 1 pixel wide.
  void pointSize(float size);
  void lineWidth(float width);
  void scissor(GLint x, GLint y, GLsizei width, GLsizei height);
  void clearColor(const glm::vec4& c);
  void clearDepth(double d);
  void clear(GLbitfield mask);

  // Matrices -------------------------------------------------------------------------------------
  void matrixMode(GLenum mode);
  void loadIdentity();
  void loadMatrix(const glm::mat4& m);
  /// Current = current · m (GL's right multiplication).
  void multMatrix(const glm::mat4& m);
  void pushMatrix();
  void popMatrix();
  void translate(float x, float y, float z);
  void rotate(float degrees, float x, float y, float z);
  void scale(float x, float y, float z);
  void frustum(double l, double r, double b, double t, double n, double f);
  void ortho(double l, double r, double b, double t, double n, double f);
  const glm::mat4& modelview() const { return modelview_.back(); }
  const glm::mat4& projection() const { return projection_.back(); }
  const glm::mat4& textureMatrix() const { return texture_.back(); }

  // Vertex arrays ------------------------------------------------------------------------------
  void vertexPointer(GLint size, GLenum type, GLsizei stride, const void* p);
  void normalPointer(GLenum type, GLsizei stride, const void* p);
  void colorPointer(GLint size, GLenum type, GLsizei stride, const void* p);
  void texCoordPointer(GLint size, GLenum type, GLsizei stride, const void* p);
  void clientState(GLenum array, bool on);
  /// Reads element i of every enabled array (at call time: display lists store the values).
  ArrayVertex fetch(GLint i) const;
  /// The elements DrawArrays(first, count) or DrawElements(indices) draw; empty on error.
  std::vector<ArrayVertex> fetchRange(GLint first, GLsizei count) const;
  std::vector<ArrayVertex> fetchIndexed(GLsizei count, GLenum type, const void* indices) const;
  /// glArrayElement with a fetched element: attributes, then the vertex (which draws).
  void arrayElement(const ArrayVertex& v);
  /// Begin(mode), the elements, End — DrawArrays/DrawElements after validation.
  void drawElements(GLenum mode, const std::vector<ArrayVertex>& vertices);

  // Display lists ------------------------------------------------------------------------------
  void newList(GLuint list, GLenum mode);
  void endList();
  void callList(GLuint list);
  GLuint genLists(GLsizei range);
  void deleteLists(GLuint list, GLsizei range);
  bool isList(GLuint list) const;
  /// Display lists in use by this context and any sharing it.
  const SharedObjects& shared() const { return *shared_; }
  /// The objects to share with a context created with this one as its share list.
  std::shared_ptr<SharedObjects> sharedObjects() const { return shared_; }
  int depthBits() const { return depthBits_; }

  // Textures -------------------------------------------------------------------------------------
  void genTextures(GLsizei n, GLuint* names);
  void deleteTextures(GLsizei n, const GLuint* names);
  void bindTexture(GLenum target, GLuint name);
  /// glTexImage2D after the pixels were unpacked (unpackTexImage) into RGBA8.
  void texImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                  GLint border, std::vector<glm::u8vec4> texels);
  /// The client's pixels as RGBA8 under the unpack alignment; nullopt (error recorded) when the
  /// format/type pair is unsupported. Null pixels give zero texels.
  std::optional<std::vector<glm::u8vec4>> unpackTexImage(GLsizei width, GLsizei height,
                                                         GLenum format, GLenum type,
                                                         const void* pixels);
  void texParameter(GLenum target, GLenum pname, GLint value);
  void texEnv(GLenum target, GLenum pname, GLint value);
  bool isTexture(GLuint name) const;

  // Queries and pixels ---------------------------------------------------------------------------
  /// glGet's value of pname; false (GL_INVALID_ENUM recorded) if unknown.
  bool query(GLenum pname, QueryValue& out);
  void pixelStore(GLenum pname, GLint value);
  void readPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  void* pixels);
  /// glFlush / glFinish: rasterize everything, then onFlush.
  void finish();

 private:
  struct PipelineSink;

  std::vector<glm::mat4>& currentStack();
  void matrixChanged();
  const NormalTransform& normalTransform();
  /// The pipeline state for a draw (forDraw: the scissor box bounded by the viewport) or a clear.
  raster::PipelineState pipelineState(bool forDraw);
  PrimitiveSink& sink();
  TextureObject* boundTextureObject();
  std::shared_ptr<const Texture> sampledTexture();
  void applyColorMaterial();
  /// Validates face: true for GL_FRONT, GL_BACK, GL_FRONT_AND_BACK.
  static bool isFace(GLenum face);

  // Errors and Begin/End.
  GLenum error_ = GL_NO_ERROR;
  bool inBegin_ = false;
  GLenum beginMode_ = GL_POINTS;
  std::vector<raster::PipelineVertex> batch_;

  // Current attributes (GL 2.1 table 6.5).
  glm::vec4 color_{1.0f};
  glm::vec3 normal_{0.0f, 0.0f, 1.0f};
  glm::vec4 texcoord_{0.0f, 0.0f, 0.0f, 1.0f};

  // Transformation (table 6.8).
  GLenum matrixMode_ = GL_MODELVIEW;
  std::vector<glm::mat4> modelview_{glm::mat4(1.0f)};
  std::vector<glm::mat4> projection_{glm::mat4(1.0f)};
  std::vector<glm::mat4> texture_{glm::mat4(1.0f)};
  raster::PixelRect viewport_{0, 0, 0, 0};
  bool viewportSet_ = false;
  double depthNear_ = 0.0, depthFar_ = 1.0;
  bool normalize_ = false, rescaleNormal_ = false;
  NormalTransform normalTransform_;
  bool normalTransformDirty_ = true;
  glm::mat4 clipFromObject_{1.0f};  ///< projection · modelview, rebuilt when either changes
  bool clipFromObjectDirty_ = true;

  // Lighting (tables 6.11–6.12).
  LightingState lighting_{kMaxLights};
  bool lightingOn_ = false;
  LightingVariant variant_ = LightingVariant::OpenGL;
  GLenum shadeModel_ = GL_SMOOTH;
  std::shared_ptr<const LightingState> lightingSnapshot_;

  // Rasterization and per-fragment switches (tables 6.13–6.21).
  bool cullFaceOn_ = false;
  GLenum cullFaceMode_ = GL_BACK;
  GLenum frontFace_ = GL_CCW;
  bool depthTest_ = false;
  GLenum depthFunc_ = GL_LESS;
  bool depthMask_ = true;
  glm::bvec4 colorMask_{true};
  bool scissorTest_ = false;
  raster::PixelRect scissor_{0, 0, 0, 0};
  float pointSize_ = 1.0f, lineWidth_ = 1.0f;
  glm::vec4 clearColor_{0.0f};
  double clearDepth_ = 1.0;
  bool texture2D_ = false;
  GLenum texEnvMode_ = GL_MODULATE;
  GLuint boundTexture_ = 0;
  /// Capabilities glEnable accepts and glIsEnabled reports but that draw no differently here.
  std::map<GLenum, bool> inertCaps_;
  int depthBits_ = 24;

  // Client state.
  ClientArray vertexArray_, normalArray_, colorArray_, texcoordArray_;
  GLint packAlignment_ = 4, unpackAlignment_ = 4;

  // Display lists.
  std::shared_ptr<SharedObjects> shared_;
  GLuint compilingList_ = 0;
  GLenum listMode_ = 0;
  std::vector<Command> compiling_;
  int replayDepth_ = 0;

  // The surface.
  std::unique_ptr<raster::Framebuffer> framebuffer_;
  std::unique_ptr<raster::Pipeline> pipeline_;
  std::unique_ptr<PipelineSink> pipelineSink_;
  PrimitiveSink* testSink_ = nullptr;
  int threads_ = 0;
  std::uint64_t framebufferWrites_ = 0;
};

}  // namespace lightlab::gl
