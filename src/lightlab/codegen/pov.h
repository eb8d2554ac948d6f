// The POV-Ray exporter: a Scene in, POV-Ray 3.7 scene language out — meshes as mesh2, each
// object's transform as a matrix, the camera with exactly our frustum, the lights (directional,
// point with its attenuation, spot with its cone) and the OpenGL materials as POV-Ray finishes.
// POV-Ray is left-handed: the file is our world mirrored in z (docs/pov.md gives the mapping
// field by field, with what is exact and what POV-Ray can only approximate).
#pragma once

#include <string>
#include <vector>

#include "lightlab/scene/scene.h"

namespace lightlab::codegen {

/// What to export beyond the scene's local model.
struct PovOptions {
  /// POV-Ray's radiosity in place of OpenGL's ambient term, as `lightlab render --renderer
  /// radiosity` draws the scene: `global_settings { radiosity { ... } }` (Monte Carlo
  /// irradiance caching, radiosity bounces of diffuse light), ambient_light 0, the emissive
  /// materials glowing (their emission lights the others), the OpenGL lights as POV-Ray's.
  bool radiosity = false;
  /// With radiosity: POV-Ray's photons for the caustics, as `lightlab render --renderer photon`
  /// draws the scene (docs/photon-mapping.md, "POV-Ray 3.7 settings that would compare"):
  /// `photons { count 100000 gather 64, 64 }`, radiosity of 48 rays a sample with error_bound
  /// 0.1, the objects with optics photon targets, and each emissive object also an area light
  /// of 3 × 3 jittered samples with its power (a cosine spot, an inverse square) that shoots the
  /// photons, the object itself then left out of radiosity (no_radiosity) so that its light is
  /// counted once.
  bool photons = false;
};

/// What POV-Ray draws differently from raster::render for `scene`, one sentence each (textures
/// not exported, Gouraud drawn per pixel, a fitted attenuation, ...). Empty when the only
/// differences are those every export has (docs/pov.md: silhouettes, clipping planes).
std::vector<std::string> povApproximations(const Scene& scene);

/// The scene as a POV-Ray 3.7 scene file (`#version 3.7;`, assumed_gamma 1). Positions are our
/// world's with z negated (POV-Ray's left-handed axes, so that the picture is not mirrored);
/// the camera is POV-Ray's at the origin looking down +z, carried by the mirrored
/// worldFromView. A comment at the top gives the povray command line that renders it as
/// lightlab does (povArguments) and lists povApproximations(scene). Throws
/// std::invalid_argument for a scene validateScene rejects or a light placement that names no
/// object.
std::string povScene(const Scene& scene, const PovOptions& options = {});

/// The povray options that render povScene(scene) as `lightlab render` renders the scene: the
/// size (+W, +H), no display (-D), one ray per pixel centre (-A: no antialiasing), linear output
/// (File_Gamma=1.0, as OpenGL writes its colours), and +UA (alpha) when the clear colour's alpha
/// is below 1. Add +I<file>.pov +O<file>.png (and +WT<n> for threads).
std::vector<std::string> povArguments(const Scene& scene);

}  // namespace lightlab::codegen
