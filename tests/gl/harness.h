/* The harness every tests/gl program runs in: an OSMesa context of width x height (RGBA,
 * 24-bit depth), the program's draw function, then the image as a PNG (<prefix>.png, top row
 * first) and the values it logged (<prefix>.txt, one "label: v1 v2 ..." line each). The same
 * source links against Mesa (OSMesa) and against liblightlab-gl; gl_programs_test compares the
 * two. Hand-computed probes (harnessExpect*) fail the program, in either build, when violated. */
#ifndef LIGHTLAB_TESTS_GL_HARNESS_H
#define LIGHTLAB_TESTS_GL_HARNESS_H

#include <GL/gl.h>

typedef void (*HarnessDraw)(void);

/* Accumulation buffer bits harnessRun's context asks for (OSMesaCreateContextExt's accumBits);
 * 0 (none) unless a program sets it before harnessRun. */
extern int harnessAccumBits;
/* The stencil bits harnessRun asks OSMesa for (default 0); set before calling it. */
extern int harnessStencilBits;

/* Runs draw in a fresh current context of width x height and writes <prefix>.png and
 * <prefix>.txt, prefix = argv[1] (default: "out"). Returns the process exit status: 0, or 1
 * when context creation, a probe or a file write failed (the reason goes to stderr). */
int harnessRun(int argc, char** argv, int width, int height, HarnessDraw draw);

/* Logged values, compared between the two builds: integers and names exactly, floats within
 * 1e-5 relative (1e-6 absolute near zero). */
void logInts(const char* label, int n, const GLint* v);
void logFloats(const char* label, int n, const GLfloat* v);
void logDoubles(const char* label, int n, const GLdouble* v);
void logBools(const char* label, int n, const GLboolean* v);
void logText(const char* label, const char* text);
/* Not compared (e.g. glGetString(GL_RENDERER), or where Mesa departs from the spec and the
 * proof records rather than requires its answer): the line starts with '#'. */
void logInfo(const char* label, const char* text);
void logInfoInts(const char* label, int n, const GLint* v);
/* glGetError() logged as info (not compared); returns it. */
GLenum logInfoError(const char* label);
/* glGetError() as its name (GL_NO_ERROR, GL_INVALID_ENUM, ...), logged. */
GLenum logError(const char* label);

/* The name of a GL error code ("GL_INVALID_ENUM"), or "0x...." for others. */
const char* harnessErrorName(GLenum e);

/* Probes: each logs nothing extra but fails the run (stderr names the label) when violated. */
/* glGetError() must equal expected; the error is logged under label as well. */
void expectError(const char* label, GLenum expected);
/* The pixel at window coordinates (x, y) (y = 0 the bottom row), read with glReadPixels, is
 * (r, g, b, a) within tol levels per channel. */
void expectPixel(const char* label, int x, int y, int r, int g, int b, int a, int tol);
/* got[i] == want[i] within tol (absolute), i < n. */
void expectFloats(const char* label, int n, const GLfloat* got, const GLfloat* want, float tol);
void expectInt(const char* label, GLint got, GLint want);
/* Fails the run with a message. */
void harnessFail(const char* label, const char* message);

/* The clamp GL applies when writing a colour in [0, 1] to an 8-bit buffer: round(255 c). */
int harnessLevel(float c);

#endif
