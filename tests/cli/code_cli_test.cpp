// End-to-end tests of `lightlab code`: the C program it writes compiles with the system compiler,
// runs through OSMesa and draws what `lightlab render` draws; errors exit 2 and name the file.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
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

TEST(CliCode, BadSceneExits2AndNamesTheFile) {
  const Outcome r = lightlab({"code", "bad_scene_range.json"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad_scene_range.json:"), std::string::npos) << r.err;
}

}  // namespace
