// `lightlab profile [scene.json] --row Y -o out.png`: the picture with an intensity plot along
// one scan line under it — the lecture's Mach bands: a flat-shaded surface is a staircase of
// constant intensities, and the eye exaggerates each step; Gouraud turns the staircase into a
// polyline whose kinks still show as bands; Phong smooths it.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.h"
#include "lightlab/image/text.h"
#include "lightlab/scene/input_error.h"
#include "options.h"
#include "output.h"
#include "scene_source.h"

namespace lightlab::cli {
namespace {

void line(Image& img, int x0, int y0, int x1, int y1, glm::u8vec4 c) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  for (int err = dx + dy;;) {
    if (x0 >= 0 && y0 >= 0 && x0 < img.width() && y0 < img.height()) img.at(x0, y0) = c;
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

}  // namespace

Command addProfileCommand(CLI::App& parent) {
  struct Options {
    SceneOptions scene;
    OutputOptions output;
    int row = -1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "profile", "Render a scene and plot the intensity along one image row (Mach bands)");
  addSceneOptions(*app, o->scene);
  addOutputOptions(*app, o->output, OutputKind::Image, "profile.png");
  app->add_option("--row", o->row, "Image row to plot, from the top (default: the middle)")
      ->check(integerIn(0, Image::kMaxSize - 1));
  return {app, [o] {
            const int plotHeight = 160, margin = 24;
            const SceneFile file = loadCliSceneFile(o->scene);
            const Scene& s = file.scene;
            // Everything the picture needs checked before it is rendered.
            if (s.height > Image::kMaxSize - plotHeight - margin) {
              throw InputError(
                  "--size", 0, 0,
                  fmt::format("the image's height {} leaves no room for the plot: the picture "
                              "with it must fit in {} rows, so the height must be in [1, {}]",
                              s.height, Image::kMaxSize, Image::kMaxSize - plotHeight - margin));
            }
            const int row = o->row < 0 ? s.height / 2 : o->row;
            if (row >= s.height) {
              throw InputError(
                  "--row", 0, 0,
                  fmt::format("row {} is outside the image: expected [0, {}]", row, s.height - 1));
            }
            checkOutput(o->output, sceneInputs(o->scene, file.sources));
            const Image img = renderCliScene(s, o->scene);
            // The picture as rendered (its alpha too: the output drops it unless --alpha), the
            // plot under it on white.
            Image out(img.width(), img.height() + plotHeight + margin, {255, 255, 255, 255});
            std::copy(img.pixels().begin(), img.pixels().end(), out.pixels().begin());
            // Mark the row, and plot luminance (Rec. 601 weights) of each pixel along it.
            for (int x = 0; x < img.width(); x += 2) out.at(x, row) = {255, 0, 0, 255};
            const int top = img.height() + margin, bottom = top + plotHeight - 1;
            line(out, 0, bottom, img.width() - 1, bottom, {0, 0, 0, 255});
            line(out, 0, top, 0, bottom, {0, 0, 0, 255});
            int px = -1, py = -1;
            for (int x = 0; x < img.width(); ++x) {
              const glm::u8vec4 c = img.at(x, row);
              const float lum = (0.299f * c.r + 0.587f * c.g + 0.114f * c.b) / 255.0f;
              const int y = bottom - int(std::lround(lum * float(plotHeight - 1)));
              if (px >= 0) line(out, px, py, x, y, {200, 30, 30, 255});
              px = x, py = y;
            }
            drawText(out, 4, img.height() + 4, fmt::format("intensity along row {}", row), 14.0f,
                     {0, 0, 0, 255});
            writeOutput(o->output, out);
            return kExitOk;
          }};
}

}  // namespace lightlab::cli
