/* glDrawPixels on random state (GL 2.1 §3.6): 160 small images, each of a random format
 * (RGBA, RGB, LUMINANCE, LUMINANCE_ALPHA, ALPHA, RED, GREEN, BLUE, BGR, BGRA) and type
 * (UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT, INT, FLOAT), under random unpack
 * modes (ALIGNMENT, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, SWAP_BYTES), pixel zoom (1, -1, 2, -2,
 * 3, -3) and pixel transfer scale and bias, at random raster positions, with the scissor
 * test and colour masks at times; then GL_DEPTH_COMPONENT images read back as depth, and the
 * errors. Compared as images (1 level, 99.9 % exact). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

static unsigned seed = 777u;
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

static const GLenum kFormats[] = {GL_RGBA, GL_RGB,   GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA,
                                  GL_RED,  GL_GREEN, GL_BLUE,      GL_BGR,             GL_BGRA};
static const int kComponents[] = {4, 3, 1, 2, 1, 1, 1, 1, 3, 4};
static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                GL_UNSIGNED_INT,  GL_INT,  GL_FLOAT};
static const int kSizes[] = {1, 1, 2, 2, 4, 4, 4};
/* Whole zoom factors: under a fractional one (0.5) a fragment's centre can fall exactly on the
 * edge between two source pixels, and Mesa's texture sampling picks one by rounding. */
static const float kZooms[] = {1.0f, 1.0f, 1.0f, -1.0f, 2.0f, -2.0f, 3.0f, -3.0f};

/* A random component of type t, in the range that shows: integers anywhere in their range,
 * floats in [-0.25, 1.25] (their bytes reversed under swap: SWAP_BYTES then gives them back). */
static void randomComponent(GLenum t, int swap, unsigned char* p) {
  const unsigned v = next();
  switch (t) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
      p[0] = (unsigned char)(v >> 24);
      break;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT: {
      const unsigned short s = (unsigned short)(v >> 16);
      memcpy(p, &s, 2);
      break;
    }
    case GL_UNSIGNED_INT:
    case GL_INT:
      memcpy(p, &v, 4);
      break;
    default: {
      const float f = rnd(-0.25f, 1.25f);
      unsigned char b[4];
      memcpy(b, &f, 4);
      if (swap) {
        p[0] = b[3], p[1] = b[2], p[2] = b[1], p[3] = b[0];
      } else {
        memcpy(p, b, 4);
      }
      break;
    }
  }
}

static void draw(void) {
  static unsigned char buffer[64 * 64 * 16];
  int n;
  GLfloat depth[8];
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (n = 0; n < 160; ++n) {
    const int f = irnd(10), t = irnd(7);
    const int width = 1 + irnd(12), height = 1 + irnd(12);
    const int alignment = 1 << irnd(4);
    const int rowLength = irnd(3) == 0 ? width + irnd(5) : 0;
    const int swap = irnd(2);
    /* Mesa 22.3 applies the skips twice under SWAP_BYTES (texstore.c swaps from the first pixel
     * into a scratch image, then skips again within it): swapped images are drawn unskipped. */
    const int skipRows = swap ? 0 : irnd(3), skipPixels = swap ? 0 : irnd(3);
    const float zx = kZooms[irnd(8)], zy = kZooms[irnd(8)];
    int k;
    for (k = 0; k < (int)sizeof buffer; k += kSizes[t]) {
      randomComponent(kTypes[t], swap, buffer + k);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, rowLength);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, skipRows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, skipPixels);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
    glPixelZoom(zx, zy);
    if (irnd(4) == 0) {
      glPixelTransferf(GL_RED_SCALE, rnd(0.0f, 2.0f));
      glPixelTransferf(GL_GREEN_BIAS, rnd(-0.5f, 0.5f));
      glPixelTransferf(GL_ALPHA_SCALE, rnd(0.0f, 1.0f));
    } else {
      glPixelTransferf(GL_RED_SCALE, 1.0f);
      glPixelTransferf(GL_GREEN_BIAS, 0.0f);
      glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
    }
    if (irnd(6) == 0) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(irnd(128), irnd(128), irnd(64), irnd(64));
    } else {
      glDisable(GL_SCISSOR_TEST);
    }
    if (irnd(6) == 0) {
      glColorMask((GLboolean)irnd(2), (GLboolean)irnd(2), (GLboolean)irnd(2), (GLboolean)irnd(2));
    } else {
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    /* Integer raster positions: Mesa rounds the position to the rectangle's origin. */
    glRasterPos2i(8 + irnd(112), 8 + irnd(112));
    glDrawPixels(width, height, kFormats[f], kTypes[t], buffer);
    (void)kComponents;
  }
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
  glPixelZoom(1.0f, 1.0f);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
  /* Depth: written by DEPTH_COMPONENT images (scaled and biased), read back. */
  {
    const GLfloat d[4] = {0.25f, 0.5f, 0.75f, 1.5f};
    const GLushort us[4] = {0, 16384, 32768, 65535};
    const GLuint ui[4] = {0u, 1u << 30, 3u << 30, 0xffffffffu};
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glRasterPos2i(2, 2);
    glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    glRasterPos2i(2, 3);
    glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
    glRasterPos2i(2, 4);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glDisable(GL_DEPTH_TEST);
    for (n = 0; n < 3; ++n) {
      glReadPixels(2, 2 + n, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
      logFloats("depth row", 4, depth);
    }
  }
  /* Errors, in Mesa's order. */
  glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buffer);
  logError("negative width");
  glDrawPixels(1, 1, GL_RGBA, 0x1234, buffer);
  logError("bad type");
  glDrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, buffer);
  logError("bad format");
  glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, buffer);
  logError("GL_BITMAP with RGBA");
  glPixelStorei(GL_UNPACK_ALIGNMENT, 3);
  logError("alignment 3");
  glPixelStorei(GL_UNPACK_ROW_LENGTH, -1);
  logError("row length -1");
  glPixelStorei(0x1234, 1);
  logError("bad pname");
  glPixelTransferf(0x1234, 1.0f);
  logError("bad transfer pname");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 128, draw);
}
