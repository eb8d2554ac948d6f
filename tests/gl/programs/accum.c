/* The accumulation buffer (GL 2.1 §4.2.4) on random sequences: 40 rounds of random pictures
 * (smooth quads in random colours) combined by random GL_ACCUM, GL_LOAD, GL_MULT, GL_ADD and
 * GL_RETURN with random values (negative, above 1), under the scissor test and colour masks at
 * times, glClearAccum with glClear(GL_ACCUM_BUFFER_BIT); the picture after each GL_RETURN
 * read back; GL_ACCUM_*_BITS and the clear value; compiled into a display list; the errors (and
 * a context without an accumulation buffer: GL_INVALID_OPERATION). */
#include <GL/osmesa.h>
#include <stdio.h>

#include "harness.h"

static unsigned seed = 31337u;
static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed;
}
static int irnd(int n) {
  return (int)((next() >> 8) % (unsigned)n);
}
static float rnd(float lo, float hi) {
  return lo + (hi - lo) * (float)(next() >> 8) / 16777216.0f;
}

static void picture(void) {
  int k;
  glBegin(GL_QUADS);
  for (k = 0; k < 4; ++k) {
    static const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    glColor4f(rnd(0.0f, 1.0f), rnd(0.0f, 1.0f), rnd(0.0f, 1.0f), rnd(0.0f, 1.0f));
    glVertex2f(corners[k][0] * rnd(0.3f, 1.0f), corners[k][1] * rnd(0.3f, 1.0f));
  }
  glEnd();
}

static void draw(void) {
  static const GLenum ops[] = {GL_ACCUM, GL_LOAD, GL_MULT, GL_ADD, GL_RETURN};
  GLint bits[4];
  GLfloat clear[4];
  GLubyte row[64 * 4];
  int n;
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits[0]);
  glGetIntegerv(GL_ACCUM_GREEN_BITS, &bits[1]);
  glGetIntegerv(GL_ACCUM_BLUE_BITS, &bits[2]);
  glGetIntegerv(GL_ACCUM_ALPHA_BITS, &bits[3]);
  logInts("ACCUM bits", 4, bits);
  glClearAccum(0.25f, -0.5f, 2.0f, 0.1f);
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, clear);
  logFloats("ACCUM_CLEAR_VALUE (clamped to [-1, 1])", 4, clear);
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
  glReadPixels(0, 10, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
  {
    GLint v[16];
    int k;
    for (k = 0; k < 16; ++k) v[k] = row[k];
    logInts("the cleared accum returned", 16, v);
  }
  for (n = 0; n < 40; ++n) {
    const GLenum op = ops[irnd(5)];
    const float value = irnd(4) == 0 ? rnd(-1.5f, 2.5f) : rnd(0.0f, 1.0f);
    glClearColor(rnd(0.0f, 1.0f), rnd(0.0f, 1.0f), rnd(0.0f, 1.0f), rnd(0.0f, 1.0f));
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT);
    picture();
    if (irnd(5) == 0) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(irnd(40), irnd(40), 8 + irnd(40), 8 + irnd(40));
    }
    if (irnd(6) == 0) {
      glClearAccum(rnd(-1.0f, 1.0f), rnd(-1.0f, 1.0f), rnd(-1.0f, 1.0f), rnd(-1.0f, 1.0f));
      glClear(GL_ACCUM_BUFFER_BIT);
    }
    glAccum(op, value);
    if (irnd(3) == 0 || n == 39) {
      if (irnd(4) == 0) glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
      glAccum(GL_RETURN, irnd(2) ? 1.0f : rnd(0.5f, 2.0f));
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glReadPixels(0, n % 64, 64, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
      {
        GLint v[16];
        int k;
        char label[80];
        for (k = 0; k < 16; ++k) v[k] = row[4 * (4 * k + (n % 4))];
        sprintf(label, "%d after 0x%04x %g: red of a row", n, (unsigned)op, (double)value);
        logInts(label, 16, v);
      }
    }
  }
  glDisable(GL_SCISSOR_TEST);
  /* A display list: the accumulation commands are compiled. */
  glNewList(3, GL_COMPILE);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_ACCUM, 0.5f);
  glAccum(GL_ACCUM, 0.5f);
  glAccum(GL_RETURN, 1.0f);
  glEndList();
  glClearColor(0.2f, 0.6f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  picture();
  glCallList(3);
  glAccum(0x1234, 1.0f);
  logError("bad op");
  glBegin(GL_POINTS);
  glAccum(GL_RETURN, 1.0f);
  glEnd();
  logError("between Begin and End");
}

int main(int argc, char** argv) {
  harnessAccumBits = 16;
  return harnessRun(argc, argv, 64, 64, draw);
}
