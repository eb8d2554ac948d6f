/* glutSolidCone(base 0.8, height 1.6, 20 slices, 6 stacks) around +y, drawn lit and smooth-shaded
 * in perspective with depth test and a specular highlight, rotated so three sides show. Mesa side:
 * freeglut 3.4's tessellation; lightlab side: liblightlab-gl's, which must be the same triangles.
 */
#include "glut_solids.h"
#include "harness.h"
#include "lit_solid.h"

static void solid(void) {
  glTranslatef(0.0f, -0.7f, 0.0f);
  glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
  glutSolidCone(0.8, 1.6, 20, 6);
}

static void draw(void) {
  drawLitSolid(solid);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 96, 96, draw);
}
