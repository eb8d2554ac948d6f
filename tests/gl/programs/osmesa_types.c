/* OSMesa's colour buffer types against Mesa (issue 28; what Mesa's osdemo16 and osdemo32 do):
 * every format x type pair OSMesaMakeCurrent may be given — accepted or refused —, and for the
 * GL_UNSIGNED_SHORT and GL_FLOAT buffers a smooth triangle over a clear, read from the caller's
 * buffer (channels in R, G, B, A order for every 4-channel format, as gallium's OSMesa lays them
 * out), narrowed to 8-bit levels and shown as one tile of the picture each (not OSMESA_RGB's,
 * which Mesa leaves garbled); OSMESA_COLOR_INDEX
 * created but never made current; OSMesaGetIntegerv and OSMesaPixelStore with an unknown name
 * or a negative row length (no GL error in Mesa). liblightlab-gl renders at 8 bits per channel
 * and widens (k·257, k/255): each channel within one level of Mesa's 16-bit and float
 * rendering; GL_RED_BITS is recorded, not compared (16 and 32 in Mesa, 8 here). */
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

#define TILE 16

static void scene(void) {
  glClearColor(0.3f, 0.6f, 0.1f, 0.7f);
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLES);
  glColor4f(1.0f, 0.2f, 0.1f, 1.0f);
  glVertex2f(-0.9f, -0.9f);
  glColor4f(0.1f, 0.9f, 0.3f, 0.5f);
  glVertex2f(0.9f, -0.7f);
  glColor4f(0.2f, 0.3f, 0.8f, 0.25f);
  glVertex2f(-0.2f, 0.9f);
  glEnd();
  glFinish();
}

static GLubyte level(const void* buffer, GLenum type, int index) {
  if (type == GL_UNSIGNED_SHORT) {
    unsigned v = ((const GLushort*)buffer)[index];
    return (GLubyte)((v + 128u) / 257u);
  } else {
    float v = ((const GLfloat*)buffer)[index];
    v = v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v;
    return (GLubyte)floorf(v * 255.0f + 0.5f);
  }
}

static void draw(void) {
  static const GLenum formats[6] = {OSMESA_RGBA, OSMESA_BGRA,    OSMESA_ARGB,
                                    OSMESA_RGB,  OSMESA_RGB_565, OSMESA_BGR};
  static const GLenum types[5] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT,
                                  GL_UNSIGNED_SHORT_5_6_5, GL_INT};
  static GLubyte tiles[6][TILE * TILE * 4];
  OSMesaContext harness = OSMesaGetCurrentContext();
  GLint hw, hh, hf;
  void* hbuf;
  char label[96];
  int f, t, ntiles = 0, k;
  OSMesaGetColorBuffer(harness, &hw, &hh, &hf, &hbuf);
  for (f = 0; f < 6; ++f) {
    OSMesaContext c = OSMesaCreateContextExt(formats[f], 0, 0, 0, NULL);
    snprintf(label, sizeof label, "OSMesaCreateContextExt(0x%x)", formats[f]);
    logText(label, c != NULL ? "a context" : "NULL");
    if (c == NULL) continue;
    for (t = 0; t < 5; ++t) {
      static float buffer[TILE * TILE * 4];
      GLboolean ok;
      memset(buffer, 0, sizeof buffer);
      ok = OSMesaMakeCurrent(c, buffer, types[t], TILE, TILE);
      snprintf(label, sizeof label, "OSMesaMakeCurrent(0x%x, type 0x%x)", formats[f], types[t]);
      if (formats[f] == OSMESA_BGR) { /* Mesa refuses it with every type; here GL_UNSIGNED_BYTE */
        logInfo(label, ok ? "GL_TRUE" : "GL_FALSE");
        continue;
      }
      logText(label, ok ? "GL_TRUE" : "GL_FALSE");
      if (!ok) continue;
      {
        GLint v;
        char text[32];
        OSMesaGetIntegerv(OSMESA_TYPE, &v);
        logInts("  OSMESA_TYPE", 1, &v);
        glGetIntegerv(GL_RED_BITS, &v);
        snprintf(text, sizeof text, "%d", (int)v);
        logInfo("  GL_RED_BITS", text);
      }
      /* Mesa's OSMESA_RGB buffers come back garbled or empty (tests/gl/README.md): accepted
       * on both sides, not drawn and compared */
      if ((types[t] != GL_UNSIGNED_SHORT && types[t] != GL_FLOAT) || formats[f] == OSMESA_RGB)
        continue;
      scene();
      {
        int p;
        for (p = 0; p < TILE * TILE * 4; ++p) tiles[ntiles][p] = level(buffer, types[t], p);
      }
      ++ntiles;
      logError("  errors");
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
  }
  {
    OSMesaContext ci = OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 16, 0, 0, NULL);
    GLubyte buffer[64];
    logText("OSMesaCreateContextExt(OSMESA_COLOR_INDEX)", ci != NULL ? "a context" : "NULL");
    if (ci != NULL) {
      logText("  OSMesaMakeCurrent(GL_UNSIGNED_BYTE)",
              OSMesaMakeCurrent(ci, buffer, GL_UNSIGNED_BYTE, 4, 4) ? "GL_TRUE" : "GL_FALSE");
      OSMesaDestroyContext(ci);
    }
  }
  /* back to the harness's context: the tiles side by side, bottom row first */
  OSMesaMakeCurrent(harness, hbuf, GL_UNSIGNED_BYTE, hw, hh);
  {
    GLint v = -7;
    OSMesaGetIntegerv(0x1234, &v);
    logInts("OSMesaGetIntegerv(unknown) leaves", 1, &v);
    logError("OSMesaGetIntegerv(unknown)");
    OSMesaPixelStore(0x1234, 1);
    logError("OSMesaPixelStore(unknown)");
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
    logError("OSMesaPixelStore(OSMESA_ROW_LENGTH, -1)");
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    logInts("  OSMESA_ROW_LENGTH", 1, &v);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
    OSMesaPixelStore(OSMESA_Y_UP, 5);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    logInts("OSMesaPixelStore(OSMESA_Y_UP, 5) reads", 1, &v);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);
    logInts("OSMESA_MAX_WIDTH", 1, &v);
  }
  logInts("tiles", 1, &ntiles);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (k = 0; k < ntiles; ++k) {
    glRasterPos2f(-1.0f + 2.0f * (float)((k % 3) * TILE) / (float)hw,
                  -1.0f + 2.0f * (float)((k / 3) * TILE) / (float)hh);
    glDrawPixels(TILE, TILE, GL_RGBA, GL_UNSIGNED_BYTE, tiles[k]);
  }
  logError("tiles drawn");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 3 * TILE, 2 * TILE, draw);
}
