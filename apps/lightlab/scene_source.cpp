#include "scene_source.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "lightlab/fixed/names.h"
#include "lightlab/scene/input_error.h"
#include "lightlab/scene/scene_json.h"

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
      ->type_name("WxH");
  if (withShading) {
    app.add_option("--shading", o.shading, "Shading model")
        ->check(CLI::IsMember(namesOf(kShadingNames)));
  }
  app.add_option("--variant", o.variant,
                 "Lighting equation: opengl (GL 2.1, half vector) or textbook (the lecture's "
                 "reflection vector and attenuation min(..., 1))")
      ->check(CLI::IsMember({"opengl", "textbook"}));
  if (draw == DrawOptions::None) return;
  app.add_option("--threads", o.threads, "Render threads (0 = every core)")
      ->check(CLI::Range(0, 1024));
  if (draw == DrawOptions::CpuAndGpu) {
    app.add_option("--renderer", o.renderer,
                   "Renderer: cpu (the software rasterizer) or gpu (OpenGL 3.3 core in a "
                   "headless EGL context, e.g. Mesa's llvmpipe; exit status 1 when no context "
                   "can be made)")
        ->check(CLI::IsMember({"cpu", "gpu"}));
  }
}

Scene loadCliScene(const SceneOptions& o) {
  std::vector<std::string> overrides;
  if (!o.size.empty()) {
    // WIDTHxHEIGHT, each 1 to 5 digits (the loader then checks [1, 16384]).
    const std::size_t x = o.size.find_first_of("xX");
    auto digits = [](std::string_view v) {
      return !v.empty() && v.size() <= 5 &&
             v.find_first_not_of("0123456789") == std::string_view::npos;
    };
    const std::string_view all(o.size);
    if (x == std::string::npos || !digits(all.substr(0, x)) || !digits(all.substr(x + 1))) {
      throw InputError(
          "--size", 0, 0,
          fmt::format("\"{}\" is not a size: expected WIDTHxHEIGHT, e.g. 800x600", o.size));
    }
    overrides.push_back("width=" + o.size.substr(0, x));
    overrides.push_back("height=" + o.size.substr(x + 1));
  }
  if (!o.shading.empty()) overrides.push_back("shading=\"" + o.shading + "\"");
  if (!o.variant.empty()) overrides.push_back("variant=\"" + o.variant + "\"");
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  return o.file.empty() ? loadDefaultScene(overrides) : loadSceneFile(o.file, overrides);
}

Image renderCliScene(const Scene& scene, const SceneOptions& o, raster::RenderStats* stats,
                     bool quiet) {
  raster::RenderOptions options;
  options.threads = o.threads;
  const bool tty = !quiet && isatty(STDERR_FILENO) != 0;
  if (tty && std::size_t(scene.width) * std::size_t(scene.height) >= 512u * 512u) {
    options.progress = [](int done, int total) {
      std::fprintf(stderr, "\rrendering %3d%%", done * 100 / total);
      if (done == total) std::fprintf(stderr, "\r              \r");
    };
  }
  return raster::render(scene, options, stats);
}

}  // namespace lightlab::cli
