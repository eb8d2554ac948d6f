/* Spot lights (GL 2.1 §2.14.1): a finely tessellated floor lit by three spots of cutoff 15°,
 * 30° and 45°, exponent 0, 8 and 64 (glLightf), one with the direction tilted (glLightfv);
 * outside the cone the contribution is zero (probe). */
#include "harness.h"

static void floorGrid(void) {
  int i, j;
  const int n = 48;
  glNormal3f(0.0f, 0.0f, 1.0f);
  for (j = 0; j < n; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= n; ++i) {
      const float x = -3.0f + 6.0f * (float)i / (float)n;
      glVertex2f(x, -1.0f + 2.0f * (float)j / (float)n);
      glVertex2f(x, -1.0f + 2.0f * (float)(j + 1) / (float)n);
    }
    glEnd();
  }
}

static void spot(GLenum light, float x, float cutoff, float exponent, float tilt) {
  const GLfloat pos[4] = {x, 0.0f, 1.5f, 1.0f};
  const GLfloat dir[3] = {tilt, 0.0f, -1.0f};
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glLightfv(light, GL_DIFFUSE, white);
  glLightfv(light, GL_POSITION, pos);
  glLightfv(light, GL_SPOT_DIRECTION, dir);
  glLightf(light, GL_SPOT_CUTOFF, cutoff);
  glLightf(light, GL_SPOT_EXPONENT, exponent);
  glEnable(light);
}

static void draw(void) {
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3.0, 3.0, -1.0, 1.0, -3.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glMaterialfv(GL_FRONT, GL_AMBIENT, black);
  spot(GL_LIGHT0, -2.0f, 15.0f, 0.0f, 0.0f);
  spot(GL_LIGHT1, 0.0f, 30.0f, 8.0f, 0.0f);
  spot(GL_LIGHT2, 2.0f, 45.0f, 64.0f, 0.3f);
  glEnable(GL_LIGHTING);
  floorGrid();
  glDisable(GL_LIGHTING);
  /* pixel (4, 16) is at x = -2.8, y = 0: 0.8 from the 15° spot's axis at height 1.5, angle
   * 28° > 15°: dark; the 30° spot is 2.8 away (62°): dark too. */
  expectPixel("outside the cone", 4, 16, 0, 0, 0, 255, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 192, 64, draw);
}
