// Evaluators (GL 1.1 §5.1): the one- and two-dimensional maps glMap1/glMap2 define, their
// switches, the grids of glMapGrid and GL_AUTO_NORMAL — the state Context keeps as one member —
// and the Bézier arithmetic that turns a domain coordinate into a position, normal, colour or
// texture coordinate. The arithmetic is Mesa's software evaluator's (math/m_eval.c), operation
// for operation in float, so evaluated vertices equal Mesa's bit for bit: Horner's scheme for
// curves and surfaces, de Casteljau's for a surface's point and partial derivatives when
// GL_AUTO_NORMAL asks for the normal. Context (context_eval.cpp) feeds the results to glVertex,
// glNormal, glColor and glTexCoord.
#pragma once

#include <GL/gl.h>

#include <array>
#include <vector>

namespace lightlab::gl {

/// GL_MAX_EVAL_ORDER, as Mesa (MAX_EVAL_ORDER).
inline constexpr int kMaxEvalOrder = 30;

/// The nine kinds of map of GL 1.1 table 5.1, in its order (index into EvalState's arrays).
enum class EvalAttrib {
  Vertex3,
  Vertex4,
  Index,
  Color4,
  Normal,
  Texture1,
  Texture2,
  Texture3,
  Texture4
};
inline constexpr int kEvalAttribs = 9;

/// The map kind of target (GL_MAP1_* when dims is 1, GL_MAP2_* when 2) as an index in
/// [0, kEvalAttribs), or −1 for anything else.
int evalAttribIndex(GLenum target, int dims);
/// Values per control point of a GL_MAP1_* or GL_MAP2_* target (table 5.1: 1–4), 0 otherwise.
int evalComponents(GLenum target);

/// A glMap1 map: order control points of k floats each, packed, over the domain [u1, u2]
/// (du = 1 / (u2 − u1) in float, as Mesa keeps it).
struct EvalMap1 {
  int order = 1;
  float u1 = 0.0f, u2 = 1.0f, du = 0.0f;
  std::vector<float> points;
};

/// A glMap2 map: uorder × vorder control points, point (i, j) at (i · vorder + j) · k.
struct EvalMap2 {
  int uorder = 1, vorder = 1;
  float u1 = 0.0f, u2 = 1.0f, du = 0.0f;
  float v1 = 0.0f, v2 = 1.0f, dv = 0.0f;
  std::vector<float> points;
};

/// The evaluator state (GL 2.1 table 6.30): maps with their initial single control points
/// (vertex (0, 0, 0, 1), index 1, colour (1, 1, 1, 1), normal (0, 0, 1), texture (0, 0, 0, 1)),
/// switches, grids and GL_AUTO_NORMAL.
struct EvalState {
  EvalState();
  std::array<EvalMap1, kEvalAttribs> map1;
  std::array<EvalMap2, kEvalAttribs> map2;
  std::array<bool, kEvalAttribs> enabled1{}, enabled2{};
  bool autoNormal = false;
  /// glMapGrid1: un segments of [u1, u2]; du = (u2 − u1) / un, computed by glMapGrid1 only, so
  /// 0 until the first call (Mesa's initial value, which glEvalMesh1 then steps by).
  int grid1un = 1;
  float grid1u1 = 0.0f, grid1u2 = 1.0f, grid1du = 0.0f;
  int grid2un = 1, grid2vn = 1;
  float grid2u1 = 0.0f, grid2u2 = 1.0f, grid2du = 0.0f;
  float grid2v1 = 0.0f, grid2v2 = 1.0f, grid2dv = 0.0f;
};

/// The Bézier curve of `order` control points of dim floats each (point i at cp + i · stride)
/// at t in [0, 1], by Horner's scheme with the binomial coefficients built incrementally in
/// float, into out[0, dim). order 1: the single point.
void evalCurve(const float* cp, int stride, int dim, int order, float t, float* out);
/// The tensor-product surface of a map's uorder × vorder points (EvalMap2's layout) at (u, v)
/// in [0, 1]², by Horner's scheme: a curve through each row or column, then the curve through
/// their points, in Mesa's order (along u first when vorder > uorder, else along v first).
void evalSurface(const float* cn, int dim, int uorder, int vorder, float u, float v, float* out);
/// The surface point and its partial derivative directions ∂/∂u, ∂/∂v (unscaled: only their
/// directions are meaningful) by de Casteljau's algorithm, for GL_AUTO_NORMAL. An order of 1 in
/// a direction gives a zero derivative there (Mesa reads past the control points then).
void evalSurfaceDerivatives(const float* cn, int dim, int uorder, int vorder, float u, float v,
                            float* out, float* du, float* dv);

}  // namespace lightlab::gl
