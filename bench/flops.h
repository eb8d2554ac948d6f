// FLOP accounting for lightlab-bench's third table: the machine's peak single-precision FLOP/s,
// measured with an FMA-throughput loop (independent accumulator chains, the widest vector ISA
// the CPU runs, chosen at run time), and analytic FLOP counts of lightlab's vertex and fragment
// stages for a scene, so that stage times become fractions of the peak.
#pragma once

#include <cstddef>
#include <string>

#include "lightlab/scene/scene.h"

namespace lightlab::bench {

struct PeakFlops {
  std::string isa;             ///< the loop that ran fastest: "avx512", "avx2+fma" or "scalar"
  double gflopsPerCore = 0.0;  ///< one thread, FMA counted as 2 FLOPs
  int cores = 1;               ///< std::thread::hardware_concurrency()
  double gflops() const { return gflopsPerCore * cores; }
  /// The same loop on `threadsTogether` threads at once, all their FLOPs over the wall time: below
  /// gflopsPerCore × threads where hardware threads share a core's vector units (SMT siblings,
  /// or a host that schedules two vCPUs on one core), which then caps every renderer's scaling.
  int threadsTogether = 1;
  double gflopsTogether = 0.0;
  /// gflopsTogether over one thread's: how many cores' worth of FMA the threads get.
  double togetherSpeedup() const {
    return gflopsPerCore > 0.0 ? gflopsTogether / gflopsPerCore : 0.0;
  }
};

/// Runs each FMA loop the CPU supports on the calling thread for about `seconds` and keeps the
/// fastest.
PeakFlops measurePeakFlops(double seconds);

/// Fills `peak`'s threadsTogether and gflopsTogether: the ISA measurePeakFlops chose, on `threads`
/// threads started together, the best of `passes` passes (each about 0.1 s for one thread).
void measurePeakTogether(PeakFlops& peak, int threads, int passes);

/// Main-memory bandwidth in GB/s (10⁹ bytes), the best of `passes` passes over 64 MiB buffers
/// (well beyond the caches), on one thread and on `threads` threads at once (each its own
/// buffer): reading (a sum of 64-bit words) and writing (plain, not streaming, stores of a
/// pattern, as the renderer's stores into cold lines are).
struct Bandwidth {
  int threads = 1;
  double read1 = 0.0, write1 = 0.0;  ///< one thread
  double readN = 0.0, writeN = 0.0;  ///< `threads` threads together
};
Bandwidth measureBandwidth(int threads, int passes);

/// The time for a cache line to go from one thread to another and back (a flag passed by two
/// spinning threads, 20000 times a pass; the best of `passes`), in ns; 0 on one hardware thread
/// or where no pass finished within 0.2 s (other work kept a thread off its core).
/// On a virtual machine it changes with where the host puts the vCPUs: about 100 ns on cores
/// that share a last-level cache, 250–300 ns across dies. Every cache line one thread writes and
/// the other then reads or writes (the staged triangles, the vertex pool, the bins) waits about
/// that long, so 2-thread times, lightlab's and llvmpipe's, grow with it (docs/performance.md).
double measureRoundTripNs(int passes);

/// The FLOP model (FMA = 2, add/mul/compare/min/max = 1, div/sqrt/rsqrt/pow = 1 each):
///   vertex, fixed: 2 mat4·vec4 (eye, clip) 56 + normal mat3·vec3 15 + normalize 9 + emission and
///     global ambient 6 + clamp 8 = 94, plus 9 for a local viewer's normalize(−p)
///   vertex, per light: common (N·L 6, half vector 13, N·H 6, pow 1, att·spot 1, ambient 9,
///     diffuse 10, specular 10) 56; + positional (V−P 3, length 6, divide 4, attenuation 6) 19;
///     + spot (dot 5, pow 1) 6 — directional 56, point 75, spot 81
///   fragment, Flat: depth plane 3 + test 1 = 4; Gouraud: + 4 colour planes with 1/w 4·4 + 3 = 23
///   fragment, Phong: depth 4 + 1/w 3 + pEye and nEye planes 6·4 + renormalize 9 + emission and
///     ambient 6 + clamp 8 = 54, plus the per-light counts above (and 9 for a local viewer)
/// Only enabled lights count; Phong's vertex stage does the fixed part without lighting.
struct FlopModel {
  static constexpr double kVertexFixed = 94, kLocalViewer = 9;
  static constexpr double kLightCommon = 56, kLightPositional = 19, kLightSpot = 6;
  static constexpr double kFragmentFlat = 4, kFragmentGouraud = 23, kFragmentPhongFixed = 54;
  static constexpr double kPhongVertexFixed = 56 + 15 + 9;
};

/// FLOPs of one light under the model (per vertex or per Phong fragment).
double lightFlops(const Light& light);
/// FLOPs of lightlab's vertex stage for one frame of `scene`: the transform of `verticesIn`
/// vertices (the fixed part without lighting), and the lighting of `verticesLit` of them (the
/// rest of the fixed part and the per-light counts).
double vertexStageFlops(const Scene& scene, std::size_t verticesIn, std::size_t verticesLit);
/// FLOPs of the fragment stage for `fragments` shaded fragments of `scene`.
double fragmentStageFlops(const Scene& scene, std::size_t fragments);

/// The model in one line, for the bench's output.
std::string describeFlopModel();

}  // namespace lightlab::bench
