// End-to-end tests of hostile and mistaken input files: the real binary on files written here
// (deep nesting, devices, huge counts, numbers out of range, models that reach outside their
// directory), checking that each fails at once, with exit status 2 and a message that names the
// file, the place and the limit.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "run_lightlab.h"

namespace {

namespace fs = std::filesystem;

// A fresh directory per test, for the files the test writes.
class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lightlab-input-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return path(name);
  }
  fs::path dir_;
};

// Runs lightlab and also measures how long it took, in seconds.
Outcome timed(std::vector<std::string> args, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  Outcome r = lightlab(std::move(args));
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string nested(int levels) {
  return std::string(static_cast<std::size_t>(levels), '[') +
         std::string(static_cast<std::size_t>(levels), ']');
}

TEST_F(HostileInput, DeepNestingIsRefusedAtTheFirstBracketTooDeep) {
  // 32,000 levels took 4.8 s and 2 GB; 100,000 ran past 60 s (the index held one JSON Pointer
  // string per value: quadratic). Now a limit of 256 levels, reported where it is passed.
  for (const int levels : {32000, 100000}) {
    const std::string file = write("deep.json", "{\"camera\": {\"eye\": " + nested(levels) + "}}");
    double seconds = 0;
    const Outcome r = timed({"render", file, "-o", path("x.png")}, seconds);
    EXPECT_EQ(r.status, 2);
    // The 257th level: the top-level object and "camera" are levels 1 and 2, column 20 is 3.
    EXPECT_EQ(r.err, "lightlab: " + file +
                         ":1:274: arrays and objects nested more than 256 levels deep (at most "
                         "256)\n");
    EXPECT_LT(seconds, 2.0) << levels << " levels";
    EXPECT_FALSE(fs::exists(path("x.png")));
  }
  // 256 levels in all are read (and then refused for what they are).
  const std::string file = write("ok.json", "{\"camera\": {\"eye\": " + nested(254) + "}}");
  const Outcome r = lightlab({"render", file, "-o", path("x.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("camera.eye: expected an array of 3 numbers"), std::string::npos) << r.err;
}

TEST_F(HostileInput, LongSetPathIsRefusedAtOnce) {
  // 10,000 keys took 15 s and 3.4 GB.
  std::string keys = "a";
  for (int i = 1; i < 10000; ++i) keys += ".a";
  double seconds = 0;
  const Outcome r = timed({"render", "--set", keys + "=1", "-o", path("x.png")}, seconds);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "lightlab: --set " + keys + "=1: the path has 10000 keys and indices (at most 256)\n");
  EXPECT_LT(seconds, 2.0);
  // A deep value is refused as a deep file is.
  const Outcome v = lightlab({"render", "--set", "camera.eye=" + nested(300), "-o", path("x.png")});
  EXPECT_EQ(v.status, 2);
  EXPECT_EQ(v.err, "lightlab: --set camera.eye=" + nested(300) +
                       ": arrays and objects nested more than 256 levels deep (at most 256)\n");
  // A path and a value within the limits each, deeper than it together: named as the --set.
  std::string path200 = "a";
  for (int i = 1; i < 200; ++i) path200 += ".a";
  const Outcome both =
      lightlab({"render", "--set", path200 + "=" + nested(100), "-o", path("x.png")});
  EXPECT_EQ(both.status, 2);
  EXPECT_EQ(both.err.rfind("lightlab: --set " + path200 + "=", 0), 0u) << both.err.substr(0, 300);
  EXPECT_NE(both.err.find("nested more than 256 levels"), std::string::npos);
}

TEST_F(HostileInput, NumbersBeyondADoubleAreReportedWhereTheyAre) {
  // --set printed a raw "[json.exception.out_of_range.406] ..." and exited 1.
  const Outcome set =
      lightlab({"render", "--set", "camera.fovy_degrees=1e999", "-o", path("x.png")});
  EXPECT_EQ(set.status, 2);
  EXPECT_EQ(set.err,
            "lightlab: --set camera.fovy_degrees=1e999: number 1e999 is out of range (expected a "
            "magnitude <= 1.8e308)\n");
  // In a file it had no line:column.
  const std::string file = write("big.json", "{\n  \"camera\": {\"near\": -1e400}\n}\n");
  const Outcome r = lightlab({"render", file, "-o", path("x.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lightlab: " + file +
                       ":2:22: number -1e400 is out of range (expected a magnitude <= 1.8e308)\n");
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(HostileInput, OnlyRegularFilesOfBoundedSizeAreRead) {
  // `render /dev/zero` grew without end; a FIFO waited for a writer.
  ASSERT_EQ(mkfifo(path("fifo.json").c_str(), 0600), 0);
  const std::string big = write("big.json", "");
  fs::resize_file(big, (std::uintmax_t{16} << 20) + 1);  // sparse
  struct Case {
    std::string scene, message;
  };
  const Case cases[] = {
      {"/dev/zero",
       "/dev/zero: cannot read file: it is a character device (expected a regular "
       "file)"},
      {path("fifo.json"),
       path("fifo.json") + ": cannot read file: it is a FIFO (expected a regular file)"},
      {dir_.string(), dir_.string() + ": cannot read file: it is a directory"},
      {big, big + ": file is too large: 16777217 bytes (at most 16777216, 16 MiB)"},
  };
  for (const Case& c : cases) {
    double seconds = 0;
    const Outcome r = timed({"render", c.scene, "-o", path("x.png")}, seconds);
    EXPECT_EQ(r.status, 2) << c.scene;
    EXPECT_EQ(r.err, "lightlab: " + c.message + "\n");
    EXPECT_LT(seconds, 2.0) << c.scene;
  }
  // A model or texture likewise.
  const std::string zero = write("zero.json", R"({"objects": [{"model": "/dev/zero"}]})");
  double seconds = 0;
  const Outcome m = timed({"render", zero, "-o", path("x.png")}, seconds);
  EXPECT_EQ(m.status, 2);
  EXPECT_EQ(m.err,
            "lightlab: /dev/zero: cannot read model file: it is a character device (expected a "
            "regular file)\n");
  EXPECT_LT(seconds, 2.0);
  const std::string tex =
      write("tex.json", R"({"objects": [{"shape": "cube", "texture": {"file": "fifo.json"}}]})");
  const Outcome t = lightlab({"render", tex, "-o", path("x.png")});
  EXPECT_EQ(t.status, 2);
  EXPECT_EQ(t.err, "lightlab: " + tex + ":1:52: objects[0].texture.file: " + path("fifo.json") +
                       ": cannot read texture file: it is a FIFO (expected a regular file)\n");
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(HostileInput, PlyCountsBeyondTheFileFailAtOnce) {
  // 214 bytes claiming 1e9 vertices: 50-60 s and 11.7 GB before "File corrupted".
  write("huge.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n" +
            std::string(120, '\0'));
  const std::string scene = write("ply.json", R"({"objects": [{"model": "huge.ply"}]})");
  double seconds = 0;
  const Outcome r = timed({"render", scene, "-o", path("x.png")}, seconds);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lightlab: " + path("huge.ply") +
                       ": PLY header says 1000000000 \"vertex\" elements of at least 12 bytes "
                       "each, but the file has 120 bytes after end_header\n");
  EXPECT_LT(seconds, 2.0);
}

TEST_F(HostileInput, ModelsReadOnlyTheirOwnDirectory) {
  // Run where the scene is (tests/cli/data), as a user would: the buffer "/etc/passwd" was read
  // and reported as "non-finite normal".
  const Outcome r = lightlab({"render", "outside_uri.json", "-o", path("x.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("lightlab: outside_uri.gltf: it refers to \"/etc/passwd\", outside the "
                        "model's directory ",
                        0),
            0u)
      << r.err;
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(HostileInput, GltfSyntaxErrorIsReportedAsOne) {
  // Assimp said "No suitable reader found for the file format".
  write("bad.gltf", "{\"asset\": {\"version\": \"2.0\"},\n \"scenes\": [}\n");
  const std::string scene = write("gltf.json", R"({"objects": [{"model": "bad.gltf"}]})");
  const Outcome r = lightlab({"render", scene, "-o", path("x.png")});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lightlab: " + path("bad.gltf") +
                       ":2:13: not valid JSON, so not a glTF file: syntax error while parsing "
                       "value - unexpected '}'; expected '[', '{', or a literal\n");
}

TEST_F(HostileInput, MissingObjMaterialsAreWarnedAbout) {
  // Rendered grey without a word.
  write("known.mtl", "newmtl red\nKd 1 0 0\n");
  write("m.obj", "mtllib known.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl rde\nf 1 2 3\n");
  write("n.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
  const std::string scene =
      write("obj.json",
            R"({"width": 16, "height": 16, "objects": [{"model": "m.obj"}, {"model": "n.obj"}]})");
  const Outcome r = lightlab({"render", scene, "-o", path("x.png")});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "lightlab: warning: " + path("m.obj") +
                       ":5: usemtl \"rde\" names no material of the model's material libraries: "
                       "its faces are Assimp's default grey\n"
                       "lightlab: warning: " +
                       path("n.obj") +
                       ": material library \"gone.mtl\" not found: its materials are Assimp's "
                       "default grey\n");
  EXPECT_TRUE(fs::exists(path("x.png")));
}

}  // namespace
