// `lightlab render [scene.json] -o out.png`: draws a scene with the CPU rasterizer, with
// `--renderer gpu` through OpenGL 3.3 in a headless EGL context (lightlab::gpu), or with
// `--renderer raytrace` by the Whitted ray tracer (lightlab::trace), or with `--renderer
// radiosity` by progressive radiosity (lightlab::global), its solution drawn by the CPU
// rasterizer, or with `--renderer photon` by photon mapping, or with `--renderer pathtrace` by
// the path tracer (lightlab::global). The global
// renderers write linear pictures (.pfm, .exr) as they are and tone-map them for the others.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "lightlab/global/pathtrace.h"
#include "lightlab/global/photon.h"
#include "lightlab/global/radiosity.h"
#include "lightlab/global/radiosity_view.h"
#include "lightlab/gpu/context.h"
#include "lightlab/gpu/renderer.h"
#include "lightlab/image/hdr.h"
#include "lightlab/image/image_file.h"
#include "lightlab/scene/input_error.h"
#include "lightlab/trace/trace.h"
#include "options.h"
#include "output.h"
#include "scene_source.h"

namespace lightlab::cli {

namespace {

struct RenderOptions {
  SceneOptions scene;
  OutputOptions output;
  bool json = false;
};

// The statistics `--json` prints for `image`, drawn in `ms` milliseconds; the counts the GPU
// does not report (`context` non-null: the GPU drew) are null, and its device is named; the ray
// tracer's (`rays` non-null) are its rays instead of triangles and fragments.
nlohmann::json renderStats(const RenderOptions& o, const Image& image, double ms,
                           const raster::RenderStats& stats, const gpu::HeadlessContext* context,
                           const trace::TraceStats* rays, const global::RadiosityStats* radiosity,
                           const global::PathTraceStats* paths, const global::PhotonStats* photon) {
  const int threads = o.scene.threads > 0 ? o.scene.threads
                                          : int(std::max(1u, std::thread::hardware_concurrency()));
  nlohmann::json j = {{"output", o.output.path},
                      {"renderer", o.scene.renderer},
                      {"width", image.width()},
                      {"height", image.height()},
                      {"milliseconds", ms},
                      {"threads", threads},
                      {"triangles_in", stats.trianglesIn},
                      {"triangles_drawn", stats.trianglesDrawn},
                      {"triangles_skipped", stats.trianglesSkipped},
                      {"fragments_shaded", stats.fragmentsShaded},
                      {"pixels", image.width() * image.height()}};
  if (context != nullptr) {
    // The GPU does not report these; the device's description does instead.
    j["threads"] = nullptr;
    j["triangles_drawn"] = nullptr;
    j["triangles_skipped"] = nullptr;
    j["fragments_shaded"] = nullptr;
    j["device"] = context->description();
  }
  if (rays != nullptr) {
    // Rays replace the rasterizer's triangle and fragment counts.
    j["triangles_drawn"] = nullptr;
    j["triangles_skipped"] = nullptr;
    j["fragments_shaded"] = nullptr;
    j["primary_rays"] = rays->primaryRays;
    j["shadow_rays"] = rays->shadowRays;
    j["secondary_rays"] = rays->secondaryRays;
    j["rays_per_second"] = rays->raysPerSecond();
    j["build_milliseconds"] = rays->buildSeconds * 1e3;
    j["trace_milliseconds"] = rays->traceSeconds * 1e3;
  }
  if (radiosity != nullptr) {
    j["radiosity"] = {{"patches", radiosity->patches},
                      {"elements", radiosity->elements},
                      {"vertices", radiosity->vertices},
                      {"shots", radiosity->shots},
                      {"patch_shots", radiosity->patchShots},
                      {"splits", radiosity->splits},
                      {"rays", radiosity->rays},
                      {"unshot_fraction", radiosity->unshotFraction},
                      {"solve_milliseconds", radiosity->seconds * 1e3}};
  }
  if (paths != nullptr) {
    j["triangles_drawn"] = nullptr;
    j["triangles_skipped"] = nullptr;
    j["fragments_shaded"] = nullptr;
    j["pathtrace"] = {{"samples_per_pixel", paths->samplesPerPixel},
                      {"paths", paths->paths},
                      {"camera_rays", paths->cameraRays},
                      {"bounce_rays", paths->bounceRays},
                      {"shadow_rays", paths->shadowRays},
                      {"rays", paths->rays()},
                      {"rays_per_second", paths->raysPerSecond()},
                      {"build_milliseconds", paths->buildSeconds * 1e3},
                      {"trace_milliseconds", paths->traceSeconds * 1e3}};
  }
  if (photon != nullptr) {
    j["triangles_drawn"] = nullptr;
    j["triangles_skipped"] = nullptr;
    j["fragments_shaded"] = nullptr;
    j["photon"] = {{"emitted_global", photon->emittedGlobal},
                   {"emitted_caustic", photon->emittedCaustic},
                   {"stored_global", photon->storedGlobal},
                   {"stored_caustic", photon->storedCaustic},
                   {"irradiance_points", photon->irradiancePoints},
                   {"passes", photon->passes},
                   {"hit_points", photon->hitPoints},
                   {"rays", photon->rays},
                   {"trace_milliseconds", photon->traceMilliseconds},
                   {"build_milliseconds", photon->buildMilliseconds},
                   {"render_milliseconds", photon->renderMilliseconds}};
  }
  return j;
}

// `lightlab render` with its parsed options: loads, draws (rasterizer, GPU or ray tracer),
// writes. Returns the exit status
// (kExitFailure when --renderer gpu finds no EGL context); throws InputError for bad input.
int runRender(const RenderOptions& o) {
  if (o.json && o.output.path == "-") {
    throw InputError("--json", 0, 0,
                     "--json and --output - both write to standard output: write the "
                     "picture to a file");
  }
  const SceneFile file = loadCliSceneFile(o.scene);
  const Scene& scene = file.scene;
  checkOutput(o.output, sceneInputs(o.scene, file.sources));
  raster::RenderStats stats;
  const bool gpu = o.scene.renderer == "gpu";
  const bool raytrace = o.scene.renderer == "raytrace";
  const bool radiosity = o.scene.renderer == "radiosity";
  const bool pathtrace = o.scene.renderer == "pathtrace";
  const bool photon = o.scene.renderer == "photon";
  trace::TraceStats rays;
  global::RadiosityStats solved;
  global::PathTraceStats paths;
  global::PhotonStats photons;
  std::unique_ptr<gpu::HeadlessContext> context;
  if (gpu) {
    std::string whyNot;
    context = gpu::HeadlessContext::create(&whyNot);
    if (!context) {
      std::fprintf(stderr, "lightlab render: --renderer gpu: %s\n", whyNot.c_str());
      return kExitFailure;
    }
  }
  const bool linearOut = isLinearOutput(o.output);
  if (linearOut && !radiosity && !pathtrace && !photon) {
    throw InputError(
        "--output " + o.output.path, 0, 0,
        fmt::format("a linear picture ({}) is what the global renderers compute: use "
                    "--renderer radiosity, photon or pathtrace, or an 8-bit format ({})",
                    hdrExtensions(), imageExtensions()));
  }
  const auto start = std::chrono::steady_clock::now();
  Image image(1, 1);
  // The linear picture, where the renderer computes one; else `image` is OpenGL's, clamped.
  std::optional<HdrImage> linear;
  ToneMap afterwards = scene.toneMap;  // what is left to apply to `image`
  if (raytrace) {
    image = trace::render(scene, {.threads = o.scene.threads}, &rays);
    for (const Object& obj : scene.objects) stats.trianglesIn += obj.mesh->indices.size() / 3;
  } else if (radiosity) {
    const RadiositySettings& settings = scene.radiosity;
    global::RadiositySolution solution;
    try {
      solution = global::solveRadiosity(scene, settings);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.scene.file.empty() ? "--renderer radiosity" : o.scene.file, 0, 0,
                       e.what());
    }
    solved = solution.stats;
    if (linearOut) {
      linear = global::radiosityImage(scene, solution, scene.width, scene.height);
    } else {
      // The exposure before the rasterizer's clamp: on the vertex radiosities.
      global::exposeRadiosity(solution, scene.toneMap.exposure);
      afterwards.exposure = 1.0f;
      const Scene display = global::radiosityDisplayScene(scene, solution, settings);
      image = renderCliScene(display, o.scene, &stats, o.json);
    }
  } else if (photon) {
    try {
      linear = global::renderPhotonMap(scene, o.scene.threads, &photons);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.scene.file.empty() ? "--renderer photon" : o.scene.file, 0, 0, e.what());
    }
    for (const Object& obj : scene.objects) stats.trianglesIn += obj.mesh->indices.size() / 3;
  } else if (pathtrace) {
    try {
      linear = global::pathTrace(scene, scene.pathtrace, {.threads = o.scene.threads}, &paths);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.scene.file.empty() ? "--renderer pathtrace" : o.scene.file, 0, 0,
                       e.what());
    }
    for (const Object& obj : scene.objects) stats.trianglesIn += obj.mesh->indices.size() / 3;
  } else if (gpu) {
    gpu::Renderer renderer;
    image = renderer.render(scene);
    for (const Object& obj : scene.objects) stats.trianglesIn += obj.mesh->indices.size() / 3;
  } else {
    image = renderCliScene(scene, o.scene, &stats, o.json);
  }
  if (linear) {
    image = toneMap(*linear, scene.toneMap);
  } else {
    toneMapInPlace(image, afterwards);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (linearOut) {
    writeOutput(o.output, *linear);
  } else {
    writeOutput(o.output, image);
  }
  if (o.json) {
    fmt::print("{}\n", renderStats(o, image, ms, stats, context.get(), raytrace ? &rays : nullptr,
                                   radiosity ? &solved : nullptr, pathtrace ? &paths : nullptr,
                                   photon ? &photons : nullptr)
                           .dump(2));
  }
  return kExitOk;
}

}  // namespace

Command addRenderCommand(CLI::App& parent) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* app = parent.add_subcommand(
      "render", "Render a scene (or the built-in default scene) to a picture (PNG, JPEG, ...)");
  addSceneOptions(*app, o->scene, /*withShading=*/true, DrawOptions::CpuAndGpu);
  addOutputOptions(*app, o->output, OutputKind::Image, "lightlab.png");
  o->output.acceptsLinear = true;
  app->get_option("--output")
      ->description(fmt::format(
          "Output picture; its extension picks the format: {} (none: PNG), 8-bit through the "
          "scene's tone_map; or {}, the linear values of the global renderers (radiosity, "
          "photon, pathtrace), "
          "without it; - is standard output (PNG). Written atomically, through symlinks, into a "
          "device or FIFO as it is; never over an input",
          imageExtensions(), hdrExtensions()));
  app->add_flag(
      "--json", o->json,
      "Print statistics as JSON on stdout (time, triangles in, drawn and skipped, pixels; ray "
      "tracing: rays by kind and per second; path tracing: paths, rays by kind and per "
      "second; photon mapping: photons emitted and stored, rays, times); no progress");
  app->footer(
      "Examples:\n"
      "  lightlab render -o default.png\n"
      "  lightlab render examples/scenes/default.json --shading phong --size 800x600 -o p.png\n"
      "  lightlab render scene.json --set camera.fovy_degrees=30 --set shading=flat\n"
      "  lightlab render scene.json --renderer gpu -o gpu.png\n"
      "  lightlab render scene.json --renderer raytrace -o traced.png\n"
      "  lightlab render examples/scenes/cornell_box.json --renderer radiosity "
      "--set lights[0].enabled=false -o radiosity.png\n"
      "  lightlab render examples/scenes/cornell_box.json --renderer pathtrace "
      "--set lights[0].enabled=false --set pathtrace.samples=256 -o reference.exr\n"
      "  lightlab render examples/scenes/cornell_box.json --renderer radiosity "
      "--set lights[0].enabled=false -o radiosity.pfm   (linear, as the path tracer's)\n"
      "  lightlab render examples/scenes/cornell_box_glass.json --renderer photon "
      "--set lights[0].enabled=false -o caustic.png\n"
      "  lightlab render examples/scenes/cornell_box_glass.json --renderer photon "
      "--set lights[0].enabled=false --set photon.method=progressive -o progressive.pfm\n"
      "  lightlab render scene.json --renderer radiosity --set radiosity.form_factors=hemicube "
      "--set radiosity.element_size=40 -o radiosity.png\n"
      "  lightlab render scene.json --alpha --set 'clear_color=[0,0,0,0]' -o figure.png\n"
      "  lightlab render scene.json -o - | display -   (PNG on standard output)");
  return {app, [o] { return runRender(*o); }};
}

}  // namespace lightlab::cli
