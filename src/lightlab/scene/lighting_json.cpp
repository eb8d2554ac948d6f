#include "lightlab/scene/lighting_json.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/scene/input_file.h"
#include "lightlab/scene/json_writer.h"

namespace lightlab {
namespace {

using json = nlohmann::json;
using Pointer = JsonReader::Pointer;

// GL_MAX_LIGHTS is at least 8 in every OpenGL; the state always holds that many.
constexpr std::size_t kMinLights = 8;

constexpr std::string_view kXyz = "an array of 3 numbers [x, y, z]";
constexpr std::string_view kPosition = "an array of 4 numbers [x, y, z, w] (w = 0: directional)";

constexpr auto kDocumentKeys = std::to_array<std::string_view>(
    {"variant", "light_model", "material", "front_material", "back_material", "color_material",
     "view", "lights", "points"});
constexpr auto kViewKeys = std::to_array<std::string_view>({"look_at", "matrix"});
constexpr auto kLookAtKeys = std::to_array<std::string_view>({"eye", "center", "up"});
constexpr auto kPointKeys =
    std::to_array<std::string_view>({"position", "normal", "color", "label"});

bool isFinite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

}  // namespace

void readLightModel(const JsonReader& r, const Pointer& p, LightModel& m) {
  r.expectObject(p, kLightModelKeys);
  r.member(p, "ambient", [&](const Pointer& v) { m.setAmbient(r.color(v)); });
  r.member(p, "local_viewer", [&](const Pointer& v) { m.localViewer = r.boolean(v); });
  r.member(p, "two_side", [&](const Pointer& v) { m.twoSide = r.boolean(v); });
  r.member(p, "color_control",
           [&](const Pointer& v) { m.colorControl = r.oneOf(v, kColorControlNames); });
}

// Applies the keys given at p on top of m, as glMaterial calls change only what they name.
void readMaterial(const JsonReader& r, const Pointer& p, Material& m) {
  r.expectObject(p, kMaterialKeys);
  if (r.has(p, "ambient_and_diffuse") && (r.has(p, "ambient") || r.has(p, "diffuse"))) {
    r.failKey(p / "ambient_and_diffuse",
              fmt::format("\"ambient_and_diffuse\" in {} sets both ambient and diffuse (expected "
                          "either it or \"ambient\"/\"diffuse\", not both)",
                          JsonReader::describe(p)));
  }
  r.member(p, "ambient", [&](const Pointer& v) { m.setAmbient(r.color(v)); });
  r.member(p, "diffuse", [&](const Pointer& v) { m.setDiffuse(r.color(v)); });
  r.member(p, "ambient_and_diffuse", [&](const Pointer& v) { m.setAmbientAndDiffuse(r.color(v)); });
  r.member(p, "specular", [&](const Pointer& v) { m.setSpecular(r.color(v)); });
  r.member(p, "emission", [&](const Pointer& v) { m.setEmission(r.color(v)); });
  r.member(p, "shininess", [&](const Pointer& v) { m.setShininess(r.number(v)); });
}

void readFaceMaterials(const JsonReader& r, const Pointer& p, Material& front, Material& back,
                       const MaterialReader& read) {
  // "material" is glMaterial(GL_FRONT_AND_BACK, ...); front_ and back_material then change one
  // face each, as later glMaterial(GL_FRONT / GL_BACK, ...) calls would.
  r.member(p, "material", [&](const Pointer& v) {
    read(v, front);
    back = front;
  });
  r.member(p, "front_material", [&](const Pointer& v) { read(v, front); });
  r.member(p, "back_material", [&](const Pointer& v) { read(v, back); });
}

void readColorMaterial(const JsonReader& r, const Pointer& p, ColorMaterial& cm) {
  r.expectObject(p, kColorMaterialKeys);
  cm.enabled = true;  // listing it enables it, like a light
  r.member(p, "enabled", [&](const Pointer& v) { cm.enabled = r.boolean(v); });
  r.member(p, "face", [&](const Pointer& v) { cm.face = r.oneOf(v, kFaceNames); });
  r.member(p, "mode", [&](const Pointer& v) { cm.mode = r.oneOf(v, kColorMaterialModeNames); });
}

glm::mat4 lookAtView(const JsonReader& r, const Pointer& p, const glm::vec3& eye,
                     const glm::vec3& center, const glm::vec3& up) {
  // glm::lookAt is gluLookAt (right-handed); a zero forward or an up along it gives NaNs.
  const glm::mat4 viewFromWorld = glm::lookAt(eye, center, up);
  if (isFinite(viewFromWorld)) return viewFromWorld;
  // In float, |center - eye|² overflows beyond ~1.8e19 (and underflows below ~1e-19), so a view
  // from far away (an eye at 1e30) gave NaNs too. Judge such a view in double, relative to its
  // magnitude: degenerate only when center - eye is zero or up lies along it to float precision.
  const glm::dvec3 forward = glm::dvec3(center) - glm::dvec3(eye);
  const glm::dvec3 upD(up);
  const double forwardLength = glm::length(forward), upLength = glm::length(upD);
  if (!(forwardLength > 0.0) || !(upLength > 0.0) ||
      glm::length(glm::cross(forward / forwardLength, upD / upLength)) <= 1e-6) {
    r.failValue(p,
                "eye, center and up give no view (expected center != eye and up not "
                "parallel to center - eye)");
  }
  const glm::mat4 farView(glm::lookAt(glm::dvec3(eye), glm::dvec3(center), upD));
  if (!isFinite(farView)) {
    r.failValue(p,
                "eye, center and up give a view matrix beyond the float range (expected an "
                "eye nearer the origin, |eye| < 1e38)");
  }
  return farView;
}

namespace {

// viewFromWorld: gluLookAt's matrix, or one given as glLoadMatrixf reads it.
glm::mat4 readView(const JsonReader& r, const Pointer& p) {
  r.expectObject(p, kViewKeys);
  const bool hasLookAt = r.has(p, "look_at");
  if (hasLookAt && r.has(p, "matrix")) {
    r.failKey(p / "matrix", "view takes either \"look_at\" or \"matrix\", not both");
  }
  if (r.has(p, "matrix")) return r.matrix(p / "matrix");
  if (!hasLookAt) r.failValue(p, "expected {\"look_at\": {...}} or {\"matrix\": [16 numbers]}");

  const Pointer la = p / "look_at";
  r.expectObject(la, kLookAtKeys);
  for (const std::string_view key : kLookAtKeys) r.requireKey(la, key, kXyz);
  const glm::vec3 eye = r.vec3(la / "eye", kXyz);
  const glm::vec3 center = r.vec3(la / "center", kXyz);
  const glm::vec3 up = r.vec3(la / "up", kXyz);
  return lookAtView(r, la, eye, center, up);
}

}  // namespace

// worldFromObject: 16 numbers, or translate · rotate · scale (glTranslate, glRotate, glScale
// called in that order, so the scale applies first).
glm::mat4 readTransform(const JsonReader& r, const Pointer& p) {
  if (r.at(p).is_array()) return r.matrix(p);
  r.expectObject(p, kTransformKeys);
  glm::mat4 translate(1.0f), rotate(1.0f), scale(1.0f);
  r.member(p, "translate",
           [&](const Pointer& v) { translate = glm::translate(glm::mat4(1.0f), r.vec3(v, kXyz)); });
  r.member(p, "rotate", [&](const Pointer& v) {
    r.expectObject(v, kRotateKeys);
    r.requireKey(v, "angle_degrees", "a number");
    r.requireKey(v, "axis", kXyz);
    const float degrees = r.number(v / "angle_degrees");
    const glm::vec3 axis = r.vec3(v / "axis", kXyz);
    if (axis == glm::vec3(0.0f)) r.failValue(v / "axis", "expected a non-zero axis");
    rotate = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), axis);  // normalizes the axis
  });
  r.member(p, "scale",
           [&](const Pointer& v) { scale = glm::scale(glm::mat4(1.0f), r.vec3(v, kXyz)); });
  return translate * rotate * scale;
}

Light readLight(const JsonReader& r, const Pointer& p, std::size_t index, LightSpace defaultSpace,
                const glm::mat4& viewFromWorld, const LightObjectReader& readObject,
                LightPlacement* placement) {
  Light light = Light::makeDefault(static_cast<int>(index));
  light.setEnabled(true);

  LightSpace space = defaultSpace;
  r.member(p, "space", [&](const Pointer& v) { space = r.oneOf(v, kLightSpaceNames); });
  const glm::mat4 worldFromObject = readObject(p, space);
  // The modelview glLightfv would see; position and spot direction not given keep their
  // defaults, which OpenGL never transforms. With a placement (a scene's light) they stay in
  // `space`, the placement deriving eye space (eyeLighting); checked here that they can.
  const glm::mat4 eyeFromSpace = eyeFromLightSpace(space, viewFromWorld, worldFromObject);
  const glm::mat4 storedFromSpace = placement ? glm::mat4(1.0f) : eyeFromSpace;
  r.member(p, "position", [&](const Pointer& v) {
    const glm::vec4 position = r.vec4(v, kPosition);
    if (placement) Light().setPosition(position, eyeFromSpace);
    light.setPosition(position, storedFromSpace);
  });
  r.member(p, "spot_direction", [&](const Pointer& v) {
    const glm::vec3 direction = r.vec3(v, kXyz);
    if (placement) Light().setSpotDirection(direction, eyeFromSpace);
    light.setSpotDirection(direction, storedFromSpace);
  });
  if (placement) {
    placement->space = space;
    placement->positionGiven = r.has(p, "position");
    placement->spotDirectionGiven = r.has(p, "spot_direction");
  }

  r.member(p, "enabled", [&](const Pointer& v) { light.setEnabled(r.boolean(v)); });
  r.member(p, "ambient", [&](const Pointer& v) { light.setAmbient(r.color(v)); });
  r.member(p, "diffuse", [&](const Pointer& v) { light.setDiffuse(r.color(v)); });
  r.member(p, "specular", [&](const Pointer& v) { light.setSpecular(r.color(v)); });
  r.member(p, "spot_exponent", [&](const Pointer& v) { light.setSpotExponent(r.number(v)); });
  r.member(p, "spot_cutoff", [&](const Pointer& v) { light.setSpotCutoff(r.number(v)); });
  r.member(p, "constant_attenuation",
           [&](const Pointer& v) { light.setConstantAttenuation(r.number(v)); });
  r.member(p, "linear_attenuation",
           [&](const Pointer& v) { light.setLinearAttenuation(r.number(v)); });
  r.member(p, "quadratic_attenuation",
           [&](const Pointer& v) { light.setQuadraticAttenuation(r.number(v)); });
  return light;
}

namespace {

// A lighting-state light: eye space unless "space" says otherwise; an object-space light's
// object is its "object_transform" (identity when not given).
Light readDocumentLight(const JsonReader& r, const Pointer& p, std::size_t index,
                        const glm::mat4& viewFromWorld) {
  r.expectObject(p, kLightKeys);
  return readLight(r, p, index, LightSpace::Eye, viewFromWorld,
                   [&](const Pointer& light, LightSpace space) {
                     glm::mat4 worldFromObject(1.0f);
                     r.member(light, "object_transform", [&](const Pointer& v) {
                       if (space != LightSpace::Object) {
                         r.failKey(v, fmt::format("\"object_transform\" in {} applies only with "
                                                  "\"space\": \"object\"",
                                                  JsonReader::describe(light)));
                       }
                       worldFromObject = readTransform(r, v);
                     });
                     return worldFromObject;
                   });
}

ShadeQuery readPoint(const JsonReader& r, const Pointer& p) {
  r.expectObject(p, kPointKeys);
  r.requireKey(p, "position", kXyz);
  r.requireKey(p, "normal", kXyz);
  ShadeQuery q;
  q.pEye = r.vec3(p / "position", kXyz);
  q.nEye = r.vec3(p / "normal", kXyz);
  r.member(p, "color", [&](const Pointer& v) { q.color = r.color(v); });
  r.member(p, "label", [&](const Pointer& v) { q.label = r.string(v); });
  return q;
}

LightingDocument readDocument(const JsonReader& r) {
  const Pointer root;
  r.expectObject(root, kDocumentKeys);
  LightingDocument doc;
  r.member(root, "variant", [&](const Pointer& v) { doc.variant = r.oneOf(v, kVariantNames); });

  LightingState& s = doc.state;
  r.member(root, "light_model", [&](const Pointer& v) { readLightModel(r, v, s.model); });
  readFaceMaterials(r, root, s.front, s.back,
                    [&](const Pointer& v, Material& m) { readMaterial(r, v, m); });
  r.member(root, "color_material",
           [&](const Pointer& v) { readColorMaterial(r, v, s.colorMaterial); });

  glm::mat4 viewFromWorld(1.0f);
  r.member(root, "view", [&](const Pointer& v) { viewFromWorld = readView(r, v); });
  r.member(root, "lights", [&](const Pointer& v) {
    const std::size_t n = r.arraySize(v);
    const LightingState withLights(std::max(kMinLights, n));
    s.lights = withLights.lights;
    for (std::size_t i = 0; i < n; ++i) s.lights[i] = readDocumentLight(r, v / i, i, viewFromWorld);
  });
  r.member(root, "points", [&](const Pointer& v) {
    const std::size_t n = r.arraySize(v);
    for (std::size_t i = 0; i < n; ++i) doc.queries.push_back(readPoint(r, v / i));
  });
  return doc;
}

}  // namespace

json saveMaterial(const Material& m) {
  return {{"ambient", toJson(m.ambient())},
          {"diffuse", toJson(m.diffuse())},
          {"specular", toJson(m.specular())},
          {"emission", toJson(m.emission())},
          {"shininess", toJson(m.shininess())}};
}

void saveMaterials(json& out, const Material& front, const Material& back) {
  if (front == back) {
    out["material"] = saveMaterial(front);
  } else {
    out["front_material"] = saveMaterial(front);
    out["back_material"] = saveMaterial(back);
  }
}

json saveLightModel(const LightModel& m) {
  return {{"ambient", toJson(m.ambient())},
          {"local_viewer", m.localViewer},
          {"two_side", m.twoSide},
          {"color_control", std::string(nameOf(kColorControlNames, m.colorControl))}};
}

json saveColorMaterial(const ColorMaterial& cm) {
  return {{"enabled", cm.enabled},
          {"face", std::string(nameOf(kFaceNames, cm.face))},
          {"mode", std::string(nameOf(kColorMaterialModeNames, cm.mode))}};
}

json saveLight(const Light& l) {
  return {{"enabled", l.enabled()},
          {"position", toJson(l.position())},
          {"ambient", toJson(l.ambient())},
          {"diffuse", toJson(l.diffuse())},
          {"specular", toJson(l.specular())},
          {"spot_direction", toJson(l.spotDirection())},
          {"spot_exponent", toJson(l.spotExponent())},
          {"spot_cutoff", toJson(l.spotCutoff())},
          {"constant_attenuation", toJson(l.constantAttenuation())},
          {"linear_attenuation", toJson(l.linearAttenuation())},
          {"quadratic_attenuation", toJson(l.quadraticAttenuation())}};
}

LightingDocument loadLightingState(std::string_view text, std::string_view fileName) {
  const JsonReader reader(text, std::string(fileName));
  return readDocument(reader);
}

std::string readInputFile(const std::filesystem::path& path) {
  return readRegularFile(path, kMaxSceneFileBytes, "file");
}

LightingDocument loadLightingStateFile(const std::filesystem::path& path) {
  return loadLightingState(readInputFile(path), path.string());
}

json saveLightingState(const LightingDocument& doc) {
  const LightingState& s = doc.state;
  json out;
  out["variant"] = std::string(nameOf(kVariantNames, doc.variant));
  out["light_model"] = saveLightModel(s.model);
  saveMaterials(out, s.front, s.back);
  out["color_material"] = saveColorMaterial(s.colorMaterial);

  // Light i is GL_LIGHTi: write every light up to the last one that differs from its default.
  std::size_t count = s.lights.size();
  if (count <= kMinLights) {
    while (count > 0 && s.lights[count - 1] == Light::makeDefault(static_cast<int>(count - 1))) {
      --count;
    }
  }
  out["lights"] = json::array();
  for (std::size_t i = 0; i < count; ++i) out["lights"].push_back(saveLight(s.lights[i]));

  out["points"] = json::array();
  for (const ShadeQuery& q : doc.queries) {
    json p = {{"position", toJson(q.pEye)}, {"normal", toJson(q.nEye)}, {"color", toJson(q.color)}};
    if (q.label) p["label"] = *q.label;
    out["points"].push_back(std::move(p));
  }
  return out;
}

}  // namespace lightlab
