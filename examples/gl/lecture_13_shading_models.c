/* Lecture slides "Modelos de Shading": glShadeModel(GL_FLAT) (one colour per polygon: faceted,
 * Mach bands) on the left and GL_SMOOTH (Gouraud: per-vertex lighting with the sphere's own
 * normals, interpolated) on the right, the same coarse sphere. Phong ("not available in
 * OpenGL") is liblightlab-gl's extension (glext_lightlab.h) and has no Mesa counterpart here. */
#include <GL/glu.h>

#include "offscreen.h"

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 192, 96);
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f}, pos[4] = {-1.0f, 1.0f, 1.5f, 0.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-2.0, 2.0, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glShadeModel(GL_FLAT);
  glPushMatrix();
  glTranslatef(-1.0f, 0.0f, 0.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  glutSolidSphere(0.9, 12, 8);
  glPopMatrix();
  glShadeModel(GL_SMOOTH);
  glPushMatrix();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  glutSolidSphere(0.9, 12, 8);
  glPopMatrix();
  return offscreenClose(&o, "lecture_13_shading_models");
}
