#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lightlab/image/output_file.h"

namespace lightlab::bench {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Spread ratios(const Series& numerator, const Series& denominator) {
  Spread s;
  for (std::size_t i = 0; i < numerator.rounds.size(); ++i) {
    s.values.push_back(numerator.rounds[i].medianMs() / denominator.rounds[i].medianMs());
  }
  s.median = median(s.values);
  s.min = *std::min_element(s.values.begin(), s.values.end());
  s.max = *std::max_element(s.values.begin(), s.values.end());
  return s;
}

namespace {

double medianOf(const std::vector<PovRun>& runs, double PovRun::*what) {
  std::vector<double> v;
  for (const PovRun& r : runs) v.push_back(r.*what);
  return median(std::move(v));
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

std::string fmtPsnr(double p) {
  return std::isinf(p) ? "inf" : fmt::format("{:.1f}", p);
}
std::string fmtRatio(double r) {
  return fmt::format("{:.2f}\u00d7", r);
}
// "2.90× (2.61–3.12)": the median over the rounds, then the lowest and highest (one round: no
// range).
std::string fmtSpread(const Spread& s) {
  if (s.values.size() < 2) return fmtRatio(s.median);
  return fmt::format("{} ({:.2f}\u2013{:.2f})", fmtRatio(s.median), s.min, s.max);
}

std::string pad(const std::string& s, std::size_t width, bool left = false) {
  // Width in code points (the × sign is 2 bytes).
  std::size_t n = 0;
  for (const char c : s) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
  const std::string fill(n < width ? width - n : 0, ' ');
  return left ? s + fill : fill + s;
}

void printTable(const std::vector<std::string>& header,
                const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> w(header.size());
  auto width = [](const std::string& s) {
    std::size_t n = 0;
    for (const char c : s) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
    return n;
  };
  for (std::size_t c = 0; c < header.size(); ++c) {
    w[c] = width(header[c]);
    for (const auto& r : rows) w[c] = std::max(w[c], width(r[c]));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      out += (c == 0 ? "" : "  ") + pad(cells[c], w[c], c == 0);
    }
    std::printf("%s\n", out.c_str());
  };
  line(header);
  std::size_t total = 0;
  for (const std::size_t x : w) total += x + 2;
  std::printf("%s\n", std::string(total - 2, '-').c_str());
  for (const auto& r : rows) line(r);
  std::printf("\n");
}

// The JSON report's pieces.
// A spread of per-round ratios: median, min, max and every round.
nlohmann::json spreadJson(const Spread& sp) {
  return nlohmann::json{
      {"median", sp.median}, {"min", sp.min}, {"max", sp.max}, {"rounds", sp.values}};
}

// Per renderer and thread count: the statistics over all rounds, then every round.
nlohmann::json seriesJson(const Series& se, bool stages) {
  nlohmann::json js = {{"median_ms", se.medianMs()},
                       {"best_ms", se.bestMs()},
                       {"min_ms", se.minMs()},
                       {"peak_rss_mib", se.peakRssMiB()}};
  if (stages) {
    js["vertex_ms"] = se.allFrames(&FrameTimes::vertex);
    js["setup_ms"] = se.allFrames(&FrameTimes::setup);
    js["raster_ms"] = se.allFrames(&FrameTimes::raster);
    js["triangles_drawn"] = se.first().trianglesDrawn;
    js["vertices_in"] = se.first().verticesIn;
    js["vertices_lit"] = se.first().verticesLit;
    js["fragments"] = se.first().fragments;
    js["allocs_per_frame"] = se.allocsPerFrame();
  }
  js["rounds"] = nlohmann::json::array();
  for (const Run& r : se.rounds) {
    nlohmann::json jr = {{"median_ms", r.medianMs()},
                         {"min_ms", *std::min_element(r.t.ms.begin(), r.t.ms.end())},
                         {"frames_ms", r.t.ms},
                         {"peak_rss_mib", r.peakRssMiB}};
    if (stages) {
      jr["vertex_ms"] = median(r.t.vertex);
      jr["setup_ms"] = median(r.t.setup);
      jr["raster_ms"] = median(r.t.raster);
      jr["frames_vertex_ms"] = r.t.vertex;
      jr["frames_setup_ms"] = r.t.setup;
      jr["frames_raster_ms"] = r.t.raster;
      jr["allocs_per_frame"] = r.r.allocsPerFrame;
    }
    js["rounds"].push_back(jr);
  }
  return js;
}

// One scene's entry of the JSON report (scaling: the run had 1 thread beside n).
nlohmann::json sceneJson(const SceneResult& s, bool scaling, int n) {
  nlohmann::json js = {
      {"name", s.name},
      {"description", s.description},
      {"width", s.width},
      {"height", s.height},
      {"triangles", s.triangles},
      {"psnr_db", std::isinf(s.psnr) ? nlohmann::json(nullptr) : nlohmann::json(s.psnr)},
      {"percent_over_2", s.percentOver2},
      {"images_same_every_round", {{"lightlab", s.lightlabStable}, {"llvmpipe", s.mesaStable}}},
      {"vertex_gflop", s.vertexGflop},
      {"fragment_gflop", s.fragmentGflop}};
  for (const auto& [t, se] : s.lightlab) {
    const std::string key = std::to_string(t);
    js["lightlab"][key] = seriesJson(se, true);
    js["llvmpipe"][key] = seriesJson(s.mesa.at(t), false);
    js["llvmpipe_over_lightlab"][key] = spreadJson(ratios(s.mesa.at(t), se));
  }
  if (scaling) {
    js["speedup"] = {{"lightlab", spreadJson(ratios(s.lightlab.at(1), s.lightlab.at(n)))},
                     {"llvmpipe", spreadJson(ratios(s.mesa.at(1), s.mesa.at(n)))}};
  }
  return js;
}

// One ray-traced scene's entry of the JSON report.
nlohmann::json traceJson(const TraceResult& t, const std::string& povVersion) {
  nlohmann::json jt = {{"name", t.name},           {"description", t.description},
                       {"width", t.width},         {"height", t.height},
                       {"triangles", t.triangles}, {"povray_version", povVersion}};
  for (const PovRun& r : t.pov) {
    jt["povray"]["rounds"].push_back({{"trace_s", r.traceSeconds},
                                      {"parse_s", r.parseSeconds},
                                      {"bounding_s", r.boundingSeconds},
                                      {"wall_s", r.wallSeconds},
                                      {"rays", r.rays},
                                      {"shadow_rays", r.shadowRays},
                                      {"reflected_rays", r.reflectedRays},
                                      {"refracted_rays", r.refractedRays}});
  }
  jt["interactive"] = t.interactive;
  for (const TraceRun& r : t.lightlab) {
    jt["lightlab"]["rounds"].push_back({{"seconds", r.seconds},
                                        {"bvh_kept", r.bvhKept},
                                        {"primary_rays", r.primaryRays},
                                        {"shadow_rays", r.shadowRays},
                                        {"secondary_rays", r.secondaryRays}});
  }
  return jt;
}

}  // namespace

// The 1-minute load average: other work on the machine makes every timing noisy.
double loadAverage() {
  double load = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

// The run's conditions: the CPU, the thread and frame counts, what the columns mean, and the load
// average before (returned; a warning above 1.0).
double printPreamble(const Options& o) {
  const int n = o.threads;
  std::printf("lightlab-bench: lightlab CPU renderer vs Mesa llvmpipe (OSMesa)\n");
  std::printf(
      "CPU: %s, %u hardware threads; measured with %d thread%s (lightlab "
      "RenderOptions::threads, llvmpipe LP_NUM_THREADS)\n",
      cpuModel().c_str(), std::thread::hardware_concurrency(), n, n == 1 ? "" : "s");
  std::printf(
      "%d round%s per scene and thread count, each a lightlab then an llvmpipe run, every run "
      "in its own process: %d warm-up + %d timed frames\n",
      o.rounds, o.rounds == 1 ? "" : "s", o.warmup, o.frames);
  std::printf(
      "ms: median ms/frame over all timed frames of all rounds; best: the lowest per-round "
      "median; llvmpipe/lightlab: median (min-max) over the rounds of the per-round ratio\n");
  const double loadBefore = loadAverage();
  std::printf("load average before: %.2f\n", loadBefore);
  if (loadBefore > 1.0) {
    std::printf(
        "warning: load average %.2f > 1.0: other work shares the CPUs, timings will be noisy "
        "(compare the per-round ratios, or rerun with more --rounds)\n",
        loadBefore);
  }
  std::fflush(stdout);
  return loadBefore;
}

// The speed and agreement table at n threads.
void printSpeedTable(const std::vector<SceneResult>& results, int n) {
  const std::string tn = fmt::format("{}t", n);
  std::vector<std::vector<std::string>> rows;
  for (const SceneResult& s : results) {
    const Series& ll = s.lightlab.at(n);
    const Series& me = s.mesa.at(n);
    const double llMs = ll.medianMs();
    const double sec = llMs / 1e3;
    const std::uint64_t fragments = ll.first().fragments;
    rows.push_back({s.name, fmt::format("{}x{}", s.width, s.height), fmt::format("{}", s.triangles),
                    fmt::format("{}", fragments), fmt::format("{:.2f}", llMs),
                    fmt::format("{:.2f}", ll.bestMs()), fmt::format("{:.2f}", me.medianMs()),
                    fmt::format("{:.2f}", me.bestMs()), fmtSpread(ratios(me, ll)),
                    fmt::format("{:.1f}", double(s.triangles) / sec / 1e6),
                    fmt::format("{:.1f}", double(fragments) / sec / 1e6), fmtPsnr(s.psnr),
                    fmt::format("{:.3f}", s.percentOver2),
                    fmt::format("{:.0f} / {:.0f}", ll.peakRssMiB(), me.peakRssMiB()),
                    fmt::format("{:.1f}", ll.allocsPerFrame())});
  }
  std::printf("Speed and agreement (%s = %d threads)\n", tn.c_str(), n);
  printTable({"scene", "size", "triangles", "pixels shaded", "lightlab ms " + tn, "best",
              "llvmpipe ms " + tn, "best", "llvmpipe/lightlab", "Mtri/s", "Mpix/s", "PSNR dB",
              "% >2/255", "RSS MiB ll/mesa", "allocs/frame"},
             rows);
  // Shadow maps' cost: `shadows` against `default` at the same size (--width/--height).
  const auto find = [&](const char* name) {
    const auto it = std::find_if(results.begin(), results.end(),
                                 [&](const SceneResult& r) { return r.name == name; });
    return it == results.end() ? nullptr : &*it;
  };
  const SceneResult* shadowed = find("shadows");
  const SceneResult* plain = find("default");
  if (shadowed != nullptr && plain != nullptr && shadowed->width == plain->width &&
      shadowed->height == plain->height) {
    std::printf("shadows / default (shadow maps' cost, %dx%d, %s): %s\n", plain->width,
                plain->height, tn.c_str(),
                fmtSpread(ratios(shadowed->lightlab.at(n), plain->lightlab.at(n))).c_str());
  }
}

// The thread-scaling table: 1 thread against n.
void printScalingTable(const std::vector<SceneResult>& results, int n) {
  const std::string tn = fmt::format("{}t", n);
  std::vector<std::vector<std::string>> rows;
  for (const SceneResult& s : results) {
    const Series& l1 = s.lightlab.at(1);
    const Series& ln = s.lightlab.at(n);
    const Series& m1 = s.mesa.at(1);
    const Series& mn = s.mesa.at(n);
    rows.push_back({s.name, fmt::format("{:.2f}", l1.medianMs()),
                    fmt::format("{:.2f}", ln.medianMs()), fmtSpread(ratios(l1, ln)),
                    fmt::format("{:.2f}", m1.medianMs()), fmt::format("{:.2f}", mn.medianMs()),
                    fmtSpread(ratios(m1, mn))});
  }
  std::printf("Thread scaling (ms/frame; speed-up: median (min-max) over the rounds)\n");
  printTable({"scene", "lightlab 1t", "lightlab " + tn, "speed-up", "llvmpipe 1t", "llvmpipe " + tn,
              "speed-up"},
             rows);
}

// lightlab's stage times at n threads and the GFLOP/s they reach against peak.
void printStageTable(const std::vector<SceneResult>& results, int n, const RunInfo& info) {
  const PeakFlops& peak = info.peak;
  const Bandwidth& bandwidth = info.bandwidth;
  const std::string tn = fmt::format("{}t", n);
  std::vector<std::vector<std::string>> rows;
  const double peakG = peak.gflops();
  for (const SceneResult& s : results) {
    const Series& ll = s.lightlab.at(n);
    const double vertexMs = ll.allFrames(&FrameTimes::vertex);
    const double setupMs = ll.allFrames(&FrameTimes::setup);
    const double rasterMs = ll.allFrames(&FrameTimes::raster);
    const double vg = vertexMs > 0 ? s.vertexGflop / (vertexMs / 1e3) : 0.0;
    const double fg = rasterMs > 0 ? s.fragmentGflop / (rasterMs / 1e3) : 0.0;
    rows.push_back({s.name, fmt::format("{:.2f}", vertexMs), fmt::format("{:.2f}", setupMs),
                    fmt::format("{:.2f}", rasterMs), fmt::format("{:.3f}", s.vertexGflop),
                    fmt::format("{:.2f}", vg), fmt::format("{:.2f}", 100.0 * vg / peakG),
                    fmt::format("{:.3f}", s.fragmentGflop), fmt::format("{:.2f}", fg),
                    fmt::format("{:.2f}", 100.0 * fg / peakG)});
  }
  std::printf("lightlab stages (%s; medians of RenderStats over all rounds) against peak\n",
              tn.c_str());
  printTable({"scene", "vertex ms", "setup ms", "raster ms", "vertex GFLOP", "vertex GFLOP/s",
              "% peak", "fragment GFLOP", "fragment GFLOP/s", "% peak"},
             rows);
  std::printf(
      "peak: %d cores x %.1f GFLOP/s per core (FMA loop, %s, 12 independent chains, "
      "single precision) = %.1f GFLOP/s\n",
      peak.cores, peak.gflopsPerCore, peak.isa.c_str(), peakG);
  // What the threads really get together: two vCPUs on one core's vector units reach about 1x,
  // and then no renderer's 2-thread speed-up can pass it (the scaling table says so).
  std::printf("peak measured on %d threads together: %.1f GFLOP/s, %.2fx one thread%s\n",
              peak.threadsTogether, peak.gflopsTogether, peak.togetherSpeedup(),
              peak.threadsTogether > 1 && peak.togetherSpeedup() < 0.8 * peak.threadsTogether
                  ? " (the hardware threads share vector units: thread scaling is capped near it)"
                  : "");
  std::printf(
      "memory: read %.1f GB/s, write %.1f GB/s on 1 thread; read %.1f, write %.1f GB/s on %d "
      "threads together (64 MiB a thread, best pass; plain stores)\n",
      bandwidth.read1, bandwidth.write1, bandwidth.readN, bandwidth.writeN, bandwidth.threads);
  if (bandwidth.threads > 1) {
    // Where the host put the vCPUs: far apart, every line that passes between the threads waits
    // longer, and the 2-thread times grow (docs/performance.md, session 40).
    auto trip = [](double ns) {
      return ns > 0.0 ? fmt::format("{:.0f} ns", ns)
                      : std::string("not measured (the threads did not run at once)");
    };
    const double worst = std::max(info.roundTripBefore, info.roundTripAfter);
    std::printf("between the threads: a cache line's round trip %s before the scenes, %s after%s\n",
                trip(info.roundTripBefore).c_str(), trip(info.roundTripAfter).c_str(),
                worst > 200.0
                    ? " (far apart, as across dies: 2-thread times run longer than with ~100 ns)"
                    : "");
  }
  std::printf("%s\n", describeFlopModel().c_str());
}

// The ray-tracing table (lightlab's trace::render beside POV-Ray where povVersion is not empty).
void printTraceTable(const std::vector<TraceResult>& traced, const std::string& povVersion, int n) {
  const std::string tn = fmt::format("{}t", n);
  std::printf("\nRay tracing (%s = %d threads; one ray per pixel centre, no antialiasing)\n",
              tn.c_str(), n);
  std::printf("peer: %s\n",
              povVersion.empty()
                  ? "POV-Ray is not installed (Debian povray): its columns are skipped"
                  : (povVersion + ", +WT" + std::to_string(n) +
                     ", the scene from lightlab code --pov (docs/pov.md)")
                        .c_str());
  std::vector<std::string> header = {"scene", "size", "triangles"};
  if (!povVersion.empty()) {
    header.insert(header.end(),
                  {"POV-Ray trace s " + tn, "parse s", "bounding s", "wall s", "POV Mrays/s"});
  }
  header.insert(header.end(), {"lightlab s " + tn, "Mrays/s"});
  if (!povVersion.empty()) header.push_back("POV-Ray/lightlab");
  std::vector<std::vector<std::string>> rows;
  for (const TraceResult& t : traced) {
    std::vector<std::string> row = {t.name, fmt::format("{}x{}", t.width, t.height),
                                    fmt::format("{}", t.triangles)};
    const double povTrace = t.pov.empty() ? 0.0 : medianOf(t.pov, &PovRun::traceSeconds);
    if (!t.pov.empty()) {
      // POV-Ray's rays: camera, reflected and refracted ("Rays") plus shadow rays.
      const PovRun& r = t.pov.front();
      row.insert(row.end(),
                 {fmt::format("{:.3f}", povTrace),
                  fmt::format("{:.3f}", medianOf(t.pov, &PovRun::parseSeconds)),
                  fmt::format("{:.3f}", medianOf(t.pov, &PovRun::boundingSeconds)),
                  fmt::format("{:.3f}", medianOf(t.pov, &PovRun::wallSeconds)),
                  fmt::format("{:.2f}", double(r.rays + r.shadowRays) / povTrace / 1e6)});
    }
    if (!t.lightlab.empty()) {
      std::vector<double> v;
      for (const TraceRun& r : t.lightlab) v.push_back(r.seconds);
      const double sec = median(std::move(v));
      const TraceRun& r = t.lightlab.front();
      row.insert(row.end(),
                 {fmt::format("{:.3f}", sec),
                  fmt::format("{:.2f}",
                              double(r.primaryRays + r.shadowRays + r.secondaryRays) / sec / 1e6)});
      if (!t.pov.empty()) row.push_back(fmtRatio(povTrace / sec));
    }
    rows.push_back(std::move(row));
  }
  printTable(header, rows);
  for (const TraceResult& t : traced) {
    if (!t.interactive || t.lightlab.empty()) continue;
    std::vector<double> v;
    bool kept = true;
    for (const TraceRun& r : t.lightlab) v.push_back(r.seconds), kept = kept && r.bvhKept;
    const double sec = median(std::move(v));
    std::printf(
        "%s: lightlab %.1f frames/s (%.1f ms a frame: the median frame of each round, the "
        "median round; one trace::Renderer kept, a light moved every frame, the BVH %s)\n",
        t.name.c_str(), 1.0 / sec, 1e3 * sec, kept ? "kept" : "NOT kept");
  }
  for (const TraceResult& t : traced) {
    if (t.pov.empty()) continue;
    const PovRun& r = t.pov.front();
    std::printf(
        "%s: POV-Ray rays: %llu camera+secondary (%llu reflected, %llu refracted), %llu "
        "shadow\n",
        t.name.c_str(), static_cast<unsigned long long>(r.rays),
        static_cast<unsigned long long>(r.reflectedRays),
        static_cast<unsigned long long>(r.refractedRays),
        static_cast<unsigned long long>(r.shadowRays));
  }
}

// The whole run as JSON, written atomically to o.json.
void writeJson(const Options& o, const RunInfo& info, const std::vector<SceneResult>& results,
               const std::vector<TraceResult>& traced) {
  const int n = o.threads;
  nlohmann::json j;
  j["cpu"] = cpuModel();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["threads"] = n;
  j["rounds"] = o.rounds;
  j["frames"] = o.frames;
  j["warmup"] = o.warmup;
  j["load_average"] = {{"before", info.loadBefore}, {"after", info.loadAfter}};
  j["mesa"] = {{"renderer", info.glRenderer}, {"version", info.glVersion}};
  j["peak"] = {{"isa", info.peak.isa},
               {"cores", info.peak.cores},
               {"gflops_per_core", info.peak.gflopsPerCore},
               {"gflops", info.peak.gflops()},
               {"threads_together", info.peak.threadsTogether},
               {"gflops_together", info.peak.gflopsTogether}};
  j["memory_gbps"] = {{"threads", info.bandwidth.threads},
                      {"read_1_thread", info.bandwidth.read1},
                      {"write_1_thread", info.bandwidth.write1},
                      {"read", info.bandwidth.readN},
                      {"write", info.bandwidth.writeN}};
  j["round_trip_ns"] = {{"before", info.roundTripBefore}, {"after", info.roundTripAfter}};
  j["flop_model"] = describeFlopModel();
  for (const SceneResult& s : results) j["scenes"].push_back(sceneJson(s, info.scaling, n));
  for (const TraceResult& t : traced) j["raytrace"].push_back(traceJson(t, info.povVersion));
  writeFileAtomically(o.json, j.dump(2) + "\n");
}
}  // namespace lightlab::bench
