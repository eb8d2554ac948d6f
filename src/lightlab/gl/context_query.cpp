// State queries (GL 2.1 §6.1): glIsEnabled and the values glGet* report, before their conversion
// to the caller's type.
#include "lightlab/gl/context.h"

#include "lightlab/gl/glext_lightlab.h"

namespace lightlab::gl {

bool Context::isEnabled(GLenum cap) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return false;
  }
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) {
    return lighting_.state.lights[cap - GL_LIGHT0].enabled();
  }
  switch (cap) {
    case GL_LIGHTING:
      return lighting_.enabled;
    case GL_COLOR_MATERIAL:
      return lighting_.state.colorMaterial.enabled;
    case GL_NORMALIZE:
      return transform_.normalize;
    case GL_RESCALE_NORMAL:
      return transform_.rescaleNormal;
    case GL_DEPTH_TEST:
      return raster_.depthTest;
    case GL_CULL_FACE:
      return raster_.cullFace;
    case GL_TEXTURE_2D:
      return texturing_.enabled2D;
    case GL_SCISSOR_TEST:
      return raster_.scissorTest;
    case GL_VERTEX_ARRAY:
      return client_.vertex.enabled;
    case GL_NORMAL_ARRAY:
      return client_.normal.enabled;
    case GL_COLOR_ARRAY:
      return client_.color.enabled;
    case GL_TEXTURE_COORD_ARRAY:
      return client_.texcoord.enabled;
    default:
      break;
  }
  auto it = inertCaps_.find(cap);
  if (it == inertCaps_.end()) {
    error(GL_INVALID_ENUM);
    return false;
  }
  return it->second;
}

bool Context::query(GLenum pname, QueryValue& q) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return false;
  }
  using Kind = QueryValue::Kind;
  auto set = [&](Kind kind, std::initializer_list<double> values) {
    q.kind = kind;
    q.count = 0;
    for (double v : values) q.v[q.count++] = v;
    return true;
  };
  auto setVec = [&](Kind kind, const float* v, int n) {
    q.kind = kind;
    q.count = n;
    for (int k = 0; k < n; ++k) q.v[k] = static_cast<double>(v[k]);
    return true;
  };
  auto setMatrix = [&](const glm::mat4& m) {
    // Mesa (main/get.c, TYPE_MATRIX) converts matrices for glGetIntegerv as colours, with
    // FLOAT_TO_INT, not by rounding as GL 2.1 §6.1.2 says; we return what Mesa returns.
    q.kind = Kind::Normalized;
    q.count = 16;
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) q.v[c * 4 + r] = static_cast<double>(m[c][r]);
    }
    return true;
  };
  auto b = [](bool v) { return v ? 1.0 : 0.0; };
  auto e = [](GLenum v) { return static_cast<double>(v); };
  auto setArray = [&](const ClientArray& a, GLenum sizeName, GLenum typeName, GLenum strideName,
                      GLenum enabledName) -> bool {
    if (pname == sizeName) return set(Kind::Integer, {static_cast<double>(a.size)});
    if (pname == typeName) return set(Kind::Enum, {e(a.type)});
    if (pname == strideName) return set(Kind::Integer, {static_cast<double>(a.stride)});
    if (pname == enabledName) return set(Kind::Boolean, {b(a.enabled)});
    return false;
  };
  if (pname >= GL_LIGHT0 && pname < GL_LIGHT0 + kMaxLights) {
    return set(Kind::Boolean, {b(lighting_.state.lights[pname - GL_LIGHT0].enabled())});
  }
  if (setArray(client_.vertex, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE,
               GL_VERTEX_ARRAY) ||
      setArray(client_.normal, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY) ||
      setArray(client_.color, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE,
               GL_COLOR_ARRAY) ||
      setArray(client_.texcoord, GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE,
               GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY)) {
    return true;
  }
  const LightModel& lm = lighting_.state.model;
  switch (pname) {
    case GL_CURRENT_COLOR:
      return setVec(Kind::Normalized, &current_.color[0], 4);
    case GL_CURRENT_NORMAL:
      return setVec(Kind::Normalized, &current_.normal[0], 3);
    case GL_CURRENT_TEXTURE_COORDS:
      return setVec(Kind::Float, &current_.texcoord[0], 4);
    case GL_MATRIX_MODE:
      return set(Kind::Enum, {e(transform_.matrixMode)});
    case GL_MODELVIEW_MATRIX:
      return setMatrix(modelview());
    case GL_PROJECTION_MATRIX:
      return setMatrix(projection());
    case GL_TEXTURE_MATRIX:
      return setMatrix(textureMatrix());
    case GL_MODELVIEW_STACK_DEPTH:
      return set(Kind::Integer, {static_cast<double>(transform_.modelview.size())});
    case GL_PROJECTION_STACK_DEPTH:
      return set(Kind::Integer, {static_cast<double>(transform_.projection.size())});
    case GL_TEXTURE_STACK_DEPTH:
      return set(Kind::Integer, {static_cast<double>(transform_.texture.size())});
    case GL_MAX_MODELVIEW_STACK_DEPTH:
      return set(Kind::Integer, {kMaxModelviewDepth});
    case GL_MAX_PROJECTION_STACK_DEPTH:
      return set(Kind::Integer, {kMaxProjectionDepth});
    case GL_MAX_TEXTURE_STACK_DEPTH:
      return set(Kind::Integer, {kMaxTextureDepth});
    case GL_VIEWPORT:
      return set(
          Kind::Integer,
          {static_cast<double>(viewport_.box.x), static_cast<double>(viewport_.box.y),
           static_cast<double>(viewport_.box.width), static_cast<double>(viewport_.box.height)});
    case GL_MAX_VIEWPORT_DIMS:
      return set(Kind::Integer, {kMaxViewport, kMaxViewport});
    case GL_DEPTH_RANGE:
      return set(Kind::Normalized, {viewport_.depthNear, viewport_.depthFar});
    case GL_NORMALIZE:
      return set(Kind::Boolean, {b(transform_.normalize)});
    case GL_RESCALE_NORMAL:
      return set(Kind::Boolean, {b(transform_.rescaleNormal)});
    case GL_SHADE_MODEL:
      return set(Kind::Enum, {e(lighting_.shadeModel)});
    case GL_LIGHTING:
      return set(Kind::Boolean, {b(lighting_.enabled)});
    case GL_COLOR_MATERIAL:
      return set(Kind::Boolean, {b(lighting_.state.colorMaterial.enabled)});
    case GL_COLOR_MATERIAL_FACE:
      return set(Kind::Enum, {e(fromFace(lighting_.state.colorMaterial.face))});
    case GL_COLOR_MATERIAL_PARAMETER:
      return set(Kind::Enum, {e(fromColorMaterialMode(lighting_.state.colorMaterial.mode))});
    case GL_LIGHT_MODEL_AMBIENT:
      return setVec(Kind::Normalized, &lm.ambient()[0], 4);
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      return set(Kind::Boolean, {b(lm.localViewer)});
    case GL_LIGHT_MODEL_TWO_SIDE:
      return set(Kind::Boolean, {b(lm.twoSide)});
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      return set(Kind::Enum,
                 {e(lm.colorControl == ColorControl::SingleColor ? GL_SINGLE_COLOR
                                                                 : GL_SEPARATE_SPECULAR_COLOR)});
    case GL_LIGHT_MODEL_VARIANT_LIGHTLAB:
      return set(Kind::Enum,
                 {e(lighting_.variant == LightingVariant::OpenGL ? GL_OPENGL_LIGHTLAB
                                                                 : GL_TEXTBOOK_LIGHTLAB)});
    case GL_MAX_LIGHTS:
      return set(Kind::Integer, {kMaxLights});
    case GL_CULL_FACE:
      return set(Kind::Boolean, {b(raster_.cullFace)});
    case GL_CULL_FACE_MODE:
      return set(Kind::Enum, {e(raster_.cullFaceMode)});
    case GL_FRONT_FACE:
      return set(Kind::Enum, {e(raster_.frontFace)});
    case GL_DEPTH_TEST:
      return set(Kind::Boolean, {b(raster_.depthTest)});
    case GL_DEPTH_FUNC:
      return set(Kind::Enum, {e(raster_.depthFunc)});
    case GL_DEPTH_WRITEMASK:
      return set(Kind::Boolean, {b(raster_.depthMask)});
    case GL_COLOR_WRITEMASK:
      return set(Kind::Boolean, {b(raster_.colorMask.r), b(raster_.colorMask.g),
                                 b(raster_.colorMask.b), b(raster_.colorMask.a)});
    case GL_DEPTH_CLEAR_VALUE:
      return set(Kind::Normalized, {raster_.clearDepth});
    case GL_COLOR_CLEAR_VALUE:
      return setVec(Kind::Normalized, &raster_.clearColor[0], 4);
    case GL_SCISSOR_TEST:
      return set(Kind::Boolean, {b(raster_.scissorTest)});
    case GL_SCISSOR_BOX:
      return set(Kind::Integer,
                 {static_cast<double>(raster_.scissor.x), static_cast<double>(raster_.scissor.y),
                  static_cast<double>(raster_.scissor.width),
                  static_cast<double>(raster_.scissor.height)});
    case GL_TEXTURE_2D:
      return set(Kind::Boolean, {b(texturing_.enabled2D)});
    case GL_TEXTURE_BINDING_2D:
      return set(Kind::Integer, {static_cast<double>(texturing_.bound)});
    case GL_MAX_TEXTURE_SIZE:
      return set(Kind::Integer, {kMaxTextureSize});
    case GL_LIST_INDEX:
      return set(Kind::Integer, {static_cast<double>(lists_.compiling)});
    case GL_LIST_MODE:
      return set(Kind::Enum, {e(lists_.mode)});
    case GL_MAX_LIST_NESTING:
      return set(Kind::Integer, {kMaxListNesting});
    case GL_PACK_ALIGNMENT:
      return set(Kind::Integer, {static_cast<double>(client_.packAlignment)});
    case GL_UNPACK_ALIGNMENT:
      return set(Kind::Integer, {static_cast<double>(client_.unpackAlignment)});
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS:
    case GL_ALPHA_BITS:
      return set(Kind::Integer, {8});
    case GL_DEPTH_BITS:
      return set(Kind::Integer, {static_cast<double>(depthBits_)});
    case GL_STENCIL_BITS:
      return set(Kind::Integer, {0});
    case GL_SUBPIXEL_BITS:
      return set(Kind::Integer, {8});
    case GL_RGBA_MODE:
      return set(Kind::Boolean, {1});
    case GL_DOUBLEBUFFER:
      return set(Kind::Boolean, {0});
    case GL_POINT_SIZE:
    case GL_LINE_WIDTH:
      return set(Kind::Float, {1});
    default:
      break;
  }
  auto it = inertCaps_.find(pname);
  if (it != inertCaps_.end()) return set(Kind::Boolean, {b(it->second)});
  error(GL_INVALID_ENUM);
  return false;
}

}  // namespace lightlab::gl
