/* The GLUT solids the tests and examples draw, with freeglut's prototypes (GL/freeglut_std.h),
 * declared here because GL/glut.h also declares the window API that neither build offers
 * headless. Mesa side: freeglut 3.4 (needs glutInit, hence an X display; the harness opens
 * it). lightlab side: liblightlab-gl, which exports the same functions (the
 * nine solids and their nine wire frames). */
#ifndef LIGHTLAB_TESTS_GL_GLUT_SOLIDS_H
#define LIGHTLAB_TESTS_GL_GLUT_SOLIDS_H

#include <GL/gl.h>

void glutSolidSphere(double radius, GLint slices, GLint stacks);
void glutSolidCube(double size);
void glutSolidCone(double base, double height, GLint slices, GLint stacks);
void glutSolidTorus(double innerRadius, double outerRadius, GLint sides, GLint rings);
void glutSolidTeapot(double size);
void glutSolidTetrahedron(void);
void glutSolidOctahedron(void);
void glutSolidDodecahedron(void);
void glutSolidIcosahedron(void);
void glutWireSphere(double radius, GLint slices, GLint stacks);
void glutWireCube(double size);
void glutWireCone(double base, double height, GLint slices, GLint stacks);
void glutWireTorus(double innerRadius, double outerRadius, GLint sides, GLint rings);
void glutWireTetrahedron(void);
void glutWireOctahedron(void);
void glutWireDodecahedron(void);
void glutWireIcosahedron(void);
void glutWireTeapot(double size);

#if defined(HARNESS_FREEGLUT)
/* freeglut's solids refuse to run before glutInit (they print an error and exit). */
void glutInit(int* argc, char** argv);
#endif

#endif
