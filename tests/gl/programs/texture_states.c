/* Texture sampling against Mesa on random state: 64 cells, each a quad textured with its own
 * random power-of-two texture (1 to 16 texels a side, every base internal format) under random
 * minification and magnification filters (GL_NEAREST / GL_LINEAR), wraps (GL_REPEAT, GL_CLAMP
 * with a random border colour, GL_CLAMP_TO_EDGE), environment (MODULATE, REPLACE, DECAL, BLEND,
 * ADD with a random GL_TEXTURE_ENV_COLOR) and fragment colour, over random coordinate ranges
 * (magnified and minified; the border shows where GL_CLAMP meets linear filtering). The border
 * and environment colours alternate between the float and the integer vector forms. */
#include "harness.h"

static unsigned seed = 12345u;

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

static GLubyte texels[16 * 16 * 4];

static void draw(void) {
  static const GLenum filters[] = {GL_NEAREST, GL_LINEAR};
  static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE};
  static const GLenum envs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
  static const GLenum formats[] = {GL_RGBA,  GL_RGB,       GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                   GL_ALPHA, GL_INTENSITY, GL_RGBA8,     3};
  GLuint tex[64];
  int cell, i;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glGenTextures(64, tex);
  glEnable(GL_TEXTURE_2D);
  for (cell = 0; cell < 64; ++cell) {
    const int w = 1 << (next() % 5), h = 1 << (next() % 5);
    const float x = (float)(cell % 8) * 32.0f, y = (float)(cell / 8) * 32.0f;
    const float s0 = range(-1.0f, 1.0f), t0 = range(-1.0f, 1.0f);
    const float ds = range(0.2f, 3.0f), dt = range(0.2f, 3.0f);
    GLfloat border[4], envColor[4];
    for (i = 0; i < w * h * 4; ++i) texels[i] = (GLubyte)(next() % 256u);
    for (i = 0; i < 4; ++i) {
      border[i] = range(-0.2f, 1.2f); /* clamped to [0, 1] */
      envColor[i] = unit();
    }
    glBindTexture(GL_TEXTURE_2D, tex[cell]);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)pick(formats, 8), w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)pick(filters, 2));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)pick(filters, 2));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)pick(wraps, 3));
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLfloat)pick(wraps, 3));
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)pick(envs, 5));
    if (cell % 2 == 0) {
      glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
      glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
    } else {
      GLint ib[4], ie[4];
      for (i = 0; i < 4; ++i) {
        ib[i] = (GLint)(border[i] * 2147483647.0f);
        ie[i] = (GLint)(envColor[i] * 2147483647.0f);
      }
      glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, ib);
      glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ie);
    }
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
