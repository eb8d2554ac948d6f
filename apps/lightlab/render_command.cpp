// `lightlab render [scene.json] -o out.png`: draws a scene with the CPU rasterizer.
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "lightlab/image/png.h"
#include "scene_source.h"

namespace lightlab::cli {

Command addRenderCommand(CLI::App& parent) {
  struct Options {
    SceneOptions scene;
    std::string output = "lightlab.png";
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "render", "Render a scene (or the built-in default scene) to a PNG image");
  addSceneOptions(*app, o->scene);
  app->add_option("-o,--output", o->output, "Output PNG, written atomically")
      ->capture_default_str();
  app->add_flag("--json", o->json,
                "Print statistics as JSON on stdout (time, triangles, pixels); no progress");
  app->footer(
      "Examples:\n"
      "  lightlab render -o default.png\n"
      "  lightlab render examples/scenes/default.json --shading phong --size 800x600 -o p.png\n"
      "  lightlab render scene.json --set camera.fovy_degrees=30 --set shading=flat");
  return {app, [o] {
            const Scene scene = loadCliScene(o->scene);
            raster::RenderStats stats;
            const auto start = std::chrono::steady_clock::now();
            const Image image = renderCliScene(scene, o->scene, &stats, o->json);
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
            writePng(image, o->output);
            if (o->json) {
              const int threads = o->scene.threads > 0
                                      ? o->scene.threads
                                      : int(std::max(1u, std::thread::hardware_concurrency()));
              const nlohmann::json j = {{"output", o->output},
                                        {"width", image.width()},
                                        {"height", image.height()},
                                        {"milliseconds", ms},
                                        {"threads", threads},
                                        {"triangles_in", stats.trianglesIn},
                                        {"triangles_drawn", stats.trianglesDrawn},
                                        {"fragments_shaded", stats.fragmentsShaded},
                                        {"pixels", image.width() * image.height()}};
              fmt::print("{}\n", j.dump(2));
            }
            return kExitOk;
          }};
}

}  // namespace lightlab::cli
