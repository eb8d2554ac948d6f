/* Mipmaps against Mesa: six views (one per minification filter: GL_NEAREST, GL_LINEAR and the
 * four GL_*_MIPMAP_*), each a floor receding in perspective and a tilted quad textured with a
 * random mip chain (64 x 16 down to 1 x 1, each level its own random texels, so a wrong level
 * shows), under a random magnification filter and random wraps (GL_CLAMP with a border too).
 * The level of detail changes along the floor from magnified to the 1 x 1 level; llvmpipe
 * computes it per 2 x 2 quad of fragments. Last, a chain missing a level: incomplete, so the
 * quad is drawn untextured. */
#include "harness.h"

static unsigned seed = 777u;

static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed >> 8;
}

static float unit(void) {
  return (float)(next() % 100000u) / 100000.0f;
}

static GLubyte texels[64 * 16 * 4];

static void chain(int skip) {
  int level, w = 64, h = 16, i;
  for (level = 0;; ++level) {
    for (i = 0; i < w * h * 4; ++i) texels[i] = (GLubyte)(next() % 256u);
    if (level != skip) {
      glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
    if (w == 1 && h == 1) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
}

static void draw(void) {
  static const GLenum minFilters[] = {GL_NEAREST,
                                      GL_LINEAR,
                                      GL_NEAREST_MIPMAP_NEAREST,
                                      GL_LINEAR_MIPMAP_NEAREST,
                                      GL_NEAREST_MIPMAP_LINEAR,
                                      GL_LINEAR_MIPMAP_LINEAR};
  static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE};
  static const GLfloat border[4] = {0.9f, 0.1f, 0.6f, 1.0f};
  GLuint tex[7];
  int view;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glGenTextures(7, tex);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  for (view = 0; view < 6; ++view) {
    const float repeat = 2.0f + 6.0f * unit();
    glViewport((view % 3) * 128, (view / 3) * 128, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBindTexture(GL_TEXTURE_2D, tex[view]);
    chain(-1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)minFilters[view]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    (GLint)(next() % 2u ? GL_LINEAR : GL_NEAREST));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[next() % 3u]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[next() % 3u]);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    /* the floor: from just below the eye to far away */
    glBegin(GL_QUADS);
    glTexCoord2f(-0.3f, 0.0f);
    glVertex3f(-2.0f, -1.0f, -1.2f);
    glTexCoord2f(repeat, 0.0f);
    glVertex3f(2.0f, -1.0f, -1.2f);
    glTexCoord2f(repeat, repeat * 4.0f);
    glVertex3f(2.0f, -1.0f, -90.0f);
    glTexCoord2f(-0.3f, repeat * 4.0f);
    glVertex3f(-2.0f, -1.0f, -90.0f);
    glEnd();
    /* a tilted quad above it */
    glTranslatef(0.0f, 0.4f, -4.0f);
    glRotatef(20.0f + 40.0f * unit(), 0.3f, 1.0f, 0.2f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-1.0f, -0.5f, 0.0f);
    glTexCoord2f(1.3f, 0.0f);
    glVertex3f(1.0f, -0.5f, 0.0f);
    glTexCoord2f(1.3f, 1.1f);
    glVertex3f(1.0f, 0.5f, 0.0f);
    glTexCoord2f(0.0f, 1.1f);
    glVertex3f(-1.0f, 0.5f, 0.0f);
    glEnd();
  }
  /* incomplete (level 3 missing): as if texturing were off */
  glViewport(0, 0, 384, 256);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 384.0, 0.0, 256.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glBindTexture(GL_TEXTURE_2D, tex[6]);
  chain(3);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glColor3f(0.2f, 0.8f, 0.4f);
  glTexCoord2f(0.5f, 0.5f);
  glRecti(370, 240, 380, 250);
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(7, tex);
  expectPixel("incomplete", 375, 245, 51, 204, 102, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 384, 256, draw);
}
