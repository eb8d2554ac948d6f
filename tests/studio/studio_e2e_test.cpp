// lightlab-studio end to end, under Xvfb with Mesa: scripted parameter changes go through the
// same code paths as the widgets, and the screenshots must show the expected change (pixel
// probes with the tolerances stated at each check). Also: a saved scene rendered by
// `lightlab render` equals the studio's view, the generated C program run through Mesa draws
// it, and the GPU view agrees with the CPU view. With LIGHTLAB_UPDATE_DOCS=1 the window
// screenshots are copied to docs/studio/ (review them before committing).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/vec4.hpp>

#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string err, out;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path workDir(const std::string& test) {
  const fs::path dir = fs::path(LIGHTLAB_STUDIO_WORK_DIR) / test;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs a shell command line with stdout and stderr to files in dir.
Outcome shell(const fs::path& dir, const std::string& command) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string line = fmt::format("cd '{}' && {} > '{}' 2> '{}'", dir.string(), command,
                                       out.string(), err.string());
  const int raw = std::system(line.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// The studio on its own X server: a distinct starting display per test, -a moves past busy ones.
// The outcome's status is the studio's own, written by the shell that ran it: xvfb-run's exit
// status is not, as xvfb-run turns a failure to clean its temporary directory into exit 5 (CI saw
// it once, after the studio had exited 2 as it should).
Outcome studio(const fs::path& dir, const std::string& script, int display) {
  std::ofstream(dir / "script.txt") << script;
  fs::remove(dir / "status.txt");
  Outcome r = shell(dir, fmt::format("xvfb-run -a -n {} -s '-screen 0 1600x1000x24' sh -c "
                                     "'\"$0\" --script script.txt --quit-after-script --timeout "
                                     "300; echo $? > status.txt' '{}'",
                                     display, LIGHTLAB_STUDIO_BINARY));
  const std::string status = slurp(dir / "status.txt");
  if (!status.empty()) r.status = std::stoi(status);
  return r;
}

void haveXvfb() {
  ASSERT_EQ(std::system("command -v xvfb-run > /dev/null"), 0)
      << "xvfb-run is missing: scripts/install-deps.sh installs xvfb and xauth";
}

glm::ivec4 px(const Image& img, int x, int y) {
  return glm::ivec4(img.at(x, y));
}

double meanAbsDiff(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  double sum = 0;
  long n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const glm::ivec4 d = glm::abs(px(a, x, y) - px(b, x, y));
      sum += d.r + d.g + d.b;
      ++n;
    }
  }
  return sum / (3.0 * static_cast<double>(n));
}

void copyToDocs(const fs::path& from, const std::string& name) {
  const char* update = std::getenv("LIGHTLAB_UPDATE_DOCS");
  if (update == nullptr || std::string(update) != "1") return;
  const fs::path to = fs::path(LIGHTLAB_DOCS_DIR) / "studio" / name;
  fs::create_directories(to.parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

// Demo 1: each kind of call changes the picture as the equation says.
TEST(StudioE2E, LightsAndMaterialsDemoFollowsTheCalls) {
  haveXvfb();
  const fs::path dir = workDir("lights");
  const Outcome r = studio(dir, R"(demo lights
renderer cpu
screenshot view base.png
screenshot window window.png
set lights[0].diffuse 1 0 0 1
set lights[0].specular 0 0 0 1
screenshot view red.png
set lights[0].enabled off
screenshot view ambient_only.png
set light_model.ambient 0 0 0 1
screenshot view black.png
set lights[0].enabled on
set lights[0].diffuse 1 1 1 1
preset both "polished silver"
set objects[0].front_material.shininess 128
screenshot view silver.png
print objects[0].front_material.shininess
set objects[0].front_material.diffuse 0.5 0.5 0.5 0.4
screenshot view translucent.png
)",
                           120);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "objects[0].front_material.shininess = 128\n");
  const Image base = readPng(dir / "base.png"), red = readPng(dir / "red.png");
  const Image amb = readPng(dir / "ambient_only.png"), black = readPng(dir / "black.png");
  ASSERT_EQ(base.width(), 640);
  ASSERT_EQ(base.height(), 480);
  // (320, 260) is on the teapot's body; (10, 10) is background.
  const glm::ivec4 lit = px(base, 320, 260);
  EXPECT_GT(lit.r, 120) << "brass under a white light";
  const glm::ivec4 r0 = px(red, 320, 260);
  EXPECT_GT(r0.r, 100);
  EXPECT_LE(r0.g, 12) << "a red light on brass: only the global ambient's green is left";
  // Light 0 off: emission (0) + global ambient 0.2 × brass ambient (0.329412, 0.223529,
  // 0.027451) = (16.8, 11.4, 1.4) in 8 bits: every teapot pixel the same, within 1.
  const glm::ivec4 a0 = px(amb, 320, 260);
  EXPECT_NEAR(a0.r, 17, 1);
  EXPECT_NEAR(a0.g, 11, 1);
  EXPECT_NEAR(a0.b, 1, 1);
  EXPECT_EQ(px(amb, 250, 200), a0);
  // No light at all: the teapot is black on the clear colour (0.12, 0.12, 0.14).
  EXPECT_EQ(px(black, 320, 260), glm::ivec4(0, 0, 0, 255));
  EXPECT_EQ(px(black, 10, 10), glm::ivec4(31, 31, 36, 255));
  // Silver with the tightest highlight is grey-ish: r ≈ g ≈ b wherever lit.
  const glm::ivec4 s = px(readPng(dir / "silver.png"), 320, 260);
  EXPECT_NEAR(s.r, s.g, 3);
  EXPECT_NEAR(s.g, s.b, 3);
  // A screenshot is opaque, as the CLI's pictures are (a diffuse alpha of 0.4 lights the
  // teapot's framebuffer alpha to 102, which every viewer would show as a pale teapot).
  EXPECT_EQ(px(readPng(dir / "translucent.png"), 320, 260).a, 255);
  copyToDocs(dir / "window.png", "lights-materials.png");
}

// The saved scene renders identically with `lightlab render`; the C program run through Mesa
// draws the same picture; the GPU renderer agrees with the CPU renderer.
TEST(StudioE2E, SavedSceneCodeAndGpuMatchTheView) {
  haveXvfb();
  const fs::path dir = workDir("save");
  std::string script = R"(demo lights
renderer cpu
shape torus
preset front "polished gold"
preset back ruby
set light_model.two_side on
set lights[1].enabled on
set lights[1].diffuse 0 0.4 1 1
set lights[1].position -3 1 2 1
set lights[1].linear_attenuation 0.1
orbit 40 25 4
screenshot view gouraud_cpu.png
save-scene gouraud.json
save-code gouraud.c
renderer gpu
screenshot view gouraud_gpu.png
set shading phong
screenshot view phong_gpu.png
renderer cpu
screenshot view phong_cpu.png
save-scene phong.json
model "@MODELS@/cube.obj"
orbit 30 30 5
screenshot view model_cpu.png
save-scene model.json
)";
  script.replace(script.find("@MODELS@"), 8, LIGHTLAB_MODELS_DIR);
  const Outcome r = studio(dir, script, 130);
  ASSERT_EQ(r.status, 0) << r.err;

  // lightlab render of the saved files: the same CPU renderer, the same pixels.
  for (const char* name : {"gouraud", "phong", "model"}) {
    SCOPED_TRACE(name);
    const Outcome render = shell(
        dir, fmt::format("'{}' render {}.json -o {}_render.png", LIGHTLAB_BINARY, name, name));
    ASSERT_EQ(render.status, 0) << render.err;
    const ImageDiff d = compareImages(readPng(dir / fmt::format("{}_cpu.png", name)),
                                      readPng(dir / fmt::format("{}_render.png", name)), 0);
    EXPECT_EQ(d.maxError, 0) << describe(d);
  }

  // The generated C program, compiled and run through OSMesa: Mesa's fixed-function pipeline
  // against our CPU renderer, the rasterizer's tolerance (max error 1/255).
  const Outcome cc = shell(dir,
                           "cc -std=c99 -O1 gouraud.c -o gouraud_prog "
                           "$(pkg-config --cflags --libs osmesa glu) -lm");
  ASSERT_EQ(cc.status, 0) << cc.err;
  const Outcome prog = shell(dir, "./gouraud_prog gouraud_mesa.png");
  ASSERT_EQ(prog.status, 0) << prog.err;
  const ImageDiff mesa =
      compareImages(readPng(dir / "gouraud_cpu.png"), readPng(dir / "gouraud_mesa.png"), 1);
  EXPECT_TRUE(mesa.withinTolerance()) << describe(mesa);
  std::printf("studio view vs its C program through Mesa: %s\n", describe(mesa).c_str());

  // GPU vs CPU: llvmpipe's GLSL pow/rsqrt are approximations: 2/255, as in gpu_test.
  for (const char* name : {"gouraud", "phong"}) {
    SCOPED_TRACE(name);
    const ImageDiff d = compareImages(readPng(dir / fmt::format("{}_cpu.png", name)),
                                      readPng(dir / fmt::format("{}_gpu.png", name)), 2);
    EXPECT_TRUE(d.withinTolerance()) << describe(d);
    std::printf("%s: studio GPU view vs CPU view: %s\n", name, describe(d).c_str());
  }
}

// Demo 2: a light after gluLookAt stays in the world when the eye moves; before it, it moves
// with the eye; after the model transform, it turns with the object. Seen in the world view,
// whose observer camera does not move.
TEST(StudioE2E, LightPositioningDemoMovesLightsWithWhatTheyAreFixedTo) {
  haveXvfb();
  const fs::path dir = workDir("positioning");
  const Outcome r = studio(dir, R"(demo positioning
renderer cpu
space world
screenshot view world_0.png 0
screenshot window window.png
eye-angle 90
screenshot view world_90.png 0
space eye
eye-angle 0
screenshot view eye_0.png 0
eye-angle 90
screenshot view eye_90.png 0
space object
eye-angle 0
object-angle 0
screenshot view object_0.png 0
object-angle 120
screenshot view object_120.png 0
space world
set lights[0].type directional
screenshot window directional.png
)",
                           140);
  ASSERT_EQ(r.status, 0) << r.err;
  auto img = [&](const char* n) { return readPng(dir / n); };
  // The floor, seen from the observer: x in [180, 500), y in [150, 350) of 520 × 400.
  auto floorDiff = [&](const char* a, const char* b) {
    return meanAbsDiff(img(a), img(b), 180, 150, 500, 350);
  };
  const double world = floorDiff("world_0.png", "world_90.png");
  const double eye = floorDiff("eye_0.png", "eye_90.png");
  const double object = floorDiff("object_0.png", "object_120.png");
  std::printf(
      "floor change when the eye turns 90 degrees: world light %.3f, eye light %.3f; "
      "when the object turns 120 degrees: object light %.3f (mean levels)\n",
      world, eye, object);
  EXPECT_LT(world, 0.05) << "a world light must not move with the eye";
  EXPECT_GT(eye, 2.0) << "an eye light must move with the eye";
  EXPECT_GT(object, 2.0) << "an object light must turn with the object";
  // The light's gizmo (yellow) is drawn over the world view.
  const Image w = img("window.png");
  int yellow = 0;
  for (int y = 40; y < 480; ++y) {
    for (int x = 0; x < 530; ++x) {
      const glm::ivec4 c = px(w, x, y);
      yellow += (c.r > 220 && c.g > 190 && c.b < 120) ? 1 : 0;
    }
  }
  EXPECT_GT(yellow, 30) << "no light gizmo in the world view";
  copyToDocs(dir / "window.png", "light-positioning.png");
  copyToDocs(dir / "directional.png", "light-positioning-directional.png");
}

// Demo 3: flat shading has one colour per triangle; finer tessellation brings Gouraud towards
// Phong (the Mach bands fade).
TEST(StudioE2E, ShadingModelsDemoShowsFacetsAndMachBands) {
  haveXvfb();
  const fs::path dir = workDir("shading");
  const Outcome r = studio(dir, R"(demo shading
renderer cpu
tessellation 8
screenshot view flat_8.png 0
screenshot view gouraud_8.png 2
screenshot view phong_8.png 3
tessellation 64
screenshot view gouraud_64.png 2
screenshot view phong_64.png 3
tessellation 12
overlay wireframe on
screenshot window window.png
)",
                           150);
  ASSERT_EQ(r.status, 0) << r.err;
  auto img = [&](const std::string& n) { return readPng(dir / n); };
  auto colours = [](const Image& i) {
    std::set<std::uint32_t> s;
    for (const glm::u8vec4& p : i.pixels()) s.insert(p.r | (p.g << 8u) | (p.b << 16u));
    return s.size();
  };
  const std::size_t flat = colours(img("flat_8.png")), gouraud = colours(img("gouraud_8.png"));
  // 8 slices × 4 stacks: 48 triangles, about half of them facing the camera, + background.
  EXPECT_LE(flat, 49u);
  EXPECT_GT(gouraud, 20 * flat);
  const double coarse = meanAbsDiff(img("gouraud_8.png"), img("phong_8.png"), 0, 0, 300, 300);
  const double fine = meanAbsDiff(img("gouraud_64.png"), img("phong_64.png"), 0, 0, 300, 300);
  std::printf(
      "mean |Gouraud - Phong|: %.3f levels at 8 slices, %.3f at 64; flat shows %zu "
      "colours, Gouraud %zu\n",
      coarse, fine, flat, gouraud);
  EXPECT_GT(coarse, 4.0 * fine);
  copyToDocs(dir / "window.png", "shading-models.png");
}

// ---- As a user acts: real mouse and keyboard events (xdotool) on the studio's X window. ----
//
// The studio runs a setup script that ends with `echo ready` and `locate` lines (where widgets
// and views were drawn), then stays interactive; session.sh waits for "ready", then runs the
// test's actions: shell lines that use the helpers below, with the window's coordinates from
// the locate lines. Screenshots come from the studio's own `s` key (studio-DEMO-N.png and
// studio-DEMO-N-window.png). The session ends with the Esc key, which quits the studio. The
// waits are upper bounds for the sanitizer build on a busy machine (the interreflection demo's
// setup, 80 frames of radiosity, path tracing and photon tracing, took over 30 s under ASan).
constexpr const char* kSessionHelpers = R"(set -u
"$STUDIO" --size 1500x900 --timeout 150 --script setup.txt > studio.out 2> studio.err &
pid=$!
wid=$(xdotool search --sync --name '^lightlab studio$' | head -1)
for i in $(seq 1 2400); do grep -q '^ready$' studio.out && break; sleep 0.05; done
grep -q '^ready$' studio.out || { echo "no ready from the setup script" >&2; kill $pid; exit 90; }
sleep 0.5
# x y of the centre of a located widget or view, offset by $2 $3
at() { awk -v k="$1 " -v dx="${2:-0}" -v dy="${3:-0}" \
  'index($0, k) == 1 { printf "%d %d", $2 + $4 / 2 + dx, $3 + $5 / 2 + dy; exit }' studio.out; }
move() { xdotool mousemove --window "$wid" -- $1 $2; sleep 0.2; }
# drag X Y DX DY: press at X Y, move by DX DY in ten steps, release
drag() {
  move $1 $2; xdotool mousedown 1; sleep 0.2
  for k in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove --window "$wid" -- $(( $1 + $3 * k / 10 )) $(( $2 + $4 * k / 10 ))
    sleep 0.05
  done
  sleep 0.2; xdotool mouseup 1; sleep 0.4
}
# doubleclick X Y: two presses 0.16 s apart, in separate frames (ImGui sees one press a frame)
# and within ImGui's 0.3 s double-click time: one xdotool chain (each start of xdotool can take
# a tenth of a second on a busy machine)
doubleclick() {
  move $1 $2
  xdotool mousedown 1 sleep 0.04 mouseup 1 sleep 0.12 mousedown 1 sleep 0.04 mouseup 1
  sleep 0.4
}
wheel() { move $1 $2; for k in $(seq 1 $3); do xdotool click 4; sleep 0.1; done; sleep 0.4; }
typed() { xdotool type --delay 200 "$1"; sleep 0.4; }
# key NAME: held for 0.15 s as a hand would (ImGui 1.86 reads keys held at a frame's start)
key() { xdotool keydown "$1" sleep 0.15 keyup "$1"; sleep 0.5; }
# shot FILE: press s, wait for the window screenshot, name the pair FILE.png, FILE-window.png
n=0
shot() {
  xdotool key s
  for i in $(seq 1 200); do ls studio-*-$n-window.png > /dev/null 2>&1 && break; sleep 0.05; done
  local v=$(ls studio-*-$n.png 2> /dev/null | head -1)
  [ -n "$v" ] || { echo "shot $1: no screenshot $n" >&2; return 1; }
  echo "$1 ${v%.png}" >> shots.txt
  mv "$v" "$1.png"; mv "${v%.png}-window.png" "$1-window.png"; n=$((n + 1))
}
)";

// Runs the studio on its own X server with `setup` (a script; `echo ready` is appended) and then
// `actions` (shell lines, see kSessionHelpers); the outcome's status is the studio's.
Outcome interactive(const fs::path& dir, const std::string& setup, const std::string& actions,
                    int display) {
  std::ofstream(dir / "setup.txt") << setup << "echo ready\n";
  std::ofstream(dir / "session.sh")
      << kSessionHelpers << actions << "\nkey Escape\nwait $pid\necho $? > status.txt\n";
  Outcome r = shell(dir, fmt::format("STUDIO='{}' xvfb-run -a -n {} -s '-screen 0 1600x1000x24' "
                                     "bash session.sh",
                                     LIGHTLAB_STUDIO_BINARY, display));
  r.out = slurp(dir / "studio.out");
  r.err += slurp(dir / "studio.err");
  const std::string status = slurp(dir / "status.txt");
  r.status = status.empty() ? -1 : std::stoi(status);
  return r;
}

void haveXdotool() {
  ASSERT_EQ(std::system("command -v xdotool > /dev/null"), 0)
      << "xdotool is missing: scripts/install-deps.sh installs it";
}

// The rectangle `key` was drawn at, from the locate lines on the studio's stdout.
struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};
Rect located(const std::string& out, const std::string& key, int occurrence = 0) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + " ", 0) == 0 && occurrence-- == 0) {
      Rect r;
      std::istringstream(line.substr(key.size())) >> r.x >> r.y >> r.w >> r.h;
      return r;
    }
  }
  ADD_FAILURE() << "no locate line for " << key << " in:\n" << out;
  return {};
}

Image crop(const Image& img, const Rect& r) {
  Image out(r.w, r.h);
  for (int y = 0; y < r.h; ++y) {
    for (int x = 0; x < r.w; ++x) out.at(x, y) = img.at(r.x + x, r.y + y);
  }
  return out;
}

double meanDiff(const Image& a, const Image& b) {
  return meanAbsDiff(a, b, 0, 0, std::min(a.width(), b.width()), std::min(a.height(), b.height()));
}

// Dragging a picture turns its camera; the wheel zooms; in the positioning demo a drag that
// starts on the light's marker moves the light (the eye view's lighting changes), one that
// starts elsewhere turns the observer (the eye view stays as it is).
TEST(StudioE2E, DraggingAPictureOrbitsItsCameraAndTheWheelZooms) {
  haveXvfb();
  haveXdotool();
  const fs::path dir = workDir("drag");
  const Outcome r = interactive(dir, R"(demo positioning
renderer cpu
frames 3
locate view:world
locate view:eye
locate light:0
demo lights
frames 3
locate view:view
)",
                                R"(
shot before
drag $(at view:view) 120 40
shot dragged
wheel $(at view:view) 3
shot zoomed
key 2
shot pos_before
drag $(at light:0) 0 60
shot pos_light_moved
drag $(at view:world -150 -100) -100 30
shot pos_orbited
)",
                                200);
  ASSERT_EQ(r.status, 0) << r.err;
  auto img = [&](const char* n) { return readPng(dir / (std::string(n) + ".png")); };
  const double dragged = meanDiff(img("before"), img("dragged"));
  const double zoomed = meanDiff(img("dragged"), img("zoomed"));
  std::printf(
      "lights demo: a 120 x 40 px drag changes the view by %.2f levels (mean), three "
      "wheel notches by %.2f\n",
      dragged, zoomed);
  EXPECT_GT(dragged, 2.0) << "dragging the picture must turn the camera";
  EXPECT_GT(zoomed, 2.0) << "the wheel must zoom";

  // The positioning demo: the world view (view 0 of the shots) and the eye view (cut from the
  // window shots).
  const Rect eyeView = located(r.out, "view:eye");
  auto eye = [&](const char* n) {
    return crop(readPng(dir / (std::string(n) + "-window.png")), eyeView);
  };
  const double lightEye = meanDiff(eye("pos_before"), eye("pos_light_moved"));
  const double orbitWorld = meanDiff(img("pos_light_moved"), img("pos_orbited"));
  const double orbitEye = meanDiff(eye("pos_light_moved"), eye("pos_orbited"));
  std::printf(
      "positioning demo: orbiting changes the world view by %.2f levels and the eye view "
      "by %.2f; dragging the light changes the eye view by %.2f\n",
      orbitWorld, orbitEye, lightEye);
  EXPECT_GT(orbitWorld, 2.0) << "dragging the world view must turn the observer";
  EXPECT_EQ(orbitEye, 0.0) << "the observer's camera is not the eye";
  EXPECT_GT(lightEye, 0.5) << "dragging the light's marker must move the light";
}

// Where `shadowed` is darker than `lit` by more than 24 levels (summed over R, G, B): the
// shadow a renderer adds to the local picture.
std::vector<bool> darker(const Image& lit, const Image& shadowed) {
  std::vector<bool> mask(static_cast<std::size_t>(lit.width() * lit.height()));
  for (int y = 0; y < lit.height(); ++y) {
    for (int x = 0; x < lit.width(); ++x) {
      const glm::ivec4 a = px(lit, x, y), b = px(shadowed, x, y);
      mask[static_cast<std::size_t>(y * lit.width() + x)] =
          (a.r + a.g + a.b) - (b.r + b.g + b.b) > 24;
    }
  }
  return mask;
}

std::size_t count(const std::vector<bool>& m) {
  return static_cast<std::size_t>(std::count(m.begin(), m.end(), true));
}

// Of the pixels in a, the share also in b.
double within(const std::vector<bool>& a, const std::vector<bool>& b) {
  std::size_t both = 0;
  for (std::size_t i = 0; i < a.size(); ++i) both += a[i] && b[i];
  return count(a) == 0 ? 0.0 : static_cast<double>(both) / static_cast<double>(count(a));
}

// Demo 4, beyond the local model: the shadow-mapped and the ray-traced pictures show shadows the
// local one lacks, in the same places; dragging the light's marker (a real mouse drag on the
// local picture) moves the light, and the shadows with it.
TEST(StudioE2E, GlobalDemoCastsShadowsThatFollowTheLight) {
  haveXvfb();
  haveXdotool();
  const fs::path dir = workDir("global");
  const Outcome r = interactive(dir, R"(demo global
renderer cpu
frames 3
locate view:local
locate view:map
locate view:ray
locate light:local
)",
                                R"(
sleep 4
shot before
drag $(at light:local) 90 -40
sleep 4
shot moved
)",
                                215);
  ASSERT_EQ(r.status, 0) << r.err;
  auto view = [&](const char* shot, const char* key) {
    return crop(readPng(dir / (std::string(shot) + "-window.png")),
                located(r.out, std::string("view:") + key));
  };
  const Image local = view("before", "local"), map = view("before", "map"),
              ray = view("before", "ray");
  const std::vector<bool> mapShadow = darker(local, map), rayShadow = darker(local, ray);
  const double agree = within(mapShadow, rayShadow);
  std::printf(
      "global demo: shadow maps darken %zu pixels of the local picture, the ray tracer %zu; "
      "%.1f %% of the shadow map's are the ray tracer's too\n",
      count(mapShadow), count(rayShadow), 100.0 * agree);
  EXPECT_GT(count(mapShadow), 2000u) << "the shadow-mapped picture must show shadows";
  EXPECT_GT(count(rayShadow), 2000u) << "the ray-traced picture must show shadows";
  EXPECT_GT(agree, 0.85) << "shadow maps and shadow rays must agree on where the shadows are";

  const Image localMoved = view("moved", "local"), mapMoved = view("moved", "map");
  const std::vector<bool> movedShadow = darker(localMoved, mapMoved);
  const double kept = within(mapShadow, movedShadow);
  std::printf(
      "global demo: after the drag %.2f levels changed (local), %.1f %% of the shadow "
      "stayed\n",
      meanDiff(local, localMoved), 100.0 * kept);
  EXPECT_GT(meanDiff(local, localMoved), 0.5) << "dragging the marker must move the light";
  EXPECT_LT(kept, 0.8) << "the shadows must follow the light";
  copyToDocs(dir / "before-window.png", "global.png");
}

// Demo 5, diffuse interreflection: progressive radiosity lights the ceiling, which the local
// model leaves to its ambient term, and bleeds the red wall onto the floor beside it; a wall's new
// colour (the script's `wall`) is followed by the bleeding (measured after 40 frames, the
// solution partial: red wall 172 135 69, blue wall 159 139 81); keys 4 and 5 leave the demo and
// come back to it; a real drag orbits the box, drawing the same solution from elsewhere.
TEST(StudioE2E, InterreflectionDemoBleedsTheWallsColoursAndFollowsAChange) {
  haveXvfb();
  haveXdotool();
  const fs::path dir = workDir("interreflection");
  const Outcome r = interactive(dir, R"(demo interreflection
renderer cpu
set light_model.ambient 0 0 0 1
frames 40
screenshot view local.png 0
screenshot view red.png 1
wall left 0.1 0.2 0.9
frames 40
screenshot view blue.png 1
locate view:radiosity
locate view:path
locate view:photons
)",
                                R"(
key 4
key 5
sleep 1
shot before
drag $(at view:radiosity) 80 0
sleep 3
shot orbited
)",
                                216);
  ASSERT_EQ(r.status, 0) << r.err;
  const Image local = readPng(dir / "local.png"), red = readPng(dir / "red.png"),
              blue = readPng(dir / "blue.png");
  ASSERT_EQ(red.width(), 340);
  // The ceiling in front of the light quad: no light reaches it directly.
  const glm::ivec4 ceilingLocal = px(local, 170, 22), ceiling = px(red, 170, 22);
  std::printf("interreflection demo: ceiling local %d %d %d, radiosity %d %d %d\n", ceilingLocal.r,
              ceilingLocal.g, ceilingLocal.b, ceiling.r, ceiling.g, ceiling.b);
  EXPECT_EQ(ceilingLocal, glm::ivec4(0, 0, 0, 255)) << "no light reaches the ceiling directly";
  EXPECT_GT(ceiling.r + ceiling.g + ceiling.b, 150) << "interreflection lights it";
  // The floor beside the left wall: red beside a red wall, bluer beside a blue one.
  const glm::ivec4 floorRed = px(red, 34, 327), floorBlue = px(blue, 34, 327);
  std::printf("interreflection demo: floor by the left wall %d %d %d (red wall), %d %d %d (blue)\n",
              floorRed.r, floorRed.g, floorRed.b, floorBlue.r, floorBlue.g, floorBlue.b);
  EXPECT_GT(floorRed.r - floorRed.b, floorBlue.r - floorBlue.b + 15)
      << "the bleeding must follow the wall's colour";
  auto view = [&](const char* shot) {
    return crop(readPng(dir / (std::string(shot) + "-window.png")),
                located(r.out, "view:radiosity"));
  };
  EXPECT_GT(meanDiff(view("before"), view("orbited")), 2.0) << "the drag must orbit the box";
  // The path tracer's picture converges beside it: the ceiling lit there too; the photon map's
  // photons are dots over the dimmed local picture.
  const Image path = crop(readPng(dir / "before-window.png"), located(r.out, "view:path"));
  // A few paths a pixel when the machine is slow: a block of the ceiling, not one noisy pixel.
  double pathCeiling = 0.0;
  for (int y = 12; y < 29; ++y) {
    for (int x = 100; x < 240; ++x) {
      const glm::ivec4 p = px(path, x, y);
      pathCeiling += (p.r + p.g + p.b) / (17.0 * 140.0);
    }
  }
  std::printf("interreflection demo: path-traced ceiling r+g+b %.1f (the block's mean)\n",
              pathCeiling);
  EXPECT_GT(pathCeiling, 100.0) << "path-traced ceiling";
  const Image photons = crop(readPng(dir / "before-window.png"), located(r.out, "view:photons"));
  int dots = 0;
  for (int y = 0; y < photons.height(); ++y) {
    for (int x = 0; x < photons.width(); ++x) {
      const glm::ivec4 p = px(photons, x, y);
      dots += p.r + p.g + p.b > 300;
    }
  }
  std::printf("interreflection demo: %d bright photon pixels\n", dots);
  EXPECT_GT(dots, 3000) << "the photons must be drawn";
  copyToDocs(dir / "before-window.png", "interreflection.png");
}

// Red pixels (the status line's error colour) in the status line of a window shot.
int redPixels(const Image& window, const Rect& status) {
  int n = 0;
  for (int y = status.y; y < status.y + status.h; ++y) {
    for (int x = status.x; x < status.x + status.w; ++x) {
      const glm::ivec4 c = px(window, x, y);
      n += (c.r > 180 && c.g < 150 && c.b < 140 && c.r > c.g + 60) ? 1 : 0;
    }
  }
  return n;
}

// The demo a shot of the session was taken in (shots.txt: "NAME studio-DEMO-N").
std::string demoOfShot(const fs::path& dir, const std::string& name) {
  std::istringstream in(slurp(dir / "shots.txt"));
  std::string n, file;
  while (in >> n >> file) {
    if (n == name) return file.substr(7, file.rfind('-') - 7);
  }
  return "";
}

// Double-click GL_SPOT_CUTOFF and type 95: nothing is applied while typing (not 9, which OpenGL
// takes), Enter refuses 95 with the reason on the status line and leaves the field; Esc drops
// what was typed and the error; a valid number applies on Enter.
TEST(StudioE2E, TypedNumbersApplyOnEnterNotKeystrokeByKeystroke) {
  haveXvfb();
  haveXdotool();
  const fs::path dir = workDir("typing");
  const Outcome r = interactive(dir, R"(demo lights
renderer cpu
frames 3
locate lights[0].spot_cutoff
locate status
)",
                                R"(
shot base
doubleclick $(at lights[0].spot_cutoff)
typed 95
key Return
shot entered
doubleclick $(at lights[0].spot_cutoff)
typed 7
key Escape
shot escaped
doubleclick $(at lights[0].spot_cutoff)
typed 45
key Return
shot applied
typed 2
shot page
)",
                                210);
  ASSERT_EQ(r.status, 0) << r.err;
  auto img = [&](const std::string& n) { return readPng(dir / (n + ".png")); };
  const Image base = img("base");
  const Rect status = located(r.out, "status");
  EXPECT_EQ(compareImages(base, img("entered"), 0).maxError, 0)
      << "typing 95 then Enter must change nothing (neither 9 nor 95 is applied)";
  EXPECT_GT(redPixels(img("entered-window"), status), 20) << "95 is refused on the status line";
  EXPECT_EQ(compareImages(base, img("escaped"), 0).maxError, 0) << "Esc drops the typed 7";
  EXPECT_EQ(redPixels(img("escaped-window"), status), 0) << "Esc clears the error";
  const double applied = meanDiff(base, img("applied"));
  std::printf("typed 45 + Enter: the view changes by %.2f levels (mean)\n", applied);
  EXPECT_GT(applied, 1.0) << "a valid typed number applies on Enter";
  EXPECT_EQ(demoOfShot(dir, "page"), "positioning")
      << "after Enter, the key 2 is a shortcut again, not a digit in the field";
}

// The keys: 1 2 3 switch demos, r resets the demo, h shows the help, s takes the screenshots
// every check here reads, Esc quits (the session's last key; exit status 0, not --timeout's 3).
TEST(StudioE2E, KeyboardShortcutsSwitchDemosResetHelpAndQuit) {
  haveXvfb();
  haveXdotool();
  const fs::path dir = workDir("keys");
  const Outcome r = interactive(dir, R"(demo lights
renderer cpu
frames 3
locate view:view
)",
                                R"(
shot base
drag $(at view:view) 100 0
shot dragged
typed r
shot reset
typed 3
shot shading
typed 2
shot positioning
typed 1
shot lights
typed h
shot help
typed h
)",
                                220);
  ASSERT_EQ(r.status, 0) << "Esc must quit the studio: " << r.err;
  auto img = [&](const std::string& n) { return readPng(dir / (n + ".png")); };
  EXPECT_GT(meanDiff(img("base"), img("dragged")), 2.0);
  EXPECT_EQ(compareImages(img("base"), img("reset"), 0).maxError, 0) << "r: back to the defaults";
  EXPECT_EQ(demoOfShot(dir, "reset"), "lights");
  EXPECT_EQ(demoOfShot(dir, "shading"), "shading");
  EXPECT_EQ(demoOfShot(dir, "positioning"), "positioning");
  EXPECT_EQ(demoOfShot(dir, "lights"), "lights");
  const double help = meanDiff(img("lights-window"), img("help-window"));
  std::printf("the help window changes the window by %.2f levels (mean)\n", help);
  EXPECT_GT(help, 1.0) << "h: the help window";
  copyToDocs(dir / "help-window.png", "help.png");
}

// The difference view's comparison line wraps under the picture (the panel beside it stays);
// a status message takes the line kept for it (nothing under it moves).
TEST(StudioE2E, TheDifferenceViewAndStatusMessagesLeaveTheLayoutInPlace) {
  haveXvfb();
  haveXdotool();
  const fs::path dir = workDir("layout");
  const Outcome r = interactive(dir, R"(demo lights
renderer cpu
frames 3
locate lights[0].spot_cutoff
locate view:view
difference on
frames 3
locate lights[0].spot_cutoff
difference off
frames 3
)",
                                R"(
shot quiet
shot said
)",
                                230);
  ASSERT_EQ(r.status, 0) << r.err;
  const Rect before = located(r.out, "lights[0].spot_cutoff");
  const Rect after = located(r.out, "lights[0].spot_cutoff", 1);
  EXPECT_EQ(after.x, before.x) << "the difference view moved the panel";
  EXPECT_EQ(after.y, before.y);
  // The second window shot has the first one's message on the status line.
  const Rect view = located(r.out, "view:view");
  const ImageDiff d = compareImages(crop(readPng(dir / "quiet-window.png"), view),
                                    crop(readPng(dir / "said-window.png"), view), 0);
  EXPECT_EQ(d.maxError, 0) << "a status message moved the view: " << describe(d);
}

TEST(StudioE2E, ScriptErrorsSayWhereAndWhat) {
  haveXvfb();
  const fs::path dir = workDir("errors");
  Outcome r = studio(dir, "demo lights\n\nset lights[0].spot_cutoff 95\nquit\n", 160);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("script.txt:3: lights[0].spot_cutoff: GL_SPOT_CUTOFF = 95 is invalid: "
                       "expected [0, 90] or 180"),
            std::string::npos)
      << r.err;
  r = studio(dir, "demo shading\ntessellation 2\n", 165);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("script.txt:2: tessellation: 2 is outside [3, 128]"), std::string::npos)
      << r.err;
  r = studio(dir, "dmeo lights\n", 170);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("script.txt:1: unknown command \"dmeo\""), std::string::npos) << r.err;
  // No X server: a clear message, exit status 1.
  r = shell(dir, fmt::format("env -u DISPLAY -u WAYLAND_DISPLAY '{}' --timeout 5",
                             LIGHTLAB_STUDIO_BINARY));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("lightlab-studio: cannot open a window"), std::string::npos) << r.err;
  r = shell(dir, fmt::format("'{}' --script missing.txt", LIGHTLAB_STUDIO_BINARY));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("missing.txt"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace lightlab
