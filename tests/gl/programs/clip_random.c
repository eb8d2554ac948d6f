/* User clip planes on random state (GL 2.1 §2.12): 48 tiles of 48 x 48, each with 1-3 of the 8
 * planes enabled, their equations random and given under a random modelview matrix (which
 * glClipPlane's inverse transform takes in), drawn under another modelview and a random
 * perspective or orthographic projection: large smooth, flat and lit triangles, quads, quad
 * strips and polygons, smooth and flat lines, points — some from display lists compiling
 * glClipPlane. The eye-space planes are logged through glGetClipPlane, with GL_MAX_CLIP_PLANES, the
 * switches and Mesa's errors. A fixed LCG: both builds draw the same state. */
#include "harness.h"

static unsigned int seed = 4242u;

static float rnd(void) { /* [0, 1) */
  seed = seed * 1664525u + 1013904223u;
  return (float)(seed >> 8) / 16777216.0f;
}

static float range(float lo, float hi) {
  return lo + (hi - lo) * rnd();
}

static int pick(int n) {
  return (int)(rnd() * (float)n) % n;
}

static void vertex(void) {
  glColor3f(rnd(), rnd(), rnd());
  glNormal3f(range(-1.0f, 1.0f), range(-1.0f, 1.0f), 1.0f);
  glVertex3f(range(-1.5f, 1.5f), range(-1.5f, 1.5f), range(-1.0f, 1.0f));
}

static void tile(int k) {
  static const GLfloat light[4] = {0.3f, 0.4f, 1.0f, 0.0f};
  const int kind = pick(8), planes = 1 + pick(3), list = pick(4) == 0;
  int i;
  glViewport((k % 8) * 48, (k / 8) * 48, 48, 48);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (pick(2)) {
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0);
  } else {
    glOrtho(-1.6, 1.6, -1.6, 1.6, -3.0, 3.0);
  }
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(range(-0.3f, 0.3f), range(-0.3f, 0.3f), range(-3.5f, -2.5f));
  glRotatef(range(-60.0f, 60.0f), rnd(), rnd(), rnd() + 0.1f);
  glPushMatrix();
  /* The planes, under a matrix of their own. */
  glRotatef(range(0.0f, 360.0f), rnd(), rnd() + 0.1f, rnd());
  glScalef(range(0.5f, 2.0f), range(0.5f, 2.0f), range(0.5f, 2.0f));
  for (i = 0; i < 8; ++i) glDisable(GL_CLIP_PLANE0 + i);
  if (list) glNewList(1, GL_COMPILE_AND_EXECUTE);
  for (i = 0; i < planes; ++i) {
    const GLenum plane = GL_CLIP_PLANE0 + (GLenum)pick(8);
    GLdouble eq[4];
    eq[0] = range(-1.0f, 1.0f);
    eq[1] = range(-1.0f, 1.0f);
    eq[2] = range(-1.0f, 1.0f);
    eq[3] = range(-0.4f, 0.6f);
    glClipPlane(plane, eq);
    glEnable(plane);
    if (k == 5 && i == 0) {
      GLdouble back[4];
      glGetClipPlane(plane, back);
      logDoubles("a plane in eye space", 4, back);
    }
  }
  if (list) glEndList();
  glPopMatrix();
  glShadeModel(pick(3) == 0 ? GL_FLAT : GL_SMOOTH);
  if (kind == 2 || kind == 3) {
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
  } else {
    glDisable(GL_LIGHTING);
  }
  switch (kind) {
    case 0:
    case 2:
      glBegin(GL_TRIANGLES);
      for (i = 0; i < 6; ++i) vertex();
      glEnd();
      break;
    case 1:
      glBegin(GL_QUAD_STRIP);
      for (i = 0; i < 8; ++i) vertex();
      glEnd();
      break;
    case 3:
      glBegin(GL_QUADS);
      for (i = 0; i < 8; ++i) vertex();
      glEnd();
      break;
    case 4:
      glBegin(GL_POLYGON);
      for (i = 0; i < 5; ++i) vertex();
      glEnd();
      break;
    case 5:
      glBegin(GL_LINES);
      for (i = 0; i < 24; ++i) vertex();
      glEnd();
      break;
    case 6:
      glBegin(GL_LINE_LOOP);
      for (i = 0; i < 12; ++i) vertex();
      glEnd();
      break;
    default:
      glBegin(GL_POINTS);
      for (i = 0; i < 200; ++i) vertex();
      glEnd();
      break;
  }
}

static void draw(void) {
  static const GLdouble eq[4] = {1.0, 2.0, 3.0, 4.0};
  GLdouble back[4];
  GLint max = 0;
  GLboolean on[3];
  int k;
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glGetIntegerv(GL_MAX_CLIP_PLANES, &max);
  logInts("MAX_CLIP_PLANES", 1, &max);
  glGetClipPlane(GL_CLIP_PLANE3, back);
  logDoubles("CLIP_PLANE3 initial", 4, back);
  glClipPlane(GL_CLIP_PLANE0 + 8, eq);
  logError("glClipPlane(GL_CLIP_PLANE0 + 8)");
  glGetClipPlane(GL_CLIP_PLANE0 + 9, back);
  logError("glGetClipPlane(GL_CLIP_PLANE0 + 9)");
  glEnable(GL_CLIP_PLANE0 + 8);
  logError("glEnable(GL_CLIP_PLANE0 + 8)");
  glBegin(GL_POINTS);
  glClipPlane(GL_CLIP_PLANE1, eq);
  glEnd();
  logError("glClipPlane inside Begin/End");
  glBegin(GL_POINTS);
  glGetClipPlane(GL_CLIP_PLANE1, back);
  glEnd();
  logError("glGetClipPlane inside Begin/End");
  glTranslatef(1.0f, 0.0f, 0.0f);
  glScalef(2.0f, 2.0f, 2.0f);
  glClipPlane(GL_CLIP_PLANE0 + 7, eq);
  glGetClipPlane(GL_CLIP_PLANE0 + 7, back);
  logDoubles("CLIP_PLANE7 under translate, scale", 4, back);
  glNewList(2, GL_COMPILE);
  glClipPlane(GL_CLIP_PLANE0 + 6, eq);
  glEndList();
  glGetClipPlane(GL_CLIP_PLANE0 + 6, back);
  logDoubles("CLIP_PLANE6 compiled, not executed", 4, back);
  glLoadIdentity();
  glCallList(2);
  glGetClipPlane(GL_CLIP_PLANE0 + 6, back);
  logDoubles("CLIP_PLANE6 called", 4, back);
  for (k = 0; k < 48; ++k) tile(k);
  on[0] = glIsEnabled(GL_CLIP_PLANE0);
  on[1] = glIsEnabled(GL_CLIP_PLANE0 + 7);
  glDisable(GL_CLIP_PLANE0 + 7);
  on[2] = glIsEnabled(GL_CLIP_PLANE0 + 7);
  logBools("CLIP_PLANE0, 7, 7 after glDisable", 3, on);
  logError("error");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 384, 288, draw);
}
