// Selection and feedback (GL 1.1 §5.2, §5.3): the render mode, the name stack and the two client
// buffers (Context's `select_`), and the geometry both modes share — glEnd's primitives, after
// the context's own vertex stage (transform and lighting, context_vertex.cpp), clipped, culled
// and mapped to window coordinates as Mesa 22.3's draw module does it for its feedback and
// selection stages (gallium draw_pipe_clip.c, draw_pipe_cull.c, st_cb_feedback.c). In
// Context::end the primitives go here instead of the pipeline whenever the mode is not GL_RENDER.
// Private to liblightlab-gl (not installed).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <GL/gl.h>
#include <glm/vec4.hpp>

#include "lightlab/gl/assembly.h"

namespace lightlab::gl {

/// GL_MAX_NAME_STACK_DEPTH: Mesa's MAX_NAME_STACK_DEPTH.
inline constexpr int kMaxNameStackDepth = 64;

/// A vertex of a primitive in selection or feedback: the clip position, and the window position
/// as Mesa's draw module keeps it — x, y counted from the framebuffer's top row (Mesa draws a
/// window upside down and flips feedback's y back), z, and 1/w. Colours are the vertex stage's
/// lit (or current, clamped) colours, front and back; texcoord is (s, t, r, q) as feedback
/// reports it.
struct FeedbackVertex {
  glm::vec4 clip{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 window{0.0f};
  glm::vec4 front{1.0f};
  glm::vec4 back{1.0f};
  glm::vec4 texcoord{0.0f, 0.0f, 0.0f, 1.0f};
  /// Bit p: outside view-volume plane p (right, left, top, bottom, near, far), bit 6 + i:
  /// outside enabled user clip plane i.
  unsigned clipMask = 0;
  /// glEdgeFlag at this vertex: whether an unfilled polygon draws the edge starting here (or,
  /// as GL_POINT, the vertex). The clipper sets it on the vertices it makes.
  bool edgeFlag = true;
};

/// How the draw module maps clip to window coordinates: glViewport and glDepthRange as
/// Mesa's _mesa_get_viewport_xform gives them, y flipped for a framebuffer `height` rows high.
struct FeedbackViewport {
  float scale[3] = {1.0f, 1.0f, 0.5f};
  float translate[3] = {0.0f, 0.0f, 0.5f};
  float height = 0.0f;
};

/// The state of selection and feedback (GL 2.1 tables 6.31–6.32 and the render mode).
struct SelectAttrib {
  GLenum mode = GL_RENDER;  ///< glRenderMode: GL_RENDER, GL_SELECT or GL_FEEDBACK

  // Selection: the client's buffer, how much of it the hit records would fill (counting past
  // its end: overflow makes glRenderMode return −1), the name stack, and the current hit's
  // window-z range (GL 2.1 §5.2).
  GLuint* selectBuffer = nullptr;
  GLsizei selectSize = 0;
  std::size_t selectCount = 0;
  GLint hits = 0;
  std::array<GLuint, kMaxNameStackDepth> names{};
  int nameDepth = 0;
  bool hitFlag = false;
  float hitMinZ = 1.0f, hitMaxZ = 0.0f;

  // Feedback (GL 2.1 §5.3).
  GLfloat* feedbackBuffer = nullptr;
  GLsizei feedbackSize = 0;
  std::size_t feedbackCount = 0;
  GLenum feedbackType = GL_2D;
  /// The feedback stage's stipple reset, pending until its next line (GL_LINE_RESET_TOKEN).
  bool lineReset = false;
  /// (s, t, r, q) of each vertex of the open glBegin/glEnd, kept in GL_FEEDBACK mode only (the
  /// pipeline's vertices carry (s/q, t/q)).
  std::vector<glm::vec4> texcoords;
};

/// True for the five glFeedbackBuffer types.
bool isFeedbackType(GLenum type);

/// The triangles, lines and points of a glBegin/glEnd of `vertexCount` vertices as Mesa's draw
/// module decomposes them for selection and feedback: assemble()'s, except GL_QUADS, which it
/// splits into (v0, v1, v3), (v1, v2, v3) (the renderer's split is (v0, v1, v2), (v0, v2, v3)).
std::vector<Primitive> assembleForFeedback(GLenum mode, std::size_t vertexCount);

/// The viewport transform's window position of clip position c (unclipped vertices: the
/// draw module's generated code, whose multiply-add is fused) and its clip mask (the view
/// volume's planes; userPlanes are the enabled user clip planes in clip space, bit i of
/// userMask plane i).
void projectFeedbackVertex(FeedbackVertex& v, const FeedbackViewport& viewport,
                           const glm::vec4* userPlanes = nullptr, unsigned userMask = 0);

/// Where a primitive's clipped, culled pieces go.
class FeedbackOutput {
 public:
  virtual ~FeedbackOutput() = default;
  virtual void point(const FeedbackVertex& v) = 0;
  virtual void line(const FeedbackVertex& v0, const FeedbackVertex& v1) = 0;
  /// A triangle after clipping, culling and two-sided colour selection: `back` tells which
  /// colours it shows.
  virtual void triangle(const FeedbackVertex& v0, const FeedbackVertex& v1,
                        const FeedbackVertex& v2, bool back) = 0;
  /// An unfilled polygon's piece that restarts the line stipple (the draw module's
  /// reset_stipple_counter): feedback's next line is a GL_LINE_RESET_TOKEN.
  virtual void resetStipple() {}
};

/// What decides how a primitive reaches the output besides its vertices.
struct FeedbackRaster {
  FeedbackViewport viewport;
  /// glShadeModel(GL_FLAT): a vertex made by clipping takes the provoking vertex's colours (in
  /// Mesa 22.3 only the one each piece ends with does: the others keep whatever its clipper's
  /// scratch vertex held from an earlier primitive, different from run to run — docs/gl.md).
  bool flat = false;
  bool cull = false;  ///< GL_CULL_FACE
  GLenum cullFace = GL_BACK;
  bool frontCcw = true;  ///< glFrontFace(GL_CCW)
  bool twoSide = false;  ///< two-sided lighting: back-facing triangles show the back colours
  /// glPolygonMode of front and back faces: GL_LINE and GL_POINT reach the output as the
  /// flagged edges or vertices of each clipped piece (draw_pipe_unfilled.c).
  GLenum fillFront = GL_FILL, fillBack = GL_FILL;
  /// The enabled user clip planes in clip space (bit i of userMask: plane i).
  std::array<glm::vec4, 8> userPlanes{};
  unsigned userMask = 0;
};

/// Clips a point, line or triangle of projected vertices (projectFeedbackVertex) to the view
/// volume as draw_pipe_clip.c does (Sutherland–Hodgman, plane by plane, a polygon emitted as a
/// fan about its first vertex with that vertex last), culls and picks the face of each piece
/// (draw_pipe_cull.c, draw_pipe_twoside.c), and hands the pieces to `out`. Triangles: v2 is the
/// provoking vertex (GL's last); `edges` its boundary edges (Primitive::edges: bit i the edge
/// from vi), `resetsStipple` whether its decomposition restarts the stipple there
/// (DRAW_PIPE_RESET_STIPPLE). Under an unfilled polygon mode the clipper keeps the draw
/// module's edge flags: an edge the view volume cut off is not drawn, one a user plane cut off
/// is.
void clipPoint(const FeedbackVertex& v, FeedbackOutput& out);
void clipLine(const FeedbackVertex& v0, const FeedbackVertex& v1, const FeedbackRaster& raster,
              FeedbackOutput& out);
void clipTriangle(const FeedbackVertex& v0, const FeedbackVertex& v1, const FeedbackVertex& v2,
                  const FeedbackRaster& raster, FeedbackOutput& out, unsigned edges = 0b111,
                  bool resetsStipple = true);

/// Mesa's conversion of a hit's window z in [0, 1] to the hit record's unsigned integer:
/// (GLuint)((GLfloat)0xffffffff · z) in float, converted as x86-64 converts (through a 64-bit
/// integer, so z = 1 gives 2^32 → 0, as Mesa 22.3 on x86-64 writes it).
GLuint hitDepth(float z);

}  // namespace lightlab::gl
