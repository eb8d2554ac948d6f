// Evaluators (GL 1.1 §5.1): glMap1/glMap2 with Mesa's errors, glMapGrid, glEvalCoord and
// glEvalPoint — the enabled maps evaluated (eval.h) and handed to glTexCoord, glColor, glNormal
// and glVertex without changing the current values — glEvalMesh as Mesa's vbo module steps its
// grid, glGetMap, and the switches' and grids' rows of the glEnable and glGet tables.
#include <cmath>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

namespace {

constexpr int index(EvalAttrib a) {
  return static_cast<int>(a);
}

// The vertex and texture maps in force: the 4-component map over the 3-component one (GL 2.1
// §5.1), the highest texture coordinate map over the lower ones; −1 for none.
int vertexMap(const std::array<bool, kEvalAttribs>& on) {
  if (on[index(EvalAttrib::Vertex4)]) return index(EvalAttrib::Vertex4);
  if (on[index(EvalAttrib::Vertex3)]) return index(EvalAttrib::Vertex3);
  return -1;
}

int textureMap(const std::array<bool, kEvalAttribs>& on) {
  for (EvalAttrib a :
       {EvalAttrib::Texture4, EvalAttrib::Texture3, EvalAttrib::Texture2, EvalAttrib::Texture1}) {
    if (on[index(a)]) return index(a);
  }
  return -1;
}

int components(int attrib) {
  static constexpr int kComponents[kEvalAttribs] = {3, 4, 1, 4, 3, 1, 2, 3, 4};
  return kComponents[attrib];
}

std::size_t at(int attrib) {
  return static_cast<std::size_t>(attrib);
}

}  // namespace

std::vector<CapabilityEntry> Context::evalCapabilities() {
  using C = const Context&;
  std::vector<CapabilityEntry> t;
  for (int a = 0; a < kEvalAttribs; ++a) {
    t.push_back({static_cast<GLenum>(GL_MAP1_COLOR_4 + a),
                 [](C c, GLenum cap) { return c.eval_.enabled1[at(evalAttribIndex(cap, 1))]; },
                 [](Context& c, GLenum cap, bool on) {
                   c.eval_.enabled1[at(evalAttribIndex(cap, 1))] = on;
                 }});
    t.push_back({static_cast<GLenum>(GL_MAP2_COLOR_4 + a),
                 [](C c, GLenum cap) { return c.eval_.enabled2[at(evalAttribIndex(cap, 2))]; },
                 [](Context& c, GLenum cap, bool on) {
                   c.eval_.enabled2[at(evalAttribIndex(cap, 2))] = on;
                 }});
  }
  t.push_back({GL_AUTO_NORMAL, [](C c, GLenum) { return c.eval_.autoNormal; },
               [](Context& c, GLenum, bool on) { c.eval_.autoNormal = on; }});
  return t;
}

std::vector<QueryEntry> Context::evalQueries() {
  using C = const Context&;
  using Kind = QueryValue::Kind;
  return {
      {GL_MAP1_GRID_DOMAIN, Kind::Float, 2,
       [](C c, GLenum, double* v) {
         v[0] = c.eval_.grid1u1;
         v[1] = c.eval_.grid1u2;
       }},
      {GL_MAP1_GRID_SEGMENTS, Kind::Integer, 1,
       [](C c, GLenum, double* v) { v[0] = c.eval_.grid1un; }},
      {GL_MAP2_GRID_DOMAIN, Kind::Float, 4,
       [](C c, GLenum, double* v) {
         v[0] = c.eval_.grid2u1;
         v[1] = c.eval_.grid2u2;
         v[2] = c.eval_.grid2v1;
         v[3] = c.eval_.grid2v2;
       }},
      {GL_MAP2_GRID_SEGMENTS, Kind::Integer, 2,
       [](C c, GLenum, double* v) {
         v[0] = c.eval_.grid2un;
         v[1] = c.eval_.grid2vn;
       }},
      {GL_MAX_EVAL_ORDER, Kind::Integer, 1, [](C, GLenum, double* v) { v[0] = kMaxEvalOrder; }},
  };
}

void Context::map1(GLenum target, float u1, float u2, GLint stride, GLint order,
                   const float* points) {
  // Mesa's order of checks (main/eval.c); points are the caller's, packed (k floats each).
  if (refuses(u1 == u2, GL_INVALID_VALUE)) return;
  if (reject(order < 1 || order > kMaxEvalOrder, GL_INVALID_VALUE)) return;
  if (reject(points == nullptr, GL_INVALID_VALUE)) return;
  const int k = evalComponents(target);
  if (reject(k == 0, GL_INVALID_ENUM) || reject(stride < k, GL_INVALID_VALUE)) return;
  const int attrib = evalAttribIndex(target, 1);
  if (reject(attrib < 0, GL_INVALID_ENUM)) return;
  EvalMap1& m = eval_.map1[at(attrib)];
  m.order = order;
  m.u1 = u1;
  m.u2 = u2;
  m.du = 1.0f / (u2 - u1);
  m.points.assign(points, points + static_cast<std::ptrdiff_t>(order) * k);
}

void Context::map2(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1,
                   float v2, GLint vstride, GLint vorder, const float* points) {
  if (refuses(u1 == u2, GL_INVALID_VALUE) || reject(v1 == v2, GL_INVALID_VALUE)) return;
  if (reject(uorder < 1 || uorder > kMaxEvalOrder, GL_INVALID_VALUE)) return;
  if (reject(vorder < 1 || vorder > kMaxEvalOrder, GL_INVALID_VALUE)) return;
  const int k = evalComponents(target);
  if (reject(k == 0, GL_INVALID_ENUM)) return;
  if (reject(ustride < k, GL_INVALID_VALUE) || reject(vstride < k, GL_INVALID_VALUE)) return;
  const int attrib = evalAttribIndex(target, 2);
  if (reject(attrib < 0, GL_INVALID_ENUM)) return;
  // Mesa checks no pointer here and would read through a null one later: nothing changes.
  if (points == nullptr) return;
  EvalMap2& m = eval_.map2[at(attrib)];
  m.uorder = uorder;
  m.vorder = vorder;
  m.u1 = u1;
  m.u2 = u2;
  m.du = 1.0f / (u2 - u1);
  m.v1 = v1;
  m.v2 = v2;
  m.dv = 1.0f / (v2 - v1);
  m.points.assign(points, points + static_cast<std::ptrdiff_t>(uorder) * vorder * k);
}

void Context::mapGrid1(GLint un, float u1, float u2) {
  if (refuses(un < 1, GL_INVALID_VALUE)) return;
  eval_.grid1un = un;
  eval_.grid1u1 = u1;
  eval_.grid1u2 = u2;
  eval_.grid1du = (u2 - u1) / static_cast<float>(un);
}

void Context::mapGrid2(GLint un, float u1, float u2, GLint vn, float v1, float v2) {
  if (refuses(un < 1, GL_INVALID_VALUE) || reject(vn < 1, GL_INVALID_VALUE)) return;
  eval_.grid2un = un;
  eval_.grid2u1 = u1;
  eval_.grid2u2 = u2;
  eval_.grid2du = (u2 - u1) / static_cast<float>(un);
  eval_.grid2vn = vn;
  eval_.grid2v1 = v1;
  eval_.grid2v2 = v2;
  eval_.grid2dv = (v2 - v1) / static_cast<float>(vn);
}

void Context::evalCoord1(float u) {
  // Without a vertex map the evaluated attributes would be restored at once: nothing happens.
  const int vertexAttrib = vertexMap(eval_.enabled1);
  if (vertexAttrib < 0) return;
  auto evaluate = [&](int attrib, glm::vec4 value) {
    const EvalMap1& m = eval_.map1[at(attrib)];
    const int k = components(attrib);
    evalCurve(m.points.data(), k, k, m.order, (u - m.u1) * m.du, &value[0]);
    return value;
  };
  // GL 2.1 §5.1: as if glTexCoord, glColor, glNormal and glVertex were called with the
  // evaluated values, except that the current values do not change (Mesa restores them).
  const CurrentAttrib saved = current_;
  if (const int t = textureMap(eval_.enabled1); t >= 0) {
    current_.texcoord = evaluate(t, {0.0f, 0.0f, 0.0f, 1.0f});
  }
  const bool colorMap = eval_.enabled1[at(index(EvalAttrib::Color4))];
  if (colorMap) color(evaluate(index(EvalAttrib::Color4), {0.0f, 0.0f, 0.0f, 1.0f}));
  if (eval_.enabled1[at(index(EvalAttrib::Normal))]) {
    current_.normal = glm::vec3(evaluate(index(EvalAttrib::Normal), {0.0f, 0.0f, 0.0f, 1.0f}));
  }
  vertex(evaluate(vertexAttrib, {0.0f, 0.0f, 0.0f, 1.0f}));
  current_.texcoord = saved.texcoord;
  current_.normal = saved.normal;
  if (colorMap) color(saved.color);
}

void Context::evalCoord2(float u, float v) {
  const int vertexAttrib = vertexMap(eval_.enabled2);
  if (vertexAttrib < 0) return;
  auto evaluate = [&](int attrib, glm::vec4 value) {
    const EvalMap2& m = eval_.map2[at(attrib)];
    evalSurface(m.points.data(), components(attrib), m.uorder, m.vorder, (u - m.u1) * m.du,
                (v - m.v1) * m.dv, &value[0]);
    return value;
  };
  const CurrentAttrib saved = current_;
  if (const int t = textureMap(eval_.enabled2); t >= 0) {
    current_.texcoord = evaluate(t, {0.0f, 0.0f, 0.0f, 1.0f});
  }
  const bool colorMap = eval_.enabled2[at(index(EvalAttrib::Color4))];
  if (colorMap) color(evaluate(index(EvalAttrib::Color4), {0.0f, 0.0f, 0.0f, 1.0f}));
  if (eval_.enabled2[at(index(EvalAttrib::Normal))] && !eval_.autoNormal) {
    current_.normal = glm::vec3(evaluate(index(EvalAttrib::Normal), {0.0f, 0.0f, 0.0f, 1.0f}));
  }
  glm::vec4 position{0.0f, 0.0f, 0.0f, 1.0f};
  if (eval_.autoNormal) {
    // GL 2.1 §5.1: the normal is ∂p/∂u × ∂p/∂v, normalized. For a rational (4-component) map the
    // derivatives of (x, y, z)/w, up to the factor 1/w² that normalizing removes. Mesa computes
    // point and derivatives by de Casteljau's algorithm here (not Horner's): so do we.
    const EvalMap2& m = eval_.map2[at(vertexAttrib)];
    const int k = components(vertexAttrib);
    float du[4] = {}, dv[4] = {};
    evalSurfaceDerivatives(m.points.data(), k, m.uorder, m.vorder, (u - m.u1) * m.du,
                           (v - m.v1) * m.dv, &position[0], du, dv);
    if (k == 4) {
      for (int i = 0; i < 3; ++i) {
        du[i] = du[i] * position[3] - du[3] * position[i];
        dv[i] = dv[i] * position[3] - dv[3] * position[i];
      }
    }
    glm::vec3 n{du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
                du[0] * dv[1] - du[1] * dv[0]};
    const float lengthSquared = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (lengthSquared != 0.0f) {
      const float inverse = 1.0f / std::sqrt(lengthSquared);
      n = {n[0] * inverse, n[1] * inverse, n[2] * inverse};
    }
    current_.normal = n;
  } else {
    position = evaluate(vertexAttrib, position);
  }
  vertex(position);
  current_.texcoord = saved.texcoord;
  current_.normal = saved.normal;
  if (colorMap) color(saved.color);
}

void Context::evalPoint1(GLint i) {
  // Mesa's arithmetic: the step from the grid's ends, not glMapGrid's stored du.
  const float du = (eval_.grid1u2 - eval_.grid1u1) / static_cast<float>(eval_.grid1un);
  evalCoord1(static_cast<float>(i) * du + eval_.grid1u1);
}

void Context::evalPoint2(GLint i, GLint j) {
  const float du = (eval_.grid2u2 - eval_.grid2u1) / static_cast<float>(eval_.grid2un);
  const float dv = (eval_.grid2v2 - eval_.grid2v1) / static_cast<float>(eval_.grid2vn);
  evalCoord2(static_cast<float>(i) * du + eval_.grid2u1,
             static_cast<float>(j) * dv + eval_.grid2v1);
}

void Context::evalMesh1(GLenum mode, GLint i1, GLint i2) {
  if (refuses(mode != GL_POINT && mode != GL_LINE)) return;
  if (vertexMap(eval_.enabled1) < 0) return;
  // As Mesa's vbo module: u steps by glMapGrid1's du, accumulated in float.
  const float du = eval_.grid1du;
  float u = eval_.grid1u1 + static_cast<float>(i1) * du;
  begin(mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
  for (long long i = i1; i <= i2; ++i, u += du) evalCoord1(u);
  end();
}

void Context::evalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  if (refuses(mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) return;
  if (vertexMap(eval_.enabled2) < 0) return;
  const float du = eval_.grid2du, dv = eval_.grid2dv;
  const float u1 = eval_.grid2u1 + static_cast<float>(i1) * du;
  const float v1 = eval_.grid2v1 + static_cast<float>(j1) * dv;
  float u = u1, v = v1;
  switch (mode) {
    case GL_POINT:
      begin(GL_POINTS);
      v = v1;
      for (long long j = j1; j <= j2; ++j, v += dv) {
        u = u1;
        for (long long i = i1; i <= i2; ++i, u += du) evalCoord2(u, v);
      }
      end();
      break;
    case GL_LINE:
      // A strip along u per row, then one along v per column (GL 2.1 §5.1's order).
      v = v1;
      for (long long j = j1; j <= j2; ++j, v += dv) {
        begin(GL_LINE_STRIP);
        u = u1;
        for (long long i = i1; i <= i2; ++i, u += du) evalCoord2(u, v);
        end();
      }
      u = u1;
      for (long long i = i1; i <= i2; ++i, u += du) {
        begin(GL_LINE_STRIP);
        v = v1;
        for (long long j = j1; j <= j2; ++j, v += dv) evalCoord2(u, v);
        end();
      }
      break;
    default:
      // A triangle strip per row: (u, v), (u, v + dv) along u.
      v = v1;
      for (long long j = j1; j < j2; ++j, v += dv) {
        begin(GL_TRIANGLE_STRIP);
        u = u1;
        for (long long i = i1; i <= i2; ++i, u += du) {
          evalCoord2(u, v);
          evalCoord2(u, v + dv);
        }
        end();
      }
      break;
  }
}

bool Context::getMap(GLenum target, GLenum query, std::vector<float>& out) {
  out.clear();
  if (refuses()) return false;
  const int k = evalComponents(target);
  if (reject(k == 0, GL_INVALID_ENUM)) return false;
  const int dims = evalAttribIndex(target, 1) >= 0 ? 1 : 2;
  const int attrib = evalAttribIndex(target, dims);
  switch (query) {
    case GL_COEFF:
      out = dims == 1 ? eval_.map1[at(attrib)].points : eval_.map2[at(attrib)].points;
      return true;
    case GL_ORDER:
      if (dims == 1) {
        out = {static_cast<float>(eval_.map1[at(attrib)].order)};
      } else {
        out = {static_cast<float>(eval_.map2[at(attrib)].uorder),
               static_cast<float>(eval_.map2[at(attrib)].vorder)};
      }
      return true;
    case GL_DOMAIN:
      if (dims == 1) {
        out = {eval_.map1[at(attrib)].u1, eval_.map1[at(attrib)].u2};
      } else {
        const EvalMap2& m = eval_.map2[at(attrib)];
        out = {m.u1, m.u2, m.v1, m.v2};
      }
      return true;
    default:
      error(GL_INVALID_ENUM);
      return false;
  }
}

}  // namespace lightlab::gl
