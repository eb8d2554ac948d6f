// `lightlab info [scene.json]`: what a scene holds — size, camera, shading, objects with their
// triangle counts, lights by type.
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "lightlab/fixed/names.h"
#include "scene_source.h"

namespace lightlab::cli {
namespace {

std::string_view shadingName(Shading s) {
  return nameOf(kShadingNames, s);
}

const char* lightType(const Light& l) {
  if (l.isDirectional()) return l.isSpot() ? "directional spot" : "directional";
  return l.isSpot() ? "spot" : "point";
}

}  // namespace

Command addInfoCommand(CLI::App& parent) {
  struct Options {
    SceneOptions scene;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app =
      parent.add_subcommand("info", "Describe a scene: size, objects, triangles, lights");
  addSceneOptions(*app, o->scene, /*withShading=*/true, DrawOptions::None);
  app->add_flag("--json", o->json, "Print the description as JSON");
  return {app, [o] {
            const Scene s = loadCliScene(o->scene);
            nlohmann::json j;
            j["width"] = s.width;
            j["height"] = s.height;
            j["shading"] = std::string(shadingName(s.shading));
            j["variant"] = s.variant == LightingVariant::OpenGL ? "opengl" : "textbook";
            std::size_t triangles = 0, vertices = 0;
            nlohmann::json objects = nlohmann::json::array();
            for (std::size_t i = 0; i < s.objects.size(); ++i) {
              const Mesh& m = *s.objects[i].mesh;
              triangles += m.indices.size() / 3;
              vertices += m.positions.size();
              objects.push_back({{"index", i},
                                 {"name", s.objects[i].name},
                                 {"triangles", m.indices.size() / 3},
                                 {"vertices", m.positions.size()},
                                 {"textured", s.objects[i].texture != nullptr}});
            }
            j["objects"] = objects;
            j["triangles"] = triangles;
            j["vertices"] = vertices;
            nlohmann::json lights = nlohmann::json::array();
            nlohmann::json byType = nlohmann::json::object();
            const LightingState eye = eyeLighting(s);
            for (std::size_t i = 0; i < eye.lights.size(); ++i) {
              const Light& l = eye.lights[i];
              if (!l.enabled()) continue;
              lights.push_back({{"index", i}, {"type", lightType(l)}});
              byType[lightType(l)] = byType.value(lightType(l), 0) + 1;
            }
            j["lights"] = lights;
            j["lights_by_type"] = byType;
            if (o->json) {
              fmt::print("{}\n", j.dump(2));
              return kExitOk;
            }
            fmt::print("scene     {}\n",
                       o->scene.file.empty() ? "built-in default" : o->scene.file);
            fmt::print("image     {} x {}\n", s.width, s.height);
            fmt::print("shading   {} ({} lighting)\n", shadingName(s.shading),
                       j["variant"].get<std::string>());
            fmt::print("objects   {}: {} triangles, {} vertices\n", s.objects.size(), triangles,
                       vertices);
            for (const auto& obj : objects) {
              fmt::print("  {:>3}  {:<20} {:>8} triangles{}\n", obj["index"].get<std::size_t>(),
                         obj["name"].get<std::string>(), obj["triangles"].get<std::size_t>(),
                         obj["textured"].get<bool>() ? ", textured" : "");
            }
            fmt::print("lights    {} enabled", lights.size());
            for (const auto& [type, n] : byType.items()) fmt::print(", {} {}", n.get<int>(), type);
            fmt::print("\n");
            return kExitOk;
          }};
}

}  // namespace lightlab::cli
