// The evaluators' state and arithmetic (eval.h). Every expression below keeps the operand order
// and the float roundings of Mesa's math/m_eval.c (this file compiles with -ffp-contract=off:
// no fused multiply-adds), so that a map evaluates to the same floats as in Mesa.
#include "lightlab/gl/eval.h"

#include <algorithm>

namespace lightlab::gl {

namespace {

// 1/i in float for i in [1, kMaxEvalOrder): the binomial coefficient C(n, i) is built as
// C(n, i − 1) · (n − i + 1) · (1/i), two float products, as Mesa's inv_tab does.
struct Inverses {
  std::array<float, kMaxEvalOrder> of{};
  Inverses() {
    for (int i = 1; i < kMaxEvalOrder; ++i)
      of[static_cast<std::size_t>(i)] = 1.0f / static_cast<float>(i);
  }
};
const Inverses kInverse;

// A de Casteljau reduction in one direction: n values become n − 1, a[i] = s·a[i] + t·a[i + 1].
void reduce(float* a, int n, float s, float t) {
  for (int i = 0; i + 1 < n; ++i) a[i] = s * a[i] + t * a[i + 1];
}

}  // namespace

int evalAttribIndex(GLenum target, int dims) {
  // gl.h numbers both groups alike: COLOR_4, INDEX, NORMAL, TEXTURE_COORD_1–4, VERTEX_3,
  // VERTEX_4 (GL_MAP1_* 0x0D90–0x0D98, GL_MAP2_* 0x0DB0–0x0DB8).
  const GLenum first = dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
  if (target < first || target > first + 8) return -1;
  switch (target - first) {
    case 0:
      return static_cast<int>(EvalAttrib::Color4);
    case 1:
      return static_cast<int>(EvalAttrib::Index);
    case 2:
      return static_cast<int>(EvalAttrib::Normal);
    case 3:
      return static_cast<int>(EvalAttrib::Texture1);
    case 4:
      return static_cast<int>(EvalAttrib::Texture2);
    case 5:
      return static_cast<int>(EvalAttrib::Texture3);
    case 6:
      return static_cast<int>(EvalAttrib::Texture4);
    case 7:
      return static_cast<int>(EvalAttrib::Vertex3);
    default:
      return static_cast<int>(EvalAttrib::Vertex4);
  }
}

int evalComponents(GLenum target) {
  int index = evalAttribIndex(target, 1);
  if (index < 0) index = evalAttribIndex(target, 2);
  if (index < 0) return 0;
  static constexpr int kComponents[kEvalAttribs] = {3, 4, 1, 4, 3, 1, 2, 3, 4};
  return kComponents[index];
}

EvalState::EvalState() {
  // GL 2.1 table 6.30: every map starts as order 1 over [0, 1] with this one control point.
  static constexpr float kInitial[kEvalAttribs][4] = {{0, 0, 0, 1}, {0, 0, 0, 1}, {1, 0, 0, 0},
                                                      {1, 1, 1, 1}, {0, 0, 1, 0}, {0, 0, 0, 1},
                                                      {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
  static constexpr int kComponents[kEvalAttribs] = {3, 4, 1, 4, 3, 1, 2, 3, 4};
  for (int a = 0; a < kEvalAttribs; ++a) {
    const auto i = static_cast<std::size_t>(a);
    std::vector<float> point(kInitial[a], kInitial[a] + kComponents[a]);
    map1[i].points = point;
    map2[i].points = point;
  }
}

void evalCurve(const float* cp, int stride, int dim, int order, float t, float* out) {
  if (order < 2) {
    std::copy(cp, cp + dim, out);
    return;
  }
  // c(t) = Σ C(n−1, i) tⁱ s^(n−1−i) b_i, s = 1 − t, as ((C0·s·b0 + C1·t·b1)·s + C2·t²·b2)·s ...
  const float s = 1.0f - t;
  float binomial = static_cast<float>(order - 1);
  for (int k = 0; k < dim; ++k) out[k] = s * cp[k] + binomial * t * cp[stride + k];
  float tPower = t * t;
  for (int i = 2; i < order; ++i, tPower *= t) {
    binomial *= static_cast<float>(order - i);
    binomial *= kInverse.of[static_cast<std::size_t>(i)];
    const float* b = cp + static_cast<std::ptrdiff_t>(i) * stride;
    for (int k = 0; k < dim; ++k) out[k] = s * out[k] + binomial * tPower * b[k];
  }
}

void evalSurface(const float* cn, int dim, int uorder, int vorder, float u, float v, float* out) {
  // The curve points of one direction, then the curve through them (order-1 curves copy their
  // point, so the orders of one need no case of their own).
  float curvePoints[kMaxEvalOrder * 4];
  const int rowStride = vorder * dim;  // from point (i, j) to (i + 1, j)
  if (vorder > uorder) {
    for (int j = 0; j < vorder; ++j)
      evalCurve(cn + j * dim, rowStride, dim, uorder, u, curvePoints + j * dim);
    evalCurve(curvePoints, dim, dim, vorder, v, out);
  } else {
    for (int i = 0; i < uorder; ++i)
      evalCurve(cn + i * rowStride, dim, dim, vorder, v, curvePoints + i * dim);
    evalCurve(curvePoints, dim, dim, uorder, u, out);
  }
}

void evalSurfaceDerivatives(const float* cn, int dim, int uorder, int vorder, float u, float v,
                            float* out, float* du, float* dv) {
  const float us = 1.0f - u, vs = 1.0f - v;
  // One component at a time on a uorder × vorder grid g (row stride vorder).
  float g[kMaxEvalOrder * kMaxEvalOrder];
  float p[kMaxEvalOrder], q[kMaxEvalOrder];
  auto at = [&](int i, int j) -> float& { return g[i * vorder + j]; };
  for (int k = 0; k < dim; ++k) {
    for (int i = 0; i < uorder; ++i) {
      for (int j = 0; j < vorder; ++j) at(i, j) = cn[(i * vorder + j) * dim + k];
    }
    if (uorder == 1 || vorder == 1) {
      // A constant direction: the curve of the other one, its derivative, and zero.
      const bool alongV = uorder == 1;
      const int n = alongV ? vorder : uorder;
      const float s = alongV ? vs : us, t = alongV ? v : u;
      for (int i = 0; i < n; ++i) p[i] = g[i];
      float derivative = 0.0f;
      if (n > 1) {
        for (int m = n; m > 2; --m) reduce(p, m, s, t);
        derivative = p[1] - p[0];
        out[k] = s * p[0] + t * p[1];
      } else {
        out[k] = p[0];
      }
      du[k] = alongV ? 0.0f : derivative;
      dv[k] = alongV ? derivative : 0.0f;
      continue;
    }
    // Bilinear steps — along u, then the two results along v — while both orders exceed 2.
    int nu = uorder, nv = vorder;
    for (; nu > 2 && nv > 2; --nu, --nv) {
      for (int i = 0; i + 1 < nu; ++i) {
        for (int j = 0; j + 1 < nv; ++j) {
          const float a = us * at(i, j) + u * at(i + 1, j);
          const float b = us * at(i, j + 1) + u * at(i + 1, j + 1);
          at(i, j) = vs * a + v * b;
        }
      }
    }
    if (nu == 2 && nv == 2) {
      // The last bilinear step, v first, with both derivatives from the four points.
      du[k] = vs * (at(1, 0) - at(0, 0)) + v * (at(1, 1) - at(0, 1));
      dv[k] = us * (at(0, 1) - at(0, 0)) + u * (at(1, 1) - at(1, 0));
      out[k] = us * (vs * at(0, 0) + v * at(0, 1)) + u * (vs * at(1, 0) + v * at(1, 1));
    } else if (nu == 2) {
      // Two rows left: their blend along u (the points) and difference (∂/∂u), reduced along v.
      for (int j = 0; j < nv; ++j) {
        q[j] = at(1, j) - at(0, j);
        p[j] = us * at(0, j) + u * at(1, j);
      }
      for (int m = nv; m > 2; --m) {
        reduce(q, m, vs, v);
        reduce(p, m, vs, v);
      }
      dv[k] = p[1] - p[0];
      du[k] = vs * q[0] + v * q[1];
      out[k] = vs * p[0] + v * p[1];
    } else {
      // Two columns left: the same across.
      for (int i = 0; i < nu; ++i) {
        q[i] = at(i, 1) - at(i, 0);
        p[i] = vs * at(i, 0) + v * at(i, 1);
      }
      for (int m = nu; m > 2; --m) {
        reduce(q, m, us, u);
        reduce(p, m, us, u);
      }
      du[k] = p[1] - p[0];
      dv[k] = us * q[0] + u * q[1];
      out[k] = us * p[0] + u * p[1];
    }
  }
}

}  // namespace lightlab::gl
