/* The line and point state as Mesa answers it (issue 28): the ranges and granularities, the
 * stipple's defaults and clamping (glLineStipple clamps its factor to [1, 256], never an
 * error), widths and sizes stored as given, the switches and hints, the errors (a width or
 * size <= 0, any of them between glBegin and glEnd), and the commands compiled into a display
 * list (GL 1.1 §5.4) that take effect only when it is called. */
#include "harness.h"

static void logState(const char* label) {
  GLint i[2];
  GLfloat f[2];
  GLboolean b[3];
  glGetIntegerv(GL_LINE_STIPPLE_PATTERN, i);
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, i + 1);
  logInts(label, 2, i);
  glGetFloatv(GL_LINE_WIDTH, f);
  glGetFloatv(GL_POINT_SIZE, f + 1);
  logFloats(label, 2, f);
  glGetIntegerv(GL_LINE_WIDTH, i);
  glGetIntegerv(GL_POINT_SIZE, i + 1);
  logInts(label, 2, i);
  b[0] = glIsEnabled(GL_LINE_STIPPLE);
  b[1] = glIsEnabled(GL_LINE_SMOOTH);
  b[2] = glIsEnabled(GL_POINT_SMOOTH);
  logBools(label, 3, b);
  glGetIntegerv(GL_LINE_SMOOTH_HINT, i);
  glGetIntegerv(GL_POINT_SMOOTH_HINT, i + 1);
  logInts(label, 2, i);
}

static void draw(void) {
  static const GLenum ranges[] = {GL_LINE_WIDTH_RANGE, GL_ALIASED_LINE_WIDTH_RANGE,
                                  GL_POINT_SIZE_RANGE, GL_ALIASED_POINT_SIZE_RANGE};
  GLfloat f[2];
  GLint i[2];
  GLboolean b[1];
  GLuint list;
  int k;
  for (k = 0; k < 4; ++k) {
    glGetFloatv(ranges[k], f);
    logFloats("range", 2, f);
    glGetIntegerv(ranges[k], i);
    logInts("range int", 2, i);
  }
  glGetFloatv(GL_LINE_WIDTH_GRANULARITY, f);
  glGetFloatv(GL_POINT_SIZE_GRANULARITY, f + 1);
  logFloats("granularity", 2, f);
  logState("defaults");
  glLineStipple(0, 0x1234);
  logState("factor 0");
  glLineStipple(300, 0xabcd);
  logState("factor 300");
  glLineStipple(-7, 0x00ff);
  logState("factor -7");
  glGetBooleanv(GL_LINE_STIPPLE_REPEAT, b);
  logBools("repeat bool", 1, b);
  glGetFloatv(GL_LINE_STIPPLE_PATTERN, f);
  logFloats("pattern float", 1, f);
  expectError("stipple", GL_NO_ERROR);
  glLineWidth(2.5f);
  glPointSize(3.5f);
  logState("2.5 3.5");
  glLineWidth(1000.0f);
  glPointSize(999.0f);
  logState("past the ranges");
  glLineWidth(0.0f);
  logError("width 0");
  glLineWidth(-1.0f);
  logError("width -1");
  glPointSize(0.0f);
  logError("size 0");
  glPointSize(-2.0f);
  logError("size -2");
  logState("after errors");
  glEnable(GL_LINE_STIPPLE);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_POINT_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
  logState("enabled");
  glHint(GL_LINE_SMOOTH_HINT, GL_LINE_SMOOTH);
  logError("bad hint mode");
  glBegin(GL_LINES);
  glLineStipple(2, 0x0f0f);
  glEnd();
  logError("stipple in begin");
  glBegin(GL_POINTS);
  glPointSize(4.0f);
  glEnd();
  logError("size in begin");
  glBegin(GL_LINES);
  glLineWidth(4.0f);
  glEnd();
  logError("width in begin");
  logState("after begin");
  glDisable(GL_LINE_STIPPLE);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POINT_SMOOTH);
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glLineStipple(3, 0x5555);
  glLineWidth(6.0f);
  glPointSize(7.0f);
  glEnable(GL_LINE_STIPPLE);
  glEnable(GL_POINT_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_FASTEST);
  glEndList();
  logState("compiled");
  glCallList(list);
  logState("called");
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
