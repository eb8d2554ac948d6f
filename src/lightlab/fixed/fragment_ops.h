// The per-fragment operations after the fragment's colour (GL 2.1 §4.1.4–§4.1.10): the alpha
// test, the stencil test and its operations, blending (every factor of GL 1.1 and the imaging
// subset's constant colour and glBlendEquation) and the logical operation. Plain data that the
// GL layer (and scenes, in code) set and raster/ consumes, and the scalar rules every path of the
// rasterizer applies: blending in 8-bit fixed point exactly as Mesa's llvmpipe blends an RGBA8
// colour buffer (gallivm's lp_bld_blend.c, lp_bld_arit.c), so that pictures match it.
#pragma once

#include <algorithm>
#include <cstdint>

#include "lightlab/fixed/raster_state.h"

namespace lightlab {

/// glBlendFunc's factors (GL 2.1 table 4.2), the constant ones from the imaging subset.
enum class BlendFactor : std::uint8_t {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  ConstantColor,
  OneMinusConstantColor,
  ConstantAlpha,
  OneMinusConstantAlpha,
  SrcAlphaSaturate,
};
/// glBlendEquation's modes.
enum class BlendEquation : std::uint8_t { Add, Subtract, ReverseSubtract, Min, Max };
/// glLogicOp's operations, in GL's order (GL_CLEAR = 0x1500 + 0 ... GL_SET = 0x1500 + 15).
enum class LogicOp : std::uint8_t {
  Clear,
  And,
  AndReverse,
  Copy,
  AndInverted,
  Noop,
  Xor,
  Or,
  Nor,
  Equiv,
  Invert,
  OrReverse,
  CopyInverted,
  OrInverted,
  Nand,
  Set,
};
/// glStencilOp's operations (the wrapping increments are GL 1.4's, which Mesa accepts too).
enum class StencilOp : std::uint8_t { Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap };

struct BlendState {
  bool enabled = false;  ///< GL_BLEND
  BlendFactor src = BlendFactor::One;
  BlendFactor dst = BlendFactor::Zero;
  BlendEquation equation = BlendEquation::Add;
  /// glBlendColor as the colour buffer's 8-bit levels (llvmpipe converts it so for an RGBA8
  /// buffer: round(255·c) of the value clamped to [0, 1]).
  std::uint8_t color[4] = {0, 0, 0, 0};
  bool operator==(const BlendState&) const = default;
};

/// The state of the fragment operations a rasterizer applies besides the depth test.
struct FragmentOps {
  bool alphaTest = false;  ///< GL_ALPHA_TEST
  DepthFunc alphaFunc = DepthFunc::Always;
  /// The reference as a colour-buffer level, round(255·ref) of the clamped value: llvmpipe tests
  /// alpha "in the colour buffer's precision" (lp_build_alpha_test converts both the fragment's
  /// alpha and the reference to 8 bits for an RGBA8 buffer), so ties are decided exactly.
  std::uint8_t alphaRef = 0;
  /// GL_STENCIL_TEST with a stencil buffer (without one the test passes and nothing changes).
  bool stencilTest = false;
  DepthFunc stencilFunc = DepthFunc::Always;
  std::uint8_t stencilRef = 0;  ///< clamped to [0, 255]
  std::uint8_t stencilValueMask = 0xff, stencilWriteMask = 0xff;
  StencilOp stencilFail = StencilOp::Keep, depthFail = StencilOp::Keep, depthPass = StencilOp::Keep;
  BlendState blend;
  /// GL_COLOR_LOGIC_OP: replaces blending when on (GL 2.1 §4.1.10).
  bool logicOpEnabled = false;
  LogicOp logicOp = LogicOp::Copy;

  /// No operation is on: the colour replaces the pixel's (under the colour mask).
  bool none() const { return !alphaTest && !stencilTest && !blend.enabled && !logicOpEnabled; }
  /// The alpha test or the stencil test is on: the colour is needed before the depth test, and
  /// the depth test's result decides the stencil operation.
  bool beforeDepth() const { return alphaTest || stencilTest; }
  bool operator==(const FragmentOps&) const = default;
};

namespace fragment {

/// a·b/255 for levels a, b in [0, 255] as lp_build_mul_norm computes it:
/// (t + (t >> 8) + 0x80) >> 8 with t = a·b. The nearest level but for 24 of the 65,536 pairs
/// (one level below it, e.g. 152·229 = 136.502 gives 136), exact where a or b is 0 or 255.
constexpr std::uint32_t mulNorm(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t t = a * b;
  return (t + (t >> 8) + 0x80) >> 8;
}

/// The factor for channel k (0–3: R, G, B, A) from source, destination and constant levels.
constexpr std::uint32_t blendFactor(BlendFactor f, int k, const std::uint8_t* s,
                                    const std::uint8_t* d, const std::uint8_t* c) {
  switch (f) {
    case BlendFactor::Zero:
      return 0;
    case BlendFactor::One:
      return 255;
    case BlendFactor::SrcColor:
      return s[k];
    case BlendFactor::OneMinusSrcColor:
      return 255u - s[k];
    case BlendFactor::DstColor:
      return d[k];
    case BlendFactor::OneMinusDstColor:
      return 255u - d[k];
    case BlendFactor::SrcAlpha:
      return s[3];
    case BlendFactor::OneMinusSrcAlpha:
      return 255u - s[3];
    case BlendFactor::DstAlpha:
      return d[3];
    case BlendFactor::OneMinusDstAlpha:
      return 255u - d[3];
    case BlendFactor::ConstantColor:
      return c[k];
    case BlendFactor::OneMinusConstantColor:
      return 255u - c[k];
    case BlendFactor::ConstantAlpha:
      return c[3];
    case BlendFactor::OneMinusConstantAlpha:
      return 255u - c[3];
    case BlendFactor::SrcAlphaSaturate:  // (min(As, 1 − Ad) for RGB, 1 for alpha)
      return k == 3 ? 255u : std::min<std::uint32_t>(s[3], 255u - d[3]);
  }
  return 0;
}

/// The blended levels of source s over destination d (each RGBA, 8 bits), as llvmpipe blends an
/// RGBA8 buffer: MIN and MAX ignore the factors (Mesa's state tracker sets them to ONE);
/// otherwise each term is mulNorm(level, factor) and the terms add or subtract with saturation.
/// (lp_build_blend would lerp complementary factors such as SRC_ALPHA, ONE_MINUS_SRC_ALPHA,
/// rounding differently, but lp_build_blend_aos asks for that only when the source and
/// destination factors are equal, which complementary ones never are: Mesa 22.3 measured, every
/// factor pair, equation and constant colour on random levels, exactly equal.)
inline void blendLevels(const BlendState& b, const std::uint8_t* s, const std::uint8_t* d,
                        std::uint8_t* out) {
  for (int k = 0; k < 4; ++k) {
    std::uint32_t r = 0;
    if (b.equation == BlendEquation::Min) {
      r = std::min(s[k], d[k]);
    } else if (b.equation == BlendEquation::Max) {
      r = std::max(s[k], d[k]);
    } else {
      const int ts = int(mulNorm(s[k], blendFactor(b.src, k, s, d, b.color)));
      const int td = int(mulNorm(d[k], blendFactor(b.dst, k, s, d, b.color)));
      switch (b.equation) {
        case BlendEquation::Subtract:
          r = std::uint32_t(std::max(ts - td, 0));
          break;
        case BlendEquation::ReverseSubtract:
          r = std::uint32_t(std::max(td - ts, 0));
          break;
        default:
          r = std::uint32_t(std::min(ts + td, 255));
          break;
      }
    }
    out[k] = std::uint8_t(r);
  }
}

/// glLogicOp on one 8-bit level (or a word: bitwise).
constexpr std::uint32_t logicOp(LogicOp op, std::uint32_t s, std::uint32_t d) {
  switch (op) {
    case LogicOp::Clear:
      return 0;
    case LogicOp::And:
      return s & d;
    case LogicOp::AndReverse:
      return s & ~d;
    case LogicOp::Copy:
      return s;
    case LogicOp::AndInverted:
      return ~s & d;
    case LogicOp::Noop:
      return d;
    case LogicOp::Xor:
      return s ^ d;
    case LogicOp::Or:
      return s | d;
    case LogicOp::Nor:
      return ~(s | d);
    case LogicOp::Equiv:
      return ~(s ^ d);
    case LogicOp::Invert:
      return ~d;
    case LogicOp::OrReverse:
      return s | ~d;
    case LogicOp::CopyInverted:
      return ~s;
    case LogicOp::OrInverted:
      return ~s | d;
    case LogicOp::Nand:
      return ~(s & d);
    case LogicOp::Set:
      return ~0u;
  }
  return s;
}

/// glStencilOp's new value for the stored value v (INCR and DECR clamp to [0, 255]).
constexpr std::uint8_t stencilOp(StencilOp op, std::uint8_t v, std::uint8_t ref) {
  switch (op) {
    case StencilOp::Keep:
      return v;
    case StencilOp::Zero:
      return 0;
    case StencilOp::Replace:
      return ref;
    case StencilOp::Incr:
      return v == 255 ? v : std::uint8_t(v + 1);
    case StencilOp::Decr:
      return v == 0 ? v : std::uint8_t(v - 1);
    case StencilOp::Invert:
      return std::uint8_t(~v);
    case StencilOp::IncrWrap:
      return std::uint8_t(v + 1);
    case StencilOp::DecrWrap:
      return std::uint8_t(v - 1);
  }
  return v;
}

}  // namespace fragment
}  // namespace lightlab
