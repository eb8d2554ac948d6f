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
  int s, i;
  Scene scene;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  for (s = 0; s < 48; ++s) {
    char label[64];
    makeScene(&scene, &kKind);
    /* Flat shading's colours where clipping made a vertex are Mesa's leftovers (docs/gl.md):
     * flat scenes report no colours. */
    if (s % 5 >= 2) scene.flat = 0;
    setState(&scene);
    {
      GLint facts[PRIMS + 8];
      facts[0] = scene.perspective;
      facts[1] = scene.lighting;
      facts[2] = scene.twoSide;
      facts[3] = scene.flat;
      facts[4] = scene.cull;
      facts[5] = (GLint)scene.cullFace;
      facts[6] = (GLint)scene.frontFace;
      facts[7] = (GLint)kTypes[s % 5];
      for (i = 0; i < PRIMS; ++i) facts[8 + i] = (GLint)scene.prims[i].mode;
      logInfoInts("perspective lighting twoSide flat cull cullFace frontFace type modes", PRIMS + 8,
                  facts);
      facts[0] = (GLint)scene.fillFront;
      facts[1] = (GLint)scene.fillBack;
      facts[2] = scene.userPlane;
      logInfoInts("fill front, back; user plane", 3, facts);
    }
    glFeedbackBuffer(16384, kTypes[s % 5], feedback);
    glRenderMode(GL_FEEDBACK);
    for (i = 0; i < PRIMS; ++i) {
      glPassThrough((GLfloat)i);
      drawPrim(&scene.prims[i]);
    }
    sprintf(label, "scene %d feedback", s);
    logFeedback(label, glRenderMode(GL_RENDER));

    glSelectBuffer(8192, hits);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1000u + (GLuint)s);
    glPushName(0);
    for (i = 0; i < PRIMS; ++i) {
      if (i == 3) {
        glPushName(77);
      }
      glLoadName((GLuint)i);
      drawPrim(&scene.prims[i]);
      if (i == 4) glPopName();
    }
    sprintf(label, "scene %d hits", s);
    logHits(label, glRenderMode(GL_RENDER));
  }

  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_CLIP_PLANE0);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
