// POV-Ray 3.7 (Debian's povray) as the ray tracer's peer in lightlab-bench: a bench scene
// exported by codegen::povScene, rendered by the real povray with the same size, trace depth
// and antialiasing, and POV-Ray's own statistics read back (parse and trace times, rays).
#pragma once

#include <cstdint>
#include <string>

#include "lightlab/codegen/pov.h"
#include "lightlab/image/image.h"
#include "lightlab/scene/scene.h"

namespace lightlab::bench {

/// povray's version ("POV-Ray 3.7.0.10.unofficial"), or empty when no povray is on the PATH.
std::string povrayVersion();

/// One povray run, with what its statistics say (0 where it printed nothing).
struct PovRun {
  double wallSeconds = 0.0;         ///< the whole process: start-up, parse, bounding, trace, PNG
  double parseSeconds = 0.0;        ///< POV-Ray's "Parse Time" (reading the scene)
  double boundingSeconds = 0.0;     ///< its "Bounding Time" (building its bounding hierarchy)
  double traceSeconds = 0.0;        ///< its "Trace Time": the rendering itself
  double traceCpuSeconds = 0.0;     ///< the CPU-seconds its threads spent in that trace
  double radiositySeconds = 0.0;    ///< its "Radiosity Time" (the pretrace; 0 without radiosity)
  std::uint64_t rays = 0;           ///< "Rays": camera, reflected and refracted rays
  std::uint64_t shadowRays = 0;     ///< "Shadow Ray Tests"
  std::uint64_t reflectedRays = 0;  ///< "Reflected Rays"
  std::uint64_t refractedRays = 0;  ///< "Refracted Rays"
  Image image{1, 1};                ///< the picture it wrote
};

/// Writes codegen::povScene(scene) into a fresh temporary directory, renders it there with
/// `threads` render threads (+WT) and codegen::povArguments(scene), reads the PNG and the
/// statistics, and removes the directory. Throws std::runtime_error when povray fails (with the
/// end of its output) or prints no trace time.
PovRun runPovray(const Scene& scene, int threads, const codegen::PovOptions& options = {});

}  // namespace lightlab::bench
