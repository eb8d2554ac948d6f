#include "lightlab/scene/scene_json.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "default_scene.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/image/png.h"
#include "lightlab/lighting/placement.h"
#include "lightlab/scene/input_file.h"
#include "lightlab/scene/json_writer.h"
#include "lightlab/scene/lighting_json.h"
#include "lightlab/scene/materials.h"
#include "lightlab/scene/warnings.h"
#include "scene_json_internal.h"
#if LIGHTLAB_HAVE_MODEL_IMPORT
#include "lightlab/scene/model_import.h"
#endif

namespace lightlab {
namespace {

using json = nlohmann::json;
using Pointer = JsonReader::Pointer;
using detail::FloatParam;
using detail::IntParam;
using detail::kFloatParams;
using detail::kIntParams;
using detail::kMinLights;
using detail::str;

constexpr std::string_view kXyz = "an array of 3 numbers [x, y, z]";
constexpr int kMaxSize = 16384;
// GL_MAX_LIGHTS is at least 8 in every OpenGL; the state always holds that many.

constexpr auto kSceneKeys = std::to_array<std::string_view>(
    {"width", "height", "clear_color", "camera", "variant", "shading", "light_model", "raster",
     "lights", "materials", "objects", "shadows", "trace", "radiosity", "tone_map", "photon",
     "pathtrace"});
constexpr auto kCameraKeys =
    std::to_array<std::string_view>({"projection", "eye", "center", "up", "view_matrix",
                                     "fovy_degrees", "ortho_half_height", "near", "far"});
constexpr auto kRasterKeys =
    std::to_array<std::string_view>({"cull", "front_face", "depth_test", "depth_func",
                                     "clear_depth", "depth_range", "normalize", "rescale_normal"});
constexpr auto kSceneLightKeys = std::to_array<std::string_view>(
    {"enabled", "position", "space", "object", "ambient", "diffuse", "specular", "spot_direction",
     "spot_exponent", "spot_cutoff", "constant_attenuation", "linear_attenuation",
     "quadratic_attenuation", "shadow"});
constexpr auto kObjectKeys = std::to_array<std::string_view>(
    {"name", "shape", "params", "model", "transform", "material", "front_material", "back_material",
     "color_material", "color", "texture", "optics", "casts_shadows"});
constexpr auto kShadowKeys = std::to_array<std::string_view>(
    {"mode", "map_size", "bias", "slope_bias", "filter", "pcf_size", "cascades", "scales_ambient"});
constexpr auto kLightShadowKeys =
    std::to_array<std::string_view>({"mode", "map_size", "bias", "radius", "samples"});
constexpr auto kOpticsKeys =
    std::to_array<std::string_view>({"reflectance", "transmittance", "ior", "fresnel"});
constexpr auto kTraceKeys = std::to_array<std::string_view>(
    {"max_depth", "samples", "adaptive", "threshold", "adaptive_depth"});
constexpr auto kRadiosityKeys = std::to_array<std::string_view>(
    {"form_factors", "element_size", "patch_levels", "tolerance", "max_shots", "visibility_samples",
     "hemicube", "hemicubes_per_shooter", "group_shooters", "ambient", "specular", "hemicube_min",
     "adaptive", "adaptive_threshold", "adaptive_levels"});
constexpr auto kToneMapKeys = std::to_array<std::string_view>({"exposure", "transfer"});
constexpr auto kToneTransferNames = std::to_array<std::string_view>({"linear", "srgb"});
constexpr auto kPhotonKeys = std::to_array<std::string_view>(
    {"method", "global_photons", "caustic_photons", "nearest", "max_radius", "caustic_radius",
     "gather_rays", "direct_samples", "seed", "passes", "photons_per_pass", "alpha",
     "initial_radius"});
constexpr auto kPathTraceKeys =
    std::to_array<std::string_view>({"samples", "max_depth", "roulette_depth", "seed"});
constexpr auto kParamKeys = std::to_array<std::string_view>(
    {"radius", "size", "height", "inner_radius", "outer_radius", "width", "depth", "slices",
     "stacks", "subdivisions", "sides", "rings", "grid", "divisions_x", "divisions_z", "caps"});
constexpr auto kTextureKeys =
    std::to_array<std::string_view>({"checker", "file", "filter", "wrap_s", "wrap_t", "env"});
constexpr auto kCheckerKeys = std::to_array<std::string_view>({"size", "squares", "colors"});

const SceneKeyList kKeyLists[] = {
    {"", kSceneKeys},
    {"/$defs/camera", kCameraKeys},
    {"/$defs/raster", kRasterKeys},
    {"/$defs/light_model", kLightModelKeys},
    {"/$defs/light", kSceneLightKeys},
    {"/$defs/material", kMaterialKeys},
    {"/$defs/color_material", kColorMaterialKeys},
    {"/$defs/object", kObjectKeys},
    {"/$defs/shape_params", kParamKeys},
    {"/$defs/transform_trs", kTransformKeys},
    {"/$defs/rotate", kRotateKeys},
    {"/$defs/texture", kTextureKeys},
    {"/$defs/checker", kCheckerKeys},
    {"/$defs/shadows", kShadowKeys},
    {"/$defs/light_shadow", kLightShadowKeys},
    {"/$defs/optics", kOpticsKeys},
    {"/$defs/trace", kTraceKeys},
    {"/$defs/radiosity", kRadiosityKeys},
    {"/$defs/tone_map", kToneMapKeys},
    {"/$defs/photon", kPhotonKeys},
    {"/$defs/pathtrace", kPathTraceKeys},
};

// JsonReader::expectObject, first suggesting a key that a given one abbreviates or extends
// ("fovy" → "fovy_degrees"), which edit distance alone finds too far away.
void expectKeys(const JsonReader& r, const Pointer& p, std::span<const std::string_view> allowed) {
  const json& v = r.at(p);
  if (v.is_object()) {
    for (const auto& [key, value] : v.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      if (!closestName(key, allowed).empty() || key.size() < 3) break;  // expectObject says it
      for (const std::string_view a : allowed) {
        if (a.starts_with(key) || std::string_view(key).starts_with(a)) {
          r.failKey(
              p / key,
              fmt::format("unknown key \"{}\" {} (did you mean \"{}\"?)", key,
                          p.empty() ? "at the top level" : "in " + JsonReader::describe(p), a));
        }
      }
      break;
    }
  }
  r.expectObject(p, allowed);
}

// Whether the object at p gives key `a`: it must give exactly one of `a` and `b`, which
// `expected` describes for the message when neither is given.
bool eitherKey(const JsonReader& r, const Pointer& p, std::string_view a, std::string_view b,
               std::string_view expected) {
  const bool hasA = r.has(p, a);
  if (hasA && r.has(p, b)) {
    r.failKey(p / str(b), fmt::format("{} takes either \"{}\" or \"{}\", not both",
                                      JsonReader::describe(p), a, b));
  }
  if (!hasA && !r.has(p, b)) {
    r.failValue(p, fmt::format("missing key \"{}\" or \"{}\" (expected {})", a, b, expected));
  }
  return hasA;
}

// An integer in [lo, hi], given as a JSON number with no fractional part.
int integer(const JsonReader& r, const Pointer& p, int lo, int hi) {
  const float f = r.number(p);
  if (std::floor(f) != f || f < static_cast<float>(lo) || f > static_cast<float>(hi)) {
    r.failValue(p, fmt::format("expected an integer in [{}, {}], got {}", lo, hi, r.at(p).dump()));
  }
  return static_cast<int>(f);
}

// A number in [lo, hi].
float numberIn(const JsonReader& r, const Pointer& p, float lo, float hi) {
  const float f = r.number(p);
  if (!(f >= lo && f <= hi)) {
    r.failValue(p, fmt::format("expected a number in [{}, {}], got {}", lo, hi, r.at(p).dump()));
  }
  return f;
}

// Everything loading needs besides the reader.
struct Context {
  const JsonReader& r;
  std::filesystem::path baseDir;
  SceneSources& sources;  // one entry per scene object, pushed with it
  std::map<std::string, Material, std::less<>> namedMaterials;
  struct FileObject {
    std::string name;
    glm::mat4 worldFromObject{1.0f};
    std::size_t sceneIndex = 0;  // its (first) Object in scene.objects
  };
  std::vector<FileObject> fileObjects;  // one per "objects" element
  struct PendingLight {
    Light light;  // model space
    glm::mat4 worldFromModel{1.0f};
    std::size_t object;  // index into scene.objects of the model's part 0
  };
  std::vector<PendingLight> modelLights;
};

void readCamera(const JsonReader& r, const Pointer& p, Camera& cam) {
  expectKeys(r, p, kCameraKeys);
  r.member(p, "projection",
           [&](const Pointer& v) { cam.projection = r.oneOf(v, kProjectionNames); });
  const bool lookAtGiven = r.has(p, "eye") || r.has(p, "center") || r.has(p, "up");
  if (lookAtGiven && r.has(p, "view_matrix")) {
    r.failKey(p / "view_matrix",
              "camera takes either \"view_matrix\" or \"eye\"/\"center\"/\"up\", not both");
  }
  if (lookAtGiven) {
    Camera::LookAt la;
    r.member(p, "eye", [&](const Pointer& v) { la.eye = r.vec3(v, kXyz); });
    r.member(p, "center", [&](const Pointer& v) { la.center = r.vec3(v, kXyz); });
    r.member(p, "up", [&](const Pointer& v) { la.up = r.vec3(v, kXyz); });
    cam.viewFromWorld = lookAtView(r, p, la.eye, la.center, la.up);
    cam.lookAt = la;
  }
  r.member(p, "view_matrix", [&](const Pointer& v) { cam.viewFromWorld = r.matrix(v); });
  r.member(p, "fovy_degrees", [&](const Pointer& v) {
    const float f = r.number(v);
    if (!(f > 0.0f && f < 180.0f)) {
      r.failValue(v, fmt::format("expected degrees in (0, 180), got {}", r.at(v).dump()));
    }
    cam.fovyDegrees = f;
  });
  r.member(p, "ortho_half_height", [&](const Pointer& v) {
    const float f = r.number(v);
    if (!(f > 0.0f)) r.failValue(v, fmt::format("expected a number > 0, got {}", r.at(v).dump()));
    cam.orthoHalfHeight = f;
  });
  r.member(p, "near", [&](const Pointer& v) { cam.nearPlane = r.number(v); });
  r.member(p, "far", [&](const Pointer& v) { cam.farPlane = r.number(v); });
  const bool perspective = cam.projection == Projection::Perspective;
  if (perspective && !(cam.nearPlane > 0.0f)) {
    r.failValue(
        r.has(p, "near") ? p / "near" : p,
        fmt::format("near = {} is invalid for a perspective camera (expected > 0)", cam.nearPlane));
  }
  if (!(cam.farPlane > cam.nearPlane)) {
    r.failValue(
        r.has(p, "far") ? p / "far" : p / "near",
        fmt::format("far = {} is invalid (expected > near = {})", cam.farPlane, cam.nearPlane));
  }
}

void readRaster(const JsonReader& r, const Pointer& p, RasterState& rs) {
  expectKeys(r, p, kRasterKeys);
  r.member(p, "cull", [&](const Pointer& v) { rs.cull = r.oneOf(v, kCullNames); });
  r.member(p, "front_face", [&](const Pointer& v) { rs.frontFace = r.oneOf(v, kFrontFaceNames); });
  r.member(p, "depth_test", [&](const Pointer& v) { rs.depthTest = r.boolean(v); });
  r.member(p, "depth_func", [&](const Pointer& v) { rs.depthFunc = r.oneOf(v, kDepthFuncNames); });
  r.member(p, "clear_depth", [&](const Pointer& v) { rs.clearDepth = numberIn(r, v, 0.0f, 1.0f); });
  r.member(p, "depth_range", [&](const Pointer& v) {
    if (!r.at(v).is_array() || r.at(v).size() != 2) {
      r.failValue(
          v, fmt::format("expected an array of 2 numbers [near, far], got {}",
                         r.at(v).is_array() ? fmt::format("an array of {} values", r.at(v).size())
                                            : std::string("a non-array")));
    }
    rs.depthNear = numberIn(r, v / 0, 0.0f, 1.0f);
    rs.depthFar = numberIn(r, v / 1, 0.0f, 1.0f);
  });
  r.member(p, "normalize", [&](const Pointer& v) { rs.normalize = r.boolean(v); });
  r.member(p, "rescale_normal", [&](const Pointer& v) { rs.rescaleNormal = r.boolean(v); });
}

// "shadows": how every light's visibility is found, and the shadow maps' settings.
void readShadows(const JsonReader& r, const Pointer& p, ShadowSettings& s) {
  expectKeys(r, p, kShadowKeys);
  r.member(p, "mode", [&](const Pointer& v) { s.mode = r.oneOf(v, kShadowModeNames); });
  r.member(p, "map_size", [&](const Pointer& v) { s.mapSize = integer(r, v, 16, 8192); });
  r.member(p, "bias", [&](const Pointer& v) { s.bias = numberIn(r, v, 0.0f, 10.0f); });
  r.member(p, "slope_bias", [&](const Pointer& v) { s.slopeBias = numberIn(r, v, 0.0f, 100.0f); });
  r.member(p, "filter", [&](const Pointer& v) { s.filter = r.oneOf(v, kShadowFilterNames); });
  r.member(p, "pcf_size", [&](const Pointer& v) { s.pcfSize = integer(r, v, 1, 15); });
  r.member(p, "cascades", [&](const Pointer& v) { s.cascades = integer(r, v, 0, 4); });
  r.member(p, "scales_ambient", [&](const Pointer& v) { s.scalesAmbient = r.boolean(v); });
}

// A light's "shadow": what it changes of the scene's "shadows", and its radius.
void readLightShadow(const JsonReader& r, const Pointer& p, LightShadow& s) {
  expectKeys(r, p, kLightShadowKeys);
  r.member(p, "mode", [&](const Pointer& v) { s.mode = r.oneOf(v, kShadowModeNames); });
  r.member(p, "map_size", [&](const Pointer& v) { s.mapSize = integer(r, v, 16, 8192); });
  r.member(p, "bias", [&](const Pointer& v) { s.bias = numberIn(r, v, 0.0f, 10.0f); });
  r.member(p, "radius", [&](const Pointer& v) { s.radius = numberIn(r, v, 0.0f, 1e6f); });
  r.member(p, "samples", [&](const Pointer& v) { s.samples = integer(r, v, 1, 1024); });
}

// An RGB factor, each channel in [0, 1].
glm::vec3 readFactor(const JsonReader& r, const Pointer& p) {
  const glm::vec3 c = r.vec3(p, "an array of 3 numbers [r, g, b], each in [0, 1]");
  for (int k = 0; k < 3; ++k) {
    if (!(c[k] >= 0.0f && c[k] <= 1.0f)) {
      const Pointer channel = p / static_cast<std::size_t>(k);
      r.failValue(channel,
                  fmt::format("expected a number in [0, 1], got {}", r.at(channel).dump()));
    }
  }
  return c;
}

// An object's "optics": reflection and refraction, for the ray tracer.
void readOptics(const JsonReader& r, const Pointer& p, Optics& o) {
  expectKeys(r, p, kOpticsKeys);
  r.member(p, "reflectance", [&](const Pointer& v) { o.reflectance = readFactor(r, v); });
  r.member(p, "transmittance", [&](const Pointer& v) { o.transmittance = readFactor(r, v); });
  r.member(p, "ior", [&](const Pointer& v) { o.ior = numberIn(r, v, 1.0f, 10.0f); });
  r.member(p, "fresnel", [&](const Pointer& v) { o.fresnel = r.boolean(v); });
}

// "trace": the ray tracer's depth and antialiasing.
void readTrace(const JsonReader& r, const Pointer& p, TraceSettings& t) {
  expectKeys(r, p, kTraceKeys);
  r.member(p, "max_depth", [&](const Pointer& v) { t.maxDepth = integer(r, v, 0, 64); });
  r.member(p, "samples", [&](const Pointer& v) { t.samples = integer(r, v, 1, 16); });
  r.member(p, "adaptive", [&](const Pointer& v) { t.adaptive = r.boolean(v); });
  r.member(p, "threshold", [&](const Pointer& v) { t.threshold = numberIn(r, v, 0.0f, 1.0f); });
  r.member(p, "adaptive_depth", [&](const Pointer& v) { t.adaptiveDepth = integer(r, v, 1, 8); });
}

// "radiosity": progressive radiosity's form factors, elements and stopping rule.
void readRadiosity(const JsonReader& r, const Pointer& p, RadiositySettings& s) {
  expectKeys(r, p, kRadiosityKeys);
  r.member(p, "form_factors",
           [&](const Pointer& v) { s.formFactors = r.oneOf(v, kFormFactorMethodNames); });
  r.member(p, "element_size",
           [&](const Pointer& v) { s.elementSize = numberIn(r, v, 0.0f, 1e9f); });
  r.member(p, "patch_levels", [&](const Pointer& v) { s.patchLevels = integer(r, v, 0, 4); });
  r.member(p, "tolerance", [&](const Pointer& v) {
    s.tolerance = numberIn(r, v, 0.0f, 1.0f);
    if (s.tolerance == 0.0f) {
      r.failValue(v, fmt::format("expected a number in (0, 1], got {}", r.at(v).dump()));
    }
  });
  r.member(p, "max_shots", [&](const Pointer& v) { s.maxShots = integer(r, v, 0, 100000000); });
  r.member(p, "visibility_samples",
           [&](const Pointer& v) { s.visibilitySamples = integer(r, v, 1, 16); });
  r.member(p, "hemicube", [&](const Pointer& v) {
    s.hemicubeResolution = integer(r, v, 8, 4096);
    if (s.hemicubeResolution % 2 != 0) {
      r.failValue(v, fmt::format("expected an even integer in [8, 4096], got {}", r.at(v).dump()));
    }
  });
  r.member(p, "hemicubes_per_shooter", [&](const Pointer& v) {
    s.hemicubesPerShooter = integer(r, v, 1, 4);
    if (s.hemicubesPerShooter != 1 && s.hemicubesPerShooter != 4) {
      r.failValue(v, fmt::format("expected 1 or 4, got {}", r.at(v).dump()));
    }
  });
  r.member(p, "group_shooters", [&](const Pointer& v) { s.groupShooters = r.boolean(v); });
  r.member(p, "ambient", [&](const Pointer& v) { s.ambient = r.boolean(v); });
  r.member(p, "specular", [&](const Pointer& v) { s.specular = r.boolean(v); });
  r.member(p, "hemicube_min", [&](const Pointer& v) {
    s.hemicubeMin = integer(r, v, 0, 4096);
    if (s.hemicubeMin != 0 &&
        (s.hemicubeMin < 8 || s.hemicubeMin % 2 != 0 || s.hemicubeMin > s.hemicubeResolution)) {
      r.failValue(v, fmt::format("expected 0 or an even integer in [8, hemicube = {}], got {}",
                                 s.hemicubeResolution, r.at(v).dump()));
    }
  });
  r.member(p, "adaptive", [&](const Pointer& v) {
    s.adaptive = r.boolean(v);
    if (s.adaptive && s.formFactors == FormFactorMethod::Hemicube) {
      r.failValue(v, "adaptive subdivision needs \"form_factors\": \"raycast\", got hemicube");
    }
  });
  r.member(p, "adaptive_threshold", [&](const Pointer& v) {
    s.adaptiveThreshold = numberIn(r, v, 0.0f, 100.0f);
    if (s.adaptiveThreshold == 0.0f) {
      r.failValue(v, fmt::format("expected a number in (0, 100], got {}", r.at(v).dump()));
    }
  });
  r.member(p, "adaptive_levels", [&](const Pointer& v) { s.adaptiveLevels = integer(r, v, 1, 6); });
}

// "tone_map": exposure and transfer of the 8-bit picture (image/hdr.h).
void readToneMap(const JsonReader& r, const Pointer& p, ToneMap& t) {
  expectKeys(r, p, kToneMapKeys);
  r.member(p, "exposure", [&](const Pointer& v) {
    t.exposure = numberIn(r, v, 0.0f, 1e6f);
    if (t.exposure == 0.0f) {
      r.failValue(v, fmt::format("expected a number in (0, 1000000], got {}", r.at(v).dump()));
    }
  });
  r.member(p, "transfer", [&](const Pointer& v) {
    t.transfer = *toneTransferFromName(r.oneOf(v, kToneTransferNames));
  });
}

// "photon": photon mapping's photon counts, estimates and final gathering.
void readPhoton(const JsonReader& r, const Pointer& p, PhotonSettings& s) {
  expectKeys(r, p, kPhotonKeys);
  r.member(p, "global_photons",
           [&](const Pointer& v) { s.globalPhotons = integer(r, v, 0, 100000000); });
  r.member(p, "caustic_photons",
           [&](const Pointer& v) { s.causticPhotons = integer(r, v, 0, 100000000); });
  r.member(p, "nearest", [&](const Pointer& v) { s.nearest = integer(r, v, 1, 4096); });
  r.member(p, "max_radius", [&](const Pointer& v) { s.maxRadius = numberIn(r, v, 0.0f, 1e9f); });
  r.member(p, "caustic_radius",
           [&](const Pointer& v) { s.causticRadius = numberIn(r, v, 0.0f, 1e9f); });
  r.member(p, "gather_rays", [&](const Pointer& v) { s.gatherRays = integer(r, v, 0, 4096); });
  r.member(p, "direct_samples", [&](const Pointer& v) { s.directSamples = integer(r, v, 1, 256); });
  r.member(p, "seed", [&](const Pointer& v) { s.seed = integer(r, v, 0, 2147483647); });
  r.member(p, "method", [&](const Pointer& v) { s.method = r.oneOf(v, kPhotonMethodNames); });
  r.member(p, "passes", [&](const Pointer& v) { s.passes = integer(r, v, 1, 1000000); });
  r.member(p, "photons_per_pass",
           [&](const Pointer& v) { s.photonsPerPass = integer(r, v, 1, 100000000); });
  r.member(p, "alpha", [&](const Pointer& v) {
    s.alpha = numberIn(r, v, 0.0f, 1.0f);
    if (s.alpha == 0.0f || s.alpha == 1.0f) {
      r.failValue(v, fmt::format("expected a number in (0, 1), got {}", r.at(v).dump()));
    }
  });
  r.member(p, "initial_radius",
           [&](const Pointer& v) { s.initialRadius = numberIn(r, v, 0.0f, 1e9f); });
}

// "pathtrace": the path tracer's paths per pixel, depth, Russian roulette and seed.
void readPathTrace(const JsonReader& r, const Pointer& p, PathTraceSettings& s) {
  expectKeys(r, p, kPathTraceKeys);
  r.member(p, "samples", [&](const Pointer& v) { s.samples = integer(r, v, 1, 1 << 20); });
  r.member(p, "max_depth", [&](const Pointer& v) { s.maxDepth = integer(r, v, 1, 64); });
  r.member(p, "roulette_depth", [&](const Pointer& v) { s.rouletteDepth = integer(r, v, 1, 64); });
  r.member(p, "seed", [&](const Pointer& v) { s.seed = integer(r, v, 0, 2147483647); });
}

// "material", "front_material", "back_material": a name (a material of "materials", else a
// preset), which replaces m, or an object, whose keys change m.
void readMaterialRef(Context& ctx, const Pointer& p, Material& m) {
  const JsonReader& r = ctx.r;
  if (!r.at(p).is_string()) {
    readMaterial(r, p, m);
    return;
  }
  const std::string name = r.string(p);
  if (const auto it = ctx.namedMaterials.find(name); it != ctx.namedMaterials.end()) {
    m = it->second;
    return;
  }
  if (const MaterialPreset* preset = findMaterialPreset(name)) {
    m = preset->material;
    return;
  }
  std::vector<std::string_view> names;
  for (const auto& [n, mat] : ctx.namedMaterials) names.push_back(n);
  for (const std::string_view n : materialPresetNames()) names.push_back(n);
  const std::string_view close = closestName(name, names);
  r.failValue(p,
              fmt::format("unknown material \"{}\" (expected a preset such as \"brass\" or a "
                          "name from \"materials\"{})",
                          name, close.empty() ? "" : fmt::format("; did you mean \"{}\"?", close)));
}

ShapeParams readParams(const JsonReader& r, const Pointer& p) {
  expectKeys(r, p, kParamKeys);
  ShapeParams params;
  for (const FloatParam& f : kFloatParams) {
    r.member(p, f.key, [&](const Pointer& v) { params.*f.member = r.number(v); });
  }
  for (const IntParam& i : kIntParams) {
    r.member(p, i.key, [&](const Pointer& v) {
      // Any integer: makeShape checks each shape's own range and says what it is.
      const float f = r.number(v);
      if (std::floor(f) != f || std::fabs(f) > 1e9f) {
        r.failValue(v, fmt::format("expected an integer, got {}", r.at(v).dump()));
      }
      params.*i.member = static_cast<int>(f);
    });
  }
  r.member(p, "caps", [&](const Pointer& v) { params.caps = r.boolean(v); });
  return params;
}

glm::u8vec4 toBytes(const glm::vec4& c) {
  glm::u8vec4 out;
  for (int i = 0; i < 4; ++i) {
    out[i] = static_cast<std::uint8_t>(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255.0f));
  }
  return out;
}

Texture checkerFromSource(const TextureSource& src) {
  return checkerTexture(src.checkerSize, src.checkerSquares, toBytes(src.checkerColors[0]),
                        toBytes(src.checkerColors[1]));
}

void readTexture(Context& ctx, const Pointer& p, Object& o, TextureSource& src) {
  const JsonReader& r = ctx.r;
  expectKeys(r, p, kTextureKeys);
  const bool checker = eitherKey(r, p, "checker", "file", "a checker object or a PNG path");
  src = TextureSource{};
  Texture t;
  if (checker) {
    const Pointer c = p / "checker";
    expectKeys(r, c, kCheckerKeys);
    r.member(c, "size", [&](const Pointer& v) { src.checkerSize = integer(r, v, 1, kMaxSize); });
    r.member(c, "squares",
             [&](const Pointer& v) { src.checkerSquares = integer(r, v, 1, kMaxSize); });
    r.member(c, "colors", [&](const Pointer& v) {
      if (r.arraySize(v) != 2) {
        r.failValue(v, fmt::format("expected 2 colours [[r, g, b, a], [r, g, b, a]], got {} ",
                                   r.at(v).size()) +
                           "values");
      }
      for (std::size_t k = 0; k < 2; ++k) {
        const glm::vec4 col = r.color(v / k);
        for (int i = 0; i < 4; ++i) {
          if (!(col[i] >= 0.0f && col[i] <= 1.0f)) {
            r.failValue(v / k / static_cast<std::size_t>(i),
                        fmt::format("expected a number in [0, 1], got {}", col[i]));
          }
        }
        src.checkerColors[k] = col;
      }
    });
    try {
      t = checkerFromSource(src);
    } catch (const std::invalid_argument& e) {
      r.failValue(c, e.what());  // e.g. more squares than texels
    }
  } else {
    src.file = r.string(p / "file");
    const std::filesystem::path path = ctx.baseDir / src.file;
    try {
      requireRegularFile(path, kMaxTextureFileBytes, "texture file");
      t = textureFromImage(readPng(path));
    } catch (const std::runtime_error& e) {
      r.failValue(p / "file", e.what());
    }
  }
  r.member(p, "filter", [&](const Pointer& v) { t.filter = r.oneOf(v, kTextureFilterNames); });
  r.member(p, "wrap_s", [&](const Pointer& v) { t.wrapS = r.oneOf(v, kTextureWrapNames); });
  r.member(p, "wrap_t", [&](const Pointer& v) { t.wrapT = r.oneOf(v, kTextureWrapNames); });
  r.member(p, "env", [&](const Pointer& v) { o.texEnv = r.oneOf(v, kTexEnvNames); });
  o.texture = std::make_shared<const Texture>(std::move(t));
}

void readObject(Context& ctx, const Pointer& p, Scene& scene) {
  const JsonReader& r = ctx.r;
  expectKeys(r, p, kObjectKeys);
  const bool isShape = eitherKey(r, p, "shape", "model", "a shape name or a model path");
  if (!isShape && r.has(p, "params")) {
    r.failKey(p / "params",
              fmt::format("\"params\" in {} applies only with \"shape\"", JsonReader::describe(p)));
  }

  // The settings every part of the object shares.
  Object o;
  ObjectSource src;
  r.member(p, "name", [&](const Pointer& v) { o.name = r.string(v); });
  glm::mat4 transform(1.0f);
  r.member(p, "transform", [&](const Pointer& v) { transform = readTransform(r, v); });
  readFaceMaterials(r, p, o.front, o.back,
                    [&](const Pointer& v, Material& m) { readMaterialRef(ctx, v, m); });
  r.member(p, "color_material",
           [&](const Pointer& v) { readColorMaterial(r, v, o.colorMaterial); });
  r.member(p, "color", [&](const Pointer& v) { o.color = r.color(v); });
  r.member(p, "texture", [&](const Pointer& v) { readTexture(ctx, v, o, src.texture); });
  r.member(p, "optics", [&](const Pointer& v) { readOptics(r, v, o.optics); });
  r.member(p, "casts_shadows", [&](const Pointer& v) { o.castsShadows = r.boolean(v); });
  ctx.fileObjects.push_back({o.name, transform, scene.objects.size()});

  if (isShape) {
    const Pointer sp = p / "shape";
    const std::vector<std::string> names = shapeNames();
    src.shape = r.oneOf(sp, std::vector<std::string_view>(names.begin(), names.end()));
    r.member(p, "params", [&](const Pointer& v) { src.params = readParams(r, v); });
    try {
      o.mesh = std::make_shared<const Mesh>(makeShape(src.shape, src.params));
    } catch (const std::invalid_argument& e) {
      r.failValue(r.has(p, "params") ? p / "params" : sp, e.what());
    }
    o.worldFromObject = transform;
    scene.objects.push_back(std::move(o));
    ctx.sources.objects.push_back(std::move(src));
    return;
  }

  const Pointer mp = p / "model";
  src.model = r.string(mp);
  o.modelFrame = transform;
  src.materialGiven =
      r.has(p, "material") || r.has(p, "front_material") || r.has(p, "back_material");
#if LIGHTLAB_HAVE_MODEL_IMPORT
  const std::filesystem::path path = ctx.baseDir / src.model;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    r.failValue(mp, fmt::format("cannot find model file \"{}\"", path.string()));
  }
  const ImportedModel model = importModel(path);
  for (const std::string& w : model.warnings) warn(w);
  const std::size_t first = scene.objects.size();
  for (std::size_t i = 0; i < model.parts.size(); ++i) {
    const ImportedPart& part = model.parts[i];
    Object partObject = o;
    partObject.mesh = part.mesh;
    partObject.worldFromObject = transform * part.worldFromObject;
    if (!src.materialGiven && part.material) {
      partObject.front = partObject.back = *part.material;
    }
    scene.objects.push_back(std::move(partObject));
    ctx.sources.objects.push_back(src);
    ctx.sources.objects.back().modelPart = i;
  }
  for (const ImportedLight& l : model.lights)
    ctx.modelLights.push_back({l.light, transform, first});
#else
  r.failValue(mp, "model import not available in this build (expected a \"shape\")");
#endif
}

// The element of "objects" that the value at p names: its index, or its "name".
const Context::FileObject& fileObject(const Context& ctx, const Pointer& p) {
  const JsonReader& r = ctx.r;
  if (r.at(p).is_string()) {
    const std::string name = r.string(p);
    std::vector<std::string_view> names;
    for (const Context::FileObject& fo : ctx.fileObjects) {
      if (fo.name == name) return fo;
      if (!fo.name.empty()) names.push_back(fo.name);
    }
    const std::string_view close = closestName(name, names);
    r.failValue(p, fmt::format("no object named \"{}\"{}", name,
                               close.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", close)));
  }
  const std::size_t n = ctx.fileObjects.size();
  if (n == 0) r.failValue(p, "there are no objects to ride on");
  return ctx.fileObjects[static_cast<std::size_t>(integer(r, p, 0, static_cast<int>(n) - 1))];
}

// A scene light: world space unless "space" says otherwise; an object-space light rides on the
// object its "object" names (an index into "objects" or a "name").
Light readSceneLight(Context& ctx, const Pointer& p, std::size_t index,
                     const glm::mat4& viewFromWorld, LightPlacement& placement,
                     LightShadow& shadow) {
  const JsonReader& r = ctx.r;
  expectKeys(r, p, kSceneLightKeys);
  r.member(p, "shadow", [&](const Pointer& v) { readLightShadow(r, v, shadow); });
  return readLight(
      r, p, index, LightSpace::World, viewFromWorld,
      [&](const Pointer& light, LightSpace space) {
        if (space == LightSpace::Object && !r.has(light, "object")) {
          r.failValue(light,
                      "missing key \"object\" (expected the index or name of the object the "
                      "light rides on)");
        }
        glm::mat4 worldFromObject(1.0f);
        r.member(light, "object", [&](const Pointer& v) {
          if (space != LightSpace::Object) {
            r.failKey(v, fmt::format("\"object\" in {} applies only with \"space\": \"object\"",
                                     JsonReader::describe(light)));
          }
          const Context::FileObject& fo = fileObject(ctx, v);
          worldFromObject = fo.worldFromObject;
          placement.object = fo.sceneIndex;
        });
        return worldFromObject;
      },
      &placement);
}

}  // namespace

SceneFile detail::readScene(const JsonReader& r, const std::filesystem::path& baseDir) {
  const Pointer root;
  expectKeys(r, root, kSceneKeys);
  SceneFile file;
  Scene& scene = file.scene;
  Context ctx{r, baseDir, file.sources, {}, {}, {}};
  scene.width = 512;
  scene.height = 384;
  r.member(root, "width", [&](const Pointer& v) { scene.width = integer(r, v, 1, kMaxSize); });
  r.member(root, "height", [&](const Pointer& v) { scene.height = integer(r, v, 1, kMaxSize); });
  r.member(root, "clear_color", [&](const Pointer& v) { scene.clearColor = r.color(v); });
  r.member(root, "variant", [&](const Pointer& v) { scene.variant = r.oneOf(v, kVariantNames); });
  r.member(root, "shading", [&](const Pointer& v) { scene.shading = r.oneOf(v, kShadingNames); });
  r.member(root, "light_model",
           [&](const Pointer& v) { readLightModel(r, v, scene.lighting.model); });
  r.member(root, "camera", [&](const Pointer& v) { readCamera(r, v, scene.camera); });
  r.member(root, "raster", [&](const Pointer& v) { readRaster(r, v, scene.raster); });
  r.member(root, "shadows", [&](const Pointer& v) { readShadows(r, v, scene.shadows); });
  r.member(root, "trace", [&](const Pointer& v) { readTrace(r, v, scene.trace); });
  r.member(root, "radiosity", [&](const Pointer& v) { readRadiosity(r, v, scene.radiosity); });
  r.member(root, "tone_map", [&](const Pointer& v) { readToneMap(r, v, scene.toneMap); });
  r.member(root, "photon", [&](const Pointer& v) { readPhoton(r, v, scene.photon); });
  r.member(root, "pathtrace", [&](const Pointer& v) { readPathTrace(r, v, scene.pathtrace); });
  r.member(root, "materials", [&](const Pointer& v) {
    if (!r.at(v).is_object()) r.failValue(v, "expected an object {name: material}");
    for (const auto& [name, value] : r.at(v).items()) {
      Material m;
      readMaterial(r, v / name, m);
      ctx.namedMaterials.emplace(name, m);
    }
  });
  r.member(root, "objects", [&](const Pointer& v) {
    const std::size_t n = r.arraySize(v);
    for (std::size_t i = 0; i < n; ++i) readObject(ctx, v / i, scene);
  });

  std::vector<Light>& lights = scene.lighting.lights;
  std::size_t listed = 0;
  r.member(root, "lights", [&](const Pointer& v) {
    listed = r.arraySize(v);
    lights = LightingState(std::max(kMinLights, listed)).lights;
    scene.lightPlacements.assign(listed, LightPlacement{});
    scene.lightShadows.assign(listed, LightShadow{});
    for (std::size_t i = 0; i < listed; ++i) {
      lights[i] = readSceneLight(ctx, v / i, i, scene.camera.viewFromWorld,
                                 scene.lightPlacements[i], scene.lightShadows[i]);
    }
  });
  // A model's lights follow the listed ones, placed as lights in the model's space would be.
  // They ride on the model: their positions stay in its space (its part 0's placement).
  for (const Context::PendingLight& pl : ctx.modelLights) {
    if (listed < lights.size()) {
      lights[listed] = pl.light;
    } else {
      lights.push_back(pl.light);
    }
    scene.lightPlacements.resize(listed + 1);
    scene.lightPlacements[listed] = LightPlacement{LightSpace::Object, pl.object, true, true};
    file.sources.objects[pl.object].modelLights.push_back(listed);
    ++listed;
  }
  (void)eyeLighting(scene);  // every light can be placed (throws as the renderers would)
  return file;
}

SceneFile loadSceneWithSources(std::string_view text, std::string_view fileName,
                               const std::vector<std::string>& overrides,
                               const std::filesystem::path& baseDir) {
  const JsonReader reader(text, std::string(fileName));
  if (overrides.empty()) return detail::readScene(reader, baseDir);
  return detail::loadOverridden(text, fileName, reader.root(), overrides, baseDir);
}

Scene loadScene(std::string_view text, std::string_view fileName,
                const std::vector<std::string>& overrides, const std::filesystem::path& baseDir) {
  return loadSceneWithSources(text, fileName, overrides, baseDir).scene;
}

SceneFile loadSceneFileWithSources(const std::filesystem::path& path,
                                   const std::vector<std::string>& overrides) {
  return loadSceneWithSources(readInputFile(path), path.string(), overrides, path.parent_path());
}

Scene loadSceneFile(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  return loadSceneFileWithSources(path, overrides).scene;
}

Scene defaultScene() {
  return loadScene(kDefaultSceneJson, kDefaultSceneName);
}

Scene loadDefaultScene(const std::vector<std::string>& overrides) {
  return loadScene(kDefaultSceneJson, kDefaultSceneName, overrides);
}

SceneFile loadDefaultSceneWithSources(const std::vector<std::string>& overrides) {
  return loadSceneWithSources(kDefaultSceneJson, kDefaultSceneName, overrides);
}

std::span<const SceneKeyList> sceneFormatKeys() {
  return kKeyLists;
}

}  // namespace lightlab
