// Private to scene/, the scene format's sources (scene_json.cpp reads, scene_overrides.cpp applies
// `--set` overrides, scene_json_save.cpp writes): what more than one of them uses.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lightlab/geometry/shapes.h"
#include "lightlab/scene/json_reader.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::detail {

// A scene file lists at least GL_LIGHT0..7 (their defaults for lights not listed).
inline constexpr std::size_t kMinLights = 8;

// ShapeParams' members by their snake_case keys.
struct FloatParam {
  std::string_view key;
  float ShapeParams::*member;
};
struct IntParam {
  std::string_view key;
  int ShapeParams::*member;
};
inline constexpr std::array<FloatParam, 7> kFloatParams{{
    {"radius", &ShapeParams::radius},
    {"size", &ShapeParams::size},
    {"height", &ShapeParams::height},
    {"inner_radius", &ShapeParams::innerRadius},
    {"outer_radius", &ShapeParams::outerRadius},
    {"width", &ShapeParams::width},
    {"depth", &ShapeParams::depth},
}};
inline constexpr std::array<IntParam, 8> kIntParams{{
    {"slices", &ShapeParams::slices},
    {"stacks", &ShapeParams::stacks},
    {"subdivisions", &ShapeParams::subdivisions},
    {"sides", &ShapeParams::sides},
    {"rings", &ShapeParams::rings},
    {"grid", &ShapeParams::grid},
    {"divisions_x", &ShapeParams::divisionsX},
    {"divisions_z", &ShapeParams::divisionsZ},
}};

inline std::string str(std::string_view n) {
  return std::string(n);
}

/// The scene document read by r (baseDir: where its relative paths start).
SceneFile readScene(const JsonReader& r, const std::filesystem::path& baseDir);

/// The document `original` (of `text`, named fileName) with the `key=value` overrides applied,
/// read as readScene reads it; an error is reported at the override that caused it, or at its
/// place in the original text.
SceneFile loadOverridden(std::string_view text, std::string_view fileName,
                         const nlohmann::json& original, const std::vector<std::string>& overrides,
                         const std::filesystem::path& baseDir);

}  // namespace lightlab::detail
