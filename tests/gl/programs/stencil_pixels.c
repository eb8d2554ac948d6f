/* GL_STENCIL_INDEX pixels against Mesa on random state (an 8-bit stencil buffer): 60 stencil
 * images of every type but GL_BITMAP (UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT,
 * INT, FLOAT; Mesa 22.3 has no GL_BITMAP stencil draw: it prints an error per pixel) drawn with
 * glDrawPixels at random raster positions, zooms (1, 2, -1, 3), stencil write masks and scissor
 * boxes, with glCopyPixels(GL_STENCIL) of random rectangles among them; the stencil buffer read
 * back with glReadPixels in every type, without and with a random GL_INDEX_SHIFT,
 * GL_INDEX_OFFSET and GL_MAP_STENCIL (a random S_TO_S map; Mesa applies them on its 8-bit
 * values, each step wrapping), and logged; and shown in the picture through the stencil test
 * (eight passes, one bit each). Draws and copies run without index transfer: Mesa 22.3 ignores
 * it there (GL applies it; docs/gl.md). 32-bit indices stay below 2^24. Logged values exactly;
 * the picture within 1 level, 99.9 % exact. */
#include <stdio.h>
#include <string.h>

#include "harness.h"

static unsigned seed = 5150u;
static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed;
}
static int irnd(int n) {
  return (int)((next() >> 8) % (unsigned)n);
}

static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                GL_UNSIGNED_INT,  GL_INT,  GL_FLOAT};

static void randomTransfer(void) {
  GLfloat map[64];
  const int size = 1 << irnd(7);
  int i;
  for (i = 0; i < size; ++i) map[i] = (GLfloat)irnd(256);
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, size, map);
  glPixelTransferi(GL_MAP_STENCIL, irnd(3) == 0);
  glPixelTransferi(GL_INDEX_SHIFT, irnd(3) ? 0 : irnd(7) - 3);
  glPixelTransferi(GL_INDEX_OFFSET, irnd(2) ? 0 : irnd(300) - 100);
}

static void noTransfer(void) {
  glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
}

static void logStencil(const char* what) {
  static GLubyte s[64 * 64];
  char label[64];
  int j, i;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, 64, 64, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  for (j = 0; j < 64; j += 2) {
    GLint row[32];
    for (i = 0; i < 32; ++i) row[i] = s[j * 64 + i * 2];
    sprintf(label, "%s row %d", what, j);
    logInts(label, 32, row);
  }
}

static void draw(void) {
  static unsigned char image[24 * 24 * 4];
  int n, i;
  char label[64];
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearStencil(0x5a);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (n = 0; n < 60; ++n) {
    const int t = irnd(7);
    const int w = 1 + irnd(20), h = 1 + irnd(20);
    glStencilMask(n % 3 == 0 ? (GLuint)(next() >> 24) : 0xffu);
    glPixelZoom((float)(n % 7 == 3 ? 2 : n % 7 == 5 ? -1 : n % 7 == 6 ? 3 : 1), 1.0f);
    if (n % 4 == 1) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(irnd(32), irnd(32), 8 + irnd(32), 8 + irnd(32));
    }
    if (n % 5 == 4) {
      glRasterPos2f((float)irnd(56) + 0.5f, (float)irnd(56) + 0.5f);
      glCopyPixels(irnd(65 - w), irnd(65 - h), w, h, GL_STENCIL); /* from inside */
      sprintf(label, "%d copy", n);
    } else {
      for (i = 0; i < (int)sizeof image; ++i) image[i] = (unsigned char)(next() >> 24);
      if (kTypes[t] == GL_FLOAT) {
        for (i = 0; i < w * h; ++i) ((GLfloat*)image)[i] = (GLfloat)irnd(600) - 100.0f;
      }
      if (kTypes[t] == GL_UNSIGNED_INT || kTypes[t] == GL_INT) {
        for (i = 0; i < w * h; ++i) {
          ((GLint*)image)[i] = irnd(1 << 24) - (kTypes[t] == GL_INT ? 1 << 23 : 0);
        }
      }
      glRasterPos2f((float)irnd(56) + 0.5f, (float)irnd(56) + 0.5f);
      glDrawPixels(w, h, GL_STENCIL_INDEX, kTypes[t], image);
      sprintf(label, "%d draw type 0x%04x", n, (unsigned)kTypes[t]);
    }
    glDisable(GL_SCISSOR_TEST);
    logError(label);
  }
  glStencilMask(0xffu);
  glPixelZoom(1.0f, 1.0f);
  logStencil("stencil");

  /* Read back in every type, under a random transfer. */
  for (n = 0; n < 16; ++n) {
    static unsigned char out[16 * 4];
    const int t = n % 7;
    GLint v[16];
    if (n >= 7) randomTransfer();
    memset(out, 0, sizeof out);
    glReadPixels(irnd(48), irnd(64), 16, 1, GL_STENCIL_INDEX, kTypes[t], out);
    for (i = 0; i < 16; ++i) {
      switch (kTypes[t]) {
        case GL_UNSIGNED_BYTE:
          v[i] = out[i];
          break;
        case GL_BYTE:
          v[i] = (signed char)out[i];
          break;
        case GL_UNSIGNED_SHORT:
          v[i] = ((GLushort*)out)[i];
          break;
        case GL_SHORT:
          v[i] = ((GLshort*)out)[i];
          break;
        case GL_UNSIGNED_INT:
          v[i] = (GLint)((GLuint*)out)[i];
          break;
        case GL_INT:
          v[i] = ((GLint*)out)[i];
          break;
        default:
          v[i] = (GLint)((GLfloat*)out)[i];
          break;
      }
    }
    sprintf(label, "read %d type 0x%04x", n, (unsigned)kTypes[t]);
    logInts(label, 16, v);
  }
  noTransfer();

  /* The stencil buffer as the stencil test sees it: bit k adds 2^k/255 to red, green or blue. */
  glEnable(GL_STENCIL_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  for (i = 0; i < 8; ++i) {
    const float c = (float)(1 << (i % 3 == 0 ? i / 3 * 2 + 1 : i)) / 255.0f * 2.0f;
    glStencilFunc(GL_EQUAL, 1 << i, 1u << i);
    glColor3f(i % 3 == 0 ? c : 0.0f, i % 3 == 1 ? c : 0.0f, i % 3 == 2 ? c : 0.0f);
    glRecti(0, 0, 64, 64);
  }
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  logError("end");
}

int main(int argc, char** argv) {
  harnessStencilBits = 8;
  return harnessRun(argc, argv, 64, 64, draw);
}
