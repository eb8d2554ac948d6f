// GLU's gluPerspective and gluLookAt (SGI's libGLU arithmetic: the perspective in double, the
// look-at in float) and GLUT's solids as freeglut 3.x's fg_geometry.c builds and draws them:
// the same vertices, normals and float circle tables, drawn as the same triangle strips and
// triangle lists (through the array-draw path, so display lists record them and the current
// normal is left alone, as freeglut's glDrawElements leaves it); the teapot is glut_teapot.cpp.
#include <GL/freeglut_std.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab/gl/entry.h"
#include "lightlab/gl/glut_teapot.h"

namespace {

using lightlab::gl::ArrayVertex;
using lightlab::gl::Context;
using lightlab::gl::guarded;

struct Geometry {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

/// freeglut's fghCircleTable: n + 1 samples of (sin, cos) at angle·i, the angle 2π/n (π/n for a
/// half circle) computed in float; a negative n runs clockwise. The last sample closes the loop.
void circleTable(std::vector<float>& sint, std::vector<float>& cost, int n, bool halfCircle) {
  const int size = std::abs(n);
  const float angle =
      (halfCircle ? 1.0f : 2.0f) * std::numbers::pi_v<float> / static_cast<float>(n == 0 ? 1 : n);
  sint.assign(static_cast<std::size_t>(size) + 1, 0.0f);
  cost.assign(static_cast<std::size_t>(size) + 1, 0.0f);
  cost[0] = 1.0f;
  for (int i = 1; i < size; ++i) {
    const double a = static_cast<double>(angle * static_cast<float>(i));
    sint[static_cast<std::size_t>(i)] = static_cast<float>(std::sin(a));
    cost[static_cast<std::size_t>(i)] = static_cast<float>(std::cos(a));
  }
  const auto last = static_cast<std::size_t>(size);
  sint[last] = halfCircle ? 0.0f : sint[0];
  cost[last] = halfCircle ? -1.0f : cost[0];
}

/// Draws `indices` of `g` as `mode` through the current context's array path.
void draw(const Geometry& g, GLenum mode, const std::vector<unsigned>& indices) {
  Context* c = lightlab::gl::currentContext();
  if (!c) return;
  std::vector<ArrayVertex> vertices;
  vertices.reserve(indices.size());
  for (unsigned i : indices) {
    ArrayVertex v;
    v.position = glm::vec4(g.positions[i], 1.0f);
    v.normal = g.normals[i];
    v.hasPosition = v.hasNormal = true;
    vertices.push_back(v);
  }
  c->dispatch([mode, v = std::move(vertices)](Context& k) { k.drawElements(mode, v); });
}

/// Draws parts of `perPart` indices each as `mode` (one glDrawElements each, as freeglut).
void drawParts(const Geometry& g, const std::vector<unsigned>& indices, std::size_t perPart,
               GLenum mode = GL_TRIANGLE_STRIP) {
  if (perPart == 0) return;
  for (std::size_t first = 0; first + perPart <= indices.size(); first += perPart) {
    const auto begin = indices.begin() + static_cast<std::ptrdiff_t>(first);
    draw(g, mode, std::vector<unsigned>(begin, begin + static_cast<std::ptrdiff_t>(perPart)));
  }
}

/// freeglut's fghGenerateSphere: the top pole, stacks − 1 rings of `slices` vertices, the
/// bottom pole (nothing for slices ≤ 0 or stacks < 2).
Geometry sphereGeometry(float radius, int slices, int stacks) {
  Geometry g;
  if (slices <= 0 || stacks < 2) return g;
  std::vector<float> sint1, cost1, sint2, cost2;
  circleTable(sint1, cost1, -slices, false);
  circleTable(sint2, cost2, stacks, true);
  g.positions.push_back({0.0f, 0.0f, radius});
  g.normals.push_back({0.0f, 0.0f, 1.0f});
  for (int i = 1; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto uj = static_cast<std::size_t>(j), ui = static_cast<std::size_t>(i);
      const glm::vec3 n(cost1[uj] * sint2[ui], sint1[uj] * sint2[ui], cost2[ui]);
      g.positions.push_back(n * radius);
      g.normals.push_back(n);
    }
  }
  g.positions.push_back({0.0f, 0.0f, -radius});
  g.normals.push_back({0.0f, 0.0f, -1.0f});
  return g;
}

void sphere(float radius, int slices, int stacks) {
  const Geometry g = sphereGeometry(radius, slices, stacks);
  if (g.positions.empty()) return;
  const auto s = static_cast<unsigned>(slices);
  const auto last = static_cast<unsigned>(g.positions.size() - 1);
  std::vector<unsigned> idx;
  // Top stack: strip between the first ring and the pole.
  for (unsigned j = 0; j < s; ++j) idx.insert(idx.end(), {j + 1, 0});
  idx.insert(idx.end(), {1, 0});
  for (unsigned i = 0; i + 2 < static_cast<unsigned>(stacks); ++i) {
    const unsigned offset = 1 + i * s;
    for (unsigned j = 0; j < s; ++j) idx.insert(idx.end(), {offset + j + s, offset + j});
    idx.insert(idx.end(), {offset + s, offset});
  }
  const unsigned offset = 1 + (static_cast<unsigned>(stacks) - 2) * s;
  for (unsigned j = 0; j < s; ++j) idx.insert(idx.end(), {last, offset + j});
  idx.insert(idx.end(), {last, offset});
  drawParts(g, idx, (s + 1) * 2);
}

/// freeglut's wire sphere: a line strip from pole to pole for each slice, then a line loop for
/// each ring.
void wireSphere(float radius, int slices, int stacks) {
  const Geometry g = sphereGeometry(radius, slices, stacks);
  if (g.positions.empty()) return;
  const auto s = static_cast<unsigned>(slices), st = static_cast<unsigned>(stacks);
  const auto last = static_cast<unsigned>(g.positions.size() - 1);
  std::vector<unsigned> sliceIdx, stackIdx;
  for (unsigned i = 0; i < s; ++i) {
    sliceIdx.push_back(0);
    for (unsigned j = 0; j + 1 < st; ++j) sliceIdx.push_back(1 + i + j * s);
    sliceIdx.push_back(last);
  }
  for (unsigned i = 0; i + 1 < st; ++i) {
    for (unsigned j = 0; j < s; ++j) stackIdx.push_back(1 + i * s + j);
  }
  drawParts(g, sliceIdx, st + 1, GL_LINE_STRIP);
  drawParts(g, stackIdx, s, GL_LINE_LOOP);
}

/// freeglut's fghGenerateCone: the base's centre and ring (normals down), then stacks + 1 rings
/// of the side (nothing for slices ≤ 0 or stacks < 1).
Geometry coneGeometry(float base, float height, int slices, int stacks) {
  Geometry g;
  if (slices <= 0 || stacks < 1) return g;
  std::vector<float> sint, cost;
  circleTable(sint, cost, -slices, false);
  const float zStep = height / static_cast<float>(stacks);
  const float rStep = base / static_cast<float>(stacks);
  const double hyp = std::sqrt(static_cast<double>(height * height + base * base));
  const auto cosn = static_cast<float>(static_cast<double>(height) / hyp);
  const auto sinn = static_cast<float>(static_cast<double>(base) / hyp);
  float z = 0.0f, r = base;
  g.positions.push_back({0.0f, 0.0f, z});
  g.normals.push_back({0.0f, 0.0f, -1.0f});
  for (int j = 0; j < slices; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    g.positions.push_back({cost[uj] * r, sint[uj] * r, z});
    g.normals.push_back({0.0f, 0.0f, -1.0f});
  }
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      g.positions.push_back({cost[uj] * r, sint[uj] * r, z});
      g.normals.push_back({cost[uj] * cosn, sint[uj] * cosn, sinn});
    }
    z += zStep;
    r -= rStep;
  }
  return g;
}

void cone(float base, float height, int slices, int stacks) {
  const Geometry g = coneGeometry(base, height, slices, stacks);
  if (g.positions.empty()) return;
  const auto s = static_cast<unsigned>(slices);
  std::vector<unsigned> idx;
  // The base: a strip between the centre and the base ring.
  for (unsigned j = 0; j < s; ++j) idx.insert(idx.end(), {0, j + 1});
  idx.insert(idx.end(), {0, 1});
  for (unsigned i = 0; i < static_cast<unsigned>(stacks); ++i) {
    const unsigned offset = 1 + (i + 1) * s;
    for (unsigned j = 0; j < s; ++j) idx.insert(idx.end(), {offset + j, offset + j + s});
    idx.insert(idx.end(), {offset, offset + s});
  }
  drawParts(g, idx, (s + 1) * 2);
}

/// freeglut's wire cone: one GL_LINES draw of a line from the base to the apex for each slice,
/// then a line loop for each of the side's rings but the base's.
void wireCone(float base, float height, int slices, int stacks) {
  const Geometry g = coneGeometry(base, height, slices, stacks);
  if (g.positions.empty()) return;
  const auto s = static_cast<unsigned>(slices), st = static_cast<unsigned>(stacks);
  std::vector<unsigned> sliceIdx, stackIdx;
  for (unsigned i = 0; i < s; ++i)
    sliceIdx.insert(sliceIdx.end(), {1 + i + s, 1 + i + (st + 1) * s});
  for (unsigned i = 0; i < st; ++i) {
    for (unsigned j = 0; j < s; ++j) stackIdx.push_back(1 + (i + 1) * s + j);
  }
  drawParts(g, sliceIdx, sliceIdx.size(), GL_LINES);
  drawParts(g, stackIdx, s, GL_LINE_LOOP);
}

/// freeglut's fghGenerateTorus: `rings` rings of `sides` vertices (nothing for sides < 2 or
/// rings < 2).
Geometry torusGeometry(float innerRadius, float outerRadius, int sides, int rings) {
  Geometry g;
  if (sides < 2 || rings < 2) return g;
  std::vector<float> spsi, cpsi, sphi, cphi;
  circleTable(spsi, cpsi, rings, false);
  circleTable(sphi, cphi, -sides, false);
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < sides; ++i) {
      const auto uj = static_cast<std::size_t>(j), ui = static_cast<std::size_t>(i);
      const float ring = outerRadius + cphi[ui] * innerRadius;
      g.positions.push_back({cpsi[uj] * ring, spsi[uj] * ring, sphi[ui] * innerRadius});
      g.normals.push_back({cpsi[uj] * cphi[ui], spsi[uj] * cphi[ui], sphi[ui]});
    }
  }
  return g;
}

void torus(float innerRadius, float outerRadius, int sides, int rings) {
  const Geometry g = torusGeometry(innerRadius, outerRadius, sides, rings);
  if (g.positions.empty()) return;
  std::vector<unsigned> idx;
  for (int i = 0; i < sides; ++i) {
    const int ioff = i == sides - 1 ? -i : 1;
    for (int j = 0; j < rings; ++j) {
      const int offset = j * sides + i;
      idx.insert(idx.end(), {static_cast<unsigned>(offset), static_cast<unsigned>(offset + ioff)});
    }
    idx.insert(idx.end(), {static_cast<unsigned>(i), static_cast<unsigned>(i + ioff)});
  }
  drawParts(g, idx, (static_cast<std::size_t>(rings) + 1) * 2);
}

/// freeglut's wire torus: a line loop for each ring, then one for each side.
void wireTorus(float innerRadius, float outerRadius, int sides, int rings) {
  const Geometry g = torusGeometry(innerRadius, outerRadius, sides, rings);
  if (g.positions.empty()) return;
  const auto ns = static_cast<unsigned>(sides), nr = static_cast<unsigned>(rings);
  std::vector<unsigned> ringIdx, sideIdx;
  for (unsigned j = 0; j < nr; ++j) {
    for (unsigned i = 0; i < ns; ++i) ringIdx.push_back(j * ns + i);
  }
  for (unsigned i = 0; i < ns; ++i) {
    for (unsigned j = 0; j < nr; ++j) sideIdx.push_back(j * ns + i);
  }
  drawParts(g, ringIdx, ns, GL_LINE_LOOP);
  drawParts(g, sideIdx, nr, GL_LINE_LOOP);
}

/// A polyhedron as freeglut draws it: face f's vertices (vertexIndex[f·n .. f·n+n−1]) with the
/// face's normal, n = 3 drawn as a triangle list, n = 4 and 5 split as freeglut's vert4Decomp
/// (0,1,2, 0,2,3) and vert5Decomp (0,1,2, 0,2,4, 4,2,3).
void polyhedron(const float* vertices, const float* faceNormals, const unsigned char* vertexIndex,
                int faces, int n, float scale = 1.0f, bool wire = false) {
  Geometry g;
  for (int f = 0; f < faces; ++f) {
    for (int k = 0; k < n; ++k) {
      const int v = vertexIndex[f * n + k] * 3;
      g.positions.push_back(glm::vec3(vertices[v], vertices[v + 1], vertices[v + 2]) * scale);
      g.normals.push_back({faceNormals[f * 3], faceNormals[f * 3 + 1], faceNormals[f * 3 + 2]});
    }
  }
  if (wire) {  // freeglut's wire polyhedra: each face's vertices as a line loop
    std::vector<unsigned> all(g.positions.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<unsigned>(i);
    drawParts(g, all, static_cast<std::size_t>(n), GL_LINE_LOOP);
    return;
  }
  static const unsigned quad[] = {0, 1, 2, 0, 2, 3};
  static const unsigned pentagon[] = {0, 1, 2, 0, 2, 4, 4, 2, 3};
  std::vector<unsigned> idx;
  for (int f = 0; f < faces; ++f) {
    const auto first = static_cast<unsigned>(f * n);
    if (n == 3) {
      idx.insert(idx.end(), {first, first + 1, first + 2});
    } else {
      for (unsigned k : n == 4 ? std::vector<unsigned>(std::begin(quad), std::end(quad))
                               : std::vector<unsigned>(std::begin(pentagon), std::end(pentagon))) {
        idx.push_back(first + k);
      }
    }
  }
  draw(g, GL_TRIANGLES, idx);
}

// freeglut 3.x's tables (fg_geometry.c): vertex coordinates, per-face normals, face vertices.
constexpr float kCubeV[] = {.5f, .5f,  .5f,  -.5f, .5f, .5f,  -.5f, -.5f, .5f,  .5f,  -.5f, .5f,
                            .5f, -.5f, -.5f, .5f,  .5f, -.5f, -.5f, .5f,  -.5f, -.5f, -.5f, -.5f};
constexpr float kCubeN[] = {0, 0, 1, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, -1};
constexpr unsigned char kCubeI[] = {0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1,
                                    1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5};

constexpr float kTetV[] = {1.0f,
                           0.0f,
                           0.0f,
                           -0.333333333333f,
                           0.942809041582f,
                           0.0f,
                           -0.333333333333f,
                           -0.471404520791f,
                           0.816496580928f,
                           -0.333333333333f,
                           -0.471404520791f,
                           -0.816496580928f};
constexpr float kTetN[] = {-1.0f,
                           0.0f,
                           0.0f,
                           0.333333333333f,
                           -0.942809041582f,
                           0.0f,
                           0.333333333333f,
                           0.471404520791f,
                           -0.816496580928f,
                           0.333333333333f,
                           0.471404520791f,
                           0.816496580928f};
constexpr unsigned char kTetI[] = {1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2};

constexpr float kOctV[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1};
constexpr float kS = 0.577350269189f;  // √(1/3)
constexpr float kOctN[] = {kS,  kS, kS, kS,  kS, -kS, kS,  -kS, kS, kS,  -kS, -kS,
                           -kS, kS, kS, -kS, kS, -kS, -kS, -kS, kS, -kS, -kS, -kS};
constexpr unsigned char kOctI[] = {0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5,
                                   3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4};

constexpr float kPhi = 1.61803398875f, kInv = 0.61803398875f;
constexpr float kDodV[] = {
    0, kPhi,  kInv,  -1,   1,     1,  -kInv, 0,    kPhi,  kInv,  0,     kPhi,  1,     1,     1,
    0, kPhi,  -kInv, 1,    1,     -1, kInv,  0,    -kPhi, -kInv, 0,     -kPhi, -1,    1,     -1,
    0, -kPhi, kInv,  1,    -1,    1,  -1,    -1,   1,     0,     -kPhi, -kInv, -1,    -1,    -1,
    1, -1,    -1,    kPhi, -kInv, 0,  kPhi,  kInv, 0,     -kPhi, kInv,  0,     -kPhi, -kInv, 0};
constexpr float kA = 0.525731112119f, kB = 0.850650808354f;
constexpr float kDodN[] = {0,  kA, kB, 0,   kA,  -kB, 0,   -kA, kB,  0,   -kA, -kB,
                           kB, 0,  kA, -kB, 0,   kA,  kB,  0,   -kA, -kB, 0,   -kA,
                           kA, kB, 0,  kA,  -kB, 0,   -kA, kB,  0,   -kA, -kB, 0};
constexpr unsigned char kDodI[] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  9, 10, 11, 3,  2,  12,
                                   13, 14, 8,  7,  15, 3,  11, 16, 17, 4, 2,  1,  18, 19, 12,
                                   7,  6,  17, 16, 15, 8,  14, 19, 18, 9, 17, 6,  5,  0,  4,
                                   16, 11, 10, 13, 15, 18, 1,  0,  5,  9, 19, 14, 13, 10, 12};

constexpr float kIcoV[] = {1.0f,
                           0.0f,
                           0.0f,
                           0.447213595500f,
                           0.894427191000f,
                           0.0f,
                           0.447213595500f,
                           0.276393202252f,
                           0.850650808354f,
                           0.447213595500f,
                           -0.723606797748f,
                           0.525731112119f,
                           0.447213595500f,
                           -0.723606797748f,
                           -0.525731112119f,
                           0.447213595500f,
                           0.276393202252f,
                           -0.850650808354f,
                           -0.447213595500f,
                           -0.894427191000f,
                           0.0f,
                           -0.447213595500f,
                           -0.276393202252f,
                           0.850650808354f,
                           -0.447213595500f,
                           0.723606797748f,
                           0.525731112119f,
                           -0.447213595500f,
                           0.723606797748f,
                           -0.525731112119f,
                           -0.447213595500f,
                           -0.276393202252f,
                           -0.850650808354f,
                           -1.0f,
                           0.0f,
                           0.0f};
constexpr float kIcoN[] = {0.760845213037948f,  0.470228201835026f,  0.341640786498800f,
                           0.760845213036861f,  -0.179611190632978f, 0.552786404500000f,
                           0.760845213033849f,  -0.581234022404097f, 0.0f,
                           0.760845213036861f,  -0.179611190632978f, -0.552786404500000f,
                           0.760845213037948f,  0.470228201835026f,  -0.341640786498800f,
                           0.179611190628666f,  0.760845213037948f,  0.552786404498399f,
                           0.179611190634277f,  -0.290617011204044f, 0.894427191000000f,
                           0.179611190633958f,  -0.940456403667806f, 0.0f,
                           0.179611190634278f,  -0.290617011204044f, -0.894427191000000f,
                           0.179611190628666f,  0.760845213037948f,  -0.552786404498399f,
                           -0.179611190633958f, 0.940456403667806f,  0.0f,
                           -0.179611190634277f, 0.290617011204044f,  0.894427191000000f,
                           -0.179611190628666f, -0.760845213037948f, 0.552786404498399f,
                           -0.179611190628666f, -0.760845213037948f, -0.552786404498399f,
                           -0.179611190634277f, 0.290617011204044f,  -0.894427191000000f,
                           -0.760845213036861f, 0.179611190632978f,  -0.552786404500000f,
                           -0.760845213033849f, 0.581234022404097f,  0.0f,
                           -0.760845213036861f, 0.179611190632978f,  0.552786404500000f,
                           -0.760845213037948f, -0.470228201835026f, 0.341640786498800f,
                           -0.760845213037948f, -0.470228201835026f, -0.341640786498800f};
constexpr unsigned char kIcoI[] = {0,  1, 2,  0,  2, 3, 0,  3, 4, 0,  4,  5,  0,  5,  1,
                                   1,  8, 2,  2,  7, 3, 3,  6, 4, 4,  10, 5,  5,  9,  1,
                                   1,  9, 8,  2,  8, 7, 3,  7, 6, 4,  6,  10, 5,  10, 9,
                                   11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6,  7,  11, 10, 6};

}  // namespace

extern "C" {

void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
  guarded([&](Context&) {
    // SGI libGLU (project.c), in double; degenerate arguments leave the matrix alone.
    const double radians = fovy / 2.0 * std::numbers::pi / 180.0;
    const double deltaZ = zFar - zNear;
    const double sine = std::sin(radians);
    if (deltaZ == 0.0 || sine == 0.0 || aspect == 0.0) return;
    const double cotangent = std::cos(radians) / sine;
    GLdouble m[16] = {};
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(zFar + zNear) / deltaZ;
    m[11] = -1.0;
    m[14] = -2.0 * zNear * zFar / deltaZ;
    glMultMatrixd(m);
  });
}

void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX,
                          GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY,
                          GLdouble upZ) {
  guarded([&](Context&) {
    // SGI libGLU (project.c), in float: forward and side normalized, up recomputed as
    // side × forward, then the eye translated to the origin.
    auto normalize = [](glm::vec3& v) {
      const auto r =
          static_cast<float>(std::sqrt(static_cast<double>(v.x * v.x + v.y * v.y + v.z * v.z)));
      if (r == 0.0f) return;
      v /= r;
    };
    glm::vec3 forward(static_cast<float>(centerX - eyeX), static_cast<float>(centerY - eyeY),
                      static_cast<float>(centerZ - eyeZ));
    glm::vec3 up(static_cast<float>(upX), static_cast<float>(upY), static_cast<float>(upZ));
    normalize(forward);
    glm::vec3 side = glm::cross(forward, up);
    normalize(side);
    up = glm::cross(side, forward);
    GLfloat m[16] = {side.x, up.x, -forward.x, 0.0f, side.y, up.y, -forward.y, 0.0f,
                     side.z, up.z, -forward.z, 0.0f, 0.0f,   0.0f, 0.0f,       1.0f};
    glMultMatrixf(m);
    glTranslated(-eyeX, -eyeY, -eyeZ);
  });
}

// freeglut_std.h declares these without a visibility; the library exports them.
#pragma GCC visibility push(default)

void FGAPIENTRY glutSolidSphere(double radius, GLint slices, GLint stacks) {
  guarded([&](Context&) { sphere(static_cast<float>(radius), slices, stacks); });
}

void FGAPIENTRY glutSolidCone(double base, double height, GLint slices, GLint stacks) {
  guarded([&](Context&) {
    cone(static_cast<float>(base), static_cast<float>(height), slices, stacks);
  });
}

void FGAPIENTRY glutSolidTorus(double innerRadius, double outerRadius, GLint sides, GLint rings) {
  guarded([&](Context&) {
    torus(static_cast<float>(innerRadius), static_cast<float>(outerRadius), sides, rings);
  });
}

void FGAPIENTRY glutSolidCube(double size) {
  guarded([&](Context&) { polyhedron(kCubeV, kCubeN, kCubeI, 6, 4, static_cast<float>(size)); });
}

void FGAPIENTRY glutSolidTetrahedron(void) {
  guarded([&](Context&) { polyhedron(kTetV, kTetN, kTetI, 4, 3); });
}

void FGAPIENTRY glutSolidOctahedron(void) {
  guarded([&](Context&) { polyhedron(kOctV, kOctN, kOctI, 8, 3); });
}

void FGAPIENTRY glutSolidDodecahedron(void) {
  guarded([&](Context&) { polyhedron(kDodV, kDodN, kDodI, 12, 5); });
}

void FGAPIENTRY glutSolidIcosahedron(void) {
  guarded([&](Context&) { polyhedron(kIcoV, kIcoN, kIcoI, 20, 3); });
}

void FGAPIENTRY glutWireSphere(double radius, GLint slices, GLint stacks) {
  guarded([&](Context&) { wireSphere(static_cast<float>(radius), slices, stacks); });
}

void FGAPIENTRY glutWireCone(double base, double height, GLint slices, GLint stacks) {
  guarded([&](Context&) {
    wireCone(static_cast<float>(base), static_cast<float>(height), slices, stacks);
  });
}

void FGAPIENTRY glutWireTorus(double innerRadius, double outerRadius, GLint sides, GLint rings) {
  guarded([&](Context&) {
    wireTorus(static_cast<float>(innerRadius), static_cast<float>(outerRadius), sides, rings);
  });
}

void FGAPIENTRY glutWireCube(double size) {
  guarded(
      [&](Context&) { polyhedron(kCubeV, kCubeN, kCubeI, 6, 4, static_cast<float>(size), true); });
}

void FGAPIENTRY glutWireTetrahedron(void) {
  guarded([&](Context&) { polyhedron(kTetV, kTetN, kTetI, 4, 3, 1.0f, true); });
}

void FGAPIENTRY glutWireOctahedron(void) {
  guarded([&](Context&) { polyhedron(kOctV, kOctN, kOctI, 8, 3, 1.0f, true); });
}

void FGAPIENTRY glutWireDodecahedron(void) {
  guarded([&](Context&) { polyhedron(kDodV, kDodN, kDodI, 12, 5, 1.0f, true); });
}

void FGAPIENTRY glutWireIcosahedron(void) {
  guarded([&](Context&) { polyhedron(kIcoV, kIcoN, kIcoI, 20, 3, 1.0f, true); });
}

void FGAPIENTRY glutSolidTeapot(double size) {
  guarded([&](Context& c) {
    const lightlab::gl::TeapotGeometry t = lightlab::gl::freeglutTeapot(static_cast<float>(size));
    std::vector<ArrayVertex> vertices;
    vertices.reserve(t.indices.size());
    for (std::uint32_t i : t.indices) {
      ArrayVertex v;
      v.position = glm::vec4(t.positions[i], 1.0f);
      v.normal = t.normals[i];
      v.texcoord = glm::vec4(t.texcoords[i], 0.0f, 1.0f);
      v.hasPosition = v.hasNormal = v.hasTexcoord = true;
      vertices.push_back(v);
    }
    c.dispatch([v = std::move(vertices)](Context& k) { k.drawElements(GL_TRIANGLES, v); });
  });
}

void FGAPIENTRY glutWireTeapot(double size) {
  guarded([&](Context&) {
    const lightlab::gl::TeapotGeometry t =
        lightlab::gl::freeglutTeapot(static_cast<float>(size), true);
    const Geometry g{t.positions, t.normals};
    const std::vector<unsigned> indices(t.indices.begin(), t.indices.end());
    drawParts(g, indices, 10, GL_LINE_STRIP);  // GLUT_WIRE_N_SUBDIV vertices per strip
  });
}

#pragma GCC visibility pop

}  // extern "C"
