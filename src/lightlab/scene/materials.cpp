#include "lightlab/scene/materials.h"

#include <charconv>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "materials_csv.h"

namespace lightlab {
namespace {

// The CSV's columns: name, 4 ambient, 4 diffuse, 4 specular, shininess, source.
constexpr std::size_t kColumns = 15;

// One CSV record (RFC 4180 quoting: "…" with "" for a quote). Advances `text` past the line.
std::vector<std::string> nextRecord(std::string_view& text) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  std::size_t i = 0;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      break;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  text.remove_prefix(i < text.size() ? i + 1 : text.size());
  return fields;
}

float parseFloat(const std::string& s) {
  float v = 0.0f;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw std::logic_error(fmt::format("data/materials.csv: \"{}\" is not a number", s));
  }
  return v;
}

std::vector<MaterialPreset> parsePresets(std::string_view csv) {
  std::vector<MaterialPreset> out;
  nextRecord(csv);  // the header
  while (!csv.empty()) {
    const std::vector<std::string> f = nextRecord(csv);
    if (f.size() == 1 && f[0].empty()) continue;
    if (f.size() != kColumns) {
      throw std::logic_error(fmt::format("data/materials.csv: {} has {} fields, expected {}", f[0],
                                         f.size(), kColumns));
    }
    const auto rgba = [&](std::size_t first) {
      return glm::vec4(parseFloat(f[first]), parseFloat(f[first + 1]), parseFloat(f[first + 2]),
                       parseFloat(f[first + 3]));
    };
    MaterialPreset p;
    p.name = f[0];
    p.material.setAmbient(rgba(1));
    p.material.setDiffuse(rgba(5));
    p.material.setSpecular(rgba(9));
    p.material.setShininess(parseFloat(f[13]));  // already on GL's [0, 128] scale
    p.source = f[14];
    out.push_back(std::move(p));
  }
  return out;
}

const std::vector<MaterialPreset>& presets() {
  static const std::vector<MaterialPreset> all = parsePresets(kMaterialsCsv);
  return all;
}

char fold(char c) {
  if (c == '_') return ' ';
  if (c >= 'A' && c <= 'Z') return static_cast<char>(c - 'A' + 'a');
  return c;
}

}  // namespace

std::span<const MaterialPreset> materialPresets() {
  return presets();
}

const MaterialPreset* findMaterialPreset(std::string_view name) {
  for (const MaterialPreset& p : presets()) {
    if (p.name.size() != name.size()) continue;
    bool same = true;
    for (std::size_t i = 0; i < name.size() && same; ++i) same = fold(name[i]) == fold(p.name[i]);
    if (same) return &p;
  }
  return nullptr;
}

std::span<const std::string_view> materialPresetNames() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const MaterialPreset& p : presets()) out.push_back(p.name);
    return out;
  }();
  return names;
}

}  // namespace lightlab
