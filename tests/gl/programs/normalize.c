/* GL_NORMALIZE: a scaled modelview (glScalef 3, 1, 0.5) scales normals by the inverse
 * transpose, so without GL_NORMALIZE the lit colour changes with the scale; with it the normal
 * is renormalized in eye space. Also unit normals given non-unit (length 2). */
#include "harness.h"

static void quad(void) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(1.0f, 1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
}

static void quadLong(void) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 1.2f, 1.6f);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(1.0f, 1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
}

static void draw(void) {
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  GLboolean on = GL_TRUE;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 16.0, 0.0, 8.0, -4.0, 4.0);
  glMatrixMode(GL_MODELVIEW);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  on = glIsEnabled(GL_NORMALIZE);
  logBools("NORMALIZE default", 1, &on);
  glLoadIdentity();
  glTranslatef(2.0f, 2.0f, 0.0f);
  glScalef(1.5f, 1.0f, 0.5f); /* normal (0,0,1) -> (0,0,2): diffuse 0.8·2, clamped */
  quad();
  glLoadIdentity();
  glTranslatef(6.0f, 2.0f, 0.0f);
  quadLong(); /* length 2: N·L = 1.6 */
  glEnable(GL_NORMALIZE);
  on = glIsEnabled(GL_NORMALIZE);
  logBools("NORMALIZE enabled", 1, &on);
  glLoadIdentity();
  glTranslatef(10.0f, 2.0f, 0.0f);
  glScalef(1.5f, 1.0f, 0.5f);
  quad();
  glLoadIdentity();
  glTranslatef(14.0f, 2.0f, 0.0f);
  quadLong(); /* normalized: (0, 0.6, 0.8), N·L = 0.8 */
  glLoadIdentity();
  glTranslatef(8.0f, 6.0f, 0.0f);
  glScalef(4.0f, 1.0f, 3.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  quad();
  glDisable(GL_NORMALIZE);
  glDisable(GL_LIGHTING);
  expectPixel("scaled, not normalized", 16, 16, 255, 255, 255, 255, 0);
  expectPixel("long normal, normalized", 112, 16, 163, 163, 163, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 64, draw);
}
