/* Matrix stack overflow and underflow (GL 2.1 §2.11.2): push up to GL_MAX_*_STACK_DEPTH on the
 * modelview, projection and texture stacks, one push more is GL_STACK_OVERFLOW and changes
 * nothing; pop back to 1, one pop more is GL_STACK_UNDERFLOW. The depths, limits and the top
 * matrix are logged at each step. */
#include <stdio.h>

#include "harness.h"

static void exercise(GLenum mode, GLenum depthName, GLenum maxName, GLenum matrixName,
                     const char* name) {
  GLint max = 0, depth = 0, k;
  GLfloat m[16];
  char label[96];
  glMatrixMode(mode);
  glGetIntegerv(maxName, &max);
  sprintf(label, "%s max depth", name);
  logInts(label, 1, &max);
  glLoadIdentity();
  glPopMatrix();
  sprintf(label, "%s pop at depth 1", name);
  expectError(label, GL_STACK_UNDERFLOW);
  for (k = 1; k < max; ++k) {
    glTranslatef(1.0f, 0.0f, 0.0f);
    glPushMatrix();
  }
  sprintf(label, "%s %d pushes", name, (int)(max - 1));
  expectError(label, GL_NO_ERROR);
  glGetIntegerv(depthName, &depth);
  sprintf(label, "%s depth full", name);
  logInts(label, 1, &depth);
  expectInt(label, depth, max);
  glScalef(2.0f, 2.0f, 2.0f);
  glPushMatrix();
  sprintf(label, "%s push past the limit", name);
  expectError(label, GL_STACK_OVERFLOW);
  glGetIntegerv(depthName, &depth);
  glGetFloatv(matrixName, m);
  sprintf(label, "%s depth after overflow", name);
  logInts(label, 1, &depth);
  sprintf(label, "%s top after overflow", name);
  logFloats(label, 16, m);
  for (k = 1; k < max; ++k) glPopMatrix();
  sprintf(label, "%s pops back to 1", name);
  expectError(label, GL_NO_ERROR);
  glGetFloatv(matrixName, m);
  sprintf(label, "%s top at depth 1", name);
  logFloats(label, 16, m);
  glPopMatrix();
  sprintf(label, "%s pop past the bottom", name);
  expectError(label, GL_STACK_UNDERFLOW);
  glGetIntegerv(depthName, &depth);
  sprintf(label, "%s depth after underflow", name);
  logInts(label, 1, &depth);
  glLoadIdentity();
}

static void draw(void) {
  exercise(GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH,
           GL_MODELVIEW_MATRIX, "MODELVIEW");
  exercise(GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
           GL_PROJECTION_MATRIX, "PROJECTION");
  exercise(GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, GL_TEXTURE_MATRIX,
           "TEXTURE");
  glMatrixMode(GL_MODELVIEW);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
