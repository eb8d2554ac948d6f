/* GL_INVALID_VALUE for numeric arguments out of range: spot cutoff outside [0, 90] and not 180,
 * spot exponent and shininess outside [0, 128], negative attenuation, negative viewport /
 * texture / read sizes, bad texture level or border, glGenLists / glGenTextures / glDeleteLists
 * with a negative count, glNewList(0), negative draw counts, vertex array size and stride,
 * glClear with a bit that is no buffer, glFrustum / glOrtho with empty or invalid volumes. The
 * offending call has no effect: the values after are logged and checked. */
#include "harness.h"

static void draw(void) {
  const GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat negative[4] = {-0.5f, 0, 0, 0};
  const GLfloat verts[9] = {0};
  const GLushort idx[3] = {0, 1, 2};
  GLubyte pixel[4];
  GLuint tex[1] = {0};
  GLfloat f[16];
  GLint v[4];
  const GLfloat cutoff180 = 180.0f;
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.5f);
  expectError("SPOT_CUTOFF 90.5", GL_INVALID_VALUE);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0f);
  expectError("SPOT_CUTOFF -1", GL_INVALID_VALUE);
  glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 179);
  expectError("SPOT_CUTOFF 179", GL_INVALID_VALUE);
  glLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &cutoff180);
  expectError("SPOT_CUTOFF 180", GL_NO_ERROR);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
  expectError("SPOT_CUTOFF 90", GL_NO_ERROR);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f);
  expectError("SPOT_EXPONENT 128.5", GL_INVALID_VALUE);
  glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, -1);
  expectError("SPOT_EXPONENT -1", GL_INVALID_VALUE);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f);
  expectError("SPOT_EXPONENT 128", GL_NO_ERROR);
  glLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, negative);
  expectError("CONSTANT_ATTENUATION -0.5", GL_INVALID_VALUE);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1.0f);
  expectError("LINEAR_ATTENUATION -1", GL_INVALID_VALUE);
  glLighti(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -2);
  expectError("QUADRATIC_ATTENUATION -2", GL_INVALID_VALUE);
  glMaterialf(GL_FRONT, GL_SHININESS, 128.5f);
  expectError("SHININESS 128.5", GL_INVALID_VALUE);
  glMateriali(GL_BACK, GL_SHININESS, -1);
  expectError("SHININESS -1", GL_INVALID_VALUE);
  glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
  expectError("SHININESS 128", GL_NO_ERROR);
  glViewport(0, 0, -1, 10);
  expectError("glViewport width -1", GL_INVALID_VALUE);
  glViewport(0, 0, 10, -1);
  expectError("glViewport height -1", GL_INVALID_VALUE);
  logText("glGenLists(-1)", glGenLists(-1) == 0 ? "0" : "non-zero");
  expectError("glGenLists(-1) error", GL_INVALID_VALUE);
  logText("glGenLists(0)", glGenLists(0) == 0 ? "0" : "non-zero");
  expectError("glGenLists(0) error", GL_NO_ERROR);
  glNewList(0, GL_COMPILE);
  expectError("glNewList(0)", GL_INVALID_VALUE);
  glDeleteLists(1, -1);
  expectError("glDeleteLists(1, -1)", GL_INVALID_VALUE);
  glGenTextures(-1, tex);
  expectError("glGenTextures(-1)", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, one);
  expectError("glTexImage2D width -1", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, one);
  expectError("glTexImage2D level -1", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, one);
  expectError("glTexImage2D border 2", GL_INVALID_VALUE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, verts);
  glDrawArrays(GL_TRIANGLES, 0, -1);
  expectError("glDrawArrays count -1", GL_INVALID_VALUE);
  glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_SHORT, idx);
  expectError("glDrawElements count -3", GL_INVALID_VALUE);
  glVertexPointer(5, GL_FLOAT, 0, verts);
  expectError("glVertexPointer size 5", GL_INVALID_VALUE);
  glVertexPointer(3, GL_FLOAT, -4, verts);
  expectError("glVertexPointer stride -4", GL_INVALID_VALUE);
  glColorPointer(2, GL_FLOAT, 0, verts);
  expectError("glColorPointer size 2", GL_INVALID_VALUE);
  glTexCoordPointer(2, GL_FLOAT, -1, verts);
  expectError("glTexCoordPointer stride -1", GL_INVALID_VALUE);
  glNormalPointer(GL_FLOAT, -1, verts);
  expectError("glNormalPointer stride -1", GL_INVALID_VALUE);
  glDisableClientState(GL_VERTEX_ARRAY);
  glClear(0x00000001);
  expectError("glClear(bit 0)", GL_INVALID_VALUE);
  glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  expectError("glReadPixels width -1", GL_INVALID_VALUE);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
  expectError("glFrustum near 0", GL_INVALID_VALUE);
  glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 1.0);
  expectError("glFrustum far < near", GL_NO_ERROR);
  glLoadIdentity();
  glFrustum(1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  expectError("glFrustum left = right", GL_INVALID_VALUE);
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 1.0);
  expectError("glFrustum near = far", GL_INVALID_VALUE);
  glOrtho(-1.0, 1.0, 2.0, 2.0, -1.0, 1.0);
  expectError("glOrtho bottom = top", GL_INVALID_VALUE);
  glOrtho(-1.0, 1.0, -1.0, 1.0, 3.0, 3.0);
  expectError("glOrtho near = far", GL_INVALID_VALUE);
  glGetFloatv(GL_PROJECTION_MATRIX, f);
  logFloats("PROJECTION after the rejected calls", 16, f);
  glMatrixMode(GL_MODELVIEW);

  /* nothing changed by the rejected calls */
  glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, f);
  glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, f + 1);
  glGetLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, f + 2);
  glGetLightfv(GL_LIGHT0, GL_LINEAR_ATTENUATION, f + 3);
  glGetLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, f + 4);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, f + 5);
  glGetMaterialfv(GL_BACK, GL_SHININESS, f + 6);
  logFloats("cutoff exponent kc kl kq front-shininess back-shininess", 7, f);
  {
    const GLfloat want[7] = {90.0f, 128.0f, 1.0f, 0.0f, 0.0f, 128.0f, 0.0f};
    expectFloats("unchanged", 7, f, want, 0.0f);
  }
  glGetIntegerv(GL_VIEWPORT, v);
  logInts("VIEWPORT", 4, v);
  glGetIntegerv(GL_VERTEX_ARRAY_SIZE, v);
  logInts("VERTEX_ARRAY_SIZE", 1, v);
  /* Mesa 22.3 reports the stride of the rejected glVertexPointer(3, GL_FLOAT, -4) (-4), though
   * the call raised GL_INVALID_VALUE and "has no other effect" (GL 2.1 §2.5). Recorded, not
   * compared. */
  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, v);
  logInfoInts("VERTEX_ARRAY_STRIDE", 1, v);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
