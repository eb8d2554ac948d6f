/* GL_INVALID_OPERATION between glBegin and glEnd (GL 2.1 §2.6.3: only vertex attributes,
 * glMaterial, glCallList(s), glArrayElement, glEvalCoord/Point and glEdgeFlag are allowed):
 * one disallowed call per glBegin/glEnd pair, the error read after glEnd; the call has no
 * effect. glEnd without glBegin, a nested glBegin and glGetError itself inside a pair too. The
 * allowed calls inside a pair raise nothing and take effect (glMaterial). */
#include "harness.h"

#define INSIDE(label, call)                   \
  do {                                        \
    glBegin(GL_TRIANGLES);                    \
    call;                                     \
    glEnd();                                  \
    expectError(label, GL_INVALID_OPERATION); \
  } while (0)

static void draw(void) {
  const GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat shiny = 50.0f;
  GLfloat f[16];
  GLint i[4];
  GLboolean b = GL_FALSE;
  GLubyte pixel[4];
  GLuint tex = 0;
  GLenum inside;
  glEnd();
  expectError("glEnd without glBegin", GL_INVALID_OPERATION);
  INSIDE("glBegin nested", glBegin(GL_POINTS));
  INSIDE("glEnable", glEnable(GL_LIGHTING));
  INSIDE("glDisable", glDisable(GL_DITHER));
  INSIDE("glIsEnabled", b = glIsEnabled(GL_LIGHTING));
  INSIDE("glGetFloatv", glGetFloatv(GL_CURRENT_COLOR, f));
  INSIDE("glGetIntegerv", glGetIntegerv(GL_VIEWPORT, i));
  INSIDE("glGetBooleanv", glGetBooleanv(GL_LIGHTING, &b));
  INSIDE("glGetLightfv", glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f));
  INSIDE("glGetMaterialfv", glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f));
  INSIDE("glLightfv", glLightfv(GL_LIGHT0, GL_AMBIENT, one));
  INSIDE("glLightf", glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f));
  INSIDE("glLightModelfv", glLightModelfv(GL_LIGHT_MODEL_AMBIENT, one));
  INSIDE("glLightModeli", glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE));
  INSIDE("glColorMaterial", glColorMaterial(GL_FRONT, GL_EMISSION));
  INSIDE("glShadeModel", glShadeModel(GL_FLAT));
  INSIDE("glMatrixMode", glMatrixMode(GL_PROJECTION));
  INSIDE("glLoadIdentity", glLoadIdentity());
  INSIDE("glLoadMatrixf", glLoadMatrixf(f));
  INSIDE("glMultMatrixf", glMultMatrixf(f));
  INSIDE("glPushMatrix", glPushMatrix());
  INSIDE("glPopMatrix", glPopMatrix());
  INSIDE("glTranslatef", glTranslatef(1.0f, 0.0f, 0.0f));
  INSIDE("glRotatef", glRotatef(10.0f, 0.0f, 0.0f, 1.0f));
  INSIDE("glScalef", glScalef(2.0f, 2.0f, 2.0f));
  INSIDE("glFrustum", glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 2.0));
  INSIDE("glOrtho", glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, 2.0));
  INSIDE("glViewport", glViewport(0, 0, 4, 4));
  INSIDE("glClearColor", glClearColor(1.0f, 0.0f, 0.0f, 1.0f));
  INSIDE("glClearDepth", glClearDepth(0.5));
  INSIDE("glClear", glClear(GL_COLOR_BUFFER_BIT));
  INSIDE("glDepthFunc", glDepthFunc(GL_ALWAYS));
  INSIDE("glCullFace", glCullFace(GL_FRONT));
  INSIDE("glFrontFace", glFrontFace(GL_CW));
  INSIDE("glFlush", glFlush());
  INSIDE("glFinish", glFinish());
  INSIDE("glReadPixels", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel));
  INSIDE("glNewList", glNewList(5, GL_COMPILE));
  INSIDE("glEndList", glEndList());
  INSIDE("glGenLists", glGenLists(1));
  INSIDE("glDeleteLists", glDeleteLists(1, 1));
  INSIDE("glGenTextures", glGenTextures(1, &tex));
  INSIDE("glBindTexture", glBindTexture(GL_TEXTURE_2D, 0));
  INSIDE("glTexImage2D",
         glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, one));
  INSIDE("glTexParameteri", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
  INSIDE("glTexEnvi", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE));
  INSIDE("glDrawArrays", glDrawArrays(GL_TRIANGLES, 0, 0));
  glBegin(GL_TRIANGLES);
  inside = glGetError(); /* itself an error inside a pair: returns 0 */
  glEnd();
  logText("glGetError inside returned", harnessErrorName(inside));
  expectError("glGetError inside", GL_INVALID_OPERATION);

  /* allowed inside: attributes, glMaterial, glCallList */
  glBegin(GL_TRIANGLES);
  glColor3f(0.5f, 0.5f, 0.5f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glTexCoord2f(0.5f, 0.5f);
  glMaterialf(GL_FRONT, GL_SHININESS, shiny);
  glCallList(77); /* not a list: nothing */
  glEnd();
  expectError("allowed calls", GL_NO_ERROR);

  /* none of the rejected calls took effect */
  b = glIsEnabled(GL_LIGHTING);
  logBools("LIGHTING", 1, &b);
  expectInt("LIGHTING", b, GL_FALSE);
  glGetIntegerv(GL_MATRIX_MODE, i);
  glGetIntegerv(GL_SHADE_MODEL, i + 1);
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, i + 2);
  glGetIntegerv(GL_DEPTH_FUNC, i + 3);
  logInts("MATRIX_MODE SHADE_MODEL STACK_DEPTH DEPTH_FUNC", 4, i);
  glGetFloatv(GL_MODELVIEW_MATRIX, f);
  logFloats("MODELVIEW", 16, f);
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, f);
  logFloats("LIGHT0 AMBIENT", 4, f);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, f);
  logFloats("FRONT SHININESS (set inside: allowed)", 1, f);
  glGetFloatv(GL_CURRENT_COLOR, f);
  logFloats("CURRENT_COLOR", 4, f);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, f);
  logFloats("COLOR_CLEAR_VALUE", 4, f);
  glGetIntegerv(GL_VIEWPORT, i);
  logInts("VIEWPORT", 4, i);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
