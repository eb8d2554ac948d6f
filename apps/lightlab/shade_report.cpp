#include "shade_report.h"

#include <cmath>
#include <iterator>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "lightlab/lighting/shade.h"
#include "lightlab/scene/json_writer.h"

namespace lightlab::cli {
namespace {

using json = nlohmann::json;

// Colours become 8-bit as OpenGL converts them to fixed point: round(255·c) (GL 2.1 §2.14.9).
int to8Bit(float c) {
  return static_cast<int>(std::lround(c * 255.0f));
}

std::string_view lightType(const LightingState& s, const LightContribution& c) {
  if (s.lights[c.index].isSpot()) return c.directional ? "dir. spot" : "spot";
  return c.directional ? "directional" : "point";
}

std::string_view specularDotName(LightingVariant v) {
  return v == LightingVariant::OpenGL ? "N.H" : "R.V";
}

// −0 (from negated normals) printed as 0.
float plainZero(float v) {
  return v == 0.0f ? 0.0f : v;
}

// Fixed-width numbers: `decimals` after the point, room for a sign and one integer digit.
template <int N>
std::string numbers(const glm::vec<N, float>& v, int decimals) {
  std::string out;
  for (int i = 0; i < N; ++i) {
    out += fmt::format("{}{:{}.{}f}", i == 0 ? "" : " ", plainZero(v[i]), decimals + 3, decimals);
  }
  return out;
}

std::string eightBit(const glm::vec4& c) {
  return fmt::format("{:3} {:3} {:3} {:3}", to8Bit(c.r), to8Bit(c.g), to8Bit(c.b), to8Bit(c.a));
}

void appendSide(std::string& out, const LightingDocument& doc, const SideBreakdown& b,
                std::string_view side, bool showVisibility) {
  const LightingState& s = doc.state;
  auto line = [&](std::string_view label, std::string_view term, const std::string& value) {
    fmt::format_to(std::back_inserter(out), "    {:<16}{:<12}{}\n", label, term, value);
  };
  fmt::format_to(std::back_inserter(out), "\n  {} side, lit with normal {}\n", side,
                 numbers(b.normal, 6));
  const MaterialColors& m = b.material;
  fmt::format_to(std::back_inserter(out),
                 "    {:<28}ambient  {}   diffuse  {}\n"
                 "    {:<28}specular {}   emission {}\n"
                 "    {:<28}shininess {:.4f}\n",
                 "effective material", numbers(m.ambient, 4), numbers(m.diffuse, 4), "",
                 numbers(m.specular, 4), numbers(m.emission, 4), "", m.shininess);
  line("emission", "e_cm", numbers(b.emission, 6));
  line("global ambient", "a_cm*a_cs", numbers(b.globalAmbient, 6));

  if (b.lights.empty()) {
    out += "    (no enabled lights)\n";
  } else {
    fmt::format_to(
        std::back_inserter(out),
        "    {:>5}  {:<11} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}{}   {:<20}   {:<20}   {}\n", "light",
        "type", "distance", "atten", "spot", "N.L", specularDotName(doc.variant), "spec",
        showVisibility ? fmt::format(" {:>9}", "vis") : "", "ambient r g b", "diffuse r g b",
        "specular r g b");
    for (const LightContribution& c : b.lights) {
      const std::string distance = c.directional ? "-" : fmt::format("{:.4f}", c.distance);
      fmt::format_to(
          std::back_inserter(out),
          "    {:>5}  {:<11} {:>9} {:>9.4f} {:>9.4f} {:>9.4f} {:>9.4f} {:>9.4f}{}   {}   {}"
          "   {}\n",
          c.index, lightType(s, c), distance, plainZero(c.attenuation), plainZero(c.spot),
          plainZero(c.nDotL), plainZero(c.specularDot), plainZero(c.specularFactor),
          showVisibility ? fmt::format(" {:>9.4f}", c.visibility) : "", numbers(c.ambient, 4),
          numbers(c.diffuse, 4), numbers(c.specular, 4));
    }
  }

  const bool separate = s.model.colorControl == ColorControl::SeparateSpecularColor;
  line("unclamped sum", "primary", numbers(b.sumPrimary, 6));
  if (separate) line("unclamped sum", "secondary", numbers(b.sumSecondary, 6));
  line("final color", "primary",
       numbers(b.colors.primary, 6) + "   8-bit " + eightBit(b.colors.primary));
  if (separate) {
    line("final color", "secondary",
         numbers(b.colors.secondary, 6) + "   8-bit " + eightBit(b.colors.secondary));
  }
}

json colorsJson(const glm::vec4& c) {
  return {to8Bit(c.r), to8Bit(c.g), to8Bit(c.b), to8Bit(c.a)};
}

json sideJson(const LightingState& s, const SideBreakdown& b) {
  json lights = json::array();
  for (const LightContribution& c : b.lights) {
    lights.push_back({{"index", c.index},
                      {"type", std::string(lightType(s, c))},
                      {"distance", toJson(c.distance)},
                      {"attenuation", toJson(c.attenuation)},
                      {"spot", toJson(c.spot)},
                      {"n_dot_l", toJson(c.nDotL)},
                      {"specular_dot", toJson(c.specularDot)},
                      {"specular_factor", toJson(c.specularFactor)},
                      {"visibility", toJson(c.visibility)},
                      {"ambient", toJson(c.ambient)},
                      {"diffuse", toJson(c.diffuse)},
                      {"specular", toJson(c.specular)}});
  }
  const MaterialColors& m = b.material;
  return {{"normal", toJson(b.normal)},
          {"material",
           {{"ambient", toJson(m.ambient)},
            {"diffuse", toJson(m.diffuse)},
            {"specular", toJson(m.specular)},
            {"emission", toJson(m.emission)},
            {"shininess", toJson(m.shininess)}}},
          {"emission", toJson(b.emission)},
          {"global_ambient", toJson(b.globalAmbient)},
          {"lights", std::move(lights)},
          {"sum_primary", toJson(b.sumPrimary)},
          {"sum_secondary", toJson(b.sumSecondary)},
          {"primary", toJson(b.colors.primary)},
          {"secondary", toJson(b.colors.secondary)},
          {"primary_8bit", colorsJson(b.colors.primary)},
          {"secondary_8bit", colorsJson(b.colors.secondary)}};
}

ShadeBreakdown explain(const LightingDocument& doc, const ShadeQuery& q,
                       const LightVisibility& visibility) {
  return explainShade(doc.state, q.pEye, q.nEye, q.color, doc.variant, visibility);
}

}  // namespace

std::string shadeReportText(const LightingDocument& doc, std::string_view source,
                            const LightVisibility& visibility) {
  const LightingState& s = doc.state;
  std::string out;
  auto it = std::back_inserter(out);
  std::size_t enabled = 0;
  for (const Light& l : s.lights) enabled += l.enabled() ? 1 : 0;
  fmt::format_to(it, "lightlab shade: {}\n", source);
  fmt::format_to(
      it, "variant {}: specular from {}\n", nameOf(kVariantNames, doc.variant),
      doc.variant == LightingVariant::OpenGL
          ? "the half vector, (N.H)^s; attenuation 1/(k0 + k1*d + k2*d^2)"
          : "the reflection vector, (R.V)^s; attenuation min(1/(k0 + k1*d + k2*d^2), 1)");
  fmt::format_to(it,
                 "light model: ambient {}, local_viewer {}, two_side {}, color_control {}; "
                 "{} of {} lights enabled\n",
                 numbers(s.model.ambient(), 4), s.model.localViewer, s.model.twoSide,
                 nameOf(kColorControlNames, s.model.colorControl), enabled, s.lights.size());
  const bool showVisibility = !visibility.perLight.empty();
  if (showVisibility) {
    fmt::format_to(it,
                   "shadows: visibility {} of lights 0..{} (the rest 1) scales each light's "
                   "diffuse and specular{}\n",
                   fmt::join(visibility.perLight, ","), visibility.perLight.size() - 1,
                   visibility.scalesAmbient ? " and ambient" : "");
  }
  if (doc.queries.empty()) {
    out += "\nno points to shade: add \"points\" to the file, or use --point and --normal\n";
  }
  for (std::size_t i = 0; i < doc.queries.size(); ++i) {
    const ShadeQuery& q = doc.queries[i];
    fmt::format_to(it, "\npoint {}{}\n", i + 1, q.label ? ": " + *q.label : "");
    fmt::format_to(it, "  position {}   normal {}   color {}\n", numbers(q.pEye, 6),
                   numbers(q.nEye, 6), numbers(q.color, 6));
    const ShadeBreakdown b = explain(doc, q, visibility);
    appendSide(out, doc, b.front, "front", showVisibility);
    if (b.back) {
      appendSide(out, doc, *b.back, "back", showVisibility);
    } else {
      out += "\n  back side: two_side is false, so back faces take the front side's color\n";
    }
  }
  return out;
}

json shadeReportJson(const LightingDocument& doc, std::string_view source,
                     const LightVisibility& visibility) {
  const LightingState& s = doc.state;
  json points = json::array();
  for (const ShadeQuery& q : doc.queries) {
    const ShadeBreakdown b = explain(doc, q, visibility);
    points.push_back({{"label", q.label ? json(*q.label) : json(nullptr)},
                      {"position", toJson(q.pEye)},
                      {"normal", toJson(q.nEye)},
                      {"color", toJson(q.color)},
                      {"front", sideJson(s, b.front)},
                      {"back", b.back ? sideJson(s, *b.back) : json(nullptr)}});
  }
  return {{"source", std::string(source)},
          {"variant", std::string(nameOf(kVariantNames, doc.variant))},
          {"specular_dot", doc.variant == LightingVariant::OpenGL ? "n_dot_h" : "r_dot_v"},
          {"two_side", s.model.twoSide},
          {"color_control", std::string(nameOf(kColorControlNames, s.model.colorControl))},
          {"points", std::move(points)}};
}

}  // namespace lightlab::cli
