/* Texturing and fog of pixel fragments against Mesa on random state (GL 2.1 §3.6.5, §3.7: the
 * fragments of glBitmap, glDrawPixels and glCopyPixels take the raster position's texture
 * coordinates and its eye distance as fog coordinate). 48 cells, each under a random 1D or 2D
 * texture (every base format, filters, wraps with a border colour, mipmapped at times: pixel
 * fragments sample level 0 magnified) and environment (MODULATE, REPLACE, DECAL, BLEND, ADD
 * with a random colour; copies untextured), random current texture coordinates (the texture
 * matrix the identity: Mesa 22.3 samples with the current coordinates, not the raster
 * position's, docs/gl.md), and random fog (linear, exp, exp2; colour, density, start, end), drawing
 * a random image, a bitmap or a copy. The raster position is set at the eye's origin and moved to
 * its cell by glBitmap, so its eye distance is 0: where Mesa 22.3 fogs every pixel fragment as if
 * at fog coordinate 0 whatever the distance, the spec's fog agrees with it (docs/gl.md; the fog by
 * a distance is gl_test's GlPixels.FragmentsAreFoggedByTheRasterDistance). Images within 1 level,
 * 99.9 % exact. */
#include <stddef.h>

#include "harness.h"

static unsigned seed = 31337u;
static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed;
}
static int irnd(int n) {
  return (int)((next() >> 8) % (unsigned)n);
}
static float rnd(float lo, float hi) {
  return lo + (hi - lo) * (float)(next() >> 8) / 16777216.0f;
}

static void draw(void) {
  static const GLenum filters[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                   GL_LINEAR_MIPMAP_LINEAR};
  static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE};
  static const GLenum envs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
  static const GLint formats[] = {GL_RGBA,  GL_RGB,      GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                  GL_ALPHA, GL_INTENSITY};
  static const GLenum fogModes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
  static GLubyte texels[8 * 8 * 4], image[12 * 12 * 4];
  static const GLubyte bits[2 * 12] = {0xff, 0xf0, 0x81, 0x10, 0xbd, 0x70, 0xa5, 0x50,
                                       0xbd, 0x70, 0x81, 0x10, 0xff, 0xf0, 0x00, 0x00,
                                       0x3c, 0xc0, 0x66, 0x60, 0xc3, 0x30, 0xff, 0xf0};
  GLuint tex[48];
  int cell, i;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-64.0, 64.0, -48.0, 48.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.3f, 0.2f, 0.1f, 0.6f);
  glClear(GL_COLOR_BUFFER_BIT);
  /* Something to copy: a random band at the bottom. */
  for (i = 0; i < (int)sizeof image; ++i) image[i] = (GLubyte)(next() >> 24);
  glRasterPos2f(-64.0f, -48.0f);
  glPixelZoom(10.0f, 1.0f);
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glPixelZoom(1.0f, 1.0f);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  /* A texture object per cell: Mesa 22.3 writes freed memory when the levels of a 1D texture
   * it has sampled are given again in another internal format (valgrind). */
  glGenTextures(48, tex);
  for (cell = 0; cell < 48; ++cell) {
    const int x = (cell % 8) * 16, y = 16 + (cell / 8) * 13;
    const int oneD = irnd(4) == 0;
    const GLenum target = oneD ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    const int textured = irnd(4) != 0, fogged = irnd(2);
    const int what = irnd(3);
    GLfloat c[4];
    int size, level;
    glBindTexture(target, tex[cell]);
    for (size = 8, level = 0; size >= 1; size /= 2, ++level) {
      for (i = 0; i < 8 * 8 * 4; ++i) texels[i] = (GLubyte)(next() >> 24);
      if (oneD) {
        glTexImage1D(target, level, formats[cell % 6], size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
      } else {
        glTexImage2D(target, level, formats[cell % 6], size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     texels);
      }
    }
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)filters[irnd(4)]);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)filters[irnd(2)]);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)wraps[irnd(3)]);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)wraps[irnd(3)]);
    for (i = 0; i < 4; ++i) c[i] = rnd(0.0f, 1.0f);
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, c);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)envs[irnd(5)]);
    for (i = 0; i < 4; ++i) c[i] = rnd(0.0f, 1.0f);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
    glTexCoord4f(rnd(-1.5f, 1.5f), rnd(-1.5f, 1.5f), rnd(-1.0f, 1.0f),
                 irnd(3) ? 1.0f : rnd(0.5f, 2.0f));
    glColor4f(rnd(0.0f, 1.0f), rnd(0.0f, 1.0f), rnd(0.0f, 1.0f), rnd(0.0f, 1.0f));
    glFogi(GL_FOG_MODE, (GLint)fogModes[irnd(3)]);
    glFogf(GL_FOG_DENSITY, rnd(0.0f, 2.0f));
    glFogf(GL_FOG_START, rnd(-2.0f, 0.5f));
    glFogf(GL_FOG_END, rnd(0.6f, 3.0f));
    for (i = 0; i < 4; ++i) c[i] = rnd(0.0f, 1.0f);
    glFogfv(GL_FOG_COLOR, c);
    if (textured) glEnable(target);
    if (fogged) glEnable(GL_FOG);
    /* The raster position at the eye's origin (distance 0), moved to the cell in the window. */
    glRasterPos3f(0.0f, 0.0f, 0.0f);
    glBitmap(0, 0, 0.0f, 0.0f, (float)(x - 64) + 0.25f, (float)(y - 48) + 0.25f, NULL);
    for (i = 0; i < (int)sizeof image; ++i) image[i] = (GLubyte)(next() >> 24);
    if (what == 0) {
      glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, image);
    } else if (what == 1) {
      glBitmap(12, 12, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    } else if (!textured) {
      /* (Textured, Mesa 22.3's glCopyPixels draws what GL does not say: docs/gl.md.) */
      glCopyPixels(irnd(100), irnd(4), 12, 12, GL_COLOR);
    }
    glDisable(target);
    glDisable(GL_FOG);
  }
  glDeleteTextures(48, tex);
  expectError("end", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 96, draw);
}
