/* The current raster position (GL 2.1 §2.13) on random state: 200 positions through random
 * modelview, projection (frustum and ortho), viewport, depth range and texture matrix, with
 * lighting on or off (random lights, materials, normals and colours, colour material), each in
 * one of glRasterPos's 24 forms or replayed from a display list; some land outside the view
 * volume (invalid: the other values stay). Logged: GL_CURRENT_RASTER_POSITION, _VALID, _COLOR,
 * _TEXTURE_COORDS, _DISTANCE (floats within the harness's 1e-5). A 2x2 bitmap is drawn at each
 * valid position, in the raster colour, so the picture shows the positions and colours.
 * Lit positions use directional lights, unit normals and a rigid modelview: Mesa 22.3 lights the
 * raster position with its own copy of the equation (main/rastpos.c shade_rastpos), which takes
 * the object-space position against eye-space positional lights and ignores GL_NORMALIZE; there
 * it differs from its own glVertex lighting, which liblightlab-gl's raster position follows. */
#include <math.h>
#include <stdio.h>

#include "harness.h"

static unsigned seed = 12345u;
static float rnd(float lo, float hi) {
  seed = seed * 1664525u + 1013904223u;
  return lo + (hi - lo) * (float)(seed >> 8) / 16777216.0f;
}
static int irnd(int n) {
  seed = seed * 1664525u + 1013904223u;
  return (int)((seed >> 8) % (unsigned)n);
}

static void position(int form, float x, float y, float z, float w) {
  const GLshort sv[4] = {(GLshort)x, (GLshort)y, (GLshort)z, (GLshort)w};
  const GLint iv[4] = {(GLint)x, (GLint)y, (GLint)z, (GLint)w};
  const GLfloat fv[4] = {x, y, z, w};
  const GLdouble dv[4] = {x, y, z, w};
  switch (form) {
    case 0: glRasterPos2s(sv[0], sv[1]); break;
    case 1: glRasterPos2i(iv[0], iv[1]); break;
    case 2: glRasterPos2f(x, y); break;
    case 3: glRasterPos2d(x, y); break;
    case 4: glRasterPos3s(sv[0], sv[1], sv[2]); break;
    case 5: glRasterPos3i(iv[0], iv[1], iv[2]); break;
    case 6: glRasterPos3f(x, y, z); break;
    case 7: glRasterPos3d(x, y, z); break;
    case 8: glRasterPos4s(sv[0], sv[1], sv[2], sv[3]); break;
    case 9: glRasterPos4i(iv[0], iv[1], iv[2], iv[3]); break;
    case 10: glRasterPos4f(x, y, z, w); break;
    case 11: glRasterPos4d(x, y, z, w); break;
    case 12: glRasterPos2sv(sv); break;
    case 13: glRasterPos2iv(iv); break;
    case 14: glRasterPos2fv(fv); break;
    case 15: glRasterPos2dv(dv); break;
    case 16: glRasterPos3sv(sv); break;
    case 17: glRasterPos3iv(iv); break;
    case 18: glRasterPos3fv(fv); break;
    case 19: glRasterPos3dv(dv); break;
    case 20: glRasterPos4sv(sv); break;
    case 21: glRasterPos4iv(iv); break;
    case 22: glRasterPos4fv(fv); break;
    default: glRasterPos4dv(dv); break;
  }
}

static void randomLighting(void) {
  GLfloat v[4];
  int k;
  glEnable(GL_LIGHTING);
  for (k = 0; k < 2; ++k) {
    const GLenum light = GL_LIGHT0 + (GLenum)k;
    glEnable(light);
    v[0] = rnd(0.0f, 1.0f), v[1] = rnd(0.0f, 1.0f), v[2] = rnd(0.0f, 1.0f), v[3] = 1.0f;
    glLightfv(light, GL_DIFFUSE, v);
    v[0] = rnd(0.0f, 0.3f), v[1] = rnd(0.0f, 0.3f), v[2] = rnd(0.0f, 0.3f);
    glLightfv(light, GL_AMBIENT, v);
    v[0] = rnd(-3.0f, 3.0f), v[1] = rnd(-3.0f, 3.0f), v[2] = rnd(-3.0f, 3.0f);
    v[3] = 0.0f; /* directional: see the header */
    glLightfv(light, GL_POSITION, v);
    glLightf(light, GL_LINEAR_ATTENUATION, rnd(0.0f, 0.5f));
  }
  v[0] = rnd(0.0f, 1.0f), v[1] = rnd(0.0f, 1.0f), v[2] = rnd(0.0f, 1.0f), v[3] = rnd(0.0f, 1.0f);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);
  v[0] = rnd(0.0f, 1.0f), v[1] = rnd(0.0f, 1.0f), v[2] = rnd(0.0f, 1.0f), v[3] = 1.0f;
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, v);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, rnd(1.0f, 60.0f));
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  if (irnd(3) == 0) {
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
  } else {
    glDisable(GL_COLOR_MATERIAL);
  }
  {
    const float x = rnd(-1.0f, 1.0f), y = rnd(-1.0f, 1.0f), z = rnd(0.2f, 1.0f);
    const float len = sqrtf(x * x + y * y + z * z);
    glNormal3f(x / len, y / len, z / len);
  }
}

static void draw(void) {
  static const GLubyte square[8] = {0xc0, 0, 0, 0, 0xc0, 0, 0, 0};
  GLfloat pos[4], color[4], tex[4], dist;
  GLboolean valid;
  GLint iv[4];
  int n;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glNewList(1, GL_COMPILE);
  glRasterPos3f(0.25f, -0.5f, 0.125f);
  glEndList();
  for (n = 0; n < 200; ++n) {
    char label[80];
    const int form = irnd(25);
    const float spread = irnd(4) == 0 ? 2.5f : 1.0f; /* a quarter of them may fall outside */
    const int lit = irnd(2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (irnd(2)) {
      glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    } else {
      glOrtho(rnd(-2.0f, -1.0f), rnd(1.0f, 2.0f), rnd(-2.0f, -1.0f), rnd(1.0f, 2.0f), -5.0, 5.0);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(rnd(-0.5f, 0.5f), rnd(-0.5f, 0.5f), -4.0f);
    glRotatef(rnd(0.0f, 360.0f), rnd(-1.0f, 1.0f), rnd(-1.0f, 1.0f), rnd(0.1f, 1.0f));
    if (!lit) glScalef(rnd(0.5f, 2.0f), rnd(0.5f, 2.0f), rnd(0.5f, 2.0f));
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glRotatef(rnd(0.0f, 90.0f), 0.0f, 0.0f, 1.0f);
    glTranslatef(rnd(-1.0f, 1.0f), 0.5f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    glViewport(irnd(16), irnd(16), 32 + irnd(48), 32 + irnd(48));
    glDepthRange(rnd(0.0f, 0.4f), rnd(0.6f, 1.0f));
    if (lit) randomLighting(); else glDisable(GL_LIGHTING);
    /* After the lighting: with GL_COLOR_MATERIAL on, glColor sets the material then (where GL
     * 2.1 and Mesa agree; at glEnable they differ, docs/gl.md). */
    glColor4f(rnd(-0.2f, 1.2f), rnd(0.0f, 1.0f), rnd(0.0f, 1.0f), rnd(0.0f, 1.0f));
    glTexCoord4f(rnd(-1.0f, 1.0f), rnd(-1.0f, 1.0f), rnd(-1.0f, 1.0f), rnd(0.5f, 2.0f));
    if (form == 24) {
      glCallList(1);
    } else {
      /* The integer forms get integer coordinates; w near 1 for the 4-component ones. */
      const int integer = form % 4 < 2;
      float x = rnd(-spread, spread), y = rnd(-spread, spread), z = rnd(-1.0f, 1.0f);
      float w = rnd(0.7f, 1.5f);
      if (integer) x = (float)(int)(x * 2.0f), y = (float)(int)(y * 2.0f), z = 0.0f, w = 1.0f;
      position(form, x, y, z, w);
    }
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, tex);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &dist);
    sprintf(label, "%d form %d valid", n, form);
    logBools(label, 1, &valid);
    logFloats("  position", 4, pos);
    logFloats("  color", 4, color);
    logFloats("  texcoords", 4, tex);
    logFloats("  distance", 1, &dist);
    if (valid) {
      glBitmap(2, 2, 0.0f, 0.0f, 0.0f, 0.0f, square);
    }
  }
  glGetIntegerv(GL_CURRENT_RASTER_COLOR, iv);
  logInts("CURRENT_RASTER_COLOR as integers", 4, iv);
  glGetIntegerv(GL_CURRENT_RASTER_INDEX, iv);
  logInts("CURRENT_RASTER_INDEX", 1, iv);
  glDisable(GL_LIGHTING);
  expectError("no error", GL_NO_ERROR);
  glBegin(GL_POINTS);
  glRasterPos2f(0.0f, 0.0f);
  glEnd();
  logError("glRasterPos between Begin and End");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 96, 96, draw);
}
