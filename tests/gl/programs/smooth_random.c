/* Smooth lines and points on random state against Mesa (issue 28), blended as the Red Book's
 * aargb and anti blend them (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA): widths and sizes from below
 * 1 to 9, stippled and not, translucent colours, clipped at the viewport's edges. Mesa draws them
 * through its draw module's aaline and aapoint stages as triangles whose interpolated
 * coverage multiplies alpha; liblightlab-gl computes that coverage from the pixel centre's
 * distances directly (docs/gl.md), so a few pixels differ by a level or two. */
#include "harness.h"

static unsigned seed = 4242u;
static float rnd(void) {
  seed = seed * 1664525u + 1013904223u;
  return (float)(seed >> 8) / 16777216.0f;
}

static void draw(void) {
  static const float widths[] = {0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 3.3f, 4.0f, 6.0f, 9.0f};
  int i, k;
  glClearColor(0.1f, 0.1f, 0.2f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glViewport(6, 10, 110, 104);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 110.0, 0.0, 104.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  glHint(GL_POINT_SMOOTH_HINT, GL_DONT_CARE);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_POINT_SMOOTH);
  for (i = 0; i < 70; ++i) {
    const int points = rnd() < 0.3f;
    if (points) {
      glPointSize(widths[(int)(rnd() * 9.0f)] + 1.0f);
    } else {
      glLineWidth(widths[(int)(rnd() * 9.0f)]);
    }
    if (rnd() < 0.25f) {
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(1 + (int)(rnd() * 3.0f), (GLushort)(rnd() * 65536.0f));
    } else {
      glDisable(GL_LINE_STIPPLE);
    }
    glShadeModel(rnd() < 0.5f ? GL_FLAT : GL_SMOOTH);
    glBegin(points ? GL_POINTS : (rnd() < 0.5f ? GL_LINES : GL_LINE_STRIP));
    for (k = 0; k < 4; ++k) {
      glColor4f(rnd(), rnd(), rnd(), 0.3f + 0.7f * rnd());
      glVertex2f(rnd() * 124.0f - 7.0f, rnd() * 118.0f - 7.0f);
    }
    glEnd();
  }
  glDisable(GL_LINE_STIPPLE);
  glDisable(GL_BLEND);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 128, draw);
}
