/* gluPerspective and gluLookAt: the matrices they build (read back with glGetDoublev, compared
 * with the closed forms of the GLU 1.3 spec) and a lit scene of quads seen through them. */
#include <GL/glu.h>
#include <math.h>

#include "harness.h"

static void cubeFaces(void) {
  static const GLfloat n[6][3] = {{0, 0, 1},  {0, 0, -1}, {1, 0, 0},
                                  {-1, 0, 0}, {0, 1, 0},  {0, -1, 0}};
  int f;
  glBegin(GL_QUADS);
  for (f = 0; f < 6; ++f) {
    const GLfloat* a = n[f];
    /* two axes spanning the face, (uu, vv, n) right-handed so the quad is counter-clockwise */
    GLfloat uu[3], vv[3];
    int k;
    if (a[0] != 0) {
      uu[0] = 0;
      uu[1] = a[0];
      uu[2] = 0;
      vv[0] = 0;
      vv[1] = 0;
      vv[2] = 1;
    } else if (a[1] != 0) {
      uu[0] = 0;
      uu[1] = 0;
      uu[2] = a[1];
      vv[0] = 1;
      vv[1] = 0;
      vv[2] = 0;
    } else {
      uu[0] = a[2];
      uu[1] = 0;
      uu[2] = 0;
      vv[0] = 0;
      vv[1] = 1;
      vv[2] = 0;
    }
    glNormal3fv(a);
    for (k = 0; k < 4; ++k) {
      const float su = (k == 1 || k == 2) ? 1.0f : -1.0f, sv = k >= 2 ? 1.0f : -1.0f;
      glVertex3f(a[0] + su * uu[0] + sv * vv[0], a[1] + su * uu[1] + sv * vv[1],
                 a[2] + su * uu[2] + sv * vv[2]);
    }
  }
  glEnd();
}

static void draw(void) {
  GLdouble m[16], want[16];
  const double fovy = 40.0, aspect = 1.5, zn = 1.0, zf = 20.0;
  const double f = 1.0 / tan(fovy * 3.14159265358979323846 / 360.0);
  float maxErr = 0.0f;
  int k;
  const GLfloat pos[4] = {5.0f, 8.0f, 3.0f, 1.0f};
  const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(fovy, aspect, zn, zf);
  glGetDoublev(GL_PROJECTION_MATRIX, m);
  logDoubles("gluPerspective(40, 1.5, 1, 20)", 16, m);
  for (k = 0; k < 16; ++k) want[k] = 0.0;
  want[0] = f / aspect;
  want[5] = f;
  want[10] = (zf + zn) / (zn - zf);
  want[11] = -1.0;
  want[14] = 2.0 * zf * zn / (zn - zf);
  for (k = 0; k < 16; ++k) maxErr = fmaxf(maxErr, (float)fabs(m[k] - want[k]));
  if (maxErr > 1e-5f) harnessFail("gluPerspective", "differs from the GLU 1.3 closed form");
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(4.0, 3.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glGetDoublev(GL_MODELVIEW_MATRIX, m);
  logDoubles("gluLookAt((4,3,6), (0,0,0), (0,1,0))", 16, m);
  {
    /* the eye maps to the origin and the centre to (0, 0, -|eye - centre|) */
    const double e[3] = {4.0, 3.0, 6.0};
    double x = m[12], y = m[13], z = m[14];
    for (k = 0; k < 3; ++k) {
      x += m[k * 4 + 0] * e[k];
      y += m[k * 4 + 1] * e[k];
      z += m[k * 4 + 2] * e[k];
    }
    if (fabs(x) + fabs(y) + fabs(z) > 1e-5) harnessFail("gluLookAt", "eye is not at the origin");
    if (fabs(m[14] + sqrt(61.0)) > 1e-5) harnessFail("gluLookAt", "centre not at -|eye - centre|");
  }
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_CULL_FACE); /* closed boxes: no silhouette pixel decided by a depth tie */
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  cubeFaces();
  glTranslatef(2.5f, -0.5f, -1.0f);
  glScalef(0.5f, 0.5f, 0.5f);
  cubeFaces();
  glDisable(GL_CULL_FACE);
  glDisable(GL_NORMALIZE);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 96, 64, draw);
}
