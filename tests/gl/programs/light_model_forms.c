/* glLightModel{f,i}[v] for every parameter, read back with glGetFloatv / glGetIntegerv /
 * glGetBooleanv: integer colours map [-2^31, 2^31 - 1] to [-1, 1] (GL 2.1 §6.1.2); then a
 * quad lit by the global ambient alone (probe: 0.4 · 0.2 -> 20). */
#include <stdio.h>

#include "harness.h"

static void logModel(const char* when) {
  GLfloat f[4] = {0, 0, 0, 0};
  GLint i[4] = {0, 0, 0, 0};
  GLboolean b[4] = {0, 0, 0, 0};
  char label[96];
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
  sprintf(label, "%s: AMBIENT fv", when);
  logFloats(label, 4, f);
  glGetIntegerv(GL_LIGHT_MODEL_AMBIENT, i);
  sprintf(label, "%s: AMBIENT iv", when);
  logInts(label, 4, i);
  glGetFloatv(GL_LIGHT_MODEL_LOCAL_VIEWER, f);
  glGetFloatv(GL_LIGHT_MODEL_TWO_SIDE, f + 1);
  sprintf(label, "%s: LOCAL_VIEWER TWO_SIDE fv", when);
  logFloats(label, 2, f);
  glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, b);
  glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, b + 1);
  sprintf(label, "%s: LOCAL_VIEWER TWO_SIDE bv", when);
  logBools(label, 2, b);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, i);
  sprintf(label, "%s: COLOR_CONTROL iv", when);
  logInts(label, 1, i);
}

static void draw(void) {
  const GLfloat ambient[4] = {0.4f, 0.3f, 0.2f, 1.0f};
  const GLint ambientI[4] = {2147483647, 1073741823, 0, 2147483647};
  const GLint t = GL_TRUE;
  const GLfloat sep = (GLfloat)GL_SEPARATE_SPECULAR_COLOR;
  const GLfloat ambientV[4] = {0.4f, 0.4f, 0.4f, 1.0f};
  logModel("default");
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5); /* any non-zero is GL_TRUE */
  glLightModelfv(GL_LIGHT_MODEL_COLOR_CONTROL, &sep);
  logModel("float calls");
  glLightModeliv(GL_LIGHT_MODEL_AMBIENT, ambientI);
  glLightModeliv(GL_LIGHT_MODEL_LOCAL_VIEWER, &t);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  logModel("integer calls");
  expectError("no error", GL_NO_ERROR);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambientV);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(3.0f, -1.0f);
  glVertex2f(-1.0f, 3.0f);
  glEnd();
  glDisable(GL_LIGHTING);
  expectPixel("global ambient only", 16, 16, 20, 20, 20, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 32, 32, draw);
}
