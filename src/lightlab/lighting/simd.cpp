#include "lightlab/lighting/simd.h"

#include <hwy/highway.h>
#include <hwy/targets.h>

namespace lightlab::simd {

std::vector<std::int64_t> targets() {
  // HWY_TARGETS is what this translation unit (and, with the same definitions, every kernel)
  // was compiled for.
  return hwy::SupportedAndGeneratedTargets();
}

std::string targetName(std::int64_t target) {
  return hwy::TargetName(target);
}

std::int64_t chosenTarget() {
  const std::vector<std::int64_t> t = targets();
  return t.empty() ? HWY_STATIC_TARGET : t.front();
}

ForceTarget::ForceTarget(std::int64_t target) {
  hwy::SetSupportedTargetsForTest(target);
}

ForceTarget::~ForceTarget() {
  hwy::SetSupportedTargetsForTest(0);  // back to what the CPU supports
}

}  // namespace lightlab::simd
