/* Textures: glGenTextures, glBindTexture (switching between two), glTexImage2D (GL_RGBA and
 * GL_RGB, 8x8 and 4x2), glTexParameteri (GL_NEAREST / GL_LINEAR, GL_REPEAT / GL_CLAMP_TO_EDGE),
 * glTexEnvi (GL_MODULATE over a lit surface, GL_REPLACE, GL_DECAL), glEnable(GL_TEXTURE_2D),
 * glTexCoord2f / 2fv, glIsTexture and the binding read back. The quads are 32 pixels wide so that
 * texel boundaries fall between pixels, never on a pixel centre (where GL_NEAREST would pick a
 * texel by rounding alone). */
#include "harness.h"

static GLubyte checker[8 * 8 * 4];
static GLubyte stripes[4 * 2 * 3];

static void quad(float x0, float y0, float repeat) {
  const GLfloat t[2] = {repeat, repeat};
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(x0, y0);
  glTexCoord2f(repeat, 0.0f);
  glVertex2f(x0 + 32.0f, y0);
  glTexCoord2fv(t);
  glVertex2f(x0 + 32.0f, y0 + 32.0f);
  glTexCoord2f(0.0f, repeat);
  glVertex2f(x0, y0 + 32.0f);
  glEnd();
}

static void draw(void) {
  GLuint tex[2] = {0, 0};
  GLint binding = -1;
  GLboolean is[3];
  int i;
  for (i = 0; i < 64; ++i) {
    const int on = ((i % 8) + (i / 8)) % 2;
    checker[4 * i] = on ? 255 : 30;
    checker[4 * i + 1] = on ? 220 : 60;
    checker[4 * i + 2] = on ? 40 : 200;
    checker[4 * i + 3] = on ? 255 : 128; /* alpha matters for GL_DECAL */
  }
  for (i = 0; i < 8; ++i) {
    stripes[3 * i] = (GLubyte)(60 * (i % 4) + 40);
    stripes[3 * i + 1] = (GLubyte)(i < 4 ? 200 : 50);
    stripes[3 * i + 2] = 90;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glGenTextures(2, tex);
  is[0] = glIsTexture(tex[0]); /* generated but never bound: not a texture yet */
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  is[1] = glIsTexture(tex[1]);
  is[2] = glIsTexture(tex[1] + 100);
  logBools("IsTexture unbound, bound, never generated", 3, is);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &binding);
  expectInt("binding", (GLint)((GLuint)binding - tex[1]), 0);
  glEnable(GL_TEXTURE_2D);

  /* lit, modulated checker (repeats twice) */
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  quad(0.0f, 0.0f, 2.0f);
  glDisable(GL_LIGHTING);
  /* replace: the texture alone */
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  quad(32.0f, 0.0f, 1.0f);
  /* decal over a colour: blends by the texture's alpha */
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glColor3f(0.0f, 0.0f, 1.0f);
  quad(0.0f, 32.0f, 1.0f);
  /* the other texture, linear, clamped, modulated by a colour */
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glColor3f(1.0f, 1.0f, 0.5f);
  quad(32.0f, 32.0f, 1.5f);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(2, tex);
  /* replace: texel (0..7) of the 8x8 checker at pixel (34, 2): texel (0, 0), off -> (30, 60, 200,
   * 128) */
  expectPixel("replace", 34, 2, 30, 60, 200, 128, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
