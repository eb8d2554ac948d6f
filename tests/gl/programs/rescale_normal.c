/* GL_RESCALE_NORMAL: under a uniform scale (glScaled 0.5) normals shrink by the inverse scale;
 * rescaling multiplies them back by the scale factor taken from the modelview's third row
 * (GL 2.1 §2.11.3), unlike GL_NORMALIZE, which would also fix non-unit input normals. */
#include "harness.h"

static void quad(float nz) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, nz);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(1.0f, 1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
}

static void draw(void) {
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  GLboolean on = GL_FALSE;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 12.0, 0.0, 4.0, -4.0, 4.0);
  glMatrixMode(GL_MODELVIEW);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  on = glIsEnabled(GL_RESCALE_NORMAL);
  logBools("RESCALE_NORMAL default", 1, &on);
  /* chains of scales whose product is 1: the normal matrix is the identity up to rounding */
  glLoadIdentity();
  glTranslated(2.0, 2.0, 0.0);
  glScaled(4.0, 4.0, 4.0);
  glScaled(0.4, 0.4, 0.4);
  glScaled(0.625, 0.625, 0.625); /* net 1: the quad is 2 units wide */
  glScaled(4.0, 4.0, 4.0);
  glScaled(0.25, 0.25, 0.25);
  quad(1.0f);
  glLoadIdentity();
  glTranslated(6.0, 2.0, 0.0);
  glScaled(4.0, 4.0, 4.0);
  glTranslated(0.0, 0.0, 0.0);
  glScaled(0.25, 0.25, 0.25);
  glScaled(4.0, 4.0, 4.0);
  glScalef(0.25f, 0.25f, 0.25f);
  glScalef(4.0f, 4.0f, 4.0f);
  glScalef(0.25f, 0.25f, 0.25f);
  quad(1.0f);
  glEnable(GL_RESCALE_NORMAL);
  on = glIsEnabled(GL_RESCALE_NORMAL);
  logBools("RESCALE_NORMAL enabled", 1, &on);
  glLoadIdentity();
  glTranslated(10.0, 2.0, 0.0);
  glScalef(0.5f, 0.5f, 0.5f);
  glScalef(2.0f, 2.0f, 2.0f); /* still net 1 */
  glScalef(0.5f, 0.5f, 0.5f);
  glScalef(2.0f, 2.0f, 2.0f);
  glPushMatrix();
  glScalef(0.25f, 0.25f, 0.25f);
  glScalef(4.0f, 4.0f, 4.0f);
  quad(0.5f); /* rescale keeps the input length 0.5: diffuse 0.4 -> 102 */
  glPopMatrix();
  glLoadIdentity();
  glTranslated(4.0, 0.5, 0.0);
  glScalef(0.25f, 0.25f, 0.25f);
  quad(1.0f); /* a real uniform scale of 0.25, rescaled: unit normal again -> 204 */
  glDisable(GL_RESCALE_NORMAL);
  glLoadIdentity();
  glTranslated(8.0, 0.5, 0.0);
  glScalef(0.25f, 0.25f, 0.25f);
  quad(1.0f); /* not rescaled: normal length 4 -> clamped 255 */
  glDisable(GL_LIGHTING);
  expectPixel("rescaled input 0.5", 80, 16, 102, 102, 102, 255, 1);
  expectPixel("scale 0.25 rescaled", 32, 4, 204, 204, 204, 255, 1);
  expectPixel("scale 0.25 not rescaled", 64, 4, 255, 255, 255, 255, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 96, 32, draw);
}
