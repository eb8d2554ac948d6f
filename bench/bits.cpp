// lightlab-bits: one line per benchmark scene and thread count with a hash of the CPU
// renderer's colour and depth buffers, for scripts/same-bits.sh (a refactor keeps every bit).
// It uses only the renderer's public API, so the same source builds against older revisions.
//   lightlab-bits [--quick]
//   lightlab-bits --profile SCENE   five frames of one scene at one thread, nothing printed: for
//                                   instruction counts, e.g. valgrind --tool=callgrind
//                                   --collect-atstart=no --toggle-collect='*Renderer::render*'

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "bench_scenes.h"
#if __has_include("lightlab/render/render.h")
#include "lightlab/render/render.h"
#else
#include "lightlab/raster/raster.h"
#endif

namespace {

/// FNV-1a, 64 bits, over `bytes` bytes.
std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = 14695981039346656037u) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211u;
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lightlab;
  bool quick = false;
  std::string profile;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--profile") == 0 && i + 1 < argc) {
      profile = argv[++i];
    } else {
      std::fprintf(stderr,
                   "lightlab-bits: unknown argument '%s' (expected: --quick, --profile SCENE)\n",
                   argv[i]);
      return 2;
    }
  }
  try {
    if (!profile.empty()) {
      for (const bench::BenchScene& b : bench::benchScenes()) {
        if (b.name != profile) continue;
        const Scene scene = b.make(bench::SceneOptions{.width = 0, .height = 0, .quick = quick});
        raster::Renderer renderer(raster::RenderOptions{.threads = 1, .progress = {}});
        for (int frame = 0; frame < 5; ++frame) renderer.render(scene);
        return 0;
      }
      std::fprintf(stderr, "lightlab-bits: unknown scene '%s'\n", profile.c_str());
      return 2;
    }
    for (const bench::BenchScene& b : bench::benchScenes()) {
      const Scene scene = b.make(bench::SceneOptions{.width = 0, .height = 0, .quick = quick});
      for (int threads : {1, 2, 3}) {
        for (bool simd : {true, false}) {
          if (!simd && threads != 1) continue;
          raster::Renderer renderer(
              raster::RenderOptions{.threads = threads, .progress = {}, .simd = simd});
          const raster::Framebuffer& fb = renderer.render(scene);
          const std::uint64_t color = fnv1a(fb.color.data(), fb.color.size() * sizeof fb.color[0]);
          const std::uint64_t depth = fnv1a(fb.depth.data(), fb.depth.size() * sizeof fb.depth[0]);
          std::printf("bench/%s%s threads=%d%s colour=%016llx depth=%016llx\n", b.name.c_str(),
                      quick ? "-quick" : "", threads, simd ? "" : " simd=off",
                      static_cast<unsigned long long>(color),
                      static_cast<unsigned long long>(depth));
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lightlab-bits: %s\n", e.what());
    return 1;
  }
  return 0;
}
