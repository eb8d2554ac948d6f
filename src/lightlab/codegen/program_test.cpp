// The proof: the generated C code compiles and, run through Mesa, draws what the studio
// showed. Each scene's cProgram is compiled with the system C compiler ($CC, else cc) against
// OSMesa, run, and its PNG compared with raster::render of the same scene (of representable(scene)
// where the scene asks for Phong or the textbook equation): coverage (alpha; the clear alpha is
// set to 0) and every channel within 1/255. No C compiler is a failure, not a skip.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <ostream>
#include <semaphore>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "lightlab/codegen/codegen.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "lightlab/render/render.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::codegen {
namespace {

namespace fs = std::filesystem;

const fs::path kWorkDir = LIGHTLAB_CODEGEN_WORK_DIR;

// $CC as make reads it (a command, perhaps with arguments: "ccache gcc"), else cc.
std::string compiler() {
  const char* cc = std::getenv("CC");
  return cc != nullptr && *cc != '\0' ? cc : "cc";
}

// Runs a shell command, its output into log; the exit status (-1 if it did not exit).
int shell(const std::string& command, const fs::path& log) {
  const int status = std::system(fmt::format("{} >'{}' 2>&1", command, log.string()).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readText(const fs::path& p) {
  std::string text;
  if (std::FILE* f = std::fopen(p.c_str(), "rb")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
    std::fclose(f);
  }
  return text;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  ASSERT_TRUE(out.good()) << p;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

class WorkDir : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(kWorkDir);
    const fs::path log = kWorkDir / "which_cc.log";
    const std::string cc = compiler();
    ASSERT_EQ(shell(fmt::format("command -v '{}'", cc.substr(0, cc.find(' '))), log), 0)
        << "no C compiler: '" << compiler()
        << "' not found (set CC or install build-essential); the generated code cannot be proven";
  }
};

// The lighting calls alone are a C89 block body: declarations first, no C99.
TEST_F(WorkDir, LightingCallsAreC89) {
  Scene s = loadSceneFile(fs::path(LIGHTLAB_EXAMPLES_DIR) / "scenes/light_placement.json");
  s.lighting.model.twoSide = true;
  s.objects[0].back.setDiffuse(glm::vec4(0, 0, 1, 1));
  s.objects[0].colorMaterial.enabled = true;
  for (const bool glu : {true, false}) {
    CallOptions o;
    o.glu = glu;
    o.allParameters = !glu;
    const fs::path c = kWorkDir / fmt::format("calls_{}.c", glu ? "glu" : "exact");
    writeText(c, "#include <GL/gl.h>\n#include <GL/glu.h>\nvoid setLighting(void) {\n" +
                     lightingCalls(s, o) + "}\n");
    const fs::path log = kWorkDir / (c.stem().string() + ".log");
    EXPECT_EQ(shell(fmt::format("{} -std=c89 -pedantic -Wall -Wextra -Werror "
                                "-Wdeclaration-after-statement -fsyntax-only '{}'",
                                compiler(), c.string()),
                    log),
              0)
        << readText(log);
  }
}

struct ProofCase {
  std::string name;
  std::string file;  ///< under examples/
  std::vector<std::string> overrides;
  bool glu = true;
  /// Pixels allowed over 1/255: where raster::render and Mesa disagree on these scenes whatever
  /// the calls (the same pixels differ when the scene is drawn as tests/mesa draws it, with
  /// glBegin/glEnd and glLoadMatrixf(V·W)): silhouette and pole slivers. See docs/codegen.md.
  long outliers = 0;
};

void PrintTo(const ProofCase& pc, std::ostream* os) {
  *os << pc.name;
}

std::vector<ProofCase> proofCases() {
  return {
      // Phong → Gouraud; teapot, checker texture, directional + attenuated point + spot lights.
      {"default_scene", "scenes/default.json", {}, true, 1},
      {"default_scene_exact", "scenes/default.json", {"width=256", "height=192"}, false},
      {"teapot_10k_interpolated",
       "scenes/default.json",
       {"width=256", "height=192", "objects[0].params.grid=13", "shading=interpolated"}},
      {"light_placement", "scenes/light_placement.json", {"width=256", "height=192"}},
      {"ambient_only_flat", "lecture/01_ambient_only.json", {}},
      {"attenuation_textbook", "lecture/05b_attenuation_compromise.json", {}},
      {"shading_interpolated", "lecture/08_shading_models.json", {"shading=interpolated"}, true, 2},
      {"mach_bands_flat", "lecture/09_mach_bands.json", {}},
      {"color_material", "lecture/12_color_material.json", {"shading=gouraud"}},
      {"directional_gouraud", "lecture/13a_directional_light.json", {"shading=gouraud"}},
      {"point_flat", "lecture/13b_point_light.json", {"shading=flat"}},
      {"spot_gouraud", "lecture/13c_spot_light.json", {"shading=gouraud"}},
      {"two_sided", "lecture/14b_two_sided.json", {"shading=gouraud"}, true, 2},
      {"two_sided_exact", "lecture/14b_two_sided.json", {"shading=gouraud"}, false, 2},
      {"texture_separate_specular", "lecture/15b_texture_separate_specular.json", {}},
      // Every raster-state call: glOrtho, glCullFace + glFrontFace, glDepthFunc(GL_GREATER) with
      // glClearDepth(0) and glDepthRange(1, 0), GL_RESCALE_NORMAL instead of GL_NORMALIZE.
      {"raster_state",
       "scenes/light_placement.json",
       {"width=256", "height=192", "camera.projection=orthographic", "camera.ortho_half_height=2",
        "raster.cull=front", "raster.front_face=cw", "raster.depth_func=greater",
        "raster.clear_depth=0", "raster.depth_range=[1,0]", "raster.normalize=false",
        "raster.rescale_normal=true"}},
      {"texture_decal_clamp",
       "lecture/15a_texture_single_color.json",
       {"width=256", "height=192", "objects[0].texture.env=decal",
        "objects[0].texture.wrap_s=clamp_to_edge", "objects[0].texture.filter=nearest"}},
  };
}

Scene proofScene(const ProofCase& pc) {
  Scene scene = loadSceneFile(fs::path(LIGHTLAB_EXAMPLES_DIR) / pc.file, pc.overrides);
  scene.clearColor.a = 0.0f;  // alpha 0 marks uncovered pixels
  return scene;
}

// One generated program, compiled and run.
struct Built {
  bool ok = false;
  std::string failure;  ///< the step that failed and its output
  std::size_t sourceBytes = 0;
  double compileSeconds = 0.0;
  double runSeconds = 0.0;
  fs::path png;
};

Built build(const ProofCase& pc) {
  Built b;
  const Scene scene = proofScene(pc);
  ProgramOptions options;
  options.calls.glu = pc.glu;
  const std::string program = cProgram(scene, options);
  b.sourceBytes = program.size();
  const fs::path c = kWorkDir / (pc.name + ".c"), exe = kWorkDir / pc.name,
                 log = kWorkDir / (pc.name + ".log");
  b.png = kWorkDir / (pc.name + ".png");
  {
    std::ofstream out(c);
    out << program;
    if (!out.good()) {
      b.failure = "cannot write " + c.string();
      return b;
    }
  }
  fs::remove(b.png);
  auto start = std::chrono::steady_clock::now();
  if (shell(fmt::format("{} -std=c99 -O1 -Wall -Werror=implicit-function-declaration '{}' -o "
                        "'{}' $(pkg-config --cflags --libs osmesa glu) -lm",
                        compiler(), c.string(), exe.string()),
            log) != 0) {
    b.failure = "compiling " + c.string() + " failed:\n" + readText(log);
    return b;
  }
  b.compileSeconds = seconds(start);
  start = std::chrono::steady_clock::now();
  if (shell(fmt::format("'{}' '{}'", exe.string(), b.png.string()), log) != 0) {
    b.failure = "running " + exe.string() + " failed:\n" + readText(log);
    return b;
  }
  b.runSeconds = seconds(start);
  b.ok = true;
  return b;
}

class Proof : public WorkDir, public ::testing::WithParamInterface<ProofCase> {
 public:
  // Compiling dominates: build the programs of every selected case up front, as many at a time
  // as there are cores, while the tests compare the ones that are done.
  static void SetUpTestSuite() {
    fs::create_directories(kWorkDir);
    const ::testing::TestSuite* suite = ::testing::UnitTest::GetInstance()->current_test_suite();
    static std::counting_semaphore<64> slots(
        std::clamp<std::ptrdiff_t>(std::thread::hardware_concurrency(), 1, 64));
    for (const ProofCase& pc : proofCases()) {
      bool selected = false;
      for (int i = 0; suite != nullptr && i < suite->total_test_count(); ++i) {
        const std::string n = suite->GetTestInfo(i)->name();
        selected = selected ||
                   (suite->GetTestInfo(i)->should_run() && n.substr(n.find('/') + 1) == pc.name);
      }
      if (!selected) continue;
      builds()[pc.name] = std::async(std::launch::async, [pc] {
                            slots.acquire();
                            Built b;
                            try {
                              b = build(pc);
                            } catch (const std::exception& e) {
                              b.failure = e.what();
                            }
                            slots.release();
                            return b;
                          }).share();
    }
  }
  static void TearDownTestSuite() { builds().clear(); }
  static std::map<std::string, std::shared_future<Built>>& builds() {
    static std::map<std::string, std::shared_future<Built>> b;
    return b;
  }
};

TEST_P(Proof, GeneratedProgramDrawsWhatTheRendererDraws) {
  const ProofCase& pc = GetParam();
  const Scene scene = proofScene(pc);
  const std::vector<std::string> notes = substitutions(scene);
  const Image ours = raster::render(representable(scene));
  ASSERT_EQ(builds().count(pc.name), 1u);
  const Built b = builds()[pc.name].get();
  ASSERT_TRUE(b.ok) << b.failure;

  const Image mesa = readPng(b.png);
  ASSERT_EQ(mesa.width(), ours.width());
  ASSERT_EQ(mesa.height(), ours.height());
  long covered = 0, coverageDiffers = 0;
  std::vector<bool> both(std::size_t(ours.width()) * std::size_t(ours.height()));
  for (int y = 0; y < ours.height(); ++y) {
    for (int x = 0; x < ours.width(); ++x) {
      const bool a = ours.at(x, y).a != 0, m = mesa.at(x, y).a != 0;
      covered += a || m;
      coverageDiffers += a != m;
      both[std::size_t(y * ours.width() + x)] = a && m;
    }
  }
  const ImageDiff d = compareImages(ours, mesa, 1, both);
  if (const char* dir = std::getenv("LIGHTLAB_CODEGEN_IMAGES")) {
    writePng(ours, fmt::format("{}/{}_lightlab.png", dir, pc.name));
    writePng(mesa, fmt::format("{}/{}_program.png", dir, pc.name));
    writePng(diffImage(ours, mesa), fmt::format("{}/{}_diff.png", dir, pc.name));
  }
  std::printf(
      "%-25s %s %dx%d %4zu KiB of C, cc %.1f s, run %.1f s | covered %6ld, coverage differs %ld, "
      "max error %d, %ld over 1, %.2f%% exact%s\n",
      pc.name.c_str(), pc.glu ? "glu  " : "exact", scene.width, scene.height, b.sourceBytes / 1024,
      b.compileSeconds, b.runSeconds, covered, coverageDiffers, d.maxError, d.pixelsOverTolerance,
      100.0 * d.fractionExact, notes.empty() ? "" : " (vs Gouraud/OpenGL substitute)");
  EXPECT_EQ(coverageDiffers, 0) << describe(d);
  EXPECT_LE(d.pixelsOverTolerance, pc.outliers) << describe(d);
  if (pc.outliers == 0) {
    EXPECT_LE(d.maxError, 1) << describe(d);
  }
  EXPECT_GE(d.fractionExact, 0.995) << describe(d);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Proof, ::testing::ValuesIn(proofCases()),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace lightlab::codegen
