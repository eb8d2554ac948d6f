// The differential test scenes, shared by every test that draws the same scene two ways: the
// CPU rasterizer against Mesa (mesa_raster_test: flat, interpolated, Gouraud, textures;
// mesa_phong_test: per-pixel Phong) and the GPU renderer against the CPU one (gpu_test). Each is
// a name and a function that builds the Scene (128×128, clear alpha 0 to mark coverage).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "lightlab/scene/scene.h"

namespace lightlab::testing {

struct NamedScene {
  std::string name;
  std::function<Scene()> make;
};

/// 29 scenes: flat/interpolated/Gouraud spheres, point, spot, eight lights, local viewer,
/// two-sided (open and culled), colour material, separate specular, clipping, fields of view,
/// depth functions and ranges, orthographic, rescale normal, textures (filters, wraps, modes).
std::vector<NamedScene> rasterScenes();

/// 12 scenes drawn with Shading::Phong (the same kinds of lighting states).
std::vector<NamedScene> phongScenes();

/// The scenes' common frame: 128×128, camera at (0, 0.5, 3.5) looking at the origin, light 0
/// directional from (1, 1, 1) in eye space, clear colour (0, 0, 0, 0).
Scene base(Shading shading);

/// A UV sphere of radius r at `at`, orange diffuse, grey specular (shininess 30), blue back.
Object sphere(int slices, int stacks, glm::vec3 at = glm::vec3(0), float r = 1.0f);

/// The upper half of a 32×16 sphere turned so that its opening faces the viewer: the inside
/// (back faces) shows.
Object openHemisphere();

}  // namespace lightlab::testing
