/* The alpha test, the logical operation, dithering and colour masks on random state. Top: 128
 * cells of 8x8 points under a random glAlphaFunc (its reference an exact level, so that EQUAL
 * and NOTEQUAL decide, or half a level off one), with the depth test on: a fragment the alpha
 * test discards writes no depth, so a far grey layer drawn afterwards shows through it. Middle:
 * 64 cells, a random glLogicOp of random source over random destination points, some with a
 * colour mask and some with GL_BLEND on as well (the logical operation wins). Bottom: wide
 * alpha-tested and logic-op quads (one smooth alpha ramp per cell), GL_DITHER on and off. The
 * glGet rows of each value, their defaults, invalid enums and display lists. */
#include <stdio.h>

#include "harness.h"

static const GLenum kFuncs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                 GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

static unsigned state = 777u;
static unsigned next(void) {
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}
static GLubyte byte(void) {
  return (GLubyte)(next() & 0xffu);
}

static void quad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

static void logState(const char* label) {
  GLint v[2];
  GLfloat ref;
  GLboolean on[3];
  char name[64];
  glGetIntegerv(GL_ALPHA_TEST_FUNC, v);
  glGetIntegerv(GL_LOGIC_OP_MODE, v + 1);
  snprintf(name, sizeof name, "%s ALPHA_TEST_FUNC LOGIC_OP_MODE", label);
  logInts(name, 2, v);
  glGetFloatv(GL_ALPHA_TEST_REF, &ref);
  snprintf(name, sizeof name, "%s ALPHA_TEST_REF", label);
  logFloats(name, 1, &ref);
  on[0] = glIsEnabled(GL_ALPHA_TEST);
  on[1] = glIsEnabled(GL_COLOR_LOGIC_OP);
  on[2] = glIsEnabled(GL_DITHER);
  snprintf(name, sizeof name, "%s ALPHA_TEST COLOR_LOGIC_OP DITHER", label);
  logBools(name, 3, on);
}

static void points(int cx, int cy, GLubyte (*c)[4], float z) {
  int i;
  glBegin(GL_POINTS);
  for (i = 0; i < 64; ++i) {
    glColor4ubv(c[i]);
    glVertex3f((float)(cx + i % 8) + 0.5f, (float)(cy + i / 8) + 0.5f, z);
  }
  glEnd();
}

static void draw(void) {
  int cell, i, k;
  GLuint list;
  logState("default");
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 160.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  /* The alpha test: rows 96..159. */
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_ALPHA_TEST);
  for (cell = 0; cell < 128; ++cell) {
    const int cx = (cell % 16) * 8, cy = 96 + (cell / 16) * 8;
    GLubyte c[64][4];
    const int refLevel = (int)(next() % 256u);
    const float ref = (float)refLevel / 255.0f + ((next() & 1u) ? 0.5f / 255.0f : 0.0f);
    for (i = 0; i < 64; ++i) {
      for (k = 0; k < 4; ++k) c[i][k] = byte();
      if (next() % 4u == 0) c[i][3] = (GLubyte)refLevel; /* ties for EQUAL and the others */
    }
    glAlphaFunc(kFuncs[next() % 8u], ref);
    points(cx, cy, c, 0.5f); /* near: depth 0.25 */
  }
  glDisable(GL_ALPHA_TEST);
  glColor4ub(60, 60, 60, 255);
  quad(0.0f, 96.0f, 128.0f, 160.0f, -0.5f); /* far: only where the alpha test discarded */
  glDisable(GL_DEPTH_TEST);
  logState("after alpha");
  /* The logical operation: rows 32..95. */
  for (cell = 0; cell < 128; ++cell) {
    const int cx = (cell % 16) * 8, cy = 32 + (cell / 16) * 8;
    GLubyte d[64][4], s[64][4];
    for (i = 0; i < 64; ++i) {
      for (k = 0; k < 4; ++k) d[i][k] = byte(), s[i][k] = byte();
    }
    points(cx, cy, d, 0.0f);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_CLEAR + next() % 16u);
    if (cell % 5 == 1) glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    if (cell % 3 == 2) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    points(cx, cy, s, 0.0f);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_COLOR_LOGIC_OP);
  }
  logState("after logic op");
  /* Wide quads: rows 0..31 — alpha-tested smooth ramps, then logic-op quads; dithering. */
  glDisable(GL_DITHER);
  glEnable(GL_ALPHA_TEST);
  for (cell = 0; cell < 8; ++cell) {
    const float x = (float)(cell * 16);
    glAlphaFunc(kFuncs[cell], 0.4f + 0.05f * (float)cell);
    glBegin(GL_QUADS);
    glColor4ub(200, 100, 50, 0);
    glVertex2f(x, 0.0f);
    glColor4ub(50, 100, 200, 255);
    glVertex2f(x + 16.0f, 0.0f);
    glVertex2f(x + 16.0f, 16.0f);
    glColor4ub(200, 100, 50, 0);
    glVertex2f(x, 16.0f);
    glEnd();
  }
  glDisable(GL_ALPHA_TEST);
  glEnable(GL_DITHER);
  glEnable(GL_COLOR_LOGIC_OP);
  for (cell = 0; cell < 8; ++cell) {
    const float x = (float)(cell * 16);
    glLogicOp(GL_CLEAR + (GLenum)(2 * cell + 1));
    glColor4ub(byte(), byte(), byte(), byte());
    quad(x, 8.0f, x + 16.0f, 32.0f, 0.0f);
  }
  glDisable(GL_COLOR_LOGIC_OP);
  /* Display lists compile glAlphaFunc and glLogicOp. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glAlphaFunc(GL_GEQUAL, 0.75f);
  glLogicOp(GL_NAND);
  glEndList();
  logState("compiled, not called");
  glCallList(list);
  logState("called");
  glDeleteLists(list, 1);
  glAlphaFunc(GL_LESS, 7.0f); /* clamped to 1 */
  logState("clamped");
  glAlphaFunc(GL_ONE, 0.5f);
  logError("AlphaFunc(GL_ONE)");
  glLogicOp(GL_ALWAYS);
  logError("LogicOp(GL_ALWAYS)");
  logState("after errors");
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 160, draw);
}
