/* GL_LIGHT_MODEL_COLOR_CONTROL over a texture (GL_MODULATE): GL_SINGLE_COLOR modulates the
 * highlight by the texture; GL_SEPARATE_SPECULAR_COLOR adds it after texturing, so it stays
 * white (the lecture's slide). A checkerboard texture, a lit bumpy quad, left single, right
 * separate; glGetIntegerv reports the setting. */
#include <math.h>

#include "harness.h"

static GLubyte texels[8 * 8 * 4];

static void patch(float x0) {
  int i, j;
  const int n = 16;
  for (j = 0; j < n; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= n; ++i) {
      int k;
      for (k = 0; k < 2; ++k) {
        const float u = (float)i / (float)n, v = (float)(j + k) / (float)n;
        glNormal3f(u - 0.5f, v - 0.5f, 0.8f);
        glTexCoord2f(u, v);
        glVertex2f(x0 + u, v);
      }
    }
    glEnd();
  }
}

static void draw(void) {
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat dir[4] = {0.2f, 0.2f, 1.0f, 0.0f};
  GLuint texture = 0;
  GLint control = 0;
  int i;
  for (i = 0; i < 64; ++i) {
    const int dark = ((i % 8) / 2 + (i / 8) / 2) % 2;
    texels[4 * i + 0] = dark ? 40 : 230;
    texels[4 * i + 1] = dark ? 40 : 120;
    texels[4 * i + 2] = dark ? 160 : 40;
    texels[4 * i + 3] = 255;
  }
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 2.0, 0.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &control);
  logInts("COLOR_CONTROL default", 1, &control);
  expectInt("COLOR_CONTROL default", control, GL_SINGLE_COLOR);
  patch(0.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &control);
  logInts("COLOR_CONTROL after SEPARATE", 1, &control);
  patch(1.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &texture);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 64, draw);
}
