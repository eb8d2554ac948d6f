/* Textures with a border (border = 1) against Mesa on random state: 64 cells, each a quad
 * textured with a random 1D or 2D image of (w + 2) x (h + 2) texels (w, h from 1 to 16, not
 * only powers of two) given with border 1, under random filters, wraps (GL_REPEAT, GL_CLAMP
 * with a random border colour, GL_CLAMP_TO_EDGE) and environments, and random coordinates
 * reaching past the edges. Mesa's gallium drivers strip the border texels
 * (StripTextureBorder): GL_TEXTURE_WIDTH/HEIGHT/BORDER answer the inner image and 0, GL_CLAMP
 * blends the border colour. Logged: the level queries of each texture and of proxies given a
 * border (which keep it), glCopyTexImage2D with a border, and the errors of borders Mesa
 * refuses (2, -1, an image narrower than two borders). */
#include <stdio.h>

#include "harness.h"

static unsigned seed = 2811u;

static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed >> 8;
}

static float unit(void) {
  return (float)(next() % 100000u) / 100000.0f;
}

static float range(float lo, float hi) {
  return lo + (hi - lo) * unit();
}

static GLenum pick(const GLenum* v, unsigned n) {
  return v[next() % n];
}

static GLubyte texels[18 * 18 * 4];

static void logLevel(const char* label, GLenum target) {
  GLint v[4];
  glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexLevelParameteriv(target, 0, GL_TEXTURE_HEIGHT, &v[1]);
  glGetTexLevelParameteriv(target, 0, GL_TEXTURE_BORDER, &v[2]);
  glGetTexLevelParameteriv(target, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[3]);
  logInts(label, 4, v);
}

static void draw(void) {
  static const GLenum filters[] = {GL_NEAREST, GL_LINEAR};
  static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE};
  static const GLenum envs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND};
  static const GLenum formats[] = {GL_RGBA,  GL_RGB,      GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                   GL_ALPHA, GL_INTENSITY};
  GLuint tex[64];
  int cell, i;
  char label[32];
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glGenTextures(64, tex);
  for (cell = 0; cell < 64; ++cell) {
    const int oneD = next() % 4 == 0;
    const GLenum target = oneD ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    const int w = 1 + (int)(next() % 16), h = oneD ? 1 : 1 + (int)(next() % 16);
    const int bw = w + 2, bh = oneD ? 1 : h + 2;
    const float x = (float)(cell % 8) * 32.0f, y = (float)(cell / 8) * 32.0f;
    const float s0 = range(-0.5f, 0.5f), t0 = range(-0.5f, 0.5f);
    const float ds = range(0.3f, 2.0f), dt = range(0.3f, 2.0f);
    const GLenum format = pick(formats, 6);
    GLfloat border[4];
    for (i = 0; i < bw * bh * 4; ++i) texels[i] = (GLubyte)(next() % 256u);
    for (i = 0; i < 4; ++i) border[i] = unit();
    glBindTexture(target, tex[cell]);
    if (oneD) {
      glTexImage1D(GL_TEXTURE_1D, 0, (GLint)format, bw, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    } else {
      glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, bw, bh, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)pick(filters, 2));
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)pick(filters, 2));
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)pick(wraps, 3));
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)pick(wraps, 3));
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)pick(envs, 4));
    if (cell < 8) {
      sprintf(label, "level %d", cell);
      logLevel(label, target);
    }
    glEnable(target);
    glColor4f(unit(), unit(), unit(), unit());
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2f(x + 1.0f, y + 1.0f);
    glTexCoord2f(s0 + ds, t0);
    glVertex2f(x + 31.0f, y + 1.0f);
    glTexCoord2f(s0 + ds, t0 + dt);
    glVertex2f(x + 31.0f, y + 31.0f);
    glTexCoord2f(s0, t0 + dt);
    glVertex2f(x + 1.0f, y + 31.0f);
    glEnd();
    glDisable(target);
  }
  expectError("draws", GL_NO_ERROR);

  /* Proxies keep their border; sizes are checked less the two border texels. */
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 6, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logLevel("proxy 2D", GL_PROXY_TEXTURE_2D);
  glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGB, 8194, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logLevel("proxy 1D max + border", GL_PROXY_TEXTURE_1D);
  glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGB, 16387, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logLevel("proxy 1D too wide", GL_PROXY_TEXTURE_1D);
  logError("proxies");

  /* Borders GL refuses, and the narrowest images. */
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("border 2");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, -1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("border -1");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("width 1 border 1");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("height 1 border 1");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("2 x 2 border 1"); /* (its sizes: Mesa 22.3 answers 0 x 2, here 0 x 0) */
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexSubImage2D(GL_TEXTURE_2D, 0, -1, -1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("sub-image at -1");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("sub-image at the inner corner");

  /* A copy with a border: the framebuffer's inner pixels. */
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 30, 30, 10, 8, 1);
  logError("copy with border");
  logLevel("copy with border", GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(200.0f, 200.0f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex2f(248.0f, 200.0f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex2f(248.0f, 248.0f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex2f(200.0f, 248.0f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(64, tex);
  expectError("end", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 256, 256, draw);
}
