/* The random evaluator cases of gl_test's GlEval.EvaluatesAsMesaDoesToTheBit, in C so that
 * eval_feedback_mesa.c draws the same ones through Mesa: a fixed LCG, then per case a 1D or 2D
 * map of random orders 1-8 (3 or 4 components), a colour map and a 4-component texture map of
 * other orders and strides over random domains, evaluated at one random point. Pass 0 draws the
 * point with its colour and texture coordinates; for a surface with GL_AUTO_NORMAL, passes 1
 * and 2 light it with three directional lights along +x, +y, +z (then -x, -y, -z), each white in
 * one channel only, no ambient or specular: the lit colour is (max(+-n.x, 0), ...), the normal's
 * components as they are (the lighting sum adds exact zeros). */
#ifndef LIGHTLAB_GL_TESTDATA_EVAL_CASES_H
#define LIGHTLAB_GL_TESTDATA_EVAL_CASES_H

#include <GL/gl.h>

enum { kEvalCases = 300, kEvalPasses = 3 };

typedef struct {
  int dims, uorder, vorder, dim, autoNormal;
  float u1, u2, v1, v2, u, v;
  float cp[8 * 8 * 4], col[8 * 8 * 4], tex[8 * 8 * 4];
} EvalCase;

static unsigned int evalSeed = 777u;

static float evalRnd(void) {
  evalSeed = evalSeed * 1664525u + 1013904223u;
  return (float)(evalSeed >> 8) / 16777216.0f;
}

static float evalRange(float lo, float hi) {
  return lo + (hi - lo) * evalRnd();
}

static int evalPick(int n) {
  return (int)(evalRnd() * (float)n) % n;
}

static void evalMakeCase(EvalCase* c) {
  int i;
  c->dims = 1 + evalPick(2);
  c->uorder = 1 + evalPick(8);
  c->vorder = 1 + evalPick(8);
  c->dim = 3 + evalPick(2);
  c->autoNormal = c->dims == 2 && evalPick(2) && c->uorder > 1 && c->vorder > 1;
  c->u1 = evalRange(-2.0f, 2.0f);
  c->u2 = c->u1 + evalRange(0.3f, 3.0f);
  c->v1 = evalRange(-2.0f, 2.0f);
  c->v2 = c->v1 - evalRange(0.3f, 3.0f);
  for (i = 0; i < 8 * 8 * 4; ++i) {
    c->cp[i] = evalRange(-0.9f, 0.9f);
    c->col[i] = evalRnd();
    c->tex[i] = evalRange(-3.0f, 3.0f);
  }
  for (i = 0; i < 64; ++i) c->cp[i * 4 + 3] = evalRange(0.6f, 1.6f);
  c->u = evalRange(c->u1, c->u2);
  c->v = evalRange(c->v2, c->v1);
}

/* Draws pass `pass` of case c (one point); 0 when the pass does not apply to it. */
static int evalDrawCase(const EvalCase* c, int pass) {
  static const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 1.0f}, one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  int l;
  glDisable(GL_LIGHTING);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
  if (c->dims == 1) {
    const GLenum target = c->dim == 3 ? GL_MAP1_VERTEX_3 : GL_MAP1_VERTEX_4;
    if (pass > 0) return 0;
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP1_VERTEX_4);
    glMap1f(target, c->u1, c->u2, c->dim, c->uorder, c->cp);
    glEnable(target);
    glMap1f(GL_MAP1_COLOR_4, c->u1, c->u2, 4, c->uorder, c->col);
    glEnable(GL_MAP1_COLOR_4);
    glMap1f(GL_MAP1_TEXTURE_COORD_4, c->u1, c->u2, 4, c->vorder, c->tex);
    glEnable(GL_MAP1_TEXTURE_COORD_4);
    glBegin(GL_POINTS);
    glEvalCoord1f(c->u);
    glEnd();
    return 1;
  }
  if (pass > 0 && !c->autoNormal) return 0;
  {
    const GLenum target = c->dim == 3 ? GL_MAP2_VERTEX_3 : GL_MAP2_VERTEX_4;
    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_MAP2_VERTEX_4);
    glMap2f(target, c->u1, c->u2, c->dim * c->vorder, c->uorder, c->v1, c->v2, c->dim, c->vorder,
            c->cp);
    glEnable(target);
  }
  /* Other layouts: the colour map's u runs along the array, the texture map's v. */
  glMap2f(GL_MAP2_COLOR_4, c->u1, c->u2, 4, c->vorder, c->v1, c->v2, 4 * c->vorder, c->uorder,
          c->col);
  glMap2f(GL_MAP2_TEXTURE_COORD_4, c->u1, c->u2, 4 * c->uorder, c->vorder, c->v1, c->v2, 4,
          c->uorder, c->tex);
  glEnable(GL_MAP2_TEXTURE_COORD_4);
  if (c->autoNormal) {
    glEnable(GL_AUTO_NORMAL);
  } else {
    glDisable(GL_AUTO_NORMAL);
  }
  if (pass == 0) {
    glEnable(GL_MAP2_COLOR_4);
  } else {
    glDisable(GL_MAP2_COLOR_4);
    glEnable(GL_LIGHTING);
    for (l = 0; l < 3; ++l) {
      GLfloat direction[4] = {0.0f, 0.0f, 0.0f, 0.0f}, colour[4] = {0.0f, 0.0f, 0.0f, 1.0f};
      direction[l] = pass == 1 ? 1.0f : -1.0f;
      colour[l] = 1.0f;
      glLightfv(GL_LIGHT0 + l, GL_POSITION, direction);
      glLightfv(GL_LIGHT0 + l, GL_DIFFUSE, colour);
      glLightfv(GL_LIGHT0 + l, GL_SPECULAR, zero);
      glLightfv(GL_LIGHT0 + l, GL_AMBIENT, zero);
      glEnable(GL_LIGHT0 + l);
    }
    glMaterialfv(GL_FRONT, GL_DIFFUSE, one);
    glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
  }
  glBegin(GL_POINTS);
  glEvalCoord2f(c->u, c->v);
  glEnd();
  return 1;
}

#endif
