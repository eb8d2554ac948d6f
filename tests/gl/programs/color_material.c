/* glColorMaterial + GL_COLOR_MATERIAL in each of its five modes (GL_EMISSION, GL_AMBIENT,
 * GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE) and faces; the tracked material follows
 * glColor while enabled and keeps the last colour after glDisable (read back with
 * glGetMaterialfv). The lecture's slide: glColor3fv(vermelho); desenha1(); glColor3fv(azul). */
#include <stdio.h>

#include "harness.h"

static const GLenum kModes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                 GL_AMBIENT_AND_DIFFUSE};
static const char* kNames[5] = {"EMISSION", "AMBIENT", "DIFFUSE", "SPECULAR",
                                "AMBIENT_AND_DIFFUSE"};

static void quad(float x0, float y0) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x0, y0);
  glVertex2f(x0 + 10.0f, y0);
  glVertex2f(x0 + 10.0f, y0 + 10.0f);
  glVertex2f(x0, y0 + 10.0f);
  glEnd();
}

static void draw(void) {
  const GLfloat red[3] = {1.0f, 0.0f, 0.0f}, blue[3] = {0.0f, 0.0f, 1.0f};
  /* a weak specular, so the tracked colours are not washed out by the highlight */
  const GLfloat white[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  GLint v[2] = {0, 0};
  int m;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 24.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, v);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, v + 1);
  logInts("COLOR_MATERIAL_FACE PARAMETER default", 2, v);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 4.0f);
  for (m = 0; m < 5; ++m) {
    GLfloat got[4] = {0, 0, 0, 0};
    char label[96];
    glColorMaterial(m == 3 ? GL_FRONT : GL_FRONT_AND_BACK, kModes[m]);
    glEnable(GL_COLOR_MATERIAL);
    glColor3fv(red);
    quad(2.0f + 12.0f * (float)m, 2.0f);
    glColor3fv(blue);
    quad(2.0f + 12.0f * (float)m, 13.0f);
    glDisable(GL_COLOR_MATERIAL);
    glGetMaterialfv(GL_FRONT, m == 4 ? GL_DIFFUSE : kModes[m], got);
    sprintf(label, "%s after glDisable", kNames[m]);
    logFloats(label, 4, got);
    glGetMaterialfv(GL_BACK, m == 4 ? GL_AMBIENT : kModes[m], got);
    sprintf(label, "%s back", kNames[m]);
    logFloats(label, 4, got);
    /* restore the defaults for the next mode */
    {
      const GLfloat da[4] = {0.2f, 0.2f, 0.2f, 1.0f}, dd[4] = {0.8f, 0.8f, 0.8f, 1.0f};
      const GLfloat de[4] = {0.0f, 0.0f, 0.0f, 1.0f};
      glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, da);
      glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dd);
      glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, de);
      glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    }
  }
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, v);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, v + 1);
  logInts("COLOR_MATERIAL_FACE PARAMETER last", 2, v);
  glDisable(GL_LIGHTING);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 24, draw);
}
