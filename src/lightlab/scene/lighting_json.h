// The lighting-state JSON format (docs/scene-format.md): the lights, materials, light model and
// colour material of OpenGL's lighting equation, with GL-shaped snake_case keys, plus the
// eye-space points to shade. loadLightingState validates every value through the lighting
// module's setters and reports problems as InputError at file:line:column; saveLightingState
// writes the same format back (eye space), so load → save → load gives an equal document.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "lightlab/lighting/lighting_state.h"
#include "lightlab/lighting/placement.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/scene/input_error.h"
#include "lightlab/scene/json_reader.h"

namespace lightlab {

/// One vertex to shade: what explainShade takes.
struct ShadeQuery {
  glm::vec3 pEye{0.0f};                   ///< eye-space position
  glm::vec3 nEye{0.0f, 0.0f, 1.0f};       ///< eye-space normal, used as given (not normalized)
  glm::vec4 color = kDefaultVertexColor;  ///< the vertex colour colour material reads
  std::optional<std::string> label;       ///< for reports

  bool operator==(const ShadeQuery&) const = default;
};

struct LightingDocument {
  LightingState state;  ///< lights in eye space, at least 8 of them
  LightingVariant variant = LightingVariant::OpenGL;
  std::vector<ShadeQuery> queries;

  bool operator==(const LightingDocument&) const = default;
};

/// The format's spellings of the lighting enums.
inline constexpr std::array<NamedValue<LightingVariant>, 2> kVariantNames{{
    {"opengl", LightingVariant::OpenGL},
    {"textbook", LightingVariant::Textbook},
}};
inline constexpr std::array<NamedValue<ColorControl>, 2> kColorControlNames{{
    {"single_color", ColorControl::SingleColor},
    {"separate_specular_color", ColorControl::SeparateSpecularColor},
}};
inline constexpr std::array<NamedValue<Face>, 3> kFaceNames{{
    {"front", Face::Front},
    {"back", Face::Back},
    {"front_and_back", Face::FrontAndBack},
}};
inline constexpr std::array<NamedValue<ColorMaterialMode>, 5> kColorMaterialModeNames{{
    {"emission", ColorMaterialMode::Emission},
    {"ambient", ColorMaterialMode::Ambient},
    {"diffuse", ColorMaterialMode::Diffuse},
    {"specular", ColorMaterialMode::Specular},
    {"ambient_and_diffuse", ColorMaterialMode::AmbientAndDiffuse},
}};
inline constexpr std::array<NamedValue<LightSpace>, 3> kLightSpaceNames{{
    {"eye", LightSpace::Eye},
    {"world", LightSpace::World},
    {"object", LightSpace::Object},
}};

/// Parses a lighting-state document. Keys left out keep OpenGL's defaults; light i is GL_LIGHTi
/// and is enabled when listed (unless "enabled": false); lights given in "world" or "object"
/// space are transformed into eye space here, as glLightfv does with the modelview in force.
/// fileName is used only in messages. Throws InputError ("file:line:column: message") for a
/// syntax error, a wrong type or length, a value outside its OpenGL range, an unknown enum
/// spelling, an unknown or repeated key.
LightingDocument loadLightingState(std::string_view text, std::string_view fileName);

/// Reads the file at `path` and parses it as loadLightingState does; messages name the path as
/// given. Throws InputError (without a line) when the file cannot be read.
LightingDocument loadLightingStateFile(const std::filesystem::path& path);

/// The document in the same format, every key written out, lights in eye space (no "view",
/// no "space"). Trailing lights equal to their GL_LIGHTi defaults are left out unless the state
/// holds more than 8 lights.
nlohmann::json saveLightingState(const LightingDocument& doc);

}  // namespace lightlab
