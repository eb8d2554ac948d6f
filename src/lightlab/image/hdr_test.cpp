// Linear pictures: the tone map's values against the sRGB definition, .pfm and .exr round trips
// bit for bit (and .pfm's layout byte by byte, as the format defines it), bad files refused with
// the path and the reason, and the differences used to measure renderers.
#include "lightlab/image/hdr.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(ToneMap, LinearIsOpenGLsRoundingAndExposureComesBeforeTheClamp) {
  const ToneMap linear;
  EXPECT_EQ(toneMapValue(0.0f, linear), 0);
  EXPECT_EQ(toneMapValue(0.5f, linear), 128);  // 127.5 rounds up
  EXPECT_EQ(toneMapValue(100.0f / 255.0f, linear), 100);
  EXPECT_EQ(toneMapValue(1.0f, linear), 255);
  EXPECT_EQ(toneMapValue(50.0f, linear), 255);
  EXPECT_EQ(toneMapValue(-1.0f, linear), 0);
  EXPECT_EQ(toneMapValue(std::numeric_limits<float>::quiet_NaN(), linear), 0);
  const ToneMap twice{2.0f, ToneTransfer::Linear};
  EXPECT_EQ(toneMapValue(0.25f, twice), 128);
  EXPECT_EQ(toneMapValue(0.75f, twice), 255);
}

TEST(ToneMap, SrgbFollowsIec61966) {
  const ToneMap srgb{1.0f, ToneTransfer::Srgb};
  // The linear segment below 0.0031308, the power segment above it.
  EXPECT_EQ(toneMapValue(0.002f, srgb), std::lround(12.92 * 0.002 * 255.0));
  for (double v : {0.01, 0.18, 0.5, 0.9}) {
    const double e = 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    EXPECT_EQ(toneMapValue(float(v), srgb), std::lround(e * 255.0)) << v;
  }
  EXPECT_EQ(toneMapValue(0.18f, srgb), 118);  // middle grey
  EXPECT_EQ(toneMapValue(0.5f, srgb), 188);
}

TEST(ToneMap, InPlaceIsALookupOnTheClampedBytesAndKeepsAlpha) {
  Image img(2, 1, {128, 0, 255, 77});
  Image same = img;
  toneMapInPlace(same, ToneMap{});
  EXPECT_EQ(same, img);
  toneMapInPlace(img, ToneMap{1.0f, ToneTransfer::Srgb});
  EXPECT_EQ(img.at(1, 0),
            (glm::u8vec4{toneMapValue(128.0f / 255.0f, {1.0f, ToneTransfer::Srgb}), 0, 255, 77}));
  HdrImage h(1, 1, {0.5f, 2.0f, 0.0f});
  EXPECT_EQ(toneMap(h, {}).at(0, 0), (glm::u8vec4{128, 255, 0, 255}));
}

class HdrFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lightlab_hdr_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static HdrImage pattern() {
    HdrImage img(5, 3);
    for (int y = 0; y < 3; ++y) {
      for (int x = 0; x < 5; ++x) {
        img.at(x, y) = {float(x) * 0.1f + 1e-7f, float(y) * 123.456f, float(x - y) * 3.5e4f};
      }
    }
    img.at(4, 2).r = std::numeric_limits<float>::infinity();
    return img;
  }
  static std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void write(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
  }
  fs::path dir_;
};

TEST_F(HdrFiles, PfmAndExrRoundTripBitForBit) {
  const HdrImage img = pattern();
  for (const char* name : {"a.pfm", "b.EXR"}) {
    writeHdrImage(img, dir_ / name);
    EXPECT_EQ(readHdrImage(dir_ / name), img) << name;
  }
}

TEST_F(HdrFiles, PfmIsLittleEndianRgbWithTheBottomRowFirst) {
  HdrImage img(2, 2);
  img.at(0, 1) = {1.0f, 2.0f, 3.0f};  // bottom left: the first pixel in the file
  writeHdrImage(img, dir_ / "x.pfm");
  const std::string bytes = bytesOf(dir_ / "x.pfm");
  const std::string head = "PF\n2 2\n-1.0\n";
  ASSERT_EQ(bytes.size(), head.size() + 4 * 3 * 4);
  EXPECT_EQ(bytes.substr(0, head.size()), head);
  float first[3];
  std::memcpy(first, bytes.data() + head.size(), sizeof first);
  EXPECT_EQ(first[0], 1.0f);
  EXPECT_EQ(first[1], 2.0f);
  EXPECT_EQ(first[2], 3.0f);
}

TEST_F(HdrFiles, ReadsGreyscaleAndBigEndianPfm) {
  std::string bytes = "Pf\n1 1\n1.0\n";
  const float v = 0.25f;
  unsigned char b[4];
  std::memcpy(b, &v, 4);
  bytes += std::string{char(b[3]), char(b[2]), char(b[1]), char(b[0])};  // big-endian
  write(dir_ / "g.pfm", bytes);
  EXPECT_EQ(readHdrImage(dir_ / "g.pfm").at(0, 0), glm::vec3(0.25f));
}

TEST_F(HdrFiles, BadFilesAreRefusedWithThePathAndTheReason) {
  const auto refused = [&](const std::string& name, const std::string& bytes,
                           const std::string& why) {
    write(dir_ / name, bytes);
    try {
      readHdrImage(dir_ / name);
      ADD_FAILURE() << name << " was read";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr(name)) << name;
      EXPECT_THAT(e.what(), HasSubstr(why)) << name;
    }
  };
  refused("magic.pfm", "P6\n1 1\n255\n...", "not a PFM file");
  refused("header.pfm", "PF\n1 x\n-1\n", "header");
  refused("size.pfm", "PF\n0 5\n-1\n", "outside [1, 16384]");
  refused("huge.pfm", "PF\n99999999999 1\n-1\n", "outside [1, 16384]");
  refused("scale.pfm", "PF\n1 1\n0\n", "scale");
  refused("short.pfm", "PF\n2 2\n-1.0\n" + std::string(20, '\0'), "needs 48");
  refused("junk.exr", "this is not OpenEXR", "junk.exr");
  EXPECT_THROW(readHdrImage(dir_ / "missing.pfm"), std::runtime_error);
  EXPECT_THROW(writeHdrImage(pattern(), dir_ / "x.png"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST(HdrDifference, RmseAndTheLargestBlockError) {
  HdrImage ref(16, 16, glm::vec3(1.0f));
  HdrImage img = ref;
  EXPECT_EQ(compareHdr(img, ref).rmse, 0.0);
  EXPECT_EQ(compareHdr(img, ref).largestBlockError, 0.0);
  // Noise that averages out within blocks: +-0.5 alternating gives rmse 0.5, block error 0.
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) img.at(x, y) += glm::vec3((x + y) % 2 ? 0.5f : -0.5f);
  }
  HdrDifference d = compareHdr(img, ref, 8);
  EXPECT_NEAR(d.rmse, 0.5, 1e-12);
  EXPECT_NEAR(d.relativeRmse(), 0.5, 1e-12);
  EXPECT_NEAR(d.largestBlockError, 0.0, 1e-12);
  // A bias in one block shows there.
  for (int y = 8; y < 16; ++y) {
    for (int x = 0; x < 8; ++x) img.at(x, y).g += 0.25f;
  }
  d = compareHdr(img, ref, 8);
  EXPECT_NEAR(d.largestBlockError, 0.25, 1e-6);
  EXPECT_EQ(d.blockX, 0);
  EXPECT_EQ(d.blockY, 8);
  EXPECT_THROW(compareHdr(HdrImage(2, 2), ref), std::invalid_argument);
}

}  // namespace
}  // namespace lightlab
