// Blending and the logical operation of RGBA8 words in SIMD lanes for Highway kernels, exactly as
// the scalar rules of fixed/fragment_ops.h (fragment::blendLevels, fragment::logicOp) compute
// them: one 32-bit lane a pixel, its channels unpacked to 32-bit lanes of levels, the same integer
// arithmetic, packed again. A Highway -inl header: include it after <hwy/highway.h>, outside any
// namespace, in each target's pass.
// Private to raster/ (not installed).

#if defined(LIGHTLAB_RASTER_BLEND_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_RASTER_BLEND_INL_H_
#undef LIGHTLAB_RASTER_BLEND_INL_H_
#else
#define LIGHTLAB_RASTER_BLEND_INL_H_
#endif

#include <hwy/highway.h>

#include "lightlab/fixed/fragment_ops.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// fragment::mulNorm lane-wise.
template <class DU>
HWY_INLINE hn::Vec<DU> mulNorm(DU du, hn::Vec<DU> a, hn::Vec<DU> b) {
  const hn::Vec<DU> t = hn::Mul(a, b);
  return hn::ShiftRight<8>(hn::Add(hn::Add(t, hn::ShiftRight<8>(t)), hn::Set(du, 0x80u)));
}

/// fragment::blendFactor lane-wise, for channel k of source s, destination d and the constant
/// levels c (each already in every lane).
template <class DU>
HWY_INLINE hn::Vec<DU> blendFactor(DU du, BlendFactor f, int k, const hn::Vec<DU>* s,
                                   const hn::Vec<DU>* d, const hn::Vec<DU>* c) {
  const hn::Vec<DU> one = hn::Set(du, 255u);
  switch (f) {
    case BlendFactor::Zero:
      return hn::Zero(du);
    case BlendFactor::One:
      return one;
    case BlendFactor::SrcColor:
      return s[k];
    case BlendFactor::OneMinusSrcColor:
      return hn::Sub(one, s[k]);
    case BlendFactor::DstColor:
      return d[k];
    case BlendFactor::OneMinusDstColor:
      return hn::Sub(one, d[k]);
    case BlendFactor::SrcAlpha:
      return s[3];
    case BlendFactor::OneMinusSrcAlpha:
      return hn::Sub(one, s[3]);
    case BlendFactor::DstAlpha:
      return d[3];
    case BlendFactor::OneMinusDstAlpha:
      return hn::Sub(one, d[3]);
    case BlendFactor::ConstantColor:
      return c[k];
    case BlendFactor::OneMinusConstantColor:
      return hn::Sub(one, c[k]);
    case BlendFactor::ConstantAlpha:
      return c[3];
    case BlendFactor::OneMinusConstantAlpha:
      return hn::Sub(one, c[3]);
    case BlendFactor::SrcAlphaSaturate:
      return k == 3 ? one : hn::Min(s[3], hn::Sub(one, d[3]));
  }
  return hn::Zero(du);
}

/// The words of src blended over dst (RGBA8 words, little-endian) as fragment::blendLevels.
template <class DU>
HWY_INLINE hn::Vec<DU> blendWords(DU du, const BlendState& b, hn::Vec<DU> src, hn::Vec<DU> dst) {
  using V = hn::Vec<DU>;
  const V m = hn::Set(du, 0xffu);
  const V s[4] = {hn::And(src, m), hn::And(hn::ShiftRight<8>(src), m),
                  hn::And(hn::ShiftRight<16>(src), m), hn::ShiftRight<24>(src)};
  const V d[4] = {hn::And(dst, m), hn::And(hn::ShiftRight<8>(dst), m),
                  hn::And(hn::ShiftRight<16>(dst), m), hn::ShiftRight<24>(dst)};
  const V c[4] = {hn::Set(du, b.color[0]), hn::Set(du, b.color[1]), hn::Set(du, b.color[2]),
                  hn::Set(du, b.color[3])};
  V out[4];
  for (int k = 0; k < 4; ++k) {
    switch (b.equation) {
      case BlendEquation::Min:
        out[k] = hn::Min(s[k], d[k]);
        continue;
      case BlendEquation::Max:
        out[k] = hn::Max(s[k], d[k]);
        continue;
      default:
        break;
    }
    const V ts = mulNorm(du, s[k], blendFactor(du, b.src, k, s, d, c));
    const V td = mulNorm(du, d[k], blendFactor(du, b.dst, k, s, d, c));
    switch (b.equation) {
      case BlendEquation::Subtract:
        out[k] = hn::Sub(ts, hn::Min(ts, td));
        break;
      case BlendEquation::ReverseSubtract:
        out[k] = hn::Sub(td, hn::Min(ts, td));
        break;
      default:
        out[k] = hn::Min(hn::Add(ts, td), m);
        break;
    }
  }
  return hn::Or(hn::Or(out[0], hn::ShiftLeft<8>(out[1])),
                hn::Or(hn::ShiftLeft<16>(out[2]), hn::ShiftLeft<24>(out[3])));
}

/// fragment::logicOp on whole words.
template <class DU>
HWY_INLINE hn::Vec<DU> logicOpWords(DU du, LogicOp op, hn::Vec<DU> s, hn::Vec<DU> d) {
  switch (op) {
    case LogicOp::Clear:
      return hn::Zero(du);
    case LogicOp::And:
      return hn::And(s, d);
    case LogicOp::AndReverse:
      return hn::AndNot(d, s);
    case LogicOp::Copy:
      return s;
    case LogicOp::AndInverted:
      return hn::AndNot(s, d);
    case LogicOp::Noop:
      return d;
    case LogicOp::Xor:
      return hn::Xor(s, d);
    case LogicOp::Or:
      return hn::Or(s, d);
    case LogicOp::Nor:
      return hn::Not(hn::Or(s, d));
    case LogicOp::Equiv:
      return hn::Not(hn::Xor(s, d));
    case LogicOp::Invert:
      return hn::Not(d);
    case LogicOp::OrReverse:
      return hn::Or(s, hn::Not(d));
    case LogicOp::CopyInverted:
      return hn::Not(s);
    case LogicOp::OrInverted:
      return hn::Or(hn::Not(s), d);
    case LogicOp::Nand:
      return hn::Not(hn::And(s, d));
    case LogicOp::Set:
      return hn::Set(du, 0xffffffffu);
  }
  return s;
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_RASTER_BLEND_INL_H_
