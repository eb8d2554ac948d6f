/* glutSolidTeapot(0.8), drawn lit and smooth-shaded in perspective with depth
 * test and a specular highlight, rotated so three sides show. Mesa side: freeglut 3.4's
 * tessellation; lightlab side: liblightlab-gl's, which must be the same triangles. */
#include "glut_solids.h"
#include "harness.h"
#include "lit_solid.h"

static void solid(void) {
  glFrontFace(GL_CW); /* freeglut's teapot patches wind clockwise */
  glutSolidTeapot(0.8);
  glFrontFace(GL_CCW);
}

static void draw(void) {
  drawLitSolid(solid);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 96, 96, draw);
}
