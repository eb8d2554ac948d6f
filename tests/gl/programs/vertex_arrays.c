/* Vertex arrays: glVertexPointer, glNormalPointer, glColorPointer, glTexCoordPointer (tightly
 * packed and interleaved with a stride), glEnableClientState / glDisableClientState,
 * glDrawArrays with GL_TRIANGLES, GL_TRIANGLE_STRIP and GL_QUADS and a first offset, lit with
 * GL_COLOR_MATERIAL and textured; the pointers read back with glGetIntegerv. */
#include <math.h>

#include "harness.h"

typedef struct {
  GLfloat t[2];
  GLfloat n[3];
  GLfloat v[3];
} Vertex;

static GLubyte texels[4 * 4 * 4];

static void draw(void) {
  GLfloat pos[6 * 2], col[6 * 4];
  Vertex strip[20];
  const GLshort quadV[8] = {36, 34, 62, 34, 62, 62, 36, 62};
  const GLubyte quadC[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0};
  GLuint texture = 0;
  GLint info[4] = {0, 0, 0, 0};
  int i;
  for (i = 0; i < 6; ++i) {
    pos[2 * i] = 2.0f + 5.0f * (float)i;
    pos[2 * i + 1] = (i % 3 == 2) ? 30.0f : (i % 3 == 1 ? 2.0f : 6.0f);
    col[4 * i] = (float)(i % 2);
    col[4 * i + 1] = (float)(i % 3) * 0.5f;
    col[4 * i + 2] = 1.0f - (float)(i % 2);
    col[4 * i + 3] = 1.0f;
  }
  for (i = 0; i < 10; ++i) {
    const float a = -1.0f + 2.0f * (float)i / 9.0f;
    int k;
    for (k = 0; k < 2; ++k) {
      Vertex* p = &strip[2 * i + k];
      p->t[0] = (float)i / 9.0f;
      p->t[1] = (float)k;
      p->n[0] = sinf(a);
      p->n[1] = 0.0f;
      p->n[2] = cosf(a);
      p->v[0] = 2.0f + 32.0f * (float)i / 9.0f; /* texel edges at whole pixels */
      p->v[1] = 34.0f + 28.0f * (float)k;
      p->v[2] = 0.0f;
    }
  }
  for (i = 0; i < 16; ++i) {
    texels[4 * i] = (GLubyte)(((i / 4 + i % 4) % 2) ? 255 : 96);
    texels[4 * i + 1] = 200;
    texels[4 * i + 2] = 128;
    texels[4 * i + 3] = 255;
  }
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* unlit triangles from two packed arrays, from vertex 0 and, shifted, from vertex 3 */
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glColorPointer(4, GL_FLOAT, 0, col);
  glGetIntegerv(GL_VERTEX_ARRAY_SIZE, info);
  glGetIntegerv(GL_VERTEX_ARRAY_TYPE, info + 1);
  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, info + 2);
  logInts("VERTEX_ARRAY SIZE TYPE STRIDE", 3, info);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glPushMatrix();
  glTranslatef(32.0f, 0.0f, 0.0f);
  glDrawArrays(GL_TRIANGLES, 3, 3);
  glPopMatrix();

  /* a lit, textured strip from one interleaved array (stride sizeof(Vertex)) */
  glDisableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex), strip[0].v);
  glNormalPointer(GL_FLOAT, sizeof(Vertex), strip[0].n);
  glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), strip[0].t);
  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, info);
  glGetIntegerv(GL_NORMAL_ARRAY_TYPE, info + 1);
  glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, info + 2);
  logInts("interleaved: VERTEX STRIDE, NORMAL TYPE, TEXCOORD SIZE", 3, info);
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 20);
  glDisable(GL_TEXTURE_2D);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);

  /* lit quad with short positions and unsigned-byte colours driving the diffuse material */
  glNormal3f(0.0f, 0.0f, 1.0f);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_SHORT, 0, quadV);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, quadC);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  info[0] = glIsEnabled(GL_VERTEX_ARRAY);
  logInts("VERTEX_ARRAY enabled at the end", 1, info);
  glDeleteTextures(1, &texture);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
