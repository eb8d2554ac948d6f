// `lightlab materials -o sheet.png`: the classic sheet of every OpenGL material preset, each on a
// sphere (or a teapot) under the same white light, labelled with its name.
#include <algorithm>
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include <fmt/format.h>

#include "command.h"
#include "lightlab/fixed/names.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/render/render.h"
#include "lightlab/scene/input_error.h"
#include "lightlab/scene/materials.h"
#include "options.h"
#include "output.h"
#include "sheet.h"

namespace lightlab::cli {

Command addMaterialsCommand(CLI::App& parent) {
  struct Options {
    OutputOptions output;
    std::string shape = "sphere";
    std::string shading = "phong";
    int cell = 128;
    int columns = 6;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "materials", "Render the sheet of the 29 classic OpenGL material presets, labelled");
  addOutputOptions(*app, o->output, OutputKind::Image, "materials.png");
  app->add_option("--shape", o->shape, "Object to show each material on (any case)")
      ->transform(choiceOf({"sphere", "teapot", "torus", "cube"}, "a shape"))
      ->capture_default_str();
  app->add_option("--shading", o->shading, "Shading model (any case)")
      ->transform(choiceOf(namesOf(kShadingNames), "a shading model"))
      ->capture_default_str();
  app->add_option("--cell", o->cell, "Size of each panel in pixels")
      ->check(integerIn(16, 1024))
      ->capture_default_str();
  app->add_option("--columns", o->columns, "Panels per row")
      ->check(integerIn(1, 29))
      ->capture_default_str();
  app->add_option("--threads", o->threads, "Render threads (0 = every core)")
      ->check(integerIn(0, 1024));
  return {app, [o] {
            const int count = int(materialPresets().size());
            const SheetSize sheet = sheetSize(o->cell, o->cell, count, o->columns, true);
            if (sheet.width > Image::kMaxSize || sheet.height > Image::kMaxSize) {
              const SheetSize most = largestPanel(count, o->columns, true);
              throw InputError(
                  "--cell", 0, 0,
                  fmt::format("{} panels of {}x{} in rows of {} make a {}x{} sheet, over the "
                              "largest picture, {}x{}: with --columns {}, --cell must be at "
                              "most {}",
                              count, o->cell, o->cell, o->columns, sheet.width, sheet.height,
                              Image::kMaxSize, Image::kMaxSize, o->columns,
                              std::min(most.width, most.height)));
            }
            checkOutput(o->output, {});
            ShapeParams params;
            params.slices = 48;
            params.stacks = 24;
            params.grid = 8;
            params.size = 1.4f;
            params.innerRadius = 0.3f;
            params.outerRadius = 0.65f;
            auto mesh = std::make_shared<const Mesh>(
                makeShape(o->shape == "sphere" ? "uvSphere" : o->shape, params));
            Scene s;
            s.width = s.height = o->cell;
            // The sheet's background colour, transparent (seen with --alpha).
            s.clearColor = glm::vec4(24, 24, 28, 0) / 255.0f;
            s.camera.viewFromWorld =
                glm::lookAt(glm::vec3(0, 0.5f, 3.6f), glm::vec3(0), glm::vec3(0, 1, 0));
            s.camera.fovyDegrees = 40.0f;
            s.shading = fromName(kShadingNames, o->shading).value_or(Shading::Phong);
            Light& key = s.lighting.lights[0];
            key.setEnabled(true);
            key.setPosition(glm::vec4(-1.0f, 1.2f, 1.5f, 0.0f));
            std::vector<Panel> panels;
            for (const MaterialPreset& preset : materialPresets()) {
              Scene cell = s;
              Object obj;
              obj.mesh = mesh;
              obj.front = preset.material;
              obj.back = preset.material;
              cell.objects.push_back(obj);
              panels.push_back(
                  {raster::render(cell, {.threads = o->threads, .progress = {}}), preset.name});
            }
            writeOutput(o->output,
                        makeSheet(panels, o->columns,
                                  "The classic OpenGL materials (GL_AMBIENT, GL_DIFFUSE, "
                                  "GL_SPECULAR, GL_SHININESS)"));
            return kExitOk;
          }};
}

}  // namespace lightlab::cli
