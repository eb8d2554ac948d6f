/* The raster position against the user clip planes (GL 2.1 §2.13: "the raster position ... is
 * clipped", §2.12; Mesa's rastpos.c userclip_point): 240 positions under random projections and
 * modelviews with one to three random planes enabled (each given under its own modelview); a
 * position outside any enabled plane is invalid, as one outside the view volume. Logged:
 * GL_CURRENT_RASTER_POSITION_VALID and the position of the valid ones; a 2x2 bitmap is drawn
 * at each, so the picture shows them too; then the same positions in GL_SELECT (a valid raster
 * position is a hit) and in GL_FEEDBACK (glBitmap's token only at a valid one). Positions
 * closer to a plane than 1e-3 of its normal's length are not used (the plane in clip space is
 * float arithmetic on both sides, each its own). */
#include <math.h>
#include <stdio.h>

#include "harness.h"

static unsigned seed = 4242u;
static float rnd(float lo, float hi) {
  seed = seed * 1664525u + 1013904223u;
  return lo + (hi - lo) * (float)(seed >> 8) / 16777216.0f;
}
static int irnd(int n) {
  seed = seed * 1664525u + 1013904223u;
  return (int)((seed >> 8) % (unsigned)n);
}

#define SCENES 24
#define PER_SCENE 10

typedef struct {
  int perspective, planes;
  double plane[3][4];
  float planeAngle[3], planeMove[3][3];
  float angle, move[3];
  float p[PER_SCENE][3];
} Scene;

static void makeScene(Scene* s) {
  int i, k;
  s->perspective = irnd(2);
  s->planes = 1 + irnd(3);
  for (i = 0; i < s->planes; ++i) {
    for (k = 0; k < 3; ++k) s->plane[i][k] = rnd(-1.0f, 1.0f);
    s->plane[i][3] = rnd(-0.5f, 0.5f);
    s->planeAngle[i] = rnd(0.0f, 90.0f);
    for (k = 0; k < 3; ++k) s->planeMove[i][k] = rnd(-0.3f, 0.3f);
  }
  s->angle = rnd(0.0f, 60.0f);
  for (k = 0; k < 3; ++k) s->move[k] = rnd(-0.2f, 0.2f);
  for (i = 0; i < PER_SCENE; ++i) {
    for (k = 0; k < 3; ++k) s->p[i][k] = rnd(-0.9f, 0.9f);
  }
}

/* The eye-space plane glClipPlane stores: the plane times the inverse of its modelview, which
 * for glTranslate(m) then glRotate(a, z) is plane . (R^-1 T^-1) — checked here in double only
 * to keep positions away from the planes. */
static int nearAPlane(const Scene* s, const float* p) {
  int i;
  for (i = 0; i < s->planes; ++i) {
    /* The point in the plane's object space: undo the scene's modelview, apply the plane's. */
    const double a = s->angle * 3.14159265358979 / 180.0;
    double e[3], q[3], b, d, n;
    /* eye = T(move) R(angle, z) p */
    e[0] = cos(a) * p[0] - sin(a) * p[1] + s->move[0];
    e[1] = sin(a) * p[0] + cos(a) * p[1] + s->move[1];
    e[2] = p[2] + s->move[2] + (s->perspective ? -2.0 : 0.0);
    /* plane object space: q = R(planeAngle, z)^-1 (eye - planeMove) */
    b = s->planeAngle[i] * 3.14159265358979 / 180.0;
    e[0] -= s->planeMove[i][0];
    e[1] -= s->planeMove[i][1];
    e[2] -= s->planeMove[i][2] + (s->perspective ? -2.0 : 0.0);
    q[0] = cos(b) * e[0] + sin(b) * e[1];
    q[1] = -sin(b) * e[0] + cos(b) * e[1];
    q[2] = e[2];
    d = s->plane[i][0] * q[0] + s->plane[i][1] * q[1] + s->plane[i][2] * q[2] + s->plane[i][3];
    n = sqrt(s->plane[i][0] * s->plane[i][0] + s->plane[i][1] * s->plane[i][1] +
             s->plane[i][2] * s->plane[i][2]);
    if (fabs(d) < 1e-3 * n) return 1;
  }
  return 0;
}

static void setState(const Scene* s) {
  int i;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (s->perspective) {
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 4.0);
  } else {
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  }
  glMatrixMode(GL_MODELVIEW);
  for (i = 0; i < 6; ++i) glDisable(GL_CLIP_PLANE0 + i);
  for (i = 0; i < s->planes; ++i) {
    glLoadIdentity();
    if (s->perspective) glTranslatef(0.0f, 0.0f, -2.0f);
    glTranslatef(s->planeMove[i][0], s->planeMove[i][1], s->planeMove[i][2]);
    glRotatef(s->planeAngle[i], 0.0f, 0.0f, 1.0f);
    glClipPlane(GL_CLIP_PLANE0 + 2 * i, s->plane[i]);
    glEnable(GL_CLIP_PLANE0 + 2 * i);
  }
  glLoadIdentity();
  if (s->perspective) glTranslatef(0.0f, 0.0f, -2.0f);
  glTranslatef(s->move[0], s->move[1], s->move[2]);
  glRotatef(s->angle, 0.0f, 0.0f, 1.0f);
}

static GLfloat feedback[4096];
static GLuint hits[4096];

static void draw(void) {
  static const GLubyte kBits[8] = {0xc0, 0, 0, 0, 0xc0, 0, 0, 0};
  Scene scenes[SCENES];
  int s, i, valid = 0, total = 0;
  char label[64];
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  for (s = 0; s < SCENES; ++s) makeScene(&scenes[s]);

  for (s = 0; s < SCENES; ++s) {
    const Scene* sc = &scenes[s];
    setState(sc);
    for (i = 0; i < PER_SCENE; ++i) {
      GLboolean ok;
      GLfloat pos[4];
      if (nearAPlane(sc, sc->p[i])) continue;
      glColor3f((float)(s % 3) / 2.0f, (float)(i % 4) / 3.0f, 1.0f);
      glRasterPos3fv(sc->p[i]);
      glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &ok);
      sprintf(label, "scene %d position %d valid", s, i);
      logBools(label, 1, &ok);
      ++total;
      if (ok) {
        ++valid;
        glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
        logFloats("  at", 4, pos);
        glBitmap(2, 2, 0.0f, 0.0f, 0.0f, 0.0f, kBits);
      }
    }
  }
  {
    GLint counts[2];
    counts[0] = total;
    counts[1] = valid;
    logInfoInts("positions, valid", 2, counts);
  }

  /* Selection: one name per scene, a hit for each scene with a valid position. */
  glSelectBuffer(4096, hits);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  for (s = 0; s < SCENES; ++s) {
    setState(&scenes[s]);
    glLoadName((GLuint)s);
    for (i = 0; i < PER_SCENE; ++i) {
      if (!nearAPlane(&scenes[s], scenes[s].p[i])) glRasterPos3fv(scenes[s].p[i]);
    }
  }
  {
    GLint n = glRenderMode(GL_RENDER), h, at = 0;
    logInts("hits", 1, &n);
    for (h = 0; h < n && at < 4090; ++h) {
      GLint names[2];
      names[0] = (GLint)hits[at];
      names[1] = (GLint)hits[at + 3];
      logInts("  hit count name", 2, names);
      at += 3 + (GLint)hits[at];
    }
  }

  /* Feedback: glBitmap's token only at a valid position. */
  glFeedbackBuffer(4096, GL_3D, feedback);
  glRenderMode(GL_FEEDBACK);
  for (s = 0; s < SCENES; ++s) {
    setState(&scenes[s]);
    for (i = 0; i < PER_SCENE; ++i) {
      if (nearAPlane(&scenes[s], scenes[s].p[i])) continue;
      glPassThrough((GLfloat)(s * PER_SCENE + i));
      glRasterPos3fv(scenes[s].p[i]);
      glBitmap(2, 2, 0.0f, 0.0f, 0.0f, 0.0f, kBits);
    }
  }
  {
    GLint n = glRenderMode(GL_RENDER), at;
    logInts("feedback values", 1, &n);
    for (at = 0; at < n && at < 4096; at += 8) {
      sprintf(label, "  feedback[%d]", at);
      logFloats(label, n - at < 8 ? n - at : 8, feedback + at);
    }
  }
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
