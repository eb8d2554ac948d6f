/* glPolygonMode, glPolygonOffset, glPolygonStipple and glEdgeFlag on random state: 64 cells of
 * 32x32, each its own viewport, state and primitives. Per cell: front and back modes (point,
 * line, fill), culling and the front face, flat or smooth shading, lighting (one- or two-sided)
 * or plain colours, the depth test (GL_LESS or GL_LEQUAL) with a filled backdrop drawn first,
 * the three offset switches with random factor and units, the stipple with a random pattern,
 * random edge flags; then a random primitive (triangles, strips, fans, quads, quad strips,
 * polygons) over random vertices. Also: the defaults and glGet of each value, invalid enums,
 * the calls compiled in a display list, and glGetPolygonStipple under the pack modes. */
#include <stdio.h>

#include "harness.h"

static unsigned state = 2468u;
static unsigned next(void) {
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}
static float unit(void) {
  return (float)(next() & 0xffffu) / 65535.0f;
}
static float coord(void) {
  return unit() * 1.8f - 0.9f;
}

static const GLenum kModes[3] = {GL_POINT, GL_LINE, GL_FILL};
static const GLenum kPrims[6] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                                 GL_QUADS,     GL_QUAD_STRIP,     GL_POLYGON};

static void logBytes(const char* label, const GLubyte* p, int n) {
  GLint v[8];
  int i;
  for (i = 0; i < n; ++i) v[i] = p[i];
  logInts(label, n, v);
}

static void logState(const char* label) {
  GLint modes[2];
  GLfloat f[2];
  GLboolean b[5];
  char name[64];
  glGetIntegerv(GL_POLYGON_MODE, modes);
  glGetFloatv(GL_POLYGON_OFFSET_FACTOR, f);
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, f + 1);
  b[0] = glIsEnabled(GL_POLYGON_OFFSET_FILL);
  b[1] = glIsEnabled(GL_POLYGON_OFFSET_LINE);
  b[2] = glIsEnabled(GL_POLYGON_OFFSET_POINT);
  b[3] = glIsEnabled(GL_POLYGON_STIPPLE);
  glGetBooleanv(GL_EDGE_FLAG, b + 4);
  snprintf(name, sizeof name, "%s POLYGON_MODE", label);
  logInts(name, 2, modes);
  snprintf(name, sizeof name, "%s OFFSET factor units", label);
  logFloats(name, 2, f);
  snprintf(name, sizeof name, "%s OFFSET fill line point, STIPPLE, EDGE_FLAG", label);
  logBools(name, 5, b);
}

static void randomStipple(void) {
  GLubyte pattern[128];
  int i;
  const unsigned kind = next() % 3u;
  for (i = 0; i < 128; ++i) {
    pattern[i] = kind == 0   ? (GLubyte)(next() & 0xffu)
                 : kind == 1 ? (GLubyte)((i / 4) % 2 ? 0xaa : 0x55)
                             : (GLubyte)0xf0;
  }
  glPolygonStipple(pattern);
}

static void cell(int cx, int cy) {
  const GLenum prim = kPrims[next() % 6u];
  const int lit = next() % 3u == 0;
  int n = 3 + (int)(next() % 6u), i, k;
  GLboolean flags[8];
  GLubyte colors[8][3];
  GLfloat normals[8][3], positions[8][3];
  glViewport(cx * 32, cy * 32, 32, 32);
  glDepthFunc(next() % 2u ? GL_LEQUAL : GL_LESS);
  /* The backdrop: a filled, unstippled, unoffset, unlit quad of constant depth behind. */
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_POLYGON_STIPPLE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glColor3ub(40, 60, 80);
  glBegin(GL_QUADS);
  glVertex3f(-1.0f, -1.0f, 0.95f);
  glVertex3f(1.0f, -1.0f, 0.95f);
  glVertex3f(1.0f, 0.2f, 0.95f);
  glVertex3f(-1.0f, 0.2f, 0.95f);
  glEnd();
  glPolygonMode(GL_FRONT, kModes[next() % 3u]);
  glPolygonMode(GL_BACK, kModes[next() % 3u]);
  if (next() % 4u == 0) glPolygonMode(GL_FRONT_AND_BACK, kModes[next() % 3u]);
  if (next() % 3u == 0) {
    glEnable(GL_CULL_FACE);
    glCullFace(next() % 2u ? GL_FRONT : GL_BACK);
  }
  glFrontFace(next() % 2u ? GL_CW : GL_CCW);
  glShadeModel(next() % 2u ? GL_FLAT : GL_SMOOTH);
  if (prim == GL_QUADS) n = 4 * (1 + (int)(next() % 2u));
  if (prim == GL_QUAD_STRIP && n < 4) n = 4;
  if (next() % 2u) glEnable(GL_POLYGON_OFFSET_FILL);
  if (next() % 2u)
    glEnable(GL_POLYGON_OFFSET_LINE);
  else
    glDisable(GL_POLYGON_OFFSET_LINE);
  if (next() % 2u)
    glEnable(GL_POLYGON_OFFSET_POINT);
  else
    glDisable(GL_POLYGON_OFFSET_POINT);
  glPolygonOffset((float)((int)(next() % 9u) - 4) * 0.5f, (float)((int)(next() % 2001u) - 1000));
  if (next() % 3u == 0) {
    randomStipple();
    glEnable(GL_POLYGON_STIPPLE);
  }
  if (lit) {
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, (GLint)(next() % 2u));
  }
  for (i = 0; i < n; ++i) {
    flags[i] = next() % 4u ? GL_TRUE : GL_FALSE;
    for (k = 0; k < 3; ++k) colors[i][k] = (GLubyte)(next() & 0xffu);
    normals[i][0] = coord(), normals[i][1] = coord(), normals[i][2] = 1.0f;
    for (k = 0; k < 3; ++k) positions[i][k] = k < 2 ? coord() : coord() * 0.8f - 0.1f;
  }
  glBegin(prim);
  for (i = 0; i < n; ++i) {
    glEdgeFlag(flags[i]);
    glColor3ubv(colors[i]);
    glNormal3fv(normals[i]);
    glVertex3fv(positions[i]);
  }
  glEnd();
  if (next() % 2u) {
    /* The same again as its outline over itself (the Red Book's polyoff): lines or points. */
    glDisable(GL_LIGHTING);
    glDisable(GL_POLYGON_STIPPLE);
    glPolygonMode(GL_FRONT_AND_BACK, next() % 4u ? GL_LINE : GL_POINT);
    glColor3ub(255, 255, 255);
    glBegin(prim);
    for (i = 0; i < n; ++i) {
      glEdgeFlag(flags[i]);
      glVertex3fv(positions[i]);
    }
    glEnd();
  }
  glEdgeFlag(GL_TRUE);
  glFrontFace(GL_CCW);
}

static void draw(void) {
  static const GLubyte kPack[128] = {0x81, 0x42, 0x24, 0x18};
  GLubyte got[4 * 40];
  GLuint list;
  int x, y, i;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  logState("default");
  for (i = 0; i < 128; ++i) got[i] = 0;
  glGetPolygonStipple(got);
  logBytes("default stipple row 0", got, 4);
  logBytes("default stipple row 31", got + 124, 4);
  /* Errors: a bad face or mode; inside Begin/End. */
  glPolygonMode(GL_FRONT_LEFT, GL_LINE);
  expectError("bad face", GL_INVALID_ENUM);
  glPolygonMode(GL_FRONT, GL_FRONT);
  expectError("bad mode", GL_INVALID_ENUM);
  glBegin(GL_TRIANGLES);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonOffset(1.0f, 1.0f);
  glEnd();
  expectError("inside Begin/End", GL_INVALID_OPERATION);
  logState("after errors");
  /* Compiled in a list: nothing changes until it is called. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPolygonMode(GL_BACK, GL_POINT);
  glPolygonOffset(2.5f, -3.0f);
  glPolygonStipple(kPack);
  glEdgeFlag(GL_FALSE);
  glEndList();
  logState("compiled");
  glCallList(list);
  logState("called");
  /* The pattern under the pack modes: LSB first, skipped pixels and rows, a row length. */
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_PACK_ROW_LENGTH, 40);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (i = 0; i < 4 * 40; ++i) got[i] = 0xcc;
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glGetPolygonStipple(got);
  logBytes("packed row 0", got, 5);
  logBytes("packed row 1", got + 5, 5);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glEdgeFlag(GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPolygonOffset(0.0f, 0.0f);
  expectError("setup", GL_NO_ERROR);

  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (y = 0; y < 8; ++y) {
    for (x = 0; x < 8; ++x) cell(x, y);
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  expectError("drawn", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 256, 256, draw);
}
