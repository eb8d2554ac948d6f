/* glTexImage2D under the unpack modes (GL 2.1 §3.6.4): a 4x4 texture cut out of a larger client
 * image with UNPACK_ROW_LENGTH, SKIP_ROWS and SKIP_PIXELS, and an RGB one under ALIGNMENT 8; both
 * drawn magnified with GL_NEAREST (texel edges between pixels); the modes read back. */
#include "harness.h"

static void texturedQuad(float x0, float x1) {
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(x0, -0.8f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex2f(x1, -0.8f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex2f(x1, 0.8f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex2f(x0, 0.8f);
  glEnd();
}

static void draw(void) {
  GLubyte big[9 * 7 * 4];
  GLubyte small[4 * 16];
  GLuint names[2];
  GLint v[4];
  int k;
  for (k = 0; k < (int)sizeof big; ++k) big[k] = (GLubyte)(k * 37 + 11);
  for (k = 0; k < (int)sizeof small; ++k) small[k] = (GLubyte)(k * 53 + 5);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glGenTextures(2, names);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  /* 4x4 RGBA texels from the 9-wide image, 2 rows and 3 pixels in. */
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, big);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  texturedQuad(-0.9f, -0.1f);
  /* RGB texels under alignment 8: rows of 4·3 = 12 bytes padded to 16. */
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, small);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &v[0]);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[1]);
  glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v[2]);
  glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v[3]);
  logInts("unpack alignment, row length, skip rows, skip pixels", 4, v);
  texturedQuad(0.1f, 0.9f);
  logError("no error");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 32, draw);
}
