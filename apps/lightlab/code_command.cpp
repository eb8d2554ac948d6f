// `lightlab code [scene.json] [-o out.c] [--calls-only] [--pov]`: the OpenGL 1.x C code of a
// scene — a whole OSMesa program that draws it and writes a PNG, or only its lighting calls (what
// the studio shows beside the picture) — or the scene in POV-Ray's language. Written atomically;
// what OpenGL 1.x cannot draw (what POV-Ray draws only approximately) is noted on stderr and in
// the code.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.h"
#include "lightlab/codegen/codegen.h"
#include "lightlab/codegen/pov.h"
#include "output.h"
#include "scene_source.h"

namespace lightlab::cli {

/// `lightlab code [scene.json] [-o out.c] [--calls-only] [--all] [--exact-matrices] [--pov]` (until
/// command.h declares it).
Command addCodeCommand(CLI::App& parent);

Command addCodeCommand(CLI::App& parent) {
  struct Options {
    SceneOptions scene;
    OutputOptions output;
    bool callsOnly = false;
    bool allParameters = false;
    bool exactMatrices = false;
    bool pov = false;
    bool radiosity = false;
    bool photons = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "code",
      "Write the OpenGL 1.x C code of a scene: an OSMesa program that draws it, or only "
      "its lighting calls; or the scene in POV-Ray's language (--pov)");
  addSceneOptions(*app, o->scene, /*withShading=*/true, DrawOptions::None);
  addOutputOptions(*app, o->output, OutputKind::Text, "-");
  CLI::Option* callsOnly =
      app->add_flag("--calls-only", o->callsOnly,
                    "Only the lighting calls (glLightModel, glLightfv, glMaterialfv, ...), as the "
                    "studio shows them, not a whole program");
  CLI::Option* all =
      app->add_flag("--all", o->allParameters,
                    "Every parameter, not only those that differ from OpenGL's defaults");
  CLI::Option* exact =
      app->add_flag("--exact-matrices", o->exactMatrices,
                    "The renderer's float matrices (glLoadMatrixf/glMultMatrixf) instead of "
                    "gluPerspective/gluLookAt; the program then needs no GLU");
  app->add_flag("--pov", o->pov,
                "A POV-Ray 3.7 scene instead of C (docs/pov.md: the mapping, what is "
                "approximate); render it with the povray options its first lines give")
      ->excludes(callsOnly)
      ->excludes(all)
      ->excludes(exact);
  app->add_flag("--radiosity", o->radiosity,
                "With --pov: POV-Ray's radiosity in place of OpenGL's ambient term (as --renderer "
                "radiosity draws the scene): global_settings { radiosity { ... } }, "
                "ambient_light 0, emissive materials lighting the others")
      ->needs(app->get_option("--pov"));
  app->add_flag("--photons", o->photons,
                "With --pov: POV-Ray's radiosity and photons (the caustics), as --renderer photon "
                "draws the scene: photon targets for the objects with optics, each emissive "
                "object also an area light (docs/photon-mapping.md)")
      ->needs(app->get_option("--pov"));
  app->footer(
      "Examples:\n"
      "  lightlab code examples/lecture/13c_spot_light.json -o spot.c\n"
      "  cc -std=c99 spot.c $(pkg-config --cflags --libs osmesa glu) -lm -o spot && ./spot s.png\n"
      "  lightlab code scene.json --calls-only --set shading=flat\n"
      "  lightlab code scene.json --pov -o scene.pov\n"
      "  lightlab code examples/scenes/cornell_box.json --pov --radiosity "
      "--set lights[0].enabled=false -o cornell.pov\n"
      "  lightlab code examples/scenes/cornell_box_glass.json --pov --photons "
      "--set lights[0].enabled=false -o glass.pov\n"
      "  povray +Iscene.pov +Oscene.png +W512 +H384 -D -A File_Gamma=1.0");
  return {app, [o] {
            const SceneFile file = loadCliSceneFile(o->scene);
            const Scene& scene = file.scene;
            checkOutput(o->output, sceneInputs(o->scene, file.sources));
            if (o->pov) {
              const std::string text = codegen::povScene(
                  scene, {.radiosity = o->radiosity || o->photons, .photons = o->photons});
              for (const std::string& note : codegen::povApproximations(scene)) {
                fmt::print(stderr, "lightlab: note: {}\n", note);
              }
              writeOutput(o->output, text);
              return kExitOk;
            }
            codegen::ProgramOptions options;
            options.calls.allParameters = o->allParameters;
            options.calls.glu = !o->exactMatrices;
            const std::string text = o->callsOnly ? codegen::lightingCalls(scene, options.calls)
                                                  : codegen::cProgram(scene, options);
            for (const std::string& note : codegen::substitutions(scene)) {
              fmt::print(stderr, "lightlab: note: {}\n", note);
            }
            writeOutput(o->output, text);
            return kExitOk;
          }};
}

}  // namespace lightlab::cli
