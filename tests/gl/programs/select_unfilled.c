/* Selection and feedback of unfilled polygons (GL 1.1 §5.2, §5.3 with §3.5.4): 48 random scenes
 * of triangles, strips, fans, quads, quad strips and polygons (with a GL_LINES primitive among
 * them), many crossing the view volume and some a user clip plane, under random front and back
 * polygon modes (GL_POINT, GL_LINE, GL_FILL), with random projections, viewports, depth ranges,
 * lighting (one- and two-sided), shade models and culling. Mesa's draw module clips each triangle
 * first, then its unfilled stage writes the flagged edges of each piece as GL_LINE_TOKEN or
 * GL_LINE_RESET_TOKEN (the first line after a primitive that resets the stipple) and its flagged
 * vertices as GL_POINT_TOKEN; an edge made by the view volume is not drawn, one made by a user
 * plane is. Logged: every feedback value (each feedback type in turn) and each hit's names and
 * depths (z = depth / 2^32). The edge flag stays GL_TRUE: Mesa 22.3's feedback and selection lose
 * every edge and vertex once glEdgeFlag is called between glBegin and glEnd, and apply a glEdgeFlag
 * made outside them late (docs/gl.md); gl_test's GlSelect tests hold the edge flags to the spec
 * instead. */
#include <stdio.h>

#define SELECT_SEED 8642u
#include "select_scene.h"

static const GLenum kModes[] = {GL_TRIANGLES,  GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                                GL_QUAD_STRIP, GL_POLYGON,        GL_LINES};
/* Polygons, and a GL_LINES primitive only last; viewports inside the window; polygon modes and
 * a user clip plane. */
static const SceneKind kKind = {kModes, 6, 7, 1, 1};

static void draw(void) {
  int s;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  for (s = 0; s < 48; ++s) runScene(s, &kKind);

  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_CLIP_PLANE0);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
