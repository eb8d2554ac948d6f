// The verdict every Mesa image test applies to lightlab's picture against Mesa's.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"

namespace lightlab::testing {

/// The image test's verdict: coverage from the alpha channel (clear alpha 0, every material
/// alpha 1) identical up to 0.01% of covered pixels; on pixels both cover, every channel within
/// `maxError` and at least `minExact` of them exactly equal. With LIGHTLAB_MESA_IMAGES=<dir>,
/// writes both pictures and the amplified difference there.
inline void expectImagesMatch(const std::string& name, const Image& ours, const Image& mesa,
                              int maxError, double minExact) {
  long covered = 0, coverageDiffers = 0;
  std::vector<bool> both(std::size_t(ours.width()) * std::size_t(ours.height()));
  for (int y = 0; y < ours.height(); ++y) {
    for (int x = 0; x < ours.width(); ++x) {
      const bool a = ours.at(x, y).a != 0, b = mesa.at(x, y).a != 0;
      covered += a || b;
      coverageDiffers += a != b;
      both[std::size_t(y * ours.width() + x)] = a && b;
    }
  }
  const ImageDiff d = compareImages(ours, mesa, maxError, both);
  if (const char* dir = std::getenv("LIGHTLAB_MESA_IMAGES")) {
    writePng(ours, fmt::format("{}/{}_lightlab.png", dir, name));
    writePng(mesa, fmt::format("{}/{}_mesa.png", dir, name));
    writePng(diffImage(ours, mesa), fmt::format("{}/{}_diff.png", dir, name));
  }
  std::printf("%-34s covered %6ld, coverage differs %3ld, %s\n", name.c_str(), covered,
              coverageDiffers, describe(d).c_str());
  EXPECT_LE(coverageDiffers * 10000, covered) << coverageDiffers << " of " << covered;
  EXPECT_LE(d.maxError, maxError) << describe(d);
  EXPECT_GE(d.fractionExact, minExact) << describe(d);
}

}  // namespace lightlab::testing
