/* glGetTexImage against Mesa on random state: 140 random 1D and 2D textures (1 to 5 texels a
 * side, every base internal format, some levels of a mipmap chain), each read back in one of
 * the formats (RGBA, RGB, BGRA, BGR, LUMINANCE, LUMINANCE_ALPHA, ALPHA, RED, GREEN, BLUE) and
 * types (UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT, INT, FLOAT) under random pack
 * modes (ALIGNMENT, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, SWAP_BYTES) and a pixel transfer that
 * glGetTexImage must ignore: the first bytes of the client buffer logged (what the modes skip
 * stays as it was), integer types exactly (but luminance as GL_UNSIGNED_INT, which Mesa 22.3
 * converts wrongly: logged only), FLOAT as floats (swapped back). Then the errors Mesa
 * gives (target, level, format, type, depth and stencil formats, inside Begin/End) and the calls
 * that write nothing (an undefined level, GL_COLOR_INDEX's error only). */
#include <stdio.h>
#include <string.h>

#include "harness.h"

static unsigned seed = 4242u;
static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed;
}
static int irnd(int n) {
  return (int)((next() >> 8) % (unsigned)n);
}

static const GLenum kFormats[] = {
    GL_RGBA,  GL_RGB, GL_BGRA,  GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
    GL_ALPHA, GL_RED, GL_GREEN, GL_BLUE};
static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                GL_UNSIGNED_INT,  GL_INT,  GL_FLOAT};
static const int kSizes[] = {1, 1, 2, 2, 4, 4, 4};
static const GLint kInternal[] = {
    GL_RGBA,  GL_RGB,  GL_LUMINANCE,  GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY,
    GL_RGBA8, GL_RGB8, GL_LUMINANCE8, GL_ALPHA8,          1,        2,
    3,        4};

static unsigned char out[8192];

/* Mesa 22.3 reads luminance as GL_UNSIGNED_INT wrongly (its 8- to 32-bit extension shifts by a
 * negative count, or goes through floats: 0x00E8E6E6 for 230): logged, not compared. */
static int compared = 1;

static void logBuffer(const char* label, int t, int swap) {
  const int count = 4 * 8 * 4 * 8;
  int at;
  for (at = 0; at < count; at += 16 * kSizes[t]) {
    GLint ints[16];
    GLfloat floats[16];
    int c;
    for (c = 0; c < 16; ++c) {
      const unsigned char* p = out + at + c * kSizes[t];
      if (kTypes[t] == GL_FLOAT) {
        unsigned char b[4];
        memcpy(b, p, 4);
        if (swap) {
          const unsigned char b0 = b[0], b1 = b[1];
          b[0] = b[3], b[1] = b[2], b[2] = b1, b[3] = b0;
        }
        memcpy(&floats[c], b, 4);
        if (floats[c] != floats[c]) floats[c] = -999.0f;
      } else if (kSizes[t] == 1) {
        ints[c] = p[0];
      } else if (kSizes[t] == 2) {
        ints[c] = p[0] | (p[1] << 8);
      } else {
        ints[c] = (GLint)((unsigned)p[0] | ((unsigned)p[1] << 8) | ((unsigned)p[2] << 16) |
                          ((unsigned)p[3] << 24));
      }
    }
    if (kTypes[t] == GL_FLOAT) {
      logFloats(at == 0 ? label : "  ", 16, floats);
    } else if (compared) {
      logInts(at == 0 ? label : "  ", 16, ints);
    } else {
      logInfoInts(at == 0 ? label : "  ", 16, ints);
    }
  }
}

static void draw(void) {
  static GLubyte texels[8 * 8 * 4];
  GLuint tex[2];
  int n, k;
  glGenTextures(2, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (n = 0; n < 140; ++n) {
    const int f = n % 10, t = (n / 10) % 7;
    const int oneD = irnd(3) == 0;
    const GLenum target = oneD ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    const int width = 1 + irnd(5), height = oneD ? 1 : 1 + irnd(5);
    const int level = irnd(3);
    const GLint internal = kInternal[irnd(14)];
    const int rowLength = irnd(3) == 0 ? width + irnd(3) : 0;
    char label[96];
    int swap;
    for (k = 0; k < (int)sizeof texels; ++k) texels[k] = (GLubyte)(next() >> 24);
    glBindTexture(target, tex[oneD]);
    /* The pixel transfer applies to glTexImage, not to glGetTexImage: off while storing. */
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    if (oneD) {
      glTexImage1D(GL_TEXTURE_1D, level, internal, width, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    } else {
      glTexImage2D(GL_TEXTURE_2D, level, internal, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   texels);
    }
    if (irnd(3) == 0) {
      glPixelTransferf(GL_RED_SCALE, 0.5f);
      glPixelTransferf(GL_ALPHA_BIAS, 0.25f);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1 << irnd(4));
    glPixelStorei(GL_PACK_ROW_LENGTH, rowLength);
    glPixelStorei(GL_PACK_SKIP_ROWS, irnd(2));
    glPixelStorei(GL_PACK_SKIP_PIXELS, irnd(3));
    swap = irnd(2);
    glPixelStorei(GL_PACK_SWAP_BYTES, swap);
    memset(out, 0xAB, sizeof out);
    glGetTexImage(target, level, kFormats[f], kTypes[t], out);
    sprintf(label, "%d %s level %d internal 0x%04x %dx%d format 0x%04x type 0x%04x", n,
            oneD ? "1D" : "2D", level, (unsigned)internal, width, height, (unsigned)kFormats[f],
            (unsigned)kTypes[t]);
    compared = !((kFormats[f] == GL_LUMINANCE || kFormats[f] == GL_LUMINANCE_ALPHA) &&
                 kTypes[t] == GL_UNSIGNED_INT);
    logBuffer(label, t, swap);
    compared = 1;
  }
  logError("no error");
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SWAP_BYTES, 0);

  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  logError("proxy target");
  glGetTexImage(GL_TEXTURE_ENV, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  logError("another target");
  glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, out);
  logError("level -1");
  glGetTexImage(GL_TEXTURE_2D, 0, 0x1234, GL_UNSIGNED_BYTE, out);
  logError("unknown format");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, 0x1234, out);
  logError("unknown type");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_BITMAP, out);
  logError("GL_BITMAP");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out);
  logError("depth of a colour texture");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
  logError("stencil of a colour texture");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out);
  logError("colour index");
  memset(out, 0xAB, 16);
  glGetTexImage(GL_TEXTURE_2D, 5, GL_RGBA, GL_UNSIGNED_BYTE, out);
  logError("undefined level");
  logBuffer("undefined level leaves the buffer", 0, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logError("null pointer");
  glBegin(GL_POINTS);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  glEnd();
  logError("inside Begin/End");
  /* Compiled into a list it still runs at once (a query). */
  glNewList(1, GL_COMPILE);
  memset(out, 0xAB, 16);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  glEndList();
  logBuffer("inside a list being compiled", 0, 0);
  glDeleteTextures(2, tex);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
