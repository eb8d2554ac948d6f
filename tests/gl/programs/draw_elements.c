/* glDrawElements with GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT and GL_UNSIGNED_INT indices over one
 * lit, smooth-shaded grid (shared vertices, per-vertex normals of a bump): triangles, a
 * triangle fan and a line loop. glGetIntegerv(GL_NORMAL_ARRAY_STRIDE) logged. */
#include <math.h>

#include "harness.h"

#define N 6
static GLfloat positions[(N + 1) * (N + 1) * 3];
static GLfloat normals[(N + 1) * (N + 1) * 3];

static void draw(void) {
  GLubyte byteIdx[N * 6];
  GLushort shortIdx[N * N * 6];
  GLuint intIdx[N + 1];
  GLint stride = -1;
  int i, j, k = 0;
  const GLfloat dir[4] = {0.4f, 0.5f, 1.0f, 0.0f};
  for (j = 0; j <= N; ++j) {
    for (i = 0; i <= N; ++i) {
      const float x = -1.0f + 2.0f * (float)i / N, y = -1.0f + 2.0f * (float)j / N;
      const int v = 3 * (j * (N + 1) + i);
      positions[v] = x;
      positions[v + 1] = y;
      positions[v + 2] = 0.0f;
      normals[v] = 0.7f * x;
      normals[v + 1] = 0.7f * y;
      normals[v + 2] = 1.0f;
    }
  }
  for (j = 0; j < N; ++j) {
    for (i = 0; i < N; ++i) {
      const GLushort a = (GLushort)(j * (N + 1) + i), b = (GLushort)(a + 1);
      const GLushort c = (GLushort)(a + N + 1), d = (GLushort)(c + 1);
      shortIdx[k++] = a;
      shortIdx[k++] = b;
      shortIdx[k++] = d;
      shortIdx[k++] = a;
      shortIdx[k++] = d;
      shortIdx[k++] = c;
    }
  }
  for (i = 0; i < N * 6; ++i) byteIdx[i] = (GLubyte)shortIdx[i];      /* the bottom row */
  for (i = 0; i <= N; ++i) intIdx[i] = (GLuint)(i * (N + 1) + N - i); /* the anti-diagonal */
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3.2, 3.2, -1.1, 1.1, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions);
  glNormalPointer(GL_FLOAT, 0, normals);
  glGetIntegerv(GL_NORMAL_ARRAY_STRIDE, &stride);
  logInts("NORMAL_ARRAY_STRIDE", 1, &stride);
  glTranslatef(-2.1f, 0.0f, 0.0f);
  glDrawElements(GL_TRIANGLES, N * N * 6, GL_UNSIGNED_SHORT, shortIdx);
  glTranslatef(2.1f, 0.0f, 0.0f);
  glDrawElements(GL_TRIANGLES, N * 6, GL_UNSIGNED_BYTE, byteIdx);
  glDrawElements(GL_TRIANGLE_FAN, N + 1, GL_UNSIGNED_INT, intIdx); /* degenerate: a line */
  glTranslatef(2.1f, 0.0f, 0.0f);
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 1.0f, 0.0f);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDrawElements(GL_LINE_LOOP, N + 1, GL_UNSIGNED_INT, intIdx);
  glDisableClientState(GL_VERTEX_ARRAY);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 192, 64, draw);
}
