/* Blinn-Phong specular (GL 2.1 §2.14.1: (N·H)^s with H the normalized L + (0,0,1), infinite
 * viewer): a finely tessellated sphere-like height field under one light with shininess 1, 8,
 * 32 and 128 (the lecture's "larger s, smaller highlight"), specular 1 and diffuse 0.3. */
#include <math.h>

#include "harness.h"

static void disc(float cx, float cy, float r) {
  int i, j;
  const int n = 16;
  for (j = 0; j < n; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= n; ++i) {
      int k;
      for (k = 0; k < 2; ++k) {
        const float u = -1.0f + 2.0f * (float)i / (float)n;
        const float v = -1.0f + 2.0f * (float)(j + k) / (float)n;
        const float rr = u * u + v * v;
        const float z = rr < 1.0f ? sqrtf(1.0f - rr) : 0.0f;
        glNormal3f(u, v, z);
        glVertex3f(cx + r * u, cy + r * v, 0.0f);
      }
    }
    glEnd();
  }
}

static void draw(void) {
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat kd[4] = {0.3f, 0.1f, 0.1f, 1.0f};
  const GLfloat dir[4] = {-0.3f, 0.5f, 1.0f, 0.0f};
  const float s[4] = {1.0f, 8.0f, 32.0f, 128.0f};
  int i;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 4.0, -0.5, 0.5, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, kd);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  for (i = 0; i < 4; ++i) {
    glMaterialf(GL_FRONT, GL_SHININESS, s[i]);
    disc(0.5f + (float)i, 0.0f, 0.45f);
  }
  glDisable(GL_LIGHTING);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 192, 48, draw);
}
