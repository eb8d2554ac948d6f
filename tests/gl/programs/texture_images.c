/* Texture images against Mesa: glTexSubImage2D over a defined level (GL_UNSIGNED_BYTE and
 * GL_FLOAT pixels, and one compiled into a display list, which keeps its pixels), glTexImage2D
 * from GL_UNSIGNED_SHORT and GL_BYTE pixels (to an unsized and a sized 8-bit format), 1D textures
 * (glTexImage1D, glTexSubImage1D; linear and nearest, repeat and clamp with a border) drawn with a
 * 2D texture bound but disabled, and glCopyTexImage2D / glCopyTexSubImage2D / glCopyTexImage1D /
 * glCopyTexSubImage1D of what was drawn, each then drawn as a texture. An incomplete 2D texture
 * gives way to the 1D one. */
#include "harness.h"

static void quad(float x0, float y0, float size, float s1, float t1) {
  glBegin(GL_QUADS);
  glTexCoord2f(-0.25f, -0.1f);
  glVertex2f(x0, y0);
  glTexCoord2f(s1, -0.1f);
  glVertex2f(x0 + size, y0);
  glTexCoord2f(s1, t1);
  glVertex2f(x0 + size, y0 + size);
  glTexCoord2f(-0.25f, t1);
  glVertex2f(x0, y0 + size);
  glEnd();
}

static void draw(void) {
  GLubyte base[8 * 8 * 4], sub[4 * 3 * 4];
  GLfloat subf[2 * 2 * 3];
  GLushort shorts[4 * 4 * 4];
  GLbyte bytes[4 * 4 * 3];
  GLubyte stripe[16 * 4];
  const GLfloat border[4] = {1.0f, 0.0f, 1.0f, 1.0f};
  GLuint tex[6], list;
  int i;
  for (i = 0; i < 8 * 8 * 4; ++i) base[i] = (GLubyte)((i * 37) % 256);
  for (i = 0; i < 4 * 3 * 4; ++i) sub[i] = (GLubyte)(255 - (i * 21) % 256);
  for (i = 0; i < 2 * 2 * 3; ++i) subf[i] = (GLfloat)i / 11.0f;
  for (i = 0; i < 4 * 4 * 4; ++i) shorts[i] = (GLushort)(i * 1021);
  for (i = 0; i < 4 * 4 * 3; ++i) bytes[i] = (GLbyte)(i * 11 - 100);
  for (i = 0; i < 16; ++i) {
    stripe[4 * i] = (GLubyte)(i * 16);
    stripe[4 * i + 1] = (GLubyte)(i % 2 ? 255 : 0);
    stripe[4 * i + 2] = (GLubyte)(255 - i * 16);
    stripe[4 * i + 3] = 255;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glGenTextures(6, tex);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

  /* sub-images */
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 4, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGB, GL_FLOAT, subf);
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 0, 2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, sub);
  glEndList();
  for (i = 0; i < 16; ++i) sub[i] = 0; /* the list has its own copy */
  glCallList(list);
  glEnable(GL_TEXTURE_2D);
  quad(0.0f, 0.0f, 32.0f, 1.25f, 1.1f);

  /* other pixel types */
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  /* (Mesa keeps 16 bits of an unsized format's 16-bit pixels, lightlab 8: nearest texels
   * round the same) */
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT, shorts);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  quad(32.0f, 0.0f, 32.0f, 1.0f, 1.0f);
  glBindTexture(GL_TEXTURE_2D, tex[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 4, 4, 0, GL_RGB, GL_BYTE, bytes);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  quad(64.0f, 0.0f, 32.0f, 1.0f, 1.0f);

  /* 1D textures, with a 2D texture bound but disabled */
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_1D);
  glBindTexture(GL_TEXTURE_1D, tex[3]);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripe);
  glTexSubImage1D(GL_TEXTURE_1D, 0, 12, 3, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  quad(96.0f, 0.0f, 32.0f, 1.7f, 0.4f);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, border);
  quad(0.0f, 32.0f, 32.0f, 1.3f, 3.0f);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  quad(32.0f, 32.0f, 32.0f, 1.3f, 3.0f);
  /* an incomplete 2D texture (default mipmapping filter, one level) gives way to the 1D one */
  glBindTexture(GL_TEXTURE_2D, tex[4]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glEnable(GL_TEXTURE_2D);
  quad(64.0f, 32.0f, 32.0f, 1.0f, 1.0f);
  glDisable(GL_TEXTURE_1D);

  /* copies of what was drawn */
  glDisable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, tex[5]);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 32, 32, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 100, 10, 16, 8);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 24, 24, 120, 120, 8, 8); /* partly outside: kept */
  glEnable(GL_TEXTURE_2D);
  quad(96.0f, 32.0f, 32.0f, 1.0f, 1.0f);
  glDisable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_1D, tex[3]);
  glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 40, 32, 0);
  glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 4, 40, 5, 8);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glEnable(GL_TEXTURE_1D);
  quad(0.0f, 64.0f, 64.0f, 1.0f, 1.0f);
  glDisable(GL_TEXTURE_1D);
  glDeleteLists(list, 1);
  glDeleteTextures(6, tex);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 128, draw);
}
