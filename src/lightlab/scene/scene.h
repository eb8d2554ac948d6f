// Scene: plain data that every renderer draws — camera, viewport, the lighting state (lights in
// eye space, as OpenGL stores them), objects (mesh + transform + materials), shading model and
// the fixed-function raster state (the vocabulary is fixed/'s). No renderer mutates it; each
// builds its own structures. Where a scene file's objects came from (shape parameters, model
// paths, texture files) is the format's business: scene_json.h's SceneSources, beside it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/type_precision.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/fixed/fog.h"
#include "lightlab/fixed/fragment_ops.h"
#include "lightlab/fixed/names.h"
#include "lightlab/fixed/raster_state.h"
#include "lightlab/fixed/shading.h"
#include "lightlab/fixed/shadow.h"
#include "lightlab/fixed/texture.h"
#include "lightlab/geometry/mesh.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/image/hdr.h"
#include "lightlab/image/image.h"
#include "lightlab/lighting/lighting_state.h"
#include "lightlab/lighting/placement.h"

namespace lightlab {

enum class Projection { Perspective, Orthographic };

struct Camera {
  glm::mat4 viewFromWorld{1.0f};
  Projection projection = Projection::Perspective;
  float fovyDegrees = 45.0f;     ///< perspective: vertical field of view, (0, 180)
  float orthoHalfHeight = 1.0f;  ///< orthographic: half the view height in eye units
  float nearPlane = 0.1f;        ///< > 0 for perspective
  float farPlane = 100.0f;       ///< > nearPlane
  /// The gluLookAt arguments viewFromWorld was made from, when a scene file gave them (world
  /// space); saveScene writes them back when they still give viewFromWorld.
  struct LookAt {
    glm::vec3 eye{0.0f};
    glm::vec3 center{0.0f, 0.0f, -1.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
  };
  std::optional<LookAt> lookAt;

  /// gluPerspective / glOrtho for this camera at the given width/height aspect.
  glm::mat4 clipFromView(float aspect) const;
};

/// What the ray tracer adds to an OpenGL material (scene files: the object's "optics"): mirror
/// reflection and refraction, beyond the local model. The rasterizers ignore it.
struct Optics {
  glm::vec3 reflectance{0.0f};    ///< RGB in [0, 1]: the share of the mirror-reflected colour
  glm::vec3 transmittance{0.0f};  ///< RGB in [0, 1]: the share of the refracted colour
  float ior = 1.5f;               ///< [1, 10]: index of refraction of the inside (outside: 1)
  bool fresnel = false;           ///< Schlick's Fresnel term scales reflection and refraction
  bool operator==(const Optics&) const = default;
};

/// The ray tracer's settings (scene files: "trace").
struct TraceSettings {
  int maxDepth = 5;         ///< [0, 64] reflection and refraction bounces
  int samples = 1;          ///< [1, 16]: n×n stratified samples per pixel
  bool adaptive = false;    ///< Whitted's adaptive subdivision instead of the n×n grid
  float threshold = 0.05f;  ///< [0, 1] colour difference (per channel) that subdivides
  int adaptiveDepth = 3;    ///< [1, 8] subdivision levels
  bool operator==(const TraceSettings&) const = default;
};

/// How radiosity's shots find their form factors: from each receiving vertex to the shooter,
/// exact for the polygon times its visible fraction by shadow rays (Wallace et al. 1989), or from
/// the shooter to every element through hemicubes drawn by the CPU rasterizer (Cohen & Greenberg
/// 1985).
enum class FormFactorMethod { RayCast, Hemicube };
inline constexpr std::array<EnumName<FormFactorMethod>, 2> kFormFactorMethodNames{{
    {"raycast", FormFactorMethod::RayCast, 0, "", "ray casting"},
    {"hemicube", FormFactorMethod::Hemicube, 0, "", "hemicube"},
}};

/// Progressive radiosity's settings (scene files: "radiosity"; lightlab render --renderer
/// radiosity; global/radiosity.h).
struct RadiositySettings {
  FormFactorMethod formFactors = FormFactorMethod::RayCast;  ///< "form_factors"
  /// Longest element edge in world units; 0: the scene's bounding-box diagonal / 32.
  float elementSize = 0.0f;
  /// Patches (the shooters) are elements grouped 4^patchLevels to one (substructuring: receivers
  /// fine, shooters coarse); [0, 4].
  int patchLevels = 2;
  /// Stop when the unshot power is below this fraction of the power emitted, (0, 1].
  float tolerance = 0.01f;
  int maxShots = 0;  ///< at most this many shots (0: 1000 per patch), [0, 10⁸]
  /// Ray casting: shadow rays per vertex and near or emitting shooter for its visible fraction
  /// (one for the others); [1, 16].
  int visibilitySamples = 4;
  int hemicubeResolution = 128;  ///< "hemicube": pixels per side of its top face, even, [8, 4096]
  /// Hemicubes per shot: 1 at the shooter's centre (Cohen & Greenberg), or 4 at the centres of
  /// its quarters, each for a quarter of its area (the point approximation's error at near
  /// receivers four times smaller).
  int hemicubesPerShooter = 4;
  /// "hemicube_min": a shot's hemicube resolution falls with the shooter's power (halved while
  /// (its unshot power / the first shooter's)^¼ × hemicube allows), not below this (even,
  /// [8, hemicube]); 0: every shot at `hemicube`.
  int hemicubeMin = 0;
  /// "adaptive": split an element 1 -> 4 where its vertices' radiosities differ by more than
  /// adaptiveThreshold × (emitted power / scene area), adaptiveLevels times at most (ray casting
  /// only; docs/radiosity.md).
  bool adaptive = false;
  float adaptiveThreshold = 0.25f;  ///< "adaptive_threshold", (0, 100]
  int adaptiveLevels = 2;           ///< "adaptive_levels", [1, 6]
  /// Shoot a group of patches (a quarter of an object triangle, ..., the whole triangle) as one
  /// when their unshot radiosity is nearly uniform (ray casting only): fewer shots late in the
  /// solution.
  bool groupShooters = true;
  /// Cohen et al.'s ambient term: the unshot power spread over every element, so a partial
  /// solution is displayed at about the right brightness.
  bool ambient = true;
  /// Two-pass display: OpenGL's specular term of every light added per pixel by the rasterizer
  /// on top of the view-independent radiosity.
  bool specular = false;
  bool operator==(const RadiositySettings&) const = default;
};

/// How photon mapping computes the indirect light: final gathering against the photon maps
/// (Jensen 1996), or progressive photon mapping (Hachisuka, Ogaki & Jensen 2008).
enum class PhotonMethod { FinalGather, Progressive };
inline constexpr std::array<EnumName<PhotonMethod>, 2> kPhotonMethodNames{{
    {"final_gather", PhotonMethod::FinalGather, 0, "", "final gathering"},
    {"progressive", PhotonMethod::Progressive, 0, "", "progressive photon mapping"},
}};

/// Photon mapping's settings (scene files: "photon"; lightlab render --renderer photon;
/// global/photon.h, docs/photon-mapping.md). Lengths in eye (= world) units.
struct PhotonSettings {
  PhotonMethod method = PhotonMethod::FinalGather;  ///< "method"
  int globalPhotons = 100000;  ///< photons emitted for the global map, [0, 10⁸]
  int causticPhotons = 100000;  ///< photons emitted toward specular objects (caustic map), [0, 10⁸]
  int nearest = 64;             ///< k of the k-nearest radiance estimate, [1, 4096]
  float maxRadius = 0.0f;       ///< global map's search radius; 0: bounding-box diagonal / 10
  float causticRadius = 0.0f;  ///< caustic map's search radius; 0: bounding-box diagonal / 50
  int gatherRays = 48;         ///< final-gather rays per pixel, [0, 4096]; 0: the map directly
  int directSamples = 8;       ///< shadow rays per pixel to area lights, [1, 256]
  int seed = 1;                ///< [0, 2³¹ − 1]: the same seed, the same picture
  // "progressive": hit points from the eye pass, then passes of photons shrinking their radii.
  int passes = 64;              ///< photon passes, [1, 10⁶]
  int photonsPerPass = 100000;  ///< photons emitted per pass, [1, 10⁸]
  float alpha = 0.7f;           ///< the share of a pass's photons kept, (0, 1)
  float initialRadius = 0.0f;   ///< hit points' first radius, [0, 1e9]; 0: box diagonal / 100
  bool operator==(const PhotonSettings&) const = default;
};

/// The path tracer's settings (scene files: "pathtrace"; lightlab render --renderer pathtrace;
/// global/pathtrace.h).
struct PathTraceSettings {
  int samples = 64;       ///< paths per pixel, [1, 2^20]
  int maxDepth = 8;       ///< surface interactions a path may have, [1, 64] (1: direct light only)
  int rouletteDepth = 3;  ///< Russian roulette from this interaction on, [1, 64]
  int seed = 0;           ///< the random sequence, [0, 2^31 − 1]
  bool operator==(const PathTraceSettings&) const = default;
};

struct Object {
  std::shared_ptr<const Mesh> mesh;
  glm::mat4 worldFromObject{1.0f};
  Material front;
  Material back;
  ColorMaterial colorMaterial;
  glm::vec4 color{1.0f};  ///< the current colour when the mesh has no per-vertex colours
  std::shared_ptr<const Texture> texture;  ///< null: texturing off (glDisable(GL_TEXTURE_2D))
  TexEnvMode texEnv = TexEnvMode::Modulate;
  std::string name;  ///< "name" in a scene file; may be empty
  /// A part of a model file: the model's transform, the frame its parts hang in and the object
  /// space of the lights that ride on the model (LightPlacement). Unset for other objects, whose
  /// object space is worldFromObject.
  std::optional<glm::mat4> modelFrame;
  Optics optics;             ///< the ray tracer's reflection and refraction
  bool castsShadows = true;  ///< false: invisible to shadow maps and shadow rays
};

/// Where light i's glLightfv(GL_POSITION / GL_SPOT_DIRECTION) calls stand — the lecture's
/// light-positioning lesson: before gluLookAt (eye), after it (world), or after the model
/// transform of one object (object). It is the one source of where the light is: the light's
/// position and spot direction (Scene::lighting.lights[i]) are given in `space`, and the eye-space
/// light that OpenGL stores is derived from them, the camera and the object (eyeLighting), so
/// that moving the camera or the object moves the light as OpenGL would.
struct LightPlacement {
  LightSpace space = LightSpace::Eye;
  std::size_t object = 0;  ///< space Object: index into Scene::objects (a model's part 0)
  /// false: the light's position (spot direction) was never given, and keeps OpenGL's default,
  /// which is in eye space whatever `space` says (no glLightfv transformed it).
  bool positionGiven = true;
  bool spotDirectionGiven = true;
};

struct Scene {
  int width = 256;
  int height = 256;
  glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
  Camera camera;
  /// Lights (eye space), light model. Its materials and colour material are unused: each object
  /// carries its own.
  LightingState lighting;
  LightingVariant variant = LightingVariant::OpenGL;
  Shading shading = Shading::Gouraud;
  RasterState raster;
  /// Blending of every object's fragments (GL_BLEND; off by default). Set in code only: scene
  /// files do not carry it yet (the CPU renderer and the bench's Mesa side apply it; the GPU
  /// renderer and the ray tracers ignore it).
  BlendState blend;
  std::vector<Object> objects;
  /// Placement of lighting.lights[i] for i < lightPlacements.size(): the space its position and
  /// spot direction are given in. Lights past the end are in eye space. Renderers draw
  /// eyeLighting(scene), never lighting's positions directly.
  std::vector<LightPlacement> lightPlacements;
  /// Shadows (off by default: OpenGL's local model). lightShadows[i] is lighting.lights[i]'s
  /// (lights past the end take the defaults: lightShadow(), fixed/shadow.h).
  ShadowSettings shadows;
  std::vector<LightShadow> lightShadows;
  /// Fog (GL_FOG, fixed/fog.h) after the colour sum; nullopt = off. Not in the scene format:
  /// set in code (the bench's `fog` scene), drawn by the CPU renderer (raster::render) and by
  /// the bench's Mesa side; the GPU renderer, codegen and the global renderers ignore it.
  std::optional<Fog> fog;
  TraceSettings trace;
  RadiositySettings radiosity;
  /// How linear values become the 8-bit picture (scene files: "tone_map"; image/hdr.h): the
  /// global renderers' linear pictures by exposure, clamp and transfer; the local renderers'
  /// framebuffers, already clamped by OpenGL, by the same function afterwards. The default is
  /// the identity: OpenGL's picture as it is.
  ToneMap toneMap;
  PhotonSettings photon;
  PathTraceSettings pathtrace;
};

/// Checks what every renderer relies on: width and height in [1, Image::kMaxSize]; each object
/// has a mesh whose normals (and colours, texcoords when present) number one per position,
/// whose index count is a multiple of 3 and whose indices are in range; each texture's size is
/// in range and matches its texels. Throws std::invalid_argument naming the object and the
/// problem.
void validateScene(const Scene& scene);

/// The modelview in force at light i's glLightfv, from its placement (identity for eye space or
/// no placement). A model part's object space is its modelFrame.
/// Throws std::invalid_argument when an object placement names no object of the scene.
glm::mat4 eyeFromLightPlacement(const Scene& scene, std::size_t light);

/// Scene::lighting with every light's position and spot direction in eye space, as OpenGL stores
/// them: each placed light transformed by eyeFromLightPlacement (glLightfv after the same
/// modelview), a value never given kept as OpenGL's eye-space default. What every renderer draws.
/// Throws std::invalid_argument as eyeFromLightPlacement does, or when a transformed value is not
/// finite.
LightingState eyeLighting(const Scene& scene);
/// The same into `out`, reusing its storage (no allocation once it has held as many lights).
void eyeLighting(const Scene& scene, LightingState& out);

/// Light i of eyeLighting(scene) alone.
Light eyeLight(const Scene& scene, std::size_t light);

}  // namespace lightlab
