/* glLighti / glLightiv and glLightf / glLightfv for every light parameter, read back with
 * glGetLightfv and glGetLightiv: integer colours map to [-1, 1], integer positions, spot
 * directions, exponents, cutoffs and attenuations are taken as they are (GL 2.1 §2.14.2);
 * positions come back in eye space (identity modelview here). */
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

static void logLight(GLenum light, const char* when) {
  int p;
  for (p = 0; p < 10; ++p) {
    GLfloat f[4] = {0, 0, 0, 0};
    GLint i[4] = {0, 0, 0, 0};
    char label[96];
    glGetLightfv(light, kParams[p], f);
    glGetLightiv(light, kParams[p], i);
    sprintf(label, "%s LIGHT%d %s fv", when, (int)(light - GL_LIGHT0), kNames[p]);
    logFloats(label, kSizes[p], f);
    sprintf(label, "%s LIGHT%d %s iv", when, (int)(light - GL_LIGHT0), kNames[p]);
    logInts(label, kSizes[p], i);
  }
}

static void draw(void) {
  const GLint colour[4] = {2147483647, 1073741823, -1073741824, 2147483647};
  const GLint pos[4] = {3, -4, 5, 1};
  const GLint dir[3] = {0, -1, -1};
  const GLfloat colourF[4] = {0.25f, 0.75f, 0.5f, 1.0f};
  const GLfloat posF[4] = {1.5f, 2.5f, -3.5f, 0.0f};
  const GLfloat dirF[3] = {0.3f, -0.2f, -0.9f};
  const GLfloat expF = 12.5f, cutF = 33.3f;
  glLightiv(GL_LIGHT3, GL_AMBIENT, colour);
  glLightiv(GL_LIGHT3, GL_DIFFUSE, colour);
  glLightiv(GL_LIGHT3, GL_SPECULAR, colour);
  glLightiv(GL_LIGHT3, GL_POSITION, pos);
  glLightiv(GL_LIGHT3, GL_SPOT_DIRECTION, dir);
  glLighti(GL_LIGHT3, GL_SPOT_EXPONENT, 17);
  glLighti(GL_LIGHT3, GL_SPOT_CUTOFF, 42);
  glLighti(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 2);
  glLighti(GL_LIGHT3, GL_LINEAR_ATTENUATION, 3);
  glLighti(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 4);
  logLight(GL_LIGHT3, "integer calls");
  glLightfv(GL_LIGHT5, GL_AMBIENT, colourF);
  glLightfv(GL_LIGHT5, GL_DIFFUSE, colourF);
  glLightfv(GL_LIGHT5, GL_SPECULAR, colourF);
  glLightfv(GL_LIGHT5, GL_POSITION, posF);
  glLightfv(GL_LIGHT5, GL_SPOT_DIRECTION, dirF);
  glLightfv(GL_LIGHT5, GL_SPOT_EXPONENT, &expF);
  glLightfv(GL_LIGHT5, GL_SPOT_CUTOFF, &cutF);
  glLightf(GL_LIGHT5, GL_CONSTANT_ATTENUATION, 0.5f);
  glLightf(GL_LIGHT5, GL_LINEAR_ATTENUATION, 0.25f);
  glLightf(GL_LIGHT5, GL_QUADRATIC_ATTENUATION, 0.125f);
  logLight(GL_LIGHT5, "float calls");
  glLighti(GL_LIGHT5, GL_SPOT_CUTOFF, 180); /* 180 is allowed: not a spot */
  logLight(GL_LIGHT5, "cutoff 180");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
