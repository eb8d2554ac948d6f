/* Selection and feedback of the pixel commands against Mesa on random state (GL 1.1 §5.2,
 * §5.3): 40 rounds, each a random projection (glOrtho, glFrustum), modelview, viewport and depth
 * range, then random glRasterPos calls (inside and outside the view volume) each followed by
 * glBitmap (which moves the raster position), glDrawPixels or glCopyPixels, with random
 * current colours and texture coordinates (through a random texture matrix), run once in
 * GL_FEEDBACK (every feedback type in turn: GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN,
 * GL_COPY_PIXEL_TOKEN with the raster position, colour and texture coordinates) and once in
 * GL_SELECT (a name per raster position; a valid one is a hit at its window z). Logged: the
 * counts, every feedback value, each hit's names exactly and depths as depth / 2^32; nothing
 * may be drawn (the picture stays the clear colour). */
#include <stdio.h>

#include "harness.h"

static unsigned state = 777u;

static float rnd(void) {
  state = state * 1664525u + 1013904223u;
  return (float)(state >> 8) / 16777216.0f;
}

static float range(float lo, float hi) {
  return lo + (hi - lo) * rnd();
}

static int pick(int n) {
  return (int)(rnd() * (float)n) % n;
}

static const GLenum kTypes[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
                                GL_4D_COLOR_TEXTURE};

#define OPS 6

typedef struct {
  float pos[4];
  float color[4];
  float tex[4];
  int op; /* 0 bitmap, 1 draw pixels, 2 copy pixels */
  float move[2];
} Op;

static Op ops[OPS];
static GLfloat feedback[4096];
static GLuint hits[1024];
/* 8 rows of 8 bits, each row padded to GL_UNPACK_ALIGNMENT's default 4 bytes (GL reads 32). */
static const GLubyte kBits[8 * 4] = {0xff, 0, 0, 0, 0x81, 0, 0, 0, 0x81, 0, 0, 0, 0xff, 0, 0, 0,
                                     0x18, 0, 0, 0, 0x18, 0, 0, 0, 0x3c, 0, 0, 0, 0xff, 0, 0, 0};
static const GLubyte kPixels[4 * 4 * 4] = {0};

static void setup(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (pick(2)) {
    glOrtho(-range(1, 3), range(1, 3), -range(1, 3), range(1, 3), -range(1, 4), range(1, 4));
  } else {
    glFrustum(-range(0.3f, 1), range(0.3f, 1), -range(0.3f, 1), range(0.3f, 1), range(0.5f, 1.5f),
              range(4, 12));
  }
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glRotatef(range(-90, 90), 0, 0, 1);
  glScalef(range(0.5f, 2), range(0.5f, 2), 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(range(-0.5f, 0.5f), range(-0.5f, 0.5f), -range(2, 5));
  glRotatef(range(-60, 60), range(-1, 1), range(-1, 1), 1);
  glViewport(pick(20), pick(20), 40 + pick(80), 40 + pick(60));
  glDepthRange(range(0, 0.3f), range(0.7f, 1));
}

static void run(void) {
  int k;
  for (k = 0; k < OPS; ++k) {
    const Op* o = &ops[k];
    glLoadName((GLuint)(k + 1));
    glColor4fv(o->color);
    glTexCoord4f(o->tex[0], o->tex[1], o->tex[2], o->tex[3]); /* (glTexCoord4fv: query's) */
    if (k % 3 == 2) {
      glRasterPos4fv(o->pos);
    } else {
      glRasterPos3fv(o->pos);
    }
    switch (o->op) {
      case 0:
        glBitmap(8, 8, 1.5f, 2.0f, o->move[0], o->move[1], kBits);
        glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, kBits); /* at the moved position */
        break;
      case 1:
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, kPixels);
        break;
      default:
        glCopyPixels(0, 0, 4, 4, GL_COLOR);
        break;
    }
  }
}

static void draw(void) {
  int round, k;
  char label[64];
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  for (round = 0; round < 40; ++round) {
    const GLenum type = kTypes[round % 5];
    GLint n;
    setup();
    for (k = 0; k < OPS; ++k) {
      Op* o = &ops[k];
      o->pos[0] = range(-2.5f, 2.5f);
      o->pos[1] = range(-2.5f, 2.5f);
      o->pos[2] = range(-2.0f, 2.0f);
      o->pos[3] = range(0.5f, 2.0f);
      o->color[0] = rnd(), o->color[1] = rnd(), o->color[2] = rnd(), o->color[3] = rnd();
      o->tex[0] = range(-2, 2), o->tex[1] = range(-2, 2), o->tex[2] = range(-2, 2);
      o->tex[3] = range(0.5f, 2);
      o->op = pick(3);
      o->move[0] = range(-20, 20), o->move[1] = range(-20, 20);
    }
    glFeedbackBuffer(4096, type, feedback);
    glRenderMode(GL_FEEDBACK);
    run();
    glPassThrough(99.0f);
    n = glRenderMode(GL_RENDER);
    sprintf(label, "round %d feedback type 0x%04x count", round, (unsigned)type);
    logInts(label, 1, &n);
    for (k = 0; k < n; k += 8) {
      sprintf(label, "  [%d]", k);
      logFloats(label, n - k < 8 ? n - k : 8, feedback + k);
    }
    glSelectBuffer(1024, hits);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    run();
    n = glRenderMode(GL_RENDER);
    sprintf(label, "round %d hits", round);
    logInts(label, 1, &n);
    {
      int h, at = 0;
      for (h = 0; h < n; ++h) {
        const GLuint names = hits[at];
        GLint v[3];
        GLfloat z[2];
        v[0] = (GLint)names;
        v[1] = names > 0 ? (GLint)hits[at + 3] : -1;
        v[2] = names > 1 ? (GLint)hits[at + 4] : -1;
        z[0] = (GLfloat)((double)hits[at + 1] / 4294967296.0);
        z[1] = (GLfloat)((double)hits[at + 2] / 4294967296.0);
        sprintf(label, "  hit %d names", h);
        logInts(label, 3, v);
        sprintf(label, "  hit %d depths", h);
        logFloats(label, 2, z);
        at += 3 + (int)names;
      }
    }
    logError("round");
  }
  glViewport(0, 0, 128, 96);
  glDepthRange(0.0, 1.0);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 96, draw);
}
