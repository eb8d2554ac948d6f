// The per-fragment operations' state (GL 2.1 §4.1.4–§4.1.10, tables 6.17–6.21): glAlphaFunc,
// glStencilFunc/Op/Mask, glClearStencil, glBlendFunc, glBlendEquation, glBlendColor, glLogicOp,
// their switches and glGet rows, validated as Mesa 22.3 validates them; and the
// raster::FragmentOps that pipelineState() hands to the pipeline.
#include <algorithm>
#include <cmath>
#include <optional>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

namespace {

using Kind = QueryValue::Kind;
using C = const Context&;

std::optional<DepthFunc> compareFunc(GLenum f) {
  if (f < GL_NEVER || f > GL_ALWAYS) return std::nullopt;
  return DepthFunc(f - GL_NEVER);  // (DepthFunc is in GL's order)
}

std::optional<BlendFactor> toBlendFactor(GLenum f) {
  switch (f) {
    case GL_ZERO:
      return BlendFactor::Zero;
    case GL_ONE:
      return BlendFactor::One;
    case GL_SRC_COLOR:
      return BlendFactor::SrcColor;
    case GL_ONE_MINUS_SRC_COLOR:
      return BlendFactor::OneMinusSrcColor;
    case GL_DST_COLOR:
      return BlendFactor::DstColor;
    case GL_ONE_MINUS_DST_COLOR:
      return BlendFactor::OneMinusDstColor;
    case GL_SRC_ALPHA:
      return BlendFactor::SrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA:
      return BlendFactor::OneMinusSrcAlpha;
    case GL_DST_ALPHA:
      return BlendFactor::DstAlpha;
    case GL_ONE_MINUS_DST_ALPHA:
      return BlendFactor::OneMinusDstAlpha;
    case GL_CONSTANT_COLOR:
      return BlendFactor::ConstantColor;
    case GL_ONE_MINUS_CONSTANT_COLOR:
      return BlendFactor::OneMinusConstantColor;
    case GL_CONSTANT_ALPHA:
      return BlendFactor::ConstantAlpha;
    case GL_ONE_MINUS_CONSTANT_ALPHA:
      return BlendFactor::OneMinusConstantAlpha;
    case GL_SRC_ALPHA_SATURATE:
      return BlendFactor::SrcAlphaSaturate;
    default:
      return std::nullopt;
  }
}

std::optional<BlendEquation> toBlendEquation(GLenum e) {
  switch (e) {
    case GL_FUNC_ADD:
      return BlendEquation::Add;
    case GL_FUNC_SUBTRACT:
      return BlendEquation::Subtract;
    case GL_FUNC_REVERSE_SUBTRACT:
      return BlendEquation::ReverseSubtract;
    case GL_MIN:
      return BlendEquation::Min;
    case GL_MAX:
      return BlendEquation::Max;
    default:
      return std::nullopt;
  }
}

std::optional<StencilOp> stencilOpOf(GLenum op) {
  switch (op) {
    case GL_KEEP:
      return StencilOp::Keep;
    case GL_ZERO:
      return StencilOp::Zero;
    case GL_REPLACE:
      return StencilOp::Replace;
    case GL_INCR:
      return StencilOp::Incr;
    case GL_DECR:
      return StencilOp::Decr;
    case GL_INVERT:
      return StencilOp::Invert;
    case GL_INCR_WRAP:
      return StencilOp::IncrWrap;
    case GL_DECR_WRAP:
      return StencilOp::DecrWrap;
    default:
      return std::nullopt;
  }
}

std::uint8_t level(float c) {
  // glBlendColor's colour and glAlphaFunc's reference as llvmpipe converts them for an RGBA8
  // buffer (float_to_ubyte; lp_build_clamped_float_to_unsigned_norm): round(255·c), ties to even.
  return static_cast<std::uint8_t>(std::lrint(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

GLint clampedRef(GLint ref, int bits) {
  return std::clamp(ref, 0, (1 << bits) - 1);
}

}  // namespace

FragmentOps fragmentOps(const FragmentAttrib& f, int stencilBits) {
  FragmentOps o;
  o.alphaTest = f.alphaTest;
  o.alphaFunc = compareFunc(f.alphaFunc).value_or(DepthFunc::Always);
  o.alphaRef = level(f.alphaRef);
  // Without a stencil buffer the test passes and nothing is written (GL 2.1 §4.1.5).
  o.stencilTest = f.stencilTest && stencilBits > 0;
  o.stencilFunc = compareFunc(f.stencilFunc).value_or(DepthFunc::Always);
  o.stencilRef = static_cast<std::uint8_t>(clampedRef(f.stencilRef, 8));
  o.stencilValueMask = static_cast<std::uint8_t>(f.stencilValueMask & 0xffu);
  o.stencilWriteMask = static_cast<std::uint8_t>(f.stencilWriteMask & 0xffu);
  o.stencilFail = stencilOpOf(f.stencilFail).value_or(StencilOp::Keep);
  o.depthFail = stencilOpOf(f.depthFail).value_or(StencilOp::Keep);
  o.depthPass = stencilOpOf(f.depthPass).value_or(StencilOp::Keep);
  o.logicOpEnabled = f.logicOpEnabled;
  o.logicOp = LogicOp(f.logicOp - GL_CLEAR);
  // A logical operation replaces blending (GL 2.1 §4.1.10).
  o.blend.enabled = f.blend && !f.logicOpEnabled;
  if (o.blend.enabled) {
    o.blend.equation = toBlendEquation(f.blendEquation).value_or(BlendEquation::Add);
    o.blend.src = toBlendFactor(f.blendSrc).value_or(BlendFactor::One);
    o.blend.dst = toBlendFactor(f.blendDst).value_or(BlendFactor::Zero);
    for (int k = 0; k < 4; ++k) o.blend.color[k] = level(f.blendColor[k]);
  }
  return o;
}

void Context::alphaFunc(GLenum func, float ref) {
  if (refuses(!compareFunc(func))) return;
  fragment_.alphaFunc = func;
  fragment_.alphaRef = std::clamp(ref, 0.0f, 1.0f);
}

void Context::stencilFunc(GLenum func, GLint ref, GLuint mask) {
  if (refuses(!compareFunc(func))) return;
  fragment_.stencilFunc = func;
  fragment_.stencilRef = ref;
  fragment_.stencilValueMask = mask;
}

void Context::stencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  if (refuses(!stencilOpOf(fail) || !stencilOpOf(zfail) || !stencilOpOf(zpass))) return;
  fragment_.stencilFail = fail;
  fragment_.depthFail = zfail;
  fragment_.depthPass = zpass;
}

void Context::stencilMask(GLuint mask) {
  if (refuses()) return;
  fragment_.stencilWriteMask = mask;
}

void Context::clearStencil(GLint s) {
  if (refuses()) return;
  fragment_.clearStencil = s;
}

void Context::blendFunc(GLenum src, GLenum dst) {
  // Every factor for either (Mesa accepts GL 1.4's SRC_COLOR source and DST_COLOR destination,
  // and SRC_ALPHA_SATURATE as a destination); the dual-source factors are not offered.
  if (refuses(!toBlendFactor(src) || !toBlendFactor(dst))) return;
  fragment_.blendSrc = src;
  fragment_.blendDst = dst;
}

void Context::blendEquation(GLenum mode) {
  if (refuses(!toBlendEquation(mode))) return;
  fragment_.blendEquation = mode;
}

void Context::blendColor(const glm::vec4& c) {
  if (refuses()) return;
  fragment_.blendColor = glm::clamp(c, 0.0f, 1.0f);
}

void Context::logicOp(GLenum op) {
  if (refuses(op < GL_CLEAR || op > GL_SET)) return;
  fragment_.logicOp = op;
}

void Context::fragmentCapabilities(std::vector<CapabilityEntry>& t) {
  t.push_back({GL_ALPHA_TEST, [](C c, GLenum) { return c.fragment_.alphaTest; },
               [](Context& c, GLenum, bool on) { c.fragment_.alphaTest = on; }});
  t.push_back({GL_STENCIL_TEST, [](C c, GLenum) { return c.fragment_.stencilTest; },
               [](Context& c, GLenum, bool on) { c.fragment_.stencilTest = on; }});
  t.push_back({GL_BLEND, [](C c, GLenum) { return c.fragment_.blend; },
               [](Context& c, GLenum, bool on) { c.fragment_.blend = on; }});
  t.push_back({GL_COLOR_LOGIC_OP, [](C c, GLenum) { return c.fragment_.logicOpEnabled; },
               [](Context& c, GLenum, bool on) { c.fragment_.logicOpEnabled = on; }});
}

void Context::fragmentQueries(std::vector<QueryEntry>& t) {
  constexpr Kind kInt = Kind::Integer, kEnum = Kind::Enum, kNorm = Kind::Normalized;
  const std::vector<QueryEntry> rows = {
      {GL_ALPHA_TEST_FUNC, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.alphaFunc; }},
      {GL_ALPHA_TEST_REF, kNorm, 1,
       [](C c, GLenum, double* v) { v[0] = static_cast<double>(c.fragment_.alphaRef); }},
      {GL_STENCIL_FUNC, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.stencilFunc; }},
      // Mesa reports the reference clamped to the buffer's bits, the masks (unsigned) saturated
      // to GLint's range (~0u: 2147483647).
      {GL_STENCIL_REF, kInt, 1,
       [](C c, GLenum, double* v) { v[0] = clampedRef(c.fragment_.stencilRef, c.stencilBits_); }},
      {GL_STENCIL_VALUE_MASK, kInt, 1,
       [](C c, GLenum, double* v) { v[0] = std::min(c.fragment_.stencilValueMask, 0x7fffffffu); }},
      {GL_STENCIL_WRITEMASK, kInt, 1,
       [](C c, GLenum, double* v) { v[0] = std::min(c.fragment_.stencilWriteMask, 0x7fffffffu); }},
      {GL_STENCIL_FAIL, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.stencilFail; }},
      {GL_STENCIL_PASS_DEPTH_FAIL, kEnum, 1,
       [](C c, GLenum, double* v) { v[0] = c.fragment_.depthFail; }},
      {GL_STENCIL_PASS_DEPTH_PASS, kEnum, 1,
       [](C c, GLenum, double* v) { v[0] = c.fragment_.depthPass; }},
      {GL_STENCIL_CLEAR_VALUE, kInt, 1,
       [](C c, GLenum, double* v) { v[0] = c.fragment_.clearStencil; }},
      {GL_STENCIL_BITS, kInt, 1, [](C c, GLenum, double* v) { v[0] = c.stencilBits_; }},
      // GL_BLEND_SRC and GL_BLEND_DST are GL 1.4's GL_BLEND_SRC_RGB and GL_BLEND_DST_RGB by name
      // only: separate numbers, the same values.
      {GL_BLEND_SRC, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.blendSrc; }},
      {GL_BLEND_DST, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.blendDst; }},
      {GL_BLEND_SRC_RGB, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.blendSrc; }},
      {GL_BLEND_DST_RGB, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.blendDst; }},
      {GL_BLEND_SRC_ALPHA, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.blendSrc; }},
      {GL_BLEND_DST_ALPHA, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.blendDst; }},
      {GL_BLEND_EQUATION, kEnum, 1,
       [](C c, GLenum, double* v) { v[0] = c.fragment_.blendEquation; }},
      {GL_BLEND_EQUATION_ALPHA, kEnum, 1,
       [](C c, GLenum, double* v) { v[0] = c.fragment_.blendEquation; }},
      {GL_BLEND_COLOR, kNorm, 4,
       [](C c, GLenum, double* v) {
         for (int k = 0; k < 4; ++k) v[k] = static_cast<double>(c.fragment_.blendColor[k]);
       }},
      {GL_LOGIC_OP_MODE, kEnum, 1, [](C c, GLenum, double* v) { v[0] = c.fragment_.logicOp; }},
  };
  t.insert(t.end(), rows.begin(), rows.end());
}

}  // namespace lightlab::gl
