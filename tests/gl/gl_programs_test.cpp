// The differential proof of liblightlab-gl: each program of tests/gl/programs (and each example
// of examples/gl) runs as its Mesa build and, when liblightlab-gl is built, as its lightlab
// build; the two PNGs must agree within the program's tolerance and the two value files
// (glGet results, glGetError codes) must agree token by token. The programs' own probes
// (hand-computed pixels and values) make either build exit non-zero when violated.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"

extern char** environ;

namespace lightlab {
namespace {

namespace fs = std::filesystem;

struct GlProgram {
  const char* name;
  /// examples/gl/<name>.c (argv[1] is the output directory) rather than a harness program.
  bool example;
  /// Draws GLUT solids: the Mesa build needs an X display for freeglut's glutInit.
  bool glut;
  /// Image comparison: channel levels, fraction of exactly equal pixels, pixels allowed over.
  int tolerance;
  double minExact;
  long maxOver;
  /// The Red Book's <name>.c, run in glut_osmesa.c: $LIGHTLAB_GLUT_OUT is the output prefix,
  /// $LIGHTLAB_GLUT_EVENTS these events; its stdout is compared too.
  bool redbook;
  const char* events;
};

// gtest prints the parameter of a failing test with this.
void PrintTo(const GlProgram& p, std::ostream* os) {
  *os << p.name;
}

const GlProgram kPrograms[] = {
#include "gl_programs.inc"
};

const fs::path kBin = LIGHTLAB_GL_PROGRAMS_BIN;
constexpr bool kHaveLightlab = LIGHTLAB_GL_HAVE_LIGHTLAB != 0;

/// An Xvfb server for the process's lifetime, on a display number it picks itself
/// (-displayfd), so concurrent test processes never collide.
class Xvfb {
 public:
  static const Xvfb* instance() {
    static std::unique_ptr<Xvfb> x = start();
    return x.get();
  }
  const std::string& display() const { return display_; }
  ~Xvfb() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;

 private:
  Xvfb(pid_t pid, std::string display) : pid_(pid), display_(std::move(display)) {}

  static std::unique_ptr<Xvfb> start() {
    const std::string exe = LIGHTLAB_GL_XVFB;
    if (exe.empty()) return nullptr;
    int fds[2];
    if (pipe(fds) != 0) return nullptr;
    const std::string fd = std::to_string(fds[1]);
    std::vector<std::string> args = {exe,   "-displayfd", fd,  "-nolisten",
                                     "tcp", "-screen",    "0", "64x64x24"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    if (rc != 0) {
      close(fds[0]);
      return nullptr;
    }
    std::string number;
    pollfd p{fds[0], POLLIN, 0};
    while (poll(&p, 1, 20000) > 0) {
      char c = 0;
      if (read(fds[0], &c, 1) != 1 || c == '\n') break;
      number += c;
    }
    close(fds[0]);
    if (number.empty()) {
      kill(pid, SIGTERM);
      int status = 0;
      waitpid(pid, &status, 0);
      return nullptr;
    }
    return std::unique_ptr<Xvfb>(new Xvfb(pid, ":" + number));
  }

  pid_t pid_;
  std::string display_;
};

/// Runs exe with one argument (none if empty); returns its exit status (-1 if it could not start
/// or died of a signal). display, when given, replaces DISPLAY in its environment; extraEnv
/// ("NAME=value") is added to it; stdoutPath, when not empty, receives its standard output.
int run(const fs::path& exe, const std::string& arg, const std::optional<std::string>& display,
        const std::vector<std::string>& extraEnv = {}, const fs::path& stdoutPath = {}) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("DISPLAY=", 0) != 0) env.emplace_back(*e);
  }
  if (display) env.push_back("DISPLAY=" + *display);
  env.insert(env.end(), extraEnv.begin(), extraEnv.end());
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::string exeString = exe.string(), argString = arg;
  char* argv[] = {exeString.data(), arg.empty() ? nullptr : argString.data(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stdoutPath.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdoutPath.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, exeString.c_str(), &actions, nullptr, argv, envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Output {
  fs::path png;
  fs::path values;   // empty for examples
  fs::path printed;  // the Red Book programs' standard output
};

/// Runs <name>_<side> and returns where its files are; fails the test if it exits non-zero.
std::optional<Output> runSide(const GlProgram& p, const std::string& side) {
  const fs::path dir = kBin / "out" / side;
  fs::create_directories(dir);
  std::optional<std::string> display;
  if (p.glut && side == "mesa") {
    const Xvfb* x = Xvfb::instance();
    if (x == nullptr) return std::nullopt;
    display = x->display();
  }
  const fs::path exe = kBin / (std::string(p.name) + "_" + side);
  Output out;
  if (p.redbook) {
    const fs::path prefix = dir / p.name;
    out.png = prefix.string() + ".png";
    out.values = prefix.string() + ".txt";
    out.printed = prefix.string() + ".stdout";
    fs::remove(out.png);
    fs::remove(out.values);
    // And an earlier run's shots, <prefix>-K.png.
    for (int k = 0; fs::remove(prefix.string() + "-" + std::to_string(k) + ".png");) ++k;
    EXPECT_EQ(run(exe, "", display,
                  {"LIGHTLAB_GLUT_OUT=" + prefix.string(),
                   std::string("LIGHTLAB_GLUT_EVENTS=") + p.events},
                  out.printed),
              0)
        << exe << " (events: " << p.events << ")";
  } else if (p.example) {
    out.png = dir / (std::string(p.name) + ".png");
    fs::remove(out.png);
    EXPECT_EQ(run(exe, dir.string(), display), 0) << exe;
  } else {
    const fs::path prefix = dir / p.name;
    out.png = prefix.string() + ".png";
    out.values = prefix.string() + ".txt";
    fs::remove(out.png);
    fs::remove(out.values);
    EXPECT_EQ(run(exe, prefix.string(), display), 0) << exe;
  }
  EXPECT_TRUE(fs::exists(out.png)) << out.png;
  return out;
}

std::vector<std::string> readValueLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> t;
  for (std::string s; in >> s;) t.push_back(s);
  return t;
}

std::optional<double> number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return std::nullopt;
  return v;
}

/// Mesa's and lightlab's values: the same lines; numbers within 1e-5 relative (1e-6 absolute
/// near zero: Mesa computes in float with its own operation order), everything else exact.
void expectSameValues(const fs::path& mesaPath, const fs::path& oursPath) {
  const auto mesa = readValueLines(mesaPath), ours = readValueLines(oursPath);
  ASSERT_EQ(mesa.size(), ours.size()) << mesaPath << " vs " << oursPath;
  for (std::size_t i = 0; i < mesa.size(); ++i) {
    const auto a = tokens(mesa[i]), b = tokens(ours[i]);
    bool same = a.size() == b.size();
    for (std::size_t k = 0; same && k < a.size(); ++k) {
      const auto x = number(a[k]), y = number(b[k]);
      if (x && y && k > 0) {
        same = std::fabs(*x - *y) <= std::max(1e-6, 1e-5 * std::max(std::fabs(*x), std::fabs(*y)));
      } else {
        same = a[k] == b[k];
      }
    }
    EXPECT_TRUE(same) << "line " << i + 1 << "\n  mesa:     " << mesa[i]
                      << "\n  lightlab: " << ours[i];
  }
}

class GlPrograms : public ::testing::TestWithParam<GlProgram> {};

TEST_P(GlPrograms, MesaAndLightlabAgree) {
  const GlProgram& p = GetParam();
  const auto mesa = runSide(p, "mesa");
  if (!mesa) GTEST_SKIP() << "no Xvfb: freeglut's glutInit needs an X display";
  if (::testing::Test::HasFailure()) return;
  const Image mesaImage = readPng(mesa->png);
  if (!kHaveLightlab) {
    std::printf("%-36s mesa only (liblightlab-gl not built): %dx%d\n", p.name, mesaImage.width(),
                mesaImage.height());
    return;
  }
  const auto ours = runSide(p, "lightlab");
  if (::testing::Test::HasFailure()) return;
  const Image oursImage = readPng(ours->png);
  ASSERT_EQ(mesaImage.width(), oursImage.width());
  ASSERT_EQ(mesaImage.height(), oursImage.height());
  const ImageDiff d = compareImages(mesaImage, oursImage, p.tolerance);
  std::printf("%-36s %s\n", p.name, describe(d).c_str());
  EXPECT_LE(d.pixelsOverTolerance, p.maxOver) << describe(d);
  EXPECT_GE(d.fractionExact, p.minExact) << describe(d);
  if (d.pixelsOverTolerance > p.maxOver || d.fractionExact < p.minExact) {
    writePng(diffImage(mesaImage, oursImage), kBin / "out" / (std::string(p.name) + "_diff.png"));
  }
  if (!p.example) expectSameValues(mesa->values, ours->values);
  // The pictures the events' `shot`s wrote (<prefix>-K.png), each held to the same tolerance.
  auto shot = [](const fs::path& png, int k) {
    fs::path s = png;
    s.replace_filename(png.stem().string() + "-" + std::to_string(k) + ".png");
    return s;
  };
  for (int k = 0; p.redbook && fs::exists(shot(mesa->png, k)); ++k) {
    const Image m = readPng(shot(mesa->png, k)), o = readPng(shot(ours->png, k));
    const ImageDiff ds = compareImages(m, o, p.tolerance);
    std::printf("%-36s shot %d: %s\n", p.name, k, describe(ds).c_str());
    EXPECT_LE(ds.pixelsOverTolerance, p.maxOver) << "shot " << k << ": " << describe(ds);
    EXPECT_GE(ds.fractionExact, p.minExact) << "shot " << k << ": " << describe(ds);
  }
  if (p.redbook) {
    auto slurp = [](const fs::path& path) {
      std::ifstream in(path, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      return text.str();
    };
    EXPECT_EQ(slurp(mesa->printed), slurp(ours->printed)) << "what the program printed";
  }
}

INSTANTIATE_TEST_SUITE_P(Programs, GlPrograms, ::testing::ValuesIn(kPrograms),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace lightlab
