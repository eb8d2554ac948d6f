/* Display lists complete (GL 1.1 §5.4, issue 28): one list compiles a call of every kind of
 * GL 1.1 command (and the 1.2–1.3 ones the library takes) that changes state; state_dump.h's
 * whole state is logged after the compile (the commands §5.4 executes immediately — client
 * state, the pixel store, select/feedback buffers, object names, proxies — have changed, no
 * other), after glCallList (all of them have), and after a second list compiled under
 * GL_COMPILE_AND_EXECUTE; glNewList inside a list, and a list that draws with the state it
 * compiled (the picture). Both builds must log the same. */
#include <stdlib.h>

#include "state_dump.h"

static GLfloat vertexArray[16] = {0.1f, 0.1f, 0.9f, 0.1f, 0.9f, 0.9f, 0.1f, 0.9f};
static GLfloat normalArray[16], colorArray[16], texArray[16], indexArray[8];
static GLboolean edgeArray[8];
static GLuint selectBuf[32];
static GLfloat feedbackBuf[32];
static const void* pointers[8] = {vertexArray, normalArray, colorArray,  indexArray,
                                  texArray,    edgeArray,   feedbackBuf, selectBuf};

static void compileEverything(void) {
  static const GLfloat amb[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  static const GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 0.0f};
  static const GLfloat m[16] = {1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0.5f, 0, 0, 1};
  /* row-major: a translation, so the texture matrix stays affine (projective texture
   * coordinates are interpolated differently here: docs/gl.md, Texturing) */
  static const GLfloat mt[16] = {1, 0, 0, 0.25f, 0, 1, 0, 0.5f, 0, 0, 1, 0, 0, 0, 0, 1};
  static const GLdouble plane[4] = {1.0, -1.0, 0.5, 0.25};
  static const GLubyte texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 9, 9, 9};
  static const GLuint prio[1] = {3};
  static const GLclampf prioValue[1] = {0.25f};
  GLuint names[2];
  /* current attributes */
  glColor4f(0.5f, 0.25f, 0.125f, 0.75f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glTexCoord4f(0.5f, 0.25f, 0.0f, 2.0f);
  glIndexf(7.0f);
  glEdgeFlag(GL_FALSE);
  glRasterPos3f(0.25f, 0.5f, 0.0f);
  /* lighting */
  glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
  glMaterialf(GL_BACK, GL_SHININESS, 17.0f);
  glLightfv(GL_LIGHT3, GL_POSITION, pos);
  glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 45.0f);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glColorMaterial(GL_BACK, GL_SPECULAR);
  glShadeModel(GL_FLAT);
  /* switches and hints */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT3);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glEnable(GL_NORMALIZE);
  glEnable(GL_AUTO_NORMAL);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glHint(GL_FOG_HINT, GL_FASTEST);
  /* framebuffer control and per-fragment state */
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  /* not glClearIndex: Mesa 22.3 replays it from a list with the float's bits read as an
   * integer (glClearIndex(3) from a list sets 1077936128); here it sets 3 (docs/gl.md) */
  glClearDepth(0.5);
  glClearStencil(5);
  glClearAccum(0.5f, 0.25f, 0.0f, 1.0f);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glIndexMask(0xf0u);
  glDepthMask(GL_FALSE);
  glStencilMask(0x0fu);
  glDepthFunc(GL_GEQUAL);
  glDepthRange(0.25, 0.75);
  glViewport(2, 3, 20, 21);
  glScissor(1, 2, 30, 31);
  glAlphaFunc(GL_GREATER, 0.25f);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  glBlendEquation(GL_FUNC_SUBTRACT);
  glBlendColor(0.5f, 0.5f, 0.25f, 1.0f);
  glLogicOp(GL_XOR);
  glStencilFunc(GL_EQUAL, 3, 0x7u);
  glStencilOp(GL_INCR, GL_DECR, GL_INVERT);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.5f);
  glFogfv(GL_FOG_COLOR, amb);
  glFrontFace(GL_CW);
  glCullFace(GL_FRONT);
  glPointSize(3.0f);
  glLineWidth(2.0f);
  glDrawBuffer(GL_FRONT_LEFT);
  glReadBuffer(GL_FRONT_LEFT);
  glSampleCoverage(0.5f, GL_TRUE);
  /* transformation */
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_TEXTURE);
  glLoadMatrixf(m);
  glMultTransposeMatrixf(mt);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glTranslatef(0.5f, 0.0f, 0.0f);
  glScalef(1.0f, 2.0f, 1.0f);
  glClipPlane(GL_CLIP_PLANE2, plane);
  glEnable(GL_CLIP_PLANE2);
  /* texturing */
  glBindTexture(GL_TEXTURE_2D, 7);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
  glPrioritizeTextures(1, prio, prioValue);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glMultiTexCoord2f(GL_TEXTURE0, 0.75f, 0.5f);
  /* pixels (after the texture: GL applies pixel transfer to glTexImage when the list runs,
   * which liblightlab-gl does not yet — texpix's part of issue 28) */
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelZoom(2.0f, -1.0f);
  /* evaluators, lists, names */
  glMapGrid1f(7, 0.0f, 2.0f);
  glMapGrid2f(3, 0.0f, 1.0f, 4, -1.0f, 1.0f);
  glListBase(11);
  glInitNames();
  glPassThrough(1.0f);
  /* executed immediately (GL 1.1 §5.4) */
  glVertexPointer(2, GL_FLOAT, 8, vertexArray);
  glNormalPointer(GL_FLOAT, 0, normalArray);
  glColorPointer(4, GL_FLOAT, 0, colorArray);
  glTexCoordPointer(2, GL_FLOAT, 0, texArray);
  glIndexPointer(GL_FLOAT, 0, indexArray);
  glEdgeFlagPointer(0, edgeArray);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_PACK_ROW_LENGTH, 9);
  glSelectBuffer(32, selectBuf);
  glFeedbackBuffer(32, GL_3D, feedbackBuf);
  glGenTextures(2, names);
  glClientActiveTexture(GL_TEXTURE0);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logText("glIsList(list being compiled)", glIsList(1) ? "GL_TRUE" : "GL_FALSE");
  logText("glIsTexture(7) while compiling", glIsTexture(7) ? "GL_TRUE" : "GL_FALSE");
  logText("glIsEnabled(GL_LIGHTING) while compiling",
          glIsEnabled(GL_LIGHTING) ? "GL_TRUE" : "GL_FALSE");
  logError("error while compiling");
  glNewList(2, GL_COMPILE);
  logError("glNewList inside glNewList");
}

static void draw(void) {
  GLint v[2];
  dumpState("initial", pointers);
  glNewList(1, GL_COMPILE);
  compileEverything();
  glGetIntegerv(GL_LIST_INDEX, v);
  glGetIntegerv(GL_LIST_MODE, v + 1);
  logInts("GL_LIST_INDEX, GL_LIST_MODE while compiling", 2, v);
  glEndList();
  logError("after glEndList");
  dumpState("compiled", pointers);
  glCallList(1);
  logError("after glCallList");
  dumpState("called", pointers);
  /* GL_COMPILE_AND_EXECUTE: executed as compiled, and again from the list */
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glNewList(3, GL_COMPILE_AND_EXECUTE);
  glColor3f(0.0f, 1.0f, 0.5f);
  glEnable(GL_FOG);
  glTranslatef(0.0f, 0.25f, 0.0f);
  glIndexi(4);
  glEdgeFlag(GL_TRUE);
  glEndList();
  dumpState("compiled and executed", pointers);
  glCallList(3);
  dumpState("called again", pointers);
  /* a list that draws with what it set up: a lit, fogged, textured, clipped quad */
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_TEXTURE_GEN_S);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glViewport(0, 0, 32, 32);
  glNewList(4, GL_COMPILE);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(0.1f, 0.1f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex2f(0.9f, 0.1f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex2f(0.9f, 0.9f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex2f(0.1f, 0.9f);
  glEnd();
  glEndList();
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(4);
  logError("after drawing");
  glGetError();
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 32, 32, draw);
}
