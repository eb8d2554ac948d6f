// compareImages, diffImage and describe on images whose metrics are worked out by hand.
#include "lightlab/image/diff.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace lightlab {
namespace {

using ::testing::HasSubstr;

const glm::u8vec4 kGrey(100, 100, 100, 255);

TEST(CompareImages, IdenticalImages) {
  const Image a(4, 4, kGrey);
  const ImageDiff d = compareImages(a, a);
  EXPECT_EQ(d.width, 4);
  EXPECT_EQ(d.height, 4);
  EXPECT_EQ(d.comparedPixels, 16);
  EXPECT_EQ(d.maxError, 0);
  EXPECT_EQ(d.psnr, std::numeric_limits<double>::infinity());
  EXPECT_EQ(d.differingPixels, 0);
  EXPECT_EQ(d.pixelsOverTolerance, 0);
  EXPECT_EQ(d.exactPixels, 16);
  EXPECT_EQ(d.fractionExact, 1.0);
  EXPECT_EQ(d.worstPixel, glm::ivec2(0, 0));
  EXPECT_TRUE(d.withinTolerance());
}

TEST(CompareImages, OnePixelOffByThreeInOneChannel) {
  const Image a(4, 4, kGrey);
  Image b = a;
  b.at(1, 2).g = 103;
  const ImageDiff d = compareImages(a, b);
  EXPECT_EQ(d.maxError, 3);
  EXPECT_EQ(d.differingPixels, 1);
  EXPECT_EQ(d.pixelsOverTolerance, 1);  // 3 > the default tolerance 1
  EXPECT_EQ(d.exactPixels, 15);
  EXPECT_DOUBLE_EQ(d.fractionExact, 15.0 / 16.0);
  EXPECT_EQ(d.worstPixel, glm::ivec2(1, 2));
  // MSE over 16 pixels × 3 channels, one squared error of 9.
  const double mse = 9.0 / (16.0 * 3.0);
  EXPECT_DOUBLE_EQ(d.psnr, 10.0 * std::log10(255.0 * 255.0 / mse));
  EXPECT_NEAR(d.psnr, 55.40, 0.01);
  // Symmetric.
  const ImageDiff r = compareImages(b, a);
  EXPECT_EQ(r.maxError, d.maxError);
  EXPECT_EQ(r.psnr, d.psnr);
}

TEST(CompareImages, AlphaCountsForErrorsButNotForPsnr) {
  const Image a(2, 2, kGrey);
  Image b = a;
  b.at(0, 1).a = 0;
  const ImageDiff d = compareImages(a, b);
  EXPECT_EQ(d.maxError, 255);
  EXPECT_EQ(d.differingPixels, 1);
  EXPECT_EQ(d.pixelsOverTolerance, 1);
  EXPECT_EQ(d.worstPixel, glm::ivec2(0, 1));
  EXPECT_EQ(d.psnr, std::numeric_limits<double>::infinity());
}

TEST(CompareImages, ToleranceCountsOnlyLargerErrors) {
  // Row 0 of a 4×1 image: errors 0, 1, 2, 5 (the largest channel error of each pixel).
  const Image a(4, 1, kGrey);
  Image b = a;
  b.at(1, 0).r = 101;
  b.at(2, 0).b = 98;
  b.at(3, 0) = glm::u8vec4(105, 97, 100, 254);
  const ImageDiff d0 = compareImages(a, b, 0);
  EXPECT_EQ(d0.differingPixels, 3);
  EXPECT_EQ(d0.pixelsOverTolerance, 3);
  EXPECT_EQ(compareImages(a, b, 1).pixelsOverTolerance, 2);
  EXPECT_EQ(compareImages(a, b, 2).pixelsOverTolerance, 1);
  EXPECT_EQ(compareImages(a, b, 5).pixelsOverTolerance, 0);
  EXPECT_TRUE(compareImages(a, b, 5).withinTolerance());
  EXPECT_EQ(d0.maxError, 5);
  EXPECT_EQ(d0.worstPixel, glm::ivec2(3, 0));
  // Squared RGB errors: 1 + 4 + (25 + 9 + 0) = 39 over 4·3 channels.
  EXPECT_DOUBLE_EQ(d0.psnr, 10.0 * std::log10(255.0 * 255.0 / (39.0 / 12.0)));
  EXPECT_DOUBLE_EQ(d0.fractionExact, 0.25);
}

TEST(CompareImages, WorstPixelIsTheFirstInRowMajorOrder) {
  const Image a(3, 3, kGrey);
  Image b = a;
  b.at(2, 2).r = 110;
  b.at(1, 1).r = 95;  // a smaller error earlier in the scan
  b.at(0, 2).r = 110;
  EXPECT_EQ(compareImages(a, b).worstPixel, glm::ivec2(0, 2));
}

TEST(CompareImages, MaskedComparesOnlyCoveredPixels) {
  const Image a(2, 2, kGrey);
  Image b = a;
  b.at(1, 0).r = 200;  // not covered
  b.at(0, 1).r = 102;  // covered
  const std::vector<bool> mask = {true, false, true, false};
  const ImageDiff d = compareImages(a, b, 1, mask);
  EXPECT_EQ(d.comparedPixels, 2);
  EXPECT_EQ(d.maxError, 2);
  EXPECT_EQ(d.worstPixel, glm::ivec2(0, 1));
  EXPECT_EQ(d.differingPixels, 1);
  EXPECT_EQ(d.pixelsOverTolerance, 1);
  EXPECT_DOUBLE_EQ(d.fractionExact, 0.5);
  EXPECT_DOUBLE_EQ(d.psnr, 10.0 * std::log10(255.0 * 255.0 / (4.0 / 6.0)));

  const ImageDiff none = compareImages(a, b, 1, std::vector<bool>(4, false));
  EXPECT_EQ(none.comparedPixels, 0);
  EXPECT_EQ(none.maxError, 0);
  EXPECT_EQ(none.psnr, std::numeric_limits<double>::infinity());
  EXPECT_EQ(none.fractionExact, 1.0);
  EXPECT_EQ(none.worstPixel, glm::ivec2(-1, -1));
}

TEST(CompareImages, RejectsMismatchedSizesMasksAndTolerances) {
  const Image a(4, 4);
  EXPECT_THROW(compareImages(a, Image(4, 3)), std::invalid_argument);
  EXPECT_THROW(compareImages(a, Image(3, 4)), std::invalid_argument);
  try {
    compareImages(a, Image(16, 1));
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("4x4 vs 16x1"));
  }
  EXPECT_THROW(compareImages(a, a, 1, std::vector<bool>(15, true)), std::invalid_argument);
  EXPECT_THROW(compareImages(a, a, -1), std::invalid_argument);
  EXPECT_THROW(compareImages(a, a, 256), std::invalid_argument);
}

TEST(DiffImage, AmplifiesAndClampsWithOpaqueAlpha) {
  const Image a(2, 1, glm::u8vec4(100, 100, 100, 100));
  Image b = a;
  b.at(0, 0) = glm::u8vec4(103, 98, 100, 0);
  b.at(1, 0) = glm::u8vec4(0, 100, 120, 100);
  const Image d = diffImage(a, b);
  EXPECT_EQ(d.at(0, 0), glm::u8vec4(48, 32, 0, 255));
  EXPECT_EQ(d.at(1, 0), glm::u8vec4(255, 0, 255, 255));  // 100·16 and 20·16 clamp to 255
  EXPECT_EQ(diffImage(a, b, 1).at(1, 0), glm::u8vec4(100, 0, 20, 255));
  EXPECT_EQ(diffImage(a, b, 1 << 30).at(0, 0), glm::u8vec4(255, 255, 0, 255));
  EXPECT_THROW(diffImage(a, Image(1, 2)), std::invalid_argument);
  EXPECT_THROW(diffImage(a, b, -1), std::invalid_argument);
}

TEST(Describe, SummarisesOnOneLine) {
  const Image a(4, 4, kGrey);
  Image b = a;
  b.at(1, 2).g = 103;
  const std::string s = describe(compareImages(a, b));
  EXPECT_EQ(s,
            "4x4: max error 3 at (1, 2), PSNR 55.40 dB, 6.25% (1 of 16) over tolerance 1, "
            "93.75% exact (15 of 16)");
  EXPECT_THAT(describe(compareImages(a, a)), HasSubstr("PSNR inf"));
}

}  // namespace
}  // namespace lightlab
