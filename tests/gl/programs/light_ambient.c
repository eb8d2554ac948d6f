/* The lecture's first two models: I = Ka (emission only, no light) and I = Ia·Ka (global
 * ambient GL_LIGHT_MODEL_AMBIENT times the material ambient), then with a light's own ambient.
 * Probes: emission 0.5 -> 128; Lga 0.5 · Ka 0.6 -> 77; + LIGHT1 ambient 0.25 · 0.6 -> 115. */
#include "harness.h"

static void quad(float x0) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x0, 4.0f);
  glVertex2f(x0 + 18.0f, 4.0f);
  glVertex2f(x0 + 18.0f, 28.0f);
  glVertex2f(x0, 28.0f);
  glEnd();
}

static void draw(void) {
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat emission[4] = {0.5f, 0.25f, 0.0f, 1.0f};
  const GLfloat ka[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  const GLfloat lga[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  const GLfloat la[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 32.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  /* I = Ka: no lights, no global ambient, the intrinsic intensity as emission. */
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glMaterialfv(GL_FRONT, GL_EMISSION, emission);
  quad(2.0f);
  /* I = Ia·Ka */
  glMaterialfv(GL_FRONT, GL_EMISSION, black);
  glMaterialfv(GL_FRONT, GL_AMBIENT, ka);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lga);
  quad(22.0f);
  /* a light's ambient adds whatever its position: LIGHT1 (diffuse/specular default 0) */
  glLightfv(GL_LIGHT1, GL_AMBIENT, la);
  glEnable(GL_LIGHT1);
  quad(42.0f);
  glDisable(GL_LIGHTING);
  expectPixel("emission", 10, 16, 128, 64, 0, 255, 1);
  expectPixel("global ambient", 30, 16, 77, 77, 77, 255, 1);
  expectPixel("light ambient", 50, 16, 115, 115, 115, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 32, draw);
}
