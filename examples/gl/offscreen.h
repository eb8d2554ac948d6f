/* The examples' window: an OSMesa context of width x height drawn into memory, and the picture
 * written as <dir>/<name>.png when the example is done (dir = argv[1], default "."). With
 * freeglut (the Mesa build, HARNESS_FREEGLUT) glutInit runs first: freeglut's solids refuse to
 * draw without it, and it needs an X display (run under xvfb-run when there is none).
 * Header-only so each example stays one file: include it once, from main's file. */
#ifndef LIGHTLAB_EXAMPLES_GL_OFFSCREEN_H
#define LIGHTLAB_EXAMPLES_GL_OFFSCREEN_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stb_image_write.h>
#include <stdio.h>
#include <stdlib.h>

#include "glut_solids.h"

typedef struct {
  OSMesaContext context;
  GLubyte* pixels;
  int width, height;
  const char* dir;
} Offscreen;

/* Creates the context (RGBA, 24-bit depth) and makes it current; exits on failure. */
static Offscreen offscreenOpen(int argc, char** argv, int width, int height) {
  Offscreen o;
#if defined(HARNESS_FREEGLUT)
  {
    int glutArgc = 1;
    char* glutArgv[2];
    glutArgv[0] = argv[0];
    glutArgv[1] = NULL;
    glutInit(&glutArgc, glutArgv);
  }
#endif
  o.dir = argc > 1 ? argv[1] : ".";
  o.width = width;
  o.height = height;
  o.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  o.pixels = (GLubyte*)calloc((size_t)width * (size_t)height, 4);
  if (o.context == NULL || o.pixels == NULL ||
      !OSMesaMakeCurrent(o.context, o.pixels, GL_UNSIGNED_BYTE, width, height)) {
    fprintf(stderr, "cannot create an OSMesa context\n");
    exit(1);
  }
  return o;
}

/* Finishes drawing, writes <dir>/<name>.png (top row first) and releases the context. Returns
 * the exit status: 0, or 1 if a GL error is pending or the file cannot be written. */
static int offscreenClose(Offscreen* o, const char* name) {
  char path[4096];
  GLenum error;
  int ok;
  glFinish();
  error = glGetError();
  if (error != GL_NO_ERROR) fprintf(stderr, "%s: GL error 0x%04x\n", name, (unsigned)error);
  snprintf(path, sizeof path, "%s/%s.png", o->dir, name);
  stbi_flip_vertically_on_write(1); /* GL's rows are bottom-up */
  ok = stbi_write_png(path, o->width, o->height, 4, o->pixels, o->width * 4);
  if (!ok) fprintf(stderr, "cannot write %s\n", path);
  OSMesaDestroyContext(o->context);
  free(o->pixels);
  return ok && error == GL_NO_ERROR ? 0 : 1;
}

#endif
