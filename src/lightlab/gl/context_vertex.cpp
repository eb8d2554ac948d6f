// Vertex submission: glBegin/glEnd (primitive assembly into the sink), glVertex's vertex stage
// (transform, per-vertex lighting, texture coordinates), the current colour, and the client
// vertex arrays read as GL 2.1 §2.8 says for glArrayElement, glDrawArrays and glDrawElements.
#include "lightlab/gl/context.h"

#include <cmath>
#include <cstring>

#include "lightlab/gl/assembly.h"
#include "lightlab/lighting/shade.h"

namespace lightlab::gl {

namespace {

int typeSize(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
      return 4;
    case GL_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

// Component i of an array element. normalized: integer types map to [0, 1] or [−1, 1] as GL 2.1
// table 2.9 converts colours and normals ((2c + 1)/(2^b − 1) for signed types).
float readComponent(const unsigned char* p, GLenum type, int i, bool normalized) {
  auto get = [&](auto tag) {
    decltype(tag) v;
    std::memcpy(&v, p + static_cast<std::size_t>(i) * sizeof(v), sizeof(v));
    return v;
  };
  switch (type) {
    case GL_BYTE: {
      const double c = get(GLbyte{});
      return static_cast<float>(normalized ? (2.0 * c + 1.0) / 255.0 : c);
    }
    case GL_UNSIGNED_BYTE: {
      const double c = get(GLubyte{});
      return static_cast<float>(normalized ? c / 255.0 : c);
    }
    case GL_SHORT: {
      const double c = get(GLshort{});
      return static_cast<float>(normalized ? (2.0 * c + 1.0) / 65535.0 : c);
    }
    case GL_UNSIGNED_SHORT: {
      const double c = get(GLushort{});
      return static_cast<float>(normalized ? c / 65535.0 : c);
    }
    case GL_INT: {
      const double c = get(GLint{});
      return static_cast<float>(normalized ? (2.0 * c + 1.0) / 4294967295.0 : c);
    }
    case GL_UNSIGNED_INT: {
      const double c = get(GLuint{});
      return static_cast<float>(normalized ? c / 4294967295.0 : c);
    }
    case GL_FLOAT:
      return get(GLfloat{});
    case GL_DOUBLE:
      return static_cast<float>(get(GLdouble{}));
    default:
      return 0.0f;
  }
}

const unsigned char* element(const ClientArray& a, GLint i) {
  const std::ptrdiff_t stride = a.stride != 0 ? a.stride : a.size * typeSize(a.type);
  return static_cast<const unsigned char*>(a.pointer) + static_cast<std::ptrdiff_t>(i) * stride;
}

glm::vec4 readArray(const ClientArray& a, GLint i, bool normalized, glm::vec4 v) {
  const unsigned char* p = element(a, i);
  for (int k = 0; k < a.size; ++k) v[k] = readComponent(p, a.type, k, normalized);
  return v;
}

}  // namespace

void Context::begin(GLenum mode) {
  if (refuses(!isPrimitiveMode(mode))) return;
  inBegin_ = true;
  beginMode_ = mode;
  batch_.clear();
  edgeFlags_.batch.clear();
  select_.texcoords.clear();
}

void Context::end() {
  if (reject(!inBegin_, GL_INVALID_OPERATION)) return;
  inBegin_ = false;
  if (select_.mode != GL_RENDER) {  // selection or feedback: nothing is drawn
    selectPrimitives();
    batch_.clear();
    return;
  }
  if (!testSink_ && !pipelineSink_) {
    batch_.clear();
    return;
  }
  // Points and lines are clipped as GL says, but llvmpipe draws the pixels of wide ones past the
  // viewport's edges (within the scissor box and the framebuffer): their state leaves the
  // viewport out of the scissor box.
  const bool pointsOrLines = beginMode_ == GL_POINTS || beginMode_ == GL_LINES ||
                             beginMode_ == GL_LINE_STRIP || beginMode_ == GL_LINE_LOOP;
  raster::PipelineState state = pipelineState(true, !pointsOrLines);
  // Mesa decomposes a clipped batch's quads and quad strips its own way (assembly.h): one with a
  // vertex outside the view volume (llvmpipe clips x and y without a guard band) or an enabled
  // user clip plane. So it does every batch under glPolygonMode other than GL_FILL: its draw
  // module's pipeline then takes every triangle.
  // llvmpipe hands a draw with unfilled polygons or the polygon stipple to its draw module's
  // pipeline (llvmpipe_create_rasterizer_state), which then also offsets, in its own arithmetic.
  const bool unfilled = polygon_.unfilled() || polygon_.stippleEnabled;
  if (unfilled) state.polygonOffset.reset();
  bool clipped = unfilled;
  if (beginMode_ == GL_QUADS || beginMode_ == GL_QUAD_STRIP) {
    for (const raster::PipelineVertex& v : batch_) {
      const glm::vec4& c = v.clip;
      clipped = clipped ||
                !(std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w) ||
                (state.clipPlaneMask != 0 && !raster::insideClipPlanes(state, c));
    }
  }
  const std::vector<Primitive> primitives =
      assemble(beginMode_, batch_.size(), indexedDraw_, clipped);
  if (!primitives.empty()) {
    // GL_SHADOWS_LIGHTLAB: kept for drawShadowed, which draws the shadow maps first.
    const bool recording = shadows_.enabled;
    PrimitiveSink& out = recording ? shadowRecorder(lighting_.enabled) : sink();
    ++framebufferWrites_;
    out.setState(state);
    const auto& v = batch_;
    // The segments of a strip or loop after its first continue its stipple (GL 2.1 §3.4.2).
    const bool strip = beginMode_ == GL_LINE_STRIP || beginMode_ == GL_LINE_LOOP;
    bool continueStipple = false;
    for (const Primitive& p : primitives) {
      if (unfilled && p.count == 3) {
        const raster::PipelineVertex* t[3] = {&v[p.index[0]], &v[p.index[1]], &v[p.index[2]]};
        const auto& flags = edgeFlags_.batch;
        auto flag = [&](std::uint32_t i) { return i >= flags.size() || flags[i]; };
        const bool edgeFlag[3] = {flag(p.index[0]), flag(p.index[1]), flag(p.index[2])};
        drawUnfilled(out, state, t, p.edges, edgeFlag);
        continue;
      }
      if (p.count == 3 && p.flatFrom != p.index[p.provoking] &&
          state.shadeMode == raster::ShadeMode::Flat) {
        // The colours flat shading shows belong to a vertex outside this triangle (a quad's
        // last): the provoking vertex carries them.
        raster::PipelineVertex provoking = v[p.index[p.provoking]];
        const raster::PipelineVertex& from = v[p.flatFrom];
        provoking.front = from.front;
        provoking.back = from.back;
        provoking.frontSecondary = from.frontSecondary;
        provoking.backSecondary = from.backSecondary;
        if (recording) {
          // Shadowed flat shading lights the provoking vertex again (shares): with the quad's
          // last vertex's normal and colour (its own position, which the fragments interpolate).
          provoking.nEye = from.nEye;
          provoking.color = from.color;
        }
        const raster::PipelineVertex* t[3] = {&v[p.index[0]], &v[p.index[1]], &v[p.index[2]]};
        t[p.provoking] = &provoking;
        out.triangle(*t[0], *t[1], *t[2], p.provoking);
      } else if (p.count == 3) {
        out.triangle(v[p.index[0]], v[p.index[1]], v[p.index[2]], p.provoking);
      } else if (p.count == 2) {
        out.stripLine(v[p.index[0]], v[p.index[1]], continueStipple);
        continueStipple = strip;
      } else {
        out.point(v[p.index[0]]);
      }
    }
  }
  batch_.clear();
  edgeFlags_.batch.clear();
}

void Context::vertex(const glm::vec4& pObject) {
  // Outside Begin/End a vertex draws nothing (GL leaves it undefined; Mesa ignores it).
  if (!inBegin_) return;
  batch_.push_back(vertexStage(pObject));
  edgeFlags_.batch.push_back(small.edgeFlag != GL_FALSE);
  if (select_.mode == GL_FEEDBACK) select_.texcoords.push_back(feedbackTexcoord());
}

raster::PipelineVertex Context::vertexStage(const glm::vec4& pObject) {
  raster::PipelineVertex v;
  const glm::vec4 pEye = modelview() * pObject;
  // Mesa's fixed-function vertex program transforms the position by the combined matrix
  // (projection · modelview, multiplied in float), not by the two in turn: same rounding here.
  if (transform_.clipFromObjectDirty) {
    transform_.clipFromObject = projection() * modelview();
    transform_.clipFromObjectDirty = false;
  }
  v.clip = transform_.clipFromObject * pObject;
  // The lighting equation reads the eye position's xyz (Mesa's fixed-function program does too).
  v.pEye = glm::vec3(pEye);
  v.nEye = transformNormal(normalTransform(), current_.normal);
  v.color = current_.color;
  if (lighting_.enabled) {
    const ShadeResult r =
        shade(lighting_.state.get(), v.pEye, v.nEye, current_.color, lighting_.variant);
    v.front = r.front.primary;
    v.back = r.back.primary;
    v.frontSecondary = glm::vec3(r.front.secondary);
    v.backSecondary = glm::vec3(r.back.secondary);
  } else {
    // GL 2.1 §2.14.6: the colours are clamped to [0, 1] whether lit or not.
    v.front = v.back = clamp01(current_.color);
  }
  const glm::vec4 tc =
      textureMatrix() *
      (texturing_.anyGen() ? generatedTexcoord(pObject, pEye, v.nEye) : current_.texcoord);
  // The pipeline takes (s, t) only: the q division happens here, per vertex.
  v.st = tc.w != 0.0f ? glm::vec2(tc) / tc.w : glm::vec2(tc);
  return v;
}

void Context::color(const glm::vec4& c) {
  current_.color = c;
  applyColorMaterial();
}

// The pointer and client-state commands are not allowed between Begin and End (GL 2.1 §2.6.3;
// Mesa: GL_INVALID_OPERATION).
void Context::vertexPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  if (refuses(size < 2 || size > 4 || stride < 0, GL_INVALID_VALUE)) return;
  if (reject(type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE,
             GL_INVALID_ENUM))
    return;
  client_.vertex = {size, type, stride, p, client_.vertex.enabled};
}

void Context::normalPointer(GLenum type, GLsizei stride, const void* p) {
  if (refuses(stride < 0, GL_INVALID_VALUE)) return;
  if (reject(type != GL_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT &&
                 type != GL_DOUBLE,
             GL_INVALID_ENUM))
    return;
  client_.normal = {3, type, stride, p, client_.normal.enabled};
}

void Context::colorPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  if (refuses(size < 3 || size > 4 || stride < 0, GL_INVALID_VALUE)) return;
  if (reject(typeSize(type) == 0, GL_INVALID_ENUM)) return;
  client_.color = {size, type, stride, p, client_.color.enabled};
}

void Context::texCoordPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  if (refuses(size < 1 || size > 4 || stride < 0, GL_INVALID_VALUE)) return;
  if (reject(type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE,
             GL_INVALID_ENUM))
    return;
  client_.texcoord = {size, type, stride, p, client_.texcoord.enabled};
}

void Context::clientState(GLenum array, bool on) {
  if (refuses()) return;
  switch (array) {
    case GL_VERTEX_ARRAY:
      client_.vertex.enabled = on;
      return;
    case GL_NORMAL_ARRAY:
      client_.normal.enabled = on;
      return;
    case GL_COLOR_ARRAY:
      client_.color.enabled = on;
      return;
    case GL_TEXTURE_COORD_ARRAY:
      client_.texcoord.enabled = on;
      return;
    case GL_INDEX_ARRAY:
      small.indexArray.enabled = on;
      return;
    case GL_EDGE_FLAG_ARRAY:
      small.edgeFlagArray.enabled = on;
      return;
    default:
      error(GL_INVALID_ENUM);
      return;
  }
}

ArrayVertex Context::fetch(GLint i) const {
  ArrayVertex v;
  if (client_.normal.enabled && client_.normal.pointer) {
    v.normal = glm::vec3(readArray(client_.normal, i, true, glm::vec4(0.0f)));
    v.hasNormal = true;
  }
  if (client_.color.enabled && client_.color.pointer) {
    v.color = readArray(client_.color, i, true, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    v.hasColor = true;
  }
  if (client_.texcoord.enabled && client_.texcoord.pointer) {
    v.texcoord = readArray(client_.texcoord, i, false, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    v.hasTexcoord = true;
  }
  if (small.indexArray.enabled && small.indexArray.pointer) {
    const ClientArray a{1, small.indexArray.type, small.indexArray.stride, small.indexArray.pointer,
                        true};
    v.index = readArray(a, i, false, glm::vec4(1.0f)).x;
    v.hasIndex = true;
  }
  if (small.edgeFlagArray.enabled && small.edgeFlagArray.pointer) {
    const GLsizei stride = small.edgeFlagArray.stride != 0 ? small.edgeFlagArray.stride : 1;
    v.edgeFlag = static_cast<const GLboolean*>(
        small.edgeFlagArray.pointer)[static_cast<std::ptrdiff_t>(i) * stride];
    v.hasEdgeFlag = true;
  }
  if (client_.vertex.enabled && client_.vertex.pointer) {
    v.position = readArray(client_.vertex, i, false, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    v.hasPosition = true;
  }
  return v;
}

std::vector<ArrayVertex> Context::fetchRange(GLint first, GLsizei count) const {
  std::vector<ArrayVertex> out;
  // Without the vertex array no vertex is specified (GL 2.1 §2.8), and the current attributes
  // come back as they were: nothing to read.
  if (count <= 0 || first < 0 || !drawsVertices()) return out;
  out.reserve(static_cast<std::size_t>(count));
  for (GLsizei k = 0; k < count; ++k) out.push_back(fetch(first + k));
  return out;
}

std::vector<ArrayVertex> Context::fetchIndexed(GLsizei count, GLenum type,
                                               const void* indices) const {
  std::vector<ArrayVertex> out;
  if (count <= 0 || indices == nullptr || !drawsVertices()) return out;
  out.reserve(static_cast<std::size_t>(count));
  const auto* bytes = static_cast<const unsigned char*>(indices);
  for (GLsizei k = 0; k < count; ++k) {
    GLuint index = 0;
    const auto at = static_cast<std::size_t>(k);
    if (type == GL_UNSIGNED_BYTE) {
      index = bytes[at];
    } else if (type == GL_UNSIGNED_SHORT) {
      GLushort s;
      std::memcpy(&s, bytes + at * sizeof(s), sizeof(s));
      index = s;
    } else {
      std::memcpy(&index, bytes + at * sizeof(index), sizeof(index));
    }
    out.push_back(fetch(static_cast<GLint>(index)));
  }
  return out;
}

void Context::arrayElement(const ArrayVertex& v) {
  if (v.hasNormal) normal(v.normal);
  if (v.hasColor) color(v.color);
  if (v.hasTexcoord) texCoord(v.texcoord);
  if (v.hasIndex) small.index = v.index;
  if (v.hasEdgeFlag) small.edgeFlag = v.edgeFlag;
  if (v.hasPosition) vertex(v.position);
}

void Context::drawElements(GLenum mode, const std::vector<ArrayVertex>& vertices, bool indexed) {
  if (refuses(!isPrimitiveMode(mode))) return;
  // Mesa's array draws leave the current attributes as they were (GL 2.1 calls them
  // indeterminate afterwards); so do we, including the material colour material tracks.
  const glm::vec4 savedColor = current_.color, savedTexcoord = current_.texcoord;
  const glm::vec3 savedNormal = current_.normal;
  const float savedIndex = small.index;
  const GLboolean savedEdgeFlag = small.edgeFlag;
  begin(mode);
  for (const ArrayVertex& v : vertices) arrayElement(v);
  indexedDraw_ = indexed;
  end();
  indexedDraw_ = false;
  current_.normal = savedNormal;
  current_.texcoord = savedTexcoord;
  small.index = savedIndex;
  small.edgeFlag = savedEdgeFlag;
  color(savedColor);
}

}  // namespace lightlab::gl
