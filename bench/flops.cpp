#include "flops.h"

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include <fmt/format.h>

namespace lightlab::bench {
namespace {

// Twelve independent chains: an FMA's latency (4 cycles) times two FMA ports is 8 in flight;
// 12 leaves slack. Each chain is acc = acc·a + b with a just below 1, so values stay finite.
constexpr int kChains = 12;

using Clock = std::chrono::steady_clock;

__attribute__((target("avx512f"))) float fmaAvx512(long iterations) {
  __m512 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = _mm512_set1_ps(float(c) * 0.001f);
  const __m512 a = _mm512_set1_ps(0.9999999f), b = _mm512_set1_ps(1e-7f);
  for (long i = 0; i < iterations; ++i) {
#pragma GCC unroll 12
    for (int c = 0; c < kChains; ++c) acc[c] = _mm512_fmadd_ps(acc[c], a, b);
  }
  __m512 sum = acc[0];
  for (int c = 1; c < kChains; ++c) sum = _mm512_add_ps(sum, acc[c]);
  alignas(64) float out[16];
  _mm512_store_ps(out, sum);
  float s = 0.0f;
  for (float v : out) s += v;
  return s;
}

__attribute__((target("avx2,fma"))) float fmaAvx2(long iterations) {
  __m256 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = _mm256_set1_ps(float(c) * 0.001f);
  const __m256 a = _mm256_set1_ps(0.9999999f), b = _mm256_set1_ps(1e-7f);
  for (long i = 0; i < iterations; ++i) {
#pragma GCC unroll 12
    for (int c = 0; c < kChains; ++c) acc[c] = _mm256_fmadd_ps(acc[c], a, b);
  }
  __m256 sum = acc[0];
  for (int c = 1; c < kChains; ++c) sum = _mm256_add_ps(sum, acc[c]);
  alignas(32) float out[8];
  _mm256_store_ps(out, sum);
  float s = 0.0f;
  for (float v : out) s += v;
  return s;
}

float fmaScalar(long iterations) {
  float acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = float(c) * 0.001f;
  for (long i = 0; i < iterations; ++i) {
    for (int c = 0; c < kChains; ++c) acc[c] = acc[c] * 0.9999999f + 1e-7f;
  }
  float s = 0.0f;
  for (float v : acc) s += v;
  return s;
}

volatile float gSink = 0.0f;  // keeps the loops' results alive

// GFLOP/s of `loop` (lanes floats per FMA), run in growing batches until `seconds` have passed;
// the best batch counts.
template <typename Loop>
double measure(Loop loop, int lanes, double seconds) {
  double best = 0.0;
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(seconds));
  long iterations = 1 << 14;
  while (Clock::now() < end) {
    const Clock::time_point t0 = Clock::now();
    gSink = gSink + loop(iterations);
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    best = std::max(best, double(iterations) * kChains * lanes * 2.0 / dt / 1e9);
    if (dt < 0.01) iterations *= 2;
  }
  return best;
}

}  // namespace

PeakFlops measurePeakFlops(double seconds) {
  PeakFlops p;
  p.cores = int(std::max(1u, std::thread::hardware_concurrency()));
  __builtin_cpu_init();
  auto consider = [&](const char* isa, double g) {
    if (g > p.gflopsPerCore) {
      p.gflopsPerCore = g;
      p.isa = isa;
    }
  };
  if (__builtin_cpu_supports("avx512f")) consider("avx512", measure(fmaAvx512, 16, seconds));
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    consider("avx2+fma", measure(fmaAvx2, 8, seconds));
  }
  if (p.isa.empty()) consider("scalar", measure(fmaScalar, 1, seconds));
  return p;
}

void measurePeakTogether(PeakFlops& peak, int threads, int passes) {
  peak.threadsTogether = std::max(1, threads);
  float (*loop)(long) = fmaScalar;
  int lanes = 1;
  if (peak.isa == "avx512") {
    loop = fmaAvx512, lanes = 16;
  } else if (peak.isa == "avx2+fma") {
    loop = fmaAvx2, lanes = 8;
  }
  // About 0.1 s of one thread's work each.
  const double flopsPerIteration = double(kChains) * lanes * 2.0;
  const long iterations =
      std::max(1L << 14, long(0.1 * std::max(peak.gflopsPerCore, 1.0) * 1e9 / flopsPerIteration));
  for (int pass = 0; pass < std::max(1, passes); ++pass) {
    std::atomic<int> ready{0};
    std::atomic<bool> go{false};
    std::vector<Clock::time_point> ends(static_cast<std::size_t>(peak.threadsTogether));
    auto body = [&](int t) {
      ready.fetch_add(1);
      while (!go.load(std::memory_order_acquire)) {
      }
      gSink = gSink + loop(iterations);
      ends[std::size_t(t)] = Clock::now();
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < peak.threadsTogether; ++t) pool.emplace_back(body, t);
    while (ready.load() != peak.threadsTogether - 1) {
    }
    const Clock::time_point start = Clock::now();
    go.store(true, std::memory_order_release);
    body(0);
    for (std::thread& th : pool) th.join();
    const Clock::time_point end = *std::max_element(ends.begin(), ends.end());
    const double dt = std::chrono::duration<double>(end - start).count();
    const double g = double(iterations) * flopsPerIteration * peak.threadsTogether / dt / 1e9;
    peak.gflopsTogether = std::max(peak.gflopsTogether, g);
  }
}

namespace {

// One pass of `threads` threads over their own buffers at once (reading or writing each whole);
// the wall time from a common start to the last thread's end.
double bandwidthPass(std::vector<std::vector<std::uint64_t>>& buffers, int threads, bool write,
                     std::uint64_t pattern) {
  std::atomic<int> ready{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> pool;
  std::vector<Clock::time_point> ends(static_cast<std::size_t>(threads));
  Clock::time_point start;
  auto body = [&](int t) {
    std::vector<std::uint64_t>& b = buffers[std::size_t(t)];
    ready.fetch_add(1);
    while (!go.load(std::memory_order_acquire)) {
    }
    if (write) {
      std::fill(b.begin(), b.end(), pattern + std::uint64_t(t));
    } else {
      std::uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
      for (std::size_t i = 0; i + 4 <= b.size(); i += 4) {
        s0 += b[i], s1 += b[i + 1], s2 += b[i + 2], s3 += b[i + 3];
      }
      gSink = gSink + float(s0 + s1 + s2 + s3 == 42);
    }
    ends[std::size_t(t)] = Clock::now();
  };
  for (int t = 1; t < threads; ++t) pool.emplace_back(body, t);
  while (ready.load() != threads - 1) {
  }
  start = Clock::now();
  go.store(true, std::memory_order_release);
  body(0);
  for (std::thread& th : pool) th.join();
  const Clock::time_point end = *std::max_element(ends.begin(), ends.end());
  return double(threads) * double(buffers[0].size() * sizeof(std::uint64_t)) /
         std::chrono::duration<double>(end - start).count() / 1e9;
}

}  // namespace

Bandwidth measureBandwidth(int threads, int passes) {
  Bandwidth r;
  r.threads = std::max(1, threads);
  constexpr std::size_t kWords = (std::size_t{64} << 20) / sizeof(std::uint64_t);
  std::vector<std::vector<std::uint64_t>> buffers(std::size_t(r.threads));
  for (auto& b : buffers) b.assign(kWords, 1);  // (the pages faulted in before the timing)
  for (int p = 0; p < passes; ++p) {
    r.read1 = std::max(r.read1, bandwidthPass(buffers, 1, false, 0));
    r.write1 = std::max(r.write1, bandwidthPass(buffers, 1, true, std::uint64_t(p) + 2));
    r.readN = std::max(r.readN, bandwidthPass(buffers, r.threads, false, 0));
    r.writeN = std::max(r.writeN, bandwidthPass(buffers, r.threads, true, std::uint64_t(p) + 2));
  }
  return r;
}

double measureRoundTripNs(int passes) {
  if (std::thread::hardware_concurrency() < 2) return 0.0;
  constexpr int kTrips = 20000;
  double best = 0.0;
  for (int p = 0; p < std::max(1, passes); ++p) {
    // The flag alone on its line: odd values from this thread, even ones back from the other.
    struct alignas(64) Line {
      std::atomic<int> value{0};
    };
    const auto line = std::make_unique<Line>();
    std::atomic<int>& flag = line->value;
    // −1: stop (a pass gives up after 0.2 s, as when other work keeps a thread off its core).
    // The answer is a compare-exchange, so that a stop stored meanwhile is never overwritten.
    std::thread other([&] {
      for (int i = 0; i < kTrips; ++i) {
        int v;
        while ((v = flag.load(std::memory_order_acquire)) != 2 * i + 1) {
          if (v == -1) return;
        }
        if (!flag.compare_exchange_strong(v, 2 * i + 2, std::memory_order_acq_rel)) return;
      }
    });
    // (The first trip waits for the thread to start: the timing begins after it.)
    flag.store(1, std::memory_order_release);
    while (flag.load(std::memory_order_acquire) != 2) {
    }
    const Clock::time_point start = Clock::now();
    const Clock::time_point giveUp = start + std::chrono::milliseconds(200);
    int done = 0;  // trips timed
    for (int i = 1; i < kTrips; ++i) {
      flag.store(2 * i + 1, std::memory_order_release);
      bool late = false;
      for (long spins = 1; flag.load(std::memory_order_acquire) != 2 * i + 2; ++spins) {
        if ((spins & 0xffff) == 0 && Clock::now() > giveUp) {
          late = true;
          break;
        }
      }
      if (late) break;
      ++done;
      if ((i & 0xff) == 0 && Clock::now() > giveUp) break;
    }
    const double ns =
        done == 0 ? 0.0
                  : std::chrono::duration<double, std::nano>(Clock::now() - start).count() / done;
    flag.store(-1, std::memory_order_release);
    other.join();
    // Only a whole pass counts: one cut short had a thread off its core, not a line in flight.
    if (done != kTrips - 1) continue;
    best = best == 0.0 ? ns : std::min(best, ns);
  }
  return best;
}

double lightFlops(const Light& l) {
  double f = FlopModel::kLightCommon;
  if (!l.isDirectional()) f += FlopModel::kLightPositional;
  if (l.isSpot()) f += FlopModel::kLightSpot;
  return f;
}

namespace {
double perLightSum(const Scene& s) {
  double f = s.lighting.model.localViewer ? FlopModel::kLocalViewer : 0.0;
  for (const Light& l : s.lighting.lights) {
    if (l.enabled()) f += lightFlops(l);
  }
  return f;
}
}  // namespace

double vertexStageFlops(const Scene& s, std::size_t verticesIn, std::size_t verticesLit) {
  const double transform = FlopModel::kPhongVertexFixed;
  const double lighting = FlopModel::kVertexFixed - transform + perLightSum(s);
  return double(verticesIn) * transform +
         (s.shading == Shading::Phong ? 0.0 : double(verticesLit) * lighting);
}

double fragmentStageFlops(const Scene& s, std::size_t fragments) {
  double perFragment = FlopModel::kFragmentGouraud;
  if (s.shading == Shading::Flat) perFragment = FlopModel::kFragmentFlat;
  if (s.shading == Shading::Phong) perFragment = FlopModel::kFragmentPhongFixed + perLightSum(s);
  return double(fragments) * perFragment;
}

std::string describeFlopModel() {
  return fmt::format(
      "FLOP model (FMA = 2; div, sqrt, pow = 1): per vertex {} fixed (+{} local viewer) + per "
      "light {} directional / {} point / {} spot; per fragment: flat {}, Gouraud {}, Phong {} + "
      "the same per-light counts; lighting counts only the vertices lit (those that triangles "
      "left after culling use), the transform (80) every vertex",
      FlopModel::kVertexFixed, FlopModel::kLocalViewer, FlopModel::kLightCommon,
      FlopModel::kLightCommon + FlopModel::kLightPositional,
      FlopModel::kLightCommon + FlopModel::kLightPositional + FlopModel::kLightSpot,
      FlopModel::kFragmentFlat, FlopModel::kFragmentGouraud, FlopModel::kFragmentPhongFixed);
}

}  // namespace lightlab::bench
