/* Points on random state against Mesa (issue 28): sizes whole, half (which llvmpipe rounds
 * down) and fractional, positions anywhere in the pixel and on its edges, inside a viewport
 * smaller than the window (a point whose centre is outside is dropped; a wide one inside is cut
 * at the viewport's edge), under a scissor box for the last third. */
#include "harness.h"

static unsigned seed = 777u;
static float rnd(void) {
  seed = seed * 1664525u + 1013904223u;
  return (float)(seed >> 8) / 16777216.0f;
}

static void draw(void) {
  static const float sizes[] = {1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 3.5f, 4.0f, 5.0f, 6.7f, 9.0f, 0.3f};
  int i;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glViewport(8, 12, 100, 100);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (i = 0; i < 240; ++i) {
    float x = rnd() * 110.0f - 5.0f, y = rnd() * 110.0f - 5.0f;
    if (i == 160) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(20, 30, 70, 60);
    }
    if (rnd() < 0.3f) x = (float)(int)x + (rnd() < 0.5f ? 0.5f : 0.0f);
    if (rnd() < 0.3f) y = (float)(int)y + (rnd() < 0.5f ? 0.5f : 0.0f);
    glPointSize(sizes[(int)(rnd() * 11.0f)]);
    glBegin(GL_POINTS);
    glColor3f(rnd(), rnd(), rnd());
    glVertex2f(x, y);
    glEnd();
  }
  glDisable(GL_SCISSOR_TEST);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 128, draw);
}
