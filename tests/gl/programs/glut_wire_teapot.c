/* glutWireTeapot(0.8), lit (each line vertex takes its patch normal) in perspective, rotated so
 * three sides show. Mesa side: freeglut 3.4's 10 x 10 grid per patch drawn as line strips, every
 * patch's columns then its rows; lightlab side: liblightlab-gl's, which must draw the same
 * lines from the same vertices. */
#include "glut_solids.h"
#include "harness.h"
#include "lit_solid.h"

static void wire(void) {
  /* lines are not culled; without the depth test a pixel two lines share takes the later one */
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glutWireTeapot(0.8);
}

static void draw(void) {
  drawLitSolid(wire);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 96, 96, draw);
}
