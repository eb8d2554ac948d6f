// Shared by gpu_test's files: one headless context per API for the whole test binary, and the
// GPU-vs-CPU image verdict. Without a context a test is skipped with the reason, unless
// LIGHTLAB_REQUIRE_GPU=1 (CI) makes that a failure.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lightlab/gpu/context.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"

namespace lightlab::gpu::testing {

inline bool requireGpu() {
  const char* v = std::getenv("LIGHTLAB_REQUIRE_GPU");
  return v != nullptr && std::strcmp(v, "") != 0 && std::strcmp(v, "0") != 0;
}

/// The process's context of `api`, made once (never destroyed: it outlives every test), or null
/// with the reason in *whyNot.
inline HeadlessContext* sharedContext(ContextApi api, std::string* whyNot) {
  struct Slot {
    HeadlessContext* context = nullptr;
    std::string why;
    bool tried = false;
  };
  static Slot slots[2];
  Slot& slot = slots[api == ContextApi::OpenGLES30 ? 1 : 0];
  if (!slot.tried) {
    slot.tried = true;
    slot.context = HeadlessContext::create(&slot.why, api).release();
  }
  *whyNot = slot.why;
  return slot.context;
}

}  // namespace lightlab::gpu::testing

/// Makes the shared context of `api` current, or skips the test (fails it under
/// LIGHTLAB_REQUIRE_GPU=1) saying why there is none.
#define LIGHTLAB_GPU_CONTEXT(api)                                      \
  do {                                                                 \
    std::string whyNoContext;                                          \
    ::lightlab::gpu::HeadlessContext* gpuContext =                     \
        ::lightlab::gpu::testing::sharedContext(api, &whyNoContext);   \
    if (gpuContext == nullptr) {                                       \
      if (::lightlab::gpu::testing::requireGpu()) {                    \
        FAIL() << "LIGHTLAB_REQUIRE_GPU is set and " << whyNoContext;  \
      }                                                                \
      GTEST_SKIP() << whyNoContext;                                    \
    }                                                                  \
    ASSERT_TRUE(gpuContext->makeCurrent()) << "eglMakeCurrent failed"; \
  } while (false)

namespace lightlab::gpu::testing {

/// Image verdict like the Mesa tests': coverage from alpha (clear alpha 0, material alpha 1)
/// differing on at most `maxCoverageDiffs` pixels; on pixels both cover, every channel within
/// `maxError` and at least `minExact` of them exactly equal. Prints the measured numbers; with
/// LIGHTLAB_GPU_IMAGES=<dir> writes both pictures and the amplified difference there.
inline void expectImagesMatch(const std::string& name, const Image& gpu, const Image& cpu,
                              long maxCoverageDiffs, int maxError, double minExact) {
  ASSERT_EQ(gpu.width(), cpu.width());
  ASSERT_EQ(gpu.height(), cpu.height());
  long covered = 0, coverageDiffers = 0;
  std::vector<bool> both(std::size_t(gpu.width()) * std::size_t(gpu.height()));
  for (int y = 0; y < gpu.height(); ++y) {
    for (int x = 0; x < gpu.width(); ++x) {
      const bool a = gpu.at(x, y).a != 0, b = cpu.at(x, y).a != 0;
      covered += a || b;
      coverageDiffers += a != b;
      both[std::size_t(y * gpu.width() + x)] = a && b;
    }
  }
  const ImageDiff d = compareImages(gpu, cpu, maxError, both);
  if (const char* dir = std::getenv("LIGHTLAB_GPU_IMAGES")) {
    writePng(gpu, fmt::format("{}/{}_gpu.png", dir, name));
    writePng(cpu, fmt::format("{}/{}_cpu.png", dir, name));
    writePng(diffImage(gpu, cpu), fmt::format("{}/{}_diff.png", dir, name));
  }
  std::printf("%-40s covered %6ld, coverage differs %3ld, max error %d, %.3f%% exact\n",
              name.c_str(), covered, coverageDiffers, d.maxError, 100.0 * d.fractionExact);
  EXPECT_LE(coverageDiffers, maxCoverageDiffs) << coverageDiffers << " of " << covered;
  EXPECT_GT(covered, 0) << "nothing drawn";
  EXPECT_LE(d.maxError, maxError) << describe(d);
  EXPECT_GE(d.fractionExact, minExact) << describe(d);
}

}  // namespace lightlab::gpu::testing
