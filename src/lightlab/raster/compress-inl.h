// Compress-stores of 32-bit lanes (the lanes a mask selects, packed to the front) for Highway
// kernels, included inside their per-target code (a Highway -inl header: include it after
// <hwy/highway.h>, outside any namespace, in each target's pass).
//
// Why not hn::CompressStore: Highway 1.0.3 (Debian 12) keeps its 4- and 8-lane index tables in
// non-static constexpr arrays, and GCC 12 copies the 1 KiB table onto the stack at every call
// (`rep movsq`; docs/performance.md has its cost). Here the table is a static constant,
// and one mask's indices serve any number of stores (the per-pixel sink compresses up to 13
// attributes by one mask). Where a target has its own compress instruction (AVX-512) or its
// vectors are of another width, hn::CompressStore is used.
// Private to raster/ (not installed).

// Once for all targets: the tables.
#ifndef LIGHTLAB_RASTER_COMPRESS_TABLES_H_
#define LIGHTLAB_RASTER_COMPRESS_TABLES_H_

#include <array>
#include <cstddef>
#include <cstdint>

namespace lightlab::raster::detail {

/// For each mask of `lanes` ≤ 8 bits, the lanes it selects in ascending order, then the others:
/// lane k's source in bits 4k..4k+3.
template <int lanes>
constexpr std::array<std::uint32_t, (1u << lanes)> makeCompressTable() {
  std::array<std::uint32_t, (1u << lanes)> table{};
  for (std::uint32_t m = 0; m < (1u << lanes); ++m) {
    std::uint32_t packed = 0;
    int at = 0;
    for (int pass = 0; pass < 2; ++pass) {
      for (int lane = 0; lane < lanes; ++lane) {
        const bool selected = ((m >> lane) & 1u) != 0;
        if (selected == (pass == 0)) packed |= std::uint32_t(lane) << (4 * at++);
      }
    }
    table[m] = packed;
  }
  return table;
}

inline constexpr std::array<std::uint32_t, 256> kCompress8 = makeCompressTable<8>();
inline constexpr std::array<std::uint32_t, 16> kCompress4 = makeCompressTable<4>();
static_assert(kCompress8[0b00000101] == 0x76543120u && kCompress8[0] == 0x76543210u &&
              kCompress8[0b10000000] == 0x65432107u && kCompress4[0b1010] == 0x2031u);

}  // namespace lightlab::raster::detail

#endif  // LIGHTLAB_RASTER_COMPRESS_TABLES_H_

// Per target.
#if defined(LIGHTLAB_RASTER_COMPRESS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_RASTER_COMPRESS_INL_H_
#undef LIGHTLAB_RASTER_COMPRESS_INL_H_
#else
#define LIGHTLAB_RASTER_COMPRESS_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {

/// The lanes of one mask over 32-bit lanes (tag D), packed: store(dt, v, out) writes v's
/// selected lanes to out[0, count()) in lane order, for any 32-bit lane type of the same lane
/// count. Like hn::CompressStore it may write all the vector's lanes (out needs that room).
template <class D>
class CompressLanes {
  static_assert(sizeof(hwy::HWY_NAMESPACE::TFromD<D>) == 4, "32-bit lanes only");
  static constexpr std::size_t kLanes = hwy::HWY_NAMESPACE::MaxLanes(D());
  static constexpr bool kTable = HWY_TARGET != HWY_SCALAR && (kLanes == 4 || kLanes == 8);
  using DU = hwy::HWY_NAMESPACE::RebindToUnsigned<D>;

 public:
  CompressLanes(D d, hwy::HWY_NAMESPACE::Mask<D> mask) : mask_(mask) {
    namespace hn = hwy::HWY_NAMESPACE;
    count_ = hn::CountTrue(d, mask);
    if constexpr (kTable) {
      const DU du;
      std::uint8_t bits[8] = {};
      hn::StoreMaskBits(d, mask, bits);
      const std::uint32_t packed = kLanes == 8 ? kCompress8[bits[0]] : kCompress4[bits[0] & 15u];
      const auto shifts = hn::ShiftLeft<2>(hn::Iota(du, 0));
      indices_ = hn::And(hn::Set(du, packed) >> shifts, hn::Set(du, 15u));
    }
  }
  std::size_t count() const { return count_; }

  template <class DT>
  void store(DT dt, hwy::HWY_NAMESPACE::Vec<DT> v, hwy::HWY_NAMESPACE::TFromD<DT>* out) const {
    namespace hn = hwy::HWY_NAMESPACE;
    static_assert(hn::MaxLanes(DT()) == kLanes && sizeof(hn::TFromD<DT>) == 4);
    if constexpr (kTable) {
      hn::StoreU(hn::TableLookupLanes(v, hn::IndicesFromVec(dt, indices_)), dt, out);
    } else {
      hn::CompressStore(v, hn::RebindMask(dt, mask_), dt, out);
    }
  }

 private:
  hwy::HWY_NAMESPACE::Mask<D> mask_;
  hwy::HWY_NAMESPACE::Vec<DU> indices_{};
  std::size_t count_ = 0;
};

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_RASTER_COMPRESS_INL_H_
