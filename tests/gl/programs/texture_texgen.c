/* Texgen against Mesa: a lit sphere (its own triangles, with normals) textured with a 2D checker
 * whose coordinates come from glTexGen: object-linear s and t; eye-linear s and t with the
 * planes given under one modelview and drawn under another; the sphere map (s and t) with
 * GL_NORMALIZE under a scaled modelview; and generated r and q (q a constant 2, which the
 * division by q halves) under a texture matrix that rotates (s, t, r). Glancing and all. */
#include <math.h>

#include "harness.h"

static void sphere(float radius) {
  const int stacks = 16, slices = 24;
  int i, j, k;
  for (i = 0; i < stacks; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= slices; ++j) {
      for (k = 1; k >= 0; --k) {
        const float phi = 3.14159265f * ((float)(i + k) / (float)stacks - 0.5f);
        const float theta = 2.0f * 3.14159265f * (float)j / (float)slices;
        const float x = cosf(phi) * cosf(theta), y = sinf(phi), z = cosf(phi) * sinf(theta);
        glNormal3f(x, y, z);
        glTexCoord2f(0.3f, 0.7f); /* replaced where generated */
        glVertex3f(radius * x, radius * y, radius * z);
      }
    }
    glEnd();
  }
}

static void view(int cell) {
  glViewport((cell % 2) * 64, (cell / 2) * 64, 64, 64);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(25.0f + 10.0f * (float)cell, 1.0f, 0.4f, 0.0f);
}

static void draw(void) {
  GLubyte checker[8 * 8 * 4];
  const GLfloat sPlane[4] = {1.5f, 0.0f, 0.5f, 0.25f}, tPlane[4] = {0.0f, 1.0f, 0.7f, 0.0f};
  const GLfloat rPlane[4] = {0.3f, 0.3f, 0.3f, 0.5f}, qPlane[4] = {0.0f, 0.0f, 0.0f, 2.0f};
  const GLfloat light[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  GLuint tex;
  int i;
  for (i = 0; i < 64; ++i) {
    const int on = ((i % 8) + (i / 8)) % 2;
    checker[4 * i] = (GLubyte)(on ? 250 : 40);
    checker[4 * i + 1] = (GLubyte)(on ? 200 : 90);
    checker[4 * i + 2] = (GLubyte)(on ? 30 : 220);
    checker[4 * i + 3] = 255;
  }
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);

  /* object linear */
  view(0);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, sPlane);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, tPlane);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  sphere(1.0f);

  /* eye linear: planes under this modelview, drawn under the view's */
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(40.0f, 0.0f, 0.0f, 1.0f);
  glTranslatef(0.2f, 0.0f, 0.0f);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_S, GL_EYE_PLANE, sPlane);
  glTexGenfv(GL_T, GL_EYE_PLANE, tPlane);
  view(1);
  sphere(1.0f);

  /* sphere map, normals renormalized under a scale */
  view(2);
  glEnable(GL_NORMALIZE);
  glScalef(1.2f, 0.8f, 1.0f);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  sphere(1.0f);
  glDisable(GL_NORMALIZE);

  /* r and q too, through a texture matrix */
  view(3);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_R, GL_OBJECT_PLANE, rPlane);
  glTexGenfv(GL_Q, GL_OBJECT_PLANE, qPlane);
  glEnable(GL_TEXTURE_GEN_R);
  glEnable(GL_TEXTURE_GEN_Q);
  glMatrixMode(GL_TEXTURE);
  glRotatef(30.0f, 0.2f, 0.5f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  sphere(1.0f);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDeleteTextures(1, &tex);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 128, draw);
}
