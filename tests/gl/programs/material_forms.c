/* glMaterial{f,i}[v] for every parameter and face (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK,
 * GL_AMBIENT_AND_DIFFUSE), read back with glGetMaterialfv / glGetMaterialiv, then four quads
 * with emission, ambient, diffuse, specular materials (probe: emission only). */
#include <stdio.h>

#include "harness.h"

static void logMaterial(const char* when) {
  static const GLenum faces[2] = {GL_FRONT, GL_BACK};
  static const GLenum params[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS};
  static const char* names[5] = {"AMBIENT", "DIFFUSE", "SPECULAR", "EMISSION", "SHININESS"};
  int f, p;
  for (f = 0; f < 2; ++f) {
    for (p = 0; p < 5; ++p) {
      GLfloat v[4] = {0, 0, 0, 0};
      GLint i[4] = {0, 0, 0, 0};
      char label[96];
      const int n = p == 4 ? 1 : 4;
      glGetMaterialfv(faces[f], params[p], v);
      glGetMaterialiv(faces[f], params[p], i);
      sprintf(label, "%s %s %s fv", when, f == 0 ? "FRONT" : "BACK", names[p]);
      logFloats(label, n, v);
      sprintf(label, "%s %s %s iv", when, f == 0 ? "FRONT" : "BACK", names[p]);
      logInts(label, n, i);
    }
  }
}

static void quad(float x0) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x0, 2.0f);
  glVertex2f(x0 + 14.0f, 2.0f);
  glVertex2f(x0 + 14.0f, 14.0f);
  glVertex2f(x0, 14.0f);
  glEnd();
}

static void draw(void) {
  const GLfloat a[4] = {0.1f, 0.2f, 0.3f, 0.4f}, d[4] = {0.5f, 0.6f, 0.7f, 0.8f};
  const GLfloat s[4] = {0.9f, 0.8f, 0.7f, 0.6f}, e[4] = {0.05f, 0.1f, 0.15f, 1.0f};
  const GLint ai[4] = {2147483647, 0, 1073741823, 2147483647};
  const GLint shin = 64;
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f}, emission[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  const GLfloat grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  logMaterial("default");
  glMaterialfv(GL_FRONT, GL_AMBIENT, a);
  glMaterialfv(GL_BACK, GL_DIFFUSE, d);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
  glMaterialfv(GL_FRONT, GL_EMISSION, e);
  glMaterialf(GL_FRONT, GL_SHININESS, 10.5f);
  glMateriali(GL_BACK, GL_SHININESS, 100);
  logMaterial("float calls");
  glMaterialiv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, ai);
  glMaterialiv(GL_BACK, GL_SHININESS, &shin);
  glMaterialiv(GL_FRONT, GL_EMISSION, ai);
  logMaterial("integer calls");
  expectError("no error", GL_NO_ERROR);

  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 16.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  glMaterialfv(GL_FRONT, GL_EMISSION, emission);
  quad(1.0f);
  glMaterialfv(GL_FRONT, GL_EMISSION, black);
  glMaterialfv(GL_FRONT, GL_AMBIENT, grey);
  quad(17.0f);
  glMaterialfv(GL_FRONT, GL_AMBIENT, black);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  quad(33.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
  glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
  glMateriali(GL_FRONT, GL_SHININESS, 0);
  quad(49.0f);
  glDisable(GL_LIGHTING);
  expectPixel("emission", 8, 8, 64, 128, 191, 255, 1);
  expectPixel("ambient", 24, 8, 26, 26, 26, 255, 1);
  expectPixel("diffuse", 40, 8, 128, 128, 128, 255, 1);
  /* shininess 0: (N·H)^0 = 1 when N·L > 0 -> specular 0.5 */
  expectPixel("specular", 56, 8, 128, 128, 128, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 16, draw);
}
