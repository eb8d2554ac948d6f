// Blending and the logical operation of RGBA8 words in SIMD lanes for Highway kernels, exactly as
// the scalar rules of fixed/fragment_ops.h (fragment::blendLevels, fragment::logicOp) compute
// them: one 32-bit lane a pixel, its four channels as its bytes (the products in 16-bit lanes,
// sums and differences saturating on bytes), the same integer arithmetic. A Highway -inl header:
// include it after <hwy/highway.h>, outside any namespace, in each target's pass. Private to
// raster/ (not installed).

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

#if HWY_TARGET != HWY_SCALAR
/// fragment::mulNorm of every byte of a by the same byte of b (u32 words seen as bytes): the even
/// and the odd bytes each in 16-bit lanes (a product of levels fits in 16 bits), then joined.
template <class DU>
HWY_INLINE hn::Vec<DU> mulNormBytes(DU du, hn::Vec<DU> a, hn::Vec<DU> b) {
  const hn::Repartition<std::uint16_t, DU> d16;
  using V16 = hn::Vec<decltype(d16)>;
  const V16 low = hn::Set(d16, 0x00ff), half = hn::Set(d16, 0x80);
  const V16 a16 = hn::BitCast(d16, a), b16 = hn::BitCast(d16, b);
  auto norm = [&](V16 t) {
    return hn::ShiftRight<8>(hn::Add(hn::Add(t, hn::ShiftRight<8>(t)), half));
  };
  const V16 even = norm(hn::Mul(hn::And(a16, low), hn::And(b16, low)));
  const V16 odd = norm(hn::Mul(hn::ShiftRight<8>(a16), hn::ShiftRight<8>(b16)));
  return hn::BitCast(du, hn::Or(even, hn::ShiftLeft<8>(odd)));
}

/// Each word's alpha byte in all four of its bytes.
template <class DU>
HWY_INLINE hn::Vec<DU> alphaBytes(hn::Vec<DU> w) {
  const hn::Vec<DU> a = hn::ShiftRight<24>(w);
  const hn::Vec<DU> aa = hn::Or(a, hn::ShiftLeft<8>(a));
  return hn::Or(aa, hn::ShiftLeft<16>(aa));
}

/// fragment::blendFactor of every channel at once, as bytes of words: from the source s, the
/// destination d (and their alpha bytes sa, da) and the constant colour's word c. (255 − x is
/// the byte's complement.)
template <class DU>
HWY_INLINE hn::Vec<DU> blendFactorBytes(DU du, BlendFactor f, hn::Vec<DU> s, hn::Vec<DU> d,
                                        hn::Vec<DU> sa, hn::Vec<DU> da, std::uint32_t c) {
  switch (f) {
    case BlendFactor::Zero:
      return hn::Zero(du);
    case BlendFactor::One:
      return hn::Set(du, 0xffffffffu);
    case BlendFactor::SrcColor:
      return s;
    case BlendFactor::OneMinusSrcColor:
      return hn::Not(s);
    case BlendFactor::DstColor:
      return d;
    case BlendFactor::OneMinusDstColor:
      return hn::Not(d);
    case BlendFactor::SrcAlpha:
      return sa;
    case BlendFactor::OneMinusSrcAlpha:
      return hn::Not(sa);
    case BlendFactor::DstAlpha:
      return da;
    case BlendFactor::OneMinusDstAlpha:
      return hn::Not(da);
    case BlendFactor::ConstantColor:
      return hn::Set(du, c);
    case BlendFactor::OneMinusConstantColor:
      return hn::Set(du, ~c);
    case BlendFactor::ConstantAlpha:
      return hn::Set(du, (c >> 24) * 0x01010101u);
    case BlendFactor::OneMinusConstantAlpha:
      return hn::Set(du, ~((c >> 24) * 0x01010101u));
    case BlendFactor::SrcAlphaSaturate: {
      // min(As, 1 − Ad) for R, G, B (the bytes' minimum), 1 for alpha.
      const hn::Repartition<std::uint8_t, DU> d8;
      const hn::Vec<DU> m =
          hn::BitCast(du, hn::Min(hn::BitCast(d8, sa), hn::BitCast(d8, hn::Not(da))));
      return hn::Or(hn::And(m, hn::Set(du, 0x00ffffffu)), hn::Set(du, 0xff000000u));
    }
  }
  return hn::Zero(du);
}

/// A term of the blend: x times its factor, the product skipped for the factors 0 and 1.
template <class DU>
HWY_INLINE hn::Vec<DU> blendTerm(DU du, BlendFactor f, hn::Vec<DU> x, hn::Vec<DU> s, hn::Vec<DU> d,
                                 hn::Vec<DU> sa, hn::Vec<DU> da, std::uint32_t c) {
  if (f == BlendFactor::Zero) return hn::Zero(du);
  if (f == BlendFactor::One) return x;
  return mulNormBytes(du, x, blendFactorBytes(du, f, s, d, sa, da, c));
}

#endif  // HWY_TARGET != HWY_SCALAR

/// The words of src blended over dst (RGBA8 words, little-endian) as fragment::blendLevels:
/// byte-wise, with saturating byte additions and subtractions.
template <class DU>
HWY_INLINE hn::Vec<DU> blendWords(DU du, const BlendState& b, hn::Vec<DU> src, hn::Vec<DU> dst) {
#if HWY_TARGET == HWY_SCALAR
  // One lane (no byte vectors on this target): the scalar rule itself.
  const std::uint32_t sw = hn::GetLane(src), dw = hn::GetLane(dst);
  std::uint8_t sb[4], db[4], out[4];
  for (int k = 0; k < 4; ++k) {
    sb[k] = std::uint8_t(sw >> (8 * k));
    db[k] = std::uint8_t(dw >> (8 * k));
  }
  fragment::blendLevels(b, sb, db, out);
  return hn::Set(du, std::uint32_t(out[0]) | std::uint32_t(out[1]) << 8 |
                         std::uint32_t(out[2]) << 16 | std::uint32_t(out[3]) << 24);
#else
  const hn::Repartition<std::uint8_t, DU> d8;
  const auto s8 = hn::BitCast(d8, src), d8v = hn::BitCast(d8, dst);
  switch (b.equation) {
    case BlendEquation::Min:
      return hn::BitCast(du, hn::Min(s8, d8v));
    case BlendEquation::Max:
      return hn::BitCast(du, hn::Max(s8, d8v));
    default:
      break;
  }
  const std::uint32_t c = std::uint32_t(b.color[0]) | std::uint32_t(b.color[1]) << 8 |
                          std::uint32_t(b.color[2]) << 16 | std::uint32_t(b.color[3]) << 24;
  const hn::Vec<DU> sa = alphaBytes<DU>(src), da = alphaBytes<DU>(dst);
  const auto ts = hn::BitCast(d8, blendTerm(du, b.src, src, src, dst, sa, da, c));
  const auto td = hn::BitCast(d8, blendTerm(du, b.dst, dst, src, dst, sa, da, c));
  switch (b.equation) {
    case BlendEquation::Subtract:
      return hn::BitCast(du, hn::SaturatedSub(ts, td));
    case BlendEquation::ReverseSubtract:
      return hn::BitCast(du, hn::SaturatedSub(td, ts));
    default:
      return hn::BitCast(du, hn::SaturatedAdd(ts, td));
  }
#endif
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
