// PNG: round trips, atomic replacement, failures that leave nothing behind, error messages.
#include "lightlab/image/png.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <stb_image_write.h>

#include "lightlab/image/diff.h"

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Every channel of every texel different, alpha included (so a dropped or premultiplied alpha
// shows).
Image testPattern(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at(x, y) = glm::u8vec4(x * 7 + y, y * 13 + x, (x ^ y) * 5, 255 - (x * 3 + y * 11));
    }
  }
  return image;
}

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  return names;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

template <typename F>
std::string runtimeError(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

void appendTo(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

class Png : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           fmt::format("lightlab-png-test-{}-{}", ::getpid(), info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

TEST_F(Png, EncodingStartsWithThePngSignature) {
  const std::vector<unsigned char> png = encodePng(Image(2, 2));
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png[0], 0x89);
  EXPECT_EQ(png[1], 'P');
  EXPECT_EQ(png[2], 'N');
  EXPECT_EQ(png[3], 'G');
}

TEST_F(Png, RoundTripKeepsEveryChannelIncludingAlpha) {
  const Image image = testPattern(17, 9);  // odd sizes: no row padding assumptions
  const fs::path path = dir_ / "pattern.png";
  writePng(image, path);
  const Image back = readPng(path);
  EXPECT_TRUE(back == image) << describe(compareImages(back, image, 0));
  EXPECT_EQ(filesIn(dir_), std::vector<std::string>{"pattern.png"});  // no temporary left
}

TEST_F(Png, WritesToARelativePath) {
  const fs::path old = fs::current_path();
  fs::current_path(dir_);
  const Image image = testPattern(3, 3);
  writePng(image, "relative.png");
  fs::current_path(old);
  EXPECT_TRUE(readPng(dir_ / "relative.png") == image);
}

TEST_F(Png, ReplacesAnExistingFileCompletely) {
  const fs::path path = dir_ / "out.png";
  // Much longer than the new PNG: a write in place without truncation would leave a tail.
  writeText(path, std::string(1 << 16, 'x'));
  const Image image = testPattern(4, 4);
  writePng(image, path);
  EXPECT_EQ(fs::file_size(path), encodePng(image).size());
  EXPECT_TRUE(readPng(path) == image);
  EXPECT_EQ(filesIn(dir_), std::vector<std::string>{"out.png"});
}

TEST_F(Png, MissingDirectoryThrowsAndCreatesNothing) {
  const fs::path path = dir_ / "no-such-dir" / "out.png";
  const std::string message = runtimeError([&] { writePng(Image(2, 2), path); });
  EXPECT_THAT(message, HasSubstr(path.string()));
  EXPECT_THAT(message, HasSubstr("No such file or directory"));
  EXPECT_FALSE(fs::exists(dir_ / "no-such-dir"));
  EXPECT_TRUE(filesIn(dir_).empty());
}

TEST_F(Png, ADirectoryInTheWayIsRefusedAndKept) {
  // Refused before anything is written: no temporary, the directory and its files untouched.
  const fs::path path = dir_ / "taken.png";
  fs::create_directory(path);
  writeText(path / "keep", "kept");
  const std::string message = runtimeError([&] { writePng(Image(2, 2), path); });
  EXPECT_THAT(message, HasSubstr(path.string()));
  EXPECT_THAT(message, HasSubstr("is a directory"));
  EXPECT_EQ(filesIn(dir_), std::vector<std::string>{"taken.png"});
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(filesIn(path), std::vector<std::string>{"keep"});
}

TEST_F(Png, ReadingAMissingFileNamesThePath) {
  const fs::path path = dir_ / "missing.png";
  const std::string message = runtimeError([&] { readPng(path); });
  EXPECT_THAT(message, HasSubstr(path.string()));
  EXPECT_THAT(message, HasSubstr("No such file or directory"));
}

TEST_F(Png, ReadingANonPngNamesThePath) {
  const fs::path path = dir_ / "text.png";
  writeText(path, "this is not a PNG file\n");
  const std::string message = runtimeError([&] { readPng(path); });
  EXPECT_THAT(message, HasSubstr(path.string()));
  EXPECT_THAT(message, HasSubstr("not a PNG"));

  const fs::path empty = dir_ / "empty.png";
  writeText(empty, "");
  EXPECT_THAT(runtimeError([&] { readPng(empty); }), HasSubstr(empty.string()));
}

TEST_F(Png, ReadingATruncatedPngGivesStbsReason) {
  const fs::path path = dir_ / "truncated.png";
  const std::vector<unsigned char> png = encodePng(testPattern(8, 8));
  writeText(path, std::string(png.begin(), png.begin() + 20));  // signature + part of IHDR
  const std::string message = runtimeError([&] { readPng(path); });
  EXPECT_THAT(message, HasSubstr(path.string()));
  EXPECT_THAT(message, HasSubstr("cannot decode"));
}

TEST_F(Png, ReadingADirectoryThrows) {
  EXPECT_THAT(runtimeError([&] { readPng(dir_); }), HasSubstr(dir_.string()));
}

TEST_F(Png, GreyAndRgbPngsComeBackAsRgba8) {
  // Grey 2×1: (10, 200) → (g, g, g, 255).
  const unsigned char grey[2] = {10, 200};
  std::vector<unsigned char> bytes;
  ASSERT_NE(stbi_write_png_to_func(appendTo, &bytes, 2, 1, 1, grey, 2), 0);
  const fs::path greyPath = dir_ / "grey.png";
  writeText(greyPath, std::string(bytes.begin(), bytes.end()));
  const Image g = readPng(greyPath);
  ASSERT_EQ(g.width(), 2);
  ASSERT_EQ(g.height(), 1);
  EXPECT_EQ(g.at(0, 0), glm::u8vec4(10, 10, 10, 255));
  EXPECT_EQ(g.at(1, 0), glm::u8vec4(200, 200, 200, 255));

  // RGB 1×2, top row first.
  const unsigned char rgb[6] = {1, 2, 3, 4, 5, 6};
  bytes.clear();
  ASSERT_NE(stbi_write_png_to_func(appendTo, &bytes, 1, 2, 3, rgb, 3), 0);
  const fs::path rgbPath = dir_ / "rgb.png";
  writeText(rgbPath, std::string(bytes.begin(), bytes.end()));
  const Image c = readPng(rgbPath);
  ASSERT_EQ(c.width(), 1);
  ASSERT_EQ(c.height(), 2);
  EXPECT_EQ(c.at(0, 0), glm::u8vec4(1, 2, 3, 255));
  EXPECT_EQ(c.at(0, 1), glm::u8vec4(4, 5, 6, 255));
}

}  // namespace
}  // namespace lightlab
