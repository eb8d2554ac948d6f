// End-to-end tests of -o as users meet it (issue 25): nothing at the output path is lost or
// exposed (symlinks, FIFOs, special files, modes and groups, the command's own inputs), the
// format is the extension's, - is standard output for every command, pictures are opaque unless
// --alpha, stale temporaries go; and the messages of bad option values, which name the option
// the user typed and exit 2. Each test runs the real binary in a fresh directory of its own.
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <stb_image.h>

#include "lightlab/image/png.h"
#include "run_lightlab.h"

namespace {

namespace fs = std::filesystem;

const std::string kQuad = LIGHTLAB_CLI_DATA_DIR "/quad.json";

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool isPng(std::string_view bytes) {
  return bytes.starts_with("\x89PNG\r\n\x1a\n");
}

// Decodes any format stb reads; width 0 when it cannot.
struct Decoded {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  int alphaAt(int x, int y) const { return rgba[std::size_t(4 * (y * width + x) + 3)]; }
};
Decoded decode(std::string_view bytes) {
  Decoded d;
  int channels = 0;
  stbi_uc* p = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                     int(bytes.size()), &d.width, &d.height, &channels, 4);
  if (p == nullptr) return {};
  d.rgba.assign(p, p + std::size_t(4 * d.width * d.height));
  stbi_image_free(p);
  return d;
}

class Output : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("lightlab-cli-output-{}-{}", ::getpid(),
                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    dataDash_ = fs::exists(fs::path(LIGHTLAB_CLI_DATA_DIR) / "-");
  }
  void TearDown() override {
    fs::remove_all(dir_);
    // /dev/null is what it was: no test here ever names it, but check the system stays whole.
    struct stat st {};
    EXPECT_EQ(::lstat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null is no longer a character device";
    if (!dataDash_ && fs::exists(fs::path(LIGHTLAB_CLI_DATA_DIR) / "-")) {
      fs::remove(fs::path(LIGHTLAB_CLI_DATA_DIR) / "-");
      ADD_FAILURE() << "a file named - was written in tests/cli/data";
    }
  }
  Outcome run(std::vector<std::string> args) { return lightlab(std::move(args), {dir_.string()}); }
  fs::path at(const std::string& name) const { return dir_ / name; }
  fs::path dir_;
  bool dataDash_ = false;
};

TEST_F(Output, ASymlinkIsWrittenThroughToItsTarget) {
  writeText(at("real.png"), "old");
  fs::create_symlink("real.png", at("link.png"));
  const Outcome r = run({"render", kQuad, "-o", "link.png"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(at("link.png"))) << "the link itself was replaced";
  EXPECT_EQ(lightlab::readPng(at("real.png")).width(), 32) << "the target was not updated";
  EXPECT_EQ(filesIn(dir_), (std::vector<std::string>{"link.png", "real.png"}));
}

TEST_F(Output, AFifoIsWrittenIntoAndStaysAFifo) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0600), 0);
  // Our own reader, and a writer of ours that keeps it from seeing the end of the data before
  // lightlab has written (or, should it not open the FIFO at all, lets it end when we close).
  const int readEnd = ::open(at("pipe").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(readEnd, 0);
  const int holdOpen = ::open(at("pipe").c_str(), O_WRONLY);
  ASSERT_GE(holdOpen, 0);
  ::fcntl(readEnd, F_SETFL, 0);
  std::string got;
  std::thread reader([&] {
    char buffer[4096];
    for (ssize_t n; (n = ::read(readEnd, buffer, sizeof buffer)) > 0;) got.append(buffer, n);
  });
  const Outcome r = run({"render", kQuad, "-o", "pipe"});
  ::close(holdOpen);
  reader.join();
  ::close(readEnd);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(isPng(got)) << got.size() << " bytes came through the FIFO";
  EXPECT_EQ(decode(got).width, 32);
  struct stat st {};
  ASSERT_EQ(::lstat(at("pipe").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by a file";
  EXPECT_EQ(filesIn(dir_), std::vector<std::string>{"pipe"});
}

TEST_F(Output, DirectoriesAndSocketsAreRefusedBeforeRendering) {
  fs::create_directory(at("d.png"));
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, at("s.png").c_str(), sizeof addr.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  const std::pair<const char*, const char*> cases[] = {{"d.png", "is a directory"},
                                                       {"s.png", "is a socket"}};
  for (const auto& [name, why] : cases) {
    const Outcome r = run({"render", kQuad, "-o", name});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, fmt::format("lightlab: --output {}: {}\n", name, why));
  }
  ::close(fd);
  EXPECT_TRUE(fs::is_directory(at("d.png")));
  EXPECT_TRUE(fs::is_socket(at("s.png")));
  EXPECT_EQ(filesIn(dir_), (std::vector<std::string>{"d.png", "s.png"}));
}

TEST_F(Output, AReplacedFileKeepsItsModeAndGroup) {
  writeText(at("kept.png"), "old");
  ASSERT_EQ(::chmod(at("kept.png").c_str(), 0640), 0);
  gid_t group = ::getegid();
  if (::geteuid() == 0) group = 4242;  // any group: root may give the file to it
  ASSERT_EQ(::chown(at("kept.png").c_str(), uid_t(-1), group), 0);
  const Outcome r = run({"render", kQuad, "-o", "kept.png"});
  ASSERT_EQ(r.status, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat(at("kept.png").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(st.st_gid, group);
  EXPECT_TRUE(isPng(readAll(at("kept.png"))));
}

TEST_F(Output, AnOutputThatIsAnInputIsRefused) {
  // Copies, so that the test data never is at risk: the scene, a texture it reads, a model.
  fs::copy_file(kQuad, at("scene.json"));
  lightlab::writePng(lightlab::Image(2, 2, {255, 0, 0, 255}), at("tex.png"));
  writeText(at("tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  writeText(
      at("textured.json"),
      R"({"width": 16, "height": 16, "objects": [{"shape": "cube", "texture": {"file": "tex.png"}},
               {"model": "tri.obj"}]})");
  fs::create_symlink("scene.json", at("scene-link.png"));
  fs::create_hard_link(at("scene.json"), at("scene-hard.png"));
  fs::create_symlink("tri.obj", at("model.png"));
  const std::string scene = readAll(at("scene.json")), tex = readAll(at("tex.png"));
  struct Case {
    std::vector<std::string> args;
    std::string input;
  };
  const Case cases[] = {
      {{"render", "scene.json", "-o", "scene.json"}, "scene.json"},
      {{"render", "scene.json", "-o", "scene-link.png"}, "scene.json"},
      {{"render", "scene.json", "-o", "scene-hard.png"}, "scene.json"},
      {{"render", "textured.json", "-o", "tex.png"}, "tex.png"},
      {{"render", "textured.json", "-o", "model.png"}, "tri.obj"},
      {{"compare", "scene.json", "-o", "scene-link.png"}, "scene.json"},
      {{"profile", "scene.json", "-o", "scene-hard.png"}, "scene.json"},
      {{"code", "scene.json", "-o", "scene.json"}, "scene.json"},
  };
  for (const Case& c : cases) {
    const Outcome r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args[0] << " -o " << c.args[3] << ": " << r.err;
    EXPECT_EQ(r.err, fmt::format("lightlab: --output {}: is the input '{}': choose another "
                                 "output\n",
                                 c.args[3], c.input));
  }
  EXPECT_EQ(readAll(at("scene.json")), scene);
  EXPECT_EQ(readAll(at("tex.png")), tex);
  EXPECT_TRUE(fs::is_symlink(at("scene-link.png")));
}

TEST_F(Output, TheExtensionNamesTheFormat) {
  for (const char* name : {"x.jpg", "x.JPEG", "x.bmp", "x.tga", "x.png", "x"}) {
    const Outcome r = run({"render", kQuad, "-o", name});
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    const std::string bytes = readAll(at(name));
    const std::string ext = fs::path(name).extension().string();
    const bool jpeg = ext == ".jpg" || ext == ".JPEG";
    const std::string_view magic = jpeg            ? "\xff\xd8\xff"
                                   : ext == ".bmp" ? "BM"
                                   : ext == ".tga" ? ""
                                                   : "\x89PNG\r\n\x1a\n";
    EXPECT_TRUE(bytes.starts_with(magic)) << name;
    EXPECT_EQ(isPng(bytes), ext == ".png" || ext.empty()) << name;
    const Decoded d = decode(bytes);
    EXPECT_EQ(d.width, 32) << name;
    EXPECT_EQ(d.height, 24) << name;
    if (!jpeg && d.width > 0) {  // 0.84 → 214 (render_cli_test.cpp)
      EXPECT_EQ(d.rgba[4 * 40], 214) << name;
    }
  }
  const Outcome gif = run({"render", kQuad, "-o", "x.gif"});
  EXPECT_EQ(gif.status, 2);
  EXPECT_EQ(gif.err,
            "lightlab: --output x.gif: unknown image format \".gif\": expected .png, .jpg, .jpeg, "
            ".bmp, .tga, .pfm, .exr (or no extension for PNG, or - for standard output)\n");
  const Outcome jpegAlpha = run({"render", kQuad, "--alpha", "-o", "y.jpg"});
  EXPECT_EQ(jpegAlpha.status, 2);
  EXPECT_NE(jpegAlpha.err.find("JPEG has no alpha"), std::string::npos) << jpegAlpha.err;
  EXPECT_FALSE(fs::exists(at("x.gif")));
  EXPECT_FALSE(fs::exists(at("y.jpg")));
}

TEST_F(Output, DashIsStandardOutputForEveryCommand) {
  const std::vector<std::vector<std::string>> commands{
      {"render", kQuad},
      {"compare", kQuad, "--size", "16x12"},
      {"materials", "--cell", "16"},
      {"profile", kQuad},
  };
  for (std::vector<std::string> args : commands) {
    args.insert(args.end(), {"-o", "-"});
    const Outcome r = run(args);
    ASSERT_EQ(r.status, 0) << args[0] << ": " << r.err;
    EXPECT_TRUE(isPng(r.out)) << args[0] << ": " << r.out.size() << " bytes on stdout";
    EXPECT_GT(decode(r.out).width, 0) << args[0];
  }
  // Standard output's names in /proc are streams too: written into, not replaced. (Not
  // /dev/stdout: a regression would replace that symlink for the whole system; a file can never
  // replace /dev/fd/1, whose directory is /proc's.)
  for (const char* name : {"/dev/fd/1", "/proc/self/fd/1"}) {
    const Outcome r = run({"render", kQuad, "-o", name});
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_TRUE(isPng(r.out)) << name;
  }
  const Outcome code = run({"code", kQuad, "-o", "-"});
  ASSERT_EQ(code.status, 0) << code.err;
  EXPECT_NE(code.out.find("#include <GL/gl.h>"), std::string::npos);
  EXPECT_TRUE(filesIn(dir_).empty()) << "a file was written: " << filesIn(dir_).front();
  // The statistics and the picture cannot share stdout.
  const Outcome both = run({"render", kQuad, "--json", "-o", "-"});
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("--json and --output -"), std::string::npos) << both.err;
}

TEST_F(Output, PicturesAreOpaqueUnlessAlphaIsAsked) {
  // Emerald's diffuse alpha 0.55 is the lit colour's alpha: 0.55·255 → 140.
  const std::string emerald = "objects[0].material=\"emerald\"";
  struct Case {
    std::vector<std::string> args;
    int x, y;  // a pixel of the lit surface
  };
  const Case cases[] = {
      {{"render", kQuad, "--set", emerald}, 16, 12},
      {{"compare", kQuad, "--set", emerald}, 8 + 16, 30 + 8 + 12},
      {{"profile", kQuad, "--set", emerald}, 16, 5},  // not on the marked row
  };
  for (const Case& c : cases) {
    for (const bool alpha : {false, true}) {
      std::vector<std::string> args = c.args;
      args.insert(args.end(), {"-o", "a.png"});
      if (alpha) args.push_back("--alpha");
      const Outcome r = run(args);
      ASSERT_EQ(r.status, 0) << r.err;
      const Decoded d = decode(readAll(at("a.png")));
      ASSERT_GT(d.width, 0);
      EXPECT_EQ(d.alphaAt(c.x, c.y), alpha ? 140 : 255) << c.args[0] << " alpha " << alpha;
      if (!alpha) {
        int translucent = 0;
        for (int i = 0; i < d.width * d.height; ++i) translucent += d.rgba[4 * i + 3] != 255;
        EXPECT_EQ(translucent, 0) << c.args[0];
      }
    }
  }
  // materials: the transparent background between the spheres, with --alpha only.
  for (const bool alpha : {false, true}) {
    std::vector<std::string> args{"materials", "--cell", "16", "-o", "m.png"};
    if (alpha) args.push_back("--alpha");
    const Outcome r = run(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const Decoded d = decode(readAll(at("m.png")));
    EXPECT_EQ(d.alphaAt(8, 30 + 8), alpha ? 0 : 255) << "a panel's corner, alpha " << alpha;
  }
}

TEST_F(Output, StaleTemporariesOfAKilledRunAreCleanedUp) {
  // What a run killed while writing leaves: a temporary of a process that is gone.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const std::string stale = fmt::format(".out.png.tmp-{}-0", child);
  writeText(at(stale), std::string(4096, 'x'));
  const Outcome r = run({"render", kQuad, "-o", "out.png"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(filesIn(dir_), std::vector<std::string>{"out.png"});
}

// §2 and §3 of issue 25: every bad value exits 2 and names the option the user typed, with its
// valid range, before any rendering.
TEST_F(Output, BadValuesNameTheOptionAndItsRange) {
  struct Case {
    std::vector<std::string> args;
    std::string message;  // the first line of stderr
  };
  const Case cases[] = {
      {{"render", kQuad, "-o", ""},
       "lightlab: --output: the path is empty: expected a file name, or - for standard output"},
      {{"render", kQuad, "--size", ""},
       "lightlab: --size: \"\" is not a size: expected WIDTHxHEIGHT, e.g. 800x600"},
      {{"render", kQuad, "--size", "0x0"},
       "lightlab: --size: 0x0 is out of range: width and height must each be in [1, 16384]"},
      {{"render", kQuad, "--size", "16385x1"},
       "lightlab: --size: 16385x1 is out of range: width and height must each be in [1, 16384]"},
      {{"render", kQuad, "--size", "100000x100000"},
       "lightlab: --size: 100000x100000 is out of range: width and height must each be in [1, "
       "16384]"},
      {{"profile", kQuad, "--row", "-5"},
       "lightlab: --row: -5 is out of range: expected an integer in [0, 16383]"},
      {{"profile", kQuad, "--row", "abc"},
       "lightlab: --row: \"abc\" is not an integer: expected an integer in [0, 16383]"},
      {{"profile", kQuad, "--row", "24"},
       "lightlab: --row: row 24 is outside the image: expected [0, 23]"},
      {{"render", kQuad, "--threads", "-1"},
       "lightlab: --threads: -1 is out of range: expected an integer in [0, 1024]"},
      {{"materials", "--cell", "8"},
       "lightlab: --cell: 8 is out of range: expected an integer in [16, 1024]"},
      {{"materials", "--columns", "0"},
       "lightlab: --columns: 0 is out of range: expected an integer in [1, 29]"},
      {{"render", kQuad, "--shading", "gouraurd"},
       "lightlab: --shading: \"gouraurd\" is not a shading model (did you mean \"gouraud\"?)"},
      {{"render", kQuad, "--shading", "toon"},
       "lightlab: --shading: \"toon\" is not a shading model (expected one of \"flat\", "
       "\"interpolated\", \"gouraud\", \"phong\")"},
      {{"render", kQuad, "--renderer", "GPUU"},
       "lightlab: --renderer: \"GPUU\" is not a renderer (did you mean \"gpu\"?)"},
      {{"materials", "--shape", "teapt"},
       "lightlab: --shape: \"teapt\" is not a shape (did you mean \"teapot\"?)"},
      {{"shade", "--variant", "txtbook"},
       "lightlab: --variant: \"txtbook\" is not a lighting variant (did you mean \"textbook\"?)"},
      {{"rendr", kQuad},
       "lightlab: unknown command \"rendr\" (did you mean \"render\"? The commands: shade, "
       "render, compare, materials, info, profile, code)"},
      {{"frobnicate"},
       "lightlab: unknown command \"frobnicate\" (expected one of shade, render, compare, "
       "materials, info, profile, code)"},
      {{"compare", kQuad, "--coarse-set", "objects[0].params.divisions=1"},
       "lightlab: --coarse-set objects[0].params.divisions=1: unknown key \"divisions\" in "
       "objects[0].params (did you mean \"divisions_x\"?)"},
      // The composed sheet is checked before rendering: 8 + 4·(4100 + 8) = 16440 columns.
      {{"compare", kQuad, "--size", "4100x10"},
       "lightlab: --size: panels of 4100x10 make a 16440x78 sheet (4 per row, 1 row), over the "
       "largest picture, 16384x16384: the panel size must be at most 4086x16316"},
      {{"compare", kQuad, "--size", "100x8200", "--coarse-set", "objects[0].params.divisions_x=1"},
       "lightlab: --size: panels of 100x8200 make a 440x16498 sheet (4 per row, 2 rows), over "
       "the largest picture, 16384x16384: the panel size must be at most 4086x8143"},
      {{"materials", "--cell", "1024", "--columns", "29"},
       "lightlab: --cell: 29 panels of 1024x1024 in rows of 29 make a 29936x1092 sheet, over the "
       "largest picture, 16384x16384: with --columns 29, --cell must be at most 556"},
      {{"profile", kQuad, "--size", "10x16300"},
       "lightlab: --size: the image's height 16300 leaves no room for the plot: the picture with "
       "it must fit in 16384 rows, so the height must be in [1, 16200]"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    if (args[0] != "shade" && args[0] != "rendr" && args[0] != "frobnicate" &&
        std::find(args.begin(), args.end(), "-o") == args.end()) {
      args.insert(args.end(), {"-o", "x.png"});
    }
    std::string line;
    for (const std::string& a : args) line += " " + a;
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2) << line << ": " << r.err;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), c.message) << line;
    EXPECT_LT(r.seconds, 10.0) << line << ": refused before rendering";
    EXPECT_TRUE(filesIn(dir_).empty()) << line << ": no output on error";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
}

TEST_F(Output, ChoicesAreAcceptedInAnyCase) {
  Outcome r = run({"render", kQuad, "--shading", "phong", "-o", "lower.png"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* value : {"Phong", "PHONG"}) {
    r = run({"render", kQuad, "--shading", value, "--variant", "TextBook", "--renderer", "CPU",
             "-o", "mixed.png"});
    ASSERT_EQ(r.status, 0) << value << ": " << r.err;
  }
  r = run({"materials", "--shape", "Teapot", "--shading", "Flat", "--cell", "16", "-o", "m.png"});
  ASSERT_EQ(r.status, 0) << r.err;
}

// The progress line, on a terminal: forward only, at most ten redraws a second, cleared once at
// the end with nothing after it.
TEST_F(Output, TheProgressLineOnATerminalMovesForwardAndIsClearedOnce) {
  const Outcome r = lightlab({"render", "--size", "4096x4096", "-o", at("big.png").string()},
                             {dir_.string(), /*stderrOnTerminal=*/true});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string clear = "\r              \r";
  std::vector<int> shown;
  const std::string frame = "\rrendering ";
  for (std::size_t at = r.err.find(frame); at != std::string::npos;
       at = r.err.find(frame, at + 1)) {
    std::size_t digits = at + frame.size();
    while (digits < r.err.size() && r.err[digits] == ' ') ++digits;
    shown.push_back(std::atoi(r.err.c_str() + digits));
  }
  EXPECT_FALSE(shown.empty()) << "a " << r.seconds << " s render shows progress";
  for (std::size_t i = 1; i < shown.size(); ++i) {
    EXPECT_GT(shown[i], shown[i - 1]) << "redraw " << i << " of " << shown.size();
  }
  EXPECT_LE(double(shown.size()), 1.0 + 10.0 * r.seconds)
      << shown.size() << " redraws in " << r.seconds << " s";
  std::size_t clears = 0;
  for (std::size_t at = r.err.find(clear); at != std::string::npos;
       at = r.err.find(clear, at + 1)) {
    ++clears;
  }
  EXPECT_EQ(clears, 1u);
  EXPECT_TRUE(r.err.ends_with(clear))
      << "something after the clear: " << r.err.substr(r.err.rfind(clear));
}

}  // namespace
