/* The default of every light parameter of all eight lights and of the light model, queried
 * with glGetLightfv / glGetLightiv / glGetFloatv and compared with the spec's table (GL 2.1
 * table 6.11: LIGHT0's diffuse and specular are white, the others' black; position (0,0,1,0),
 * spot direction (0,0,-1), exponent 0, cutoff 180, attenuation 1, 0, 0), and logged for the
 * comparison with Mesa's answers. */
#include <stdio.h>

#include "harness.h"

static const GLenum kParams[10] = {GL_AMBIENT,
                                   GL_DIFFUSE,
                                   GL_SPECULAR,
                                   GL_POSITION,
                                   GL_SPOT_DIRECTION,
                                   GL_SPOT_EXPONENT,
                                   GL_SPOT_CUTOFF,
                                   GL_CONSTANT_ATTENUATION,
                                   GL_LINEAR_ATTENUATION,
                                   GL_QUADRATIC_ATTENUATION};
static const int kSizes[10] = {4, 4, 4, 4, 3, 1, 1, 1, 1, 1};
static const char* kNames[10] = {"AMBIENT",
                                 "DIFFUSE",
                                 "SPECULAR",
                                 "POSITION",
                                 "SPOT_DIRECTION",
                                 "SPOT_EXPONENT",
                                 "SPOT_CUTOFF",
                                 "CONSTANT_ATTENUATION",
                                 "LINEAR_ATTENUATION",
                                 "QUADRATIC_ATTENUATION"};

static void draw(void) {
  int l, p;
  for (l = 0; l < 8; ++l) {
    const GLenum light = (GLenum)(GL_LIGHT0 + l);
    const float on = l == 0 ? 1.0f : 0.0f;
    const GLfloat want[10][4] = {{0, 0, 0, 1},
                                 {on, on, on, 1},
                                 {on, on, on, 1},
                                 {0, 0, 1, 0},
                                 {0, 0, -1, 0},
                                 {0},
                                 {180},
                                 {1},
                                 {0},
                                 {0}};
    for (p = 0; p < 10; ++p) {
      GLfloat f[4] = {-9, -9, -9, -9};
      GLint i[4] = {-9, -9, -9, -9};
      char label[96];
      glGetLightfv(light, kParams[p], f);
      glGetLightiv(light, kParams[p], i);
      sprintf(label, "LIGHT%d %s fv", l, kNames[p]);
      logFloats(label, kSizes[p], f);
      expectFloats(label, kSizes[p], f, want[p], 0.0f);
      sprintf(label, "LIGHT%d %s iv", l, kNames[p]);
      logInts(label, kSizes[p], i);
    }
    {
      GLboolean b = glIsEnabled(light);
      char label[32];
      sprintf(label, "LIGHT%d enabled", l);
      logBools(label, 1, &b);
      expectInt(label, b, GL_FALSE);
    }
  }
  {
    GLfloat f[4];
    const GLfloat want[4] = {0.2f, 0.2f, 0.2f, 1.0f};
    GLboolean b[2];
    GLint control = 0;
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
    logFloats("LIGHT_MODEL_AMBIENT", 4, f);
    expectFloats("LIGHT_MODEL_AMBIENT", 4, f, want, 0.0f);
    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, b);
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, b + 1);
    logBools("LIGHT_MODEL_LOCAL_VIEWER TWO_SIDE", 2, b);
    expectInt("LOCAL_VIEWER", b[0], GL_FALSE);
    expectInt("TWO_SIDE", b[1], GL_FALSE);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &control);
    logInts("LIGHT_MODEL_COLOR_CONTROL", 1, &control);
    expectInt("COLOR_CONTROL", control, GL_SINGLE_COLOR);
    b[0] = glIsEnabled(GL_LIGHTING);
    logBools("LIGHTING", 1, b);
    expectInt("LIGHTING", b[0], GL_FALSE);
  }
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
