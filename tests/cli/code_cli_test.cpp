// End-to-end tests of `lightlab code`: the C program it writes compiles with the system compiler,
// runs through OSMesa and draws what `lightlab render` draws; the POV-Ray scene (--pov) renders
// with povray and covers what `lightlab render` covers; errors exit 2 and name the file.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "run_lightlab.h"

namespace {

namespace fs = std::filesystem;

TEST(CliCode, ProgramCompilesRunsAndDrawsWhatRenderDraws) {
  const fs::path dir =
      fs::temp_directory_path() / ("lightlab-cli-code-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = LIGHTLAB_EXAMPLES_DIR "/lecture/13c_spot_light.json";
  // The example is lit per pixel, which OpenGL 1.x cannot do: both draw it with Gouraud.
  Outcome r = lightlab({"code", scene, "--size", "160x120", "--shading", "gouraud", "-o",
                        (dir / "spot.c").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  r = lightlab({"render", scene, "--size", "160x120", "--shading", "gouraud", "-o",
                (dir / "render.png").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string build = "cd '" + dir.string() +
                            "' && cc -std=c99 -O1 spot.c -o spot $(pkg-config --cflags --libs "
                            "osmesa glu) -lm && ./spot mesa.png";
  ASSERT_EQ(std::system(build.c_str()), 0) << build;
  const lightlab::ImageDiff d = lightlab::compareImages(lightlab::readPng(dir / "render.png"),
                                                        lightlab::readPng(dir / "mesa.png"), 1);
  EXPECT_TRUE(d.withinTolerance()) << lightlab::describe(d);
  fs::remove_all(dir);
}

TEST(CliCode, CallsOnlyPrintsTheLightingCalls) {
  const Outcome r =
      lightlab({"code", LIGHTLAB_EXAMPLES_DIR "/lecture/13c_spot_light.json", "--calls-only"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("glLightf(GL_LIGHT0, GL_SPOT_CUTOFF"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("glEnable(GL_LIGHT0);"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("OSMesaCreateContextExt"), std::string::npos);
  EXPECT_NE(r.err.find("lightlab: note: "), std::string::npos) << "Phong is not OpenGL 1.x";
}

// `lightlab code --pov` on the default scene, rendered by the real povray with the options the
// file's second line gives, covers the pixels `lightlab render` covers (clear alpha 0 marks
// them): all but silhouette pixels, where a ray through the pixel centre and our top-left rule
// may disagree.
TEST(CliCode, PovSceneRendersWithPovrayAndCoversWhatRenderCovers) {
  if (std::system("command -v povray >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "povray (Debian povray) is not installed";
  }
  const fs::path dir =
      fs::temp_directory_path() / ("lightlab-cli-code-pov-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string clear = "clear_color=[0.1,0.1,0.12,0]";
  Outcome r = lightlab(
      {"code", "--pov", "--size", "256x192", "--set", clear, "-o", (dir / "scene.pov").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("lightlab: note: Textures: not exported"), std::string::npos) << r.err;
  r = lightlab({"render", "--size", "256x192", "--set", clear, "--alpha", "-o",
                (dir / "render.png").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  // The render command is the file's second line: "// Render: povray +Iscene.pov ...".
  std::ifstream pov(dir / "scene.pov");
  std::string line;
  std::getline(pov, line);
  std::getline(pov, line);
  const std::string prefix = "// Render: ";
  ASSERT_EQ(line.rfind(prefix, 0), 0u) << line;
  EXPECT_NE(line.find("+W256 +H192"), std::string::npos) << line;
  EXPECT_NE(line.find("+UA"), std::string::npos) << line;
  const std::string run =
      "cd '" + dir.string() + "' && " + line.substr(prefix.size()) + " +WT1 >povray.log 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << run;
  const lightlab::Image ours = lightlab::readPng(dir / "render.png");
  const lightlab::Image theirs = lightlab::readPng(dir / "scene.png");
  ASSERT_EQ(theirs.width(), 256);
  ASSERT_EQ(theirs.height(), 192);
  long covered = 0, differ = 0, offSilhouette = 0;
  for (int y = 0; y < 192; ++y) {
    for (int x = 0; x < 256; ++x) {
      const bool c = ours.at(x, y).a != 0;
      covered += c;
      if (c == (theirs.at(x, y).a != 0)) continue;
      ++differ;
      bool in = false, out = false;  // a silhouette pixel: both kinds in its 3×3 neighbourhood
      for (int v = std::max(y - 1, 0); v <= std::min(y + 1, 191); ++v) {
        for (int u = std::max(x - 1, 0); u <= std::min(x + 1, 255); ++u) {
          (ours.at(u, v).a != 0 ? in : out) = true;
        }
      }
      offSilhouette += !(in && out);
    }
  }
  EXPECT_GT(covered, 256 * 192 / 4);
  EXPECT_EQ(offSilhouette, 0) << differ << " of " << covered << " differ";
  EXPECT_LE(differ, covered / 1000) << differ << " of " << covered << " differ";
  fs::remove_all(dir);
}

TEST(CliCode, PovWithCOnlyOptionsExits2AndSaysWhich) {
  for (const char* option : {"--calls-only", "--all", "--exact-matrices"}) {
    const Outcome r = lightlab({"code", "--pov", option});
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_NE(r.err.find(std::string(option) + " excludes --pov"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
  }
}

TEST(CliCode, BadSceneExits2AndNamesTheFile) {
  const Outcome r = lightlab({"code", "bad_scene_range.json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad_scene_range.json:"), std::string::npos) << r.err;
}

}  // namespace
