/* Blending on random state: glBlendFunc with every factor for source and destination (GL 1.1's
 * and the imaging subset's constant ones), glBlendEquation's five modes, glBlendColor, on random
 * 8-bit source and destination colours. Top: 256 cells of 8x8 points, one random state each,
 * every point its own random destination (drawn unblended) and source; bottom: 32 cells of
 * 16x16, a wide quad of one random colour over another (the rasterizer's SIMD span path), then a
 * second blended quad over half of it. Colours come from glColor4ub, so both implementations
 * start from the same bytes; the blended bytes must match Mesa's 8-bit arithmetic. Also: the
 * defaults and glGet of each value, invalid enums, and glBlendFunc compiled in a display list. */
#include <stdio.h>

#include "harness.h"

static const GLenum kFactors[15] = {GL_ZERO,
                                    GL_ONE,
                                    GL_SRC_COLOR,
                                    GL_ONE_MINUS_SRC_COLOR,
                                    GL_DST_COLOR,
                                    GL_ONE_MINUS_DST_COLOR,
                                    GL_SRC_ALPHA,
                                    GL_ONE_MINUS_SRC_ALPHA,
                                    GL_DST_ALPHA,
                                    GL_ONE_MINUS_DST_ALPHA,
                                    GL_CONSTANT_COLOR,
                                    GL_ONE_MINUS_CONSTANT_COLOR,
                                    GL_CONSTANT_ALPHA,
                                    GL_ONE_MINUS_CONSTANT_ALPHA,
                                    GL_SRC_ALPHA_SATURATE};
static const GLenum kEquations[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                     GL_MIN, GL_MAX};

static unsigned state = 12345u;
static unsigned next(void) {
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}
static GLubyte byte(void) {
  return (GLubyte)(next() & 0xffu);
}

static void randomBlend(void) {
  const GLenum src = kFactors[next() % 15u], dst = kFactors[next() % 15u];
  const GLenum eq = kEquations[next() % 5u];
  glBlendFunc(src, dst);
  glBlendEquation(eq);
  glBlendColor((float)byte() / 255.0f, (float)byte() / 255.0f, (float)byte() / 255.0f,
               (float)byte() / 255.0f);
}

static void quad(int x0, int y0, int x1, int y1) {
  glBegin(GL_QUADS);
  glVertex2i(x0, y0);
  glVertex2i(x1, y0);
  glVertex2i(x1, y1);
  glVertex2i(x0, y1);
  glEnd();
}

static void logState(const char* label) {
  GLint v[4];
  GLfloat f[4];
  GLboolean on;
  char name[64];
  glGetIntegerv(GL_BLEND_SRC, v);
  glGetIntegerv(GL_BLEND_DST, v + 1);
  glGetIntegerv(GL_BLEND_EQUATION, v + 2);
  snprintf(name, sizeof name, "%s BLEND_SRC DST EQUATION", label);
  logInts(name, 3, v);
  glGetIntegerv(GL_BLEND_SRC_RGB, v);
  glGetIntegerv(GL_BLEND_DST_RGB, v + 1);
  glGetIntegerv(GL_BLEND_SRC_ALPHA, v + 2);
  glGetIntegerv(GL_BLEND_DST_ALPHA, v + 3);
  snprintf(name, sizeof name, "%s BLEND_SRC/DST_RGB/ALPHA", label);
  logInts(name, 4, v);
  glGetIntegerv(GL_BLEND_EQUATION_ALPHA, v);
  snprintf(name, sizeof name, "%s BLEND_EQUATION_ALPHA", label);
  logInts(name, 1, v);
  glGetFloatv(GL_BLEND_COLOR, f);
  snprintf(name, sizeof name, "%s BLEND_COLOR", label);
  logFloats(name, 4, f);
  on = glIsEnabled(GL_BLEND);
  snprintf(name, sizeof name, "%s BLEND", label);
  logBools(name, 1, &on);
}

static void draw(void) {
  int cell, i;
  GLuint list;
  logState("default");
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 192.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  /* Points: rows 64..191. */
  for (cell = 0; cell < 256; ++cell) {
    const int cx = (cell % 16) * 8, cy = 64 + (cell / 16) * 8;
    GLubyte dst[64][4], src[64][4];
    for (i = 0; i < 64; ++i) {
      int k;
      for (k = 0; k < 4; ++k) dst[i][k] = byte(), src[i][k] = byte();
    }
    glDisable(GL_BLEND);
    glBegin(GL_POINTS);
    for (i = 0; i < 64; ++i) {
      glColor4ubv(dst[i]);
      glVertex2f((float)(cx + i % 8) + 0.5f, (float)(cy + i / 8) + 0.5f);
    }
    glEnd();
    glEnable(GL_BLEND);
    randomBlend();
    glBegin(GL_POINTS);
    for (i = 0; i < 64; ++i) {
      glColor4ubv(src[i]);
      glVertex2f((float)(cx + i % 8) + 0.5f, (float)(cy + i / 8) + 0.5f);
    }
    glEnd();
  }
  logState("after points");
  /* Wide quads: rows 0..63. */
  for (cell = 0; cell < 32; ++cell) {
    const int cx = (cell % 8) * 16, cy = (cell / 8) * 16;
    glDisable(GL_BLEND);
    glColor4ub(byte(), byte(), byte(), byte());
    quad(cx, cy, cx + 16, cy + 16);
    glEnable(GL_BLEND);
    randomBlend();
    glColor4ub(byte(), byte(), byte(), byte());
    quad(cx, cy, cx + 16, cy + 16);
    randomBlend();
    glColor4ub(byte(), byte(), byte(), byte());
    quad(cx + 4, cy + 4, cx + 16, cy + 12);
  }
  /* A display list compiles glBlendFunc, glBlendEquation and glBlendColor. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBlendFunc(GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA_SATURATE);
  glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
  glBlendColor(0.25f, 0.5f, 0.75f, 1.0f);
  glEndList();
  glBlendFunc(GL_ONE, GL_ZERO);
  logState("compiled, not called");
  glCallList(list);
  logState("called");
  glDeleteLists(list, 1);
  /* Out-of-range colours are clamped. */
  glBlendColor(-1.0f, 2.0f, 0.5f, 0.25f);
  logState("clamped");
  /* Invalid enums change nothing. */
  glBlendFunc(GL_LINE, GL_ONE);
  logError("BlendFunc(GL_LINE)");
  glBlendFunc(GL_ONE, GL_LEQUAL);
  logError("BlendFunc(dst GL_LEQUAL)");
  glBlendEquation(GL_ONE);
  logError("BlendEquation(GL_ONE)");
  logState("after errors");
  glBegin(GL_TRIANGLES);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnd();
  logError("BlendFunc inside Begin/End");
  glDisable(GL_BLEND);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 192, draw);
}
