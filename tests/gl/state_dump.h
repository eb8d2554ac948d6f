/* Every glGet pname of OpenGL 1.1 (the glGet page of the 1.1 reference, GL 1.1 tables 6.x), the
 * 1.2–1.3 ones programs use, and every capability, queried through all four typed getters and
 * glIsEnabled; each answer and each error logged, so that two builds' logs (Mesa's and
 * liblightlab-gl's) compare every state value. Included by get_all.c and list_commands.c (one
 * translation unit each: everything here is static).
 *
 * The rows marked OWNED are state that another part of issue 28 adds (polygon mode, offset
 * and stipple, line stipple, wide and smooth lines and points, the attribute stacks, pixel
 * maps): recorded as '#' info lines, not compared, until their work lands; DIFFERS rows are a
 * difference from Mesa that docs/gl.md lists (none now: GL_MAX_TEXTURE_SIZE is Mesa's 16384). */
#ifndef LIGHTLAB_TESTS_GL_STATE_DUMP_H
#define LIGHTLAB_TESTS_GL_STATE_DUMP_H

#include <stdio.h>
#include <string.h>

#include "harness.h"

typedef struct {
  GLenum pname;
  const char* name;
  int n;     /* values */
  int owned; /* 1: another helper's state; 2: a listed difference from Mesa (docs/gl.md) */
} DumpPname;

#define P(e, n) \
  { e, #e, n, 0 }
#define OWNED(e, n) \
  { e, #e, n, 1 }
#define DIFFERS(e, n) \
  { e, #e, n, 2 }

static const DumpPname kDumpPnames[] = {
    P(GL_ACCUM_ALPHA_BITS, 1),
    P(GL_ACCUM_BLUE_BITS, 1),
    P(GL_ACCUM_CLEAR_VALUE, 4),
    P(GL_ACCUM_GREEN_BITS, 1),
    P(GL_ACCUM_RED_BITS, 1),
    P(GL_ALPHA_BIAS, 1),
    P(GL_ALPHA_BITS, 1),
    P(GL_ALPHA_SCALE, 1),
    P(GL_ALPHA_TEST, 1),
    P(GL_ALPHA_TEST_FUNC, 1),
    P(GL_ALPHA_TEST_REF, 1),
    OWNED(GL_ATTRIB_STACK_DEPTH, 1),
    P(GL_AUTO_NORMAL, 1),
    P(GL_AUX_BUFFERS, 1),
    P(GL_BLEND, 1),
    P(GL_BLEND_DST, 1),
    P(GL_BLEND_SRC, 1),
    P(GL_BLUE_BIAS, 1),
    P(GL_BLUE_BITS, 1),
    P(GL_BLUE_SCALE, 1),
    OWNED(GL_CLIENT_ATTRIB_STACK_DEPTH, 1),
    P(GL_CLIP_PLANE0, 1),
    P(GL_CLIP_PLANE1, 1),
    P(GL_CLIP_PLANE2, 1),
    P(GL_CLIP_PLANE3, 1),
    P(GL_CLIP_PLANE4, 1),
    P(GL_CLIP_PLANE5, 1),
    P(GL_COLOR_ARRAY, 1),
    P(GL_COLOR_ARRAY_SIZE, 1),
    P(GL_COLOR_ARRAY_STRIDE, 1),
    P(GL_COLOR_ARRAY_TYPE, 1),
    P(GL_COLOR_CLEAR_VALUE, 4),
    P(GL_COLOR_LOGIC_OP, 1),
    P(GL_COLOR_MATERIAL, 1),
    P(GL_COLOR_MATERIAL_FACE, 1),
    P(GL_COLOR_MATERIAL_PARAMETER, 1),
    P(GL_COLOR_WRITEMASK, 4),
    P(GL_CULL_FACE, 1),
    P(GL_CULL_FACE_MODE, 1),
    P(GL_CURRENT_COLOR, 4),
    P(GL_CURRENT_INDEX, 1),
    P(GL_CURRENT_NORMAL, 3),
    P(GL_CURRENT_RASTER_COLOR, 4),
    P(GL_CURRENT_RASTER_DISTANCE, 1),
    P(GL_CURRENT_RASTER_INDEX, 1),
    P(GL_CURRENT_RASTER_POSITION, 4),
    P(GL_CURRENT_RASTER_POSITION_VALID, 1),
    P(GL_CURRENT_RASTER_TEXTURE_COORDS, 4),
    P(GL_CURRENT_TEXTURE_COORDS, 4),
    P(GL_DEPTH_BIAS, 1),
    P(GL_DEPTH_BITS, 1),
    P(GL_DEPTH_CLEAR_VALUE, 1),
    P(GL_DEPTH_FUNC, 1),
    P(GL_DEPTH_RANGE, 2),
    P(GL_DEPTH_SCALE, 1),
    P(GL_DEPTH_TEST, 1),
    P(GL_DEPTH_WRITEMASK, 1),
    P(GL_DITHER, 1),
    P(GL_DOUBLEBUFFER, 1),
    P(GL_DRAW_BUFFER, 1),
    P(GL_EDGE_FLAG, 1),
    P(GL_EDGE_FLAG_ARRAY, 1),
    P(GL_EDGE_FLAG_ARRAY_STRIDE, 1),
    P(GL_FEEDBACK_BUFFER_SIZE, 1),
    P(GL_FEEDBACK_BUFFER_TYPE, 1),
    P(GL_FOG, 1),
    P(GL_FOG_COLOR, 4),
    P(GL_FOG_DENSITY, 1),
    P(GL_FOG_END, 1),
    P(GL_FOG_HINT, 1),
    P(GL_FOG_INDEX, 1),
    P(GL_FOG_MODE, 1),
    P(GL_FOG_START, 1),
    P(GL_FRONT_FACE, 1),
    P(GL_GREEN_BIAS, 1),
    P(GL_GREEN_BITS, 1),
    P(GL_GREEN_SCALE, 1),
    P(GL_INDEX_ARRAY, 1),
    P(GL_INDEX_ARRAY_STRIDE, 1),
    P(GL_INDEX_ARRAY_TYPE, 1),
    P(GL_INDEX_BITS, 1),
    P(GL_INDEX_CLEAR_VALUE, 1),
    P(GL_INDEX_LOGIC_OP, 1),
    P(GL_INDEX_MODE, 1),
    P(GL_INDEX_OFFSET, 1),
    P(GL_INDEX_SHIFT, 1),
    P(GL_INDEX_WRITEMASK, 1),
    P(GL_LIGHT0, 1),
    P(GL_LIGHT1, 1),
    P(GL_LIGHT2, 1),
    P(GL_LIGHT3, 1),
    P(GL_LIGHT4, 1),
    P(GL_LIGHT5, 1),
    P(GL_LIGHT6, 1),
    P(GL_LIGHT7, 1),
    P(GL_LIGHTING, 1),
    P(GL_LIGHT_MODEL_AMBIENT, 4),
    P(GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
    P(GL_LIGHT_MODEL_TWO_SIDE, 1),
    P(GL_LINE_SMOOTH, 1),
    P(GL_LINE_SMOOTH_HINT, 1),
    P(GL_LINE_STIPPLE, 1),
    OWNED(GL_LINE_STIPPLE_PATTERN, 1),
    OWNED(GL_LINE_STIPPLE_REPEAT, 1),
    P(GL_LINE_WIDTH, 1),
    OWNED(GL_LINE_WIDTH_GRANULARITY, 1),
    OWNED(GL_LINE_WIDTH_RANGE, 2),
    P(GL_LIST_BASE, 1),
    P(GL_LIST_INDEX, 1),
    P(GL_LIST_MODE, 1),
    P(GL_LOGIC_OP_MODE, 1),
    P(GL_MAP1_COLOR_4, 1),
    P(GL_MAP1_GRID_DOMAIN, 2),
    P(GL_MAP1_GRID_SEGMENTS, 1),
    P(GL_MAP1_INDEX, 1),
    P(GL_MAP1_NORMAL, 1),
    P(GL_MAP1_TEXTURE_COORD_1, 1),
    P(GL_MAP1_TEXTURE_COORD_2, 1),
    P(GL_MAP1_TEXTURE_COORD_3, 1),
    P(GL_MAP1_TEXTURE_COORD_4, 1),
    P(GL_MAP1_VERTEX_3, 1),
    P(GL_MAP1_VERTEX_4, 1),
    P(GL_MAP2_COLOR_4, 1),
    P(GL_MAP2_GRID_DOMAIN, 4),
    P(GL_MAP2_GRID_SEGMENTS, 2),
    P(GL_MAP2_INDEX, 1),
    P(GL_MAP2_NORMAL, 1),
    P(GL_MAP2_TEXTURE_COORD_1, 1),
    P(GL_MAP2_TEXTURE_COORD_2, 1),
    P(GL_MAP2_TEXTURE_COORD_3, 1),
    P(GL_MAP2_TEXTURE_COORD_4, 1),
    P(GL_MAP2_VERTEX_3, 1),
    P(GL_MAP2_VERTEX_4, 1),
    P(GL_MAP_COLOR, 1),
    P(GL_MAP_STENCIL, 1),
    P(GL_MATRIX_MODE, 1),
    OWNED(GL_MAX_ATTRIB_STACK_DEPTH, 1),
    OWNED(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1),
    P(GL_MAX_CLIP_PLANES, 1),
    P(GL_MAX_EVAL_ORDER, 1),
    P(GL_MAX_LIGHTS, 1),
    P(GL_MAX_LIST_NESTING, 1),
    P(GL_MAX_MODELVIEW_STACK_DEPTH, 1),
    P(GL_MAX_NAME_STACK_DEPTH, 1),
    OWNED(GL_MAX_PIXEL_MAP_TABLE, 1),
    P(GL_MAX_PROJECTION_STACK_DEPTH, 1),
    P(GL_MAX_TEXTURE_SIZE, 1),
    P(GL_MAX_TEXTURE_STACK_DEPTH, 1),
    P(GL_MAX_VIEWPORT_DIMS, 2),
    P(GL_MODELVIEW_MATRIX, 16),
    P(GL_MODELVIEW_STACK_DEPTH, 1),
    P(GL_NAME_STACK_DEPTH, 1),
    P(GL_NORMAL_ARRAY, 1),
    P(GL_NORMAL_ARRAY_STRIDE, 1),
    P(GL_NORMAL_ARRAY_TYPE, 1),
    P(GL_NORMALIZE, 1),
    P(GL_PACK_ALIGNMENT, 1),
    P(GL_PACK_LSB_FIRST, 1),
    P(GL_PACK_ROW_LENGTH, 1),
    P(GL_PACK_SKIP_PIXELS, 1),
    P(GL_PACK_SKIP_ROWS, 1),
    P(GL_PACK_SWAP_BYTES, 1),
    P(GL_PERSPECTIVE_CORRECTION_HINT, 1),
    OWNED(GL_PIXEL_MAP_A_TO_A_SIZE, 1),
    OWNED(GL_PIXEL_MAP_B_TO_B_SIZE, 1),
    OWNED(GL_PIXEL_MAP_G_TO_G_SIZE, 1),
    OWNED(GL_PIXEL_MAP_I_TO_A_SIZE, 1),
    OWNED(GL_PIXEL_MAP_I_TO_B_SIZE, 1),
    OWNED(GL_PIXEL_MAP_I_TO_G_SIZE, 1),
    OWNED(GL_PIXEL_MAP_I_TO_I_SIZE, 1),
    OWNED(GL_PIXEL_MAP_I_TO_R_SIZE, 1),
    OWNED(GL_PIXEL_MAP_R_TO_R_SIZE, 1),
    OWNED(GL_PIXEL_MAP_S_TO_S_SIZE, 1),
    P(GL_POINT_SIZE, 1),
    OWNED(GL_POINT_SIZE_GRANULARITY, 1),
    OWNED(GL_POINT_SIZE_RANGE, 2),
    P(GL_POINT_SMOOTH, 1),
    P(GL_POINT_SMOOTH_HINT, 1),
    OWNED(GL_POLYGON_MODE, 2),
    OWNED(GL_POLYGON_OFFSET_FACTOR, 1),
    P(GL_POLYGON_OFFSET_FILL, 1),
    P(GL_POLYGON_OFFSET_LINE, 1),
    P(GL_POLYGON_OFFSET_POINT, 1),
    OWNED(GL_POLYGON_OFFSET_UNITS, 1),
    P(GL_POLYGON_SMOOTH, 1),
    P(GL_POLYGON_SMOOTH_HINT, 1),
    P(GL_POLYGON_STIPPLE, 1),
    P(GL_PROJECTION_MATRIX, 16),
    P(GL_PROJECTION_STACK_DEPTH, 1),
    P(GL_READ_BUFFER, 1),
    P(GL_RED_BIAS, 1),
    P(GL_RED_BITS, 1),
    P(GL_RED_SCALE, 1),
    P(GL_RENDER_MODE, 1),
    P(GL_RGBA_MODE, 1),
    P(GL_SCISSOR_BOX, 4),
    P(GL_SCISSOR_TEST, 1),
    P(GL_SELECTION_BUFFER_SIZE, 1),
    P(GL_SHADE_MODEL, 1),
    P(GL_STENCIL_BITS, 1),
    P(GL_STENCIL_CLEAR_VALUE, 1),
    P(GL_STENCIL_FAIL, 1),
    P(GL_STENCIL_FUNC, 1),
    P(GL_STENCIL_PASS_DEPTH_FAIL, 1),
    P(GL_STENCIL_PASS_DEPTH_PASS, 1),
    P(GL_STENCIL_REF, 1),
    P(GL_STENCIL_TEST, 1),
    P(GL_STENCIL_VALUE_MASK, 1),
    P(GL_STENCIL_WRITEMASK, 1),
    P(GL_STEREO, 1),
    P(GL_SUBPIXEL_BITS, 1),
    P(GL_TEXTURE_1D, 1),
    P(GL_TEXTURE_2D, 1),
    P(GL_TEXTURE_BINDING_1D, 1),
    P(GL_TEXTURE_BINDING_2D, 1),
    P(GL_TEXTURE_COORD_ARRAY, 1),
    P(GL_TEXTURE_COORD_ARRAY_SIZE, 1),
    P(GL_TEXTURE_COORD_ARRAY_STRIDE, 1),
    P(GL_TEXTURE_COORD_ARRAY_TYPE, 1),
    P(GL_TEXTURE_GEN_Q, 1),
    P(GL_TEXTURE_GEN_R, 1),
    P(GL_TEXTURE_GEN_S, 1),
    P(GL_TEXTURE_GEN_T, 1),
    P(GL_TEXTURE_MATRIX, 16),
    P(GL_TEXTURE_STACK_DEPTH, 1),
    P(GL_UNPACK_ALIGNMENT, 1),
    P(GL_UNPACK_LSB_FIRST, 1),
    P(GL_UNPACK_ROW_LENGTH, 1),
    P(GL_UNPACK_SKIP_PIXELS, 1),
    P(GL_UNPACK_SKIP_ROWS, 1),
    P(GL_UNPACK_SWAP_BYTES, 1),
    P(GL_VERTEX_ARRAY, 1),
    P(GL_VERTEX_ARRAY_SIZE, 1),
    P(GL_VERTEX_ARRAY_STRIDE, 1),
    P(GL_VERTEX_ARRAY_TYPE, 1),
    P(GL_VIEWPORT, 4),
    P(GL_ZOOM_X, 1),
    P(GL_ZOOM_Y, 1),
    /* GL 1.2 and 1.3, as far as the library provides them (the rest: docs/gl.md) */
    P(GL_RESCALE_NORMAL, 1),
    P(GL_LIGHT_MODEL_COLOR_CONTROL, 1),
    P(GL_MAX_ELEMENTS_VERTICES, 1),
    P(GL_MAX_ELEMENTS_INDICES, 1),
    OWNED(GL_ALIASED_POINT_SIZE_RANGE, 2),
    OWNED(GL_ALIASED_LINE_WIDTH_RANGE, 2),
    P(GL_PACK_IMAGE_HEIGHT, 1),
    P(GL_PACK_SKIP_IMAGES, 1),
    P(GL_UNPACK_IMAGE_HEIGHT, 1),
    P(GL_UNPACK_SKIP_IMAGES, 1),
    P(GL_BLEND_COLOR, 4),
    P(GL_BLEND_EQUATION, 1),
    P(GL_ACTIVE_TEXTURE, 1),
    P(GL_CLIENT_ACTIVE_TEXTURE, 1),
    P(GL_MULTISAMPLE, 1),
    P(GL_SAMPLE_BUFFERS, 1),
    P(GL_SAMPLES, 1),
    P(GL_SAMPLE_COVERAGE_VALUE, 1),
    P(GL_SAMPLE_COVERAGE_INVERT, 1),
    P(GL_SAMPLE_COVERAGE, 1),
    P(GL_SAMPLE_ALPHA_TO_COVERAGE, 1),
    P(GL_SAMPLE_ALPHA_TO_ONE, 1),
    P(GL_TRANSPOSE_MODELVIEW_MATRIX, 16),
    P(GL_TRANSPOSE_PROJECTION_MATRIX, 16),
    P(GL_TRANSPOSE_TEXTURE_MATRIX, 16),
    P(GL_TEXTURE_COMPRESSION_HINT, 1),
};
#undef P
#undef OWNED
#undef DIFFERS

/* the capabilities of glEnable/glIsEnabled (client arrays too: glIsEnabled reports them) */
static const struct {
  GLenum cap;
  const char* name;
} kDumpCaps[] = {
#define C(e) \
  { e, #e }
    C(GL_ALPHA_TEST),
    C(GL_AUTO_NORMAL),
    C(GL_BLEND),
    C(GL_CLIP_PLANE0),
    C(GL_CLIP_PLANE1),
    C(GL_CLIP_PLANE2),
    C(GL_CLIP_PLANE3),
    C(GL_CLIP_PLANE4),
    C(GL_CLIP_PLANE5),
    C(GL_COLOR_LOGIC_OP),
    C(GL_COLOR_MATERIAL),
    C(GL_CULL_FACE),
    C(GL_DEPTH_TEST),
    C(GL_DITHER),
    C(GL_FOG),
    C(GL_INDEX_LOGIC_OP),
    C(GL_LIGHT0),
    C(GL_LIGHT1),
    C(GL_LIGHT2),
    C(GL_LIGHT3),
    C(GL_LIGHT4),
    C(GL_LIGHT5),
    C(GL_LIGHT6),
    C(GL_LIGHT7),
    C(GL_LIGHTING),
    C(GL_LINE_SMOOTH),
    C(GL_LINE_STIPPLE),
    C(GL_MAP1_COLOR_4),
    C(GL_MAP1_INDEX),
    C(GL_MAP1_NORMAL),
    C(GL_MAP1_TEXTURE_COORD_1),
    C(GL_MAP1_TEXTURE_COORD_2),
    C(GL_MAP1_TEXTURE_COORD_3),
    C(GL_MAP1_TEXTURE_COORD_4),
    C(GL_MAP1_VERTEX_3),
    C(GL_MAP1_VERTEX_4),
    C(GL_MAP2_COLOR_4),
    C(GL_MAP2_INDEX),
    C(GL_MAP2_NORMAL),
    C(GL_MAP2_TEXTURE_COORD_1),
    C(GL_MAP2_TEXTURE_COORD_2),
    C(GL_MAP2_TEXTURE_COORD_3),
    C(GL_MAP2_TEXTURE_COORD_4),
    C(GL_MAP2_VERTEX_3),
    C(GL_MAP2_VERTEX_4),
    C(GL_NORMALIZE),
    C(GL_POINT_SMOOTH),
    C(GL_POLYGON_OFFSET_FILL),
    C(GL_POLYGON_OFFSET_LINE),
    C(GL_POLYGON_OFFSET_POINT),
    C(GL_POLYGON_SMOOTH),
    C(GL_POLYGON_STIPPLE),
    C(GL_SCISSOR_TEST),
    C(GL_STENCIL_TEST),
    C(GL_TEXTURE_1D),
    C(GL_TEXTURE_2D),
    C(GL_TEXTURE_GEN_Q),
    C(GL_TEXTURE_GEN_R),
    C(GL_TEXTURE_GEN_S),
    C(GL_TEXTURE_GEN_T),
    C(GL_RESCALE_NORMAL),
    C(GL_MULTISAMPLE),
    C(GL_SAMPLE_COVERAGE),
    C(GL_SAMPLE_ALPHA_TO_COVERAGE),
    C(GL_SAMPLE_ALPHA_TO_ONE),
    C(GL_COLOR_ARRAY),
    C(GL_EDGE_FLAG_ARRAY),
    C(GL_INDEX_ARRAY),
    C(GL_NORMAL_ARRAY),
    C(GL_TEXTURE_COORD_ARRAY),
    C(GL_VERTEX_ARRAY),
#undef C
};

#define DUMP_COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* the values as text, for info lines */
static void dumpFormat(char* out, size_t size, const char* kind, int n, const double* v) {
  int k;
  size_t used = (size_t)snprintf(out, size, "%s", kind);
  for (k = 0; k < n && used < size; ++k)
    used += (size_t)snprintf(out + used, size - used, " %.9g", v[k]);
}

/* pname through glGetBooleanv, glGetIntegerv, glGetFloatv and glGetDoublev, each with its
 * error; `when` prefixes the labels. Slots the getter leaves alone keep a sentinel, logged
 * too (a getter that writes too few or too many values shows). */
static void dumpPname(const char* when, const DumpPname* p) {
  GLboolean b[17];
  GLint i[17];
  GLfloat f[17];
  GLdouble d[17];
  GLenum eb, ei, ef, ed;
  char label[128];
  int k;
  for (k = 0; k < 17; ++k) {
    b[k] = 7;
    i[k] = -12345;
    f[k] = -12345.0f;
    d[k] = -12345.0;
  }
  glGetBooleanv(p->pname, b);
  eb = glGetError();
  glGetIntegerv(p->pname, i);
  ei = glGetError();
  glGetFloatv(p->pname, f);
  ef = glGetError();
  glGetDoublev(p->pname, d);
  ed = glGetError();
  if (p->owned) {
    char text[512];
    double v[17];
    for (k = 0; k <= p->n; ++k) v[k] = d[k];
    dumpFormat(text, sizeof text, harnessErrorName(ed), p->n + 1, v);
    snprintf(label, sizeof label, "%s %s (%s)", when, p->name,
             p->owned == 1 ? "another helper's state" : "differs from Mesa: docs/gl.md");
    logInfo(label, text);
    return;
  }
  snprintf(label, sizeof label, "%s %s errors", when, p->name);
  {
    char text[128];
    snprintf(text, sizeof text, "%s %s %s %s", harnessErrorName(eb), harnessErrorName(ei),
             harnessErrorName(ef), harnessErrorName(ed));
    logText(label, text);
  }
  snprintf(label, sizeof label, "%s %s b", when, p->name);
  logBools(label, p->n + 1, b);
  snprintf(label, sizeof label, "%s %s i", when, p->name);
  logInts(label, p->n + 1, i);
  snprintf(label, sizeof label, "%s %s f", when, p->name);
  logFloats(label, p->n + 1, f);
  snprintf(label, sizeof label, "%s %s d", when, p->name);
  logDoubles(label, p->n + 1, d);
}

static void dumpCaps(const char* when) {
  char label[128];
  int k;
  for (k = 0; k < DUMP_COUNT(kDumpCaps); ++k) {
    GLboolean on = glIsEnabled(kDumpCaps[k].cap);
    GLenum e = glGetError();
    snprintf(label, sizeof label, "%s glIsEnabled(%s)", when, kDumpCaps[k].name);
    logText(label, e != GL_NO_ERROR ? harnessErrorName(e) : on == GL_TRUE ? "GL_TRUE" : "GL_FALSE");
  }
}

/* every light's and both faces' parameters */
static void dumpLightsMaterials(const char* when) {
  static const struct {
    GLenum pname;
    const char* name;
    int n;
  } lp[] = {{GL_AMBIENT, "AMBIENT", 4},
            {GL_DIFFUSE, "DIFFUSE", 4},
            {GL_SPECULAR, "SPECULAR", 4},
            {GL_POSITION, "POSITION", 4},
            {GL_SPOT_DIRECTION, "SPOT_DIRECTION", 3},
            {GL_SPOT_EXPONENT, "SPOT_EXPONENT", 1},
            {GL_SPOT_CUTOFF, "SPOT_CUTOFF", 1},
            {GL_CONSTANT_ATTENUATION, "CONSTANT_ATTENUATION", 1},
            {GL_LINEAR_ATTENUATION, "LINEAR_ATTENUATION", 1},
            {GL_QUADRATIC_ATTENUATION, "QUADRATIC_ATTENUATION", 1}},
    mp[] = {{GL_AMBIENT, "AMBIENT", 4},     {GL_DIFFUSE, "DIFFUSE", 4},
            {GL_SPECULAR, "SPECULAR", 4},   {GL_EMISSION, "EMISSION", 4},
            {GL_SHININESS, "SHININESS", 1}, {GL_COLOR_INDEXES, "COLOR_INDEXES", 3}};
  static const GLenum faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
  char label[128];
  int light, k, face;
  for (light = 0; light < 8; ++light) {
    for (k = 0; k < DUMP_COUNT(lp); ++k) {
      GLfloat f[5] = {-1, -1, -1, -1, -1};
      GLint i[5] = {-1, -1, -1, -1, -1};
      glGetLightfv(GL_LIGHT0 + (GLenum)light, lp[k].pname, f);
      glGetLightiv(GL_LIGHT0 + (GLenum)light, lp[k].pname, i);
      snprintf(label, sizeof label, "%s light %d %s f", when, light, lp[k].name);
      logFloats(label, lp[k].n + 1, f);
      snprintf(label, sizeof label, "%s light %d %s i", when, light, lp[k].name);
      logInts(label, lp[k].n + 1, i);
    }
  }
  for (face = 0; face < 3; ++face) {
    for (k = 0; k < DUMP_COUNT(mp); ++k) {
      GLfloat f[5] = {-1, -1, -1, -1, -1};
      GLint i[5] = {-1, -1, -1, -1, -1};
      glGetMaterialfv(faces[face], mp[k].pname, f);
      snprintf(label, sizeof label, "%s material %d %s f error", when, face, mp[k].name);
      logError(label);
      glGetMaterialiv(faces[face], mp[k].pname, i);
      snprintf(label, sizeof label, "%s material %d %s i error", when, face, mp[k].name);
      logError(label);
      snprintf(label, sizeof label, "%s material %d %s f", when, face, mp[k].name);
      logFloats(label, mp[k].n + 1, f);
      snprintf(label, sizeof label, "%s material %d %s i", when, face, mp[k].name);
      logInts(label, mp[k].n + 1, i);
    }
  }
}

/* texture environment, texgen, the bound textures' parameters and level 0 */
static void dumpTextureState(const char* when) {
  static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
  static const GLenum targets[2] = {GL_TEXTURE_1D, GL_TEXTURE_2D};
  static const struct {
    GLenum pname;
    const char* name;
    int n;
  } tp[] = {{GL_TEXTURE_MIN_FILTER, "MIN_FILTER", 1},
            {GL_TEXTURE_MAG_FILTER, "MAG_FILTER", 1},
            {GL_TEXTURE_WRAP_S, "WRAP_S", 1},
            {GL_TEXTURE_WRAP_T, "WRAP_T", 1},
            {GL_TEXTURE_BORDER_COLOR, "BORDER_COLOR", 4},
            {GL_TEXTURE_PRIORITY, "PRIORITY", 1},
            {GL_TEXTURE_RESIDENT, "RESIDENT", 1}},
    lvp[] = {{GL_TEXTURE_WIDTH, "WIDTH", 1},
             {GL_TEXTURE_HEIGHT, "HEIGHT", 1},
             {GL_TEXTURE_INTERNAL_FORMAT, "INTERNAL_FORMAT", 1},
             {GL_TEXTURE_BORDER, "BORDER", 1}};
  char label[128];
  int k, t;
  GLfloat f[5];
  GLint i[5];
  GLdouble d[5];
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, f);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, i);
  snprintf(label, sizeof label, "%s TEXTURE_ENV_MODE", when);
  logInts(label, 1, i);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, i);
  snprintf(label, sizeof label, "%s TEXTURE_ENV_COLOR f", when);
  logFloats(label, 4, f);
  snprintf(label, sizeof label, "%s TEXTURE_ENV_COLOR i", when);
  logInts(label, 4, i);
  for (k = 0; k < 4; ++k) {
    glGetTexGeniv(coords[k], GL_TEXTURE_GEN_MODE, i);
    snprintf(label, sizeof label, "%s texgen %d mode", when, k);
    logInts(label, 1, i);
    glGetTexGendv(coords[k], GL_OBJECT_PLANE, d);
    snprintf(label, sizeof label, "%s texgen %d object plane", when, k);
    logDoubles(label, 4, d);
    glGetTexGenfv(coords[k], GL_EYE_PLANE, f);
    snprintf(label, sizeof label, "%s texgen %d eye plane", when, k);
    logFloats(label, 4, f);
  }
  for (t = 0; t < 2; ++t) {
    for (k = 0; k < DUMP_COUNT(tp); ++k) {
      glGetTexParameterfv(targets[t], tp[k].pname, f);
      snprintf(label, sizeof label, "%s tex %d %s f", when, t, tp[k].name);
      logFloats(label, tp[k].n, f);
      glGetTexParameteriv(targets[t], tp[k].pname, i);
      snprintf(label, sizeof label, "%s tex %d %s i", when, t, tp[k].name);
      logInts(label, tp[k].n, i);
    }
    for (k = 0; k < DUMP_COUNT(lvp); ++k) {
      glGetTexLevelParameteriv(targets[t], 0, lvp[k].pname, i);
      snprintf(label, sizeof label, "%s tex %d level 0 %s", when, t, lvp[k].name);
      logInts(label, 1, i);
    }
  }
  snprintf(label, sizeof label, "%s texture queries error", when);
  logError(label);
}

/* glGetPointerv: whether each pointer is the array the program set (the addresses differ
 * between the two builds) */
static void dumpPointers(const char* when, const void* const* expected) {
  static const struct {
    GLenum pname;
    const char* name;
  } pp[] = {{GL_VERTEX_ARRAY_POINTER, "VERTEX"},
            {GL_NORMAL_ARRAY_POINTER, "NORMAL"},
            {GL_COLOR_ARRAY_POINTER, "COLOR"},
            {GL_INDEX_ARRAY_POINTER, "INDEX"},
            {GL_TEXTURE_COORD_ARRAY_POINTER, "TEXTURE_COORD"},
            {GL_EDGE_FLAG_ARRAY_POINTER, "EDGE_FLAG"},
            {GL_FEEDBACK_BUFFER_POINTER, "FEEDBACK"},
            {GL_SELECTION_BUFFER_POINTER, "SELECTION"}};
  char label[128];
  int k;
  for (k = 0; k < DUMP_COUNT(pp); ++k) {
    void* p = (void*)&label;
    GLenum e;
    glGetPointerv(pp[k].pname, &p);
    e = glGetError();
    snprintf(label, sizeof label, "%s pointer %s", when, pp[k].name);
    logText(label, e != GL_NO_ERROR     ? harnessErrorName(e)
                   : p == NULL          ? "NULL"
                   : p == expected[k]   ? "the array set"
                   : p == (void*)&label ? "unwritten"
                                        : "another");
  }
}

/* every map's order, domain and control points (glGetMap), the clip planes (glGetClipPlane) */
static void dumpMapsPlanes(const char* when) {
  static const struct {
    GLenum target;
    int dims, components;
  } maps[18] = {{GL_MAP1_COLOR_4, 1, 4},         {GL_MAP1_INDEX, 1, 1},
                {GL_MAP1_NORMAL, 1, 3},          {GL_MAP1_TEXTURE_COORD_1, 1, 1},
                {GL_MAP1_TEXTURE_COORD_2, 1, 2}, {GL_MAP1_TEXTURE_COORD_3, 1, 3},
                {GL_MAP1_TEXTURE_COORD_4, 1, 4}, {GL_MAP1_VERTEX_3, 1, 3},
                {GL_MAP1_VERTEX_4, 1, 4},        {GL_MAP2_COLOR_4, 2, 4},
                {GL_MAP2_INDEX, 2, 1},           {GL_MAP2_NORMAL, 2, 3},
                {GL_MAP2_TEXTURE_COORD_1, 2, 1}, {GL_MAP2_TEXTURE_COORD_2, 2, 2},
                {GL_MAP2_TEXTURE_COORD_3, 2, 3}, {GL_MAP2_TEXTURE_COORD_4, 2, 4},
                {GL_MAP2_VERTEX_3, 2, 3},        {GL_MAP2_VERTEX_4, 2, 4}};
  char label[128];
  int k;
  for (k = 0; k < 18; ++k) {
    GLint order[2] = {0, 0};
    GLfloat domain[4];
    GLdouble coeff[4 * 64];
    int n;
    glGetMapiv(maps[k].target, GL_ORDER, order);
    glGetMapfv(maps[k].target, GL_DOMAIN, domain);
    snprintf(label, sizeof label, "%s map 0x%x order", when, maps[k].target);
    logInts(label, maps[k].dims, order);
    snprintf(label, sizeof label, "%s map 0x%x domain", when, maps[k].target);
    logFloats(label, 2 * maps[k].dims, domain);
    n = order[0] * (maps[k].dims == 2 ? order[1] : 1) * maps[k].components;
    if (n > 0 && n <= 4 * 64) {
      glGetMapdv(maps[k].target, GL_COEFF, coeff);
      snprintf(label, sizeof label, "%s map 0x%x coefficients", when, maps[k].target);
      logDoubles(label, n, coeff);
    }
  }
  for (k = 0; k < 6; ++k) {
    GLdouble eq[4];
    glGetClipPlane(GL_CLIP_PLANE0 + (GLenum)k, eq);
    snprintf(label, sizeof label, "%s clip plane %d", when, k);
    logDoubles(label, 4, eq);
  }
  snprintf(label, sizeof label, "%s map and plane queries' error", when);
  logError(label);
}

/* everything above */
static void dumpState(const char* when, const void* const* pointers) {
  int k;
  for (k = 0; k < DUMP_COUNT(kDumpPnames); ++k) dumpPname(when, &kDumpPnames[k]);
  dumpCaps(when);
  dumpLightsMaterials(when);
  dumpTextureState(when);
  dumpPointers(when, pointers);
  dumpMapsPlanes(when);
}

#endif
