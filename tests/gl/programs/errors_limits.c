/* Hostile sizes and NULL pointers, as Mesa answers them. glTexImage2D checks its level, border,
 * sizes, format and internal format before it reads a pixel or allocates: 1048576 x 1048576
 * (4 TiB of texels) and GL_MAX_TEXTURE_SIZE + 1 are GL_INVALID_VALUE at once, and so is the
 * maximum at level 1 (level k is at most max >> k wide); NULL pixels define a texture.
 * glLoadMatrix/glMultMatrix ignore a NULL matrix and glGenTextures/glDeleteTextures NULL names
 * (Mesa's matrix.c and texobj.c), after checking n. GL_MAX_TEXTURE_SIZE is llvmpipe's 16384 in
 * both builds; every size below is relative to it. */
#include "harness.h"

#include <stddef.h>

static int log2Of(GLint v) {
  int k = 0;
  while ((1 << (k + 1)) <= v) ++k;
  return k;
}

static void draw(void) {
  GLint max = 0;
  GLfloat m[16];
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
  logInts("MAX_TEXTURE_SIZE", 1, &max);

  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D 1048576 x 1048576", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D 1048576 x 1", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, max + 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D 1 x (max + 1)", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, max, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D level 1, max x 1", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, log2Of(max) + 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D level log2(max) + 1", GL_INVALID_VALUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D -1 x 1048576", GL_INVALID_VALUE);
  /* The size check comes after the format's (Mesa's order): a bad format is GL_INVALID_ENUM. */
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1 << 20, 0, 0x1234, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D 1048576 x 1048576, bad format", GL_INVALID_ENUM);
  glTexImage2D(GL_TEXTURE_2D, log2Of(max), GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D level log2(max), 1 x 1", GL_NO_ERROR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, max, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  expectError("glTexImage2D max x 1, NULL pixels", GL_NO_ERROR);

  glTranslatef(1.0f, 2.0f, 3.0f);
  glLoadMatrixf(NULL);
  expectError("glLoadMatrixf(NULL)", GL_NO_ERROR);
  glLoadMatrixd(NULL);
  expectError("glLoadMatrixd(NULL)", GL_NO_ERROR);
  glMultMatrixf(NULL);
  expectError("glMultMatrixf(NULL)", GL_NO_ERROR);
  glMultMatrixd(NULL);
  expectError("glMultMatrixd(NULL)", GL_NO_ERROR);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  logFloats("MODELVIEW after the NULL matrices", 16, m);
  glLoadIdentity();

  glGenTextures(2, NULL);
  expectError("glGenTextures(2, NULL)", GL_NO_ERROR);
  glDeleteTextures(2, NULL);
  expectError("glDeleteTextures(2, NULL)", GL_NO_ERROR);
  glGenTextures(-1, NULL);
  expectError("glGenTextures(-1, NULL)", GL_INVALID_VALUE);
  glDeleteTextures(-1, NULL);
  expectError("glDeleteTextures(-1, NULL)", GL_INVALID_VALUE);

  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
