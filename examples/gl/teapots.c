/* Lit teapots in 24 materials, after the idea of Mark Kilgard's classic teapots.c (written
 * anew here): one glutSolidTeapot per material of the classic OpenGL table (McReynolds &
 * Blythe; the values of lightlab's data/materials.csv), six columns by four rows, each under
 * the same directional light, with glMaterialfv per teapot and no colour material. */
#include <GL/glu.h>

#include "offscreen.h"

typedef struct {
  const char* name;
  GLfloat ambient[3], diffuse[3], specular[3];
  GLfloat shininess;
} Material;

static const Material kMaterials[24] = {
    {"emerald",
     {0.0215f, 0.1745f, 0.0215f},
     {0.07568f, 0.61424f, 0.07568f},
     {0.633f, 0.727811f, 0.633f},
     76.8f},
    {"jade",
     {0.135f, 0.2225f, 0.1575f},
     {0.54f, 0.89f, 0.63f},
     {0.316228f, 0.316228f, 0.316228f},
     12.8f},
    {"obsidian",
     {0.05375f, 0.05f, 0.06625f},
     {0.18275f, 0.17f, 0.22525f},
     {0.332741f, 0.328634f, 0.346435f},
     38.4f},
    {"pearl",
     {0.25f, 0.20725f, 0.20725f},
     {1.0f, 0.829f, 0.829f},
     {0.296648f, 0.296648f, 0.296648f},
     11.264f},
    {"ruby",
     {0.1745f, 0.01175f, 0.01175f},
     {0.61424f, 0.04136f, 0.04136f},
     {0.727811f, 0.626959f, 0.626959f},
     76.8f},
    {"turquoise",
     {0.1f, 0.18725f, 0.1745f},
     {0.396f, 0.74151f, 0.69102f},
     {0.297254f, 0.30829f, 0.306678f},
     12.8f},
    {"brass",
     {0.329412f, 0.223529f, 0.027451f},
     {0.780392f, 0.568627f, 0.113725f},
     {0.992157f, 0.941176f, 0.807843f},
     27.8974f},
    {"bronze",
     {0.2125f, 0.1275f, 0.054f},
     {0.714f, 0.4284f, 0.18144f},
     {0.393548f, 0.271906f, 0.166721f},
     25.6f},
    {"chrome", {0.25f, 0.25f, 0.25f}, {0.4f, 0.4f, 0.4f}, {0.774597f, 0.774597f, 0.774597f}, 76.8f},
    {"copper",
     {0.19125f, 0.0735f, 0.0225f},
     {0.7038f, 0.27048f, 0.0828f},
     {0.256777f, 0.137622f, 0.086014f},
     12.8f},
    {"gold",
     {0.24725f, 0.1995f, 0.0745f},
     {0.75164f, 0.60648f, 0.22648f},
     {0.628281f, 0.555802f, 0.366065f},
     51.2f},
    {"silver",
     {0.19225f, 0.19225f, 0.19225f},
     {0.50754f, 0.50754f, 0.50754f},
     {0.508273f, 0.508273f, 0.508273f},
     51.2f},
    {"black plastic", {0.0f, 0.0f, 0.0f}, {0.01f, 0.01f, 0.01f}, {0.5f, 0.5f, 0.5f}, 32.0f},
    {"cyan plastic",
     {0.0f, 0.1f, 0.06f},
     {0.0f, 0.509804f, 0.509804f},
     {0.501961f, 0.501961f, 0.501961f},
     32.0f},
    {"green plastic", {0.0f, 0.0f, 0.0f}, {0.1f, 0.35f, 0.1f}, {0.45f, 0.55f, 0.45f}, 32.0f},
    {"red plastic", {0.0f, 0.0f, 0.0f}, {0.5f, 0.0f, 0.0f}, {0.7f, 0.6f, 0.6f}, 32.0f},
    {"white plastic", {0.0f, 0.0f, 0.0f}, {0.55f, 0.55f, 0.55f}, {0.7f, 0.7f, 0.7f}, 32.0f},
    {"yellow plastic", {0.0f, 0.0f, 0.0f}, {0.5f, 0.5f, 0.0f}, {0.6f, 0.6f, 0.5f}, 32.0f},
    {"black rubber", {0.02f, 0.02f, 0.02f}, {0.01f, 0.01f, 0.01f}, {0.4f, 0.4f, 0.4f}, 10.0f},
    {"cyan rubber", {0.0f, 0.05f, 0.05f}, {0.4f, 0.5f, 0.5f}, {0.04f, 0.7f, 0.7f}, 10.0f},
    {"green rubber", {0.0f, 0.05f, 0.0f}, {0.4f, 0.5f, 0.4f}, {0.04f, 0.7f, 0.04f}, 10.0f},
    {"red rubber", {0.05f, 0.0f, 0.0f}, {0.5f, 0.4f, 0.4f}, {0.7f, 0.04f, 0.04f}, 10.0f},
    {"white rubber", {0.05f, 0.05f, 0.05f}, {0.5f, 0.5f, 0.5f}, {0.7f, 0.7f, 0.7f}, 10.0f},
    {"yellow rubber", {0.05f, 0.05f, 0.0f}, {0.5f, 0.5f, 0.4f}, {0.7f, 0.7f, 0.04f}, 10.0f},
};

/* glMaterialfv reads RGBA: each colour is widened to four floats with alpha 1. */
static void setMaterial(const Material* m) {
  const GLfloat a[4] = {m->ambient[0], m->ambient[1], m->ambient[2], 1.0f};
  const GLfloat d[4] = {m->diffuse[0], m->diffuse[1], m->diffuse[2], 1.0f};
  const GLfloat s[4] = {m->specular[0], m->specular[1], m->specular[2], 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT, a);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
  glMaterialfv(GL_FRONT, GL_SPECULAR, s);
  glMaterialf(GL_FRONT, GL_SHININESS, m->shininess);
}

int main(int argc, char** argv) {
  enum { kColumns = 6, kRows = 4, kCell = 64 };
  Offscreen o = offscreenOpen(argc, argv, kColumns * kCell, kRows * kCell);
  const GLfloat ambient[4] = {0.0f, 0.0f, 0.0f, 1.0f}, white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat modelAmbient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  const GLfloat position[4] = {1.0f, 2.0f, 3.0f, 0.0f};
  int k;
  glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glFrontFace(GL_CW); /* GLUT's teapot patches wind clockwise */
  glEnable(GL_CULL_FACE);
  glEnable(GL_NORMALIZE); /* the teapot is scaled below */
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, modelAmbient);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0.0, kColumns, 0.0, kRows, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  for (k = 0; k < 24; ++k) {
    const int column = k % kColumns, row = kRows - 1 - k / kColumns;
    setMaterial(&kMaterials[k]);
    glLoadIdentity();
    glTranslatef((float)column + 0.5f, (float)row + 0.45f, 0.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.7f, 0.7f, 0.7f);
    glutSolidTeapot(0.45);
  }
  glFrontFace(GL_CCW);
  return offscreenClose(&o, "teapots");
}
