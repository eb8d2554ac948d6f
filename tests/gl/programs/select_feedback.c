/* Selection and feedback on random scenes (GL 1.1 §5.2, §5.3): 48 scenes of random points,
 * lines, strips, loops, triangles, strips, fans, quads, quad strips and polygons — many crossing
 * the view volume — under random projections (glOrtho, glFrustum), modelviews, viewports, depth
 * ranges, lighting (one- and two-sided), shade models and culling, drawn once in GL_FEEDBACK
 * (every feedback type in turn, with glPassThrough markers) and once in GL_SELECT (a name per
 * primitive, pushes and pops, a display list holding name commands). Logged: glRenderMode's
 * counts, every feedback value (window coordinates, the lit colours, texture coordinates), each
 * hit's names exactly and its depths as z = depth / 2^32; then buffers too small for the scene
 * (glRenderMode returns -1) and what the context reports in each mode. */
#include <stdio.h>

#define SELECT_SEED 12345u
#include "select_scene.h"

static const GLenum kModes[] = {GL_POINTS,     GL_LINES,          GL_LINE_STRIP,   GL_LINE_LOOP,
                                GL_TRIANGLES,  GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                                GL_QUAD_STRIP, GL_POLYGON};
/* Every mode; viewports anywhere, some past the window's lower left corner. */
static const SceneKind kKind = {kModes, 10, 10, 0, 0};

static void draw(void) {
  int s, i;
  GLint v[4];
  GLuint list;
  Scene scene;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  for (s = 0; s < 48; ++s) runScene(s, &kKind);

  /* A display list: the name commands and glPassThrough are compiled, glRenderMode and the
   * buffers' commands are not. */
  makeScene(&scene, &kKind);
  scene.cull = 0;
  setState(&scene);
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPassThrough(42.0f);
  glPushName(5);
  drawPrim(&scene.prims[0]);
  glLoadName(6);
  drawPrim(&scene.prims[1]);
  glPopName();
  glEndList();
  glGetIntegerv(GL_RENDER_MODE, v);
  logInts("RENDER_MODE after compiling", 1, v);
  glFeedbackBuffer(16384, GL_3D_COLOR, feedback);
  glRenderMode(GL_FEEDBACK);
  glCallList(list);
  logFeedback("list feedback", glRenderMode(GL_RENDER));
  glSelectBuffer(8192, hits);
  glRenderMode(GL_SELECT);
  glInitNames();
  glCallList(list);
  logHits("list hits", glRenderMode(GL_RENDER));

  /* Overflow: -1, and the buffer holds what fitted. */
  glFeedbackBuffer(10, GL_3D, feedback);
  glRenderMode(GL_FEEDBACK);
  for (i = 0; i < PRIMS; ++i) drawPrim(&scene.prims[i]);
  glPassThrough(1.0f);
  v[0] = glRenderMode(GL_RENDER);
  logInts("feedback overflow", 1, v);
  logFloats("  what fitted", 10, feedback);
  glSelectBuffer(5, hits);
  glRenderMode(GL_SELECT);
  glInitNames();
  for (i = 0; i < PRIMS; ++i) {
    glPushName((GLuint)i);
    drawPrim(&scene.prims[i]);
  }
  v[0] = glRenderMode(GL_RENDER);
  logInts("select overflow", 1, v);
  logInts("  what fitted: count", 1, (const GLint*)hits);
  v[0] = (GLint)hits[3];
  v[1] = (GLint)hits[4];
  logInts("  names", 2, v);

  /* The mode and the buffers as glGet reports them, and that nothing is drawn or cleared. */
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glFeedbackBuffer(16384, GL_2D, feedback);
  glRenderMode(GL_FEEDBACK);
  glGetIntegerv(GL_RENDER_MODE, v);
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, v + 1);
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, v + 2);
  logInts("RENDER_MODE FEEDBACK_BUFFER_SIZE FEEDBACK_BUFFER_TYPE", 3, v);
  glClear(GL_COLOR_BUFFER_BIT);
  glRenderMode(GL_RENDER);
  glSelectBuffer(8192, hits);
  glRenderMode(GL_SELECT);
  glPushName(1);
  glPushName(2);
  glGetIntegerv(GL_RENDER_MODE, v);
  glGetIntegerv(GL_NAME_STACK_DEPTH, v + 1);
  glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, v + 2);
  glGetIntegerv(GL_SELECTION_BUFFER_SIZE, v + 3);
  logInts("RENDER_MODE NAME_STACK_DEPTH MAX_NAME_STACK_DEPTH SELECTION_BUFFER_SIZE", 4, v);
  glClear(GL_COLOR_BUFFER_BIT);
  glRenderMode(GL_RENDER);
  glGetIntegerv(GL_NAME_STACK_DEPTH, v);
  logInts("NAME_STACK_DEPTH after GL_SELECT", 1, v);
  expectPixel("nothing cleared or drawn in feedback and selection", 10, 10, 0, 0, 0, 0, 0);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
