/* glPixelMap and the pixel transfer's maps against Mesa on random state. The ten tables get
 * random sizes (powers of two for the I_TO_* and S_TO_S ones, any size in [1, 256] for the
 * colour ones) and values through glPixelMapfv, glPixelMapuiv and glPixelMapusv (colour values
 * beyond [0, 1] too: stored clamped); each is logged through glGetPixelMapfv (the colour ones
 * through uiv and usv too) with GL_PIXEL_MAP_*_SIZE and GL_MAX_PIXEL_MAP_TABLE. Then 48 cells
 * drawn under random scale and bias: RGBA images (glDrawPixels), colour-index images of every
 * unsigned type and GL_BITMAP (through the I_TO_* maps whatever GL_MAP_COLOR says),
 * glCopyPixels, glTexImage2D of both under GL_MAP_COLOR and random GL_INDEX_SHIFT/OFFSET (the
 * texture drawn and read back with glGetTexImage), and glReadPixels of the picture under the
 * maps. Where Mesa 22.3 departs from GL (GL_MAP_COLOR and the index shift and offset in
 * glDrawPixels and glCopyPixels: docs/gl.md) the cells run without;
 * the errors last (sizes, non-powers of two, unknown maps). Images within 1 level, 99.9 %
 * exact; logged values exactly. */
#include <stdio.h>
#include <string.h>

#include "harness.h"

static unsigned seed = 9090u;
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

static void randomMaps(int round) {
  static GLfloat f[256];
  static GLuint ui[256];
  static GLushort us[256];
  GLenum map;
  for (map = GL_PIXEL_MAP_I_TO_I; map <= GL_PIXEL_MAP_A_TO_A; ++map) {
    const int index = map <= GL_PIXEL_MAP_I_TO_A;
    /* (The I_TO_* tables at least 2 long: a GL_BITMAP image's index 1 in a table of one entry
       is entry 0 in GL and a stale entry in Mesa 22.3.) */
    const int size = map >= GL_PIXEL_MAP_I_TO_R && map <= GL_PIXEL_MAP_I_TO_A ? 2 << irnd(4)
                     : index                                                  ? 1 << irnd(9)
                             : 1 + irnd(round == 0 ? 256 : 12);
    const int form = irnd(3);
    int i;
    for (i = 0; i < size; ++i) {
      if (map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S) {
        f[i] = (GLfloat)irnd(300) + (irnd(2) ? 0.25f : 0.0f);
        ui[i] = (GLuint)irnd(300);
        us[i] = (GLushort)irnd(300);
      } else {
        f[i] = rnd(-0.2f, 1.2f);
        ui[i] = next();
        us[i] = (GLushort)(next() >> 16);
      }
    }
    if (form == 0) glPixelMapfv(map, size, f);
    if (form == 1) glPixelMapuiv(map, size, ui);
    if (form == 2) glPixelMapusv(map, size, us);
  }
}

static void logMaps(const char* when) {
  static GLfloat f[256];
  static GLuint ui[256];
  static GLushort us[256];
  GLenum map;
  char label[96];
  for (map = GL_PIXEL_MAP_I_TO_I; map <= GL_PIXEL_MAP_A_TO_A; ++map) {
    GLint size = 0, i;
    glGetIntegerv(GL_PIXEL_MAP_I_TO_I_SIZE + (map - GL_PIXEL_MAP_I_TO_I), &size);
    sprintf(label, "%s map 0x%04x size", when, (unsigned)map);
    logInts(label, 1, &size);
    glGetPixelMapfv(map, f);
    for (i = 0; i < size; i += 16) {
      sprintf(label, "%s map 0x%04x fv [%d]", when, (unsigned)map, (int)i);
      logFloats(label, size - i < 16 ? size - i : 16, f + i);
    }
    if (map >= GL_PIXEL_MAP_I_TO_R) {
      GLint v[16];
      glGetPixelMapuiv(map, ui);
      glGetPixelMapusv(map, us);
      for (i = 0; i < size && i < 16; ++i) v[i] = (GLint)(ui[i] >> 1);
      sprintf(label, "%s map 0x%04x uiv/2", when, (unsigned)map);
      logInts(label, size < 16 ? size : 16, v);
      for (i = 0; i < size && i < 16; ++i) v[i] = us[i];
      sprintf(label, "%s map 0x%04x usv", when, (unsigned)map);
      logInts(label, size < 16 ? size : 16, v);
    }
  }
}

static void rasterAt(int x, int y) {
  glRasterPos2f((float)x + 0.25f, (float)y + 0.25f);
}

static void draw(void) {
  static unsigned char image[16 * 16 * 4 * 4];
  static GLubyte back[8 * 8 * 4];
  GLint v;
  int cell, i;
  GLuint tex;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 96.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glClearColor(0.2f, 0.3f, 0.4f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &v);
  logInts("GL_MAX_PIXEL_MAP_TABLE", 1, &v);
  logMaps("initial");
  randomMaps(0);
  logMaps("random");
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  for (cell = 0; cell < 48; ++cell) {
    const int x = (cell % 8) * 16, y = (cell / 8) * 16;
    const int kind = cell % 6;
    const int w = 1 + irnd(12), h = 1 + irnd(12);
    char label[64];
    randomMaps(1);
    /* GL_MAP_COLOR in glDrawPixels and glCopyPixels: Mesa 22.3 departs from GL there (it maps R
       and G through a 256 x 256 lookup texture at floor(x·size/256) and not B and A as GL says;
       docs/gl.md): those cells draw without; glTexImage2D and glReadPixels map as GL says. */
    glPixelTransferi(GL_MAP_COLOR, kind >= 4 && irnd(4) != 0);
    glPixelTransferf(GL_RED_SCALE, irnd(2) ? 1.0f : rnd(0.0f, 1.5f));
    glPixelTransferf(GL_GREEN_BIAS, irnd(2) ? 0.0f : rnd(-0.3f, 0.3f));
    glPixelTransferf(GL_ALPHA_SCALE, irnd(2) ? 1.0f : rnd(0.5f, 1.5f));
    /* (Mesa 22.3's glDrawPixels ignores the index shift and offset: GL_COLOR_INDEX images are
       drawn without; glTexImage2D's take them.) */
    glPixelTransferi(GL_INDEX_SHIFT, kind == 1 || kind == 2 || irnd(3) ? 0 : irnd(5) - 2);
    glPixelTransferi(GL_INDEX_OFFSET, kind == 1 || kind == 2 || irnd(2) ? 0 : irnd(40) - 8);
    for (i = 0; i < (int)sizeof image; ++i) image[i] = (unsigned char)(next() >> 24);
    switch (kind) {
      case 0: /* RGBA bytes */
        rasterAt(x, y);
        glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, image);
        break;
      case 1: { /* colour indices of an unsigned type */
        static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT,
                                       GL_FLOAT};
        const GLenum t = types[irnd(4)];
        for (i = 0; i < w * h; ++i) {
          const unsigned index = (unsigned)irnd(70);
          if (t == GL_UNSIGNED_BYTE) image[i] = (unsigned char)index;
          if (t == GL_UNSIGNED_SHORT) ((GLushort*)image)[i] = (GLushort)index;
          if (t == GL_UNSIGNED_INT) ((GLuint*)image)[i] = index;
          if (t == GL_FLOAT) ((GLfloat*)image)[i] = (GLfloat)index;
        }
        rasterAt(x, y);
        glDrawPixels(w, h, GL_COLOR_INDEX, t, image);
        break;
      }
      case 2: /* a bitmap of colour indices 0 and 1, 8 wide (Mesa 22.3 runs a GL_BITMAP colour-index
                 image's rows together bit after bit, where GL starts each on a byte) */
        rasterAt(x, y);
        glDrawPixels(8, h, GL_COLOR_INDEX, GL_BITMAP, image);
        break;
      case 3: /* a copy of the cell two to the left */
        rasterAt(x, y);
        glCopyPixels(x >= 32 ? x - 32 : x + 32, y, 12, 12, GL_COLOR);
        break;
      case 4:
      case 5: { /* a texture of RGBA bytes or colour indices, drawn and read back */
        if (kind == 4) {
          glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
        } else {
          for (i = 0; i < 64; ++i) image[i] = (unsigned char)irnd(70);
          glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, image);
        }
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        for (i = 0; i < 64 * 4; i += 16) {
          GLint row[16];
          int k;
          for (k = 0; k < 16; ++k) row[k] = back[i + k];
          sprintf(label, "cell %d texture [%d]", cell, i);
          logInts(label, 16, row);
        }
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_QUADS);
        glTexCoord2f(0.0f, 0.0f);
        glVertex2f((float)x, (float)y);
        glTexCoord2f(1.0f, 0.0f);
        glVertex2f((float)x + 16.0f, (float)y);
        glTexCoord2f(1.0f, 1.0f);
        glVertex2f((float)x + 16.0f, (float)y + 16.0f);
        glTexCoord2f(0.0f, 1.0f);
        glVertex2f((float)x, (float)y + 16.0f);
        glEnd();
        glDisable(GL_TEXTURE_2D);
        break;
      }
    }
    sprintf(label, "cell %d kind %d", cell, kind);
    logError(label);
  }
  /* glReadPixels under the maps: the first rows as bytes and as floats. */
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelTransferf(GL_RED_SCALE, 0.75f);
  {
    GLubyte bytes[16 * 4];
    GLfloat floats[16 * 4];
    GLint row[16];
    int k, j;
    for (j = 0; j < 4; ++j) {
      glReadPixels(0, j * 17, 16, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
      glReadPixels(0, j * 17, 16, 1, GL_RGBA, GL_FLOAT, floats);
      for (k = 0; k < 16; ++k) row[k] = bytes[k];
      logInts("read bytes", 16, row);
      logFloats("read floats", 16, floats);
    }
  }
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  /* Compiled into a list, glPixelMap keeps its values. */
  {
    GLfloat a[2] = {0.25f, 0.75f}, got[2];
    glNewList(1, GL_COMPILE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, a);
    glEndList();
    a[0] = a[1] = 0.0f;
    glCallList(1);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, got);
    logFloats("from a list", 2, got);
  }
  {
    GLfloat a[4] = {0.0f, 0.5f, 1.0f, 0.5f};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, a);
    logError("I_TO_R of 3");
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 6, a);
    logError("S_TO_S of 6");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, a);
    logError("R_TO_R of 3");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, a);
    logError("size 0");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, a);
    logError("size 257");
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, -1, a);
    logError("size -1");
    glPixelMapfv(GL_COLOR_INDEX, 2, a);
    logError("unknown map");
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I_SIZE, a);
    logError("get an unknown map");
    glBegin(GL_POINTS);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, a);
    glEnd();
    logError("get inside Begin/End");
  }
  glDeleteTextures(1, &tex);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 96, draw);
}
