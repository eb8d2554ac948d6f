// State queries (GL 2.1 §6.1): the glGet table — one row per pname with the kind of its value
// (which fixes the conversion to each glGet* type, §6.1.2), its number of values and how to
// read them, as Mesa's main/get.c describes its state. The capabilities' rows come from the
// capability table (context_caps.cpp).
#include "lightlab/gl/context.h"

#include <algorithm>

#include "lightlab/gl/glext_lightlab.h"

namespace lightlab::gl {

namespace {

using Kind = QueryValue::Kind;
constexpr Kind kBool = Kind::Boolean, kInt = Kind::Integer, kEnum = Kind::Enum;
constexpr Kind kFloat = Kind::Float, kNorm = Kind::Normalized;
using C = const Context&;

double b(bool v) {
  return v ? 1.0 : 0.0;
}

double e(GLenum v) {
  return static_cast<double>(v);
}

void floats(double* out, const float* v, int n) {
  for (int k = 0; k < n; ++k) out[k] = static_cast<double>(v[k]);
}

double depth(const std::vector<glm::mat4>& stack) {
  return static_cast<double>(stack.size());
}

void rect(double* out, const raster::PixelRect& r) {
  out[0] = r.x;
  out[1] = r.y;
  out[2] = r.width;
  out[3] = r.height;
}

// Column-major, as glGet returns matrices. Their entries are kNorm: Mesa (main/get.c,
// TYPE_MATRIX) converts matrices for glGetIntegerv as colours, with FLOAT_TO_INT, not by rounding
// as GL 2.1 §6.1.2 says; we return what Mesa returns.
void matrix(double* out, const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = static_cast<double>(m[c][r]);
  }
}

}  // namespace

const std::vector<QueryEntry>& Context::queryTable() {
  static const std::vector<QueryEntry> table = [] {
    std::vector<QueryEntry> t = {
        // Current attributes (GL 2.1 table 6.5).
        {GL_CURRENT_COLOR, kNorm, 4,
         [](C c, GLenum, double* v) { floats(v, &c.current_.color[0], 4); }},
        {GL_CURRENT_NORMAL, kNorm, 3,
         [](C c, GLenum, double* v) { floats(v, &c.current_.normal[0], 3); }},
        {GL_CURRENT_TEXTURE_COORDS, kFloat, 4,
         [](C c, GLenum, double* v) { floats(v, &c.current_.texcoord[0], 4); }},
        // Vertex arrays (the normal array's size is always 3 and has no pname).
        {GL_VERTEX_ARRAY_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.client_.vertex.size; }},
        {GL_VERTEX_ARRAY_TYPE, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(c.client_.vertex.type); }},
        {GL_VERTEX_ARRAY_STRIDE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.client_.vertex.stride; }},
        {GL_NORMAL_ARRAY_TYPE, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(c.client_.normal.type); }},
        {GL_NORMAL_ARRAY_STRIDE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.client_.normal.stride; }},
        {GL_COLOR_ARRAY_SIZE, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.client_.color.size; }},
        {GL_COLOR_ARRAY_TYPE, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(c.client_.color.type); }},
        {GL_COLOR_ARRAY_STRIDE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.client_.color.stride; }},
        {GL_TEXTURE_COORD_ARRAY_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.client_.texcoord.size; }},
        {GL_TEXTURE_COORD_ARRAY_TYPE, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(c.client_.texcoord.type); }},
        {GL_TEXTURE_COORD_ARRAY_STRIDE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.client_.texcoord.stride; }},
        // Transformation (table 6.8).
        {GL_MATRIX_MODE, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(c.transform_.matrixMode); }},
        {GL_MODELVIEW_MATRIX, kNorm, 16, [](C c, GLenum, double* v) { matrix(v, c.modelview()); }},
        {GL_PROJECTION_MATRIX, kNorm, 16,
         [](C c, GLenum, double* v) { matrix(v, c.projection()); }},
        {GL_TEXTURE_MATRIX, kNorm, 16,
         [](C c, GLenum, double* v) { matrix(v, c.textureMatrix()); }},
        {GL_MODELVIEW_STACK_DEPTH, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = depth(c.transform_.modelview); }},
        {GL_PROJECTION_STACK_DEPTH, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = depth(c.transform_.projection); }},
        {GL_TEXTURE_STACK_DEPTH, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = depth(c.transform_.texture); }},
        {GL_MAX_MODELVIEW_STACK_DEPTH, kInt, 1,
         [](C, GLenum, double* v) { v[0] = kMaxModelviewDepth; }},
        {GL_MAX_PROJECTION_STACK_DEPTH, kInt, 1,
         [](C, GLenum, double* v) { v[0] = kMaxProjectionDepth; }},
        {GL_MAX_TEXTURE_STACK_DEPTH, kInt, 1,
         [](C, GLenum, double* v) { v[0] = kMaxTextureDepth; }},
        {GL_VIEWPORT, kInt, 4, [](C c, GLenum, double* v) { rect(v, c.viewport_.box); }},
        {GL_MAX_VIEWPORT_DIMS, kInt, 2, [](C, GLenum, double* v) { v[0] = v[1] = kMaxViewport; }},
        {GL_DEPTH_RANGE, kNorm, 2,
         [](C c, GLenum, double* v) { v[0] = c.viewport_.depthNear; v[1] = c.viewport_.depthFar; }},
        // Lighting (tables 6.11–6.12).
        {GL_SHADE_MODEL, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(c.lighting_.shadeModel); }},
        {GL_COLOR_MATERIAL_FACE, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(fromFace(c.lighting_.state.get().colorMaterial.face)); }},
        {GL_COLOR_MATERIAL_PARAMETER, kEnum, 1,
         [](C c, GLenum, double* v) {
           v[0] = e(fromColorMaterialMode(c.lighting_.state.get().colorMaterial.mode));
         }},
        {GL_LIGHT_MODEL_AMBIENT, kNorm, 4,
         [](C c, GLenum, double* v) { floats(v, &c.lighting_.state.get().model.ambient()[0], 4); }},
        {GL_LIGHT_MODEL_LOCAL_VIEWER, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.lighting_.state.get().model.localViewer); }},
        {GL_LIGHT_MODEL_TWO_SIDE, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.lighting_.state.get().model.twoSide); }},
        {GL_LIGHT_MODEL_COLOR_CONTROL, kEnum, 1, [](C c, GLenum, double* v) {
           const bool single = c.lighting_.state.get().model.colorControl == ColorControl::SingleColor;
           v[0] = e(single ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR);
         }},
        {GL_LIGHT_MODEL_VARIANT_LIGHTLAB, kEnum, 1, [](C c, GLenum, double* v) {
           const bool opengl = c.lighting_.variant == LightingVariant::OpenGL;
           v[0] = e(opengl ? GL_OPENGL_LIGHTLAB : GL_TEXTBOOK_LIGHTLAB);
         }},
        {GL_SHADOW_PCF_SIZE_LIGHTLAB, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.shadows_.pcfSize; }},
        {GL_MAX_LIGHTS, kInt, 1, [](C, GLenum, double* v) { v[0] = kMaxLights; }},
        // Rasterization and per-fragment state (tables 6.13–6.21). The sizes are the ones set
        // (GL clamps a size to the supported range when it rasterizes); the ranges, smooth and
        // aliased, are llvmpipe's [1, 255] and the granularities Mesa's 0.1.
        {GL_POINT_SIZE, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.raster_.pointSize; }},
        {GL_POINT_SIZE_RANGE, kFloat, 2, [](C, GLenum, double* v) { v[0] = 1, v[1] = 255; }},
        {GL_POINT_SIZE_GRANULARITY, kFloat, 1,
         [](C, GLenum, double* v) { v[0] = static_cast<double>(0.1f); }},
        {GL_ALIASED_POINT_SIZE_RANGE, kFloat, 2,
         [](C, GLenum, double* v) { v[0] = 1, v[1] = 255; }},
        {GL_LINE_WIDTH, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.raster_.lineWidth; }},
        {GL_LINE_WIDTH_RANGE, kFloat, 2, [](C, GLenum, double* v) { v[0] = 1, v[1] = 255; }},
        {GL_LINE_WIDTH_GRANULARITY, kFloat, 1,
         [](C, GLenum, double* v) { v[0] = static_cast<double>(0.1f); }},
        {GL_ALIASED_LINE_WIDTH_RANGE, kFloat, 2,
         [](C, GLenum, double* v) { v[0] = 1, v[1] = 255; }},
        {GL_CULL_FACE_MODE, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(c.raster_.cullFaceMode); }},
        {GL_FRONT_FACE, kEnum, 1, [](C c, GLenum, double* v) { v[0] = e(c.raster_.frontFace); }},
        {GL_DEPTH_FUNC, kEnum, 1, [](C c, GLenum, double* v) { v[0] = e(c.raster_.depthFunc); }},
        {GL_DEPTH_WRITEMASK, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.raster_.depthMask); }},
        {GL_DEPTH_CLEAR_VALUE, kNorm, 1,
         [](C c, GLenum, double* v) { v[0] = c.raster_.clearDepth; }},
        {GL_COLOR_WRITEMASK, kBool, 4, [](C c, GLenum, double* v) {
           for (int k = 0; k < 4; ++k) v[k] = b(c.raster_.colorMask[k]);
         }},
        {GL_COLOR_CLEAR_VALUE, kNorm, 4,
         [](C c, GLenum, double* v) { floats(v, &c.raster_.clearColor[0], 4); }},
        {GL_SCISSOR_BOX, kInt, 4, [](C c, GLenum, double* v) { rect(v, c.raster_.scissor); }},
        // Fog (table 6.15).
        {GL_FOG_COLOR, kNorm, 4, [](C c, GLenum, double* v) { floats(v, &c.fog.color[0], 4); }},
        {GL_FOG_INDEX, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.fog.index; }},
        {GL_FOG_DENSITY, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.fog.density; }},
        {GL_FOG_START, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.fog.start; }},
        {GL_FOG_END, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.fog.end; }},
        {GL_FOG_MODE, kEnum, 1, [](C c, GLenum, double* v) { v[0] = e(c.fog.mode); }},
        {GL_FOG_HINT, kEnum, 1, [](C c, GLenum, double* v) { v[0] = e(c.fog.hint); }},
        // Polygon mode and offset (table 6.13), the current edge flag (table 6.5).
        {GL_POLYGON_MODE, kEnum, 2,
         [](C c, GLenum, double* v) {
           v[0] = e(c.polygon_.frontMode);
           v[1] = e(c.polygon_.backMode);
         }},
        {GL_POLYGON_OFFSET_FACTOR, kFloat, 1,
         [](C c, GLenum, double* v) { v[0] = c.polygon_.offsetFactor; }},
        {GL_POLYGON_OFFSET_UNITS, kFloat, 1,
         [](C c, GLenum, double* v) { v[0] = c.polygon_.offsetUnits; }},
        // Texturing.
        {GL_TEXTURE_BINDING_2D, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.texturing_.bound; }},
        {GL_TEXTURE_BINDING_1D, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.texturing_.bound1D; }},
        {GL_MAX_TEXTURE_SIZE, kInt, 1, [](C, GLenum, double* v) { v[0] = kMaxTextureSize; }},
        // GL 1.2's and 1.3's limits, as llvmpipe answers (no 3D or cube-map texture here).
        {GL_MAX_3D_TEXTURE_SIZE, kInt, 1, [](C, GLenum, double* v) { v[0] = kMax3DTextureSize; }},
        {GL_MAX_CUBE_MAP_TEXTURE_SIZE, kInt, 1,
         [](C, GLenum, double* v) { v[0] = kMaxCubeMapTextureSize; }},
        // Display lists and the pixel store.
        {GL_LIST_INDEX, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.lists_.compiling; }},
        {GL_LIST_MODE, kEnum, 1, [](C c, GLenum, double* v) { v[0] = e(c.lists_.mode); }},
        {GL_LIST_BASE, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.lists_.base; }},
        {GL_MAX_LIST_NESTING, kInt, 1, [](C, GLenum, double* v) { v[0] = kMaxListNesting; }},
        // The pixel store, zoom and transfer, the raster position, the accumulation buffer.
        {GL_PACK_SWAP_BYTES, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.pixels_.pack.swapBytes); }},
        {GL_PACK_LSB_FIRST, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.pixels_.pack.lsbFirst); }},
        {GL_PACK_ROW_LENGTH, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.pack.rowLength; }},
        {GL_PACK_SKIP_ROWS, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.pack.skipRows; }},
        {GL_PACK_SKIP_PIXELS, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.pack.skipPixels; }},
        {GL_PACK_IMAGE_HEIGHT, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.pack.imageHeight; }},
        {GL_PACK_SKIP_IMAGES, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.pack.skipImages; }},
        {GL_UNPACK_SWAP_BYTES, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.pixels_.unpack.swapBytes); }},
        {GL_UNPACK_LSB_FIRST, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.pixels_.unpack.lsbFirst); }},
        {GL_UNPACK_ROW_LENGTH, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.unpack.rowLength; }},
        {GL_UNPACK_SKIP_ROWS, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.unpack.skipRows; }},
        {GL_UNPACK_SKIP_PIXELS, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.unpack.skipPixels; }},
        {GL_UNPACK_IMAGE_HEIGHT, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.unpack.imageHeight; }},
        {GL_UNPACK_SKIP_IMAGES, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.unpack.skipImages; }},
        {GL_ZOOM_X, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.zoomX; }},
        {GL_ZOOM_Y, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.zoomY; }},
        {GL_RED_SCALE, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.scale.r; }},
        {GL_GREEN_SCALE, kFloat, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.scale.g; }},
        {GL_BLUE_SCALE, kFloat, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.scale.b; }},
        {GL_ALPHA_SCALE, kFloat, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.scale.a; }},
        {GL_RED_BIAS, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.bias.r; }},
        {GL_GREEN_BIAS, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.bias.g; }},
        {GL_BLUE_BIAS, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.bias.b; }},
        {GL_ALPHA_BIAS, kFloat, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.bias.a; }},
        {GL_DEPTH_SCALE, kFloat, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.depthScale; }},
        {GL_DEPTH_BIAS, kFloat, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.depthBias; }},
        {GL_INDEX_SHIFT, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.indexShift; }},
        {GL_INDEX_OFFSET, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.transfer.indexOffset; }},
        {GL_MAP_COLOR, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.pixels_.transfer.mapColor); }},
        {GL_MAP_STENCIL, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.pixels_.transfer.mapStencil); }},
        {GL_MAX_PIXEL_MAP_TABLE, kInt, 1, [](C, GLenum, double* v) { v[0] = kMaxPixelMapTable; }},
        {GL_PIXEL_MAP_I_TO_I_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_I_TO_I].size()); }},
        {GL_PIXEL_MAP_S_TO_S_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_S_TO_S].size()); }},
        {GL_PIXEL_MAP_I_TO_R_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_I_TO_R].size()); }},
        {GL_PIXEL_MAP_I_TO_G_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_I_TO_G].size()); }},
        {GL_PIXEL_MAP_I_TO_B_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_I_TO_B].size()); }},
        {GL_PIXEL_MAP_I_TO_A_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_I_TO_A].size()); }},
        {GL_PIXEL_MAP_R_TO_R_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_R_TO_R].size()); }},
        {GL_PIXEL_MAP_G_TO_G_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_G_TO_G].size()); }},
        {GL_PIXEL_MAP_B_TO_B_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_B_TO_B].size()); }},
        {GL_PIXEL_MAP_A_TO_A_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = double(c.pixels_.maps[GL_PIXEL_MAP_A_TO_A].size()); }},
        {GL_CURRENT_RASTER_COLOR, kNorm, 4,
         [](C c, GLenum, double* v) { floats(v, &c.pixels_.raster.color[0], 4); }},
        {GL_CURRENT_RASTER_INDEX, kFloat, 1, [](C, GLenum, double* v) { v[0] = 1.0; }},  // Mesa
        {GL_CURRENT_RASTER_TEXTURE_COORDS, kFloat, 4,
         [](C c, GLenum, double* v) { floats(v, &c.pixels_.raster.texcoord[0], 4); }},
        {GL_CURRENT_RASTER_POSITION, kFloat, 4,
         [](C c, GLenum, double* v) { floats(v, &c.pixels_.raster.window[0], 4); }},
        {GL_CURRENT_RASTER_POSITION_VALID, kBool, 1,
         [](C c, GLenum, double* v) { v[0] = b(c.pixels_.raster.valid); }},
        {GL_CURRENT_RASTER_DISTANCE, kFloat, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.raster.distance; }},
        {GL_ACCUM_RED_BITS, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.accum.bits; }},
        {GL_ACCUM_GREEN_BITS, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.accum.bits; }},
        {GL_ACCUM_BLUE_BITS, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.pixels_.accum.bits; }},
        {GL_ACCUM_ALPHA_BITS, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.accum.bits; }},
        {GL_ACCUM_CLEAR_VALUE, kNorm, 4,
         [](C c, GLenum, double* v) { floats(v, &c.pixels_.accum.clear[0], 4); }},
        {GL_MAX_CLIP_PLANES, kInt, 1, [](C, GLenum, double* v) { v[0] = kMaxClipPlanes; }},
        {GL_PACK_ALIGNMENT, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.pack.alignment; }},
        {GL_UNPACK_ALIGNMENT, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.pixels_.unpack.alignment; }},
        // Selection and feedback (GL 2.1 tables 6.31-6.32 and the render mode).
        {GL_RENDER_MODE, kEnum, 1, [](C c, GLenum, double* v) { v[0] = e(c.select_.mode); }},
        {GL_NAME_STACK_DEPTH, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.select_.nameDepth; }},
        {GL_MAX_NAME_STACK_DEPTH, kInt, 1, [](C, GLenum, double* v) { v[0] = kMaxNameStackDepth; }},
        {GL_SELECTION_BUFFER_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.select_.selectSize; }},
        {GL_FEEDBACK_BUFFER_SIZE, kInt, 1,
         [](C c, GLenum, double* v) { v[0] = c.select_.feedbackSize; }},
        {GL_FEEDBACK_BUFFER_TYPE, kEnum, 1,
         [](C c, GLenum, double* v) { v[0] = e(c.select_.feedbackType); }},
        // The framebuffer: RGBA8, single-buffered (the stencil bits: context_fragments.cpp); 8
        // subpixel bits as the pipeline.
        {GL_RED_BITS, kInt, 1, [](C, GLenum, double* v) { v[0] = 8; }},
        {GL_GREEN_BITS, kInt, 1, [](C, GLenum, double* v) { v[0] = 8; }},
        {GL_BLUE_BITS, kInt, 1, [](C, GLenum, double* v) { v[0] = 8; }},
        {GL_ALPHA_BITS, kInt, 1, [](C, GLenum, double* v) { v[0] = 8; }},
        {GL_DEPTH_BITS, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.depthBits_; }},
        {GL_SUBPIXEL_BITS, kInt, 1, [](C, GLenum, double* v) { v[0] = 8; }},
        {GL_RGBA_MODE, kBool, 1, [](C, GLenum, double* v) { v[0] = 1; }},
        {GL_DOUBLEBUFFER, kBool, 1, [](C, GLenum, double* v) { v[0] = 0; }},
    };
    fragmentQueries(t);
    smallQueries(t);
    for (const QueryEntry& q : evalQueries()) t.push_back(q);
    for (const QueryEntry& q : attribQueries()) t.push_back(q);
    for (const QueryEntry& q : LineAttrib::queries()) t.push_back(q);
    // Every capability (GL_LIGHTING, GL_LIGHTi, the client arrays, the inert switches ...).
    for (const CapabilityEntry& cap : capabilityTable()) {
      t.push_back({cap.cap, kBool, 1, [](C c, GLenum pname, double* v) {
                     v[0] = b(findCapability(pname)->get(c, pname));
                   }});
    }
    std::sort(t.begin(), t.end(),
              [](const QueryEntry& x, const QueryEntry& y) { return x.pname < y.pname; });
    return t;
  }();
  return table;
}

bool Context::query(GLenum pname, QueryValue& q) {
  if (refuses()) return false;
  const std::vector<QueryEntry>& table = queryTable();
  const auto it = std::lower_bound(table.begin(), table.end(), pname,
                                   [](const QueryEntry& x, GLenum p) { return x.pname < p; });
  if (reject(it == table.end() || it->pname != pname, GL_INVALID_ENUM)) return false;
  q.kind = it->kind;
  q.count = it->count;
  it->read(*this, pname, q.v);
  return true;
}

bool Context::pointer(GLenum pname, void*& out) {
  if (refuses()) return false;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER:
      out = const_cast<void*>(client_.vertex.pointer);
      return true;
    case GL_NORMAL_ARRAY_POINTER:
      out = const_cast<void*>(client_.normal.pointer);
      return true;
    case GL_COLOR_ARRAY_POINTER:
      out = const_cast<void*>(client_.color.pointer);
      return true;
    case GL_TEXTURE_COORD_ARRAY_POINTER:
      out = const_cast<void*>(client_.texcoord.pointer);
      return true;
    case GL_INDEX_ARRAY_POINTER:
      out = const_cast<void*>(small.indexArray.pointer);
      return true;
    case GL_EDGE_FLAG_ARRAY_POINTER:
      out = const_cast<void*>(small.edgeFlagArray.pointer);
      return true;
    case GL_SELECTION_BUFFER_POINTER:
      out = select_.selectBuffer;
      return true;
    case GL_FEEDBACK_BUFFER_POINTER:
      out = select_.feedbackBuffer;
      return true;
    default:
      error(GL_INVALID_ENUM);
      return false;
  }
}

}  // namespace lightlab::gl
