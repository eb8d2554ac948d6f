/* GL_LIGHT_MODEL_TWO_SIDE: back faces (clockwise in the window) lit with the negated normal
 * and the back material (glMaterialfv(GL_BACK)); one-sided, they take the front material and
 * the unflipped normal. Left: one-sided; right: two-sided (glLightModeliv). */
#include "harness.h"

static void pair(float x0) {
  /* front-facing (CCW) quad, then a back-facing (CW) one, both with normal (0,0,1) */
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x0, 2.0f);
  glVertex2f(x0 + 12.0f, 2.0f);
  glVertex2f(x0 + 12.0f, 30.0f);
  glVertex2f(x0, 30.0f);
  glVertex2f(x0 + 14.0f, 2.0f);
  glVertex2f(x0 + 14.0f, 30.0f);
  glVertex2f(x0 + 28.0f, 30.0f);
  glVertex2f(x0 + 28.0f, 2.0f);
  glEnd();
}

static void draw(void) {
  const GLfloat red[4] = {0.9f, 0.1f, 0.1f, 1.0f}, blue[4] = {0.1f, 0.2f, 0.9f, 1.0f};
  const GLfloat dir[4] = {0.0f, 0.0f, -1.0f, 0.0f};
  GLint on = GL_TRUE;
  GLboolean twoSide = GL_TRUE;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 32.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* a light from behind (towards -z): lights the flipped normals only */
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
  glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &twoSide);
  logBools("TWO_SIDE default", 1, &twoSide);
  pair(2.0f);
  glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, &on);
  glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &twoSide);
  logBools("TWO_SIDE after GL_TRUE", 1, &twoSide);
  pair(34.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  glDisable(GL_LIGHTING);
  /* one-sided back face: front material, N·L = -1 -> ambient only 0.2·0.9 = 0.18 -> 46 */
  expectPixel("one-sided back", 24, 16, 46, 5, 5, 255, 1);
  /* two-sided back face: back material, flipped normal: 0.2·0.1 + 0.1 = 0.12 -> 31,
   * 0.04 + 0.2 = 0.24 -> 61, 0.18 + 0.9 = 1.08 -> 255 */
  expectPixel("two-sided back", 56, 16, 31, 61, 255, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 32, draw);
}
