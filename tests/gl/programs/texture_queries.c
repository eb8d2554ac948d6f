/* Texture state read back against Mesa: glGetTexParameter{f,i}v (filters, wraps, the border
 * colour in both forms, priority, residency), glGetTexLevelParameter{f,i}v of defined and
 * undefined levels of 1D and 2D textures in several internal formats and of proxies (fitting,
 * too large), glGetTexEnv{f,i}v, glGetTexGen{d,f,i}v (eye planes stored through the modelview),
 * glPrioritizeTextures and glAreTexturesResident, the bindings; the errors of misuse (scalar
 * border colour, a 1D name bound to 2D, sub-images of undefined levels or outside them, texgen's
 * sphere map for r); and which commands a display list compiles (priorities and parameters) or
 * runs at once (proxies). */
#include <stdio.h>

#include "harness.h"

static void logTexParameters(const char* label, GLenum target) {
  static const GLenum pnames[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER,
                                  GL_TEXTURE_WRAP_S,     GL_TEXTURE_WRAP_T,
                                  GL_TEXTURE_PRIORITY,   GL_TEXTURE_RESIDENT};
  GLint iv[10];
  GLfloat fv[10];
  char name[96];
  int k;
  for (k = 0; k < 6; ++k) {
    glGetTexParameteriv(target, pnames[k], &iv[k]);
    glGetTexParameterfv(target, pnames[k], &fv[k]);
  }
  glGetTexParameteriv(target, GL_TEXTURE_BORDER_COLOR, &iv[6]);
  glGetTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, &fv[6]);
  snprintf(name, sizeof name, "%s int", label);
  logInts(name, 10, iv);
  snprintf(name, sizeof name, "%s float", label);
  logFloats(name, 10, fv);
}

static void logLevel(const char* label, GLenum target, GLint level) {
  static const GLenum pnames[] = {GL_TEXTURE_WIDTH,          GL_TEXTURE_HEIGHT,
                                  GL_TEXTURE_BORDER,         GL_TEXTURE_INTERNAL_FORMAT,
                                  GL_TEXTURE_RED_SIZE,       GL_TEXTURE_GREEN_SIZE,
                                  GL_TEXTURE_BLUE_SIZE,      GL_TEXTURE_ALPHA_SIZE,
                                  GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE};
  GLint iv[10];
  GLfloat fv[10];
  char name[96];
  int k;
  for (k = 0; k < 10; ++k) {
    iv[k] = -1;
    fv[k] = -1.0f;
    glGetTexLevelParameteriv(target, level, pnames[k], &iv[k]);
    glGetTexLevelParameterfv(target, level, pnames[k], &fv[k]);
  }
  snprintf(name, sizeof name, "%s level %d", label, level);
  logInts(name, 10, iv);
  logFloats(name, 10, fv);
}

static void draw(void) {
  static const GLint formats[] = {
      GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY, GL_RGBA8, GL_RGB8,
      3,       4};
  static const GLubyte texels[16 * 16 * 4] = {0};
  const GLfloat border[4] = {0.25f, 1.5f, -0.5f, 0.75f};
  const GLint iborder[4] = {0x40000000, 0x7fffffff, -5, 0x20000000};
  const GLfloat envColor[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  const GLfloat plane[4] = {1.0f, 2.0f, 3.0f, 4.0f};
  const GLdouble dplane[4] = {0.5, -1.0, 0.25, 2.0};
  const GLint iplane[4] = {3, 0, -2, 1};
  const GLclampf priorities[3] = {0.5f, 2.0f, -1.0f};
  GLuint tex[3], list;
  GLboolean resident[3] = {GL_FALSE, GL_FALSE, GL_FALSE}, all;
  GLint iv[4];
  GLfloat fv[4];
  GLdouble dv[4];
  int k;

  glGenTextures(3, tex);
  /* defaults of a fresh 2D texture */
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  logTexParameters("2D defaults", GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.3f);
  logTexParameters("2D set", GL_TEXTURE_2D);
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, iborder);
  logTexParameters("2D integer border", GL_TEXTURE_2D);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0.5f);
  logError("scalar border colour");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, 0x1234);
  logError("bad wrap");

  /* levels of several internal formats */
  for (k = 0; k < 10; ++k) {
    char label[32];
    glTexImage2D(GL_TEXTURE_2D, 0, formats[k], 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    snprintf(label, sizeof label, "2D format %d", k);
    logLevel(label, GL_TEXTURE_2D, 0);
  }
  glTexImage2D(GL_TEXTURE_2D, 2, GL_RGB, 2, 1, 0, GL_RGB, GL_FLOAT, NULL);
  logLevel("2D", GL_TEXTURE_2D, 1); /* undefined */
  logLevel("2D", GL_TEXTURE_2D, 2);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 20, GL_TEXTURE_WIDTH, iv);
  logError("level 20");
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_PRIORITY, iv);
  logError("level pname");
  glGetTexLevelParameteriv(GL_TEXTURE_ENV, 0, GL_TEXTURE_WIDTH, iv);
  logError("level target");

  /* sub-images: inside, outside, undefined level */
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("sub-image inside");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 1, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("sub-image outside");
  glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("sub-image of an undefined level");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_DOUBLE, texels);
  logError("sub-image type");

  /* proxies: one that fits, one too large, then the 1D proxy */
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logLevel("proxy 2D fits", GL_PROXY_TEXTURE_2D, 0);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 1 << 15, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  logError("proxy too large");
  logLevel("proxy 2D too large", GL_PROXY_TEXTURE_2D, 0);
  glTexImage1D(GL_PROXY_TEXTURE_1D, 1, GL_LUMINANCE, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, NULL);
  logLevel("proxy 1D", GL_PROXY_TEXTURE_1D, 1);
  glGetTexParameteriv(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, iv);
  logError("parameters of a proxy");

  /* 1D: a name of its own; binding a 2D name to 1D fails */
  glBindTexture(GL_TEXTURE_1D, tex[1]);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logLevel("1D", GL_TEXTURE_1D, 0);
  logTexParameters("1D", GL_TEXTURE_1D);
  glBindTexture(GL_TEXTURE_1D, tex[0]);
  logError("2D name bound to 1D");
  glGetIntegerv(GL_TEXTURE_BINDING_1D, iv);
  expectInt("1D binding", iv[0], (GLint)tex[1]);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexImage1D(GL_TEXTURE_2D, 0, GL_RGB, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  logError("1D image to the 2D target");

  /* the environment */
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
  logInts("env mode default", 1, iv);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
  logInts("env mode", 1, iv);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
  logFloats("env colour", 4, fv);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iv);
  logInts("env colour int", 4, iv);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
  logInts("env mode add", 1, iv);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_TEXTURE_2D);
  logError("env mode bad");

  /* texgen: modes, planes (the eye plane through the modelview), errors */
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1.0f, -2.0f, 0.5f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glScalef(2.0f, 1.0f, 0.5f);
  glTexGenfv(GL_S, GL_EYE_PLANE, plane);
  glTexGendv(GL_T, GL_OBJECT_PLANE, dplane);
  glTexGeniv(GL_R, GL_EYE_PLANE, iplane);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, (GLfloat)GL_OBJECT_LINEAR);
  glTexGend(GL_Q, GL_TEXTURE_GEN_MODE, (GLdouble)GL_EYE_LINEAR);
  glLoadIdentity();
  for (k = 0; k < 4; ++k) {
    char label[48];
    const GLenum coord = (GLenum)(GL_S + k);
    glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, iv);
    snprintf(label, sizeof label, "texgen %d mode", k);
    logInts(label, 1, iv);
    glGetTexGendv(coord, GL_EYE_PLANE, dv);
    snprintf(label, sizeof label, "texgen %d eye plane", k);
    logDoubles(label, 4, dv);
    glGetTexGenfv(coord, GL_OBJECT_PLANE, fv);
    snprintf(label, sizeof label, "texgen %d object plane", k);
    logFloats(label, 4, fv);
    glGetTexGeniv(coord, GL_EYE_PLANE, iv);
    snprintf(label, sizeof label, "texgen %d eye plane int", k);
    logInts(label, 4, iv);
  }
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  logError("sphere map for r");
  glTexGenf(GL_T, GL_OBJECT_PLANE, 3.0f); /* Mesa: the plane (3, 0, 0, 0) */
  logError("scalar plane");
  glGetTexGenfv(GL_T, GL_OBJECT_PLANE, fv);
  logFloats("scalar plane", 4, fv);
  glTexGeni(GL_S + 4, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  logError("texgen coord");
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_Q);
  {
    GLboolean on[5];
    on[0] = glIsEnabled(GL_TEXTURE_GEN_S);
    on[1] = glIsEnabled(GL_TEXTURE_GEN_T);
    on[2] = glIsEnabled(GL_TEXTURE_GEN_Q);
    glEnable(GL_TEXTURE_1D);
    on[3] = glIsEnabled(GL_TEXTURE_1D);
    glGetBooleanv(GL_TEXTURE_GEN_S, &on[4]);
    logBools("enables", 5, on);
  }

  /* priorities and residency; a display list compiles priorities and parameters, runs proxies */
  glPrioritizeTextures(3, tex, priorities);
  glBindTexture(GL_TEXTURE_2D, tex[2]);
  logTexParameters("prioritized", GL_TEXTURE_2D);
  all = glAreTexturesResident(3, tex, resident);
  logBools("resident", 1, &all);
  logBools("residences", 3, resident);
  {
    const GLuint withZero[2] = {tex[0], 0};
    all = glAreTexturesResident(2, withZero, resident);
    logBools("resident with 0", 1, &all);
    logError("resident with 0 error");
  }
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  {
    const GLclampf p = 0.125f;
    glPrioritizeTextures(1, &tex[2], &p);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
  }
  glEndList();
  logTexParameters("after compiling", GL_TEXTURE_2D);
  logLevel("proxy after compiling", GL_PROXY_TEXTURE_2D, 0);
  glCallList(list);
  logTexParameters("after calling", GL_TEXTURE_2D);
  glDeleteLists(list, 1);
  glDeleteTextures(3, tex);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 8, 8, draw);
}
