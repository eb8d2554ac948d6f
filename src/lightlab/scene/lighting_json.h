// The lighting-state JSON format (docs/scene-format.md): the lights, materials, light model and
// colour material of OpenGL's lighting equation, with GL-shaped snake_case keys, plus the
// eye-space points to shade. loadLightingState validates every value through the lighting
// module's setters and reports problems as InputError at file:line:column; saveLightingState
// writes the same format back (eye space), so load → save → load gives an equal document.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "lightlab/lighting/lighting_state.h"
#include "lightlab/lighting/placement.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/scene/input_error.h"
#include "lightlab/scene/json_reader.h"
#include "lightlab/scene/scene.h"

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

/// The format's spellings of the lighting enums (face and colour-material mode: fixed/names.h).
inline constexpr std::array<NamedValue<LightingVariant>, 2> kVariantNames{{
    {"opengl", LightingVariant::OpenGL},
    {"textbook", LightingVariant::Textbook},
}};
inline constexpr std::array<NamedValue<ColorControl>, 2> kColorControlNames{{
    {"single_color", ColorControl::SingleColor},
    {"separate_specular_color", ColorControl::SeparateSpecularColor},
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

/// Pieces shared with the scene format (scene_json.h): the key lists and readers of the objects
/// both formats hold, and their savers. Each reader validates as loadLightingState does and
/// throws InputError at the offending value.
inline constexpr auto kLightModelKeys =
    std::to_array<std::string_view>({"ambient", "local_viewer", "two_side", "color_control"});
inline constexpr auto kMaterialKeys = std::to_array<std::string_view>(
    {"ambient", "diffuse", "specular", "emission", "ambient_and_diffuse", "shininess"});
inline constexpr auto kColorMaterialKeys =
    std::to_array<std::string_view>({"enabled", "face", "mode"});
inline constexpr auto kLightKeys = std::to_array<std::string_view>(
    {"enabled", "position", "space", "object_transform", "ambient", "diffuse", "specular",
     "spot_direction", "spot_exponent", "spot_cutoff", "constant_attenuation", "linear_attenuation",
     "quadratic_attenuation"});
inline constexpr auto kTransformKeys =
    std::to_array<std::string_view>({"translate", "rotate", "scale"});
inline constexpr auto kRotateKeys = std::to_array<std::string_view>({"angle_degrees", "axis"});

/// glLightModel state at p.
void readLightModel(const JsonReader& r, const JsonReader::Pointer& p, LightModel& m);
/// Applies the material keys given at p on top of m, as glMaterial calls change only what they
/// name.
void readMaterial(const JsonReader& r, const JsonReader::Pointer& p, Material& m);
/// Reads one material value at a pointer into a material (readMaterial, or the scene format's
/// names and objects).
using MaterialReader = std::function<void(const JsonReader::Pointer&, Material&)>;
/// The members "material" (both faces, as glMaterial(GL_FRONT_AND_BACK, ...)), then
/// "front_material" and "back_material" (one face each) of the object at p, each read by `read`.
void readFaceMaterials(const JsonReader& r, const JsonReader::Pointer& p, Material& front,
                       Material& back, const MaterialReader& read);
/// glColorMaterial state at p; listing the object enables it unless "enabled": false.
void readColorMaterial(const JsonReader& r, const JsonReader::Pointer& p, ColorMaterial& cm);
/// worldFromObject: 16 numbers (column-major), or {"translate", "rotate", "scale"} composed as
/// translate · rotate · scale.
glm::mat4 readTransform(const JsonReader& r, const JsonReader::Pointer& p);
/// gluLookAt(eye, center, up), right-handed as glm::lookAt; throws InputError at p when they give
/// no view (center = eye, or up parallel to center - eye).
glm::mat4 lookAtView(const JsonReader& r, const JsonReader::Pointer& p, const glm::vec3& eye,
                     const glm::vec3& center, const glm::vec3& up);

/// How a format says which object a light in "object" space rides on ("object_transform": a
/// transform; the scene format's "object": an object's index or name): reads that key of the
/// light at `light`, given the light's space, and returns the object's worldFromObject.
using LightObjectReader =
    std::function<glm::mat4(const JsonReader::Pointer& light, LightSpace space)>;

/// The light at p, GL_LIGHT`index` (its defaults for keys left out), enabled when listed unless
/// "enabled": false; the caller has checked the object's keys. "space" (defaultSpace when not
/// given) is read first, then readObject is called, then "position" and "spot_direction" are
/// transformed into eye space by the modelview glLightfv would see (eyeFromLightSpace). When
/// `placement` is not null (a scene's light), they are kept in the space instead, and the
/// placement receives the space and whether each was given (its object is readObject's to set):
/// eyeLighting derives the eye-space light. Throws InputError at the offending value (also when
/// the transformed value would not be finite).
Light readLight(const JsonReader& r, const JsonReader::Pointer& p, std::size_t index,
                LightSpace defaultSpace, const glm::mat4& viewFromWorld,
                const LightObjectReader& readObject, LightPlacement* placement = nullptr);

/// Every material key (ambient, diffuse, specular, emission, shininess).
nlohmann::json saveMaterial(const Material& m);
/// "material" when both faces have the same, else "front_material" and "back_material".
void saveMaterials(nlohmann::json& out, const Material& front, const Material& back);
/// Every light-model key.
nlohmann::json saveLightModel(const LightModel& m);
/// Every colour-material key.
nlohmann::json saveColorMaterial(const ColorMaterial& cm);
/// Every light key but "space" (eye space).
nlohmann::json saveLight(const Light& l);
/// The bytes of the file at path, a regular file of at most kMaxSceneFileBytes (16 MiB,
/// input_file.h); throws InputError naming the path as given (no line) when it cannot be read,
/// is not a regular file (a device, a FIFO, a directory) or is larger.
std::string readInputFile(const std::filesystem::path& path);

}  // namespace lightlab
