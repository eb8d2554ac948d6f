/* Lecture slide "Cálculo separado da cor especular": GL_LIGHT_MODEL_COLOR_CONTROL. With
 * GL_SINGLE_COLOR (left) the texture (GL_MODULATE) darkens the highlight with everything else;
 * with GL_SEPARATE_SPECULAR_COLOR (right) the specular colour is added after texturing and the
 * highlight stays white. */
#include <GL/glu.h>

#include "offscreen.h"

static GLubyte stripes[16 * 16 * 3];

static void patch(void) {
  int i, j;
  for (j = 0; j < 24; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 24; ++i) {
      int k;
      for (k = 0; k < 2; ++k) {
        const float u = (float)i / 24.0f, v = (float)(j + k) / 24.0f;
        const float x = 2.0f * u - 1.0f, y = 2.0f * v - 1.0f;
        glNormal3f(0.6f * x, 0.6f * y, 1.0f); /* a dome's normals over a flat patch */
        glTexCoord2f(2.0f * u, 2.0f * v);
        glVertex3f(x, y, 0.0f);
      }
    }
    glEnd();
  }
}

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 192, 96);
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f}, pos[4] = {0.3f, 0.4f, 1.0f, 0.0f};
  const GLfloat grey[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  GLuint texture = 0;
  int i, k;
  for (i = 0; i < 256; ++i) {
    const int on = ((i % 16) / 4) % 2;
    stripes[3 * i] = on ? 200 : 40;
    stripes[3 * i + 1] = on ? 60 : 90;
    stripes[3 * i + 2] = on ? 40 : 160;
  }
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE); /* the dome's normals below are not unit length */
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  for (k = 0; k < 2; ++k) {
    glViewport(96 * k, 0, 96, 96);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  k == 0 ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR);
    patch();
  }
  glDeleteTextures(1, &texture);
  return offscreenClose(&o, "lecture_10_separate_specular");
}
