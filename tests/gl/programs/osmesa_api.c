/* OSMesa's context API: OSMesaGetCurrentContext, OSMesaGetColorBuffer / OSMesaGetDepthBuffer
 * of the harness's context; then contexts of each format (OSMESA_RGBA, OSMESA_BGRA,
 * OSMESA_RGB, OSMESA_RGB_565; OSMesaCreateContext and OSMesaCreateContextExt with and without
 * depth) rendering a tiny picture into caller memory, logged byte by byte with rows bottom-up
 * (the default) and top-down (OSMesaPixelStore(OSMESA_Y_UP, 0)); OSMesaGetProcAddress;
 * OSMesaDestroyContext; and back to the harness's context. */
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

#include "harness.h"

#define W 4
#define H 3

/* a picture whose rows and channels are all distinguishable: red bottom row, green top row,
 * blue in the middle of the right half, white elsewhere (exact colours: no rounding) */
static void picture(void) {
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(0.0f, 0.0f);
  glVertex2f(W, 0.0f);
  glVertex2f(W, 1.0f);
  glVertex2f(0.0f, 1.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(0.0f, H - 1.0f);
  glVertex2f(W, H - 1.0f);
  glVertex2f(W, H);
  glVertex2f(0.0f, H);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(W / 2.0f, 1.0f);
  glVertex2f(W, 1.0f);
  glVertex2f(W, 2.0f);
  glVertex2f(W / 2.0f, 2.0f);
  glEnd();
  glFinish();
}

static int compare = 1;

static void logBuffer(const char* label, const unsigned char* bytes, int n) {
  GLint v[64];
  int k;
  for (k = 0; k < n && k < 64; ++k) v[k] = bytes[k];
  if (compare)
    logInts(label, n, v);
  else
    logInfoInts(label, n, v);
}

/* bytes: compared (1) or, for OSMESA_RGB, recorded only (0): Mesa 22.3's gallium OSMesa
 * renders a garbled OSMESA_RGB buffer (e.g. the red bottom row comes out as 255 0 0 255 0 0
 * 0 255 255 0 0 255), where OSMesa's documented layout is 3 bytes R, G, B per pixel. */
static void tryFormat(const char* name, GLenum format, GLenum type, int bytesPerPixel,
                      int depthBits, int useExt, int compareBytes) {
  unsigned char buffer[W * H * 4];
  OSMesaContext c;
  char label[96];
  GLint v[4]; /* GL_VIEWPORT writes four values */
  memset(buffer, 0, sizeof buffer);
  compare = compareBytes;
  c = useExt ? OSMesaCreateContextExt(format, depthBits, 0, 0, NULL)
             : OSMesaCreateContext(format, NULL);
  sprintf(label, "%s created", name);
  logText(label, c != NULL ? "yes" : "no");
  if (c == NULL) return;
  sprintf(label, "%s made current", name);
  logText(label, OSMesaMakeCurrent(c, buffer, type, W, H) ? "yes" : "no");
  logText("  current is it", OSMesaGetCurrentContext() == c ? "yes" : "no");
  glGetIntegerv(GL_VIEWPORT, v);
  logInts("  viewport set by OSMesaMakeCurrent", 4, v);
  picture();
  sprintf(label, "%s bytes, Y up (default)", name);
  logBuffer(label, buffer, W * H * bytesPerPixel);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  picture();
  sprintf(label, "%s bytes, Y down", name);
  logBuffer(label, buffer, W * H * bytesPerPixel);
  OSMesaPixelStore(OSMESA_Y_UP, 1);
  {
    GLint w = 0, h = 0, f = 0;
    void* p = NULL;
    OSMesaGetColorBuffer(c, &w, &h, &f, &p);
    v[0] = w, v[1] = h, v[2] = f;
    logInts("  OSMesaGetColorBuffer width height format", 3, v);
    logText("  OSMesaGetColorBuffer buffer is ours", p == (void*)buffer ? "yes" : "no");
  }
  expectError(name, GL_NO_ERROR);
  OSMesaDestroyContext(c);
}

static void draw(void) {
  OSMesaContext harness = OSMesaGetCurrentContext();
  GLint width = 0, height = 0, format = 0, bytes = 0;
  void* colour = NULL;
  void* depth = NULL;
  GLint v[3];
  logText("current context", harness != NULL ? "non-NULL" : "NULL");
  logText("OSMesaGetColorBuffer",
          OSMesaGetColorBuffer(harness, &width, &height, &format, &colour) ? "yes" : "no");
  v[0] = width, v[1] = height, v[2] = format;
  logInts("  width height format", 3, v);
  logText("OSMesaGetDepthBuffer",
          OSMesaGetDepthBuffer(harness, &width, &height, &bytes, &depth) ? "yes" : "no");
  v[0] = width, v[1] = height, v[2] = bytes;
  logInts("  width height bytesPerValue", 3, v);
  logText("OSMesaGetProcAddress(glBegin)",
          OSMesaGetProcAddress("glBegin") != NULL ? "non-NULL" : "NULL");
  logText("OSMesaGetProcAddress(glLightfv)",
          OSMesaGetProcAddress("glLightfv") != NULL ? "non-NULL" : "NULL");
  logText("OSMesaGetProcAddress(glNoSuchFunction)",
          OSMesaGetProcAddress("glNoSuchFunction") != NULL ? "non-NULL" : "NULL");

  tryFormat("OSMESA_RGBA", OSMESA_RGBA, GL_UNSIGNED_BYTE, 4, 16, 1, 1);
  tryFormat("OSMESA_BGRA", OSMESA_BGRA, GL_UNSIGNED_BYTE, 4, 0, 1, 1);
  tryFormat("OSMESA_RGB", OSMESA_RGB, GL_UNSIGNED_BYTE, 3, 24, 1, 0);
  tryFormat("OSMESA_RGB_565", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2, 16, 1, 1);
  tryFormat("OSMesaCreateContext(OSMESA_RGBA)", OSMESA_RGBA, GL_UNSIGNED_BYTE, 4, 0, 0, 1);

  if (!OSMesaMakeCurrent(harness, colour, GL_UNSIGNED_BYTE, width, height))
    harnessFail("OSMesaMakeCurrent", "could not return to the harness's context");
  glViewport(0, 0, width, height);
  glClearColor(0.0f, 0.5f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectPixel("back in the harness context", 2, 2, 0, 128, 255, 255, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 8, 8, draw);
}
