#include "photon_bench.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <tuple>
#include <vector>

#include "lightlab/global/pathtrace.h"
#include "lightlab/global/photon.h"
#include "lightlab/image/hdr.h"
#include "lightlab/image/png.h"
#include "lightlab/scene/scene_json.h"
#include "pov_runner.h"

namespace lightlab::bench {

namespace {

using Clock = std::chrono::steady_clock;

// The picture as POV-Ray writes it with File_Gamma=1.0: each channel clamped to [0, 1] and
// rounded to a byte, read back as a linear value.
HdrImage asBytes(const HdrImage& image) {
  HdrImage out(image.width(), image.height());
  const ToneMap linear;  // exposure 1, linear transfer
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        out.at(x, y)[c] = float(toneMapValue(image.at(x, y)[c], linear)) / 255.0f;
      }
    }
  }
  return out;
}

HdrImage asBytes(const Image& image) {
  HdrImage out(image.width(), image.height());
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      for (int c = 0; c < 3; ++c) out.at(x, y)[c] = float(image.at(x, y)[c]) / 255.0f;
    }
  }
  return out;
}

// The mean of each block × block pixels: the Monte Carlo noise of the reference (and of the
// picture) averaged down, so that the error left is mostly the picture's bias.
HdrImage blockMeans(const HdrImage& image, int block) {
  HdrImage out(image.width() / block, image.height() / block);
  for (int y = 0; y < out.height(); ++y) {
    for (int x = 0; x < out.width(); ++x) {
      glm::vec3 sum(0.0f);
      for (int j = 0; j < block; ++j) {
        for (int i = 0; i < block; ++i) sum += image.at(x * block + i, y * block + j);
      }
      out.at(x, y) = sum / float(block * block);
    }
  }
  return out;
}

struct Error {
  double pixelRmse = 0.0, blockRmse = 0.0, mean = 0.0;
};

Error errorOf(const HdrImage& picture, const HdrImage& reference) {
  if (picture.width() != reference.width() || picture.height() != reference.height()) return {};
  const HdrDifference p = compareHdr(picture, reference, 8);
  const HdrDifference b = compareHdr(blockMeans(picture, 8), blockMeans(reference, 8), 1);
  return {p.rmse, b.rmse, p.referenceMean};
}

struct Row {
  const char* name;
  std::vector<double> seconds;
  Error error;
};

}  // namespace

// The glass's OpenGL specular term (a highlight of shininess 100 in the scene, for the local
// model) is off for all three: photon mapping does not model it, the path tracer takes it as a
// Blinn-Phong lobe on top of the glass's reflection and refraction (more light out than in) and
// POV-Ray as highlights, so with it the three would not draw the same sphere.
void runPhotonPovComparison(const Options& o, const std::string& povVersion) {
  // --quick: 32x24, so that POV-Ray's radiosity + photons fits the smoke test's budget.
  const int width = o.width > 0 ? o.width : o.quick ? 32 : 640;
  const int height = o.height > 0 ? o.height : o.quick ? 24 : 480;
  const Scene scene =
      loadSceneFile(LIGHTLAB_EXAMPLES_DIR "/scenes/cornell_box_glass.json",
                    {"lights[0].enabled=false", "materials.glass.specular=[0,0,0,1]",
                     "width=" + std::to_string(width), "height=" + std::to_string(height)});
  // POV-Ray's picture linear, as the others are compared (its File_Gamma follows the scene's
  // tone map, sRGB in the Cornell box scenes).
  Scene linearScene = scene;
  linearScene.toneMap = ToneMap{};
  Scene quick = scene;
  if (o.quick) {
    quick.photon.globalPhotons = 5000;
    quick.photon.causticPhotons = 5000;
    quick.photon.gatherRays = 4;
    quick.photon.passes = 4;
    quick.photon.photonsPerPass = 5000;
  }
  // The reference: the path tracer, its noise averaged over 8 × 8 blocks for the block error.
  PathTraceSettings reference = scene.pathtrace;
  reference.samples = o.quick ? 16 : 128;
  const Clock::time_point r0 = Clock::now();
  const HdrImage truth = asBytes(global::pathTrace(scene, reference, {.threads = o.threads}));
  const double referenceSeconds = std::chrono::duration<double>(Clock::now() - r0).count();
  std::fprintf(stderr, "  photon    reference: the path tracer, %d paths/pixel, %.1f s\n",
               reference.samples, referenceSeconds);

  Row gather{"lightlab photon (final gather)", {}, {}};
  Row progressive{"lightlab photon (progressive)", {}, {}};
  Row matched{"lightlab photon (16 gather, 4 shadow)", {}, {}};
  Row pov{"POV-Ray radiosity + photons", {}, {}};
  Scene progressiveScene = quick;
  progressiveScene.photon.method = PhotonMethod::Progressive;
  // One shadow ray a hit point a pass: 64 over the defaults' 64 passes.
  progressiveScene.photon.directSamples = 1;
  // The final gather at POV-Ray's error rather than below it: a third of the gather rays, half
  // the shadow rays.
  Scene matchedScene = quick;
  matchedScene.photon.gatherRays = o.quick ? 2 : 16;
  matchedScene.photon.directSamples = 4;
  HdrImage gatherPicture(1, 1), progressivePicture(1, 1), matchedPicture(1, 1);
  Image povPicture(1, 1);
  for (int round = 0; round < o.rounds; ++round) {
    // POV-Ray's photons and radiosity pretrace take seconds at any size: not under --quick.
    if (!povVersion.empty() && !o.quick) {
      const PovRun p = runPovray(linearScene, o.threads, {.radiosity = true, .photons = true});
      pov.seconds.push_back(p.wallSeconds);
      povPicture = p.image;
      std::fprintf(stderr,
                   "  photon    round %d/%d  POV-Ray  %d threads %8.3f s (radiosity %.3f s, "
                   "trace %.3f s)\n",
                   round + 1, o.rounds, o.threads, p.wallSeconds, p.radiositySeconds,
                   p.traceSeconds);
    }
    for (auto [row, s, picture] : {std::tuple{&gather, &quick, &gatherPicture},
                                   std::tuple{&progressive, &progressiveScene, &progressivePicture},
                                   std::tuple{&matched, &matchedScene, &matchedPicture}}) {
      const Clock::time_point t0 = Clock::now();
      *picture = global::renderPhotonMap(*s, o.threads);
      row->seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      std::fprintf(stderr, "  photon    round %d/%d  %s %d threads %8.3f s\n", round + 1, o.rounds,
                   row->name, o.threads, row->seconds.back());
    }
  }
  gather.error = errorOf(asBytes(gatherPicture), truth);
  progressive.error = errorOf(asBytes(progressivePicture), truth);
  matched.error = errorOf(asBytes(matchedPicture), truth);
  if (!pov.seconds.empty()) pov.error = errorOf(asBytes(povPicture), truth);
  if (!o.images.empty()) {
    std::filesystem::create_directories(o.images);
    const std::filesystem::path dir = o.images;
    const ToneMap linear;
    writePng(toneMap(gatherPicture, linear), dir / "photon_gather_lightlab.png");
    writePng(toneMap(progressivePicture, linear), dir / "photon_progressive_lightlab.png");
    if (!pov.seconds.empty()) writePng(povPicture, dir / "photon_povray.png");
  }

  std::printf(
      "\nPhoton mapping against POV-Ray: the Cornell box with the glass sphere, %dx%d, %d "
      "threads, the glass's OpenGL specular term off; errors against the path tracer (%d "
      "paths/pixel), all clamped linear bytes as POV-Ray writes them\n",
      width, height, o.threads, reference.samples);
  std::printf("%-38s %10s %12s %12s %10s\n", "renderer", "s", "RMSE", "8x8 RMSE", "POV/this");
  const double povSeconds = pov.seconds.empty() ? 0.0 : median(pov.seconds);
  for (const Row* row : {&pov, &gather, &progressive, &matched}) {
    if (row->seconds.empty()) {
      std::printf("%-38s %10s %12s %12s %10s   (%s)\n", row->name, "-", "-", "-", "-",
                  povVersion.empty() ? "POV-Ray is not installed" : "not run under --quick");
      continue;
    }
    const double s = median(row->seconds);
    const Error& e = row->error;
    std::printf("%-38s %10.3f %11.4f %12.4f %9.1fx\n", row->name, s, e.pixelRmse, e.blockRmse,
                povSeconds > 0.0 ? povSeconds / s : 0.0);
  }
  std::printf(
      "  RMSE: per pixel, the reference's own noise included; 8x8 RMSE: of 8x8 block means, "
      "mostly each picture's bias; the reference's mean %.4f. POV-Ray's time is its whole "
      "process (wall), lightlab's the render in this process; goal: lightlab >= 10x faster at a "
      "comparable error\n",
      gather.error.mean);
}

}  // namespace lightlab::bench
