/* The random scenes of the selection and feedback programs (select_feedback.c and
 * select_unfilled.c, one translation unit each: everything here is static): a seeded LCG, a
 * scene of PRIMS primitives of up to MAXV vertices under a random projection, modelview,
 * viewport, depth range, lighting, shade model and culling (and, for the unfilled program,
 * polygon modes and a user clip plane), its GL state, a primitive's draw, and the logs of the
 * feedback buffer and of the selection hits. The includer defines SELECT_SEED, the LCG's first
 * state: each program's random sequence, and so its log, is its own. */
#ifndef LIGHTLAB_TESTS_GL_SELECT_SCENE_H
#define LIGHTLAB_TESTS_GL_SELECT_SCENE_H

#include <stdio.h>

#include "harness.h"

static unsigned state = SELECT_SEED;

/* A little LCG: the same numbers in both builds. */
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

static const GLenum kFills[] = {GL_POINT, GL_LINE, GL_FILL};
static const GLenum kTypes[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
                                GL_4D_COLOR_TEXTURE};

#define PRIMS 6
#define MAXV 8

typedef struct {
  GLenum mode;
  int count;
  float p[MAXV][4], c[MAXV][4], n[MAXV][3], t[MAXV][4];
} Prim;

typedef struct {
  int perspective;
  double l, r, b, t, n, f;
  float angle, axis[3], move[3];
  GLint viewport[4];
  double depthNear, depthFar;
  int lighting, twoSide, flat, cull;
  GLenum cullFace, frontFace;
  int unfilled; /* the fields below are set and applied */
  GLenum fillFront, fillBack;
  int userPlane;
  double plane[4];
  float lightDir[4], back[4];
  Prim prims[PRIMS];
} Scene;

/* What a program's scenes draw: primitive i's mode is modes[pick(count)] (the last one's
 * modes[pick(lastCount)]); `inside`: viewports inside the window; `unfilled`: polygon modes and
 * a user clip plane. */
typedef struct {
  const GLenum* modes;
  int count, lastCount;
  int inside, unfilled;
} SceneKind;

static void makeScene(Scene* s, const SceneKind* kind) {
  int i, k, j;
  s->perspective = pick(2);
  if (s->perspective) {
    s->l = range(-1.2f, -0.6f);
    s->r = range(0.6f, 1.2f);
    s->b = range(-1.2f, -0.6f);
    s->t = range(0.6f, 1.2f);
    s->n = range(0.5f, 1.5f);
    s->f = range(4.0f, 8.0f);
    s->move[2] = range(-4.0f, -2.5f);
  } else {
    s->l = -range(1.0f, 2.0f);
    s->r = range(1.0f, 2.0f);
    s->b = -range(1.0f, 2.0f);
    s->t = range(1.0f, 2.0f);
    s->n = -range(0.5f, 2.0f);
    s->f = range(0.5f, 2.0f);
    s->move[2] = range(-0.3f, 0.3f);
  }
  s->move[0] = range(-0.3f, 0.3f);
  s->move[1] = range(-0.3f, 0.3f);
  s->angle = range(0.0f, 180.0f);
  s->axis[0] = range(-1.0f, 1.0f);
  s->axis[1] = range(-1.0f, 1.0f);
  s->axis[2] = range(0.1f, 1.0f);
  if (kind->inside) {
    /* Viewports inside the window: a vertex the clipper makes on the viewport's edge then lies
     * away from window coordinate 0, where the values' relative tolerance would hold float
     * noise of the viewport transform (Mesa's clip-space planes are its own float arithmetic). */
    s->viewport[0] = 4 + pick(3) + pick(20);
    s->viewport[1] = 4 + pick(3) + pick(20);
  } else {
    s->viewport[0] = pick(3) == 0 ? -pick(20) : pick(20);
    s->viewport[1] = pick(3) == 0 ? -pick(20) : pick(20);
  }
  s->viewport[2] = 20 + pick(60);
  s->viewport[3] = 20 + pick(60);
  s->depthNear = pick(2) ? 0.0 : range(0.0f, 0.4f);
  s->depthFar = pick(2) ? 1.0 : range(0.6f, 1.0f);
  if (pick(5) == 0) { /* reversed depth range */
    const double d = s->depthNear;
    s->depthNear = s->depthFar;
    s->depthFar = d;
  }
  s->lighting = pick(2);
  s->twoSide = pick(2);
  s->flat = pick(3) == 0;
  s->cull = pick(3) == 0;
  s->cullFace = pick(3) == 0 ? GL_FRONT : (pick(4) == 0 ? GL_FRONT_AND_BACK : GL_BACK);
  s->frontFace = pick(2) ? GL_CCW : GL_CW;
  s->lightDir[0] = range(-1.0f, 1.0f);
  s->lightDir[1] = range(-1.0f, 1.0f);
  s->lightDir[2] = range(0.2f, 1.0f);
  s->lightDir[3] = 0.0f;
  s->back[0] = range(0.0f, 1.0f);
  s->back[1] = range(0.0f, 1.0f);
  s->back[2] = range(0.0f, 1.0f);
  s->back[3] = 1.0f;
  s->unfilled = kind->unfilled;
  if (kind->unfilled) {
    s->fillFront = kFills[pick(3)];
    s->fillBack = kFills[pick(3)];
    s->userPlane = pick(3) == 0;
    for (k = 0; k < 3; ++k) s->plane[k] = range(-1.0f, 1.0f);
    s->plane[3] = range(-0.5f, 0.5f);
  }
  for (i = 0; i < PRIMS; ++i) {
    Prim* p = &s->prims[i];
    p->mode = kind->modes[i == PRIMS - 1 ? pick(kind->lastCount) : pick(kind->count)];
    p->count = 1 + pick(MAXV);
    for (k = 0; k < p->count; ++k) {
      const float spread = s->perspective ? 1.6f : 2.4f;
      for (j = 0; j < 3; ++j) p->p[k][j] = range(-spread, spread);
      p->p[k][3] = pick(4) == 0 ? range(0.5f, 2.0f) : 1.0f;
      for (j = 0; j < 4; ++j) p->c[k][j] = pick(6) == 0 ? range(-0.5f, 1.5f) : rnd();
      for (j = 0; j < 3; ++j) p->n[k][j] = range(-1.0f, 1.0f);
      /* Away from 0, where the comparison's 1e-6 absolute tolerance would hold a clipped
       * vertex's interpolated coordinate to more than float's ulps of its parameter. */
      for (j = 0; j < 4; ++j) p->t[k][j] = range(1.0f, 3.0f);
    }
  }
}

static void setState(const Scene* s) {
  glViewport(s->viewport[0], s->viewport[1], s->viewport[2], s->viewport[3]);
  glDepthRange(s->depthNear, s->depthFar);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (s->perspective) {
    glFrustum(s->l, s->r, s->b, s->t, s->n, s->f);
  } else {
    glOrtho(s->l, s->r, s->b, s->t, s->n, s->f);
  }
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, s->lightDir);
  glTranslatef(s->move[0], s->move[1], s->move[2]);
  glRotatef(s->angle, s->axis[0], s->axis[1], s->axis[2]);
  if (s->lighting) {
    glEnable(GL_LIGHTING);
  } else {
    glDisable(GL_LIGHTING);
  }
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, s->back);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->twoSide);
  glShadeModel(s->flat ? GL_FLAT : GL_SMOOTH);
  if (s->cull) {
    glEnable(GL_CULL_FACE);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glCullFace(s->cullFace);
  glFrontFace(s->frontFace);
  if (!s->unfilled) return;
  glPolygonMode(GL_FRONT, s->fillFront);
  glPolygonMode(GL_BACK, s->fillBack);
  if (s->userPlane) {
    glClipPlane(GL_CLIP_PLANE0, s->plane);
    glEnable(GL_CLIP_PLANE0);
  } else {
    glDisable(GL_CLIP_PLANE0);
  }
}

static void drawPrim(const Prim* p) {
  int k;
  glBegin(p->mode);
  for (k = 0; k < p->count; ++k) {
    glColor4fv(p->c[k]);
    glNormal3fv(p->n[k]);
    glTexCoord4f(p->t[k][0], p->t[k][1], p->t[k][2], p->t[k][3]);
    glVertex4fv(p->p[k]);
  }
  glEnd();
}

static GLfloat feedback[16384];
static GLuint hits[8192];

static void logFeedback(const char* label, GLint n) {
  char name[96];
  GLint at;
  logInts(label, 1, &n);
  for (at = 0; at < n && at < 16384; at += 8) {
    const int len = n - at < 8 ? n - at : 8;
    sprintf(name, "  %s[%d]", label, at);
    logFloats(name, len, feedback + at);
  }
}

static void logHits(const char* label, GLint n) {
  GLint h, at = 0;
  logInts(label, 1, &n);
  for (h = 0; h < n; ++h) {
    GLint names[80];
    GLdouble z[2];
    const GLint count = (GLint)hits[at];
    GLint k;
    names[0] = count;
    for (k = 0; k < count && k < 70; ++k) names[k + 1] = (GLint)hits[at + 3 + k];
    z[0] = hits[at + 1] / 4294967296.0;
    z[1] = hits[at + 2] / 4294967296.0;
    logInts("  hit names", count + 1, names);
    logDoubles("  hit z min max", 2, z);
    at += 3 + count;
  }
}

/* Scene s of a program's 48: its facts, then drawn once in GL_FEEDBACK (feedback type s % 5,
 * a glPassThrough before each primitive) and once in GL_SELECT (names pushed, loaded and
 * popped), both logged. */
static void runScene(int s, const SceneKind* kind) {
  int i;
  char label[64];
  Scene scene;
  makeScene(&scene, kind);
  /* Flat shading's colours where clipping made a vertex are Mesa's leftovers (docs/gl.md):
   * flat scenes report no colours. */
  if (s % 5 >= 2) scene.flat = 0;
  setState(&scene);
  {
    GLint facts[PRIMS + 8];
    facts[0] = scene.perspective;
    facts[1] = scene.lighting;
    facts[2] = scene.twoSide;
    facts[3] = scene.flat;
    facts[4] = scene.cull;
    facts[5] = (GLint)scene.cullFace;
    facts[6] = (GLint)scene.frontFace;
    facts[7] = (GLint)kTypes[s % 5];
    for (i = 0; i < PRIMS; ++i) facts[8 + i] = (GLint)scene.prims[i].mode;
    logInfoInts("perspective lighting twoSide flat cull cullFace frontFace type modes", PRIMS + 8,
                facts);
    if (scene.unfilled) {
      facts[0] = (GLint)scene.fillFront;
      facts[1] = (GLint)scene.fillBack;
      facts[2] = scene.userPlane;
      logInfoInts("fill front, back; user plane", 3, facts);
    }
  }
  glFeedbackBuffer(16384, kTypes[s % 5], feedback);
  glRenderMode(GL_FEEDBACK);
  for (i = 0; i < PRIMS; ++i) {
    glPassThrough((GLfloat)i);
    drawPrim(&scene.prims[i]);
  }
  sprintf(label, "scene %d feedback", s);
  logFeedback(label, glRenderMode(GL_RENDER));

  glSelectBuffer(8192, hits);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1000u + (GLuint)s);
  glPushName(0);
  for (i = 0; i < PRIMS; ++i) {
    if (i == 3) {
      glPushName(77);
    }
    glLoadName((GLuint)i);
    drawPrim(&scene.prims[i]);
    if (i == 4) glPopName();
  }
  sprintf(label, "scene %d hits", s);
  logHits(label, glRenderMode(GL_RENDER));
}

#endif
