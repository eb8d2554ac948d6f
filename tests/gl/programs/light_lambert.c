/* Lambert: I = Ip·Kd·cos θ. A directional light at 0°, 60° and 90° and beyond from the normal:
 * with no ambient, diffuse 1 and Kd 1: cos 0 = 1 -> 255, cos 60° = 0.5 -> 127.5 (Mesa gives
 * 127: the light direction's z is cosf(60°) = 0.49999997), 90° and 120° -> 0 (N·L clamped). */
#include <math.h>

#include "harness.h"

static void quadLit(float x0, float degrees) {
  const float a = degrees * 3.14159265f / 180.0f;
  const GLfloat dir[4] = {sinf(a), 0.0f, cosf(a), 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x0, 4.0f);
  glVertex2f(x0 + 12.0f, 4.0f);
  glVertex2f(x0 + 12.0f, 28.0f);
  glVertex2f(x0, 28.0f);
  glEnd();
}

static void draw(void) {
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f}, white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 32.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  quadLit(2.0f, 0.0f);
  quadLit(18.0f, 60.0f);
  quadLit(34.0f, 90.0f);
  quadLit(50.0f, 120.0f);
  glDisable(GL_LIGHTING);
  expectPixel("0 degrees", 8, 16, 255, 255, 255, 255, 0);
  expectPixel("60 degrees", 24, 16, 128, 128, 128, 255, 1);
  expectPixel("90 degrees", 40, 16, 0, 0, 0, 255, 0);
  expectPixel("120 degrees", 56, 16, 0, 0, 0, 255, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 32, draw);
}
