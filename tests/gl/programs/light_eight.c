/* All GL_MAX_LIGHTS (8) lights at once, each a different colour and kind (directional, point,
 * spot), lighting a tessellated disc; glGetIntegerv(GL_MAX_LIGHTS) is logged. */
#include <math.h>

#include "harness.h"

static void draw(void) {
  GLint maxLights = 0;
  int i, j;
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glGetIntegerv(GL_MAX_LIGHTS, &maxLights);
  logInts("GL_MAX_LIGHTS", 1, &maxLights);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -3.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  for (i = 0; i < 8; ++i) {
    const float a = 6.2831853f * (float)i / 8.0f;
    const GLfloat colour[4] = {0.2f * (float)(i & 1) + 0.05f, 0.2f * (float)((i >> 1) & 1) + 0.05f,
                               0.2f * (float)((i >> 2) & 1) + 0.05f, 1.0f};
    const GLfloat pos[4] = {0.8f * cosf(a), 0.8f * sinf(a), 1.0f, (i % 3 == 0) ? 0.0f : 1.0f};
    const GLfloat dir[3] = {-cosf(a), -sinf(a), -1.0f};
    const GLenum light = (GLenum)(GL_LIGHT0 + i);
    glLightfv(light, GL_DIFFUSE, colour);
    glLightfv(light, GL_SPECULAR, colour);
    glLightfv(light, GL_POSITION, pos);
    if (i % 3 == 2) {
      glLightfv(light, GL_SPOT_DIRECTION, dir);
      glLightf(light, GL_SPOT_CUTOFF, 40.0f);
      glLightf(light, GL_SPOT_EXPONENT, 4.0f);
    }
    glEnable(light);
  }
  {
    const GLfloat spec[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  }
  glEnable(GL_LIGHTING);
  for (j = 0; j < 24; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 24; ++i) {
      const float x = -1.0f + 2.0f * (float)i / 24.0f;
      const float y0 = -1.0f + 2.0f * (float)j / 24.0f, y1 = y0 + 2.0f / 24.0f;
      glNormal3f(0.3f * x, 0.3f * y0, 1.0f);
      glVertex2f(x, y0);
      glNormal3f(0.3f * x, 0.3f * y1, 1.0f);
      glVertex2f(x, y1);
    }
    glEnd();
  }
  glDisable(GL_LIGHTING);
  expectInt("GL_MAX_LIGHTS is 8", maxLights, 8);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
