#include "scene_source.h"

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "lightlab/fixed/names.h"
#include "lightlab/scene/input_error.h"
#include "lightlab/scene/scene_json.h"
#include "options.h"

namespace lightlab::cli {

void addSceneOptions(CLI::App& app, SceneOptions& o, bool withShading, DrawOptions draw) {
  app.add_option("scene", o.file,
                 "Scene file (format: docs/scene-format.md). Default: the built-in scene, a copy "
                 "of examples/scenes/default.json")
      ->type_name("scene.json");
  app.add_option("--set", o.overrides,
                 "Override any scene parameter: a dotted path and a JSON value, e.g. --set "
                 "camera.fovy_degrees=30 --set 'lights[1].diffuse=[1,0,0,1]' (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one KEY=VALUE per --set: never swallow the scene file
  app.add_option("--size", o.size, "Image size in pixels, e.g. 800x600 (each in [1, 16384])")
      ->type_name("WxH")
      ->check(imageSize());
  if (withShading) {
    app.add_option("--shading", o.shading, "Shading model (any case)")
        ->transform(choiceOf(namesOf(kShadingNames), "a shading model"));
  }
  app.add_option("--variant", o.variant,
                 "Lighting equation: opengl (GL 2.1, half vector) or textbook (the lecture's "
                 "reflection vector and attenuation min(..., 1))")
      ->transform(choiceOf({"opengl", "textbook"}, "a lighting variant"));
  if (draw == DrawOptions::None) return;
  app.add_option("--threads", o.threads, "Render threads (0 = every core)")
      ->check(integerIn(0, 1024));
  if (draw == DrawOptions::CpuAndGpu) {
    app.add_option("--renderer", o.renderer,
                   "Renderer: cpu (the software rasterizer), gpu (OpenGL 3.3 core in a "
                   "headless EGL context, e.g. Mesa's llvmpipe; exit status 1 when no context "
                   "can be made), raytrace (the Whitted ray tracer, Embree; docs/global.md), "
                   "radiosity (progressive radiosity drawn by the software rasterizer; "
                   "docs/radiosity.md), photon (photon mapping; docs/photon-mapping.md) or "
                   "pathtrace (the path tracer, the unbiased reference; docs/pathtrace.md). The "
                   "last three also write linear .pfm / .exr")
        ->transform(
            choiceOf({"cpu", "gpu", "raytrace", "radiosity", "photon", "pathtrace"}, "a renderer"));
  }
}

SceneFile loadCliSceneFile(const SceneOptions& o) {
  std::vector<std::string> overrides;
  if (!o.size.empty()) {
    // --size's validator has checked it already; this keeps the function whole on its own.
    std::string why;
    const auto size = parseSize(o.size, &why);
    if (!size) throw InputError("--size", 0, 0, why);
    overrides.push_back(fmt::format("width={}", size->first));
    overrides.push_back(fmt::format("height={}", size->second));
  }
  if (!o.shading.empty()) overrides.push_back("shading=\"" + o.shading + "\"");
  if (!o.variant.empty()) overrides.push_back("variant=\"" + o.variant + "\"");
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  return o.file.empty() ? loadDefaultSceneWithSources(overrides)
                        : loadSceneFileWithSources(o.file, overrides);
}

Scene loadCliScene(const SceneOptions& o) {
  return loadCliSceneFile(o).scene;
}

namespace {

// The progress line on a terminal: "rendering  42%", redrawn in place (\r) at most ten times a
// second and only forward (the renderer reports each flush's tiles, from 0 again when a frame
// takes several, and its worker threads' reports may arrive out of order); none for renders
// under 0.1 s; cleared once, when the render is over.
class ProgressLine {
 public:
  ~ProgressLine() {
    if (shown_ >= 0) std::fprintf(stderr, "\r              \r");
  }
  void update(int done, int total) {
    const int percent = total > 0 ? int(std::int64_t(done) * 100 / total) : 0;
    if (percent <= shown_ || percent >= 100) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    shown_ = percent;
    std::fprintf(stderr, "\rrendering %3d%%", percent);
  }

 private:
  int shown_ = -1;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

Image renderCliScene(const Scene& scene, const SceneOptions& o, raster::RenderStats* stats,
                     bool quiet) {
  raster::RenderOptions options;
  options.threads = o.threads;
  const bool tty = !quiet && isatty(STDERR_FILENO) != 0;
  std::optional<ProgressLine> line;
  if (tty && std::size_t(scene.width) * std::size_t(scene.height) >= 512u * 512u) {
    line.emplace();
    options.progress = [&line](int done, int total) { line->update(done, total); };
  }
  return raster::render(scene, options, stats);
}

}  // namespace lightlab::cli
