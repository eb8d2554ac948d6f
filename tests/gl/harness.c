/* See harness.h. Plain C99; the only non-GL dependency is stb_image_write (Debian's libstb). */
#include "harness.h"

#include <GL/osmesa.h>
#include <math.h>
#include <stb_image_write.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(HARNESS_FREEGLUT)
#include "glut_solids.h"
#endif

int harnessAccumBits = 0;

static FILE* values = NULL;
int harnessStencilBits = 0;
static int failures = 0;

const char* harnessErrorName(GLenum e) {
  static char other[16];
  switch (e) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      snprintf(other, sizeof other, "0x%04x", (unsigned)e);
      return other;
  }
}

void logInts(const char* label, int n, const GLint* v) {
  int i;
  fprintf(values, "%s:", label);
  for (i = 0; i < n; ++i) fprintf(values, " %d", (int)v[i]);
  fprintf(values, "\n");
}

void logFloats(const char* label, int n, const GLfloat* v) {
  int i;
  fprintf(values, "%s:", label);
  for (i = 0; i < n; ++i) fprintf(values, " %.9g", (double)v[i]);
  fprintf(values, "\n");
}

void logDoubles(const char* label, int n, const GLdouble* v) {
  int i;
  fprintf(values, "%s:", label);
  for (i = 0; i < n; ++i) fprintf(values, " %.17g", v[i]);
  fprintf(values, "\n");
}

void logBools(const char* label, int n, const GLboolean* v) {
  int i;
  fprintf(values, "%s:", label);
  for (i = 0; i < n; ++i)
    fprintf(values, " %s", v[i] == GL_TRUE ? "GL_TRUE" : v[i] == GL_FALSE ? "GL_FALSE" : "?");
  fprintf(values, "\n");
}

void logText(const char* label, const char* text) {
  fprintf(values, "%s: %s\n", label, text != NULL ? text : "(null)");
}

void logInfo(const char* label, const char* text) {
  fprintf(values, "# %s: %s\n", label, text != NULL ? text : "(null)");
}

void logInfoInts(const char* label, int n, const GLint* v) {
  int i;
  fprintf(values, "# %s:", label);
  for (i = 0; i < n; ++i) fprintf(values, " %d", (int)v[i]);
  fprintf(values, "\n");
}

GLenum logInfoError(const char* label) {
  const GLenum e = glGetError();
  fprintf(values, "# %s: %s\n", label, harnessErrorName(e));
  return e;
}

GLenum logError(const char* label) {
  const GLenum e = glGetError();
  fprintf(values, "%s: %s\n", label, harnessErrorName(e));
  return e;
}

void harnessFail(const char* label, const char* message) {
  fprintf(stderr, "FAIL %s: %s\n", label, message);
  ++failures;
}

void expectError(const char* label, GLenum expected) {
  const GLenum e = logError(label);
  if (e != expected) {
    char m[96];
    snprintf(m, sizeof m, "glGetError() = %s", harnessErrorName(e));
    snprintf(m + strlen(m), sizeof m - strlen(m), ", expected %s", harnessErrorName(expected));
    harnessFail(label, m);
  }
}

void expectPixel(const char* label, int x, int y, int r, int g, int b, int a, int tol) {
  GLubyte p[4] = {0, 0, 0, 0};
  const int want[4] = {r, g, b, a};
  int i;
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  for (i = 0; i < 4; ++i) {
    if (abs((int)p[i] - want[i]) > tol) {
      char m[128];
      snprintf(m, sizeof m, "pixel (%d, %d) = (%d, %d, %d, %d), expected (%d, %d, %d, %d) +- %d", x,
               y, p[0], p[1], p[2], p[3], r, g, b, a, tol);
      harnessFail(label, m);
      return;
    }
  }
}

void expectFloats(const char* label, int n, const GLfloat* got, const GLfloat* want, float tol) {
  int i;
  for (i = 0; i < n; ++i) {
    if (!(fabsf(got[i] - want[i]) <= tol)) {
      char m[128];
      snprintf(m, sizeof m, "[%d] = %.9g, expected %.9g +- %g", i, (double)got[i], (double)want[i],
               (double)tol);
      harnessFail(label, m);
    }
  }
}

void expectInt(const char* label, GLint got, GLint want) {
  if (got != want) {
    char m[64];
    snprintf(m, sizeof m, "%d, expected %d", (int)got, (int)want);
    harnessFail(label, m);
  }
}

int harnessLevel(float c) {
  const float k = c < 0.0f ? 0.0f : c > 1.0f ? 1.0f : c;
  return (int)floorf(k * 255.0f + 0.5f);
}

int harnessRun(int argc, char** argv, int width, int height, HarnessDraw draw) {
  const char* prefix = argc > 1 ? argv[1] : "out";
  char path[4096];
  OSMesaContext context;
  GLubyte* pixels;
  int ok;

#if defined(HARNESS_FREEGLUT)
  {
    /* freeglut's geometry functions exit unless glutInit ran; glutInit opens the X display
     * (the test driver provides an Xvfb). No window is created: drawing goes to OSMesa. */
    int glutArgc = 1;
    char* glutArgv[2];
    glutArgv[0] = argv[0];
    glutArgv[1] = NULL;
    glutInit(&glutArgc, glutArgv);
  }
#endif

  snprintf(path, sizeof path, "%s.txt", prefix);
  values = fopen(path, "w");
  if (values == NULL) {
    fprintf(stderr, "cannot write %s\n", path);
    return 1;
  }
  context = OSMesaCreateContextExt(OSMESA_RGBA, 24, harnessStencilBits, harnessAccumBits, NULL);
  if (context == NULL) {
    fprintf(stderr, "OSMesaCreateContextExt failed\n");
    return 1;
  }
  /* calloc: the buffer starts defined (zero) even where a program draws nothing. */
  pixels = (GLubyte*)calloc((size_t)width * (size_t)height, 4);
  if (pixels == NULL || !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, width, height)) {
    fprintf(stderr, "OSMesaMakeCurrent failed\n");
    return 1;
  }
  draw();
  glFinish();
  if (glGetError() != GL_NO_ERROR) harnessFail("harness", "a GL error was left unchecked");

  snprintf(path, sizeof path, "%s.png", prefix);
  stbi_flip_vertically_on_write(1); /* OSMesa's rows are bottom-up, PNG's top-down */
  ok = stbi_write_png(path, width, height, 4, pixels, width * 4);
  if (!ok) harnessFail("harness", "stbi_write_png failed");
  OSMesaDestroyContext(context);
  free(pixels);
  if (fclose(values) != 0) harnessFail("harness", "writing the values file failed");
  return failures == 0 ? 0 : 1;
}
