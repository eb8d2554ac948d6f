/* GL_QUAD_STRIP, smooth, folded: 48 strips of random vertices (random w too), each quad bent
 * over itself so that its two triangles overlap. Without the depth test the second triangle
 * of each quad shows where they overlap: the split's diagonal and the triangles' order must be
 * llvmpipe's (lp_setup_vbuf.c: (v0, v1, v3) then (v2, v0, v3)) for the picture to match. */
#include "harness.h"

static unsigned int seed = 5u;

static float rnd(void) {
  seed = seed * 1664525u + 1013904223u;
  return (float)(seed >> 8) / 16777216.0f;
}

static void draw(void) {
  int k, i;
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  for (k = 0; k < 48; ++k) {
    glViewport((k % 8) * 48, (k / 8) * 48, 48, 48);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 40; ++i) {
      const float t = (float)i / 40.0f, w = 0.6f + rnd();
      glColor3f(rnd(), rnd(), rnd());
      glVertex4f((-0.9f + 1.8f * rnd()) * w, (-0.9f + 1.8f * t * rnd()) * w, 0.0f, w);
    }
    glEnd();
  }
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 384, 288, draw);
}
