/* Lines on random state against Mesa (issue 28): widths (whole, half and fractional), stipple
 * patterns and factors, GL_LINES, strips and loops, flat and smooth shading, a viewport smaller
 * than the window with the projection reaching past it, so that segments are clipped at the
 * viewport's edges and wide ones cross them. Aliased: llvmpipe's rasterization is matched
 * exactly, so the default tolerance holds. */
#include "harness.h"

static unsigned seed = 12345u;
static float rnd(void) {
  seed = seed * 1664525u + 1013904223u;
  return (float)(seed >> 8) / 16777216.0f;
}

static void draw(void) {
  static const float widths[] = {1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 3.5f, 4.0f, 5.3f, 7.0f, 0.4f};
  static const GLenum modes[] = {GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP};
  int i, k;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glViewport(10, 6, 100, 110);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 100.0, 0.0, 110.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (i = 0; i < 90; ++i) {
    const GLenum mode = modes[(int)(rnd() * 3.0f)];
    const int n = mode == GL_LINES ? 2 * (1 + (int)(rnd() * 3.0f)) : 2 + (int)(rnd() * 5.0f);
    glLineWidth(widths[(int)(rnd() * 10.0f)]);
    if (rnd() < 0.7f) {
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(1 + (int)(rnd() * (rnd() < 0.2f ? 300.0f : 4.0f)),
                    (GLushort)(rnd() * 65536.0f));
    } else {
      glDisable(GL_LINE_STIPPLE);
    }
    glShadeModel(rnd() < 0.5f ? GL_FLAT : GL_SMOOTH);
    glBegin(mode);
    for (k = 0; k < n; ++k) {
      glColor3f(rnd(), rnd(), rnd());
      /* a quarter of the vertices on the half-pixel grid, where the diamond rule decides */
      if (rnd() < 0.25f) {
        glVertex2f((float)(int)(rnd() * 120.0f - 10.0f) + 0.5f,
                   (float)(int)(rnd() * 130.0f - 10.0f));
      } else {
        glVertex2f(rnd() * 120.0f - 10.0f, rnd() * 130.0f - 10.0f);
      }
    }
    glEnd();
  }
  glDisable(GL_LINE_STIPPLE);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 128, draw);
}
