/* glGetString: GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS are non-NULL (their text is
 * the implementation's own: logged as info, not compared), GL_VERSION starts "<major>.<minor>"
 * with at least 1.3 (every entry point here is GL 1.3 or older); glFlush and glFinish. */
#include <stdio.h>
#include <string.h>

#include "harness.h"

static void draw(void) {
  static const GLenum names[4] = {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS};
  static const char* labels[4] = {"GL_VENDOR", "GL_RENDERER", "GL_VERSION", "GL_EXTENSIONS"};
  int k, major = 0, minor = 0;
  const char* version;
  for (k = 0; k < 4; ++k) {
    const GLubyte* s = glGetString(names[k]);
    logText(labels[k], s != NULL ? "non-NULL" : "NULL");
    logInfo(labels[k], (const char*)s);
  }
  version = (const char*)glGetString(GL_VERSION);
  if (version == NULL || sscanf(version, "%d.%d", &major, &minor) != 2 || major * 10 + minor < 13)
    harnessFail("GL_VERSION", "not of the form <major>.<minor> >= 1.3");
  logText("GL_VERSION >= 1.3", major * 10 + minor >= 13 ? "yes" : "no");
  glClearColor(0.5f, 0.25f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  glFinish();
  expectPixel("cleared", 1, 1, 128, 64, 191, 255, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
