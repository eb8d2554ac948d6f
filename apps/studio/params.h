// The studio's parameter registry: every number a demo lets the user change, with the OpenGL
// call that sets it, its valid range, a one-line help, and a getter/setter on the Scene. Widgets
// draw from it and the script (script.h) sets through it, so a scripted change takes exactly the
// code path a dragged number does. Paths follow the scene format (docs/scene-format.md), so
// `lights[0].diffuse` means the same here, in a scene file and in `lightlab render --set`.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lightlab/scene/scene.h"

namespace lightlab::studio {

enum class ParamKind {
  Color,   ///< RGBA, any finite values (OpenGL clamps results, not inputs)
  Vector,  ///< `size` numbers (a position, a direction)
  Scalar,  ///< one number in [min, max]
  Toggle,  ///< 0 or 1
  Choice,  ///< an index into `choices`
};

struct Param {
  std::string path;  ///< "lights[0].diffuse": the scene-format key
  std::string call;  ///< the OpenGL call it stands for: "glLightfv(GL_LIGHT0, GL_DIFFUSE, v)"
  std::string help;  ///< one line, with the valid range
  ParamKind kind = ParamKind::Scalar;
  int size = 1;  ///< how many numbers
  float min = -std::numeric_limits<float>::infinity();
  float max = std::numeric_limits<float>::infinity();
  float speed = 0.01f;               ///< drag speed per pixel
  std::vector<std::string> choices;  ///< Choice: the scene format's names
  std::function<std::vector<float>(const Scene&)> get;
  /// Throws ParameterError (from the lighting classes) or std::invalid_argument when the value
  /// is outside the range; the scene is then unchanged.
  std::function<void(Scene&, std::span<const float>)> set;
};

/// What the lights-and-materials demo edits on `scene`: the light model, every light of
/// scene.lighting.lights, the front and back material, colour material and colour of object
/// `object`, and the shading model and lighting variant. Lights with a placement
/// (Scene::lightPlacements) take position and spot direction in their placement's space, where
/// the scene keeps them (eyeLighting derives eye space).
std::vector<Param> lightingParams(const Scene& scene, std::size_t object = 0);

/// The parameter whose path is `path`, or nullptr.
const Param* findParam(std::span<const Param> params, std::string_view path);

/// Sets `param` from text tokens as a script writes them: numbers for Color/Vector/Scalar
/// (a Color takes 3 or 4: alpha 1 when left out), on/off/true/false/1/0 for Toggle, a choice's
/// name for Choice. Throws std::invalid_argument naming the path, what was expected and what
/// was given (valid range or names included).
void setFromTokens(Scene& scene, const Param& param, std::span<const std::string> tokens);

/// The value as a script would write it ("0.5 0.5 0.5 1", "on", "phong").
std::string formatValue(const Scene& scene, const Param& param);

}  // namespace lightlab::studio
