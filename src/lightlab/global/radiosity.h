// Progressive radiosity (Cohen, Chen, Wallace & Greenberg 1988) over a scene's objects: the
// diffuse interreflection that OpenGL's local model leaves to its ambient term (the lecture's
// "radiosity (diffuse interactions)"). In: a Scene — its objects' triangles as patches,
// subdivided into elements; its emissive materials as area lights; its OpenGL lights as the
// sources of the first shot, through the lighting core (their diffuse terms, each times the
// light's visibility from the vertex by a shadow ray). Out: a radiosity per element vertex
// (Wallace, Elmquist & Haines 1989: receivers at vertices, form factors from each vertex to the
// shooting patch — exact for the unoccluded polygon, times its visible fraction by ray casting
// through Embree) and the display scene: the same objects with those radiosities as vertex
// colours, drawn by any rasterizer through Gouraud interpolation (docs/radiosity.md). With
// settings.adaptive, elements split 1 -> 4 between the shots where their vertices' radiosities
// differ, the new vertices gathering the shots already made, their T-vertices closed for display.
//
// Units: a radiosity here is what the picture shows (OpenGL's colour units, before the final
// clamp): the first shot of a light is its diffuse term d_cm·d_cl·att·spot·(n·L) — OpenGL's
// convention — and a patch of radiosity B lights a point with ρ·F·B. An emissive material's
// emission is the patch's own radiosity (its exitance, in the same units: unclamped, so an area
// light may be brighter than 1).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "lightlab/scene/scene.h"

namespace lightlab::global {

/// The settings are the scene's (Scene::radiosity, scene/scene.h: the "radiosity" keys).
using lightlab::FormFactorMethod;
using lightlab::RadiositySettings;

struct RadiosityStats {
  std::size_t patches = 0;
  std::size_t elements = 0;  ///< the receivers (adaptive: the leaves of the elements' splits)
  std::size_t vertices = 0;
  std::size_t shots = 0;
  std::size_t patchShots = 0;  ///< patches shot (a group's shot counts each of its patches)
  std::size_t rays = 0;        ///< shadow rays cast (first shot and form factors)
  double emittedPower =
      0.0;  ///< Σ area · (first-shot or emitted) radiosity, luminance-free sum of RGB
  double unshotFraction = 0.0;  ///< unshot power / emitted power at the end
  double seconds = 0.0;         ///< wall-clock time of the solution
  std::size_t splits = 0;       ///< adaptive subdivision: elements split 1 -> 4
  /// Hemicubes: pixels of the top faces drawn (Σ resolution² over the hemicubes of every shot).
  std::size_t hemicubePixels = 0;
};

/// One object's elements: its mesh subdivided (object space, as the scene object's mesh), with a
/// radiosity per vertex (RGB, display units, without the ambient term).
struct ObjectRadiosity {
  Mesh mesh;
  std::vector<glm::vec3> radiosity;  ///< per mesh vertex
};

struct RadiositySolution {
  std::vector<ObjectRadiosity> objects;  ///< parallel to Scene::objects
  glm::vec3 ambient{0.0f};               ///< the ambient term (0 when settings.ambient is off)
  RadiosityStats stats;
};

/// The patch (or group of patches, one triangle) that shot last: for a display of the progressive
/// solution (the studio outlines it).
struct RadiosityShooter {
  std::size_t object = 0;   ///< index into Scene::objects
  std::size_t patch = 0;    ///< the solver's number of its first patch (stable for one solver)
  std::size_t patches = 1;  ///< patches that shot together as this triangle (a group: 4^k)
  std::array<glm::vec3, 3> cornersEye{};    ///< the patch triangle, eye space (the scene's camera)
  std::array<glm::vec3, 3> cornersWorld{};  ///< the same corners in world space
};

/// Progressive radiosity one shot at a time (Cohen et al. 1988's animation: the patch that
/// shoots, the unshot power falling). The constructor meshes the scene and makes the first shot
/// (the OpenGL lights'); each step() shoots the patches with the most unshot power; solution()
/// is the partial solution at any moment, with the ambient term for what is still unshot, ready
/// for radiosityDisplayScene. solveRadiosity(scene, settings) is this run to the end, bit for
/// bit. The scene is read only by the constructor (it need not outlive the solver). Not
/// thread-safe; step() itself runs on TBB's threads.
class RadiositySolver {
 public:
  /// Throws as solveRadiosity does (settings out of range, too many elements, Embree).
  RadiositySolver(const Scene& scene, const RadiositySettings& settings);
  ~RadiositySolver();
  RadiositySolver(RadiositySolver&&) noexcept;
  RadiositySolver& operator=(RadiositySolver&&) noexcept;

  /// Shoots up to `shots` patches (fewer when it gets done). Returns whether there is more to
  /// do: false once the unshot power is below settings.tolerance of the emitted power, nothing
  /// was emitted, or the shot limit (max_shots, or 1000 a patch) is reached.
  bool step(std::size_t shots = 1);
  /// !step()'s condition: converged or at the limit.
  bool done() const;
  std::size_t shots() const;      ///< shots so far (the lights' first shot not counted)
  double unshotFraction() const;  ///< unshot power / emitted power now (0 when nothing emits)
  /// The counts, rays and time so far (seconds: the constructor's and the steps' time).
  RadiosityStats stats() const;
  /// The patch that shot last; none before the first step.
  std::optional<RadiosityShooter> lastShooter() const;
  /// The solution so far: the vertex radiosities, the ambient term of what is unshot (when
  /// settings.ambient), the stats. A copy: the solver goes on independently.
  RadiositySolution solution() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// Solves `scene` (its objects in eye space, the lights as eyeLighting gives them). Throws
/// std::invalid_argument for settings out of range (naming the setting and its range) or an
/// element size that would make more than 2,000,000 elements, and std::runtime_error when
/// Embree fails. RadiositySolver(scene, settings) stepped until done.
RadiositySolution solveRadiosity(const Scene& scene, const RadiositySettings& settings);

/// The scene to draw the solution with: every object's mesh replaced by its elements, coloured
/// by its vertex radiosities plus ρ·ambient through colour material (GL_EMISSION), its other
/// material terms zero — or, with settings.specular, its specular kept and the lights' specular
/// with it — lights otherwise off, the global ambient zero, Gouraud shading, no texture, no
/// shadows. Any rasterizer then draws the view-independent solution from any camera.
Scene radiosityDisplayScene(const Scene& scene, const RadiositySolution& solution,
                            const RadiositySettings& settings);

}  // namespace lightlab::global

namespace lightlab::global {

/// The tone map's exposure (Scene::toneMap, image/hdr.h) applied to a solution's values — its
/// vertex radiosities and ambient term — so that, drawn by a rasterizer, it comes before the
/// clamp as it does for a linear picture; the drawn picture then takes the transfer alone.
void exposeRadiosity(RadiositySolution& solution, float exposure);

}  // namespace lightlab::global
