/* glGetFloatv / glGetIntegerv / glGetBooleanv and glIsEnabled over the fixed-function state:
 * every capability the issue lists (LIGHTING, LIGHT0..7, COLOR_MATERIAL, NORMALIZE,
 * RESCALE_NORMAL, DEPTH_TEST, CULL_FACE, TEXTURE_2D) before and after glEnable, the same state
 * through all three glGet types (conversions of GL 2.1 §6.1.2), matrices, stack depths and
 * limits, current colour/normal/texcoord. */
#include <stdio.h>

#include "harness.h"

static const GLenum kCaps[15] = {GL_LIGHTING,   GL_LIGHT0,         GL_LIGHT1,    GL_LIGHT2,
                                 GL_LIGHT3,     GL_LIGHT4,         GL_LIGHT5,    GL_LIGHT6,
                                 GL_LIGHT7,     GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL,
                                 GL_DEPTH_TEST, GL_CULL_FACE,      GL_TEXTURE_2D};

static void logCaps(const char* when) {
  GLboolean is[15], b[15];
  GLint i[15];
  GLfloat f[15];
  char label[64];
  int k;
  for (k = 0; k < 15; ++k) {
    is[k] = glIsEnabled(kCaps[k]);
    glGetBooleanv(kCaps[k], &b[k]);
    glGetIntegerv(kCaps[k], &i[k]);
    glGetFloatv(kCaps[k], &f[k]);
  }
  sprintf(label, "%s glIsEnabled", when);
  logBools(label, 15, is);
  sprintf(label, "%s glGetBooleanv", when);
  logBools(label, 15, b);
  sprintf(label, "%s glGetIntegerv", when);
  logInts(label, 15, i);
  sprintf(label, "%s glGetFloatv", when);
  logFloats(label, 15, f);
}

/* one state through the three typed getters */
static void logAll(const char* name, GLenum pname, int n) {
  GLfloat f[16];
  GLint i[16];
  GLboolean b[16];
  char label[64];
  glGetFloatv(pname, f);
  glGetIntegerv(pname, i);
  glGetBooleanv(pname, b);
  sprintf(label, "%s f", name);
  logFloats(label, n, f);
  sprintf(label, "%s i", name);
  logInts(label, n, i);
  sprintf(label, "%s b", name);
  logBools(label, n, b);
}

static void draw(void) {
  int k;
  logCaps("default");
  for (k = 0; k < 15; ++k) glEnable(kCaps[k]);
  logCaps("enabled");
  for (k = 0; k < 15; k += 2) glDisable(kCaps[k]);
  logCaps("every other disabled");
  for (k = 0; k < 15; ++k) glDisable(kCaps[k]);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-2.0, 2.0, -1.0, 1.0, 0.5, 5.0);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.25f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  glRotatef(33.0f, 0.2f, 0.3f, 0.9f);
  glPushMatrix();
  glColor4f(0.1f, 0.7f, 1.5f, -0.5f); /* the current colour is not clamped (GL 2.1 §2.7) */
  glNormal3f(2.0f, -3.0f, 0.5f);
  glTexCoord2f(0.25f, 0.75f);
  logAll("MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16);
  logAll("PROJECTION_MATRIX", GL_PROJECTION_MATRIX, 16);
  logAll("TEXTURE_MATRIX", GL_TEXTURE_MATRIX, 16);
  logAll("MATRIX_MODE", GL_MATRIX_MODE, 1);
  logAll("MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, 1);
  logAll("PROJECTION_STACK_DEPTH", GL_PROJECTION_STACK_DEPTH, 1);
  logAll("MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, 1);
  logAll("MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, 1);
  logAll("MAX_LIGHTS", GL_MAX_LIGHTS, 1);
  logAll("CURRENT_COLOR", GL_CURRENT_COLOR, 4);
  logAll("CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
  logAll("CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4);
  logAll("VIEWPORT", GL_VIEWPORT, 4);
  logAll("DEPTH_RANGE", GL_DEPTH_RANGE, 2);
  logAll("SHADE_MODEL", GL_SHADE_MODEL, 1);
  logAll("FRONT_FACE", GL_FRONT_FACE, 1);
  logAll("CULL_FACE_MODE", GL_CULL_FACE_MODE, 1);
  logAll("DEPTH_FUNC", GL_DEPTH_FUNC, 1);
  logAll("DEPTH_WRITEMASK", GL_DEPTH_WRITEMASK, 1);
  logAll("COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4);
  logAll("LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
  logAll("COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE, 1);
  logAll("COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER, 1);
  logAll("TEXTURE_BINDING_2D", GL_TEXTURE_BINDING_2D, 1);
  /* The sizes as set (drawn clamped to the implementation's range, which differs: recorded). */
  logAll("POINT_SIZE default", GL_POINT_SIZE, 1);
  logAll("LINE_WIDTH default", GL_LINE_WIDTH, 1);
  glPointSize(4.5f);
  glLineWidth(2.0f);
  logAll("POINT_SIZE 4.5", GL_POINT_SIZE, 1);
  logAll("LINE_WIDTH 2", GL_LINE_WIDTH, 1);
  {
    GLfloat range[2];
    glGetFloatv(GL_POINT_SIZE_RANGE, range);
    logInfo("POINT_SIZE_RANGE", range[0] == 1.0f ? "from 1" : "not from 1");
    glGetFloatv(GL_LINE_WIDTH_RANGE, range);
    logInfo("LINE_WIDTH_RANGE", range[0] == 1.0f ? "from 1" : "not from 1");
  }
  glPointSize(1.0f);
  glLineWidth(1.0f);
  glPopMatrix();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
