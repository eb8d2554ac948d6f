/* Selection and feedback's errors (GL 1.1 §5.2, §5.3, GL 2.1 §2.5): glRenderMode with a bad mode
 * or without a buffer, glSelectBuffer and glFeedbackBuffer in their own mode and with bad
 * sizes, types or pointers, glLoadName on an empty stack, glPushName past
 * GL_MAX_NAME_STACK_DEPTH (64) and glPopName on an empty stack, every command between
 * glBegin/glEnd; the name commands ignored outside GL_SELECT and glPassThrough outside
 * GL_FEEDBACK; hit records written by the name commands, the pending one before an overflow. */
#include <stddef.h>

#include "harness.h"

static GLuint hits[512];
static GLfloat feedback[64];

static void point(float z) {
  glBegin(GL_POINTS);
  glVertex3f(1.0f, 1.0f, z);
  glEnd();
}

static void logHitBuffer(const char* label, GLint n) {
  GLint v[16];
  int i;
  logInts(label, 1, &n);
  for (i = 0; i < 16; ++i) v[i] = (GLint)(hits[i] >> 1); /* depths halved: no sign wrap */
  logInts("  buffer / 2", 16, v);
}

static void draw(void) {
  GLint v[2];
  int i;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  v[0] = glRenderMode(0x1234);
  logInts("glRenderMode(bad) returns", 1, v);
  expectError("glRenderMode(bad)", GL_INVALID_ENUM);
  v[0] = glRenderMode(GL_SELECT);
  logInts("glRenderMode(GL_SELECT) without a buffer returns", 1, v);
  expectError("glRenderMode(GL_SELECT) without a buffer", GL_INVALID_OPERATION);
  /* GL: the command is ignored; Mesa 22.3 enters GL_SELECT all the same (docs/gl.md). */
  glGetIntegerv(GL_RENDER_MODE, v);
  logInfoInts("RENDER_MODE after it (Mesa: GL_SELECT)", 1, v);
  glRenderMode(GL_RENDER);
  v[0] = glRenderMode(GL_FEEDBACK);
  logInts("glRenderMode(GL_FEEDBACK) without a buffer returns", 1, v);
  expectError("glRenderMode(GL_FEEDBACK) without a buffer", GL_INVALID_OPERATION);
  glRenderMode(GL_RENDER);
  logError("back to GL_RENDER");

  glSelectBuffer(-1, hits);
  expectError("glSelectBuffer(-1)", GL_INVALID_VALUE);
  glFeedbackBuffer(-1, GL_2D, feedback);
  expectError("glFeedbackBuffer(-1)", GL_INVALID_VALUE);
  glFeedbackBuffer(-1, 0x1234, feedback);
  expectError("glFeedbackBuffer(-1, bad type)", GL_INVALID_VALUE);
  glFeedbackBuffer(4, 0x1234, feedback);
  expectError("glFeedbackBuffer(bad type)", GL_INVALID_ENUM);
  glFeedbackBuffer(4, GL_3D, NULL);
  expectError("glFeedbackBuffer(4, NULL)", GL_INVALID_VALUE);
  glFeedbackBuffer(0, GL_3D, NULL);
  expectError("glFeedbackBuffer(0, NULL)", GL_NO_ERROR);
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, v);
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, v + 1);
  logInts("FEEDBACK_BUFFER_TYPE SIZE", 2, v);

  /* Outside GL_SELECT the name commands do nothing, not even raise errors. */
  glPopName();
  glLoadName(3);
  glPushName(4);
  glInitNames();
  glPassThrough(1.0f);
  expectError("name commands and glPassThrough in GL_RENDER", GL_NO_ERROR);
  glGetIntegerv(GL_NAME_STACK_DEPTH, v);
  logInts("NAME_STACK_DEPTH in GL_RENDER", 1, v);

  glSelectBuffer(512, hits);
  glRenderMode(GL_SELECT);
  glSelectBuffer(512, hits);
  expectError("glSelectBuffer in GL_SELECT", GL_INVALID_OPERATION);
  glSelectBuffer(-1, hits);
  expectError("glSelectBuffer(-1) in GL_SELECT", GL_INVALID_VALUE);
  glFeedbackBuffer(64, GL_2D, feedback);
  expectError("glFeedbackBuffer in GL_SELECT", GL_NO_ERROR);
  glPassThrough(2.0f);
  expectError("glPassThrough in GL_SELECT", GL_NO_ERROR);
  point(0.0f); /* a hit with an empty stack */
  glLoadName(3);
  expectError("glLoadName on an empty stack", GL_INVALID_OPERATION);
  glPopName(); /* writes the pending hit, then underflows */
  expectError("glPopName on an empty stack", GL_STACK_UNDERFLOW);
  for (i = 0; i < 64; ++i) glPushName((GLuint)i);
  expectError("64 glPushName", GL_NO_ERROR);
  point(0.5f);
  glPushName(99); /* writes the pending hit, then overflows */
  expectError("glPushName past 64", GL_STACK_OVERFLOW);
  glGetIntegerv(GL_NAME_STACK_DEPTH, v);
  logInts("NAME_STACK_DEPTH after the overflow", 1, v);
  glInitNames();
  glPushName(7);
  point(-0.5f);
  glBegin(GL_POINTS);
  glVertex3f(2.0f, 2.0f, -1.0f);
  glLoadName(8);
  glEnd();
  expectError("glLoadName between glBegin and glEnd", GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glPushName(8);
  glEnd();
  expectError("glPushName between glBegin and glEnd", GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glPopName();
  glEnd();
  expectError("glPopName between glBegin and glEnd", GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glInitNames();
  glEnd();
  expectError("glInitNames between glBegin and glEnd", GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glPassThrough(1.0f);
  glEnd();
  expectError("glPassThrough between glBegin and glEnd", GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  v[0] = glRenderMode(GL_RENDER);
  glEnd();
  expectError("glRenderMode between glBegin and glEnd", GL_INVALID_OPERATION);
  logInts("  it returned", 1, v);
  glBegin(GL_POINTS);
  glSelectBuffer(512, hits);
  glEnd();
  expectError("glSelectBuffer between glBegin and glEnd", GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glFeedbackBuffer(64, GL_2D, feedback);
  glEnd();
  expectError("glFeedbackBuffer between glBegin and glEnd", GL_INVALID_OPERATION);
  glGetIntegerv(GL_NAME_STACK_DEPTH, v);
  logInts("NAME_STACK_DEPTH", 1, v);
  logHitBuffer("hits", glRenderMode(GL_RENDER));
  glGetIntegerv(GL_NAME_STACK_DEPTH, v);
  logInts("NAME_STACK_DEPTH in GL_RENDER again", 1, v);

  glFeedbackBuffer(64, GL_2D, feedback);
  glRenderMode(GL_FEEDBACK);
  glFeedbackBuffer(64, GL_2D, feedback);
  expectError("glFeedbackBuffer in GL_FEEDBACK", GL_INVALID_OPERATION);
  glSelectBuffer(512, hits);
  expectError("glSelectBuffer in GL_FEEDBACK", GL_NO_ERROR);
  glPushName(3);
  expectError("glPushName in GL_FEEDBACK", GL_NO_ERROR);
  glGetIntegerv(GL_NAME_STACK_DEPTH, v);
  logInts("NAME_STACK_DEPTH in GL_FEEDBACK", 1, v);
  glPassThrough(5.0f);
  point(0.0f);
  v[0] = glRenderMode(GL_RENDER);
  logInts("feedback values", 1, v);
  logFloats("  buffer", 5, feedback);
  glFeedbackBuffer(4, GL_2D, feedback);
  glRenderMode(GL_FEEDBACK);
  glPassThrough(1.0f);
  glPassThrough(2.0f);
  v[0] = glRenderMode(GL_RENDER);
  v[1] = glRenderMode(GL_RENDER);
  logInts("a buffer exactly full, then GL_RENDER from GL_RENDER", 2, v);
  logError("at the end");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
