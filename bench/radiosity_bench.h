// lightlab-bench's radiosity rows (issue 27): lightlab's progressive radiosity of the Cornell box
// (examples/scenes/cornell_box.json, its area light only, to 0.1 % unshot) side by side with
// POV-Ray 3.7's radiosity of the same scene (codegen::povScene with PovOptions::radiosity), and
// the walkthrough: the converged display scene drawn by the CPU rasterizer at 640x480.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pov_runner.h"
#include "report.h"

namespace lightlab::bench {

struct RadiosityBenchResult {
  int width = 0, height = 0;  ///< of the pictures compared with POV-Ray
  std::size_t patches = 0, elements = 0, vertices = 0, shots = 0, rays = 0;
  double unshotFraction = 0.0;
  std::vector<double> solveSeconds;  ///< lightlab's solve, one per round
  std::vector<PovRun> pov;           ///< one per round; empty without povray
  double meanDifference = 0.0;       ///< mean |lightlab − POV-Ray| over RGB, of 255
  std::vector<double> walkMs;        ///< the walkthrough's frame times at 640x480
};

/// Measures both rows at o.threads threads (TBB's and POV-Ray's), o.rounds rounds; writes the
/// pictures to o.images when it is set.
RadiosityBenchResult runRadiosityBench(const Options& o, const std::string& povVersion);

/// The radiosity table: the solve beside POV-Ray's (ratio), and the walkthrough's frames/s.
void printRadiosityTable(const RadiosityBenchResult& r, const std::string& povVersion, int n);

}  // namespace lightlab::bench
