/* Writes eval_mesa_feedback.inc: Mesa's feedback (GL_4D_COLOR_TEXTURE) of every case and pass
 * of eval_cases.h, in a viewport of (-1, -1, 2, 2), where window x and y are the normalized
 * device coordinates themselves. Run by hand against Mesa's OSMesa (not built by CMake):
 *   cc -std=c99 eval_feedback_mesa.c $(pkg-config --cflags --libs osmesa) -o feedback &&
 *   ./feedback > eval_mesa_feedback.inc */
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#include "eval_cases.h"

int main(void) {
  static unsigned char pixels[4 * 4 * 4];
  static GLfloat feedback[64];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  int n, pass, i;
  if (ctx == NULL || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 4, 4)) return 1;
  glViewport(-1, -1, 2, 2);
  printf("// Written by eval_feedback_mesa.c through %s (%s): {case, pass, values, {values}}.\n",
         (const char*)glGetString(GL_RENDERER), (const char*)glGetString(GL_VERSION));
  for (n = 0; n < kEvalCases; ++n) {
    EvalCase c;
    evalMakeCase(&c);
    for (pass = 0; pass < kEvalPasses; ++pass) {
      GLint values;
      glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, feedback);
      glRenderMode(GL_FEEDBACK);
      if (!evalDrawCase(&c, pass)) {
        glRenderMode(GL_RENDER);
        continue;
      }
      values = glRenderMode(GL_RENDER);
      printf("    {%d, %d, %d, {", n, pass, values);
      for (i = 0; i < values; ++i) printf("%s%a", i ? ", " : "", feedback[i]);
      printf("}},\n");
    }
  }
  OSMesaDestroyContext(ctx);
  return 0;
}
