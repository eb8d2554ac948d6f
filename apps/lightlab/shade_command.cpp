// `lightlab shade`: loads a lighting state (or the built-in default), shades its points, or the
// one given with --point/--normal, with lightlab::explainShade, and prints the breakdown as text
// or JSON (shade_report.h).
#include <charconv>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "command.h"
#include "default_state.h"
#include "lightlab/scene/lighting_json.h"
#include "options.h"
#include "shade_report.h"

namespace lightlab::cli {
namespace {

struct ShadeOptions {
  std::string file;
  bool json = false;
  std::string variant;
  std::string point, normal, color;
  std::string visibility;  // "v0,v1,...": each light's visibility (shadows)
  bool visibilityScalesAmbient = false;
};

// "x,y,z" → {x, y, z}; nullopt unless every comma-separated field is, in full, a finite number.
std::optional<std::vector<float>> parseNumbers(std::string_view text) {
  std::vector<float> out;
  while (true) {
    const std::size_t comma = text.find(',');
    const std::string_view field = text.substr(0, comma);
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || ec != std::errc() || end != field.data() + field.size() ||
        !std::isfinite(v)) {
      return std::nullopt;
    }
    out.push_back(v);
    if (comma == std::string_view::npos) return out;
    text.remove_prefix(comma + 1);
  }
}

CLI::Validator numberList(std::size_t minCount, std::size_t maxCount, std::string shape) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        const auto v = parseNumbers(s);
        if (v && v->size() >= minCount && v->size() <= maxCount) return {};
        return fmt::format("expected {} (comma-separated numbers, no spaces), got \"{}\"", shape,
                           s);
      },
      "");
}

glm::vec3 toVec3(const std::string& s) {
  const std::vector<float> v = parseNumbers(s).value();
  return {v[0], v[1], v[2]};
}

int runShade(const ShadeOptions& o) {
  LightingDocument doc = o.file.empty() ? loadLightingState(kDefaultStateJson, kDefaultStateName)
                                        : loadLightingStateFile(o.file);
  const std::string source =
      o.file.empty() ? fmt::format("{} (built in)", kDefaultStateName) : o.file;
  for (const auto& n : kVariantNames) {
    if (n.name == o.variant) doc.variant = n.value;
  }
  if (!o.point.empty()) {
    ShadeQuery q;
    q.pEye = toVec3(o.point);
    q.nEye = toVec3(o.normal);
    if (!o.color.empty()) {
      const std::vector<float> c = parseNumbers(o.color).value();
      q.color = {c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0f};
    }
    q.label = "--point";
    doc.queries = {q};
  }
  std::vector<float> visibility;
  if (!o.visibility.empty()) visibility = parseNumbers(o.visibility).value();
  if (visibility.size() > doc.state.lights.size()) {
    fmt::print(stderr, "lightlab shade: --visibility: {} values for {} lights\n", visibility.size(),
               doc.state.lights.size());
    return kExitBadInput;
  }
  const LightVisibility v{visibility, o.visibilityScalesAmbient};
  if (o.json) {
    fmt::print("{}\n", shadeReportJson(doc, source, v).dump(2));
  } else {
    fmt::print("{}", shadeReportText(doc, source, v));
  }
  return kExitOk;
}

}  // namespace

Command addShadeCommand(CLI::App& parent) {
  auto o = std::make_shared<ShadeOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "shade", "Shade eye-space points and explain every term of the lighting equation");
  cmd->footer(
      "For each point (the file's \"points\", or --point) and each side (front; back too when\n"
      "two_side is on) it prints the effective material, the emission and global-ambient\n"
      "terms, one row per enabled light (type, distance, attenuation, spot factor, N.L, N.H\n"
      "or R.V, specular factor, ambient, diffuse and specular RGB), the unclamped sums and\n"
      "the final primary color (and secondary under separate_specular_color), also as 8-bit.\n"
      "Exit status: 0 ok, 1 failure, 2 bad usage or bad input.");
  cmd->add_option("state.json", o->file,
                  "Lighting-state JSON file (format: docs/scene-format.md). Default: the built-in "
                  "example, a copy of " +
                      std::string(kDefaultStateName))
      ->type_name("FILE");
  cmd->add_flag("--json", o->json,
                "Print one JSON document (stable key names) instead of aligned text");
  std::vector<std::string> variants;
  for (const auto& n : kVariantNames) variants.emplace_back(n.name);
  cmd->add_option("--variant", o->variant,
                  "Lighting equation, overriding the file's \"variant\": opengl (GL 2.1, Blinn "
                  "half vector, N.H) or textbook (reflection vector R.V, attenuation at most 1)")
      ->transform(choiceOf(variants, "a lighting variant"));
  CLI::Option* point =
      cmd->add_option("--point", o->point,
                      "Shade only this eye-space point instead of the file's points (needs "
                      "--normal)")
          ->type_name("X,Y,Z")
          ->check(numberList(3, 3, "x,y,z"));
  CLI::Option* normal =
      cmd->add_option("--normal", o->normal, "Eye-space normal of --point, used as given")
          ->type_name("X,Y,Z")
          ->check(numberList(3, 3, "x,y,z"));
  cmd->add_option("--color", o->color,
                  "Vertex color of --point (read only under color material; alpha defaults to "
                  "1). Default: 1,1,1,1")
      ->type_name("R,G,B[,A]")
      ->check(numberList(3, 4, "r,g,b or r,g,b,a"))
      ->needs(point);
  CLI::Option* visibility =
      cmd->add_option("--visibility", o->visibility,
                      "Shadows: each light's visibility from the points, in [0, 1] (light 0 "
                      "first; lights not listed: 1). It scales the light's diffuse and specular "
                      "terms (docs/lighting-model.md)")
          ->type_name("V0[,V1...]")
          ->check(CLI::Validator(
              [](std::string& s) -> std::string {
                const auto v = parseNumbers(s);
                bool ok = v.has_value();
                for (const float x : v.value_or(std::vector<float>{})) ok &= x >= 0 && x <= 1;
                return ok ? std::string()
                          : fmt::format(
                                "expected comma-separated numbers in [0, 1], "
                                "got \"{}\"",
                                s);
              },
              ""));
  cmd->add_flag("--visibility-scales-ambient", o->visibilityScalesAmbient,
                "With --visibility: the light's ambient term is scaled too")
      ->needs(visibility);
  point->needs(normal);
  normal->needs(point);
  return {cmd, [o] { return runShade(*o); }};
}

}  // namespace lightlab::cli
