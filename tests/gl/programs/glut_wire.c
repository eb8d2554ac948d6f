/* GLUT's wire frames: glutWireSphere, Cube, Cone, Torus and the four polyhedra, lit (lines take
 * the current normal of each vertex) in the lit-solid scene, each in a cell of a 4 x 2 grid.
 * Mesa side: freeglut 3.4's line loops and strips; lightlab side: liblightlab-gl's, which must
 * draw the same lines from the same vertices. */
#include "glut_solids.h"
#include "harness.h"
#include "lit_solid.h"

static void cell(int i) {
  glPushMatrix();
  glTranslatef(-1.5f + (float)(i % 4), i < 4 ? 0.55f : -0.55f, 0.0f);
  glScalef(0.4f, 0.4f, 0.4f);
  switch (i) {
    case 0:
      glutWireSphere(1.0, 12, 8);
      break;
    case 1:
      glutWireCube(1.4);
      break;
    case 2:
      glutWireCone(0.9, 1.6, 10, 4);
      break;
    case 3:
      glutWireTorus(0.3, 0.8, 8, 14);
      break;
    case 4:
      glutWireTetrahedron();
      break;
    case 5:
      glutWireOctahedron();
      break;
    case 6:
      glScalef(0.6f, 0.6f, 0.6f);
      glutWireDodecahedron();
      break;
    default:
      glutWireIcosahedron();
      break;
  }
  glPopMatrix();
}

static void wires(void) {
  int i;
  /* Lines are not culled; and without the depth test a pixel two lines share takes the later
   * line's colour in both builds, where depth would decide a tie at a shared vertex by
   * round-off. */
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE); /* the cells are scaled */
  for (i = 0; i < 8; ++i) cell(i);
}

static void draw(void) {
  drawLitSolid(wires);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 192, 96, draw);
}
