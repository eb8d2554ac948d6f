/* liblightlab-gl from an installed lightlab, as a C program written for OSMesa is built against
 * it: GL/gl.h and GL/osmesa.h from the system, "lightlab/gl/glext_lightlab.h" from the install.
 * A lit quad fills a 16x16 buffer, first Gouraud then per-pixel (GL_PHONG_LIGHTLAB); its normal
 * faces light 0 (GL's defaults, enabled) on GL's default material, so every pixel is
 * 0.2*0.2 + 0.8*1 = 0.84 in r, g and b: 214 in 8 bits (0.84*255 = 214.2). Exit 0 when the
 * centre pixel is that in both and no GL error is pending. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>

#include "lightlab/gl/glext_lightlab.h"

enum { kSize = 16 };

static int drawAndCheck(const GLubyte* pixels, GLenum shadeModel, const char* name) {
  const GLubyte* p = pixels + 4 * ((kSize / 2) * kSize + kSize / 2);
  GLenum error;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glShadeModel(shadeModel);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(-1.0f, -1.0f, 0.0f);
  glVertex3f(1.0f, -1.0f, 0.0f);
  glVertex3f(1.0f, 1.0f, 0.0f);
  glVertex3f(-1.0f, 1.0f, 0.0f);
  glEnd();
  glFinish();
  error = glGetError();
  if (error != GL_NO_ERROR) {
    fprintf(stderr, "gl_pixel: %s: GL error 0x%04x\n", name, (unsigned)error);
    return 0;
  }
  if (p[0] != 214 || p[1] != 214 || p[2] != 214 || p[3] != 255) {
    fprintf(stderr, "gl_pixel: %s: centre pixel %d %d %d %d, expected 214 214 214 255\n", name,
            p[0], p[1], p[2], p[3]);
    return 0;
  }
  printf("gl_pixel: %s: centre pixel 214 214 214 255\n", name);
  return 1;
}

int main(void) {
  static GLubyte pixels[kSize * kSize * 4];
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  int ok;
  if (context == NULL || !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, kSize, kSize)) {
    fprintf(stderr, "gl_pixel: cannot create an OSMesa context\n");
    return 1;
  }
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  ok = drawAndCheck(pixels, GL_SMOOTH, "GL_SMOOTH") &&
       drawAndCheck(pixels, GL_PHONG_LIGHTLAB, "GL_PHONG_LIGHTLAB");
  OSMesaDestroyContext(context);
  return ok ? 0 : 1;
}
