/* The scene every glut_* program draws its solid in: lit and smooth-shaded in perspective
 * with depth test, back faces culled (closed solids: no silhouette pixel depends on a depth tie
 * between a front and a back face) and a specular highlight, rotated so three sides show.
 * `solid` draws the solid (with any transform or state of its own, which it restores). */
#ifndef LIGHTLAB_TESTS_GL_LIT_SOLID_H
#define LIGHTLAB_TESTS_GL_LIT_SOLID_H

#include <GL/glu.h>

#include "harness.h"

static void drawLitSolid(void (*solid)(void)) {
  const GLfloat pos[4] = {2.0f, 3.0f, 4.0f, 0.0f};
  const GLfloat diffuse[4] = {0.8f, 0.5f, 0.2f, 1.0f}, specular[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(35.0, 1.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  solid();
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  expectError("error", GL_NO_ERROR);
}

#endif
