// The scene file format (docs/scene-format.md, docs/scene.schema.json): a JSON document with the
// viewport, camera, raster state, the lighting state's keys (light_model, lights, variant) and a
// list of objects made from shapes or model files, with materials (presets, named, inline) and
// textures. In: JSON text, plus `key=value` overrides. Out: a Scene (lights in eye space), or
// InputError at file:line:column. saveScene writes a Scene back in the same format.
#pragma once

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lightlab/scene/input_error.h"
#include "lightlab/scene/json_reader.h"
#include "lightlab/scene/scene.h"

namespace lightlab {

/// The format's spellings of the scene enums (GL names, lower case, without GL_); those of the
/// fixed-function enums (shading, raster state, textures) are fixed/names.h's tables.
inline constexpr std::array<NamedValue<Projection>, 2> kProjectionNames{{
    {"perspective", Projection::Perspective},
    {"orthographic", Projection::Orthographic},
}};

/// Parses a scene document. Keys left out keep OpenGL's defaults (and 512 × 384 pixels); lights
/// default to "world" space (placed with the camera's view, as glLightfv after gluLookAt): their
/// positions are kept in their space, with the placement in Scene::lightPlacements (eyeLighting
/// gives them in eye space); a model's lights ride on the model. Each override is
/// `path=value`: a dotted path with [i] indices into the document (`camera.fovy_degrees=30`,
/// `lights[1].diffuse=[1,0,0,1]`), its value JSON or, failing that, a plain string; overrides are
/// applied in order to the parsed document before it is validated. Model, texture paths are
/// relative to baseDir (the scene file's directory). fileName is used only in messages. Throws
/// InputError at "file:line:column" for every problem in the text, and at "--set <override>" (no
/// position) for a problem in an override's value.
Scene loadScene(std::string_view text, std::string_view fileName,
                const std::vector<std::string>& overrides = {},
                const std::filesystem::path& baseDir = {});

/// Reads the file at path and parses it as loadScene does, with paths relative to its directory;
/// messages name the path as given. Throws InputError (no line) when it cannot be read.
Scene loadSceneFile(const std::filesystem::path& path,
                    const std::vector<std::string>& overrides = {});

/// The scene in the same format with every key written out: lights in the space of their
/// placement (Scene::lightPlacements; "eye" without one), a position or spot direction never
/// given left out (OpenGL's eye-space default), the camera as eye/center/up when it came from them (else
/// view_matrix), each object's transform as 16 numbers, materials inline (preset and named
/// materials are written as their values), meshes as the shape + params or model they came from
/// (Object::source), textures as their checker or file. Loading the result (with the same baseDir)
/// gives an equal scene. Throws std::invalid_argument for an object without a source (a mesh built
/// in code).
nlohmann::json saveScene(const Scene& scene);

/// The built-in scene (examples/scenes/default.json, embedded at configure time): a lit teapot
/// and three spheres showing ambient, diffuse and specular under a white directional key light,
/// a coloured point light and a spot light.
Scene defaultScene();
/// The built-in scene with overrides applied, as loadScene applies them; messages name
/// "examples/scenes/default.json".
Scene loadDefaultScene(const std::vector<std::string>& overrides = {});

/// The keys the loader accepts in each kind of object, and where docs/scene.schema.json
/// describes that object (a JSON Pointer to a schema with "properties"); for tests and tools.
struct SceneKeyList {
  std::string_view schemaPointer;
  std::span<const std::string_view> keys;
};
std::span<const SceneKeyList> sceneFormatKeys();

}  // namespace lightlab
