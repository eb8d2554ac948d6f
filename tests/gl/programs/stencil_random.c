/* The stencil test and its operations on random state, with an 8-bit stencil buffer: in each
 * of 64 cells (16x16) glClearStencil and a scissored glClear set a random value, then three
 * random quads overlap under random glStencilFunc (function, reference, value mask), glStencilOp
 * (fail, depth fail, depth pass: all eight operations), glStencilMask and the depth test; their
 * colours show which fragments passed. The stencil values are then made visible: for each bit b,
 * a quad under GL_EQUAL (1 << b, 1 << b) adds 2^b levels of blue (GL_ONE, GL_ONE), so the blue
 * channel is the stencil value. Also the glGet rows, defaults, a clear under a stencil write
 * mask, invalid enums and display lists. */
#include <stdio.h>

#include "harness.h"

static const GLenum kFuncs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                 GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
static const GLenum kOps[8] = {GL_KEEP, GL_ZERO,   GL_REPLACE,   GL_INCR,
                               GL_DECR, GL_INVERT, 0x8507 /* GL_INCR_WRAP */,
                               0x8508 /* GL_DECR_WRAP */};

static unsigned state = 4242u;
static unsigned next(void) {
  state = state * 1664525u + 1013904223u;
  return state >> 8;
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
  GLint v[9];
  GLboolean on;
  char name[64];
  glGetIntegerv(GL_STENCIL_FUNC, v);
  glGetIntegerv(GL_STENCIL_REF, v + 1);
  glGetIntegerv(GL_STENCIL_VALUE_MASK, v + 2);
  glGetIntegerv(GL_STENCIL_FAIL, v + 3);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, v + 4);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, v + 5);
  glGetIntegerv(GL_STENCIL_WRITEMASK, v + 6);
  glGetIntegerv(GL_STENCIL_CLEAR_VALUE, v + 7);
  glGetIntegerv(GL_STENCIL_BITS, v + 8);
  snprintf(name, sizeof name, "%s FUNC REF VALUE_MASK FAIL ZFAIL ZPASS WRITEMASK CLEAR BITS",
           label);
  logInts(name, 9, v);
  on = glIsEnabled(GL_STENCIL_TEST);
  snprintf(name, sizeof name, "%s STENCIL_TEST", label);
  logBools(name, 1, &on);
}

static void draw(void) {
  int cell, q, b;
  GLuint list;
  logState("default");
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  for (cell = 0; cell < 64; ++cell) {
    const float x = (float)((cell % 8) * 16), y = (float)((cell / 8) * 16);
    glScissor((GLint)x, (GLint)y, 16, 16);
    glClearStencil((GLint)(next() % 256u));
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    for (q = 0; q < 3; ++q) {
      const float x0 = x + (float)(next() % 8u), y0 = y + (float)(next() % 8u);
      const float z = (float)((int)(next() % 5u) - 2) * 0.25f;
      glStencilFunc(kFuncs[next() % 8u], (GLint)(next() % 300u) - 20, next() % 256u);
      glStencilOp(kOps[next() % 8u], kOps[next() % 8u], kOps[next() % 8u]);
      glStencilMask((next() % 3u) == 0 ? next() % 256u : 0xffu);
      glColor3ub((GLubyte)(80 * (q + 1)), (GLubyte)(next() % 256u), 0);
      quad(x0, y0, x0 + 8.0f + (float)(next() % 8u), y0 + 8.0f + (float)(next() % 8u), z);
    }
    glDisable(GL_DEPTH_TEST);
  }
  glDisable(GL_SCISSOR_TEST);
  glStencilMask(0xffu);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  logState("after cells");
  /* The stencil values into blue. */
  glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  for (b = 0; b < 8; ++b) {
    glStencilFunc(GL_EQUAL, 1 << b, 1u << b);
    glColor3ub(0, 0, (GLubyte)(1 << b));
    quad(0.0f, 0.0f, 128.0f, 128.0f, 0.0f);
  }
  glDisable(GL_BLEND);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  /* A clear under a write mask keeps the other bits. */
  glStencilMask(0x0fu);
  glClearStencil(0xa5);
  glClear(GL_STENCIL_BUFFER_BIT);
  glStencilFunc(GL_EQUAL, 0x05, 0xffu);
  glColor3ub(255, 255, 255);
  quad(0.0f, 0.0f, 2.0f, 2.0f, 0.0f); /* passes where the cell's stencil had 0 in its high bits */
  glDisable(GL_STENCIL_TEST);
  /* Display lists compile the stencil commands. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glStencilFunc(GL_GEQUAL, 3, 0x7u);
  glStencilOp(GL_INVERT, GL_INCR, GL_DECR);
  glStencilMask(0x3cu);
  glClearStencil(9);
  glEndList();
  logState("compiled, not called");
  glCallList(list);
  logState("called");
  glDeleteLists(list, 1);
  glStencilFunc(GL_ALWAYS, 1000, ~0u); /* the reference reads back clamped to 255 */
  logState("clamped");
  glStencilFunc(GL_ONE, 0, 0u);
  logError("StencilFunc(GL_ONE)");
  glStencilOp(GL_KEEP, GL_LESS, GL_KEEP);
  logError("StencilOp(GL_LESS)");
  logState("after errors");
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  harnessStencilBits = 8;
  return harnessRun(argc, argv, 128, 128, draw);
}
