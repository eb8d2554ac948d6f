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

#include "lightlab/geometry/shapes.h"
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

/// What a scene file said an object's mesh is, so that saveScene can write the object back as
/// it came: a shape with its parameters, or one part of a model file; and how it made the
/// object's texture. File provenance: the renderers never read it.
struct TextureSource {
  std::string file;  ///< "file": a PNG path as written, relative to the scene file; "" = checker
  int checkerSize = 64;    ///< checker: width = height in texels
  int checkerSquares = 8;  ///< checker: squares along each side
  glm::vec4 checkerColors[2] = {glm::vec4(1.0f), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)};
};
struct ObjectSource {
  std::string shape;   ///< "shape": a shapeNames() entry; "" when the mesh is not a shape
  ShapeParams params;  ///< "params", ShapeParams' defaults where not given
  std::string model;   ///< "model": the path as written, relative to the scene file's directory
  std::size_t modelPart = 0;   ///< which part of the model this object is (one Object per part)
  bool materialGiven = false;  ///< the model object named materials (else parts keep the model's)
  std::vector<std::size_t> modelLights;  ///< part 0: the model's lights, as lighting.lights indices
  TextureSource texture;                 ///< when the object has a texture
};
/// The side table of a scene read from a file: one ObjectSource per Scene::objects element.
struct SceneSources {
  std::vector<ObjectSource> objects;
};
/// A scene and where its objects came from.
struct SceneFile {
  Scene scene;
  SceneSources sources;
};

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
/// The same with the objects' sources (what saveScene needs).
SceneFile loadSceneWithSources(std::string_view text, std::string_view fileName,
                               const std::vector<std::string>& overrides = {},
                               const std::filesystem::path& baseDir = {});

/// Reads the file at path and parses it as loadScene does, with paths relative to its directory;
/// messages name the path as given. Throws InputError (no line) when it cannot be read.
Scene loadSceneFile(const std::filesystem::path& path,
                    const std::vector<std::string>& overrides = {});
/// The same with the objects' sources.
SceneFile loadSceneFileWithSources(const std::filesystem::path& path,
                                   const std::vector<std::string>& overrides = {});

/// The scene in the same format with every key written out: lights in the space of their
/// placement (Scene::lightPlacements; "eye" without one), a position or spot direction never
/// given left out (OpenGL's eye-space default), the camera as eye/center/up when it came from them
/// (else view_matrix), each object's transform as 16 numbers, materials inline (preset and named
/// materials are written as their values), meshes as the shape + params or model they came from
/// (sources.objects[i]), textures as their checker or file. Loading the result (with the same
/// baseDir) gives an equal scene. Throws std::invalid_argument when sources does not have one
/// entry per object, or for an object whose source names no shape or model (a mesh built in
/// code).
nlohmann::json saveScene(const Scene& scene, const SceneSources& sources);

/// The built-in scene (examples/scenes/default.json, embedded at configure time): a lit teapot
/// and three spheres showing ambient, diffuse and specular under a white directional key light,
/// a coloured point light and a spot light.
Scene defaultScene();
/// The built-in scene with overrides applied, as loadScene applies them; messages name
/// "examples/scenes/default.json".
Scene loadDefaultScene(const std::vector<std::string>& overrides = {});
/// The built-in scene with its sources.
SceneFile loadDefaultSceneWithSources(const std::vector<std::string>& overrides = {});

/// The keys the loader accepts in each kind of object, and where docs/scene.schema.json
/// describes that object (a JSON Pointer to a schema with "properties"); for tests and tools.
struct SceneKeyList {
  std::string_view schemaPointer;
  std::span<const std::string_view> keys;
};
std::span<const SceneKeyList> sceneFormatKeys();

}  // namespace lightlab
