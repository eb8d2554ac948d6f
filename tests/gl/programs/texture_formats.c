/* Sized internal formats against Mesa (llvmpipe) on random state: 64 cells, each a quad
 * textured with a random texture (1 to 16 texels a side) in one of GL 1.1's sized internal
 * formats (GL_RGBA4, GL_RGB5_A1, GL_R3_G3_B2, GL_RGBA2, GL_RGB4, GL_RGB5, GL_RGB10, GL_RGB10_A2,
 * GL_RGB12, GL_RGB16, GL_RGBA12, GL_RGBA16, GL_ALPHA4/12/16, GL_LUMINANCE4/12/16,
 * GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2, GL_LUMINANCE12_ALPHA4/12, GL_LUMINANCE16_ALPHA16,
 * GL_INTENSITY4/12/16, and the 8-bit ones) under random filters, wraps (GL_REPEAT,
 * GL_CLAMP_TO_EDGE, GL_CLAMP with a border colour) and environments, magnified and minified:
 * stored at the precision llvmpipe chooses (4-bit formats rounded to 4 bits, 16-bit ones sampled
 * on its float path). Logged: each format's GL_TEXTURE_*_SIZE and its texels read back as bytes
 * (glGetTexImage). Images within 1 level, 99.9 % exact. */
#include <stdio.h>

#include "harness.h"

static unsigned seed = 60221u;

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

static const GLint kFormats[] = {GL_RGBA4,
                                 GL_RGB5_A1,
                                 GL_R3_G3_B2,
                                 GL_RGBA2,
                                 GL_RGB4,
                                 GL_RGB5,
                                 GL_RGB10,
                                 GL_RGB10_A2,
                                 GL_RGB12,
                                 GL_RGB16,
                                 GL_RGBA12,
                                 GL_RGBA16,
                                 GL_ALPHA4,
                                 GL_ALPHA12,
                                 GL_ALPHA16,
                                 GL_LUMINANCE4,
                                 GL_LUMINANCE12,
                                 GL_LUMINANCE16,
                                 GL_LUMINANCE4_ALPHA4,
                                 GL_LUMINANCE6_ALPHA2,
                                 GL_LUMINANCE12_ALPHA4,
                                 GL_LUMINANCE12_ALPHA12,
                                 GL_LUMINANCE16_ALPHA16,
                                 GL_INTENSITY4,
                                 GL_INTENSITY12,
                                 GL_INTENSITY16,
                                 GL_RGBA8,
                                 GL_RGB8,
                                 GL_ALPHA8,
                                 GL_LUMINANCE8,
                                 GL_LUMINANCE8_ALPHA8,
                                 GL_INTENSITY8};
#define FORMATS ((int)(sizeof kFormats / sizeof kFormats[0]))

static GLubyte texels[16 * 16 * 4];

static void draw(void) {
  static const GLenum filters[] = {GL_NEAREST, GL_LINEAR};
  static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE};
  static const GLenum envs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND};
  GLuint tex[64];
  int cell, i;
  char label[64];
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* Each format's sizes and a 4 x 1 image read back. */
  glGenTextures(64, tex);
  for (i = 0; i < FORMATS; ++i) {
    GLint v[6];
    GLubyte back[16];
    int k;
    GLint bytes[16];
    for (k = 0; k < 16; ++k) texels[k] = (GLubyte)(next() % 256u);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, kFormats[i], 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_GREEN_SIZE, &v[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BLUE_SIZE, &v[2]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v[3]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_LUMINANCE_SIZE, &v[4]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTENSITY_SIZE, &v[5]);
    sprintf(label, "format 0x%04x sizes", (unsigned)kFormats[i]);
    logInts(label, 6, v);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    for (k = 0; k < 16; ++k) bytes[k] = back[k];
    sprintf(label, "format 0x%04x texels", (unsigned)kFormats[i]);
    logInts(label, 16, bytes);
  }
  glEnable(GL_TEXTURE_2D);
  for (cell = 0; cell < 64; ++cell) {
    const int w = 1 + (int)(next() % 16), h = 1 + (int)(next() % 16);
    const float x = (float)(cell % 8) * 32.0f, y = (float)(cell / 8) * 32.0f;
    const float s0 = range(-1.0f, 1.0f), t0 = range(-1.0f, 1.0f);
    const float ds = range(0.2f, 3.0f), dt = range(0.2f, 3.0f);
    GLfloat border[4], envColor[4];
    for (i = 0; i < w * h * 4; ++i) texels[i] = (GLubyte)(next() % 256u);
    for (i = 0; i < 4; ++i) {
      border[i] = unit();
      envColor[i] = unit();
    }
    glBindTexture(GL_TEXTURE_2D, tex[cell]);
    glTexImage2D(GL_TEXTURE_2D, 0, kFormats[cell % FORMATS], w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)filters[next() % 2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)filters[next() % 2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[next() % 3]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[next() % 3]);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)envs[next() % 4]);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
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
  }
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(64, tex);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 256, 256, draw);
}
