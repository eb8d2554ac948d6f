/* glReadPixels in every format (RGBA, RGB, BGRA, BGR, LUMINANCE, LUMINANCE_ALPHA, ALPHA, RED,
 * GREEN, BLUE, DEPTH_COMPONENT) and type (UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT, SHORT,
 * UNSIGNED_INT, INT, FLOAT), under random pack modes (ALIGNMENT, ROW_LENGTH, SKIP_ROWS,
 * SKIP_PIXELS, SWAP_BYTES) and pixel transfer, of a random picture: every byte of the client
 * buffer logged (what the modes skip stays as it was), integer types exactly, FLOAT as floats
 * (swapped back). Integers as Mesa converts from its 8-bit buffer: bit replication up, rounding
 * division down; after pixel transfer through floats, rounded half to even. */
#include <stdio.h>
#include <string.h>

#include "harness.h"

static unsigned seed = 2024u;
static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed;
}
static int irnd(int n) {
  return (int)((next() >> 8) % (unsigned)n);
}

static const GLenum kFormats[] = {GL_RGBA,      GL_RGB,   GL_BGRA,  GL_BGR,
                                  GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA,
                                  GL_RED,       GL_GREEN, GL_BLUE,  GL_DEPTH_COMPONENT};
static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                GL_UNSIGNED_INT,  GL_INT,  GL_FLOAT};
static const int kSizes[] = {1, 1, 2, 2, 4, 4, 4};

static void draw(void) {
  static GLubyte picture[32 * 32 * 4];
  static unsigned char out[4096];
  int n, k;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (k = 0; k < (int)sizeof picture; ++k) picture[k] = (GLubyte)(next() >> 24);
  glRasterPos2f(-1.0f, -1.0f);
  glDrawPixels(32, 32, GL_RGBA, GL_UNSIGNED_BYTE, picture);
  /* A depth ramp to read. */
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_QUADS);
  glVertex3f(-1.0f, -1.0f, -0.9f);
  glVertex3f(1.0f, -1.0f, 0.7f);
  glVertex3f(1.0f, 1.0f, 0.9f);
  glVertex3f(-1.0f, 1.0f, -0.3f);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  for (n = 0; n < 154; ++n) {
    const int f = n % 11, t = (n / 11) % 7;
    const int width = 1 + irnd(4), height = 1 + irnd(3);
    const int rowLength = irnd(3) == 0 ? width + irnd(3) : 0;
    char label[80];
    int swap;
    int count, at;
    glPixelStorei(GL_PACK_ALIGNMENT, 1 << irnd(4));
    glPixelStorei(GL_PACK_ROW_LENGTH, rowLength);
    glPixelStorei(GL_PACK_SKIP_ROWS, irnd(2));
    glPixelStorei(GL_PACK_SKIP_PIXELS, irnd(3));
    swap = irnd(2);
    glPixelStorei(GL_PACK_SWAP_BYTES, swap);
    if (irnd(4) == 0 && f != 10) {
      glPixelTransferf(GL_GREEN_SCALE, 0.5f);
      glPixelTransferf(GL_ALPHA_BIAS, 0.25f);
    } else {
      glPixelTransferf(GL_GREEN_SCALE, 1.0f);
      glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    }
    memset(out, 0xAB, sizeof out);
    glReadPixels(irnd(28), irnd(29), width, height, kFormats[f], kTypes[t], out);
    /* The buffer's first bytes: the modes' layout covers at most 3 skipped rows of 8 pixels of
     * 4 components of 4 bytes. */
    count = 4 * 8 * 4 * 6;
    sprintf(label, "%d format 0x%04x type 0x%04x", n, (unsigned)kFormats[f], (unsigned)kTypes[t]);
    for (at = 0; at < count; at += 16 * kSizes[t]) {
      GLint ints[16];
      GLfloat floats[16];
      int c;
      for (c = 0; c < 16; ++c) {
        const unsigned char* p = out + at + c * kSizes[t];
        if (kTypes[t] == GL_FLOAT) {
          /* Swapped back (a float's bytes reversed are no float to compare within 1e-5). */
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
      } else {
        logInts(at == 0 ? label : "  ", 16, ints);
      }
    }
  }
  logError("no error");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 32, 32, draw);
}
