/* glAccum without an accumulation buffer (the harness's context asks for none): every op is
 * GL_INVALID_OPERATION, glClear(GL_ACCUM_BUFFER_BIT) is not an error, GL_ACCUM_RED_BITS is 0. */
#include "harness.h"

static void draw(void) {
  GLint bits;
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  logInts("ACCUM_RED_BITS", 1, &bits);
  glAccum(GL_ACCUM, 1.0f);
  logError("GL_ACCUM without a buffer");
  glAccum(GL_RETURN, 1.0f);
  logError("GL_RETURN without a buffer");
  glAccum(0x1234, 1.0f);
  logError("a bad op without a buffer");
  glClear(GL_ACCUM_BUFFER_BIT);
  logError("glClear(GL_ACCUM_BUFFER_BIT) without a buffer");
  glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
  logError("glClearAccum without a buffer");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 8, 8, draw);
}
