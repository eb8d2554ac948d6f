/* The lecture's last shading slide — "the models presented are local: objects do not cast
 * shadows on other objects", the light coming from the left — as an OpenGL program that gains
 * the shadows with one line, glEnable(GL_SHADOWS_LIGHTLAB) (liblightlab-gl only: Mesa rejects
 * the enum with GL_INVALID_ENUM). The scene is examples/lecture/16_light_from_the_left.json's: a
 * red ball and a jade box on a floor, a point light from the left and a dim fill light that casts
 * no shadow (its own one line, glLighti(GL_LIGHT1, GL_SHADOWS_LIGHTLAB, GL_FALSE)).
 *
 * It draws the frame three times — local (today's OpenGL), shadowed, and without the point
 * light's diffuse and specular terms — writes the shadowed one as shadows.png, and checks it as
 * geometry says: where the ray from the light through the ball's centre meets the floor, the
 * shadowed frame shows the colour without the light; at a floor point the light sees, the local
 * frame's colour. Exit status 0 when both hold (the test gl_example_shadows runs it). */
#include <GL/glu.h>
#include <math.h>
#include <string.h>

#include "lightlab/gl/glext_lightlab.h"
#include "offscreen.h"

enum { kWidth = 400, kHeight = 300 };

static const GLfloat kLight[4] = {-4.0f, 2.5f, 0.8f, 1.0f}; /* world space: set after the view */
static const GLfloat kBall[3] = {-0.3f, -0.3f, 0.2f};
static const GLfloat kFloorY = -1.0f;

static void material(const GLfloat* ambient, const GLfloat* diffuse, const GLfloat* specular,
                     GLfloat shininess) {
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

/* One frame. shadows: the added line; lightless: light 0 without diffuse and specular. */
static void drawFrame(int shadows, int lightless) {
  const GLfloat white[4] = {1.0f, 1.0f, 0.95f, 1.0f}, black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat fill[4] = {0.12f, 0.12f, 0.15f, 1.0f}, fillFrom[4] = {0.3f, 1.0f, 1.0f, 0.0f};
  const GLfloat ambient[4] = {0.15f, 0.15f, 0.15f, 1.0f};
  const GLfloat pewter[3][4] = {{0.105882f, 0.058824f, 0.113725f, 1},
                                {0.427451f, 0.470588f, 0.541176f, 1},
                                {0.333333f, 0.333333f, 0.521569f, 1}};
  const GLfloat redPlastic[3][4] = {{0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0.7f, 0.6f, 0.6f, 1}};
  const GLfloat jade[3][4] = {{0.135f, 0.2225f, 0.1575f, 1},
                              {0.54f, 0.89f, 0.63f, 1},
                              {0.316228f, 0.316228f, 0.316228f, 1}};
  int i, j;
  glDisable(GL_SHADOWS_LIGHTLAB);
  if (shadows) glEnable(GL_SHADOWS_LIGHTLAB); /* the one line */
  glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_PHONG_LIGHTLAB);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)kWidth / kHeight, 0.1, 100.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.6, 2.6, 6.2, 0.2, -0.4, 0.0, 0.0, 1.0, 0.0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_POSITION, kLight);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, lightless ? black : white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, lightless ? black : white);
  glLightfv(GL_LIGHT1, GL_POSITION, fillFrom);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glLightfv(GL_LIGHT1, GL_SPECULAR, black);
  glLighti(GL_LIGHT1, GL_SHADOWS_LIGHTLAB, GL_FALSE); /* the fill light casts no shadow */
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_LIGHTING);

  /* The floor: 8 × 8 quads of 1 × 1 at y = −1. */
  material(pewter[0], pewter[1], pewter[2], 9.84615f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  for (j = 0; j < 8; ++j) {
    for (i = 0; i < 8; ++i) {
      const GLfloat x = -4.0f + (GLfloat)i, z = -4.0f + (GLfloat)j;
      glVertex3f(x, kFloorY, z + 1.0f);
      glVertex3f(x + 1.0f, kFloorY, z + 1.0f);
      glVertex3f(x + 1.0f, kFloorY, z);
      glVertex3f(x, kFloorY, z);
    }
  }
  glEnd();
  material(redPlastic[0], redPlastic[1], redPlastic[2], 32.0f);
  glPushMatrix();
  glTranslatef(kBall[0], kBall[1], kBall[2]);
  glutSolidSphere(0.7, 48, 24);
  glPopMatrix();
  material(jade[0], jade[1], jade[2], 12.8f);
  glPushMatrix();
  glTranslatef(1.4f, -0.55f, -0.5f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidCube(0.9);
  glPopMatrix();
  glFinish(); /* the frame's end: the shadow maps, then the frame */
}

/* The window pixel of world point p under the current matrices (gluProject's arithmetic). */
static void project(const GLfloat* p, int* x, int* y) {
  GLfloat m[16], q[16], e[4], c[4];
  int k;
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  glGetFloatv(GL_PROJECTION_MATRIX, q);
  for (k = 0; k < 4; ++k) e[k] = m[k] * p[0] + m[4 + k] * p[1] + m[8 + k] * p[2] + m[12 + k];
  for (k = 0; k < 4; ++k) c[k] = q[k] * e[0] + q[4 + k] * e[1] + q[8 + k] * e[2] + q[12 + k] * e[3];
  *x = (int)floor((c[0] / c[3] * 0.5 + 0.5) * kWidth);
  *y = (int)floor((c[1] / c[3] * 0.5 + 0.5) * kHeight);
}

/* Whether pixel (x, y) of a and b are within `levels` in every colour channel. */
static int within(const GLubyte* a, const GLubyte* b, int x, int y, int levels) {
  const size_t at = ((size_t)y * kWidth + (size_t)x) * 4;
  int c;
  for (c = 0; c < 3; ++c) {
    if (abs((int)a[at + c] - (int)b[at + c]) > levels) return 0;
  }
  return 1;
}

int main(int argc, char** argv) {
  static GLubyte local[kWidth * kHeight * 4], lightless[kWidth * kHeight * 4];
  const size_t bytes = sizeof local;
  Offscreen o = offscreenOpen(argc, argv, kWidth, kHeight);
  /* Where the ray from the light through the ball's centre meets the floor, and a floor point
   * the light sees (nothing between them). */
  const GLfloat t = (kLight[1] - kFloorY) / (kLight[1] - kBall[1]);
  const GLfloat inShadow[3] = {kLight[0] + t * (kBall[0] - kLight[0]), kFloorY,
                               kLight[2] + t * (kBall[2] - kLight[2])};
  const GLfloat lit[3] = {-2.0f, kFloorY, 2.0f};
  int sx, sy, lx, ly, ok = 1;
  drawFrame(0, 0);
  memcpy(local, o.pixels, bytes);
  drawFrame(0, 1);
  memcpy(lightless, o.pixels, bytes);
  drawFrame(1, 0);
  project(inShadow, &sx, &sy);
  project(lit, &lx, &ly);
  if (!within(o.pixels, lightless, sx, sy, 0) || within(local, lightless, sx, sy, 8)) {
    fprintf(stderr, "shadows: pixel (%d, %d) is not in the ball's shadow\n", sx, sy);
    ok = 0;
  }
  if (!within(o.pixels, local, lx, ly, 0) || within(local, lightless, lx, ly, 8)) {
    fprintf(stderr, "shadows: pixel (%d, %d) is not lit as without shadows\n", lx, ly);
    ok = 0;
  }
  return offscreenClose(&o, "shadows") == 0 && ok ? 0 : 1;
}
