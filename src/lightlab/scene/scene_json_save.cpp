// saveScene: a Scene and its sources written back in the scene format, every key out.
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lightlab/fixed/names.h"
#include "lightlab/scene/json_writer.h"
#include "lightlab/scene/lighting_json.h"
#include "scene_json_internal.h"

namespace lightlab {
namespace {

using json = nlohmann::json;
using detail::FloatParam;
using detail::IntParam;
using detail::kFloatParams;
using detail::kIntParams;
using detail::kMinLights;
using detail::str;

json toJson(const glm::mat4& m) {
  json out = json::array();
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out.push_back(lightlab::toJson(m[c][r]));
  }
  return out;
}

json saveParams(const ShapeParams& params) {
  json out = json::object();
  for (const FloatParam& f : kFloatParams) out[str(f.key)] = lightlab::toJson(params.*f.member);
  for (const IntParam& i : kIntParams) out[str(i.key)] = params.*i.member;
  out["caps"] = params.caps;
  return out;
}

json saveShadows(const ShadowSettings& s) {
  return {{"mode", str(nameOf(kShadowModeNames, s.mode))},
          {"map_size", s.mapSize},
          {"bias", lightlab::toJson(s.bias)},
          {"slope_bias", lightlab::toJson(s.slopeBias)},
          {"filter", str(nameOf(kShadowFilterNames, s.filter))},
          {"pcf_size", s.pcfSize},
          {"cascades", s.cascades},
          {"scales_ambient", s.scalesAmbient}};
}

// A light's shadow: its radius and samples, and what it changes of the scene's settings.
json saveLightShadow(const LightShadow& s) {
  json out{{"radius", lightlab::toJson(s.radius)}, {"samples", s.samples}};
  if (s.mode) out["mode"] = str(nameOf(kShadowModeNames, *s.mode));
  if (s.mapSize) out["map_size"] = *s.mapSize;
  if (s.bias) out["bias"] = lightlab::toJson(*s.bias);
  return out;
}

json saveTrace(const TraceSettings& t) {
  return {{"max_depth", t.maxDepth},
          {"samples", t.samples},
          {"adaptive", t.adaptive},
          {"threshold", lightlab::toJson(t.threshold)},
          {"adaptive_depth", t.adaptiveDepth}};
}

json saveRadiosity(const RadiositySettings& s) {
  return {{"form_factors", nameOf(kFormFactorMethodNames, s.formFactors)},
          {"element_size", lightlab::toJson(s.elementSize)},
          {"patch_levels", s.patchLevels},
          {"tolerance", lightlab::toJson(s.tolerance)},
          {"max_shots", s.maxShots},
          {"visibility_samples", s.visibilitySamples},
          {"hemicube", s.hemicubeResolution},
          {"hemicubes_per_shooter", s.hemicubesPerShooter},
          {"group_shooters", s.groupShooters},
          {"ambient", s.ambient},
          {"specular", s.specular},
          {"hemicube_min", s.hemicubeMin},
          {"adaptive", s.adaptive},
          {"adaptive_threshold", lightlab::toJson(s.adaptiveThreshold)},
          {"adaptive_levels", s.adaptiveLevels}};
}

json savePhoton(const PhotonSettings& s) {
  return {{"method", nameOf(kPhotonMethodNames, s.method)},
          {"global_photons", s.globalPhotons},
          {"caustic_photons", s.causticPhotons},
          {"nearest", s.nearest},
          {"max_radius", lightlab::toJson(s.maxRadius)},
          {"caustic_radius", lightlab::toJson(s.causticRadius)},
          {"gather_rays", s.gatherRays},
          {"direct_samples", s.directSamples},
          {"seed", s.seed},
          {"passes", s.passes},
          {"photons_per_pass", s.photonsPerPass},
          {"alpha", lightlab::toJson(s.alpha)},
          {"initial_radius", lightlab::toJson(s.initialRadius)}};
}

json savePathTrace(const PathTraceSettings& s) {
  return {{"samples", s.samples},
          {"max_depth", s.maxDepth},
          {"roulette_depth", s.rouletteDepth},
          {"seed", s.seed}};
}

json saveObject(const Object& o, const ObjectSource& source, std::size_t index) {
  json out;
  out["name"] = o.name;
  const bool isModel = !source.model.empty();
  if (isModel) {
    out["model"] = source.model;
    out["transform"] = toJson(o.modelFrame.value_or(glm::mat4(1.0f)));
  } else if (!source.shape.empty()) {
    out["shape"] = source.shape;
    out["params"] = saveParams(source.params);
    out["transform"] = toJson(o.worldFromObject);
  } else {
    throw std::invalid_argument(fmt::format(
        "saveScene: objects[{}] has no shape or model source (a mesh built in code)", index));
  }
  if (!isModel || source.materialGiven) saveMaterials(out, o.front, o.back);
  out["color_material"] = saveColorMaterial(o.colorMaterial);
  out["color"] = lightlab::toJson(o.color);
  out["optics"] = {{"reflectance", lightlab::toJson(o.optics.reflectance)},
                   {"transmittance", lightlab::toJson(o.optics.transmittance)},
                   {"ior", lightlab::toJson(o.optics.ior)},
                   {"fresnel", o.optics.fresnel}};
  out["casts_shadows"] = o.castsShadows;
  if (o.texture) {
    json t;
    const TextureSource& src = source.texture;
    if (!src.file.empty()) {
      t["file"] = src.file;
    } else {
      t["checker"] = {
          {"size", src.checkerSize},
          {"squares", src.checkerSquares},
          {"colors",
           {lightlab::toJson(src.checkerColors[0]), lightlab::toJson(src.checkerColors[1])}}};
    }
    t["filter"] = str(nameOf(kTextureFilterNames, o.texture->filter));
    t["wrap_s"] = str(nameOf(kTextureWrapNames, o.texture->wrapS));
    t["wrap_t"] = str(nameOf(kTextureWrapNames, o.texture->wrapT));
    t["env"] = str(nameOf(kTexEnvNames, o.texEnv));
    out["texture"] = std::move(t);
  }
  return out;
}

json saveCamera(const Camera& cam) {
  json camera;
  camera["projection"] = str(nameOf(kProjectionNames, cam.projection));
  if (cam.lookAt &&
      glm::lookAt(cam.lookAt->eye, cam.lookAt->center, cam.lookAt->up) == cam.viewFromWorld) {
    camera["eye"] = lightlab::toJson(cam.lookAt->eye);
    camera["center"] = lightlab::toJson(cam.lookAt->center);
    camera["up"] = lightlab::toJson(cam.lookAt->up);
  } else {
    camera["view_matrix"] = toJson(cam.viewFromWorld);
  }
  camera["fovy_degrees"] = lightlab::toJson(cam.fovyDegrees);
  camera["ortho_half_height"] = lightlab::toJson(cam.orthoHalfHeight);
  camera["near"] = lightlab::toJson(cam.nearPlane);
  camera["far"] = lightlab::toJson(cam.farPlane);
  return camera;
}

json saveRaster(const RasterState& rs) {
  return {{"cull", str(nameOf(kCullNames, rs.cull))},
          {"front_face", str(nameOf(kFrontFaceNames, rs.frontFace))},
          {"depth_test", rs.depthTest},
          {"depth_func", str(nameOf(kDepthFuncNames, rs.depthFunc))},
          {"clear_depth", lightlab::toJson(rs.clearDepth)},
          {"depth_range", {lightlab::toJson(rs.depthNear), lightlab::toJson(rs.depthFar)}},
          {"normalize", rs.normalize},
          {"rescale_normal", rs.rescaleNormal}};
}

// The indices of the lights to write: lights a model brought come back with the model; the rest
// are written, up to the last one that differs from its GL_LIGHTi default.
std::vector<std::size_t> lightsToWrite(const Scene& scene, const SceneSources& sources) {
  std::vector<bool> fromModel(scene.lighting.lights.size(), false);
  for (const ObjectSource& o : sources.objects) {
    for (const std::size_t i : o.modelLights) {
      if (i < fromModel.size()) fromModel[i] = true;
    }
  }
  std::vector<std::size_t> own;
  for (std::size_t i = 0; i < scene.lighting.lights.size(); ++i) {
    if (!fromModel[i]) own.push_back(i);
  }
  std::size_t count = own.size();
  if (scene.lighting.lights.size() <= kMinLights) {
    while (count > 0 && scene.lighting.lights[own[count - 1]] ==
                            Light::makeDefault(static_cast<int>(count - 1))) {
      --count;
    }
  }
  own.resize(count);
  return own;
}

// The "lights" array: lightsToWrite's lights in their placement's space (eye space without one).
// Throws std::invalid_argument for a placement on an object the scene lacks.
json saveLights(const Scene& scene, const SceneSources& sources) {
  // An object-space light names its object by its index among the objects written.
  std::vector<std::size_t> fileIndex(scene.objects.size(), 0);
  for (std::size_t i = 0, n = 0; i < scene.objects.size(); ++i) {
    const ObjectSource& src = sources.objects[i];
    fileIndex[i] = n;
    if (src.model.empty() || src.modelPart == 0) ++n;
  }
  json lights = json::array();
  for (const std::size_t i : lightsToWrite(scene, sources)) {
    const Light& light = scene.lighting.lights[i];
    json l = saveLight(light);  // position and spot direction in the placement's space
    l["shadow"] = saveLightShadow(lightShadow(scene.lightShadows, i));
    l["space"] = "eye";
    if (i < scene.lightPlacements.size()) {
      const LightPlacement& p = scene.lightPlacements[i];
      (void)eyeFromLightPlacement(scene, i);  // throws for an object the scene lacks
      l["space"] = str(nameOf(kLightSpaceNames, p.space));
      if (p.space == LightSpace::Object) l["object"] = fileIndex.at(p.object);
      // A value never given is OpenGL's eye-space default: left out, it stays one.
      if (!p.positionGiven) l.erase("position");
      if (!p.spotDirectionGiven) l.erase("spot_direction");
    }
    lights.push_back(std::move(l));
  }
  return lights;
}

}  // namespace

json saveScene(const Scene& scene, const SceneSources& sources) {
  if (sources.objects.size() != scene.objects.size()) {
    throw std::invalid_argument(
        fmt::format("saveScene: {} object source(s) for {} object(s) (one per object)",
                    sources.objects.size(), scene.objects.size()));
  }
  json out;
  out["width"] = scene.width;
  out["height"] = scene.height;
  out["clear_color"] = toJson(scene.clearColor);
  out["camera"] = saveCamera(scene.camera);
  out["variant"] = str(nameOf(kVariantNames, scene.variant));
  out["shading"] = str(nameOf(kShadingNames, scene.shading));
  out["light_model"] = saveLightModel(scene.lighting.model);
  out["raster"] = saveRaster(scene.raster);
  out["shadows"] = saveShadows(scene.shadows);
  out["trace"] = saveTrace(scene.trace);
  out["radiosity"] = saveRadiosity(scene.radiosity);
  out["tone_map"] = {{"exposure", lightlab::toJson(scene.toneMap.exposure)},
                     {"transfer", toneTransferName(scene.toneMap.transfer)}};
  out["photon"] = savePhoton(scene.photon);
  out["pathtrace"] = savePathTrace(scene.pathtrace);
  out["lights"] = saveLights(scene, sources);
  out["objects"] = json::array();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSource& src = sources.objects[i];
    if (!src.model.empty() && src.modelPart != 0) continue;
    out["objects"].push_back(saveObject(scene.objects[i], src, i));
  }
  return out;
}

}  // namespace lightlab
