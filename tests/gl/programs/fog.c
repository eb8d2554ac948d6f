/* Fog (GL 2.1 §3.10) on random state: 48 cells, each with its own GL_FOG_MODE (linear, exp,
 * exp2), density, start and end (start = end and start > end among them), colour (some outside
 * [0, 1]: glFog clamps it) and shading — flat, smooth, lit with the separate specular colour
 * (the colour sum before fog), textured — over a quad receding in depth under a
 * perspective projection, with lines and points across the same depths, so that the fog
 * coordinate |z_eye| varies over each primitive. glFogi/glFogiv, display lists and every fog
 * glGet are logged; glFog's errors are probed. */
#include <stdio.h>

#include "harness.h"

static unsigned seed = 28u;

static float rnd(void) { /* [0, 1), the same sequence in both builds */
  seed = seed * 1664525u + 1013904223u;
  return (float)(seed >> 8) / 16777216.0f;
}

static const GLenum kModes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};

static void randomFog(int cell) {
  const GLenum mode = kModes[cell % 3];
  const float start = 4.0f * rnd() - 0.5f;
  float end = start + 7.0f * rnd() - 1.0f;
  GLfloat colour[4];
  int k;
  if (cell % 11 == 5) end = start; /* undefined in GL: Mesa's factor z - end, clamped */
  for (k = 0; k < 4; ++k) colour[k] = 1.4f * rnd() - 0.2f;
  if (cell % 4 == 1) {
    GLint icolour[4];
    for (k = 0; k < 4; ++k) icolour[k] = (GLint)(2147483647.0f * (colour[k] - 0.2f));
    glFogi(GL_FOG_MODE, (GLint)mode);
    glFogiv(GL_FOG_COLOR, icolour);
    glFogi(GL_FOG_START, (GLint)(start + 0.5f));
    glFogi(GL_FOG_END, (GLint)(end + 1.5f));
  } else {
    glFogf(GL_FOG_MODE, (GLfloat)mode);
    glFogfv(GL_FOG_COLOR, colour);
    glFogf(GL_FOG_START, start);
    glFogf(GL_FOG_END, end);
  }
  glFogf(GL_FOG_DENSITY, cell % 3 == 2 ? 0.4f * rnd() : 0.9f * rnd());
}

static void texture(void) {
  GLubyte texels[4 * 4 * 4];
  int i;
  for (i = 0; i < 16; ++i) {
    const int on = ((i & 1) ^ ((i >> 2) & 1)) != 0;
    texels[4 * i + 0] = on ? 255 : 40;
    texels[4 * i + 1] = on ? 230 : 90;
    texels[4 * i + 2] = on ? 200 : 160;
    texels[4 * i + 3] = 255;
  }
  glBindTexture(GL_TEXTURE_2D, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

/* A quad from z = -1.5 (bottom) to z = -9 (top), a line across it and points at three
 * depths; colours per vertex. */
static void scene(void) {
  glBegin(GL_QUADS);
  glColor3f(0.9f, 0.3f, 0.1f);
  glNormal3f(0.0f, 0.3f, 1.0f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(-1.2f, -1.3f, -1.5f);
  glColor3f(0.2f, 0.8f, 0.3f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(1.2f, -1.3f, -1.5f);
  glColor3f(0.3f, 0.4f, 0.95f);
  glNormal3f(0.3f, 0.0f, 1.0f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex3f(6.0f, 7.0f, -9.0f);
  glColor3f(1.0f, 1.0f, 0.6f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex3f(-6.0f, 7.0f, -9.0f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glBegin(GL_LINES);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex3f(-1.0f, 0.9f, -1.2f);
  glColor3f(0.1f, 0.9f, 0.9f);
  glVertex3f(5.0f, 3.0f, -8.0f);
  glEnd();
  glBegin(GL_POINTS);
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex3f(-0.6f, 0.0f, -2.0f);
  glVertex3f(-1.5f, 1.5f, -5.0f);
  glVertex3f(-3.0f, 3.5f, -9.5f);
  glEnd();
}

static void logFog(const char* when) {
  GLfloat f[4];
  GLint i[4];
  GLboolean on;
  char label[64];
  const GLenum names[5] = {GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX, GL_FOG_MODE};
  const char* labels[5] = {"density", "start", "end", "index", "mode"};
  int k;
  for (k = 0; k < 5; ++k) {
    sprintf(label, "%s GL_FOG_%s float", when, labels[k]);
    glGetFloatv(names[k], f);
    logFloats(label, 1, f);
    sprintf(label, "%s GL_FOG_%s int", when, labels[k]);
    glGetIntegerv(names[k], i);
    logInts(label, 1, i);
  }
  sprintf(label, "%s GL_FOG_COLOR", when);
  glGetFloatv(GL_FOG_COLOR, f);
  logFloats(label, 4, f);
  sprintf(label, "%s GL_FOG_COLOR int", when);
  glGetIntegerv(GL_FOG_COLOR, i);
  logInts(label, 4, i);
  sprintf(label, "%s GL_FOG_HINT", when);
  glGetIntegerv(GL_FOG_HINT, i);
  logInts(label, 1, i);
  sprintf(label, "%s GL_FOG", when);
  glGetBooleanv(GL_FOG, &on);
  logBools(label, 1, &on);
  on = glIsEnabled(GL_FOG);
  sprintf(label, "%s glIsEnabled(GL_FOG)", when);
  logBools(label, 1, &on);
}

static void errors(void) {
  GLfloat density = 0.0f;
  glFogf(GL_FOG_DENSITY, -0.5f);
  expectError("negative density", GL_INVALID_VALUE);
  glGetFloatv(GL_FOG_DENSITY, &density);
  logFloats("density after the error", 1, &density);
  glFogi(GL_FOG_MODE, GL_LINE);
  expectError("bad mode", GL_INVALID_ENUM);
  glFogf(GL_FOG_MODE, 2048.5f); /* GL_EXP once truncated */
  expectError("mode as a float", GL_NO_ERROR);
  glFogf(GL_FOG_MODE, 1e30f); /* no GLint: no mode */
  expectError("mode out of GLint's range", GL_INVALID_ENUM);
  glFogf(GL_SHADE_MODEL, 1.0f);
  expectError("bad pname", GL_INVALID_ENUM);
  glHint(GL_FOG_HINT, GL_LINE);
  expectError("bad hint", GL_INVALID_ENUM);
  glBegin(GL_POINTS);
  glFogf(GL_FOG_START, 2.0f);
  glEnd();
  expectError("inside Begin/End", GL_INVALID_OPERATION);
}

static void draw(void) {
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat light[4] = {0.3f, 1.0f, 2.0f, 0.0f};
  /* Lit colours whose sum with the separate specular colour stays in [0, 1]: over 1, Mesa fogs
   * the unclamped sum where GL 2.1 §3.9 clamps it first (docs/gl.md, Fog). */
  const GLfloat diffuse[4] = {0.5f, 0.45f, 0.4f, 1.0f};
  const GLfloat specular[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  int cell;
  logFog("default");
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  texture();
  glEnable(GL_FOG);
  glHint(GL_FOG_HINT, GL_NICEST);
  for (cell = 0; cell < 48; ++cell) {
    const int shading = (cell / 3) % 4; /* flat, smooth, lit, textured */
    glViewport((cell % 8) * 48, (cell / 8) * 40, 48, 40);
    if (cell == 20) {
      /* glFog and glEnable compiled into a list, then called */
      glNewList(5, GL_COMPILE);
      randomFog(cell);
      glDisable(GL_FOG);
      glEnable(GL_FOG);
      glEndList();
      logFog("before the list");
      glCallList(5);
    } else {
      randomFog(cell);
    }
    if (cell == 9) logFog("cell 9");
    glShadeModel(shading == 0 ? GL_FLAT : GL_SMOOTH);
    if (shading == 2) glEnable(GL_LIGHTING);
    if (shading == 3) glEnable(GL_TEXTURE_2D);
    scene();
    glDisable(GL_LIGHTING);
  }
  /* Fog off again: no effect. */
  glDisable(GL_FOG);
  glViewport(0, 0, 48, 40);
  glColor3f(0.5f, 0.25f, 0.75f);
  glBegin(GL_POINTS);
  glVertex3f(0.0f, -0.5f, -9.0f);
  glEnd();
  logFog("final");
  errors();
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 384, 240, draw);
}
