// `lightlab compare [scene.json] -o out.png`: the lecture's comparison of shading models — the
// same scene under flat, interpolated, Gouraud and Phong shading side by side, labelled; with
// --coarse-set, a second row renders a coarser tessellation of the same scene.
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "lightlab/fixed/names.h"
#include "lightlab/image/png.h"
#include "scene_source.h"
#include "sheet.h"

namespace lightlab::cli {

Command addCompareCommand(CLI::App& parent) {
  struct Options {
    SceneOptions scene;
    std::string output = "compare.png";
    std::vector<std::string> coarse;
    std::string fineLabel = "fine";
    std::string coarseLabel = "coarse";
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "compare",
      "Render one labelled panel per shading model (flat, interpolated, Gouraud, Phong)");
  addSceneOptions(*app, o->scene, /*withShading=*/false);
  app->add_option("-o,--output", o->output, "Output PNG, written atomically")
      ->capture_default_str();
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
            std::vector<Panel> panels;
            const bool twoRows = !o->coarse.empty();
            for (int rowIndex = 0; rowIndex < (twoRows ? 2 : 1); ++rowIndex) {
              for (const EnumName<Shading>& m : kShadingNames) {
                SceneOptions so = o->scene;
                so.shading = m.name;
                if (rowIndex == 1)
                  so.overrides.insert(so.overrides.end(), o->coarse.begin(), o->coarse.end());
                const Scene s = loadCliScene(so);
                std::string caption(m.display);
                if (twoRows) caption += ", " + (rowIndex == 0 ? o->fineLabel : o->coarseLabel);
                panels.push_back({renderCliScene(s, so), caption});
              }
            }
            writePng(makeSheet(panels, 4, "Shading models: flat, interpolated, Gouraud, Phong"),
                     o->output);
            return kExitOk;
          }};
}

}  // namespace lightlab::cli
