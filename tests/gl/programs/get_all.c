/* Every glGet of OpenGL 1.1 answered as Mesa answers it (issue 28): state_dump.h's every pname
 * through the four typed getters, every capability through glIsEnabled, every light's and
 * material's parameters, the texture environment, texgen and parameters, glGetPointerv and
 * glGetString — in the initial state, after glEnable/glDisable of each capability (its error
 * logged), and after four rounds of random state changes through the GL 1.1 setters (a fixed
 * seed: both builds make the same calls). */
#include <stdlib.h>

#include "state_dump.h"

static unsigned seed = 12345u;

static unsigned rnd(unsigned n) {
  seed = seed * 1103515245u + 12345u;
  return ((seed >> 8) & 0xffffu) % n;
}

/* in [lo, hi], on a grid of 1/64 (exact in float: the two builds convert alike) */
static float rndf(float lo, float hi) {
  return lo + (hi - lo) * (float)rnd(65) / 64.0f;
}

static GLfloat vertexArray[64], normalArray[64], colorArray[64], texArray[64];
static GLfloat indexArray[16];
static GLboolean edgeArray[16];
static GLuint selectBuf[64];
static GLfloat feedbackBuf[64];
static const void* pointers[8] = {vertexArray, normalArray, colorArray,  indexArray,
                                  texArray,    edgeArray,   feedbackBuf, selectBuf};

static const GLenum kFuncs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                 GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
static const GLenum kBlend[9] = {GL_ZERO,      GL_ONE,
                                 GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
                                 GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
                                 GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
                                 GL_DST_COLOR};
static const GLenum kStencilOps[6] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT};
static const GLenum kHints[5] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT,
                                 GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT};
static const GLenum kHintModes[3] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};
static const GLenum kTypes[4] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
static const GLenum kArrays[6] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY,        GL_COLOR_ARRAY,
                                  GL_INDEX_ARRAY,  GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY};
static const GLenum kPixelStore[12] = {
    GL_PACK_ALIGNMENT,   GL_PACK_ROW_LENGTH,    GL_PACK_SKIP_PIXELS,  GL_PACK_SKIP_ROWS,
    GL_PACK_SWAP_BYTES,  GL_PACK_LSB_FIRST,     GL_UNPACK_ALIGNMENT,  GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST};
static const GLenum kTransfer[12] = {
    GL_RED_SCALE,   GL_RED_BIAS,   GL_GREEN_SCALE, GL_GREEN_BIAS, GL_BLUE_SCALE,  GL_BLUE_BIAS,
    GL_ALPHA_SCALE, GL_ALPHA_BIAS, GL_DEPTH_SCALE, GL_DEPTH_BIAS, GL_INDEX_SHIFT, GL_INDEX_OFFSET};

/* one random state change through a GL 1.1 setter */
static int randomChange(void) {
  const int which = (int)rnd(41);
  switch (which) {
    case 0:
      glColor4f(rndf(-1, 2), rndf(0, 1), rndf(0, 1), rndf(0, 1));
      break;
    case 1:
      glNormal3f(rndf(-1, 1), rndf(-1, 1), rndf(-2, 2));
      break;
    case 2:
      glTexCoord4f(rndf(-1, 1), rndf(-1, 1), rndf(-2, 2), rndf(1, 2));
      break;
    case 3:
      glIndexf(rndf(0, 100));
      break;
    case 4:
      glEdgeFlag(rnd(2) ? GL_TRUE : GL_FALSE);
      break;
    case 5:
      glClearColor(rndf(0, 1), rndf(0, 1), rndf(0, 1), rndf(0, 1));
      glClearIndex(rndf(0, 50));
      glClearDepth(rndf(0, 1));
      glClearStencil((GLint)rnd(300));
      glClearAccum(rndf(-1, 1), rndf(0, 1), rndf(0, 1), rndf(0, 1));
      break;
    case 6:
      glDepthFunc(kFuncs[rnd(8)]);
      glDepthRange(rndf(0, 1), rndf(0, 1));
      glDepthMask(rnd(2) ? GL_TRUE : GL_FALSE);
      break;
    case 7:
      glViewport((GLint)rnd(20), (GLint)rnd(20), (GLsizei)rnd(100), (GLsizei)rnd(100));
      glScissor((GLint)rnd(20) - 5, (GLint)rnd(20), (GLsizei)rnd(100), (GLsizei)rnd(100));
      break;
    case 8:
      glAlphaFunc(kFuncs[rnd(8)], rndf(-0.5f, 1.5f));
      glBlendFunc(kBlend[rnd(9)], kBlend[rnd(8)]);
      glLogicOp(GL_CLEAR + rnd(16));
      break;
    case 9:
      glStencilFunc(kFuncs[rnd(8)], (GLint)rnd(600) - 100, (GLuint)rnd(65536));
      glStencilOp(kStencilOps[rnd(6)], kStencilOps[rnd(6)], kStencilOps[rnd(6)]);
      glStencilMask((GLuint)rnd(65536));
      break;
    case 10:
      glColorMask(rnd(2), rnd(2), rnd(2), rnd(2));
      glIndexMask((GLuint)rnd(65536));
      break;
    case 11: {
      static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
      GLfloat c[4];
      c[0] = rndf(-1, 2);
      c[1] = rndf(0, 1);
      c[2] = rndf(0, 1);
      c[3] = rndf(0, 1);
      glFogi(GL_FOG_MODE, (GLint)modes[rnd(3)]);
      glFogf(GL_FOG_DENSITY, rndf(0, 3));
      glFogf(GL_FOG_START, rndf(-5, 5));
      glFogf(GL_FOG_END, rndf(-5, 15));
      glFogf(GL_FOG_INDEX, rndf(0, 9));
      glFogfv(GL_FOG_COLOR, c);
      break;
    }
    case 12:
      glHint(kHints[rnd(5)], kHintModes[rnd(3)]);
      break;
    case 13:
      glShadeModel(rnd(2) ? GL_FLAT : GL_SMOOTH);
      glFrontFace(rnd(2) ? GL_CW : GL_CCW);
      glCullFace(rnd(2) ? GL_FRONT : rnd(2) ? GL_BACK : GL_FRONT_AND_BACK);
      break;
    case 14: {
      GLfloat a[4];
      a[0] = rndf(-1, 1);
      a[1] = rndf(0, 1);
      a[2] = rndf(0, 1);
      a[3] = rndf(0, 1);
      glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a);
      glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, (GLint)rnd(2));
      glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, (GLint)rnd(2));
      glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                    rnd(2) ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
      break;
    }
    case 15: {
      static const GLenum modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                      GL_AMBIENT_AND_DIFFUSE};
      glColorMaterial(rnd(2) ? GL_FRONT : rnd(2) ? GL_BACK : GL_FRONT_AND_BACK, modes[rnd(5)]);
      break;
    }
    case 16: {
      GLenum p = kPixelStore[rnd(12)];
      GLint v = (GLint)rnd(9);
      if (p == GL_PACK_ALIGNMENT || p == GL_UNPACK_ALIGNMENT) v = 1 << rnd(4);
      glPixelStorei(p, v);
      break;
    }
    case 17:
      glPixelTransferf(kTransfer[rnd(12)], (float)((int)rnd(9) - 4) * 0.5f);
      glPixelTransferi(GL_MAP_COLOR, (GLint)rnd(2));
      glPixelTransferi(GL_MAP_STENCIL, (GLint)rnd(2));
      break;
    case 18:
      glPixelZoom(rndf(-2, 2), rndf(-2, 2));
      break;
    case 19: {
      /* Mesa's raster position sphere-maps without GL_NORMALIZE or the modelview's rotation
       * (measured; docs/gl.md): the spec is kept, so no sphere map here. */
      GLint mode, k;
      for (k = 0; k < 2; ++k) {
        glGetTexGeniv(GL_S + (GLenum)k, GL_TEXTURE_GEN_MODE, &mode);
        if (mode == GL_SPHERE_MAP) glTexGeni(GL_S + (GLenum)k, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
      }
      glRasterPos4f(rndf(-1, 1), rndf(-1, 1), rndf(-1, 1), rndf(0.5f, 1));
      break;
    }
    case 20: {
      static const GLenum modes[3] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
      glMatrixMode(modes[rnd(3)]);
      if (rnd(2))
        glRotatef(rndf(-90, 90), rndf(-1, 1), rndf(-1, 1), 1.0f);
      else
        glTranslatef(rndf(-1, 1), rndf(-1, 1), rndf(-1, 1));
      if (rnd(3) == 0) glPushMatrix();
      break;
    }
    case 21: {
      GLenum cap = kDumpCaps[rnd(DUMP_COUNT(kDumpCaps) - 6)].cap;
      if (rnd(2))
        glEnable(cap);
      else
        glDisable(cap);
      break;
    }
    case 22: {
      GLenum a = kArrays[rnd(6)];
      if (rnd(2))
        glEnableClientState(a);
      else
        glDisableClientState(a);
      break;
    }
    case 23: {
      GLsizei stride = (GLsizei)rnd(4) * 4;
      glVertexPointer(2 + (GLint)rnd(3), kTypes[rnd(4)], stride, vertexArray);
      glNormalPointer(GL_BYTE + rnd(2) * 2, stride, normalArray);
      glColorPointer(3 + (GLint)rnd(2), rnd(2) ? GL_UNSIGNED_BYTE : GL_FLOAT, stride, colorArray);
      glIndexPointer(rnd(2) ? GL_UNSIGNED_BYTE : GL_FLOAT, stride, indexArray);
      glTexCoordPointer(1 + (GLint)rnd(4), kTypes[rnd(4)], stride, texArray);
      glEdgeFlagPointer(stride, edgeArray);
      break;
    }
    case 24:
      glListBase((GLuint)rnd(1000));
      break;
    case 25:
      glMapGrid1f((GLint)rnd(20) + 1, rndf(-1, 1), rndf(-1, 2));
      glMapGrid2f((GLint)rnd(20) + 1, rndf(-1, 1), rndf(-1, 2), (GLint)rnd(20) + 1, rndf(0, 1),
                  rndf(1, 2));
      break;
    case 26:
      glPointSize(rndf(0.5f, 4.0f));
      glLineWidth(rndf(0.5f, 4.0f));
      break;
    case 27: {
      GLfloat p[4];
      GLenum light = GL_LIGHT0 + rnd(8);
      p[0] = rndf(-1, 1);
      p[1] = rndf(-1, 1);
      p[2] = rndf(-1, 1);
      p[3] = (float)rnd(2);
      glLightfv(light, GL_POSITION, p);
      glLightfv(light, GL_DIFFUSE, p);
      glLightf(light, GL_SPOT_CUTOFF, rnd(2) ? 180.0f : rndf(0, 90));
      glLightf(light, GL_SPOT_EXPONENT, rndf(0, 128));
      glLightf(light, GL_LINEAR_ATTENUATION, rndf(0, 2));
      p[3] = rndf(0, 1);
      glLightfv(light, GL_SPOT_DIRECTION, p);
      break;
    }
    case 28: {
      GLfloat m[4];
      GLenum face = rnd(2) ? GL_FRONT : rnd(2) ? GL_BACK : GL_FRONT_AND_BACK;
      m[0] = rndf(-1, 1);
      m[1] = rndf(0, 1);
      m[2] = rndf(0, 1);
      m[3] = rndf(0, 1);
      glMaterialfv(face, rnd(2) ? GL_SPECULAR : GL_EMISSION, m);
      glMaterialf(face, GL_SHININESS, rndf(0, 128));
      m[0] = rndf(0, 10);
      m[1] = rndf(0, 10);
      m[2] = rndf(0, 10);
      glMaterialfv(face, GL_COLOR_INDEXES, m);
      break;
    }
    case 29: {
      static const GLenum buffers[4] = {GL_FRONT, GL_FRONT_LEFT, GL_FRONT_AND_BACK, GL_LEFT};
      glDrawBuffer(buffers[rnd(4)]);
      glReadBuffer(rnd(2) ? GL_FRONT : GL_FRONT_LEFT);
      break;
    }
    case 30: {
      static const GLenum envs[5] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD};
      GLfloat c[4];
      c[0] = rndf(-1, 2);
      c[1] = rndf(0, 1);
      c[2] = rndf(0, 1);
      c[3] = rndf(0, 1);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)envs[rnd(5)]);
      glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
      break;
    }
    case 31: {
      static const GLenum modes[3] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP};
      GLfloat pl[4];
      GLenum coord = GL_S + rnd(4);
      pl[0] = rndf(-1, 1);
      pl[1] = rndf(-1, 1);
      pl[2] = rndf(-1, 1);
      pl[3] = rndf(-1, 1);
      glTexGeni(coord, GL_TEXTURE_GEN_MODE, (GLint)modes[rnd(coord >= GL_R ? 2 : 3)]);
      glTexGenfv(coord, rnd(2) ? GL_OBJECT_PLANE : GL_EYE_PLANE, pl);
      break;
    }
    case 32: {
      GLenum target = rnd(2) ? GL_TEXTURE_1D : GL_TEXTURE_2D;
      static const GLenum mins[6] = {GL_NEAREST,
                                     GL_LINEAR,
                                     GL_NEAREST_MIPMAP_NEAREST,
                                     GL_LINEAR_MIPMAP_NEAREST,
                                     GL_NEAREST_MIPMAP_LINEAR,
                                     GL_LINEAR_MIPMAP_LINEAR};
      GLfloat c[4];
      c[0] = rndf(-1, 2);
      c[1] = rndf(0, 1);
      c[2] = rndf(0, 1);
      c[3] = rndf(0, 1);
      glBindTexture(target, 1 + rnd(3));
      glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)mins[rnd(6)]);
      glTexParameteri(target, GL_TEXTURE_WRAP_S, rnd(2) ? GL_CLAMP : GL_REPEAT);
      glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, c);
      glTexParameterf(target, GL_TEXTURE_PRIORITY, rndf(-1, 2));
      break;
    }
    case 33: {
      GLubyte texels[4 * 4 * 4];
      GLenum target = rnd(2) ? GL_TEXTURE_1D : GL_TEXTURE_2D;
      static const GLint formats[5] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_RGB5_A1};
      memset(texels, 0x80, sizeof texels);
      glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
      glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
      glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
      if (target == GL_TEXTURE_1D)
        glTexImage1D(target, 0, formats[rnd(5)], 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
      else
        glTexImage2D(target, 0, formats[rnd(5)], 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
      break;
    }
    case 34:
      glSelectBuffer(64, selectBuf);
      glFeedbackBuffer(64, rnd(2) ? GL_3D_COLOR : GL_2D, feedbackBuf);
      break;
    case 35: {
      GLdouble eq[4];
      eq[0] = rndf(-1, 1);
      eq[1] = rndf(-1, 1);
      eq[2] = rndf(-1, 1);
      eq[3] = rndf(-1, 1);
      glClipPlane(GL_CLIP_PLANE0 + rnd(6), eq);
      break;
    }
    case 36:
      glBlendColor(rndf(-1, 2), rndf(0, 1), rndf(0, 1), rndf(0, 1));
      glBlendEquation(rnd(2) ? GL_FUNC_ADD : GL_MAX);
      break;
    case 37:
      glSampleCoverage(rndf(-1, 2), rnd(2) ? GL_TRUE : GL_FALSE);
      break;
    case 38: {
      GLfloat m[16];
      int k;
      for (k = 0; k < 16; ++k) m[k] = rndf(-2, 2);
      if (rnd(2))
        glLoadTransposeMatrixf(m);
      else
        glMultTransposeMatrixf(m);
      break;
    }
    case 39: {
      GLfloat pts[4 * 3 * 4];
      int k;
      for (k = 0; k < 48; ++k) pts[k] = rndf(-2, 2);
      if (rnd(2))
        glMap1f(rnd(2) ? GL_MAP1_VERTEX_3 : GL_MAP1_COLOR_4, rndf(-1, 0), rndf(1, 2), 4,
                2 + (GLint)rnd(3), pts);
      else
        glMap2f(rnd(2) ? GL_MAP2_NORMAL : GL_MAP2_TEXTURE_COORD_2, 0.0f, 1.0f, 3, 2, rndf(-1, 0),
                rndf(1, 2), 6, 2, pts);
      break;
    }
    default:
      glIndexi((GLint)rnd(1000));
      break;
  }
  return which;
}

static void dumpStrings(void) {
  static const GLenum names[5] = {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS, GL_LIGHTING};
  int k;
  for (k = 0; k < 5; ++k) {
    const GLubyte* s = glGetString(names[k]);
    logText("glGetString non-NULL", s != NULL ? "yes" : "no");
    logError("glGetString error");
  }
}

static void draw(void) {
  char when[32];
  int round, k;
  dumpState("initial", pointers);
  dumpStrings();
  /* each capability switched on then off, its errors logged */
  for (k = 0; k < DUMP_COUNT(kDumpCaps); ++k) {
    char label[96];
    GLboolean on;
    glEnable(kDumpCaps[k].cap);
    snprintf(label, sizeof label, "glEnable(%s) error", kDumpCaps[k].name);
    logError(label);
    on = glIsEnabled(kDumpCaps[k].cap);
    glGetError();
    snprintf(label, sizeof label, "glEnable(%s) then glIsEnabled", kDumpCaps[k].name);
    logText(label, on == GL_TRUE ? "GL_TRUE" : "GL_FALSE");
    glDisable(kDumpCaps[k].cap);
    snprintf(label, sizeof label, "glDisable(%s) error", kDumpCaps[k].name);
    logError(label);
  }
  for (round = 0; round < 4; ++round) {
    for (k = 0; k < 60; ++k) {
      char label[64];
      const int which = randomChange();
      snprintf(label, sizeof label, "round %d change %d (setter %d) error", round, k, which);
      logError(label);
    }
    snprintf(when, sizeof when, "round %d", round);
    dumpState(when, pointers);
  }
  /* leave a clean context for the harness's picture */
  glGetError();
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glGetError();
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 32, 32, draw);
}
