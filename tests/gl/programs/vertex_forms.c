/* glVertex2/3/4 in every type and vector form (s, i, f, d; v), including w != 1 (glVertex4:
 * clip coordinates are divided by w). Twelve small quads in a grid, one per form, unlit. */
#include "harness.h"

static void cell(int k, float* x0, float* y0) {
  *x0 = 2.0f + 10.0f * (float)(k % 6);
  *y0 = 2.0f + 10.0f * (float)(k / 6);
}

static void draw(void) {
  int k = 0;
  float x, y;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_QUADS);
  cell(k++, &x, &y); /* glVertex2s */
  glVertex2s((GLshort)x, (GLshort)y);
  glVertex2s((GLshort)(x + 8), (GLshort)y);
  glVertex2s((GLshort)(x + 8), (GLshort)(y + 8));
  glVertex2s((GLshort)x, (GLshort)(y + 8));
  cell(k++, &x, &y); /* glVertex2i */
  glVertex2i((GLint)x, (GLint)y);
  glVertex2i((GLint)x + 8, (GLint)y);
  glVertex2i((GLint)x + 8, (GLint)y + 8);
  glVertex2i((GLint)x, (GLint)y + 8);
  cell(k++, &x, &y); /* glVertex2f */
  glVertex2f(x, y);
  glVertex2f(x + 8, y);
  glVertex2f(x + 8, y + 8);
  glVertex2f(x, y + 8);
  cell(k++, &x, &y); /* glVertex2d */
  glVertex2d(x, y);
  glVertex2d(x + 8, y);
  glVertex2d(x + 8, y + 7);
  glVertex2d(x, y + 7);
  cell(k++, &x, &y);
  {
    const GLfloat v[4][2] = {{x, y}, {x + 8, y}, {x + 6, y + 8}, {x, y + 8}};
    glVertex2fv(v[0]);
    glVertex2fv(v[1]);
    glVertex2fv(v[2]);
    glVertex2fv(v[3]);
  }
  cell(k++, &x, &y);
  {
    const GLdouble v[4][2] = {{x, y}, {x + 8, y}, {x + 8, y + 8}, {x + 2, y + 8}};
    glVertex2dv(v[0]);
    glVertex2dv(v[1]);
    glVertex2dv(v[2]);
    glVertex2dv(v[3]);
  }
  cell(k++, &x, &y);
  {
    const GLint v[4][2] = {{(GLint)x, (GLint)y},
                           {(GLint)x + 8, (GLint)y},
                           {(GLint)x + 8, (GLint)y + 5},
                           {(GLint)x, (GLint)y + 8}};
    glVertex2iv(v[0]);
    glVertex2iv(v[1]);
    glVertex2iv(v[2]);
    glVertex2iv(v[3]);
  }
  cell(k++, &x, &y); /* glVertex3f / 3d / 3i / 3s: z inside the ortho depth range */
  glVertex3f(x, y, 0.5f);
  glVertex3d(x + 8, y, 0.5);
  glVertex3i((GLint)x + 8, (GLint)y + 8, 0);
  glVertex3s((GLshort)x, (GLshort)(y + 8), 0);
  cell(k++, &x, &y);
  {
    const GLfloat f[2][3] = {{x, y, 0.0f}, {x + 8, y, 0.0f}};
    const GLdouble d[2][3] = {{x + 8, y + 8, 0.0}, {x + 1, y + 6, 0.0}};
    glVertex3fv(f[0]);
    glVertex3fv(f[1]);
    glVertex3dv(d[0]);
    glVertex3dv(d[1]);
  }
  cell(k++, &x, &y); /* glVertex4f with w = 2: the vertex lands at (x/2, y/2) */
  glVertex4f(2 * x, 2 * y, 0.0f, 2.0f);
  glVertex4f(2 * (x + 8), 2 * y, 0.0f, 2.0f);
  glVertex4f(2 * (x + 8), 2 * (y + 8), 0.0f, 2.0f);
  glVertex4f(2 * x, 2 * (y + 8), 0.0f, 2.0f);
  cell(k++, &x, &y);
  {
    const GLfloat f[2][4] = {{x, y, 0.0f, 1.0f}, {(x + 8) * 4, y * 4, 0.0f, 4.0f}};
    const GLdouble d[2][4] = {{(x + 8) * 0.5, (y + 8) * 0.5, 0.0, 0.5}, {x, y + 8, 0.0, 1.0}};
    glVertex4fv(f[0]);
    glVertex4fv(f[1]);
    glVertex4dv(d[0]);
    glVertex4dv(d[1]);
  }
  cell(k++, &x, &y);
  glVertex4d(x, y, 0.0, 1.0);
  glVertex4i((GLint)x + 8, (GLint)y, 0, 1);
  glVertex4s((GLshort)(x + 8), (GLshort)(y + 8), 0, 1);
  glVertex4d(x, y + 8, 0.0, 1.0);
  glEnd();
  expectPixel("2s", 6, 6, 255, 255, 255, 255, 0);
  expectPixel("4f w=2", 46, 16, 255, 255, 255, 255, 0);
  expectPixel("gap", 11, 6, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
