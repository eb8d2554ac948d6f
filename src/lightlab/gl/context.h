// Context: the state machine of one OpenGL 1.x context over lightlab — current attributes,
// matrix stacks, lighting (the lighting core's LightingState), raster switches, textures, vertex
// arrays and display lists, with OpenGL's errors. glVertex runs the vertex stage (transform,
// shade() per vertex); glEnd assembles primitives (assembly.h) and hands them to a
// PrimitiveSink — normally a raster::Pipeline drawing into the context's Framebuffer. Context's
// state is one struct per GL state group, and its methods one file per group (context_*.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <GL/gl.h>
#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/fixed/raster_state.h"
#include "lightlab/fixed/texture.h"
#include "lightlab/gl/attrib.h"
#include "lightlab/gl/clip_planes.h"
#include "lightlab/gl/context_fog.h"
#include "lightlab/gl/context_lines.h"
#include "lightlab/gl/eval.h"
#include "lightlab/gl/fragment_state.h"
#include "lightlab/gl/pixel_state.h"
#include "lightlab/gl/polygon_state.h"
#include "lightlab/gl/select.h"
#include "lightlab/gl/small_state.h"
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
  /// A segment of a strip, loop or polygon outline: continueStipple for those after the first,
  /// whose stipple goes on where the one before it ended (raster::Pipeline::line).
  virtual void stripLine(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1,
                         bool continueStipple) {
    (void)continueStipple;
    line(v0, v1);
  }
  virtual void point(const raster::PipelineVertex& v) = 0;
};

/// One level of a texture object as glTexImage stored it (width 0: not defined).
struct TextureImage {
  int width = 0;
  int height = 0;
  GLint internalFormat = 1;         ///< as given (glGetTexLevelParameter's answer)
  std::vector<glm::u8vec4> texels;  ///< row 0 at t = 0, in the base format (TextureFormat)
  /// GL_TEXTURE_BORDER: 1 only for a proxy given a border (a texture's border texels are
  /// stripped as Mesa's gallium drivers strip them, StripTextureBorder: width and height less 2).
  int border = 0;
};

/// A texture object (glBindTexture): its levels plus its parameters.
struct TextureObject {
  GLenum target = 0;                 ///< GL_TEXTURE_1D or GL_TEXTURE_2D from its first binding
  std::vector<TextureImage> levels;  ///< index = level; grown as levels are defined
  GLenum minFilter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrapS = GL_REPEAT;
  GLenum wrapT = GL_REPEAT;
  glm::vec4 borderColor{0.0f};  ///< GL_TEXTURE_BORDER_COLOR, clamped to [0, 1]
  float priority = 1.0f;        ///< GL_TEXTURE_PRIORITY (no effect: every texture is resident)
  /// What the pipeline samples, rebuilt after a change; null while the texture is incomplete.
  std::shared_ptr<const Texture> sampled;
  bool dirty = true;
  bool bound = false;  ///< glIsTexture: true once bound (glGenTextures only reserves the name)
};

/// glTexImage1D's or glTexImage2D's arguments (dims 1 or 2; a 1D image is height 1), with the
/// client's pixels unpacked into RGBA8 (row 0 at t = 0) once the arguments are known to be valid
/// (Context::texImageError), else no texels.
struct TexImage {
  GLenum target = GL_TEXTURE_2D;
  GLint level = 0;
  GLint internalFormat = GL_RGBA;
  GLsizei width = 0, height = 0;
  GLint border = 0;
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
  std::vector<glm::u8vec4> texels;
  int dims = 2;
};

/// glTexSubImage1D/2D's arguments, the pixels unpacked as for TexImage.
struct TexSubImage {
  GLenum target = GL_TEXTURE_2D;
  GLint level = 0;
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
  std::vector<glm::u8vec4> texels;
  int dims = 2;
};

/// A texture query's answer (glGetTex*): n values, and how the integer forms convert them
/// (colours by Mesa's FLOAT_TO_INT, the rest by truncation).
struct TexQuery {
  double v[4] = {0.0, 0.0, 0.0, 0.0};
  int n = 1;
  bool color = false;
};

/// The objects a share list shares between contexts (OSMesaCreateContext's sharelist).
struct SharedObjects {
  std::map<GLuint, std::vector<Command>> lists;
  std::map<GLuint, TextureObject> textures;  ///< name 0 is the default 2D texture
  TextureObject default1D;                   ///< name 0 bound to GL_TEXTURE_1D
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
  float index = 1.0f;            ///< the index array's (small_state.h)
  GLboolean edgeFlag = GL_TRUE;  ///< the edge-flag array's
  bool hasPosition = false, hasColor = false, hasTexcoord = false, hasNormal = false;
  bool hasIndex = false, hasEdgeFlag = false;
};

/// A glGet value before conversion to the caller's type (GL 2.1 §6.1.2).
struct QueryValue {
  enum class Kind { Boolean, Integer, Enum, Float, Normalized } kind = Kind::Integer;
  int count = 0;
  double v[16] = {};
};

/// One row of the glGet table: pname's kind of value, how many values it has (1–16), and how to
/// read them from a context into out[0, count).
struct QueryEntry {
  GLenum pname;
  QueryValue::Kind kind;
  int count;
  void (*read)(const Context& c, GLenum pname, double* out);
};

/// One row of the capability table (Context::capabilityTable): a switch that glIsEnabled and
/// glGet read through `get`, and glEnable/glDisable set through `set` (null: glEnable refuses it
/// with GL_INVALID_ENUM). The client arrays' setters are glEnableClientState's: Mesa's
/// compatibility context takes glEnable(GL_VERTEX_ARRAY) too.
struct CapabilityEntry {
  GLenum cap;
  bool (*get)(const Context& c, GLenum cap);
  void (*set)(Context& c, GLenum cap, bool on);
};

/// Capabilities glEnable accepts and glIsEnabled and glGet report but that draw no differently
/// here. GL_DITHER and GL_MULTISAMPLE start enabled (GL 2.1 tables 6.17, 6.21), the others
/// disabled.
inline constexpr GLenum kInertCaps[] = {
    GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_POLYGON_SMOOTH,
    GL_INDEX_LOGIC_OP,           GL_COLOR_SUM,           GL_MULTISAMPLE,     GL_DITHER};

inline constexpr int kMaxLights = 8;
inline constexpr int kMaxModelviewDepth = 32;   // Mesa's MAX_MODELVIEW_STACK_DEPTH
inline constexpr int kMaxProjectionDepth = 32;  // Mesa's MAX_PROJECTION_STACK_DEPTH
inline constexpr int kMaxTextureDepth = 10;     // Mesa's MAX_TEXTURE_STACK_DEPTH
inline constexpr int kMaxListNesting = 64;      // GL_MAX_LIST_NESTING (Mesa)
/// llvmpipe's PIPE_CAP_MAX_TEXTURE_2D_SIZE, 1 << (LP_MAX_TEXTURE_2D_LEVELS − 1) (Mesa 22.3).
inline constexpr int kMaxTextureSize = 16384;
/// Levels 0 to 14: level k is at most kMaxTextureSize >> k wide and high (Mesa's
/// _mesa_legal_texture_dimensions).
inline constexpr int kMaxTextureLevels = 15;
/// GL_MAX_3D_TEXTURE_SIZE and GL_MAX_CUBE_MAP_TEXTURE_SIZE, llvmpipe's answers (its 3D and cube
/// levels, 12 and 15); reported only: 3D and cube-map textures are not provided.
inline constexpr int kMax3DTextureSize = 2048;
inline constexpr int kMaxCubeMapTextureSize = 16384;
/// The largest texture resource llvmpipe 22.3 creates, mipmaps included: 2 GiB (measured
/// through proxies: 16384 × 12284 GL_RGBA16 with its chain fits, 16384 × 12285 does not).
inline constexpr std::uint64_t kMaxTextureBytes = std::uint64_t{1} << 31;
static_assert(1 << (kMaxTextureLevels - 1) == kMaxTextureSize);
inline constexpr int kMaxViewport = 16384;

/// One light's shadow parameters (glLight with GL_SHADOWS_LIGHTLAB, GL_SHADOW_MAP_SIZE_LIGHTLAB,
/// GL_SHADOW_BIAS_LIGHTLAB; the scene format's light "shadow": mode, map_size, bias).
struct LightShadowParams {
  bool on = true;       ///< casts shadows while GL_SHADOWS_LIGHTLAB is enabled
  int mapSize = 2048;   ///< [16, 8192] texels per side (per cascade, per cube face)
  float bias = 0.002f;  ///< [0, 10] eye-space units along the ray to the light
  bool operator==(const LightShadowParams&) const = default;
};
inline constexpr int kMinShadowMapSize = 16, kMaxShadowMapSize = 8192;
inline constexpr float kMaxShadowBias = 10.0f;
inline constexpr int kMaxShadowPcfSize = 15;

/// The colour c with each component clamped to [0, 1].
inline glm::vec4 clamp01(const glm::vec4& c) {
  return glm::clamp(c, glm::vec4(0.0f), glm::vec4(1.0f));
}

// Helpers the context_*.cpp files share, defined in the file of their state group.
GLenum fromColorMaterialMode(ColorMaterialMode mode);  // context_lighting.cpp
GLenum fromFace(Face face);                            // context_lighting.cpp
/// Bytes from one row of width pixels to the next under a pack/unpack alignment.
std::size_t rowStride(GLsizei width, int bytesPerPixel, GLint alignment);  // context_pixels.cpp
/// GL 2.1 table 3.15: the base internal format of an internal format (context_textures.cpp).
TextureFormat baseFormatOf(GLint internalFormat);
/// Which of R, G, B, A (0..3) a pixel format's components are, in its order (GL_BGRA: 2, 1, 0,
/// 3; GL_ALPHA: 3; GL_LUMINANCE_ALPHA: 0, 3 ...) (context_raster.cpp).
std::array<int, 4> componentOrder(GLenum format);
/// small_state.h's rows of the glGet and capability tables (context_small.cpp).
void smallQueries(std::vector<QueryEntry>& t);
void smallCapabilities(std::vector<CapabilityEntry>& t);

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
    if (lists_.compiling != 0 && lists_.replayDepth == 0) {
      lists_.commands.emplace_back(command);
      if (lists_.mode == GL_COMPILE) return;
    }
    command(*this);
  }

  /// Fog (context_fog.h; glFog, GL_FOG, GL_FOG_HINT).
  FogAttrib fog;
  /// Line stipple, smooth lines and points, their hints (context_lines.h).
  LineAttrib lines;
  /// Colour index and edge-flag state, the draw/read buffers, hints (small_state.h).
  SmallState small;

  // Errors (context.cpp).
  /// Records `e` unless an error is already pending (GL keeps the first until glGetError).
  void error(GLenum e);
  GLenum getError();
  bool insideBeginEnd() const { return inBegin_; }
  /// The checks every GL command starts with, in GL's order: between Begin and End it records
  /// GL_INVALID_OPERATION (GL 2.1 §2.6.3), else, when `invalid`, it records `e`. True — the
  /// command must stop — when it recorded an error. (`invalid` is computed first: no effects.)
  bool refuses(bool invalid = false, GLenum e = GL_INVALID_ENUM) {
    if (inBegin_) {
      error(GL_INVALID_OPERATION);
      return true;
    }
    return reject(invalid, e);
  }
  /// Records `e` when `invalid` (an argument check after the first); returns invalid.
  bool reject(bool invalid, GLenum e) {
    if (invalid) error(e);
    return invalid;
  }

  // The drawing surface (context.cpp).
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

  // Begin/End and the current attributes (context_vertex.cpp).
  void begin(GLenum mode);
  void end();
  void vertex(const glm::vec4& pObject);
  void normal(const glm::vec3& n) { current_.normal = n; }
  void color(const glm::vec4& c);
  void texCoord(const glm::vec4& st) { current_.texcoord = st; }
  const glm::vec4& currentColor() const { return current_.color; }
  const glm::vec3& currentNormal() const { return current_.normal; }

  // Lighting (context_lighting.cpp).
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
  const LightingState& lighting() const { return lighting_.state.get(); }

  // glEnable and glIsEnabled (context_caps.cpp), the shade model (context_lighting.cpp),
  // rasterization and per-fragment state (context_pixels.cpp).
  /// glEnable / glDisable: GL_INVALID_ENUM for a cap without a setter in capabilityTable().
  void enable(GLenum cap, bool on);
  /// glIsEnabled; records GL_INVALID_ENUM and returns false for a cap without a row.
  bool isEnabled(GLenum cap);
  /// Every capability, ascending: the one table glEnable, glIsEnabled and glGet read.
  static const std::vector<CapabilityEntry>& capabilityTable();
  void shadeModel(GLenum mode);
  void frontFace(GLenum mode);
  void cullFace(GLenum mode);
  void depthFunc(GLenum func);
  void depthMask(bool on);
  void colorMask(bool r, bool g, bool b, bool a);
  void depthRange(double zNear, double zFar);
  void viewport(GLint x, GLint y, GLsizei width, GLsizei height);
  /// glPointSize / glLineWidth: stored as given (glGet reports them), GL_INVALID_VALUE unless
  /// > 0; drawn clamped to [1, 255] (LineAttrib::forDraw).
  void pointSize(float size);
  void lineWidth(float width);
  void scissor(GLint x, GLint y, GLsizei width, GLsizei height);
  void clearColor(const glm::vec4& c);
  void clearDepth(double d);
  void clear(GLbitfield mask);

  // Polygon mode, offset and stipple, edge flags (context_polygon.cpp).
  void polygonMode(GLenum face, GLenum mode);
  void polygonOffset(float factor, float units);
  /// glPolygonStipple's pattern, unpacked by the caller (32 × 32 values 0 or 1, row 0 first).
  void polygonStipple(const std::vector<float>& bits);
  /// glGetPolygonStipple: the pattern packed under the pack modes into `pattern` (non-null).
  void getPolygonStipple(GLubyte* pattern);
  const PolygonAttrib& polygon() const { return polygon_; }

  // The alpha test, stencil, blending and the logical operation (context_fragments.cpp).
  void alphaFunc(GLenum func, float ref);
  void stencilFunc(GLenum func, GLint ref, GLuint mask);
  void stencilOp(GLenum fail, GLenum zfail, GLenum zpass);
  void stencilMask(GLuint mask);
  void clearStencil(GLint s);
  void blendFunc(GLenum src, GLenum dst);
  void blendEquation(GLenum mode);
  void blendColor(const glm::vec4& c);
  void logicOp(GLenum op);
  /// The stencil buffer's bits (0 or 8) for the surfaces bound from now on (OSMesa's).
  void setStencilBits(int bits) { stencilBits_ = bits > 0 ? 8 : 0; }
  /// Their rows of the query and capability tables (appended to the tables' lists).
  static void fragmentQueries(std::vector<QueryEntry>& t);
  static void fragmentCapabilities(std::vector<CapabilityEntry>& t);

  // Matrices (context_matrices.cpp).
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
  const glm::mat4& modelview() const { return transform_.modelview.back(); }
  const glm::mat4& projection() const { return transform_.projection.back(); }
  const glm::mat4& textureMatrix() const { return transform_.texture.back(); }

  // Vertex arrays (context_vertex.cpp).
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
  /// Whether array draws specify vertices: the vertex array is enabled and has a pointer.
  bool drawsVertices() const { return client_.vertex.enabled && client_.vertex.pointer; }
  /// glArrayElement with a fetched element: attributes, then the vertex (which draws).
  void arrayElement(const ArrayVertex& v);
  /// Begin(mode), the elements, End — DrawArrays/DrawElements after validation.
  /// indexed: glDrawElements' vertices (Mesa splits their quads along the other diagonal).
  void drawElements(GLenum mode, const std::vector<ArrayVertex>& vertices, bool indexed = false);

  // Display lists (context_lists.cpp).
  void newList(GLuint list, GLenum mode);
  void endList();
  void callList(GLuint list);
  /// glCallLists: n names of `type` (GL 2.1 §5.4: the byte, short, int, float and 2-, 3-,
  /// 4-byte forms), each added to the list base when it runs; validated and copied now.
  void callLists(GLsizei n, GLenum type, const void* lists);
  void listBase(GLuint base);
  GLuint genLists(GLsizei range);
  void deleteLists(GLuint list, GLsizei range);
  bool isList(GLuint list) const;
  /// Display lists in use by this context and any sharing it.
  const SharedObjects& shared() const { return *shared_; }
  /// The objects to share with a context created with this one as its share list.
  std::shared_ptr<SharedObjects> sharedObjects() const { return shared_; }
  int depthBits() const { return depthBits_; }

  // Textures (context_textures.cpp).
  void genTextures(GLsizei n, GLuint* names);
  void deleteTextures(GLsizei n, const GLuint* names);
  void bindTexture(GLenum target, GLuint name);
  /// glTexImage1D/2D after the pixels were unpacked (unpackTexImage): records
  /// GL_INVALID_OPERATION between Begin and End, else texImageError's error, else
  /// GL_INVALID_VALUE over the size (texImageSizeLegal), else GL_OUT_OF_MEMORY over llvmpipe's
  /// storage (texImageFits), else defines the image's level — or, for a proxy target, the
  /// proxy's (cleared when the image is too large or does not fit). An error, or an allocation
  /// that fails (GL_OUT_OF_MEMORY through the entry point's guard), leaves the texture as it was.
  /// The rvalue form takes the texels rather than copying them.
  void texImage(const TexImage& image);
  void texImage(TexImage&& image);
  /// Whether a display list is being compiled now (a command is recorded, not only run).
  bool compilingList() const { return lists_.compiling != 0 && lists_.replayDepth == 0; }
  /// The error glTexImage's arguments give whatever the state, checked in Mesa's order:
  /// GL_INVALID_ENUM for the target (GL_TEXTURE_1D/2D or their proxies, as dims says);
  /// GL_INVALID_VALUE for the level (outside [0, 13]), the border (not 0 or 1) or a negative
  /// size; GL_INVALID_ENUM for the format or type; GL_INVALID_VALUE for the
  /// internal format. GL_NO_ERROR when valid. The size is texImageSizeLegal's.
  static GLenum texImageError(const TexImage& image);
  /// Whether the size fits: width and height (each less twice the border, at least 0) at most
  /// kMaxTextureSize >> level (a 1D image's height 1). Over it glTexImage records
  /// GL_INVALID_VALUE, a proxy is cleared.
  static bool texImageSizeLegal(const TexImage& image);
  /// Whether the image fits llvmpipe's storage, as Mesa asks it (st_TestProxyTexImage): the
  /// resource of the image's width × height (its border included) in the format llvmpipe
  /// stores the internal format in, with its whole mipmap chain from that size unless the level
  /// is 0 and the target's texture object minifies without mipmaps (GL_NEAREST, GL_LINEAR; a
  /// proxy's never does), laid out as llvmpipe_texture_layout does, at most kMaxTextureBytes.
  /// An empty image always fits. Over it glTexImage records GL_OUT_OF_MEMORY, a proxy is
  /// cleared, before anything is allocated.
  bool texImageFits(const TexImage& image);
  /// Whether `pixels` are read for this image now: not NULL (NULL pixels are zeros, made when
  /// the image is stored), valid, of legal size, not a proxy, and fitting (texImageFits) — or,
  /// while a list is compiled, whatever the state at its call will be.
  bool texImageReadsPixels(const TexImage& image, const void* pixels);
  /// glTexSubImage1D/2D (GL 2.1 §3.8.2): the error of its arguments (GL_INVALID_ENUM target,
  /// GL_INVALID_VALUE level, GL_INVALID_OPERATION for an undefined level, GL_INVALID_VALUE for
  /// a region outside it, GL_INVALID_ENUM format or type), as texSubImageError says, else
  /// replaces the region.
  void texSubImage(const TexSubImage& image);
  static GLenum texSubImageError(const TexSubImage& image);
  /// glCopyTexImage1D/2D: the framebuffer's width × height pixels from (x, y) as the level
  /// (outside the framebuffer: zero); dims 1 reads one row.
  void copyTexImage(GLenum target, GLint level, GLint internalFormat, GLint x, GLint y,
                    GLsizei width, GLsizei height, GLint border, int dims);
  /// glCopyTexSubImage1D/2D: the framebuffer's pixels into a region of a defined level.
  void copyTexSubImage(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                       GLsizei width, GLsizei height, int dims);
  /// The client's width × height pixels (arguments valid by texImageError) as RGBA8 under the
  /// unpack modes (`modes`, else the context's). Null pixels give zero texels (GL leaves them
  /// undefined).
  std::vector<glm::u8vec4> unpackTexImage(GLsizei width, GLsizei height, GLenum format,
                                          const void* pixels,
                                          const PixelStoreModes* modes = nullptr) const;
  /// The same for any of glTexImage's types (GL 2.1 table 3.5: bytes, shorts, ints, floats).
  std::vector<glm::u8vec4> unpackTexImage(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                          const void* pixels) const;
  /// glTexParameter*: `value` as floats (an enum's value exactly; the integer forms converted
  /// as Mesa does), `vector` for the v forms (GL_TEXTURE_BORDER_COLOR takes only those).
  void texParameter(GLenum target, GLenum pname, const std::array<GLfloat, 4>& value, bool vector);
  /// glTexEnv*: `value` as floats (GL_TEXTURE_ENV_COLOR's four; the mode's value in [0]).
  void texEnv(GLenum target, GLenum pname, const std::array<GLfloat, 4>& value);
  /// glTexGen*: `value` as doubles (a plane's four, a scalar form's (param, 0, 0, 0); the
  /// mode's value in [0]).
  void texGen(GLenum coord, GLenum pname, const std::array<GLdouble, 4>& value);
  /// glGetTexParameter*, glGetTexLevelParameter*, glGetTexEnv*, glGetTexGen*: the answer, or
  /// nothing with the error recorded (GL_INVALID_ENUM target or pname, GL_INVALID_VALUE level;
  /// GL_INVALID_OPERATION between Begin and End).
  std::optional<TexQuery> getTexParameter(GLenum target, GLenum pname);
  std::optional<TexQuery> getTexLevelParameter(GLenum target, GLint level, GLenum pname);
  std::optional<TexQuery> getTexEnv(GLenum target, GLenum pname);
  std::optional<TexQuery> getTexGen(GLenum coord, GLenum pname);
  /// glPrioritizeTextures (clamped to [0, 1]; unknown names ignored) and glAreTexturesResident
  /// (every texture is: GL_TRUE, residences untouched, as Mesa; GL_INVALID_VALUE for n < 0 or
  /// a name 0 or never generated).
  void prioritizeTextures(GLsizei n, const GLuint* names, const GLclampf* priorities);
  GLboolean areTexturesResident(GLsizei n, const GLuint* names, GLboolean* residences);
  bool isTexture(GLuint name) const;

  // Queries (context_query.cpp), pixels (context_pixels.cpp), glFinish (context.cpp).
  /// glGet's value of pname, read through queryTable(); false (GL_INVALID_ENUM recorded) if
  /// pname has no row, or GL_INVALID_OPERATION between Begin and End.
  bool query(GLenum pname, QueryValue& out);
  /// Every pname glGet answers, ascending.
  static const std::vector<QueryEntry>& queryTable();
  /// glGetPointerv: the client arrays' pointers and the select and feedback buffers into out;
  /// false (GL_INVALID_ENUM recorded) for another pname, or between Begin and End.
  bool pointer(GLenum pname, void*& out);
  /// glFlush / glFinish: rasterize everything, then onFlush.
  void finish();

  // Pixels (context_raster.cpp): the pixel store, zoom and transfer, the raster position,
  // glBitmap, glDrawPixels, glCopyPixels, glReadPixels; the accumulation buffer
  // (context_accum.cpp). The state is pixels_ (pixel_state.h).
  /// glPixelStore (GL 2.1 §3.6.1): GL_INVALID_ENUM for another pname, GL_INVALID_VALUE for a
  /// negative length or skip, or an alignment other than 1, 2, 4, 8. Booleans: value ≠ 0.
  void pixelStore(GLenum pname, GLint value);
  const PixelStoreModes& unpackModes() const { return pixels_.unpack; }
  void pixelZoom(float x, float y);
  /// glPixelMap{fv,uiv,usv} with the values as floats (the integer forms' colour tables
  /// normalized, GL 2.1 table 2.9; their index tables the integers): GL_INVALID_ENUM for another
  /// map, GL_INVALID_VALUE for a size outside [1, GL_MAX_PIXEL_MAP_TABLE] or, for the I_TO_*
  /// and S_TO_S tables, not a power of two (Mesa's order).
  void pixelMap(GLenum map, GLsizei size, const float* values);
  /// glGetPixelMap*: the table of `map`, or null with GL_INVALID_ENUM recorded (or
  /// GL_INVALID_OPERATION between Begin and End).
  const std::vector<float>* pixelMapTable(GLenum map);
  /// glPixelTransfer's scales and biases, GL_INDEX_SHIFT/OFFSET and GL_MAP_COLOR/STENCIL (the
  /// maps are pixelMap's); GL_INVALID_ENUM otherwise.
  void pixelTransfer(GLenum pname, float value);
  /// glRasterPos (GL 2.1 §2.13): pObject through the vertex stage glVertex uses (transform,
  /// lighting, texture matrix), clipped against the view volume as a point.
  void rasterPos(const glm::vec4& pObject);
  /// The error glDrawPixels's format and type give (GL_NO_ERROR when valid), in Mesa's order:
  /// GL_INVALID_ENUM for an unknown type, GL_BITMAP with a format other than an index, or an
  /// unknown format; GL_INVALID_OPERATION for GL_STENCIL_INDEX without a stencil buffer and
  /// for GL_DEPTH_COMPONENT without a depth buffer.
  GLenum drawPixelsError(GLenum format, GLenum type) const;
  /// glDrawPixels with the client's pixels already unpacked (unpackImage under unpackModes(),
  /// as display lists store them): values holds pixelComponents(format) floats per pixel.
  /// Outside GL_RENDER it writes GL_DRAW_PIXEL_TOKEN (GL_FEEDBACK) or nothing, and draws
  /// nothing; GL_STENCIL_INDEX goes to the stencil buffer (drawStencil).
  void drawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                  const std::vector<float>& values);
  /// glBitmap with the bitmap already unpacked (unpackImage of GL_COLOR_INDEX/GL_BITMAP: 0 or
  /// 1 per pixel).
  void bitmap(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove,
              const std::vector<float>& bits);
  void copyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type);
  void readPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  void* pixels);
  /// glGetTexImage (GL 2.1 §6.1.4) of GL_TEXTURE_1D or GL_TEXTURE_2D: the level's texels as
  /// `format`/`type` under the pack modes, without pixel transfer, as Mesa answers: the base
  /// format's components as R, G, B, A (L and I as R, with G = B = 0; what the format lacks 0,
  /// alpha 1), luminance read back as R. Errors in Mesa's order: GL_INVALID_ENUM target,
  /// GL_INVALID_VALUE level (outside [0, 13]), GL_INVALID_ENUM format or type (GL_BITMAP too),
  /// GL_INVALID_OPERATION for GL_DEPTH_COMPONENT or GL_STENCIL_INDEX (colour textures only) and
  /// between Begin and End. An undefined level, a null pointer or GL_COLOR_INDEX writes nothing.
  void getTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels);
  /// The accumulation buffer: 16 bits per channel when accumBits > 0 (Mesa's OSMesa), none
  /// otherwise (glAccum is then GL_INVALID_OPERATION).
  void setAccumBits(int accumBits);
  void accum(GLenum op, float value);
  void clearAccum(const glm::vec4& c);
  // Evaluators (context_eval.cpp, eval.h): GL 1.1 §5.1 with Mesa's errors and arithmetic.
  /// glMap1: points holds order × evalComponents(target) floats (the caller's copied, packed)
  /// or is null for a null pointer; stride is the caller's, checked against the components.
  void map1(GLenum target, float u1, float u2, GLint stride, GLint order, const float* points);
  /// glMap2: points holds uorder × vorder packed control points, point (i, j) at i · vorder + j.
  void map2(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2,
            GLint vstride, GLint vorder, const float* points);
  void mapGrid1(GLint un, float u1, float u2);
  void mapGrid2(GLint un, float u1, float u2, GLint vn, float v1, float v2);
  void evalCoord1(float u);
  void evalCoord2(float u, float v);
  void evalPoint1(GLint i);
  void evalPoint2(GLint i, GLint j);
  void evalMesh1(GLenum mode, GLint i1, GLint i2);
  void evalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
  /// glGetMap: query's values (GL_COEFF, GL_ORDER, GL_DOMAIN) of target's map as floats; false
  /// with GL_INVALID_ENUM (or GL_INVALID_OPERATION between Begin and End) recorded.
  bool getMap(GLenum target, GLenum query, std::vector<float>& out);

  // User clip planes (context_clip.cpp, clip_planes.h).
  /// glClipPlane: the object-space equation, stored in eye space; GL_INVALID_ENUM for a plane
  /// outside GL_CLIP_PLANE0..7.
  void clipPlane(GLenum plane, const glm::vec4& equation);
  /// glGetClipPlane: the eye-space plane; false with the error recorded.
  bool getClipPlane(GLenum plane, glm::dvec4& out);

  // Selection and feedback (context_select.cpp, select.h). Outside GL_RENDER, glEnd's primitives
  // become hits or feedback tokens and nothing is drawn or cleared.
  /// glRenderMode: the hits or feedback values of the mode left (−1 on overflow, 0 from
  /// GL_RENDER); GL_INVALID_ENUM for another mode, GL_INVALID_OPERATION for GL_SELECT or
  /// GL_FEEDBACK without a buffer (both: nothing changes).
  GLint renderMode(GLenum mode);
  GLenum currentRenderMode() const { return select_.mode; }
  void selectBuffer(GLsizei size, GLuint* buffer);
  void feedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer);
  void initNames();
  void loadName(GLuint name);
  void pushName(GLuint name);
  void popName();
  void passThrough(GLfloat token);
  /// For the raster position's commands outside GL_RENDER, as Mesa: glRasterPos with a valid
  /// position in GL_SELECT widens the hit by its window z (selectRasterPosition); glBitmap,
  /// glDrawPixels and glCopyPixels with a valid position in GL_FEEDBACK write `token`
  /// (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN) and the raster position as a
  /// feedback vertex (feedbackRasterPosition; `window`: x, y from the bottom, z, and w as
  /// feedback reports it). Each does nothing in another mode.
  void selectRasterPosition(float windowZ);
  void feedbackRasterPosition(GLenum token, const glm::vec4& window, const glm::vec4& color,
                              const glm::vec4& texcoord);

  // The attribute stacks and glInterleavedArrays (context_attrib.cpp, attrib.h).
  /// glPushAttrib: the groups of mask (attrib.h's list) saved; GL_STACK_OVERFLOW at
  /// kMaxAttribStackDepth. glPopAttrib restores the top (GL_STACK_UNDERFLOW when empty). Both
  /// GL_INVALID_OPERATION between Begin and End.
  void pushAttrib(GLbitfield mask);
  void popAttrib();
  /// The same for the client state (GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT).
  void pushClientAttrib(GLbitfield mask);
  void popClientAttrib();
  /// glInterleavedArrays (GL 1.1 §2.8): the arrays of format (14 of them) enabled and pointed
  /// into `pointer` with `stride` (0: the format's own), the others disabled, as Mesa;
  /// GL_INVALID_VALUE for a negative stride, then GL_INVALID_ENUM for another format.
  void interleavedArrays(GLenum format, GLsizei stride, const void* pointer);
  /// GL_ATTRIB_STACK_DEPTH and friends: rows of the glGet table.
  static std::vector<QueryEntry> attribQueries();

  // Shadows (context_shadows.cpp): GL_SHADOWS_LIGHTLAB.
  /// While GL_SHADOWS_LIGHTLAB is enabled, glEnd records its primitives instead of drawing them;
  /// this draws what was recorded: each shadowing light's depth passes over the recorded lit
  /// triangles, then every recorded primitive in order, the lit triangles with the maps. It runs
  /// at the frame's end — glFlush, glFinish, glClear, glReadPixels, any read of the framebuffer
  /// (OSMesa's copies), glDisable(GL_SHADOWS_LIGHTLAB) and a new surface size. Nothing recorded:
  /// nothing happens.
  void drawShadowed();
  /// Primitives recorded for drawShadowed (0 when none or shadows are off).
  std::size_t shadowRecordedPrimitives() const;
  const LightShadowParams& lightShadow(int light) const {
    return shadows_.lights[static_cast<std::size_t>(light)];
  }

 private:
  friend struct AttribNode;  // attrib.h's groups name the members they save
  friend struct ClientAttribNode;
  struct PipelineSink;
  /// What drawShadowed draws: a PrimitiveSink that keeps the primitives (context_shadows.cpp).
  struct ShadowRecording;
  /// The recording glEnd hands its primitives to (made on first use), with the draw's facts.
  PrimitiveSink& shadowRecorder(bool lit);
  /// The lighting state shared by per-pixel and shadowed draws (a new copy after a change).
  std::shared_ptr<const LightingState> lightingSnapshot();
  /// Drops the depth passes' pipelines (they run on the context pipeline's threads).
  void releaseShadowTargets();

  /// glEnd outside GL_RENDER: the batch's primitives as hits or feedback (context_select.cpp).
  void selectPrimitives();
  FeedbackRaster feedbackRaster();
  /// The current texture coordinates as feedback reports them (through the texture matrix
  /// where Mesa applies it).
  glm::vec4 feedbackTexcoord();
  void writeHitRecord();
  /// The capability table's row for cap, or null.
  static const CapabilityEntry* findCapability(GLenum cap);
  /// The evaluators' rows of the capability and glGet tables (context_eval.cpp).
  static std::vector<CapabilityEntry> evalCapabilities();
  /// The GL_CLIP_PLANEi rows of the capability table (context_clip.cpp).
  static std::vector<CapabilityEntry> clipCapabilities();
  static std::vector<QueryEntry> evalQueries();

  /// glVertex's vertex stage: pObject transformed, lit (with lighting on) and given the texture
  /// coordinates; glRasterPos runs it too.
  raster::PipelineVertex vertexStage(const glm::vec4& pObject);
  /// glDrawPixels(GL_STENCIL_INDEX) and glCopyPixels(GL_STENCIL): width × height indices at the
  /// raster position into the stencil buffer (context_raster.cpp).
  void drawStencil(GLsizei width, GLsizei height, const std::vector<float>& indices);
  /// The pixel fragments of a rectangle (zoomed source pixels) to the pipeline.
  void drawPixelFragments(std::shared_ptr<raster::PixelFragments> fragments);
  /// glClear(GL_ACCUM_BUFFER_BIT) within the scissor box.
  void clearAccumBuffer();
  /// The accumulation buffer, sized as the surface (values kept while the size is unchanged).
  AccumBuffer& accumBuffer();

  std::vector<glm::mat4>& currentStack();
  void matrixChanged();
  const NormalTransform& normalTransform();
  /// The pipeline state for a draw (forDraw: the scissor box bounded by the viewport, unless
  /// !boundByViewport: points and lines, whose wide pixels llvmpipe draws past the viewport
  /// within the scissor box and the framebuffer) or a clear.
  raster::PipelineState pipelineState(bool forDraw, bool boundByViewport = true);
  PrimitiveSink& sink();
  /// The object bound to GL_TEXTURE_1D or GL_TEXTURE_2D (a proxy target: the proxy object);
  /// null for another target.
  TextureObject* boundTextureObject(GLenum target = GL_TEXTURE_2D);
  /// The texture coordinates of a vertex under texgen (GL 2.1 §2.11.4), from the current ones.
  glm::vec4 generatedTexcoord(const glm::vec4& pObject, const glm::vec4& pEye,
                              const glm::vec3& nEye) const;
  std::shared_ptr<const Texture> sampledTexture();
  std::shared_ptr<const Texture> sampledTexture(TextureObject& t, bool oneDimensional);
  std::shared_ptr<const Texture> makeSampledTexture(TextureObject& t, bool oneDimensional);
  TexEnvMode texEnvMode() const;
  void applyColorMaterial();
  /// Validates face: true for GL_FRONT, GL_BACK, GL_FRONT_AND_BACK.
  static bool isFace(GLenum face);

  // Errors and Begin/End: the first error not yet read, and the vertices of the open primitive.
  GLenum error_ = GL_NO_ERROR;
  bool inBegin_ = false;
  GLenum beginMode_ = GL_POINTS;
  bool indexedDraw_ = false;  ///< glEnd called by drawElements for glDrawElements
  std::vector<raster::PipelineVertex> batch_;

  /// The current attributes (GL 2.1 table 6.5): what glVertex takes besides the position.
  struct CurrentAttrib {
    glm::vec4 color{1.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec4 texcoord{0.0f, 0.0f, 0.0f, 1.0f};
  } current_;

  /// Transformation (table 6.8): the matrix stacks, normal processing, and what the vertex stage
  /// derives from them (rebuilt when marked dirty).
  struct TransformAttrib {
    GLenum matrixMode = GL_MODELVIEW;
    std::vector<glm::mat4> modelview{glm::mat4(1.0f)};
    std::vector<glm::mat4> projection{glm::mat4(1.0f)};
    std::vector<glm::mat4> texture{glm::mat4(1.0f)};
    bool normalize = false, rescaleNormal = false;
    NormalTransform normalTransform;
    bool normalTransformDirty = true;
    glm::mat4 clipFromObject{1.0f};  ///< projection · modelview, rebuilt when either changes
    bool clipFromObjectDirty = true;
  } transform_;

  /// The viewport and depth range (table 6.8). set: false until glViewport or the first surface.
  struct ViewportAttrib {
    raster::PixelRect box{0, 0, 0, 0};
    bool set = false;
    double depthNear = 0.0, depthFar = 1.0;
  } viewport_;

  /// The lighting core's state with a count of its changes: written only through edit(), so that
  /// a draw can tell in O(1) whether a copy taken earlier is still current.
  class CountedLighting {
   public:
    const LightingState& get() const { return state_; }
    /// The state to change; counts a change whether or not the caller then changes anything.
    LightingState& edit() {
      ++changes_;
      return state_;
    }
    std::uint64_t changes() const { return changes_; }

   private:
    LightingState state_{kMaxLights};
    std::uint64_t changes_ = 0;
  };

  /// Lighting (tables 6.11–6.12): the lighting core's state, GL_LIGHTING, the lightlab variant,
  /// the shade model, and the copy per-pixel draws share (taken at state.changes() ==
  /// snapshotChanges).
  struct LightingAttrib {
    CountedLighting state;
    bool enabled = false;
    LightingVariant variant = LightingVariant::OpenGL;
    GLenum shadeModel = GL_SMOOTH;
    std::shared_ptr<const LightingState> snapshot;
    std::uint64_t snapshotChanges = 0;
  } lighting_;

  /// Rasterization and per-fragment state (tables 6.13–6.21) with the clear values.
  struct RasterAttrib {
    bool cullFace = false;
    GLenum cullFaceMode = GL_BACK;
    GLenum frontFace = GL_CCW;
    bool depthTest = false;
    GLenum depthFunc = GL_LESS;
    bool depthMask = true;
    glm::bvec4 colorMask{true};
    bool scissorTest = false;
    raster::PixelRect scissor{0, 0, 0, 0};
    float pointSize = 1.0f, lineWidth = 1.0f;
    glm::vec4 clearColor{0.0f};
    double clearDepth = 1.0;
  } raster_;

  /// Texturing: GL_TEXTURE_2D, the environment mode, the bound name.
  struct TexGenCoord {
    bool enabled = false;
    GLenum mode = GL_EYE_LINEAR;
    glm::dvec4 objectPlane{0.0};
    glm::dvec4 eyePlane{0.0};  ///< as stored: the given plane times the inverse modelview
  };
  struct TextureAttrib {
    bool enabled2D = false;
    bool enabled1D = false;
    GLenum envMode = GL_MODULATE;
    glm::vec4 envColor{0.0f};        ///< GL_TEXTURE_ENV_COLOR, clamped to [0, 1]
    GLuint bound = 0;                ///< GL_TEXTURE_BINDING_2D
    GLuint bound1D = 0;              ///< GL_TEXTURE_BINDING_1D
    TextureObject proxy1D, proxy2D;  ///< GL_PROXY_TEXTURE_1D/2D's state
    /// Texgen for s, t, r, q (GL 2.1 table 6.25's defaults: s = x and t = y planes).
    std::array<TexGenCoord, 4> gen{{{false, GL_EYE_LINEAR, {1, 0, 0, 0}, {1, 0, 0, 0}},
                                    {false, GL_EYE_LINEAR, {0, 1, 0, 0}, {0, 1, 0, 0}},
                                    {},
                                    {}}};
    bool anyGen() const {
      return gen[0].enabled || gen[1].enabled || gen[2].enabled || gen[3].enabled;
    }
  } texturing_;

  /// Shadows: GL_SHADOWS_LIGHTLAB, the per-light parameters and the PCF kernel's size (1: one
  /// tap), and what is recorded for drawShadowed.
  struct ShadowAttrib {
    bool enabled = false;
    std::array<LightShadowParams, kMaxLights> lights{};
    int pcfSize = 3;
  } shadows_;
  struct ShadowRecordingDeleter {
    void operator()(ShadowRecording* r) const;
  };
  std::unique_ptr<ShadowRecording, ShadowRecordingDeleter> shadowRecording_;

  FragmentAttrib fragment_;  ///< tables 6.17–6.21: fragment_state.h
  int stencilBits_ = 0;
  /// Evaluators: maps, switches, grids, GL_AUTO_NORMAL (eval.h).
  EvalState eval_;
  /// User clip planes in eye space and their switches (clip_planes.h).
  ClipPlaneState clipPlanes_;
  /// Polygon mode, offset and stipple (polygon_state.h); the edge flags.
  PolygonAttrib polygon_;
  EdgeFlagState edgeFlags_;
  /// The unfilled stage (context_polygon.cpp): one triangle of the batch as Mesa's draw module
  /// draws it under glPolygonMode — culled, then filled, its edges as lines or its vertices as
  /// points. edges: bit i for the edge from index[i] to index[(i + 1) % 3].
  void drawUnfilled(PrimitiveSink& out, const raster::PipelineState& state,
                    const raster::PipelineVertex* const (&v)[3], unsigned edges,
                    const bool (&edgeFlag)[3]);

  /// Capabilities glEnable accepts and glIsEnabled reports but that draw no differently here.
  std::map<GLenum, bool> inertCaps_;
  int depthBits_ = 24;

  /// Client state: the vertex arrays.
  struct ClientAttrib {
    ClientArray vertex, normal, color, texcoord;
  } client_;

  /// The pixel store, zoom and transfer, the raster position and the accumulation buffer.
  PixelAttrib pixels_;

  /// Display lists: the shared lists, and the list being compiled (0: none) with
  /// its mode and commands so far; replayDepth counts nested glCallList; glListBase's base.
  std::shared_ptr<SharedObjects> shared_;
  struct ListAttrib {
    GLuint compiling = 0;
    GLenum mode = 0;
    std::vector<Command> commands;
    int replayDepth = 0;
    GLuint base = 0;  // glListBase
  } lists_;

  SelectAttrib select_;  ///< the render mode, the name stack, the select and feedback buffers
  AttribStacks attrib_;  ///< glPushAttrib's and glPushClientAttrib's stacks (attrib.h)

  // The surface.
  std::unique_ptr<raster::Framebuffer> framebuffer_;
  std::unique_ptr<raster::Pipeline> pipeline_;
  std::unique_ptr<PipelineSink> pipelineSink_;
  PrimitiveSink* testSink_ = nullptr;
  int threads_ = 0;
  std::uint64_t framebufferWrites_ = 0;
};

}  // namespace lightlab::gl
