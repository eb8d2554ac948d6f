// Shared by the commands that draw: the scene named on the command line (or the built-in
// default), with the common render options turned into scene overrides, and the PNG output.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "lightlab/image/image.h"
#include "lightlab/render/render.h"
#include "lightlab/scene/scene.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::cli {

/// The options every drawing command takes.
struct SceneOptions {
  std::string file;                    ///< empty: the built-in default scene
  std::vector<std::string> overrides;  ///< --set key=value, in order
  std::string size;                    ///< --size WxH
  std::string shading;                 ///< --shading
  std::string variant;                 ///< --variant
  int threads = 0;                     ///< --threads
  std::string renderer = "cpu";        ///< --renderer
};

/// Which drawing options a command takes besides the scene's.
enum class DrawOptions {
  None,       ///< the command draws nothing (info, code)
  Cpu,        ///< --threads for the CPU renderer
  CpuAndGpu,  ///< --threads and --renderer cpu|gpu|raytrace|radiosity|photon
};

/// Registers [scene.json] --set --size [--shading] --variant and the DrawOptions on `app`.
void addSceneOptions(CLI::App& app, SceneOptions& options, bool withShading = true,
                     DrawOptions draw = DrawOptions::Cpu);

/// Loads the scene with every override applied (--size, --shading, --variant become --set
/// overrides, so the loader validates them). Throws InputError.
Scene loadCliScene(const SceneOptions& options);
/// The same with the objects' sources (the files the scene reads).
SceneFile loadCliSceneFile(const SceneOptions& options);

/// Renders with the chosen renderer, showing progress on stderr when it is a terminal.
Image renderCliScene(const Scene& scene, const SceneOptions& options,
                     raster::RenderStats* stats = nullptr, bool quiet = false);

}  // namespace lightlab::cli
