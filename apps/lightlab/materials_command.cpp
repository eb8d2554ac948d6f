// `lightlab materials -o sheet.png`: the classic sheet of every OpenGL material preset, each on a
// sphere (or a teapot) under the same white light, labelled with its name.
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "command.h"
#include "lightlab/fixed/names.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/image/png.h"
#include "lightlab/render/render.h"
#include "lightlab/scene/materials.h"
#include "sheet.h"

namespace lightlab::cli {

Command addMaterialsCommand(CLI::App& parent) {
  struct Options {
    std::string output = "materials.png";
    std::string shape = "sphere";
    std::string shading = "phong";
    int cell = 128;
    int columns = 6;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "materials", "Render the sheet of the 29 classic OpenGL material presets, labelled");
  app->add_option("-o,--output", o->output, "Output PNG, written atomically")
      ->capture_default_str();
  app->add_option("--shape", o->shape, "Object to show each material on")
      ->check(CLI::IsMember({"sphere", "teapot", "torus", "cube"}))
      ->capture_default_str();
  app->add_option("--shading", o->shading, "Shading model")
      ->check(CLI::IsMember(namesOf(kShadingNames)))
      ->capture_default_str();
  app->add_option("--cell", o->cell, "Size of each panel in pixels")
      ->check(CLI::Range(16, 1024))
      ->capture_default_str();
  app->add_option("--columns", o->columns, "Panels per row")
      ->check(CLI::Range(1, 29))
      ->capture_default_str();
  app->add_option("--threads", o->threads, "Render threads (0 = every core)")
      ->check(CLI::Range(0, 1024));
  return {app, [o] {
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
            s.clearColor = glm::vec4(0, 0, 0, 0);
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
            writePng(makeSheet(panels, o->columns,
                               "The classic OpenGL materials (GL_AMBIENT, GL_DIFFUSE, "
                               "GL_SPECULAR, GL_SHININESS)"),
                     o->output);
            return kExitOk;
          }};
}

}  // namespace lightlab::cli
