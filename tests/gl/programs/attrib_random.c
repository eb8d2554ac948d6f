/* glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib on random state: first the
 * errors (underflow, overflow at GL_MAX_ATTRIB_STACK_DEPTH, inside glBegin, display lists that
 * compile the server pushes and run the client ones at once); then 64 frames of random steps —
 * pushes and pops of random masks, each group's state changed at random, some steps compiled
 * into a list and called — after which every state of every group is queried (glGet*, glIsEnabled,
 * glGetLight/Material/TexParameter/TexEnv/TexGen/ClipPlane/Pointerv, logged) and a lit, textured,
 * fogged, blended ... quad, a triangle and the client arrays' triangle are drawn into the frame's
 * 16x16 cell with the state as it is. What a pop restores must be what Mesa restores, its
 * derived state (the textures sampled, the normal matrix, the clip planes in clip space, the
 * lighting) too. */
#include <stdio.h>

#include "harness.h"

static unsigned state = 9721u;
static unsigned next(void) {
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}
static float frand(float lo, float hi) {
  return lo + (hi - lo) * (float)(next() % 10000u) / 9999.0f;
}
static GLenum pick(const GLenum* v, unsigned n) {
  return v[next() % n];
}
#define PICK(a) pick(a, sizeof(a) / sizeof(a[0]))
static GLboolean coin(void) {
  return (GLboolean)(next() % 2u);
}
static void toggle(GLenum cap) {
  if (coin())
    glEnable(cap);
  else
    glDisable(cap);
}

static const GLbitfield kBits[] = {GL_CURRENT_BIT,
                                   GL_POINT_BIT,
                                   GL_LINE_BIT,
                                   GL_POLYGON_BIT,
                                   GL_POLYGON_STIPPLE_BIT,
                                   GL_PIXEL_MODE_BIT,
                                   GL_LIGHTING_BIT,
                                   GL_FOG_BIT,
                                   GL_DEPTH_BUFFER_BIT,
                                   GL_ACCUM_BUFFER_BIT,
                                   GL_STENCIL_BUFFER_BIT,
                                   GL_VIEWPORT_BIT,
                                   GL_TRANSFORM_BIT,
                                   GL_ENABLE_BIT,
                                   GL_COLOR_BUFFER_BIT,
                                   GL_HINT_BIT,
                                   GL_EVAL_BIT,
                                   GL_LIST_BIT,
                                   GL_TEXTURE_BIT,
                                   GL_SCISSOR_BIT};
#define NBITS (sizeof(kBits) / sizeof(kBits[0]))

/* Every capability the random steps switch (GL_POLYGON_SMOOTH stays off: llvmpipe draws it). */
static const GLenum kCaps[] = {GL_ALPHA_TEST,
                               GL_AUTO_NORMAL,
                               GL_BLEND,
                               GL_CLIP_PLANE0,
                               GL_CLIP_PLANE1,
                               GL_CLIP_PLANE2,
                               GL_CLIP_PLANE3,
                               GL_CLIP_PLANE4,
                               GL_CLIP_PLANE5,
                               GL_COLOR_LOGIC_OP,
                               GL_COLOR_MATERIAL,
                               GL_CULL_FACE,
                               GL_DEPTH_TEST,
                               GL_DITHER,
                               GL_FOG,
                               GL_INDEX_LOGIC_OP,
                               GL_LIGHT0,
                               GL_LIGHT1,
                               GL_LIGHT2,
                               GL_LIGHT3,
                               GL_LIGHT4,
                               GL_LIGHT5,
                               GL_LIGHT6,
                               GL_LIGHT7,
                               GL_LIGHTING,
                               GL_LINE_SMOOTH,
                               GL_LINE_STIPPLE,
                               GL_MAP1_COLOR_4,
                               GL_MAP1_NORMAL,
                               GL_MAP1_VERTEX_3,
                               GL_MAP2_TEXTURE_COORD_2,
                               GL_MAP2_VERTEX_4,
                               GL_NORMALIZE,
                               GL_POINT_SMOOTH,
                               GL_POLYGON_OFFSET_FILL,
                               GL_POLYGON_OFFSET_LINE,
                               GL_POLYGON_OFFSET_POINT,
                               GL_POLYGON_STIPPLE,
                               GL_RESCALE_NORMAL,
                               GL_SCISSOR_TEST,
                               GL_STENCIL_TEST,
                               GL_TEXTURE_1D,
                               GL_TEXTURE_2D,
                               GL_TEXTURE_GEN_S,
                               GL_TEXTURE_GEN_T,
                               GL_TEXTURE_GEN_R,
                               GL_TEXTURE_GEN_Q,
                               GL_POLYGON_SMOOTH,
                               GL_VERTEX_ARRAY,
                               GL_NORMAL_ARRAY,
                               GL_COLOR_ARRAY,
                               GL_TEXTURE_COORD_ARRAY};
#define NCAPS (sizeof(kCaps) / sizeof(kCaps[0]))

static const GLenum kFuncs[] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
static const GLenum kFaces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};

/* The client arrays point into this buffer: floats in [0.05, 0.9]. */
static GLfloat buffer[512];

/* The random steps, one per piece of state; each sets valid values. */
static void stepCurrent(void) {
  glColor4f(frand(0, 1), frand(0, 1), frand(0, 1), frand(0, 1));
  glNormal3f(frand(-1, 1), frand(-1, 1), frand(-1, 1));
  glTexCoord4f(frand(-2, 2), frand(-2, 2), frand(-2, 2), frand(0.5f, 2));
  if (coin()) {
    /* (Not under user clip planes: Mesa clips the raster position against them, liblightlab-gl
     * does not yet — not the attribute stack's.) */
    GLboolean clipped = GL_FALSE;
    unsigned k;
    for (k = 0; k < 6; ++k) clipped = clipped || glIsEnabled(GL_CLIP_PLANE0 + k);
    if (!clipped) glRasterPos3f(frand(-1.2f, 1.2f), frand(-1.2f, 1.2f), frand(-1, 1));
  }
}
static void stepPointLine(void) {
  glPointSize(frand(1, 8));
  glLineWidth(frand(1, 8));
  toggle(GL_POINT_SMOOTH);
  toggle(GL_LINE_SMOOTH);
  toggle(GL_LINE_STIPPLE);
}
static void stepPolygon(void) {
  static const GLenum front[] = {GL_CW, GL_CCW};
  glCullFace(PICK(kFaces));
  glFrontFace(PICK(front));
  toggle(GL_CULL_FACE);
  toggle(GL_POLYGON_OFFSET_FILL);
  toggle(GL_POLYGON_OFFSET_LINE);
  toggle(GL_POLYGON_OFFSET_POINT);
  toggle(GL_POLYGON_STIPPLE);
}
static void stepPixelMode(void) {
  static const GLenum pnames[] = {GL_RED_SCALE,   GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE,
                                  GL_RED_BIAS,    GL_GREEN_BIAS,  GL_BLUE_BIAS,  GL_ALPHA_BIAS,
                                  GL_DEPTH_SCALE, GL_DEPTH_BIAS};
  glPixelZoom(frand(-3, 3), frand(-3, 3));
  glPixelTransferf(PICK(pnames), frand(-2, 2));
  glPixelTransferi(GL_INDEX_SHIFT, (GLint)(next() % 9u) - 4);
  glPixelTransferi(GL_INDEX_OFFSET, (GLint)(next() % 9u) - 4);
  glPixelTransferi(GL_MAP_STENCIL, coin());
}
static void stepLight(void) {
  const GLenum light = GL_LIGHT0 + next() % 8u;
  GLfloat v[4];
  int k;
  for (k = 0; k < 4; ++k) v[k] = frand(-1, 1);
  switch (next() % 7u) {
    case 0:
      glLightfv(light, GL_AMBIENT, v);
      break;
    case 1:
      glLightfv(light, GL_DIFFUSE, v);
      break;
    case 2:
      glLightfv(light, GL_SPECULAR, v);
      break;
    case 3:
      v[3] = coin() ? 0.0f : frand(0.5f, 2);
      glLightfv(light, GL_POSITION, v);
      break;
    case 4:
      glLightfv(light, GL_SPOT_DIRECTION, v);
      break;
    case 5:
      glLightf(light, GL_SPOT_EXPONENT, frand(0, 64));
      glLightf(light, GL_SPOT_CUTOFF, coin() ? 180.0f : frand(10, 90));
      break;
    default:
      glLightf(light, GL_CONSTANT_ATTENUATION, frand(0.5f, 2));
      glLightf(light, GL_LINEAR_ATTENUATION, frand(0, 1));
      glLightf(light, GL_QUADRATIC_ATTENUATION, frand(0, 1));
      break;
  }
}
static void stepMaterial(void) {
  static const GLenum pnames[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION,
                                  GL_AMBIENT_AND_DIFFUSE};
  static const GLenum modes[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                 GL_AMBIENT_AND_DIFFUSE};
  static const GLenum shade[] = {GL_FLAT, GL_SMOOTH};
  GLfloat v[4];
  int k;
  for (k = 0; k < 4; ++k) v[k] = frand(0, 1);
  glMaterialfv(PICK(kFaces), PICK(pnames), v);
  glMaterialf(PICK(kFaces), GL_SHININESS, frand(0, 128));
  glShadeModel(PICK(shade));
  glColorMaterial(PICK(kFaces), PICK(modes));
  toggle(GL_LIGHTING);
}
static void stepLightModel(void) {
  GLfloat v[4];
  int k;
  for (k = 0; k < 4; ++k) v[k] = frand(0, 0.5f);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, coin());
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, coin());
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                coin() ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR);
}
static void stepFog(void) {
  static const GLenum modes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
  static const GLenum hints[] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};
  GLfloat c[4];
  int k;
  for (k = 0; k < 4; ++k) c[k] = frand(0, 1);
  glFogi(GL_FOG_MODE, (GLint)PICK(modes));
  glFogf(GL_FOG_DENSITY, frand(0, 2));
  glFogf(GL_FOG_START, frand(-1, 0.5f));
  glFogf(GL_FOG_END, frand(0.6f, 2));
  glFogf(GL_FOG_INDEX, frand(0, 8));
  glFogfv(GL_FOG_COLOR, c);
  glHint(GL_FOG_HINT, PICK(hints));
  toggle(GL_FOG);
}
static void stepDepthStencil(void) {
  static const GLenum ops[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT};
  glDepthFunc(PICK(kFuncs));
  glClearDepth(frand(0, 1));
  glDepthMask(coin());
  toggle(GL_DEPTH_TEST);
  glStencilFunc(PICK(kFuncs), (GLint)(next() % 256u), next() % 256u);
  glStencilOp(PICK(ops), PICK(ops), PICK(ops));
  glStencilMask(next() % 256u);
  glClearStencil((GLint)(next() % 256u));
  toggle(GL_STENCIL_TEST);
  glClearAccum(frand(-1, 1), frand(-1, 1), frand(-1, 1), frand(-1, 1));
}
static void stepViewportScissor(void) {
  glViewport((GLint)(next() % 64u), (GLint)(next() % 64u), (GLsizei)(1 + next() % 128u),
             (GLsizei)(1 + next() % 128u));
  glDepthRange(frand(0, 1), frand(0, 1));
  glScissor((GLint)(next() % 64u), (GLint)(next() % 64u), (GLsizei)(next() % 128u),
            (GLsizei)(next() % 128u));
  toggle(GL_SCISSOR_TEST);
}
static void stepTransform(void) {
  static const GLenum modes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
  GLdouble e[4];
  const GLenum plane = GL_CLIP_PLANE0 + next() % 6u;
  e[0] = frand(-1, 1), e[1] = frand(-1, 1), e[2] = frand(-1, 1), e[3] = frand(0.2f, 1.5f);
  /* The modelview is the identity throughout: the planes are what they say, in eye space. */
  glClipPlane(plane, e);
  toggle(plane);
  glMatrixMode(PICK(modes));
  toggle(GL_NORMALIZE);
  toggle(GL_RESCALE_NORMAL);
}
static void stepColorBuffer(void) {
  static const GLenum factors[] = {GL_ZERO,           GL_ONE,
                                   GL_SRC_COLOR,      GL_ONE_MINUS_SRC_COLOR,
                                   GL_DST_COLOR,      GL_ONE_MINUS_DST_COLOR,
                                   GL_SRC_ALPHA,      GL_ONE_MINUS_SRC_ALPHA,
                                   GL_DST_ALPHA,      GL_ONE_MINUS_DST_ALPHA,
                                   GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA};
  static const GLenum equations[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                     GL_MIN, GL_MAX};
  static const GLenum ops[] = {GL_CLEAR, GL_AND, GL_COPY, GL_XOR, GL_OR, GL_INVERT, GL_NAND};
  glAlphaFunc(PICK(kFuncs), frand(0, 1));
  glBlendFunc(PICK(factors), PICK(factors));
  glBlendEquation(PICK(equations));
  glBlendColor(frand(0, 1), frand(0, 1), frand(0, 1), frand(0, 1));
  glLogicOp(PICK(ops));
  glColorMask(coin() || coin(), coin() || coin(), coin() || coin(), coin());
  glClearColor(frand(0, 1), frand(0, 1), frand(0, 1), frand(0, 1));
  toggle(GL_ALPHA_TEST);
  toggle(GL_BLEND);
  if (next() % 4u == 0)
    toggle(GL_COLOR_LOGIC_OP);
  else
    glDisable(GL_COLOR_LOGIC_OP);
  toggle(GL_DITHER);
  toggle(GL_INDEX_LOGIC_OP);
}
static void stepEvalList(void) {
  static const GLenum maps[] = {GL_MAP1_COLOR_4, GL_MAP1_NORMAL, GL_MAP1_VERTEX_3,
                                GL_MAP2_TEXTURE_COORD_2, GL_MAP2_VERTEX_4};
  glMapGrid1f((GLint)(1 + next() % 20u), frand(-1, 1), frand(-1, 2));
  glMapGrid2f((GLint)(1 + next() % 20u), frand(-1, 1), frand(-1, 2), (GLint)(1 + next() % 20u),
              frand(-1, 1), frand(-1, 2));
  toggle(PICK(maps));
  toggle(GL_AUTO_NORMAL);
  glListBase(next() % 1000u);
}
static void stepTextureObject(void) {
  static const GLenum names2D[] = {0, 1, 2};
  static const GLenum names1D[] = {0, 3};
  static const GLenum mins[] = {GL_NEAREST,
                                GL_LINEAR,
                                GL_NEAREST_MIPMAP_NEAREST,
                                GL_LINEAR_MIPMAP_NEAREST,
                                GL_NEAREST_MIPMAP_LINEAR,
                                GL_LINEAR_MIPMAP_LINEAR};
  static const GLenum mags[] = {GL_NEAREST, GL_LINEAR};
  static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE};
  const GLenum target = coin() ? GL_TEXTURE_2D : GL_TEXTURE_1D;
  GLfloat border[4];
  int k;
  for (k = 0; k < 4; ++k) border[k] = frand(0, 1);
  if (target == GL_TEXTURE_2D)
    glBindTexture(target, PICK(names2D));
  else
    glBindTexture(target, PICK(names1D));
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)PICK(mins));
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)PICK(mags));
  glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)PICK(wraps));
  glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)PICK(wraps));
  glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameterf(target, GL_TEXTURE_PRIORITY, frand(0, 1));
  toggle(target);
}
static void stepTextureEnv(void) {
  static const GLenum envs[] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE};
  static const GLenum coords[] = {GL_S, GL_T, GL_R, GL_Q};
  static const GLenum gens[] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                GL_TEXTURE_GEN_Q};
  GLfloat v[4];
  int k;
  const unsigned i = next() % 4u;
  for (k = 0; k < 4; ++k) v[k] = frand(0, 1);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)PICK(envs));
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, v);
  for (k = 0; k < 4; ++k) v[k] = frand(-1, 1);
  glTexGenfv(coords[i], coin() ? GL_OBJECT_PLANE : GL_EYE_PLANE, v);
  glTexGeni(
      coords[i], GL_TEXTURE_GEN_MODE,
      i < 2 && next() % 4u == 0 ? GL_SPHERE_MAP : (coin() ? GL_OBJECT_LINEAR : GL_EYE_LINEAR));
  /* GL_TEXTURE_GEN_Q stays off: a q through 0 inside a primitive has no exact answer. */
  if (i < 3) toggle(gens[i]);
}
static void stepPixelStore(void) {
  static const GLenum bools[] = {GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES,
                                 GL_UNPACK_LSB_FIRST};
  static const GLenum counts[] = {GL_PACK_ROW_LENGTH,   GL_PACK_SKIP_ROWS,   GL_PACK_SKIP_PIXELS,
                                  GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS};
  static const GLint aligns[] = {1, 2, 4, 8};
  glPixelStorei(PICK(bools), coin());
  glPixelStorei(PICK(counts), (GLint)(next() % 40u));
  glPixelStorei(coin() ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, aligns[next() % 4u]);
}
static void clientToggle(GLenum array) {
  if (coin())
    glEnableClientState(array);
  else
    glDisableClientState(array);
}
static void stepArrays(void) {
  static const GLenum formats[] = {
      GL_V2F,         GL_V3F,         GL_C4UB_V2F,        GL_C4UB_V3F,       GL_C3F_V3F,
      GL_N3F_V3F,     GL_C4F_N3F_V3F, GL_T2F_V3F,         GL_T4F_V4F,        GL_T2F_C4UB_V3F,
      GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
  static const GLsizei strides[] = {0, 16, 32};
  const GLfloat* p = buffer + next() % 64u;
  if (next() % 3u == 0) {
    glInterleavedArrays(PICK(formats), coin() ? 0 : 64, p);
    return;
  }
  switch (next() % 4u) {
    case 0:
      glVertexPointer(2 + (GLint)(next() % 3u), GL_FLOAT, strides[next() % 3u], p);
      break;
    case 1:
      glNormalPointer(GL_FLOAT, strides[next() % 3u], p);
      break;
    case 2:
      glColorPointer(3 + (GLint)(next() % 2u), GL_FLOAT, strides[next() % 3u], p);
      break;
    default:
      glTexCoordPointer(1 + (GLint)(next() % 4u), GL_FLOAT, strides[next() % 3u], p);
      break;
  }
  clientToggle(GL_VERTEX_ARRAY);
  clientToggle(GL_NORMAL_ARRAY);
  clientToggle(GL_COLOR_ARRAY);
  clientToggle(GL_TEXTURE_COORD_ARRAY);
}

/* Mesa 22.3 restores only the groups it marked changed since the push (ctx->PopAttribState),
 * and a pop sets the marks back to those of the push below it: a change made while a push was
 * on top is forgotten by its pop, so an earlier push's pop leaves that state as it is. GL says
 * a pop restores everything its push saved. Before each pop, this changes one state of every
 * group and puts it back (with a query between, which flushes Mesa's current values), so Mesa
 * marks every group and restores what GL restores. (docs/gl.md; mesaDepartures() shows it.) */
static void touchAll(void) {
  GLfloat f4[4], g4[4], z[2];
  GLdouble d[2];
  GLint i[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, f4);
  glClearAccum(f4[0] > 0 ? -0.5f : 0.5f, 0, 0, 0);
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, g4);
  glClearAccum(f4[0], f4[1], f4[2], f4[3]);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, f4);
  glClearColor(f4[0] > 0.5f ? 0.0f : 1.0f, 0, 0, 0);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, g4);
  glClearColor(f4[0], f4[1], f4[2], f4[3]);
  glGetFloatv(GL_CURRENT_COLOR, f4);
  glColor4f(f4[0] > 0.5f ? 0.0f : 1.0f, 0, 0, 0);
  glGetFloatv(GL_CURRENT_COLOR, g4);
  glColor4fv(f4);
  glGetFloatv(GL_CURRENT_COLOR, g4);
  glGetDoublev(GL_DEPTH_CLEAR_VALUE, d);
  glClearDepth(d[0] > 0.5 ? 0.0 : 1.0);
  glGetDoublev(GL_DEPTH_CLEAR_VALUE, d + 1);
  glClearDepth(d[0]);
  if (glIsEnabled(GL_DITHER)) {
    glDisable(GL_DITHER);
    glEnable(GL_DITHER);
  } else {
    glEnable(GL_DITHER);
    glDisable(GL_DITHER);
  }
  if (glIsEnabled(GL_AUTO_NORMAL)) {
    glDisable(GL_AUTO_NORMAL);
    glEnable(GL_AUTO_NORMAL);
  } else {
    glEnable(GL_AUTO_NORMAL);
    glDisable(GL_AUTO_NORMAL);
  }
  glGetFloatv(GL_FOG_INDEX, f4);
  glFogf(GL_FOG_INDEX, f4[0] + 1.0f);
  glGetFloatv(GL_FOG_INDEX, g4);
  glFogf(GL_FOG_INDEX, f4[0]);
  glGetIntegerv(GL_FOG_HINT, i);
  glHint(GL_FOG_HINT, i[0] == GL_NICEST ? GL_FASTEST : GL_NICEST);
  glGetIntegerv(GL_FOG_HINT, i + 1);
  glHint(GL_FOG_HINT, (GLenum)i[0]);
  glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, i);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, !i[0]);
  glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, i + 1);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, i[0]);
  glGetFloatv(GL_LINE_WIDTH, f4);
  glLineWidth(f4[0] + 1.0f);
  glGetFloatv(GL_LINE_WIDTH, g4);
  glLineWidth(f4[0]);
  glGetIntegerv(GL_LIST_BASE, i);
  glListBase((GLuint)i[0] + 1u);
  glGetIntegerv(GL_LIST_BASE, i + 1);
  glListBase((GLuint)i[0]);
  glGetFloatv(GL_ZOOM_X, z);
  glGetFloatv(GL_ZOOM_Y, z + 1);
  glPixelZoom(z[0] + 1.0f, z[1]);
  glGetFloatv(GL_ZOOM_X, g4);
  glPixelZoom(z[0], z[1]);
  glGetFloatv(GL_POINT_SIZE, f4);
  glPointSize(f4[0] + 1.0f);
  glGetFloatv(GL_POINT_SIZE, g4);
  glPointSize(f4[0]);
  glGetIntegerv(GL_FRONT_FACE, i);
  glFrontFace(i[0] == GL_CW ? GL_CCW : GL_CW);
  glGetIntegerv(GL_FRONT_FACE, i + 1);
  glFrontFace((GLenum)i[0]);
  glGetIntegerv(GL_SCISSOR_BOX, i);
  glScissor(i[0] + 1, i[1], i[2], i[3]);
  glGetIntegerv(GL_SCISSOR_BOX, i);
  glScissor(i[0] - 1, i[1], i[2], i[3]);
  glGetIntegerv(GL_STENCIL_CLEAR_VALUE, i);
  glClearStencil(i[0] ^ 1);
  glGetIntegerv(GL_STENCIL_CLEAR_VALUE, i + 1);
  glClearStencil(i[0]);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f4);
  g4[0] = f4[0] > 0.5f ? 0.0f : 1.0f, g4[1] = f4[1], g4[2] = f4[2], g4[3] = f4[3];
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, g4);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, g4);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f4);
  glGetIntegerv(GL_MATRIX_MODE, i);
  glMatrixMode(i[0] == GL_TEXTURE ? GL_MODELVIEW : GL_TEXTURE);
  glGetIntegerv(GL_MATRIX_MODE, i + 1);
  glMatrixMode((GLenum)i[0]);
  {
    GLdouble e[2];
    glGetDoublev(GL_DEPTH_RANGE, d);
    glDepthRange(d[0] > 0.5 ? 0.0 : 1.0, d[1]);
    glGetDoublev(GL_DEPTH_RANGE, e);
    glDepthRange(d[0], d[1]);
  }
}

typedef void (*Step)(void);
static const Step kSteps[] = {
    stepCurrent,    stepPointLine,   stepPolygon,  stepPixelMode,     stepLight,
    stepMaterial,   stepLightModel,  stepFog,      stepDepthStencil,  stepViewportScissor,
    stepTransform,  stepColorBuffer, stepEvalList, stepTextureObject, stepTextureEnv,
    stepPixelStore, stepArrays};
#define NSTEPS (sizeof(kSteps) / sizeof(kSteps[0]))

static GLbitfield randomMask(void) {
  const unsigned r = next() % 10u;
  GLbitfield m = 0;
  unsigned k;
  if (r < 5) return kBits[next() % NBITS];
  if (r < 8) {
    for (k = 0; k < 4; ++k) m |= kBits[next() % NBITS];
    return m;
  }
  return GL_ALL_ATTRIB_BITS;
}

static void logOne(const char* frame, const char* what, int n, const GLfloat* v) {
  char label[512];
  snprintf(label, sizeof label, "%s %s", frame, what);
  logFloats(label, n, v);
}
static void getF(const char* frame, const char* what, GLenum pname, int n) {
  GLfloat v[16];
  glGetFloatv(pname, v);
  logOne(frame, what, n, v);
}
static void getI(const char* frame, const char* what, GLenum pname, int n) {
  GLint v[16];
  char label[512];
  glGetIntegerv(pname, v);
  snprintf(label, sizeof label, "%s %s", frame, what);
  logInts(label, n, v);
}
#define GETF(pname, n) getF(frame, #pname, pname, n)
#define GETI(pname, n) getI(frame, #pname, pname, n)

/* Every state of every group, and the client state. */
static void logAll(const char* frame) {
  static const GLenum lightParams[] = {GL_AMBIENT,
                                       GL_DIFFUSE,
                                       GL_SPECULAR,
                                       GL_POSITION,
                                       GL_SPOT_DIRECTION,
                                       GL_SPOT_EXPONENT,
                                       GL_SPOT_CUTOFF,
                                       GL_CONSTANT_ATTENUATION,
                                       GL_LINEAR_ATTENUATION,
                                       GL_QUADRATIC_ATTENUATION};
  static const int lightCounts[] = {4, 4, 4, 4, 3, 1, 1, 1, 1, 1};
  static const GLenum matParams[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION,
                                     GL_SHININESS};
  static const GLenum texParams[] = {GL_TEXTURE_MIN_FILTER,   GL_TEXTURE_MAG_FILTER,
                                     GL_TEXTURE_WRAP_S,       GL_TEXTURE_WRAP_T,
                                     GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY};
  static const GLenum coords[] = {GL_S, GL_T, GL_R, GL_Q};
  GLfloat v[16];
  GLboolean on[NCAPS];
  GLint i32[4];
  GLdouble plane[4];
  char what[192];
  unsigned k, p;
  void* ptr;
  GETF(GL_CURRENT_COLOR, 4);
  GETF(GL_CURRENT_NORMAL, 3);
  GETF(GL_CURRENT_TEXTURE_COORDS, 4);
  GETF(GL_CURRENT_RASTER_POSITION, 4);
  GETF(GL_CURRENT_RASTER_COLOR, 4);
  {
    /* Recorded, not compared: Mesa's raster position takes other texture coordinates under
     * texgen (not the attribute stack's: docs/gl.md). */
    char text[96];
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    snprintf(text, sizeof text, "%g %g %g %g", v[0], v[1], v[2], v[3]);
    snprintf(what, sizeof what, "%s GL_CURRENT_RASTER_TEXTURE_COORDS", frame);
    logInfo(what, text);
  }
  GETF(GL_CURRENT_RASTER_DISTANCE, 1);
  GETI(GL_CURRENT_RASTER_POSITION_VALID, 1);
  GETF(GL_POINT_SIZE, 1);
  GETF(GL_LINE_WIDTH, 1);
  GETI(GL_CULL_FACE_MODE, 1);
  GETI(GL_FRONT_FACE, 1);
  GETF(GL_ZOOM_X, 1);
  GETF(GL_ZOOM_Y, 1);
  GETF(GL_RED_SCALE, 1);
  GETF(GL_GREEN_SCALE, 1);
  GETF(GL_BLUE_SCALE, 1);
  GETF(GL_ALPHA_SCALE, 1);
  GETF(GL_RED_BIAS, 1);
  GETF(GL_GREEN_BIAS, 1);
  GETF(GL_BLUE_BIAS, 1);
  GETF(GL_ALPHA_BIAS, 1);
  GETF(GL_DEPTH_SCALE, 1);
  GETF(GL_DEPTH_BIAS, 1);
  GETI(GL_INDEX_SHIFT, 1);
  GETI(GL_INDEX_OFFSET, 1);
  GETI(GL_MAP_STENCIL, 1);
  for (k = 0; k < 8; ++k) {
    for (p = 0; p < 10; ++p) {
      glGetLightfv(GL_LIGHT0 + k, lightParams[p], v);
      snprintf(what, sizeof what, "light%u param%u", k, p);
      logOne(frame, what, lightCounts[p], v);
    }
  }
  for (k = 0; k < 2; ++k) {
    for (p = 0; p < 5; ++p) {
      glGetMaterialfv(k ? GL_BACK : GL_FRONT, matParams[p], v);
      snprintf(what, sizeof what, "material%u param%u", k, p);
      logOne(frame, what, p == 4 ? 1 : 4, v);
    }
  }
  GETF(GL_LIGHT_MODEL_AMBIENT, 4);
  GETI(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  GETI(GL_LIGHT_MODEL_TWO_SIDE, 1);
  GETI(GL_LIGHT_MODEL_COLOR_CONTROL, 1);
  GETI(GL_SHADE_MODEL, 1);
  GETI(GL_COLOR_MATERIAL_FACE, 1);
  GETI(GL_COLOR_MATERIAL_PARAMETER, 1);
  GETI(GL_FOG_MODE, 1);
  GETF(GL_FOG_DENSITY, 1);
  GETF(GL_FOG_START, 1);
  GETF(GL_FOG_END, 1);
  GETF(GL_FOG_INDEX, 1);
  GETF(GL_FOG_COLOR, 4);
  GETI(GL_FOG_HINT, 1);
  GETI(GL_DEPTH_FUNC, 1);
  GETF(GL_DEPTH_CLEAR_VALUE, 1);
  GETI(GL_DEPTH_WRITEMASK, 1);
  GETF(GL_ACCUM_CLEAR_VALUE, 4);
  GETI(GL_STENCIL_FUNC, 1);
  GETI(GL_STENCIL_REF, 1);
  GETI(GL_STENCIL_VALUE_MASK, 1);
  GETI(GL_STENCIL_FAIL, 1);
  GETI(GL_STENCIL_PASS_DEPTH_FAIL, 1);
  GETI(GL_STENCIL_PASS_DEPTH_PASS, 1);
  GETI(GL_STENCIL_WRITEMASK, 1);
  GETI(GL_STENCIL_CLEAR_VALUE, 1);
  GETI(GL_VIEWPORT, 4);
  GETF(GL_DEPTH_RANGE, 2);
  GETI(GL_MATRIX_MODE, 1);
  for (k = 0; k < 6; ++k) {
    glGetClipPlane(GL_CLIP_PLANE0 + k, plane);
    for (p = 0; p < 4; ++p) v[p] = (GLfloat)plane[p];
    snprintf(what, sizeof what, "clip plane %u", k);
    logOne(frame, what, 4, v);
  }
  GETI(GL_ALPHA_TEST_FUNC, 1);
  GETF(GL_ALPHA_TEST_REF, 1);
  GETI(GL_BLEND_SRC, 1);
  GETI(GL_BLEND_DST, 1);
  GETI(GL_BLEND_EQUATION, 1);
  GETF(GL_BLEND_COLOR, 4);
  GETI(GL_LOGIC_OP_MODE, 1);
  GETI(GL_COLOR_WRITEMASK, 4);
  GETF(GL_COLOR_CLEAR_VALUE, 4);
  GETF(GL_MAP1_GRID_DOMAIN, 2);
  GETI(GL_MAP1_GRID_SEGMENTS, 1);
  GETF(GL_MAP2_GRID_DOMAIN, 4);
  GETI(GL_MAP2_GRID_SEGMENTS, 2);
  GETI(GL_LIST_BASE, 1);
  GETI(GL_TEXTURE_BINDING_1D, 1);
  GETI(GL_TEXTURE_BINDING_2D, 1);
  for (k = 0; k < 2; ++k) {
    for (p = 0; p < 6; ++p) {
      glGetTexParameterfv(k ? GL_TEXTURE_1D : GL_TEXTURE_2D, texParams[p], v);
      snprintf(what, sizeof what, "texture%uD param%u", 2 - k, p);
      logOne(frame, what, p == 4 ? 4 : 1, v);
    }
  }
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, v);
  logOne(frame, "env color", 4, v);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, i32);
  v[0] = (GLfloat)i32[0];
  logOne(frame, "env mode", 1, v);
  for (k = 0; k < 4; ++k) {
    glGetTexGeniv(coords[k], GL_TEXTURE_GEN_MODE, i32);
    v[0] = (GLfloat)i32[0];
    glGetTexGenfv(coords[k], GL_OBJECT_PLANE, v + 1);
    glGetTexGenfv(coords[k], GL_EYE_PLANE, v + 5);
    snprintf(what, sizeof what, "texgen %u mode object eye", k);
    logOne(frame, what, 9, v);
  }
  GETI(GL_SCISSOR_BOX, 4);
  for (k = 0; k < NCAPS; ++k) on[k] = glIsEnabled(kCaps[k]);
  snprintf(what, sizeof what, "%s enables", frame);
  logBools(what, NCAPS, on);
  GETI(GL_ATTRIB_STACK_DEPTH, 1);
  GETI(GL_CLIENT_ATTRIB_STACK_DEPTH, 1);
  GETI(GL_PACK_SWAP_BYTES, 1);
  GETI(GL_PACK_LSB_FIRST, 1);
  GETI(GL_PACK_ROW_LENGTH, 1);
  GETI(GL_PACK_SKIP_ROWS, 1);
  GETI(GL_PACK_SKIP_PIXELS, 1);
  GETI(GL_PACK_ALIGNMENT, 1);
  GETI(GL_UNPACK_SWAP_BYTES, 1);
  GETI(GL_UNPACK_LSB_FIRST, 1);
  GETI(GL_UNPACK_ROW_LENGTH, 1);
  GETI(GL_UNPACK_SKIP_ROWS, 1);
  GETI(GL_UNPACK_SKIP_PIXELS, 1);
  GETI(GL_UNPACK_ALIGNMENT, 1);
  GETI(GL_VERTEX_ARRAY_SIZE, 1);
  GETI(GL_VERTEX_ARRAY_TYPE, 1);
  GETI(GL_VERTEX_ARRAY_STRIDE, 1);
  GETI(GL_NORMAL_ARRAY_TYPE, 1);
  GETI(GL_NORMAL_ARRAY_STRIDE, 1);
  GETI(GL_COLOR_ARRAY_SIZE, 1);
  GETI(GL_COLOR_ARRAY_TYPE, 1);
  GETI(GL_COLOR_ARRAY_STRIDE, 1);
  GETI(GL_TEXTURE_COORD_ARRAY_SIZE, 1);
  GETI(GL_TEXTURE_COORD_ARRAY_TYPE, 1);
  GETI(GL_TEXTURE_COORD_ARRAY_STRIDE, 1);
  {
    static const GLenum pointers[] = {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER,
                                      GL_COLOR_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER};
    GLint offsets[4];
    for (k = 0; k < 4; ++k) {
      glGetPointerv(pointers[k], &ptr);
      offsets[k] = ptr == NULL ? -1 : (GLint)((const char*)ptr - (const char*)buffer);
    }
    snprintf(what, sizeof what, "%s array offsets", frame);
    logInts(what, 4, offsets);
  }
  snprintf(what, sizeof what, "%s error", frame);
  logError(what);
}

/* The frame's picture in its 16x16 cell: a lit, textured quad (planar, z = 0.25 + 0.1 x + 0.05 y,
 * and in front of the eye: its depth does not depend on the diagonal it is split along, and fog's
 * |z| is linear over it), a triangle across it, and the
 * client arrays' triangle — with the state as the steps left it, but the cell's own viewport and
 * scissor box (put back afterwards). */
static void drawCell(int frame) {
  /* Switched, pushed and queried, but off while drawing: Mesa draws polygons with any of them
   * through its draw module, which splits quads the other way (poly's work, this session). */
  static const GLenum undrawn[] = {GL_POLYGON_STIPPLE, GL_POLYGON_OFFSET_FILL,
                                   GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT};
  GLboolean was[4];
  GLint viewport[4], box[4], shade;
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
  const GLint x = (frame % 8) * 16, y = (frame / 8) * 16;
  unsigned k;
  for (k = 0; k < 4; ++k) {
    was[k] = glIsEnabled(undrawn[k]);
    glDisable(undrawn[k]);
  }
  /* Fog over GL_FLAT: Mesa's differs (the fog's work, not the stacks': docs/gl.md). */
  glGetIntegerv(GL_SHADE_MODEL, &shade);
  if (glIsEnabled(GL_FOG)) glShadeModel(GL_SMOOTH);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glGetIntegerv(GL_SCISSOR_BOX, box);
  glViewport(x, y, 16, 16);
  glScissor(x, y, 16, 16);
  glEnable(GL_SCISSOR_TEST);
  glBegin(GL_QUADS);
  glNormal3f(0.2f, 0.3f, 0.9f);
  glColor4f(0.9f, 0.4f, 0.2f, 0.8f);
  glTexCoord2f(-0.13f, -0.21f);
  glVertex3f(-0.83f, -0.77f, 0.1285f);
  glNormal3f(-0.3f, 0.1f, 0.95f);
  glColor4f(0.3f, 0.8f, 0.4f, 0.6f);
  glTexCoord2f(1.17f, -0.09f);
  glVertex3f(0.79f, -0.81f, 0.2885f);
  glNormal3f(0.1f, -0.4f, 0.9f);
  glColor4f(0.2f, 0.3f, 0.9f, 1.0f);
  glTexCoord2f(1.07f, 1.19f);
  glVertex3f(0.86f, 0.74f, 0.373f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glColor4f(0.7f, 0.7f, 0.1f, 0.4f);
  glTexCoord2f(-0.11f, 1.03f);
  glVertex3f(-0.76f, 0.82f, 0.215f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor4f(0.1f, 0.9f, 0.8f, 0.7f);
  glVertex3f(-0.9f, 0.1f, 0.1f);
  glColor4f(0.8f, 0.1f, 0.6f, 0.3f);
  glVertex3f(0.7f, -0.6f, 0.6f);
  glVertex3f(0.3f, 0.9f, 0.35f);
  glEnd();
  {
    /* Not with 4-component positions: their w, read from the buffer, may be near 0 or below. */
    GLint size;
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &size);
    if (size < 4) glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  glScissor(box[0], box[1], box[2], box[3]);
  if (!scissor) glDisable(GL_SCISSOR_TEST);
  for (k = 0; k < 4; ++k) {
    if (was[k]) glEnable(undrawn[k]);
  }
  glShadeModel((GLenum)shade);
}

static void texture(GLenum target, GLuint name, int size, int levels) {
  GLubyte texels[16 * 16 * 4];
  int level, k;
  glBindTexture(target, name);
  for (level = 0; level < levels; ++level) {
    const int s = size >> level;
    for (k = 0; k < s * (target == GL_TEXTURE_2D ? s : 1) * 4; ++k)
      texels[k] = (GLubyte)(next() % 256u);
    if (target == GL_TEXTURE_2D)
      glTexImage2D(target, level, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    else
      glTexImage1D(target, level, GL_RGBA, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  }
}

/* The errors and the display lists, before the random frames. */
static void errors(void) {
  GLuint list;
  int k;
  GLint depth[2];
  glPopAttrib();
  logError("pop on an empty stack");
  glPopClientAttrib();
  logError("client pop on an empty stack");
  getI("limits", "GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH, 1);
  getI("limits", "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1);
  for (k = 0; k < 17; ++k) {
    glPushAttrib(GL_LIGHTING_BIT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  }
  logError("the 17th pushes");
  getI("full", "GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH, 1);
  getI("full", "GL_CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH, 1);
  for (k = 0; k < 16; ++k) {
    glPopAttrib();
    glPopClientAttrib();
  }
  logError("16 pops");
  glBegin(GL_TRIANGLES);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glEnd();
  logError("glPushAttrib inside glBegin");
  glBegin(GL_TRIANGLES);
  glPopAttrib();
  glEnd();
  logError("glPopAttrib inside glBegin");
  glBegin(GL_TRIANGLES);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  glEnd();
  logError("glPushClientAttrib inside glBegin");
  glBegin(GL_TRIANGLES);
  glInterleavedArrays(GL_V3F, 0, buffer);
  glEnd();
  logError("glInterleavedArrays inside glBegin");
  glInterleavedArrays(GL_V3F, -4, buffer);
  logError("glInterleavedArrays stride -4");
  glInterleavedArrays(GL_RGBA, 0, buffer);
  logError("glInterleavedArrays GL_RGBA");
  getI("after the errors", "GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH, 1);
  getI("after the errors", "GL_CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH, 1);
  getI("after the errors", "GL_VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE, 1);

  /* GL 1.1 §5.4: the server stack's commands compile, the client stack's run at once. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPushAttrib(GL_FOG_BIT | GL_ENABLE_BIT);
  glEnable(GL_FOG);
  glFogf(GL_FOG_DENSITY, 0.25f);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glEndList();
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, depth);
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, depth + 1);
  logInts("compiled: depth, client depth", 2, depth);
  glCallList(list);
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, depth);
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, depth + 1);
  logInts("called: depth, client depth", 2, depth);
  {
    const char* frame = "called";
    GETF(GL_FOG_DENSITY, 1);
  }
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  glPopAttrib();
  glPopClientAttrib();
  glEndList();
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, depth);
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, depth + 1);
  logInts("compiled and executed pops: depth, client depth", 2, depth);
  {
    const char* frame = "popped";
    GETF(GL_FOG_DENSITY, 1);
  }
  logBools("popped GL_FOG", 1, (GLboolean[]){glIsEnabled(GL_FOG)});
  glDeleteLists(list, 1);
  logError("lists");
}

/* Each of glInterleavedArrays' 14 formats, with its own stride and with 100: what it enables,
 * disables and points where (the arrays set before it point elsewhere). */
static void interleavedFormats(void) {
  static const GLenum formats[] = {
      GL_V2F,         GL_V3F,         GL_C4UB_V2F,        GL_C4UB_V3F,       GL_C3F_V3F,
      GL_N3F_V3F,     GL_C4F_N3F_V3F, GL_T2F_V3F,         GL_T4F_V4F,        GL_T2F_C4UB_V3F,
      GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
  static const GLenum pointers[] = {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER,
                                    GL_COLOR_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER};
  static const GLenum arrays[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY,
                                  GL_TEXTURE_COORD_ARRAY};
  static const GLenum values[] = {
      GL_VERTEX_ARRAY_SIZE,        GL_VERTEX_ARRAY_TYPE,         GL_VERTEX_ARRAY_STRIDE,
      GL_NORMAL_ARRAY_TYPE,        GL_NORMAL_ARRAY_STRIDE,       GL_COLOR_ARRAY_SIZE,
      GL_COLOR_ARRAY_TYPE,         GL_COLOR_ARRAY_STRIDE,        GL_TEXTURE_COORD_ARRAY_SIZE,
      GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE};
  unsigned f, k, pass;
  for (f = 0; f < 14; ++f) {
    for (pass = 0; pass < 2; ++pass) {
      GLint v[11 + 4 + 4];
      char label[128];
      void* ptr;
      glVertexPointer(4, GL_FLOAT, 4, buffer + 200);
      glNormalPointer(GL_FLOAT, 8, buffer + 210);
      glColorPointer(4, GL_FLOAT, 12, buffer + 220);
      glTexCoordPointer(1, GL_FLOAT, 16, buffer + 230);
      for (k = 0; k < 4; ++k) glEnableClientState(arrays[k]);
      glInterleavedArrays(formats[f], pass ? 100 : 0, buffer + 4);
      for (k = 0; k < 11; ++k) glGetIntegerv(values[k], v + k);
      for (k = 0; k < 4; ++k) {
        glGetPointerv(pointers[k], &ptr);
        v[11 + k] = (GLint)((const char*)ptr - (const char*)buffer);
        v[15 + k] = glIsEnabled(arrays[k]);
      }
      snprintf(label, sizeof label, "interleaved format %u stride %d", f, pass ? 100 : 0);
      logInts(label, 19, v);
    }
  }
  logError("interleaved formats");
}

/* Where Mesa 22.3 departs from GL's glPopAttrib (recorded, not compared; docs/gl.md). */
static void mesaDepartures(void) {
  GLfloat width;
  char text[32];
  /* GL_ENABLE_BIT saves GL_LIGHTi; Mesa's pop does not restore it (GL: GL_TRUE). */
  glEnable(GL_LIGHT1);
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_LIGHT1);
  glPopAttrib();
  logInfo("GL_LIGHT1 after pop(GL_ENABLE_BIT)", glIsEnabled(GL_LIGHT1) ? "GL_TRUE" : "GL_FALSE");
  glDisable(GL_LIGHT1);
  /* A change made under a second push: Mesa's first pop forgets it was made, the second does
   * not restore it (GL: 1). */
  glPushAttrib(GL_LINE_BIT);
  glPushAttrib(GL_POINT_BIT);
  glLineWidth(3.0f);
  glPopAttrib();
  glPopAttrib();
  glGetFloatv(GL_LINE_WIDTH, &width);
  snprintf(text, sizeof text, "%g", width);
  logInfo("GL_LINE_WIDTH after nested pops", text);
  glLineWidth(1.0f);
  /* GL_LIGHTING_BIT restores the lights' switches (in Mesa too). */
  glEnable(GL_LIGHT3);
  glPushAttrib(GL_LIGHTING_BIT);
  glDisable(GL_LIGHT3);
  glPopAttrib();
  logBools("GL_LIGHT3 after pop(GL_LIGHTING_BIT)", 1, (GLboolean[]){glIsEnabled(GL_LIGHT3)});
  glDisable(GL_LIGHT3);
  logError("departures");
}

static void draw(void) {
  int frame, s, k;
  GLuint list = glGenLists(1);
  /* Positive: the arrays' triangle stays at eye z > 0, where fog's |z| is linear (Mesa
   * interpolates the fog coordinate from the vertices; liblightlab-gl takes |z| per fragment). */
  for (k = 0; k < 512; ++k) buffer[k] = frand(0.05f, 0.9f);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  texture(GL_TEXTURE_2D, 0, 4, 1);
  texture(GL_TEXTURE_2D, 1, 8, 1);
  texture(GL_TEXTURE_2D, 2, 16, 5);
  texture(GL_TEXTURE_1D, 0, 8, 1);
  texture(GL_TEXTURE_1D, 3, 16, 5);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindTexture(GL_TEXTURE_1D, 0);
  errors();
  interleavedFormats();
  mesaDepartures();
  /* The lights' switches stay as they are here (Mesa's glPopAttrib(GL_ENABLE_BIT) leaves
   * GL_LIGHTi alone: mesaDepartures()), and GL_COLOR_MATERIAL off (Mesa's tracked material
   * reads back differently: docs/gl.md). */
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT2);
  glEnable(GL_LIGHT5);
  for (frame = 0; frame < 64; ++frame) {
    char label[128];
    const int steps = 4 + (int)(next() % 8u);
    const GLboolean compiled = next() % 6u == 0;
    if (compiled) glNewList(list, GL_COMPILE);
    if (compiled) logInfo("compiled", "");
    for (s = 0; s < steps; ++s) {
      const unsigned r = next() % 16u;
      if (r < 3) {
        const GLbitfield mask = randomMask();
        glPushAttrib(mask);
        snprintf(label, sizeof label, "frame %d step %d push 0x%x", frame, s, (unsigned)mask);
        logError(label);
      } else if (r < 6 && !compiled) {
        touchAll();
        glPopAttrib();
        snprintf(label, sizeof label, "frame %d step %d pop", frame, s);
        logError(label);
      } else if (r == 6) {
        static const GLbitfield masks[] = {GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT,
                                           GL_CLIENT_ALL_ATTRIB_BITS};
        glPushClientAttrib(masks[next() % 3u]);
        snprintf(label, sizeof label, "frame %d step %d client push", frame, s);
        logError(label);
      } else if (r == 7) {
        glPopClientAttrib();
        snprintf(label, sizeof label, "frame %d step %d client pop", frame, s);
        logError(label);
      } else {
        const unsigned which = next() % NSTEPS;
        kSteps[which]();
        snprintf(label, sizeof label, "frame %d step %d state %u", frame, s, which);
        logError(label);
      }
    }
    if (compiled) {
      glEndList();
      glCallList(list);
    }
    snprintf(label, sizeof label, "frame %d", frame);
    logAll(label);
    drawCell(frame);
    snprintf(label, sizeof label, "frame %d drawn", frame);
    logError(label);
  }
  glDeleteLists(list, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  harnessStencilBits = 8;
  return harnessRun(argc, argv, 128, 128, draw);
}
