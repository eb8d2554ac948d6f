#include "lightlab/gl/context.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/gl/assembly.h"
#include "lightlab/gl/glext_lightlab.h"
#include "lightlab/lighting/errors.h"
#include "lightlab/lighting/shade.h"

namespace lightlab::gl {

namespace {

glm::vec4 clamp01(const glm::vec4& c) {
  return glm::clamp(c, glm::vec4(0.0f), glm::vec4(1.0f));
}

bool isDepthFunc(GLenum f) {
  return f >= GL_NEVER && f <= GL_ALWAYS;
}

DepthFunc toDepthFunc(GLenum f) {
  return fromGl(kDepthFuncNames, f).value_or(DepthFunc::Always);
}

ColorMaterialMode toColorMaterialMode(GLenum mode) {
  return fromGl(kColorMaterialModeNames, mode).value_or(ColorMaterialMode::AmbientAndDiffuse);
}

GLenum fromColorMaterialMode(ColorMaterialMode mode) {
  return glOf(kColorMaterialModeNames, mode);
}

Face toFace(GLenum face) {
  return fromGl(kFaceNames, face).value_or(Face::FrontAndBack);
}

GLenum fromFace(Face face) {
  return glOf(kFaceNames, face);
}

bool coversSide(Face face, Face side) {
  return face == Face::FrontAndBack || face == side;
}

// Material attributes as bits, to tell which ones colour material tracks (Mesa ignores
// glMaterial for those while GL_COLOR_MATERIAL is on).
enum : unsigned { kAmbient = 1, kDiffuse = 2, kSpecular = 4, kEmission = 8, kShininess = 16 };

unsigned materialBits(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
      return kAmbient;
    case GL_DIFFUSE:
      return kDiffuse;
    case GL_SPECULAR:
      return kSpecular;
    case GL_EMISSION:
      return kEmission;
    case GL_SHININESS:
      return kShininess;
    case GL_AMBIENT_AND_DIFFUSE:
      return kAmbient | kDiffuse;
    default:
      return 0;
  }
}

unsigned trackedBits(ColorMaterialMode mode) {
  switch (mode) {
    case ColorMaterialMode::Emission:
      return kEmission;
    case ColorMaterialMode::Ambient:
      return kAmbient;
    case ColorMaterialMode::Diffuse:
      return kDiffuse;
    case ColorMaterialMode::Specular:
      return kSpecular;
    case ColorMaterialMode::AmbientAndDiffuse:
      break;
  }
  return kAmbient | kDiffuse;
}

void setMaterialBits(Material& m, unsigned bits, const glm::vec4& c, float shininess) {
  if (bits & kAmbient) m.setAmbient(c);
  if (bits & kDiffuse) m.setDiffuse(c);
  if (bits & kSpecular) m.setSpecular(c);
  if (bits & kEmission) m.setEmission(c);
  if (bits & kShininess) m.setShininess(shininess);
}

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

std::size_t rowStride(GLsizei width, int bytesPerPixel, GLint alignment) {
  const std::size_t row = static_cast<std::size_t>(width) * static_cast<std::size_t>(bytesPerPixel);
  const auto a = static_cast<std::size_t>(alignment);
  return (row + a - 1) / a * a;
}

int formatComponents(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    case GL_RGB:
    case GL_BGR:
      return 3;
    case GL_LUMINANCE_ALPHA:
      return 2;
    case GL_LUMINANCE:
    case GL_ALPHA:
    case GL_RED:
      return 1;
    default:
      return 0;
  }
}

}  // namespace

struct Context::PipelineSink final : PrimitiveSink {
  explicit PipelineSink(raster::Pipeline& p) : pipeline(p) {}
  void setState(const raster::PipelineState& state) override { pipeline.setState(state); }
  void triangle(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1,
                const raster::PipelineVertex& v2, int provoking) override {
    pipeline.triangle(v0, v1, v2, provoking);
  }
  void line(const raster::PipelineVertex& v0, const raster::PipelineVertex& v1) override {
    pipeline.line(v0, v1);
  }
  void point(const raster::PipelineVertex& v) override { pipeline.point(v); }
  raster::Pipeline& pipeline;
};

Context::Context(int depthBits, std::shared_ptr<SharedObjects> shared)
    : depthBits_(depthBits),
      shared_(shared ? std::move(shared) : std::make_shared<SharedObjects>()) {
  for (int i = 0; i < kMaxLights; ++i)
    lighting_.lights[static_cast<std::size_t>(i)] = Light::makeDefault(i);
  shared_->textures.try_emplace(0);
  // GL 2.1 table 6.21 etc.: dithering starts enabled, the other inert switches disabled.
  for (GLenum cap :
       {GL_BLEND, GL_ALPHA_TEST, GL_FOG, GL_STENCIL_TEST, GL_LINE_SMOOTH, GL_POINT_SMOOTH,
        GL_POLYGON_SMOOTH, GL_TEXTURE_1D, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
        GL_POLYGON_OFFSET_POINT, GL_AUTO_NORMAL, GL_LINE_STIPPLE, GL_POLYGON_STIPPLE,
        GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP, GL_COLOR_SUM, GL_MULTISAMPLE}) {
    inertCaps_[cap] = false;
  }
  inertCaps_[GL_DITHER] = true;
}

Context::~Context() {
  pipelineSink_.reset();
  pipeline_.reset();
}

void Context::error(GLenum e) {
  if (error_ == GL_NO_ERROR) error_ = e;
}

GLenum Context::getError() {
  if (inBegin_) {
    // GL 2.1 §2.6.3: GetError is not allowed between Begin and End.
    error(GL_INVALID_OPERATION);
    return GL_NO_ERROR;
  }
  return std::exchange(error_, static_cast<GLenum>(GL_NO_ERROR));
}

// Surface ------------------------------------------------------------------------------------

void Context::bindSurface(int width, int height) {
  if (!framebuffer_ || framebuffer_->width != width || framebuffer_->height != height) {
    pipelineSink_.reset();
    pipeline_.reset();
    framebuffer_ = std::make_unique<raster::Framebuffer>(width, height);
    raster::PipelineOptions options;
    options.threads = threads_;
    pipeline_ = std::make_unique<raster::Pipeline>(*framebuffer_, options);
    pipelineSink_ = std::make_unique<PipelineSink>(*pipeline_);
  }
  if (!viewportSet_) {
    viewport_ = {0, 0, width, height};
    scissor_ = viewport_;
    viewportSet_ = true;
  }
}

raster::Framebuffer* Context::framebuffer() {
  if (!pipeline_) return nullptr;
  pipeline_->flush();
  return framebuffer_.get();
}

raster::PipelineStats Context::stats() const {
  return pipeline_ ? pipeline_->stats() : raster::PipelineStats{};
}

PrimitiveSink& Context::sink() {
  return testSink_ ? *testSink_ : *pipelineSink_;
}

void Context::finish() {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (pipeline_) pipeline_->flush();
  if (onFlush) onFlush();
}

// Begin/End -------------------------------------------------------------------------------

void Context::begin(GLenum mode) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (!isPrimitiveMode(mode)) {
    error(GL_INVALID_ENUM);
    return;
  }
  inBegin_ = true;
  beginMode_ = mode;
  batch_.clear();
}

void Context::end() {
  if (!inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  inBegin_ = false;
  const std::vector<Primitive> primitives = assemble(beginMode_, batch_.size());
  if (!primitives.empty() && (testSink_ || pipelineSink_)) {
    PrimitiveSink& out = sink();
    ++framebufferWrites_;
    const raster::PipelineState state = pipelineState(true);
    out.setState(state);
    const auto& v = batch_;
    for (const Primitive& p : primitives) {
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
        const raster::PipelineVertex* t[3] = {&v[p.index[0]], &v[p.index[1]], &v[p.index[2]]};
        t[p.provoking] = &provoking;
        out.triangle(*t[0], *t[1], *t[2], p.provoking);
      } else if (p.count == 3) {
        out.triangle(v[p.index[0]], v[p.index[1]], v[p.index[2]], p.provoking);
      } else if (p.count == 2) {
        out.line(v[p.index[0]], v[p.index[1]]);
      } else {
        out.point(v[p.index[0]]);
      }
    }
  }
  batch_.clear();
}

void Context::vertex(const glm::vec4& pObject) {
  // Outside Begin/End a vertex draws nothing (GL leaves it undefined; Mesa ignores it).
  if (!inBegin_) return;
  raster::PipelineVertex v;
  const glm::vec4 pEye = modelview() * pObject;
  // Mesa's fixed-function vertex program transforms the position by the combined matrix
  // (projection · modelview, multiplied in float), not by the two in turn: same rounding here.
  if (clipFromObjectDirty_) {
    clipFromObject_ = projection() * modelview();
    clipFromObjectDirty_ = false;
  }
  v.clip = clipFromObject_ * pObject;
  // The lighting equation reads the eye position's xyz (Mesa's fixed-function program does too).
  v.pEye = glm::vec3(pEye);
  v.nEye = transformNormal(normalTransform(), normal_);
  v.color = color_;
  if (lightingOn_) {
    const ShadeResult r = shade(lighting_, v.pEye, v.nEye, color_, variant_);
    v.front = r.front.primary;
    v.back = r.back.primary;
    v.frontSecondary = glm::vec3(r.front.secondary);
    v.backSecondary = glm::vec3(r.back.secondary);
  } else {
    // GL 2.1 §2.14.6: the colours are clamped to [0, 1] whether lit or not.
    v.front = v.back = clamp01(color_);
  }
  const glm::vec4 tc = textureMatrix() * texcoord_;
  // The pipeline takes (s, t) only: the q division happens here, per vertex.
  v.st = tc.w != 0.0f ? glm::vec2(tc) / tc.w : glm::vec2(tc);
  batch_.push_back(v);
}

void Context::color(const glm::vec4& c) {
  color_ = c;
  applyColorMaterial();
}

void Context::applyColorMaterial() {
  const ColorMaterial& cm = lighting_.colorMaterial;
  if (!cm.enabled) return;
  // GL 2.1 §2.14.3: while enabled, the tracked material parameters follow the current colour.
  const unsigned bits = trackedBits(cm.mode);
  try {
    if (coversSide(cm.face, Face::Front)) setMaterialBits(lighting_.front, bits, color_, 0.0f);
    if (coversSide(cm.face, Face::Back)) setMaterialBits(lighting_.back, bits, color_, 0.0f);
  } catch (const ParameterError&) {
    // A non-finite colour: the material keeps its previous value.
  }
}

// Lighting -------------------------------------------------------------------------------------

int Context::lightParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      return 1;
    default:
      return 0;
  }
}

int Context::materialParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
      return 4;
    case GL_COLOR_INDEXES:
      return 3;
    case GL_SHININESS:
      return 1;
    default:
      return 0;
  }
}

int Context::lightModelParamCount(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
    case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_COLOR_CONTROL:
    case GL_LIGHT_MODEL_VARIANT_LIGHTLAB:
      return 1;
    default:
      return 0;
  }
}

bool Context::isFace(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

void Context::material(GLenum face, GLenum pname, const GLfloat* p) {
  if (!isFace(face) || materialParamCount(pname) == 0) {
    error(GL_INVALID_ENUM);
    return;
  }
  if (pname == GL_COLOR_INDEXES) return;  // colour-index mode only
  unsigned bits = materialBits(pname);
  const ColorMaterial& cm = lighting_.colorMaterial;
  const glm::vec4 c = pname == GL_SHININESS ? glm::vec4(0.0f) : glm::vec4(p[0], p[1], p[2], p[3]);
  const float shininess = p[0];
  Material front = lighting_.front, back = lighting_.back;
  try {
    for (Face side : {Face::Front, Face::Back}) {
      if (!coversSide(toFace(face), side)) continue;
      unsigned sideBits = bits;
      // Mesa (main/light.c) leaves the parameters colour material tracks alone.
      if (cm.enabled && coversSide(cm.face, side)) sideBits &= ~trackedBits(cm.mode);
      // Validate even what is skipped, so that a bad value is an error either way.
      Material probe;
      setMaterialBits(probe, bits, c, shininess);
      setMaterialBits(side == Face::Front ? front : back, sideBits, c, shininess);
    }
  } catch (const ParameterError&) {
    error(GL_INVALID_VALUE);
    return;
  }
  lighting_.front = front;
  lighting_.back = back;
}

void Context::colorMaterial(GLenum face, GLenum mode) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (!isFace(face) || materialBits(mode) == 0 || mode == GL_SHININESS) {
    error(GL_INVALID_ENUM);
    return;
  }
  lighting_.colorMaterial.face = toFace(face);
  lighting_.colorMaterial.mode = toColorMaterialMode(mode);
  applyColorMaterial();
}

void Context::light(GLenum lightName, GLenum pname, const GLfloat* p) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  const int i = static_cast<int>(lightName) - GL_LIGHT0;
  if (i < 0 || i >= kMaxLights || lightParamCount(pname) == 0) {
    error(GL_INVALID_ENUM);
    return;
  }
  Light& l = lighting_.lights[static_cast<std::size_t>(i)];
  try {
    switch (pname) {
      case GL_AMBIENT:
        l.setAmbient({p[0], p[1], p[2], p[3]});
        break;
      case GL_DIFFUSE:
        l.setDiffuse({p[0], p[1], p[2], p[3]});
        break;
      case GL_SPECULAR:
        l.setSpecular({p[0], p[1], p[2], p[3]});
        break;
      // Stored in eye space, transformed by the modelview in force (GL 2.1 §2.14.1).
      case GL_POSITION:
        l.setPosition({p[0], p[1], p[2], p[3]}, modelview());
        break;
      case GL_SPOT_DIRECTION:
        l.setSpotDirection({p[0], p[1], p[2]}, modelview());
        break;
      case GL_SPOT_EXPONENT:
        l.setSpotExponent(p[0]);
        break;
      case GL_SPOT_CUTOFF:
        l.setSpotCutoff(p[0]);
        break;
      case GL_CONSTANT_ATTENUATION:
        l.setConstantAttenuation(p[0]);
        break;
      case GL_LINEAR_ATTENUATION:
        l.setLinearAttenuation(p[0]);
        break;
      case GL_QUADRATIC_ATTENUATION:
        l.setQuadraticAttenuation(p[0]);
        break;
      default:
        break;
    }
  } catch (const ParameterError&) {
    error(GL_INVALID_VALUE);
  }
}

void Context::lightModel(GLenum pname, const GLfloat* p) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  LightModel& m = lighting_.model;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      try {
        m.setAmbient({p[0], p[1], p[2], p[3]});
      } catch (const ParameterError&) {
        error(GL_INVALID_VALUE);
      }
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      m.localViewer = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_TWO_SIDE:
      m.twoSide = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const auto v = static_cast<GLenum>(p[0]);
      if (v == GL_SINGLE_COLOR) {
        m.colorControl = ColorControl::SingleColor;
      } else if (v == GL_SEPARATE_SPECULAR_COLOR) {
        m.colorControl = ColorControl::SeparateSpecularColor;
      } else {
        error(GL_INVALID_ENUM);
      }
      return;
    }
    case GL_LIGHT_MODEL_VARIANT_LIGHTLAB: {
      const auto v = static_cast<GLenum>(p[0]);
      if (v == GL_OPENGL_LIGHTLAB) {
        variant_ = LightingVariant::OpenGL;
      } else if (v == GL_TEXTBOOK_LIGHTLAB) {
        variant_ = LightingVariant::Textbook;
      } else {
        error(GL_INVALID_ENUM);
      }
      return;
    }
    default:
      error(GL_INVALID_ENUM);
      return;
  }
}

bool Context::getLight(GLenum lightName, GLenum pname, GLfloat* p) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return false;
  }
  const int i = static_cast<int>(lightName) - GL_LIGHT0;
  if (i < 0 || i >= kMaxLights || lightParamCount(pname) == 0) {
    error(GL_INVALID_ENUM);
    return false;
  }
  const Light& l = lighting_.lights[static_cast<std::size_t>(i)];
  auto put4 = [&](const glm::vec4& v) {
    for (int k = 0; k < 4; ++k) p[k] = v[k];
  };
  switch (pname) {
    case GL_AMBIENT:
      put4(l.ambient());
      break;
    case GL_DIFFUSE:
      put4(l.diffuse());
      break;
    case GL_SPECULAR:
      put4(l.specular());
      break;
    case GL_POSITION:
      put4(l.position());
      break;
    case GL_SPOT_DIRECTION:
      for (int k = 0; k < 3; ++k) p[k] = l.spotDirection()[k];
      break;
    case GL_SPOT_EXPONENT:
      p[0] = l.spotExponent();
      break;
    case GL_SPOT_CUTOFF:
      p[0] = l.spotCutoff();
      break;
    case GL_CONSTANT_ATTENUATION:
      p[0] = l.constantAttenuation();
      break;
    case GL_LINEAR_ATTENUATION:
      p[0] = l.linearAttenuation();
      break;
    case GL_QUADRATIC_ATTENUATION:
      p[0] = l.quadraticAttenuation();
      break;
    default:
      break;
  }
  return true;
}

bool Context::getMaterial(GLenum face, GLenum pname, GLfloat* p) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return false;
  }
  if ((face != GL_FRONT && face != GL_BACK) || materialParamCount(pname) == 0 ||
      pname == GL_AMBIENT_AND_DIFFUSE) {
    error(GL_INVALID_ENUM);
    return false;
  }
  const Material& m = face == GL_FRONT ? lighting_.front : lighting_.back;
  auto put4 = [&](const glm::vec4& v) {
    for (int k = 0; k < 4; ++k) p[k] = v[k];
  };
  switch (pname) {
    case GL_AMBIENT:
      put4(m.ambient());
      break;
    case GL_DIFFUSE:
      put4(m.diffuse());
      break;
    case GL_SPECULAR:
      put4(m.specular());
      break;
    case GL_EMISSION:
      put4(m.emission());
      break;
    case GL_SHININESS:
      p[0] = m.shininess();
      break;
    case GL_COLOR_INDEXES:
      p[0] = 0.0f;
      p[1] = p[2] = 1.0f;
      break;
    default:
      break;
  }
  return true;
}

// Switches ---------------------------------------------------------------------------------------

void Context::enable(GLenum cap, bool on) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) {
    lighting_.lights[cap - GL_LIGHT0].setEnabled(on);
    return;
  }
  switch (cap) {
    case GL_LIGHTING:
      lightingOn_ = on;
      return;
    case GL_COLOR_MATERIAL:
      lighting_.colorMaterial.enabled = on;
      applyColorMaterial();
      return;
    case GL_NORMALIZE:
      normalize_ = on;
      normalTransformDirty_ = true;
      return;
    case GL_RESCALE_NORMAL:
      rescaleNormal_ = on;
      normalTransformDirty_ = true;
      return;
    case GL_DEPTH_TEST:
      depthTest_ = on;
      return;
    case GL_CULL_FACE:
      cullFaceOn_ = on;
      return;
    case GL_TEXTURE_2D:
      texture2D_ = on;
      return;
    case GL_SCISSOR_TEST:
      scissorTest_ = on;
      return;
    default:
      break;
  }
  auto it = inertCaps_.find(cap);
  if (it == inertCaps_.end()) {
    error(GL_INVALID_ENUM);
    return;
  }
  it->second = on;
}

bool Context::isEnabled(GLenum cap) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return false;
  }
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) {
    return lighting_.lights[cap - GL_LIGHT0].enabled();
  }
  switch (cap) {
    case GL_LIGHTING:
      return lightingOn_;
    case GL_COLOR_MATERIAL:
      return lighting_.colorMaterial.enabled;
    case GL_NORMALIZE:
      return normalize_;
    case GL_RESCALE_NORMAL:
      return rescaleNormal_;
    case GL_DEPTH_TEST:
      return depthTest_;
    case GL_CULL_FACE:
      return cullFaceOn_;
    case GL_TEXTURE_2D:
      return texture2D_;
    case GL_SCISSOR_TEST:
      return scissorTest_;
    case GL_VERTEX_ARRAY:
      return vertexArray_.enabled;
    case GL_NORMAL_ARRAY:
      return normalArray_.enabled;
    case GL_COLOR_ARRAY:
      return colorArray_.enabled;
    case GL_TEXTURE_COORD_ARRAY:
      return texcoordArray_.enabled;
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

void Context::shadeModel(GLenum mode) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (mode != GL_FLAT && mode != GL_SMOOTH && mode != GL_PHONG_LIGHTLAB) {
    error(GL_INVALID_ENUM);
    return;
  }
  shadeModel_ = mode;
}

void Context::frontFace(GLenum mode) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (mode != GL_CW && mode != GL_CCW) {
    error(GL_INVALID_ENUM);
    return;
  }
  frontFace_ = mode;
}

void Context::cullFace(GLenum mode) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (!isFace(mode)) {
    error(GL_INVALID_ENUM);
    return;
  }
  cullFaceMode_ = mode;
}

void Context::depthFunc(GLenum func) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (!isDepthFunc(func)) {
    error(GL_INVALID_ENUM);
    return;
  }
  depthFunc_ = func;
}

void Context::depthMask(bool on) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  depthMask_ = on;
}

void Context::colorMask(bool r, bool g, bool b, bool a) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  colorMask_ = glm::bvec4(r, g, b, a);
}

void Context::depthRange(double zNear, double zFar) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  depthNear_ = std::clamp(zNear, 0.0, 1.0);
  depthFar_ = std::clamp(zFar, 0.0, 1.0);
}

void Context::viewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (width < 0 || height < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  // GL 2.1 §2.11.1: width and height are clamped to GL_MAX_VIEWPORT_DIMS.
  viewport_ = {x, y, std::min(width, kMaxViewport), std::min(height, kMaxViewport)};
  viewportSet_ = true;
}

void Context::pointSize(float size) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (!(size > 0.0f)) {
    error(GL_INVALID_VALUE);
    return;
  }
  pointSize_ = size;
}

void Context::lineWidth(float width) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (!(width > 0.0f)) {
    error(GL_INVALID_VALUE);
    return;
  }
  lineWidth_ = width;
}

void Context::scissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (width < 0 || height < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  scissor_ = {x, y, width, height};
}

void Context::clearColor(const glm::vec4& c) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  clearColor_ = clamp01(c);
}

void Context::clearDepth(double d) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  clearDepth_ = std::clamp(d, 0.0, 1.0);
}

void Context::clear(GLbitfield mask) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  constexpr GLbitfield kValid =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if ((mask & ~kValid) != 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  if (!pipeline_) return;
  ++framebufferWrites_;
  // The clear honours the scissor box and the colour/depth masks (GL 2.1 §4.2.3).
  pipeline_->setState(pipelineState(false));
  if (mask & GL_COLOR_BUFFER_BIT) pipeline_->clearColor(clearColor_);
  if ((mask & GL_DEPTH_BUFFER_BIT) && depthBits_ > 0) {
    pipeline_->clearDepth(static_cast<float>(clearDepth_));
  }
}

raster::PipelineState Context::pipelineState(bool forDraw) {
  raster::PipelineState s;
  s.viewport = viewport_;
  s.depthNear = static_cast<float>(depthNear_);
  s.depthFar = static_cast<float>(depthFar_);
  // Without a depth buffer the depth test always passes (GL 2.1 §4.1.6).
  s.depthTest = depthTest_ && depthBits_ > 0;
  s.depthFunc = toDepthFunc(depthFunc_);
  s.depthMask = depthMask_;
  s.colorMask = colorMask_;
  if (scissorTest_) s.scissor = scissor_;
  if (forDraw) {
    // GL clips primitives to the view volume, which confines their fragments to the viewport;
    // the pipeline clips to a guard band only, so the viewport also bounds the scissor box
    // (as llvmpipe bounds rasterization by its viewport's draw region).
    const raster::PixelRect box = s.scissor.value_or(viewport_);
    const int x0 = std::max(box.x, viewport_.x), y0 = std::max(box.y, viewport_.y);
    const int x1 = std::min(box.x + box.width, viewport_.x + viewport_.width);
    const int y1 = std::min(box.y + box.height, viewport_.y + viewport_.height);
    s.scissor = raster::PixelRect{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  }
  if (cullFaceOn_) {
    s.cull = fromGl(kCullNames, cullFaceMode_).value_or(CullMode::FrontAndBack);
  }
  s.frontFace = fromGl(kFrontFaceNames, frontFace_).value_or(FrontFace::CounterClockwise);
  s.twoSide = lightingOn_ && lighting_.model.twoSide;
  switch (shadeModel_) {
    case GL_FLAT:
      s.shadeMode = raster::ShadeMode::Flat;
      break;
    case GL_PHONG_LIGHTLAB:
      // Per-pixel lighting needs lighting: without it the colour interpolates as GL_SMOOTH.
      s.shadeMode = lightingOn_ ? raster::ShadeMode::PerPixel : raster::ShadeMode::Smooth;
      break;
    default:
      s.shadeMode = raster::ShadeMode::Smooth;
      break;
  }
  if (s.shadeMode == raster::ShadeMode::PerPixel) {
    if (!lightingSnapshot_ || *lightingSnapshot_ != lighting_) {
      lightingSnapshot_ = std::make_shared<const LightingState>(lighting_);
    }
    s.lighting = lightingSnapshot_;
    s.variant = variant_;
  }
  if (texture2D_) s.texture = sampledTexture();
  s.texEnv = fromGl(kTexEnvNames, texEnvMode_).value_or(TexEnvMode::Modulate);
  return s;
}

// Matrices ---------------------------------------------------------------------------------------

std::vector<glm::mat4>& Context::currentStack() {
  return matrixMode_ == GL_PROJECTION ? projection_
         : matrixMode_ == GL_TEXTURE  ? texture_
                                      : modelview_;
}

void Context::matrixChanged() {
  if (matrixMode_ == GL_MODELVIEW) normalTransformDirty_ = true;
  if (matrixMode_ != GL_TEXTURE) clipFromObjectDirty_ = true;
}

const NormalTransform& Context::normalTransform() {
  if (normalTransformDirty_) {
    normalTransform_ = makeNormalTransform(modelview(), normalize_, rescaleNormal_);
    normalTransformDirty_ = false;
  }
  return normalTransform_;
}

void Context::matrixMode(GLenum mode) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
    error(GL_INVALID_ENUM);
    return;
  }
  matrixMode_ = mode;
}

void Context::loadIdentity() {
  loadMatrix(glm::mat4(1.0f));
}

void Context::loadMatrix(const glm::mat4& m) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  currentStack().back() = m;
  matrixChanged();
}

void Context::multMatrix(const glm::mat4& m) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  glm::mat4& top = currentStack().back();
  top = top * m;
  matrixChanged();
}

void Context::pushMatrix() {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  auto& stack = currentStack();
  const int depth = matrixMode_ == GL_PROJECTION ? kMaxProjectionDepth
                    : matrixMode_ == GL_TEXTURE  ? kMaxTextureDepth
                                                 : kMaxModelviewDepth;
  if (static_cast<int>(stack.size()) >= depth) {
    error(GL_STACK_OVERFLOW);
    return;
  }
  stack.push_back(stack.back());
}

void Context::popMatrix() {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  auto& stack = currentStack();
  if (stack.size() <= 1) {
    error(GL_STACK_UNDERFLOW);
    return;
  }
  stack.pop_back();
  matrixChanged();
}

void Context::translate(float x, float y, float z) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  // glm::translate forms only the last column, m0·x + m1·y + m2·z + m3, as Mesa's
  // _math_matrix_translate does (same operations, same order).
  glm::mat4& top = currentStack().back();
  top = glm::translate(top, glm::vec3(x, y, z));
  matrixChanged();
}

void Context::scale(float x, float y, float z) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  glm::mat4& top = currentStack().back();
  top = glm::scale(top, glm::vec3(x, y, z));
  matrixChanged();
}

void Context::rotate(float degrees, float x, float y, float z) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  // Mesa's _math_matrix_rotate, in float: sin and cos of the angle converted to radians in
  // double, exact matrices for the coordinate axes, Rodrigues' formula otherwise (GL 2.1 §2.11.2).
  const double radians = static_cast<double>(degrees) * std::numbers::pi / 180.0;
  float s = std::sin(static_cast<float>(radians));
  const float c = std::cos(static_cast<float>(radians));
  glm::mat4 m(1.0f);  // m[column][row]
  if (x == 0.0f && y == 0.0f && z != 0.0f) {
    if (z < 0.0f) s = -s;
    m[0][0] = c;
    m[1][1] = c;
    m[1][0] = -s;
    m[0][1] = s;
  } else if (x == 0.0f && z == 0.0f && y != 0.0f) {
    if (y < 0.0f) s = -s;
    m[0][0] = c;
    m[2][2] = c;
    m[2][0] = s;
    m[0][2] = -s;
  } else if (y == 0.0f && z == 0.0f && x != 0.0f) {
    if (x < 0.0f) s = -s;
    m[1][1] = c;
    m[2][2] = c;
    m[2][1] = -s;
    m[1][2] = s;
  } else {
    const float mag = std::sqrt(x * x + y * y + z * z);
    if (mag <= 1.0e-4f) return;  // no rotation (Mesa leaves the matrix as it is)
    x /= mag;
    y /= mag;
    z /= mag;
    const float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s, oneC = 1.0f - c;
    m[0][0] = (oneC * xx) + c;
    m[1][0] = (oneC * xy) - zs;
    m[2][0] = (oneC * zx) + ys;
    m[0][1] = (oneC * xy) + zs;
    m[1][1] = (oneC * yy) + c;
    m[2][1] = (oneC * yz) - xs;
    m[0][2] = (oneC * zx) - ys;
    m[1][2] = (oneC * yz) + xs;
    m[2][2] = (oneC * zz) + c;
  }
  glm::mat4& top = currentStack().back();
  top = top * m;
  matrixChanged();
}

void Context::frustum(double l, double r, double b, double t, double n, double f) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (n <= 0.0 || f <= 0.0 || n == f || l == r || t == b) {
    error(GL_INVALID_VALUE);
    return;
  }
  // Mesa's _math_matrix_frustum, in float (GL 2.1 eq. 2.4).
  const auto left = static_cast<float>(l), right = static_cast<float>(r);
  const auto bottom = static_cast<float>(b), top = static_cast<float>(t);
  const auto nearVal = static_cast<float>(n), farVal = static_cast<float>(f);
  glm::mat4 m(0.0f);
  m[0][0] = (2.0f * nearVal) / (right - left);
  m[1][1] = (2.0f * nearVal) / (top - bottom);
  m[2][0] = (right + left) / (right - left);
  m[2][1] = (top + bottom) / (top - bottom);
  m[2][2] = -(farVal + nearVal) / (farVal - nearVal);
  m[2][3] = -1.0f;
  m[3][2] = -(2.0f * farVal * nearVal) / (farVal - nearVal);
  multMatrix(m);
}

void Context::ortho(double l, double r, double b, double t, double n, double f) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (l == r || b == t || n == f) {
    error(GL_INVALID_VALUE);
    return;
  }
  // Mesa's _math_matrix_ortho, in float (GL 2.1 eq. 2.5).
  const auto left = static_cast<float>(l), right = static_cast<float>(r);
  const auto bottom = static_cast<float>(b), top = static_cast<float>(t);
  const auto nearVal = static_cast<float>(n), farVal = static_cast<float>(f);
  glm::mat4 m(1.0f);
  m[0][0] = 2.0f / (right - left);
  m[3][0] = -(right + left) / (right - left);
  m[1][1] = 2.0f / (top - bottom);
  m[3][1] = -(top + bottom) / (top - bottom);
  m[2][2] = -2.0f / (farVal - nearVal);
  m[3][2] = -(farVal + nearVal) / (farVal - nearVal);
  multMatrix(m);
}

// Vertex arrays ---------------------------------------------------------------------------------

void Context::vertexPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  if (size < 2 || size > 4 || stride < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) {
    error(GL_INVALID_ENUM);
    return;
  }
  vertexArray_ = {size, type, stride, p, vertexArray_.enabled};
}

void Context::normalPointer(GLenum type, GLsizei stride, const void* p) {
  if (stride < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  if (type != GL_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT &&
      type != GL_DOUBLE) {
    error(GL_INVALID_ENUM);
    return;
  }
  normalArray_ = {3, type, stride, p, normalArray_.enabled};
}

void Context::colorPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  if (size < 3 || size > 4 || stride < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  if (typeSize(type) == 0) {
    error(GL_INVALID_ENUM);
    return;
  }
  colorArray_ = {size, type, stride, p, colorArray_.enabled};
}

void Context::texCoordPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  if (size < 1 || size > 4 || stride < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) {
    error(GL_INVALID_ENUM);
    return;
  }
  texcoordArray_ = {size, type, stride, p, texcoordArray_.enabled};
}

void Context::clientState(GLenum array, bool on) {
  switch (array) {
    case GL_VERTEX_ARRAY:
      vertexArray_.enabled = on;
      return;
    case GL_NORMAL_ARRAY:
      normalArray_.enabled = on;
      return;
    case GL_COLOR_ARRAY:
      colorArray_.enabled = on;
      return;
    case GL_TEXTURE_COORD_ARRAY:
      texcoordArray_.enabled = on;
      return;
    default:
      error(GL_INVALID_ENUM);
      return;
  }
}

ArrayVertex Context::fetch(GLint i) const {
  ArrayVertex v;
  if (normalArray_.enabled && normalArray_.pointer) {
    v.normal = glm::vec3(readArray(normalArray_, i, true, glm::vec4(0.0f)));
    v.hasNormal = true;
  }
  if (colorArray_.enabled && colorArray_.pointer) {
    v.color = readArray(colorArray_, i, true, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    v.hasColor = true;
  }
  if (texcoordArray_.enabled && texcoordArray_.pointer) {
    v.texcoord = readArray(texcoordArray_, i, false, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    v.hasTexcoord = true;
  }
  if (vertexArray_.enabled && vertexArray_.pointer) {
    v.position = readArray(vertexArray_, i, false, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    v.hasPosition = true;
  }
  return v;
}

std::vector<ArrayVertex> Context::fetchRange(GLint first, GLsizei count) const {
  std::vector<ArrayVertex> out;
  if (count <= 0 || first < 0) return out;
  out.reserve(static_cast<std::size_t>(count));
  for (GLsizei k = 0; k < count; ++k) out.push_back(fetch(first + k));
  return out;
}

std::vector<ArrayVertex> Context::fetchIndexed(GLsizei count, GLenum type,
                                               const void* indices) const {
  std::vector<ArrayVertex> out;
  if (count <= 0 || indices == nullptr) return out;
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
  if (v.hasPosition) vertex(v.position);
}

void Context::drawElements(GLenum mode, const std::vector<ArrayVertex>& vertices) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (!isPrimitiveMode(mode)) {
    error(GL_INVALID_ENUM);
    return;
  }
  // Mesa's array draws leave the current attributes as they were (GL 2.1 calls them
  // indeterminate afterwards); so do we, including the material colour material tracks.
  const glm::vec4 savedColor = color_, savedTexcoord = texcoord_;
  const glm::vec3 savedNormal = normal_;
  begin(mode);
  for (const ArrayVertex& v : vertices) arrayElement(v);
  end();
  normal_ = savedNormal;
  texcoord_ = savedTexcoord;
  color(savedColor);
}

// Display lists ---------------------------------------------------------------------------------

void Context::newList(GLuint list, GLenum mode) {
  if (inBegin_ || compilingList_ != 0) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (list == 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) {
    error(GL_INVALID_ENUM);
    return;
  }
  compilingList_ = list;
  listMode_ = mode;
  compiling_.clear();
}

void Context::endList() {
  if (inBegin_ || compilingList_ == 0) {
    error(GL_INVALID_OPERATION);
    return;
  }
  // The list replaces any old one only now (GL 2.1 §5.4).
  shared_->lists[compilingList_] = std::move(compiling_);
  compiling_.clear();
  compilingList_ = 0;
  listMode_ = 0;
}

void Context::callList(GLuint list) {
  if (replayDepth_ >= kMaxListNesting) return;  // GL 2.1 §5.4: deeper calls are ignored
  auto it = shared_->lists.find(list);
  if (it == shared_->lists.end()) return;
  // Copy: a replayed glNewList/glEndList pair is impossible (neither is compiled), but a list
  // may be replaced by another context sharing the objects.
  const std::vector<Command> commands = it->second;
  ++replayDepth_;
  for (const Command& c : commands) c(*this);
  --replayDepth_;
}

GLuint Context::genLists(GLsizei range) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return 0;
  }
  if (range < 0) {
    error(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  // The first run of `range` unused names; each becomes an empty list (as Mesa reserves them).
  GLuint base = 1;
  for (const auto& [name, commands] : shared_->lists) {
    if (name >= base + static_cast<GLuint>(range)) break;
    if (name >= base) base = name + 1;
  }
  for (GLuint k = 0; k < static_cast<GLuint>(range); ++k) shared_->lists[base + k];
  return base;
}

void Context::deleteLists(GLuint list, GLsizei range) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (range < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  for (GLuint k = 0; k < static_cast<GLuint>(range); ++k) shared_->lists.erase(list + k);
}

bool Context::isList(GLuint list) const {
  return list != 0 && shared_->lists.count(list) != 0;
}

// Textures ---------------------------------------------------------------------------------------

void Context::genTextures(GLsizei n, GLuint* names) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (n < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  for (GLsizei k = 0; k < n; ++k) {
    GLuint name = shared_->lastTextureName + 1;
    while (shared_->textures.count(name) != 0) ++name;
    shared_->lastTextureName = name;
    shared_->textures.try_emplace(name);
    names[k] = name;
  }
}

void Context::deleteTextures(GLsizei n, const GLuint* names) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (n < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  for (GLsizei k = 0; k < n; ++k) {
    if (names[k] == 0) continue;
    shared_->textures.erase(names[k]);
    if (boundTexture_ == names[k]) boundTexture_ = 0;  // GL 2.1 §3.8.12: reverts to 0
  }
}

void Context::bindTexture(GLenum target, GLuint name) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (target != GL_TEXTURE_2D) {
    error(GL_INVALID_ENUM);
    return;
  }
  shared_->textures[name].bound = true;
  boundTexture_ = name;
}

bool Context::isTexture(GLuint name) const {
  auto it = shared_->textures.find(name);
  return name != 0 && it != shared_->textures.end() && it->second.bound;
}

TextureObject* Context::boundTextureObject() {
  return &shared_->textures[boundTexture_];
}

std::optional<std::vector<glm::u8vec4>> Context::unpackTexImage(GLsizei width, GLsizei height,
                                                                GLenum format, GLenum type,
                                                                const void* pixels) {
  const int n = formatComponents(format);
  if (n == 0 || type != GL_UNSIGNED_BYTE) {
    error(GL_INVALID_ENUM);
    return std::nullopt;
  }
  if (width < 0 || height < 0) {
    error(GL_INVALID_VALUE);
    return std::nullopt;
  }
  std::vector<glm::u8vec4> texels(
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height), glm::u8vec4(0));
  if (pixels == nullptr) return texels;
  const std::size_t stride = rowStride(width, n, unpackAlignment_);
  const auto* src = static_cast<const unsigned char*>(pixels);
  for (GLsizei y = 0; y < height; ++y) {
    const unsigned char* row = src + static_cast<std::size_t>(y) * stride;
    for (GLsizei x = 0; x < width; ++x) {
      const unsigned char* p = row + static_cast<std::size_t>(x) * static_cast<std::size_t>(n);
      glm::u8vec4 t(0, 0, 0, 255);
      switch (format) {
        case GL_RGBA:
          t = {p[0], p[1], p[2], p[3]};
          break;
        case GL_BGRA:
          t = {p[2], p[1], p[0], p[3]};
          break;
        case GL_RGB:
          t = {p[0], p[1], p[2], 255};
          break;
        case GL_BGR:
          t = {p[2], p[1], p[0], 255};
          break;
        case GL_LUMINANCE_ALPHA:
          t = {p[0], p[0], p[0], p[1]};
          break;
        case GL_LUMINANCE:
          t = {p[0], p[0], p[0], 255};
          break;
        case GL_ALPHA:
          t = {255, 255, 255, p[0]};
          break;
        case GL_RED:
          t = {p[0], 0, 0, 255};
          break;
        default:
          break;
      }
      texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
             static_cast<std::size_t>(x)] = t;
    }
  }
  return texels;
}

void Context::texImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                         GLsizei height, GLint border, std::vector<glm::u8vec4> texels) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (target != GL_TEXTURE_2D) {
    error(GL_INVALID_ENUM);
    return;
  }
  switch (internalFormat) {
    case 1:
    case 2:
    case 3:
    case 4:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA:
    case GL_INTENSITY:
    case GL_RGB:
    case GL_RGBA:
    case GL_RGB8:
    case GL_RGBA8:
    case GL_RGB5:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_LUMINANCE8:
    case GL_ALPHA8:
    case GL_LUMINANCE8_ALPHA8:
      break;
    default:
      error(GL_INVALID_VALUE);
      return;
  }
  if (level < 0 || level > 13 || width < 0 || height < 0 || width > kMaxTextureSize ||
      height > kMaxTextureSize || border != 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  TextureObject& t = *boundTextureObject();
  t.levelsGiven |= 1u << level;
  t.dirty = true;
  // Only level 0 is sampled; the others count for mipmap completeness only.
  if (level != 0) return;
  t.width = width;
  t.height = height;
  t.texels = std::move(texels);
}

void Context::texParameter(GLenum target, GLenum pname, GLint value) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (target != GL_TEXTURE_2D) {
    error(GL_INVALID_ENUM);
    return;
  }
  TextureObject& t = *boundTextureObject();
  const auto v = static_cast<GLenum>(value);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (v != GL_NEAREST && v != GL_LINEAR && v != GL_NEAREST_MIPMAP_NEAREST &&
          v != GL_LINEAR_MIPMAP_NEAREST && v != GL_NEAREST_MIPMAP_LINEAR &&
          v != GL_LINEAR_MIPMAP_LINEAR) {
        error(GL_INVALID_ENUM);
        return;
      }
      t.minFilter = v;
      break;
    case GL_TEXTURE_MAG_FILTER:
      if (v != GL_NEAREST && v != GL_LINEAR) {
        error(GL_INVALID_ENUM);
        return;
      }
      t.magFilter = v;
      break;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
      if (v != GL_REPEAT && v != GL_CLAMP && v != GL_CLAMP_TO_EDGE) {
        error(GL_INVALID_ENUM);
        return;
      }
      (pname == GL_TEXTURE_WRAP_S ? t.wrapS : t.wrapT) = v;
      break;
    default:
      error(GL_INVALID_ENUM);
      return;
  }
  t.dirty = true;
}

void Context::texEnv(GLenum target, GLenum pname, GLint value) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  const auto v = static_cast<GLenum>(value);
  if (target != GL_TEXTURE_ENV || pname != GL_TEXTURE_ENV_MODE ||
      (v != GL_MODULATE && v != GL_REPLACE && v != GL_DECAL)) {
    error(GL_INVALID_ENUM);
    return;
  }
  texEnvMode_ = v;
}

std::shared_ptr<const Texture> Context::sampledTexture() {
  TextureObject& t = *boundTextureObject();
  if (t.dirty) {
    t.dirty = false;
    t.sampled.reset();
    bool complete = t.width > 0 && t.height > 0;
    if (complete && t.minFilter != GL_NEAREST && t.minFilter != GL_LINEAR) {
      // GL 2.1 §3.8.10: a mipmapping filter needs every level down to 1×1, else the texture is
      // incomplete and texturing is as if disabled.
      int levels = 1;
      for (int size = std::max(t.width, t.height); size > 1; size /= 2) ++levels;
      const std::uint32_t all = (levels >= 32 ? ~0u : (1u << levels) - 1u);
      complete = (t.levelsGiven & all) == all;
    }
    if (complete) {
      auto tex = std::make_shared<Texture>();
      tex->width = t.width;
      tex->height = t.height;
      tex->texels = t.texels;
      // One filter for both directions: the magnification filter's.
      // GL_CLAMP samples as GL_CLAMP_TO_EDGE (no border texels).
      tex->filter = fromGl(kTextureFilterNames, t.magFilter).value_or(TextureFilter::Linear);
      tex->wrapS = fromGl(kTextureWrapNames, t.wrapS).value_or(TextureWrap::ClampToEdge);
      tex->wrapT = fromGl(kTextureWrapNames, t.wrapT).value_or(TextureWrap::ClampToEdge);
      t.sampled = std::move(tex);
    }
  }
  return t.sampled;
}

// Queries and pixels ------------------------------------------------------------------------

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
    return set(Kind::Boolean, {b(lighting_.lights[pname - GL_LIGHT0].enabled())});
  }
  if (setArray(vertexArray_, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE,
               GL_VERTEX_ARRAY) ||
      setArray(normalArray_, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY) ||
      setArray(colorArray_, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE,
               GL_COLOR_ARRAY) ||
      setArray(texcoordArray_, GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE,
               GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY)) {
    return true;
  }
  const LightModel& lm = lighting_.model;
  switch (pname) {
    case GL_CURRENT_COLOR:
      return setVec(Kind::Normalized, &color_[0], 4);
    case GL_CURRENT_NORMAL:
      return setVec(Kind::Normalized, &normal_[0], 3);
    case GL_CURRENT_TEXTURE_COORDS:
      return setVec(Kind::Float, &texcoord_[0], 4);
    case GL_MATRIX_MODE:
      return set(Kind::Enum, {e(matrixMode_)});
    case GL_MODELVIEW_MATRIX:
      return setMatrix(modelview());
    case GL_PROJECTION_MATRIX:
      return setMatrix(projection());
    case GL_TEXTURE_MATRIX:
      return setMatrix(textureMatrix());
    case GL_MODELVIEW_STACK_DEPTH:
      return set(Kind::Integer, {static_cast<double>(modelview_.size())});
    case GL_PROJECTION_STACK_DEPTH:
      return set(Kind::Integer, {static_cast<double>(projection_.size())});
    case GL_TEXTURE_STACK_DEPTH:
      return set(Kind::Integer, {static_cast<double>(texture_.size())});
    case GL_MAX_MODELVIEW_STACK_DEPTH:
      return set(Kind::Integer, {kMaxModelviewDepth});
    case GL_MAX_PROJECTION_STACK_DEPTH:
      return set(Kind::Integer, {kMaxProjectionDepth});
    case GL_MAX_TEXTURE_STACK_DEPTH:
      return set(Kind::Integer, {kMaxTextureDepth});
    case GL_VIEWPORT:
      return set(Kind::Integer,
                 {static_cast<double>(viewport_.x), static_cast<double>(viewport_.y),
                  static_cast<double>(viewport_.width), static_cast<double>(viewport_.height)});
    case GL_MAX_VIEWPORT_DIMS:
      return set(Kind::Integer, {kMaxViewport, kMaxViewport});
    case GL_DEPTH_RANGE:
      return set(Kind::Normalized, {depthNear_, depthFar_});
    case GL_NORMALIZE:
      return set(Kind::Boolean, {b(normalize_)});
    case GL_RESCALE_NORMAL:
      return set(Kind::Boolean, {b(rescaleNormal_)});
    case GL_SHADE_MODEL:
      return set(Kind::Enum, {e(shadeModel_)});
    case GL_LIGHTING:
      return set(Kind::Boolean, {b(lightingOn_)});
    case GL_COLOR_MATERIAL:
      return set(Kind::Boolean, {b(lighting_.colorMaterial.enabled)});
    case GL_COLOR_MATERIAL_FACE:
      return set(Kind::Enum, {e(fromFace(lighting_.colorMaterial.face))});
    case GL_COLOR_MATERIAL_PARAMETER:
      return set(Kind::Enum, {e(fromColorMaterialMode(lighting_.colorMaterial.mode))});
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
      return set(Kind::Enum, {e(variant_ == LightingVariant::OpenGL ? GL_OPENGL_LIGHTLAB
                                                                    : GL_TEXTBOOK_LIGHTLAB)});
    case GL_MAX_LIGHTS:
      return set(Kind::Integer, {kMaxLights});
    case GL_CULL_FACE:
      return set(Kind::Boolean, {b(cullFaceOn_)});
    case GL_CULL_FACE_MODE:
      return set(Kind::Enum, {e(cullFaceMode_)});
    case GL_FRONT_FACE:
      return set(Kind::Enum, {e(frontFace_)});
    case GL_DEPTH_TEST:
      return set(Kind::Boolean, {b(depthTest_)});
    case GL_DEPTH_FUNC:
      return set(Kind::Enum, {e(depthFunc_)});
    case GL_DEPTH_WRITEMASK:
      return set(Kind::Boolean, {b(depthMask_)});
    case GL_COLOR_WRITEMASK:
      return set(Kind::Boolean,
                 {b(colorMask_.r), b(colorMask_.g), b(colorMask_.b), b(colorMask_.a)});
    case GL_DEPTH_CLEAR_VALUE:
      return set(Kind::Normalized, {clearDepth_});
    case GL_COLOR_CLEAR_VALUE:
      return setVec(Kind::Normalized, &clearColor_[0], 4);
    case GL_SCISSOR_TEST:
      return set(Kind::Boolean, {b(scissorTest_)});
    case GL_SCISSOR_BOX:
      return set(Kind::Integer,
                 {static_cast<double>(scissor_.x), static_cast<double>(scissor_.y),
                  static_cast<double>(scissor_.width), static_cast<double>(scissor_.height)});
    case GL_TEXTURE_2D:
      return set(Kind::Boolean, {b(texture2D_)});
    case GL_TEXTURE_BINDING_2D:
      return set(Kind::Integer, {static_cast<double>(boundTexture_)});
    case GL_MAX_TEXTURE_SIZE:
      return set(Kind::Integer, {kMaxTextureSize});
    case GL_LIST_INDEX:
      return set(Kind::Integer, {static_cast<double>(compilingList_)});
    case GL_LIST_MODE:
      return set(Kind::Enum, {e(listMode_)});
    case GL_MAX_LIST_NESTING:
      return set(Kind::Integer, {kMaxListNesting});
    case GL_PACK_ALIGNMENT:
      return set(Kind::Integer, {static_cast<double>(packAlignment_)});
    case GL_UNPACK_ALIGNMENT:
      return set(Kind::Integer, {static_cast<double>(unpackAlignment_)});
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

void Context::pixelStore(GLenum pname, GLint value) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  switch (pname) {
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT:
      if (value != 1 && value != 2 && value != 4 && value != 8) {
        error(GL_INVALID_VALUE);
        return;
      }
      (pname == GL_PACK_ALIGNMENT ? packAlignment_ : unpackAlignment_) = value;
      return;
    case GL_PACK_ROW_LENGTH:
    case GL_PACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS:
    case GL_UNPACK_ROW_LENGTH:
    case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_PIXELS:
      if (value < 0) error(GL_INVALID_VALUE);
      // Accepted, not implemented: the pixel paths assume the default 0 (docs/gl.md).
      return;
    case GL_PACK_SWAP_BYTES:
    case GL_PACK_LSB_FIRST:
    case GL_UNPACK_SWAP_BYTES:
    case GL_UNPACK_LSB_FIRST:
      return;
    default:
      error(GL_INVALID_ENUM);
      return;
  }
}

void Context::readPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                         GLenum type, void* pixels) {
  if (inBegin_) {
    error(GL_INVALID_OPERATION);
    return;
  }
  if (width < 0 || height < 0) {
    error(GL_INVALID_VALUE);
    return;
  }
  const bool depth = format == GL_DEPTH_COMPONENT;
  if (type != GL_UNSIGNED_BYTE && type != GL_FLOAT && !(depth && type == GL_UNSIGNED_INT)) {
    error(GL_INVALID_ENUM);
    return;
  }
  const int n = depth ? 1 : formatComponents(format);
  if (n < 3 || format == GL_LUMINANCE_ALPHA) {
    if (!depth) {
      // Mesa reports an unsupported format with a valid type as GL_INVALID_OPERATION.
      error(GL_INVALID_OPERATION);
      return;
    }
  }
  if (depth && depthBits_ == 0) {
    error(GL_INVALID_OPERATION);  // GL 2.1 §4.3.2: no depth buffer
    return;
  }
  raster::Framebuffer* fb = framebuffer();
  if (!fb || pixels == nullptr) return;
  const int componentSize = type == GL_UNSIGNED_BYTE ? 1 : 4;
  const std::size_t stride = rowStride(width, n * componentSize, packAlignment_);
  auto* dst = static_cast<unsigned char*>(pixels);
  const double depthMax = std::ldexp(1.0, depthBits_) - 1.0;
  // Rows go out bottom first (GL 2.1 §4.3.2); pixels outside the framebuffer are left as they are
  // (their values are undefined in GL).
  for (GLsizei j = 0; j < height; ++j) {
    const int fy = y + j;
    if (fy < 0 || fy >= fb->height) continue;
    unsigned char* row = dst + static_cast<std::size_t>(j) * stride;
    for (GLsizei i = 0; i < width; ++i) {
      const int fx = x + i;
      if (fx < 0 || fx >= fb->width) continue;
      const std::size_t at = static_cast<std::size_t>(fy) * static_cast<std::size_t>(fb->width) +
                             static_cast<std::size_t>(fx);
      unsigned char* p =
          row + static_cast<std::size_t>(i) * static_cast<std::size_t>(n * componentSize);
      if (depth) {
        // Quantized to the depth buffer's bits, as Mesa's integer depth buffer stores it.
        const double d = std::round(static_cast<double>(fb->depth[at]) * depthMax);
        if (type == GL_FLOAT) {
          const auto v = static_cast<GLfloat>(d / depthMax);
          std::memcpy(p, &v, sizeof(v));
        } else if (type == GL_UNSIGNED_INT) {
          const auto v = static_cast<GLuint>(std::ldexp(d / depthMax, 32) >= 4294967295.0
                                                 ? 4294967295.0
                                                 : std::round(std::ldexp(d / depthMax, 32)));
          std::memcpy(p, &v, sizeof(v));
        } else {
          p[0] = static_cast<unsigned char>(std::lround(d / depthMax * 255.0));
        }
        continue;
      }
      const glm::u8vec4 c = fb->color[at];
      const bool bgr = format == GL_BGRA || format == GL_BGR;
      const unsigned char v[4] = {bgr ? c.b : c.r, c.g, bgr ? c.r : c.b, c.a};
      for (int k = 0; k < n; ++k) {
        if (type == GL_FLOAT) {
          const float f = static_cast<float>(v[k]) / 255.0f;
          std::memcpy(p + 4 * k, &f, sizeof(f));
        } else {
          p[k] = v[k];
        }
      }
    }
  }
}

}  // namespace lightlab::gl
