#include "pov_runner.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lightlab/codegen/pov.h"
#include "lightlab/image/png.h"

namespace lightlab::bench {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::string text;
  for (std::string line; std::getline(in, line);) text += line + "\n";
  return text;
}

// The number after `label` on its line, e.g. "Rays:              86068" or, for times, the
// seconds in the parentheses of "Trace Time:  0 hours  0 minutes  1 seconds (1.148 seconds)".
double statistic(const std::string& log, const std::string& label, bool parenthesised) {
  const std::size_t at = log.find(label);
  if (at == std::string::npos) return 0.0;
  const std::size_t end = log.find('\n', at);
  std::string line = log.substr(at + label.size(), end - at - label.size());
  if (parenthesised) {
    const std::size_t open = line.find('(');
    if (open == std::string::npos) return 0.0;
    line = line.substr(open + 1);
  }
  return std::strtod(line.c_str(), nullptr);
}

// The CPU-seconds on the line after `label`'s ("Trace Time: … (1.148 seconds)\n  using 2
// thread(s) with 2.281 CPU-seconds total"); 0 where there is none.
double cpuSecondsAfter(const std::string& log, const std::string& label) {
  const std::size_t at = log.find(label);
  if (at == std::string::npos) return 0.0;
  const std::size_t next = log.find('\n', at);
  if (next == std::string::npos) return 0.0;
  const std::size_t end = log.find('\n', next + 1);
  const std::string line = log.substr(next + 1, end == std::string::npos ? end : end - next - 1);
  const std::size_t with = line.find(" with ");
  if (with == std::string::npos || line.find("CPU-seconds") == std::string::npos) return 0.0;
  return std::strtod(line.c_str() + with + 6, nullptr);
}

std::string tail(const std::string& text, std::size_t lines) {
  std::size_t at = text.size();
  for (std::size_t n = 0; n <= lines && at > 0; ++n) at = text.rfind('\n', at - 1);
  return at == std::string::npos ? text : text.substr(at + 1);
}

}  // namespace

std::string povrayVersion() {
  std::FILE* p = ::popen("povray --version 2>&1", "r");
  if (p == nullptr) return {};
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, p) != nullptr) out += buffer;
  const int status = ::pclose(p);
  if (status != 0) return {};
  // The version line ("POV-Ray 3.7.0.10.unofficial"), past any configuration-file warnings.
  const std::size_t at = out.find("POV-Ray ");
  if (at == std::string::npos) return {};
  return out.substr(at, out.find('\n', at) - at);
}

PovRun runPovray(const Scene& scene, int threads, const codegen::PovOptions& options) {
  char pattern[] = "/tmp/lightlab-bench-pov-XXXXXX";
  if (::mkdtemp(pattern) == nullptr) throw std::runtime_error("mkdtemp failed");
  const fs::path dir = pattern;
  PovRun run;
  try {
    {
      std::ofstream out(dir / "scene.pov");
      out << codegen::povScene(scene, options);
      if (!out.flush()) throw std::runtime_error("cannot write " + (dir / "scene.pov").string());
    }
    // povray reads and writes only in its working directory unless told otherwise.
    std::string command =
        fmt::format("cd '{}' && povray +Iscene.pov +Oscene.png +WT{}", dir.string(), threads);
    for (const std::string& a : codegen::povArguments(scene)) command += " " + a;
    command += " >povray.log 2>&1";
    const auto t0 = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());
    run.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string log = readText(dir / "povray.log");
    if (status != 0 || log.find("Trace Time:") == std::string::npos) {
      throw std::runtime_error(fmt::format("povray failed (status {}):\n{}", status, tail(log, 8)));
    }
    run.parseSeconds = statistic(log, "Parse Time:", true);
    run.boundingSeconds = statistic(log, "Bounding Time:", true);
    run.traceSeconds = statistic(log, "Trace Time:", true);
    run.traceCpuSeconds = cpuSecondsAfter(log, "Trace Time:");
    if (options.radiosity) run.radiositySeconds = statistic(log, "Radiosity Time:", true);
    run.rays = std::uint64_t(statistic(log, "\nRays:", false));
    run.shadowRays = std::uint64_t(statistic(log, "Shadow Ray Tests:", false));
    run.reflectedRays = std::uint64_t(statistic(log, "Reflected Rays:", false));
    run.refractedRays = std::uint64_t(statistic(log, "Refracted Rays:", false));
    run.image = readPng(dir / "scene.png");
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    throw;
  }
  fs::remove_all(dir);
  return run;
}

}  // namespace lightlab::bench
