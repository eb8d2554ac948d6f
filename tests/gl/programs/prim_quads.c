/* GL_QUADS: three quads, unlit flat-coloured, lit with a normal each, and one with a colour per
 * vertex; a trailing incomplete quad is ignored. Probe: Lambert at normal (0,0,1), light
 * (0,0,1,0): 0.2·0.2 (global ambient) + 0.8·1 (LIGHT0 diffuse 1) = 0.84 -> 214. */
#include "harness.h"

static void draw(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(4.0f, 4.0f);
  glVertex2f(28.0f, 4.0f);
  glVertex2f(28.0f, 28.0f);
  glVertex2f(4.0f, 28.0f);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(36.0f, 4.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(60.0f, 4.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(60.0f, 28.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(36.0f, 28.0f);
  glVertex2f(2.0f, 40.0f); /* incomplete */
  glVertex2f(20.0f, 40.0f);
  glVertex2f(20.0f, 60.0f);
  glEnd();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(36.0f, 36.0f);
  glVertex2f(60.0f, 36.0f);
  glVertex2f(60.0f, 60.0f);
  glVertex2f(36.0f, 60.0f);
  glEnd();
  glDisable(GL_LIGHTING);
  expectPixel("unlit", 16, 16, 255, 255, 0, 255, 0);
  expectPixel("lit", 48, 48, 214, 214, 214, 255, 1);
  expectPixel("ignored", 10, 50, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
