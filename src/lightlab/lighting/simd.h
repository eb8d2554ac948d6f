// The SIMD targets lightlab's kernels (lighting/shade.cpp, raster/span.cpp) are compiled for, the
// one chosen at run time, and a way to force one (tests check that every target gives the same
// bits; the benchmark prints which one ran).
// Private to lighting/, raster/ and trace/, whose kernels it selects (not installed).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

// Forces a kernel's lambda inline under GCC, which leaves some out of line (the per-light step of
// the lighting kernel, the span kernel's row and group bodies): called, their state went through
// memory at every call. Clang's sanitizer (fuzzing) build takes minutes with such bodies forced
// inline, and its speed does not matter, so it decides alone.
#if defined(__clang__)
#define LIGHTLAB_KERNEL_INLINE
#else
#define LIGHTLAB_KERNEL_INLINE __attribute__((always_inline))
#endif

namespace lightlab::simd {

/// Highway target bits (HWY_AVX3, HWY_AVX2, HWY_SCALAR, ...) that were compiled and that this
/// CPU runs, best first.
std::vector<std::int64_t> targets();

/// Its name as Highway spells it ("AVX3", "AVX2", "SCALAR").
std::string targetName(std::int64_t target);

/// The target the kernels dispatch to now.
std::int64_t chosenTarget();

/// Until the guard goes out of scope, the kernels run `target` (one of targets()).
class ForceTarget {
 public:
  explicit ForceTarget(std::int64_t target);
  ~ForceTarget();
  ForceTarget(const ForceTarget&) = delete;
  ForceTarget& operator=(const ForceTarget&) = delete;
};

}  // namespace lightlab::simd
