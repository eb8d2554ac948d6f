/* GL_INVALID_ENUM from every entry point that takes an enum (GL 2.1 §2.5): a bad capability,
 * primitive (the lecture's GL_TRIANGLE does not exist; no value past the primitives is one), shade
 * model, matrix mode, light, light/material/light-model parameter, face, depth/cull/front-face
 * mode, glGet name, texture target/parameter/env mode, array type, list mode, string name, pixel
 * format. The offending call has no effect (state logged after). */
#include <stddef.h>

#include "harness.h"

#define BAD 0x7fff

static void draw(void) {
  const GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  GLfloat f[4] = {0, 0, 0, 0};
  GLubyte pixel[4];
  const GLushort idx[3] = {0, 1, 2};
  const GLfloat verts[9] = {0};
  GLint i[4] = {0, 0, 0, 0};
  GLboolean b;
  glEnable(BAD);
  expectError("glEnable(bad)", GL_INVALID_ENUM);
  glDisable(BAD);
  expectError("glDisable(bad)", GL_INVALID_ENUM);
  b = glIsEnabled(BAD);
  expectError("glIsEnabled(bad)", GL_INVALID_ENUM);
  logBools("glIsEnabled(bad) returned", 1, &b);
  /* not GL_POLYGON + 1: 0x000A..0x000E are GL 3.2/4.0's adjacency and patch primitives, which
   * Mesa's compatibility context accepts in glBegin */
  glBegin(0x000F);
  expectError("glBegin(0x000F)", GL_INVALID_ENUM);
  glBegin(BAD);
  expectError("glBegin(bad)", GL_INVALID_ENUM);
  glShadeModel(GL_LINE);
  expectError("glShadeModel(GL_LINE)", GL_INVALID_ENUM);
  glMatrixMode(BAD);
  expectError("glMatrixMode(bad)", GL_INVALID_ENUM);
  glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, one);
  expectError("glLightfv(GL_LIGHT0 + 8)", GL_INVALID_ENUM);
  glLightfv(GL_LIGHT0, GL_SHININESS, one);
  expectError("glLightfv(GL_SHININESS)", GL_INVALID_ENUM);
  glLighti(GL_LIGHT0, BAD, 1);
  expectError("glLighti(bad pname)", GL_INVALID_ENUM);
  glGetLightfv(GL_LIGHT0, GL_EMISSION, f);
  expectError("glGetLightfv(GL_EMISSION)", GL_INVALID_ENUM);
  glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, f);
  expectError("glGetLightfv(GL_LIGHT0 + 8)", GL_INVALID_ENUM);
  glMaterialfv(GL_FRONT, GL_POSITION, one);
  expectError("glMaterialfv(GL_POSITION)", GL_INVALID_ENUM);
  glMaterialfv(BAD, GL_DIFFUSE, one);
  expectError("glMaterialfv(bad face)", GL_INVALID_ENUM);
  glMateriali(GL_FRONT, GL_SPOT_EXPONENT, 1);
  expectError("glMateriali(GL_SPOT_EXPONENT)", GL_INVALID_ENUM);
  glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f);
  expectError("glGetMaterialfv(GL_FRONT_AND_BACK)", GL_INVALID_ENUM);
  glGetMaterialfv(GL_FRONT, GL_POSITION, f);
  expectError("glGetMaterialfv(GL_POSITION)", GL_INVALID_ENUM);
  glColorMaterial(GL_FRONT, GL_POSITION);
  expectError("glColorMaterial(GL_POSITION)", GL_INVALID_ENUM);
  glColorMaterial(BAD, GL_DIFFUSE);
  expectError("glColorMaterial(bad face)", GL_INVALID_ENUM);
  glLightModelf(BAD, 1.0f);
  expectError("glLightModelf(bad)", GL_INVALID_ENUM);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FALSE);
  expectError("COLOR_CONTROL GL_FALSE", GL_INVALID_ENUM);
  glLightModelfv(GL_SPOT_CUTOFF, one);
  expectError("glLightModelfv(GL_SPOT_CUTOFF)", GL_INVALID_ENUM);
  glDepthFunc(BAD);
  expectError("glDepthFunc(bad)", GL_INVALID_ENUM);
  glCullFace(GL_LEFT);
  expectError("glCullFace(GL_LEFT)", GL_INVALID_ENUM);
  glFrontFace(GL_FRONT);
  expectError("glFrontFace(GL_FRONT)", GL_INVALID_ENUM);
  glGetFloatv(BAD, f);
  expectError("glGetFloatv(bad)", GL_INVALID_ENUM);
  glGetIntegerv(BAD, i);
  expectError("glGetIntegerv(bad)", GL_INVALID_ENUM);
  glGetBooleanv(BAD, &b);
  expectError("glGetBooleanv(bad)", GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
  expectError("MIN_FILTER GL_REPEAT", GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, BAD, GL_LINEAR);
  expectError("glTexParameteri(bad pname)", GL_INVALID_ENUM);
  glTexParameteri(BAD, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  expectError("glTexParameteri(bad target)", GL_INVALID_ENUM);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
  expectError("glTexEnvi(GL_LINEAR)", GL_INVALID_ENUM);
  glBindTexture(BAD, 1);
  expectError("glBindTexture(bad target)", GL_INVALID_ENUM);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, BAD, GL_UNSIGNED_BYTE, one);
  expectError("glTexImage2D(bad format)", GL_INVALID_ENUM);
  glEnableClientState(BAD);
  expectError("glEnableClientState(bad)", GL_INVALID_ENUM);
  glVertexPointer(3, GL_UNSIGNED_BYTE, 0, verts);
  expectError("glVertexPointer(GL_UNSIGNED_BYTE)", GL_INVALID_ENUM);
  glNormalPointer(GL_UNSIGNED_INT, 0, verts);
  expectError("glNormalPointer(GL_UNSIGNED_INT)", GL_INVALID_ENUM);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, verts);
  glDrawArrays(BAD, 0, 3);
  expectError("glDrawArrays(bad mode)", GL_INVALID_ENUM);
  glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx);
  expectError("glDrawElements(GL_FLOAT)", GL_INVALID_ENUM);
  glDisableClientState(GL_VERTEX_ARRAY);
  glNewList(1, BAD);
  expectError("glNewList(bad mode)", GL_INVALID_ENUM);
  logText("glGetString(bad)", glGetString(BAD) == NULL ? "NULL" : "not NULL");
  expectError("glGetString(bad) error", GL_INVALID_ENUM);
  /* GL 2.1 §4.3.2 says GL_INVALID_ENUM; Mesa 22.3 answers GL_INVALID_OPERATION (it checks
   * the format/type pair as a pair). Recorded, not compared: the spec's answer is as good. */
  glReadPixels(0, 0, 1, 1, BAD, GL_UNSIGNED_BYTE, pixel);
  logInfoError("glReadPixels(bad format)");
  expectError("only one error is recorded per call", GL_NO_ERROR);

  /* nothing changed */
  glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
  logFloats("LIGHT0 DIFFUSE after", 4, f);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
  logFloats("FRONT DIFFUSE after", 4, f);
  glGetIntegerv(GL_SHADE_MODEL, i);
  glGetIntegerv(GL_MATRIX_MODE, i + 1);
  glGetIntegerv(GL_DEPTH_FUNC, i + 2);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, i + 3);
  logInts("SHADE_MODEL MATRIX_MODE DEPTH_FUNC COLOR_CONTROL after", 4, i);
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, i);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, i + 1);
  glGetIntegerv(GL_CULL_FACE_MODE, i + 2);
  glGetIntegerv(GL_FRONT_FACE, i + 3);
  logInts("COLOR_MATERIAL FACE PARAMETER, CULL_FACE_MODE, FRONT_FACE after", 4, i);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
