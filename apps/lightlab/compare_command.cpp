// `lightlab compare [scene.json] -o out.png`: the lecture's comparison of shading models — the
// same scene under flat, interpolated, Gouraud and Phong shading side by side, labelled; with
// --coarse-set, a second row renders a coarser tessellation of the same scene.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.h"
#include "lightlab/fixed/names.h"
#include "lightlab/image/hdr.h"
#include "lightlab/scene/input_error.h"
#include "output.h"
#include "scene_source.h"
#include "sheet.h"

namespace lightlab::cli {
namespace {

// The scene of one panel. An error in a --coarse-set override (which the loader reports as
// "--set KEY=VALUE", the row's overrides being --set's) is reported as the --coarse-set it is.
SceneFile loadPanel(const SceneOptions& so, const std::vector<std::string>& coarse) {
  try {
    return loadCliSceneFile(so);
  } catch (const InputError& e) {
    for (const std::string& c : coarse) {
      if (e.file() == "--set " + c) {
        throw InputError("--coarse-set " + c, e.line(), e.column(), e.message());
      }
    }
    throw;
  }
}

}  // namespace

Command addCompareCommand(CLI::App& parent) {
  struct Options {
    SceneOptions scene;
    OutputOptions output;
    std::vector<std::string> coarse;
    std::string fineLabel = "fine";
    std::string coarseLabel = "coarse";
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "compare",
      "Render one labelled panel per shading model (flat, interpolated, Gouraud, Phong)");
  addSceneOptions(*app, o->scene, /*withShading=*/false);
  addOutputOptions(*app, o->output, OutputKind::Image, "compare.png");
  app->add_option("--coarse-set", o->coarse,
                  "Overrides for a second, coarse row (e.g. --coarse-set "
                  "objects[0].params.slices=10); repeatable. Without it: one row")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one KEY=VALUE per --set: never swallow the scene file
  app->add_option("--fine-label", o->fineLabel, "Caption suffix of the first row")
      ->capture_default_str();
  app->add_option("--coarse-label", o->coarseLabel, "Caption suffix of the coarse row")
      ->capture_default_str();
  return {app, [o] {
            const bool twoRows = !o->coarse.empty();
            const int rows = twoRows ? 2 : 1, columns = int(kShadingNames.size());
            // Each row's scene loaded (a panel differs from its row's only in the shading) and
            // the sheet's size checked before anything renders.
            std::vector<Scene> rowScenes;
            std::vector<std::filesystem::path> inputs;
            for (int rowIndex = 0; rowIndex < rows; ++rowIndex) {
              SceneOptions so = o->scene;
              if (rowIndex == 1)
                so.overrides.insert(so.overrides.end(), o->coarse.begin(), o->coarse.end());
              SceneFile panel = loadPanel(so, o->coarse);
              const auto in = sceneInputs(so, panel.sources);
              rowScenes.push_back(std::move(panel.scene));
              inputs.insert(inputs.end(), in.begin(), in.end());
            }
            const Scene& first = rowScenes.front();
            const SheetSize sheet =
                sheetSize(first.width, first.height, rows * columns, columns, /*title=*/true);
            if (sheet.width > Image::kMaxSize || sheet.height > Image::kMaxSize) {
              const SheetSize most = largestPanel(rows * columns, columns, /*title=*/true);
              throw InputError(
                  "--size", 0, 0,
                  fmt::format("panels of {}x{} make a {}x{} sheet ({} per row, {} row{}), over the "
                              "largest picture, {}x{}: the panel size must be at most {}x{}",
                              first.width, first.height, sheet.width, sheet.height, columns, rows,
                              rows == 1 ? "" : "s", Image::kMaxSize, Image::kMaxSize, most.width,
                              most.height));
            }
            checkOutput(o->output, inputs);
            std::vector<Panel> panels;
            for (int rowIndex = 0; rowIndex < rows; ++rowIndex) {
              for (const EnumName<Shading>& m : kShadingNames) {
                Scene s = rowScenes[std::size_t(rowIndex)];
                s.shading = m.value;
                std::string caption(m.display);
                if (twoRows) caption += ", " + (rowIndex == 0 ? o->fineLabel : o->coarseLabel);
                Image panel = renderCliScene(s, o->scene);
                toneMapInPlace(panel, s.toneMap);
                panels.push_back({std::move(panel), caption});
              }
            }
            writeOutput(o->output, makeSheet(panels, columns,
                                             "Shading models: flat, interpolated, Gouraud, Phong"));
            return kExitOk;
          }};
}

}  // namespace lightlab::cli
