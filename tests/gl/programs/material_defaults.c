/* The default of every material parameter for both faces (GL 2.1 table 6.10: ambient
 * (0.2, 0.2, 0.2, 1), diffuse (0.8, 0.8, 0.8, 1), specular and emission (0, 0, 0, 1), shininess
 * 0), and of glColorMaterial (GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, disabled), queried
 * with glGetMaterialfv / glGetMaterialiv, checked and logged. Then the lecture's slide: a
 * "blue" sphere (glColor, lighting on, no material) under a red light renders from the
 * default grey material: red, not blue. */
#include <math.h>
#include <stdio.h>

#include "harness.h"

static void draw(void) {
  static const GLenum faces[2] = {GL_FRONT, GL_BACK};
  static const GLenum params[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS};
  static const char* names[5] = {"AMBIENT", "DIFFUSE", "SPECULAR", "EMISSION", "SHININESS"};
  const GLfloat want[5][4] = {
      {0.2f, 0.2f, 0.2f, 1}, {0.8f, 0.8f, 0.8f, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0}};
  const GLfloat red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  GLint cm[2];
  GLboolean on;
  int f, p, i, j;
  for (f = 0; f < 2; ++f) {
    for (p = 0; p < 5; ++p) {
      GLfloat v[4] = {-9, -9, -9, -9};
      GLint iv[4] = {-9, -9, -9, -9};
      char label[64];
      const int n = p == 4 ? 1 : 4;
      glGetMaterialfv(faces[f], params[p], v);
      glGetMaterialiv(faces[f], params[p], iv);
      sprintf(label, "%s %s fv", f == 0 ? "FRONT" : "BACK", names[p]);
      logFloats(label, n, v);
      expectFloats(label, n, v, want[p], 0.0f);
      sprintf(label, "%s %s iv", f == 0 ? "FRONT" : "BACK", names[p]);
      logInts(label, n, iv);
    }
  }
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, cm);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, cm + 1);
  logInts("COLOR_MATERIAL_FACE PARAMETER", 2, cm);
  expectInt("COLOR_MATERIAL_FACE", cm[0], GL_FRONT_AND_BACK);
  expectInt("COLOR_MATERIAL_PARAMETER", cm[1], GL_AMBIENT_AND_DIFFUSE);
  on = glIsEnabled(GL_COLOR_MATERIAL);
  logBools("COLOR_MATERIAL", 1, &on);
  expectInt("COLOR_MATERIAL", on, GL_FALSE);

  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
  glLightfv(GL_LIGHT0, GL_SPECULAR, red);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glColor3f(0.0f, 0.0f, 1.0f); /* ignored: no GL_COLOR_MATERIAL */
  for (j = 0; j < 12; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 24; ++i) {
      int k;
      for (k = 0; k < 2; ++k) {
        const float th = 3.14159265f * (float)(j + k) / 12.0f, ph = 3.14159265f * (float)i / 12.0f;
        const float x = sinf(th) * cosf(ph), y = cosf(th), z = sinf(th) * sinf(ph);
        glNormal3f(x, y, z);
        glVertex3f(0.9f * x, 0.9f * y, 0.9f * z);
      }
    }
    glEnd();
  }
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  /* the centre faces the light: 0.8 · 1 -> red 204 (within the tessellation's error) */
  expectPixel("red, not blue", 32, 32, 204, 0, 0, 255, 3);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
