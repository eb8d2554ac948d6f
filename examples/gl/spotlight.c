/* Spot lights: three coloured spots (red, green, blue) above a finely tessellated floor with a
 * few GLUT solids, each with its own cutoff (15°, 25°, 35°), exponent (0, 10, 40) and
 * attenuation, aimed at different points (GL_SPOT_DIRECTION in the world: given after the view
 * transform), plus a dim white directional fill. Shows the hard edge of exponent 0, the soft
 * fall-off of high exponents, and light outside every cone contributing nothing. */
#include <GL/glu.h>

#include "offscreen.h"

static void floorGrid(void) {
  int i, j;
  const int n = 80;
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (j = 0; j < n; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= n; ++i) {
      const float x = -8.0f + 16.0f * (float)i / (float)n;
      glVertex3f(x, 0.0f, -8.0f + 16.0f * (float)(j + 1) / (float)n);
      glVertex3f(x, 0.0f, -8.0f + 16.0f * (float)j / (float)n);
    }
    glEnd();
  }
}

static void spot(GLenum light, const GLfloat colour[4], const GLfloat position[4],
                 const GLfloat target[3], float cutoff, float exponent, float kq) {
  const GLfloat direction[3] = {target[0] - position[0], target[1] - position[1],
                                target[2] - position[2]};
  glLightfv(light, GL_DIFFUSE, colour);
  glLightfv(light, GL_SPECULAR, colour);
  glLightfv(light, GL_POSITION, position);
  glLightfv(light, GL_SPOT_DIRECTION, direction);
  glLightf(light, GL_SPOT_CUTOFF, cutoff);
  glLightf(light, GL_SPOT_EXPONENT, exponent);
  glLightf(light, GL_CONSTANT_ATTENUATION, 0.6f);
  glLightf(light, GL_QUADRATIC_ATTENUATION, kq);
  glEnable(light);
}

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 256, 160);
  const GLfloat red[4] = {1.0f, 0.2f, 0.2f, 1.0f}, green[4] = {0.2f, 1.0f, 0.3f, 1.0f};
  const GLfloat blue[4] = {0.3f, 0.4f, 1.0f, 1.0f}, fill[4] = {0.15f, 0.15f, 0.15f, 1.0f};
  const GLfloat redPos[4] = {-3.0f, 6.0f, 1.0f, 1.0f}, redAt[3] = {-3.0f, 0.0f, 0.0f};
  const GLfloat greenPos[4] = {0.0f, 7.0f, 3.0f, 1.0f}, greenAt[3] = {0.0f, 0.0f, 0.0f};
  const GLfloat bluePos[4] = {4.0f, 5.0f, -1.0f, 1.0f}, blueAt[3] = {3.0f, 0.0f, -1.0f};
  const GLfloat fillDir[4] = {-0.3f, 1.0f, 0.5f, 0.0f};
  const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f}, black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glClearColor(0.02f, 0.02f, 0.03f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40.0, 256.0 / 160.0, 1.0, 50.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0.0, 8.0, 14.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  spot(GL_LIGHT0, red, redPos, redAt, 15.0f, 0.0f, 0.0f);
  spot(GL_LIGHT1, green, greenPos, greenAt, 25.0f, 10.0f, 0.005f);
  spot(GL_LIGHT2, blue, bluePos, blueAt, 35.0f, 40.0f, 0.01f);
  glLightfv(GL_LIGHT3, GL_DIFFUSE, fill);
  glLightfv(GL_LIGHT3, GL_POSITION, fillDir);
  glEnable(GL_LIGHT3);
  glEnable(GL_LIGHTING);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
  floorGrid();
  glPushMatrix();
  glTranslatef(-3.0f, 1.0f, 0.0f);
  glutSolidSphere(1.0, 40, 20);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.0f, 0.8f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidCube(1.6);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(3.0f, 0.5f, -1.0f);
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTorus(0.35, 1.0, 20, 40);
  glPopMatrix();
  return offscreenClose(&o, "spotlight");
}
