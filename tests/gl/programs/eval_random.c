/* Evaluators on random state (GL 1.1 §5.1): 48 tiles of 48 x 48, each a random map — 1D
 * curves (GL_MAP1_VERTEX_3/4 with colour maps, drawn by glEvalMesh1 GL_LINE/GL_POINT, by
 * glEvalCoord1 in a line strip, by glEvalPoint1) and 2D surfaces (GL_MAP2_VERTEX_3/4 of random
 * orders 1-7 over random domains and grids, drawn by glEvalMesh2 GL_FILL/GL_LINE/GL_POINT or
 * glEvalPoint2/glEvalCoord2, coloured by a GL_MAP2_COLOR_4 map, lit by a GL_MAP2_NORMAL map or
 * GL_AUTO_NORMAL, or textured by a GL_MAP2_TEXTURE_COORD_1..4 map) — some compiled into display
 * lists after which the control points are overwritten. The maps' coefficients, orders and
 * domains are logged through glGetMap{f,d,i}v, with the grids, the switches and GL_MAX_EVAL_ORDER.
 * The generator is a fixed LCG: both builds draw the same state. */
#include <stdio.h>

#include "harness.h"

static unsigned int seed = 20261224u;

static float rnd(void) { /* [0, 1) */
  seed = seed * 1664525u + 1013904223u;
  return (float)(seed >> 8) / 16777216.0f;
}

static float range(float lo, float hi) {
  return lo + (hi - lo) * rnd();
}

static int pick(int n) {
  return (int)(rnd() * (float)n) % n;
}

static const GLenum kTex2[4] = {GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
                                GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4};

static void tile(int k) {
  glViewport((k % 8) * 48, (k / 8) * 48, 48, 48);
}

/* Fills n points of dim components: positions in [-0.9, 0.9] (w in [0.6, 1.6] for dim 4,
 * x, y, z scaled by w so that the projected point stays inside), colours in [0, 1]. */
static void points(GLfloat* p, int n, int dim, int colour) {
  int i, c;
  for (i = 0; i < n; ++i) {
    const float w = dim == 4 && !colour ? range(0.6f, 1.6f) : 1.0f;
    for (c = 0; c < dim; ++c) {
      p[i * dim + c] = colour ? rnd() : range(-0.9f, 0.9f) * w;
    }
    if (dim == 4 && !colour) p[i * dim + 3] = w;
  }
}

static void logMap(const char* label, GLenum target) {
  GLfloat f[8 * 8 * 4];
  GLdouble d[8];
  GLint i[8 * 8 * 4], order[2] = {0, 0};
  char name[64];
  int n, comps = 4;
  glGetMapiv(target, GL_ORDER, order);
  n = order[0] * (order[1] > 0 ? order[1] : 1);
  if (target == GL_MAP1_VERTEX_3 || target == GL_MAP2_VERTEX_3 || target == GL_MAP2_NORMAL)
    comps = 3;
  if (n * comps > 8 * 8 * 4) n = 0;
  logInts(label, 2, order);
  glGetMapfv(target, GL_COEFF, f);
  sprintf(name, "%s COEFF f", label);
  logFloats(name, n * comps, f);
  glGetMapiv(target, GL_COEFF, i);
  sprintf(name, "%s COEFF i", label);
  logInts(name, n * comps, i);
  glGetMapdv(target, GL_DOMAIN, d);
  sprintf(name, "%s DOMAIN d", label);
  logDoubles(name, order[1] > 0 ? 4 : 2, d);
}

static void curves(int first, int count) {
  GLfloat cp[8 * 4], col[8 * 4];
  int k;
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  for (k = first; k < first + count; ++k) {
    const int order = 2 + pick(7), dim = 3 + pick(2), corder = 1 + pick(5);
    const GLenum target = dim == 3 ? GL_MAP1_VERTEX_3 : GL_MAP1_VERTEX_4;
    const float u1 = range(-2.0f, 2.0f), u2 = u1 + range(0.5f, 3.0f) * (pick(2) ? 1.0f : -1.0f);
    const int un = 3 + pick(40), how = pick(4);
    int i;
    tile(k);
    points(cp, order, dim, 0);
    points(col, corder, 4, 1);
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP1_VERTEX_4);
    glMap1f(target, u1, u2, dim, order, cp);
    glEnable(target);
    glMap1f(GL_MAP1_COLOR_4, u1, u2, 4, corder, col);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(un, u1, u2);
    if (how == 0) {
      glEvalMesh1(GL_LINE, 0, un);
    } else if (how == 1) {
      glEvalMesh1(GL_POINT, 0, un);
    } else if (how == 2) {
      glBegin(GL_LINE_STRIP);
      for (i = 0; i <= un; ++i) glEvalCoord1f(u1 + (u2 - u1) * (float)i / (float)un);
      glEnd();
    } else {
      glBegin(GL_POINTS);
      for (i = 0; i <= un; ++i) glEvalPoint1(i);
      glEnd();
    }
    if (k == first) logMap("curve map", target);
  }
  glDisable(GL_MAP1_COLOR_4);
}

static void surfaces(int first, int count, int list) {
  static GLfloat cp[7 * 7 * 4], other[7 * 7 * 4];
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f}, light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  int k;
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnable(GL_LIGHT0);
  for (k = first; k < first + count; ++k) {
    const int uorder = 1 + pick(7), vorder = 1 + pick(7), dim = 3 + pick(2);
    const int kind = pick(4); /* colour map, normal map, auto normal, texture map */
    const int auto_ = kind == 2 && uorder > 1 && vorder > 1;
    const GLenum target = dim == 3 ? GL_MAP2_VERTEX_3 : GL_MAP2_VERTEX_4;
    const float u1 = range(-1.0f, 1.0f), u2 = u1 + range(0.5f, 2.0f);
    const float v1 = range(-1.0f, 1.0f), v2 = v1 - range(0.5f, 2.0f);
    const int un = 2 + pick(12), vn = 2 + pick(12), mode = pick(5);
    const int aorder = 1 + pick(4), bord = 1 + pick(4), tex = pick(4);
    GLfloat diffuse[4];
    int i, j;
    tile(k);
    points(cp, uorder * vorder, dim, 0);
    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_MAP2_VERTEX_4);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_MAP2_NORMAL);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    for (i = 0; i < 4; ++i) glDisable(kTex2[i]);
    if (list) glNewList(1, GL_COMPILE);
    /* ustride vorder * dim + 1 (a gap between rows), vstride dim: the copy reads both */
    for (i = 0; i < uorder; ++i) {
      for (j = 0; j < vorder * dim; ++j)
        other[i * (vorder * dim + 1) + j] = cp[i * vorder * dim + j];
    }
    glMap2f(target, u1, u2, vorder * dim + 1, uorder, v1, v2, dim, vorder, other);
    glEnable(target);
    if (kind == 0) {
      points(other, aorder * bord, 4, 1);
      glMap2f(GL_MAP2_COLOR_4, u1, u2, 4, aorder, v1, v2, 4 * aorder, bord, other);
      glEnable(GL_MAP2_COLOR_4);
    } else if (kind == 1 || kind == 2) {
      for (i = 0; i < 3; ++i) diffuse[i] = range(0.2f, 0.9f);
      diffuse[3] = 1.0f;
      glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
      glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
      glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, range(5.0f, 60.0f));
      glEnable(GL_LIGHTING);
      if (auto_) {
        glEnable(GL_AUTO_NORMAL);
      } else {
        points(other, aorder * bord, 3, 0);
        glMap2f(GL_MAP2_NORMAL, u1, u2, 3 * bord, aorder, v1, v2, 3, bord, other);
        glEnable(GL_MAP2_NORMAL);
      }
    } else {
      points(other, aorder * bord, tex + 1, 1);
      for (i = 0; i < aorder * bord * (tex + 1); ++i) other[i] = other[i] * 3.0f - 1.0f;
      if (tex == 3) { /* q = 1: the pipeline divides q out per vertex (docs/gl.md) */
        for (i = 0; i < aorder * bord; ++i) other[i * 4 + 3] = 1.0f;
      }
      glMap2f(kTex2[tex], u1, u2, (tex + 1) * bord, aorder, v1, v2, tex + 1, bord, other);
      glEnable(kTex2[tex]);
      glEnable(GL_TEXTURE_2D);
    }
    glMapGrid2f(un, u1, u2, vn, v1, v2);
    if (mode == 0) {
      glEvalMesh2(GL_FILL, 0, un, 0, vn);
    } else if (mode == 1) {
      glEvalMesh2(GL_LINE, 1, un, 0, vn - 1);
    } else if (mode == 2) {
      glEvalMesh2(GL_POINT, 0, un, 0, vn);
    } else if (mode == 3) {
      for (j = 0; j < vn; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= un; ++i) {
          glEvalPoint2(i, j);
          glEvalPoint2(i, j + 1);
        }
        glEnd();
      }
    } else {
      glBegin(GL_TRIANGLES);
      for (i = 0; i < 3 * un; ++i) glEvalCoord2f(range(u1, u2), range(v1, v2));
      glEnd();
    }
    if (list) {
      glEndList();
      for (i = 0; i < 7 * 7 * 4; ++i) other[i] = 0.0f; /* the list keeps its own copy */
      glCallList(1);
    }
    if (k == first) {
      logMap("surface map", target);
      logMap("surface color", GL_MAP2_COLOR_4);
    }
  }
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
}

/* Mesa's errors, in its order of checks. */
static void errors(void) {
  static const GLfloat p[4 * 4 * 4] = {0.0f};
  GLint v[4];
  glMap1f(GL_MAP1_VERTEX_3, 1.0f, 1.0f, 3, 2, p);
  logError("glMap1 u1 == u2");
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 31, p);
  logError("glMap1 order 31");
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 0, p);
  logError("glMap1 order 0");
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 2, 2, p);
  logError("glMap1 stride 2");
  glMap1f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, p);
  logError("glMap1 of a 2D target");
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, NULL);
  logError("glMap1 NULL");
  glMap1f(GL_TEXTURE_2D, 1.0f, 1.0f, 3, 2, p);
  logError("glMap1 bad target and u1 == u2");
  glMap1d(GL_TEXTURE_2D, 0.0, 1.0, 0, 2, (const GLdouble*)p);
  logError("glMap1d bad target and stride");
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 2, 2, 0.0f, 1.0f, 6, 2, p);
  logError("glMap2 ustride 2");
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, 0.0f, 0.0f, 6, 2, p);
  logError("glMap2 v1 == v2");
  glMap2d(GL_MAP2_NORMAL, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 40, (const GLdouble*)p);
  logError("glMap2d vorder 40");
  glMap2f(GL_MAP1_NORMAL, 0.0f, 1.0f, 3, 2, 0.0f, 1.0f, 6, 2, p);
  logError("glMap2 of a 1D target");
  glMapGrid1f(0, 0.0f, 1.0f);
  logError("glMapGrid1 0");
  glMapGrid1d(3, 1.0, 1.0);
  logError("glMapGrid1 u1 == u2");
  glMapGrid2f(1, 0.0f, 1.0f, 0, 0.0f, 1.0f);
  logError("glMapGrid2 vn 0");
  glEvalMesh1(GL_FILL, 0, 1);
  logError("glEvalMesh1 GL_FILL");
  glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1);
  logError("glEvalMesh2 GL_TRIANGLES");
  glGetMapiv(GL_TEXTURE_2D, GL_ORDER, v);
  logError("glGetMap bad target");
  glGetMapiv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, v);
  logError("glGetMap bad query");
  glBegin(GL_POINTS);
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, p);
  glEnd();
  logError("glMap1 inside Begin/End");
  glBegin(GL_POINTS);
  glMapGrid2f(2, 0.0f, 1.0f, 2, 0.0f, 1.0f);
  glEnd();
  logError("glMapGrid2 inside Begin/End");
  glBegin(GL_POINTS);
  glEvalMesh2(GL_FILL, 0, 1, 0, 1);
  glEnd();
  logError("glEvalMesh2 inside Begin/End");
  glBegin(GL_POINTS);
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, v);
  glEnd();
  logError("glGetMap inside Begin/End");
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEvalPoint2(1, 1);
  glEnd();
  logError("glEvalCoord, glEvalPoint inside Begin/End");
  glEvalCoord2f(0.5f, 0.5f);
  glEvalMesh1(GL_LINE, 3, 1);
  logError("glEvalCoord outside, glEvalMesh1 i2 < i1");
}

/* A smooth texture (16 levels per texel at most): the texture coordinate maps are what is
 * tested, not the filter's rounding at a sharp texel edge. */
static void texture(void) {
  static GLubyte texels[8 * 8 * 4];
  int i;
  GLuint name = 0;
  for (i = 0; i < 64; ++i) {
    texels[i * 4 + 0] = (GLubyte)(70 + 16 * (i % 8));
    texels[i * 4 + 1] = (GLubyte)(60 + 14 * (i / 8));
    texels[i * 4 + 2] = (GLubyte)(180 - 8 * (i % 8) - 6 * (i / 8));
    texels[i * 4 + 3] = 255;
  }
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

static void logCurrent(const char* label, GLenum pname, int n) {
  GLfloat v[4];
  char text[128];
  glGetFloatv(pname, v);
  snprintf(text, sizeof text, "%g %g %g %g", v[0], v[1], v[2], n == 4 ? v[3] : 0.0f);
  logInfo(label, text);
}

static void draw(void) {
  GLint v[4];
  GLfloat f[4];
  GLboolean b[4];
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glGetIntegerv(GL_MAX_EVAL_ORDER, v);
  logInts("MAX_EVAL_ORDER", 1, v);
  glGetFloatv(GL_MAP1_GRID_DOMAIN, f);
  logFloats("MAP1_GRID_DOMAIN initial", 2, f);
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, v);
  logInts("MAP2_GRID_SEGMENTS initial", 2, v);
  logMap("initial MAP2_NORMAL", GL_MAP2_NORMAL);
  logMap("initial MAP1_TEXTURE_COORD_4", GL_MAP1_TEXTURE_COORD_4);
  errors();
  texture();
  glColor4f(0.25f, 0.5f, 0.75f, 0.125f); /* never drawn: every tile evaluates its own */
  glNormal3f(0.6f, 0.0f, 0.8f);
  glTexCoord4f(0.5f, 0.25f, 0.0f, 1.0f);
  curves(0, 12);
  surfaces(12, 18, 0);
  surfaces(30, 18, 1);
  glGetFloatv(GL_MAP2_GRID_DOMAIN, f);
  logFloats("MAP2_GRID_DOMAIN", 4, f);
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, v);
  logInts("MAP1_GRID_SEGMENTS", 1, v);
  b[0] = glIsEnabled(GL_MAP1_VERTEX_3);
  b[1] = glIsEnabled(GL_MAP1_COLOR_4);
  b[2] = glIsEnabled(GL_AUTO_NORMAL);
  glGetBooleanv(GL_MAP2_VERTEX_4, b + 3);
  logBools("MAP1_VERTEX_3 MAP1_COLOR_4 AUTO_NORMAL MAP2_VERTEX_4", 4, b);
  /* GL 1.1 §5.1: "Use of evaluators has no effect on the current color, normal, or texture
   * coordinates" — kept here; Mesa 22.3 leaves the last evaluated values current (recorded, not
   * compared: docs/gl.md). */
  logCurrent("CURRENT_COLOR", GL_CURRENT_COLOR, 4);
  logCurrent("CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
  logCurrent("CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4);
  logError("error");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 384, 288, draw);
}
