#include "params.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "lightlab/lighting/errors.h"
#include "lightlab/lighting/placement.h"
#include "lightlab/scene/lighting_json.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::studio {
namespace {

using Floats = std::vector<float>;

Floats of(const glm::vec4& v) {
  return {v.x, v.y, v.z, v.w};
}
Floats of(const glm::vec3& v) {
  return {v.x, v.y, v.z};
}
glm::vec4 vec4Of(std::span<const float> v) {
  return {v[0], v[1], v[2], v.size() > 3 ? v[3] : 1.0f};
}
glm::vec3 vec3Of(std::span<const float> v) {
  return {v[0], v[1], v[2]};
}

// Tables of NamedValue (scene formats) and of EnumName (fixed/names.h) alike.
template <typename E, template <class> class Entry, std::size_t N>
float indexOf(const std::array<Entry<E>, N>& names, E value) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i].value == value) return static_cast<float>(i);
  }
  return 0.0f;
}
template <typename E, template <class> class Entry, std::size_t N>
E valueAt(const std::array<Entry<E>, N>& names, float index) {
  const auto i = static_cast<std::size_t>(std::clamp(index, 0.0f, static_cast<float>(N - 1)));
  return names[i].value;
}

Param color(std::string path, std::string call, std::string help,
            std::function<glm::vec4(const Scene&)> get,
            std::function<void(Scene&, const glm::vec4&)> set) {
  Param p;
  p.path = std::move(path);
  p.call = std::move(call);
  p.help = std::move(help) + " Any finite RGBA: OpenGL clamps the lit colour, not the inputs.";
  p.kind = ParamKind::Color;
  p.size = 4;
  p.get = [get](const Scene& s) { return of(get(s)); };
  p.set = [set](Scene& s, std::span<const float> v) { set(s, vec4Of(v)); };
  return p;
}

Param scalar(std::string path, std::string call, std::string help, float min, float max,
             float speed, std::function<float(const Scene&)> get,
             std::function<void(Scene&, float)> set) {
  Param p;
  p.path = std::move(path);
  p.call = std::move(call);
  p.help = std::move(help);
  p.kind = ParamKind::Scalar;
  p.min = min;
  p.max = max;
  p.speed = speed;
  p.get = [get](const Scene& s) { return Floats{get(s)}; };
  p.set = [set](Scene& s, std::span<const float> v) { set(s, v[0]); };
  return p;
}

// A vector of `size` numbers (get and set as Param's own), dragged by `speed` per pixel.
Param vector(std::string path, std::string call, std::string help, int size, float speed,
             std::function<std::vector<float>(const Scene&)> get,
             std::function<void(Scene&, std::span<const float>)> set) {
  Param p;
  p.path = std::move(path);
  p.call = std::move(call);
  p.help = std::move(help);
  p.kind = ParamKind::Vector;
  p.size = size;
  p.speed = speed;
  p.get = std::move(get);
  p.set = std::move(set);
  return p;
}

Param toggle(std::string path, std::string call, std::string help,
             std::function<bool(const Scene&)> get, std::function<void(Scene&, bool)> set) {
  Param p;
  p.path = std::move(path);
  p.call = std::move(call);
  p.help = std::move(help);
  p.kind = ParamKind::Toggle;
  p.min = 0;
  p.max = 1;
  p.get = [get](const Scene& s) { return Floats{get(s) ? 1.0f : 0.0f}; };
  p.set = [set](Scene& s, std::span<const float> v) { set(s, v[0] != 0.0f); };
  return p;
}

template <typename E, template <class> class Entry, std::size_t N>
Param choice(std::string path, std::string call, std::string help,
             const std::array<Entry<E>, N>& names, std::function<E(const Scene&)> get,
             std::function<void(Scene&, E)> set) {
  Param p;
  p.path = std::move(path);
  p.call = std::move(call);
  p.help = std::move(help);
  p.kind = ParamKind::Choice;
  p.min = 0;
  p.max = static_cast<float>(N - 1);
  p.choices = namesOf(names);
  p.get = [get, &names](const Scene& s) { return Floats{indexOf(names, get(s))}; };
  p.set = [set, &names](Scene& s, std::span<const float> v) { set(s, valueAt(names, v[0])); };
  return p;
}

// The four kinds OpenGL's numbers make: w = 0 or 1 times cutoff 180 or not. A directional spot
// (w = 0, cutoff in [0, 90]) is legal: its spot factor is the same at every vertex
// ((−L·d)^e, or 0 outside the cone), so it dims or darkens the whole scene.
enum class LightType { Directional, Point, Spot, DirectionalSpot };
constexpr std::array<NamedValue<LightType>, 4> kLightTypeNames{{
    {"directional", LightType::Directional},
    {"point", LightType::Point},
    {"spot", LightType::Spot},
    {"directional_spot", LightType::DirectionalSpot},
}};

LightType typeOf(const Light& l) {
  if (l.isDirectional()) return l.isSpot() ? LightType::DirectionalSpot : LightType::Directional;
  return l.isSpot() ? LightType::Spot : LightType::Point;
}

bool placed(const Scene& s, std::size_t i) {
  return i < s.lightPlacements.size();
}

// Position and spot direction as the user sees them: in the light's placement space (a value
// never given, OpenGL's eye-space default, carried into the space).
glm::vec4 lightPosition(const Scene& s, std::size_t i) {
  const glm::vec4& p = s.lighting.lights[i].position();
  if (!placed(s, i) || s.lightPlacements[i].positionGiven) return p;
  return glm::inverse(eyeFromLightPlacement(s, i)) * p;
}
glm::vec3 lightSpotDirection(const Scene& s, std::size_t i) {
  const glm::vec3& d = s.lighting.lights[i].spotDirection();
  if (!placed(s, i) || s.lightPlacements[i].spotDirectionGiven) return d;
  return glm::mat3(glm::inverse(eyeFromLightPlacement(s, i))) * d;
}
// Sets light i's value in its placement's space (set(light) calls the setter), leaving the
// scene as it was if the placed light would not be finite.
template <class Set>
void setPlaced(Scene& s, std::size_t i, bool LightPlacement::*given, Set set) {
  Light& l = s.lighting.lights[i];
  const Light before = l;
  set(l);
  if (!placed(s, i)) return;
  try {
    (void)eyeLight(s, i);
  } catch (...) {
    l = before;
    throw;
  }
  s.lightPlacements[i].*given = true;
}
void setLightPosition(Scene& s, std::size_t i, const glm::vec4& p) {
  for (int c = 0; c < 4; ++c) {
    if (!std::isfinite(p[c])) {
      throw ParameterError("GL_POSITION", fmt::format("({}, {}, {}, {})", p.x, p.y, p.z, p.w),
                           "finite numbers");
    }
  }
  setPlaced(s, i, &LightPlacement::positionGiven, [&](Light& l) { l.setPosition(p); });
}
void setLightSpotDirection(Scene& s, std::size_t i, const glm::vec3& d) {
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(d[c])) {
      throw ParameterError("GL_SPOT_DIRECTION", fmt::format("({}, {}, {})", d.x, d.y, d.z),
                           "finite numbers");
    }
  }
  setPlaced(s, i, &LightPlacement::spotDirectionGiven, [&](Light& l) { l.setSpotDirection(d); });
}

// Aims light i's spot at the centre of object `object`'s bounds (the scene's origin when there
// is no such object): from the light's position, or along −position for w = 0. The direction
// is set in the light's own space, as the user reads it.
void aimSpot(Scene& s, std::size_t i, std::size_t object) {
  glm::vec3 targetWorld(0.0f);
  if (object < s.objects.size() && s.objects[object].mesh &&
      !s.objects[object].mesh->positions.empty()) {
    const Object& o = s.objects[object];
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-lo);
    for (const glm::vec3& p : o.mesh->positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    targetWorld = glm::vec3(o.worldFromObject * glm::vec4(0.5f * (lo + hi), 1.0f));
  }
  const glm::vec4 pEye = eyeLight(s, i).position();
  const glm::vec3 targetEye = glm::vec3(s.camera.viewFromWorld * glm::vec4(targetWorld, 1.0f));
  const glm::vec3 dEye = pEye.w == 0.0f ? -glm::vec3(pEye) : targetEye - glm::vec3(pEye) / pEye.w;
  if (glm::length(dEye) == 0.0f || !std::isfinite(glm::length(dEye))) return;
  const glm::mat3 spaceFromEye =
      placed(s, i) ? glm::inverse(glm::mat3(eyeFromLightPlacement(s, i))) : glm::mat3(1.0f);
  setLightSpotDirection(s, i, glm::normalize(spaceFromEye * dEye));
}

// Light i as type t: w = 0 for a directional light (w = 1 where a positional one had 0), cutoff
// 180 unless a spot, which keeps its cutoff or, new, gets 30 and is aimed at the object.
void setLightType(Scene& s, std::size_t i, std::size_t object, LightType t) {
  Light& light = s.lighting.lights[i];
  const bool spot = t == LightType::Spot || t == LightType::DirectionalSpot;
  const bool directional = t == LightType::Directional || t == LightType::DirectionalSpot;
  const bool wasSpot = light.isSpot();
  glm::vec4 p = lightPosition(s, i);
  if (directional) {
    p.w = 0.0f;
  } else if (p.w == 0.0f) {
    p.w = 1.0f;
  }
  light.setSpotCutoff(spot ? (wasSpot ? light.spotCutoff() : 30.0f) : 180.0f);
  setLightPosition(s, i, p);
  if (spot && !wasSpot) aimSpot(s, i, object);
}

void addLightParams(std::vector<Param>& out, std::size_t i, std::size_t object) {
  const std::string key = fmt::format("lights[{}]", i);
  const std::string gl = fmt::format("GL_LIGHT{}", i);
  auto light = [i](Scene& s) -> Light& { return s.lighting.lights[i]; };
  auto clight = [i](const Scene& s) -> const Light& { return s.lighting.lights[i]; };

  out.push_back(toggle(
      key + ".enabled", fmt::format("glEnable({})", gl),
      "Switches the light on: only enabled lights enter the sum.",
      [=](const Scene& s) { return clight(s).enabled(); },
      [=](Scene& s, bool on) { light(s).setEnabled(on); }));
  out.push_back(choice<LightType>(
      key + ".type", fmt::format("glLightfv({}, GL_POSITION / GL_SPOT_CUTOFF, v)", gl),
      "Directional: position w = 0 (a direction, no attenuation). Point: w = 1, cutoff 180. "
      "Spot: w = 1 and a cutoff in [0, 90]. Directional spot: w = 0 and a cutoff in [0, 90], "
      "which OpenGL allows: one spot factor for the whole scene. A new spot (cutoff 30) is "
      "aimed at the model.",
      kLightTypeNames, [=](const Scene& s) { return typeOf(clight(s)); },
      [=](Scene& s, LightType t) { setLightType(s, i, object, t); }));
  out.push_back(color(
      key + ".ambient", fmt::format("glLightfv({}, GL_AMBIENT, v)", gl),
      "The light's ambient colour a_cl: att·spot·a_cm·a_cl, lit from every side.",
      [=](const Scene& s) { return clight(s).ambient(); },
      [=](Scene& s, const glm::vec4& c) { light(s).setAmbient(c); }));
  out.push_back(color(
      key + ".diffuse", fmt::format("glLightfv({}, GL_DIFFUSE, v)", gl),
      "The light's diffuse colour d_cl: Lambert's term max(n·L, 0)·d_cm·d_cl.",
      [=](const Scene& s) { return clight(s).diffuse(); },
      [=](Scene& s, const glm::vec4& c) { light(s).setDiffuse(c); }));
  out.push_back(color(
      key + ".specular", fmt::format("glLightfv({}, GL_SPECULAR, v)", gl),
      "The light's specular colour s_cl: the highlight (n·h)^shininess·s_cm·s_cl.",
      [=](const Scene& s) { return clight(s).specular(); },
      [=](Scene& s, const glm::vec4& c) { light(s).setSpecular(c); }));
  out.push_back(vector(
      key + ".position", fmt::format("glLightfv({}, GL_POSITION, v)", gl),
      "Homogeneous (x, y, z, w), transformed by the modelview in force at the call (the "
      "light's space): w = 0 is a direction towards the light, w = 1 a point. Any finite.",
      4, 0.02f, [i](const Scene& s) { return of(lightPosition(s, i)); },
      [i](Scene& s, std::span<const float> v) { setLightPosition(s, i, vec4Of(v)); }));
  out.push_back(vector(
      key + ".spot_direction", fmt::format("glLightfv({}, GL_SPOT_DIRECTION, v)", gl),
      "Where the spot points, in the light's space (transformed by the modelview's upper "
      "3×3; normalized when lighting). Any finite.",
      3, 0.01f, [i](const Scene& s) { return of(lightSpotDirection(s, i)); },
      [i](Scene& s, std::span<const float> v) { setLightSpotDirection(s, i, vec3Of(v)); }));
  out.push_back(scalar(
      key + ".spot_exponent", fmt::format("glLightf({}, GL_SPOT_EXPONENT, e)", gl),
      "Spot falloff: the spot factor is max(−L·d, 0)^e inside the cone. [0, 128]", 0.0f, 128.0f,
      0.2f, [=](const Scene& s) { return clight(s).spotExponent(); },
      [=](Scene& s, float e) { light(s).setSpotExponent(e); }));
  out.push_back(scalar(
      key + ".spot_cutoff", fmt::format("glLightf({}, GL_SPOT_CUTOFF, c)", gl),
      "Half-angle of the cone in degrees: [0, 90], or 180 for no spot.", 0.0f, 180.0f, 0.2f,
      [=](const Scene& s) { return clight(s).spotCutoff(); },
      [=](Scene& s, float c) { light(s).setSpotCutoff(c); }));
  out.push_back(scalar(
      key + ".constant_attenuation", fmt::format("glLightf({}, GL_CONSTANT_ATTENUATION, k)", gl),
      "k0 in att = 1/(k0 + k1·d + k2·d²); positional lights only. ≥ 0", 0.0f,
      std::numeric_limits<float>::infinity(), 0.01f,
      [=](const Scene& s) { return clight(s).constantAttenuation(); },
      [=](Scene& s, float k) { light(s).setConstantAttenuation(k); }));
  out.push_back(scalar(
      key + ".linear_attenuation", fmt::format("glLightf({}, GL_LINEAR_ATTENUATION, k)", gl),
      "k1 in att = 1/(k0 + k1·d + k2·d²); positional lights only. ≥ 0", 0.0f,
      std::numeric_limits<float>::infinity(), 0.005f,
      [=](const Scene& s) { return clight(s).linearAttenuation(); },
      [=](Scene& s, float k) { light(s).setLinearAttenuation(k); }));
  out.push_back(scalar(
      key + ".quadratic_attenuation", fmt::format("glLightf({}, GL_QUADRATIC_ATTENUATION, k)", gl),
      "k2 in att = 1/(k0 + k1·d + k2·d²): the physical inverse square. ≥ 0", 0.0f,
      std::numeric_limits<float>::infinity(), 0.002f,
      [=](const Scene& s) { return clight(s).quadraticAttenuation(); },
      [=](Scene& s, float k) { light(s).setQuadraticAttenuation(k); }));
}

void addMaterialParams(std::vector<Param>& out, std::size_t object, bool front) {
  const std::string key = fmt::format("objects[{}].{}_material", object, front ? "front" : "back");
  const std::string face = front ? "GL_FRONT" : "GL_BACK";
  auto mat = [object, front](Scene& s) -> Material& {
    Object& o = s.objects[object];
    return front ? o.front : o.back;
  };
  auto cmat = [object, front](const Scene& s) -> const Material& {
    const Object& o = s.objects[object];
    return front ? o.front : o.back;
  };
  out.push_back(color(
      key + ".ambient", fmt::format("glMaterialfv({}, GL_AMBIENT, v)", face),
      "a_cm: reflects the light's ambient and the global ambient.",
      [=](const Scene& s) { return cmat(s).ambient(); },
      [=](Scene& s, const glm::vec4& c) { mat(s).setAmbient(c); }));
  out.push_back(color(
      key + ".diffuse", fmt::format("glMaterialfv({}, GL_DIFFUSE, v)", face),
      "d_cm: Lambert reflection; its alpha is the lit vertex's alpha.",
      [=](const Scene& s) { return cmat(s).diffuse(); },
      [=](Scene& s, const glm::vec4& c) { mat(s).setDiffuse(c); }));
  out.push_back(color(
      key + ".specular", fmt::format("glMaterialfv({}, GL_SPECULAR, v)", face),
      "s_cm: the highlight's colour.", [=](const Scene& s) { return cmat(s).specular(); },
      [=](Scene& s, const glm::vec4& c) { mat(s).setSpecular(c); }));
  out.push_back(color(
      key + ".emission", fmt::format("glMaterialfv({}, GL_EMISSION, v)", face),
      "e_cm: light the surface gives off itself (it lights nothing else).",
      [=](const Scene& s) { return cmat(s).emission(); },
      [=](Scene& s, const glm::vec4& c) { mat(s).setEmission(c); }));
  out.push_back(scalar(
      key + ".shininess", fmt::format("glMaterialf({}, GL_SHININESS, s)", face),
      "The specular exponent: larger is a smaller, sharper highlight. [0, 128]", 0.0f, 128.0f,
      0.25f, [=](const Scene& s) { return cmat(s).shininess(); },
      [=](Scene& s, float v) { mat(s).setShininess(v); }));
}

}  // namespace

std::vector<Param> lightingParams(const Scene& scene, std::size_t object) {
  std::vector<Param> out;
  out.push_back(choice<Shading>(
      "shading", "glShadeModel(GL_FLAT / GL_SMOOTH)",
      "flat: one colour per triangle; interpolated: face normals, colours interpolated; "
      "gouraud: vertex normals; phong: lit per pixel (not in OpenGL 1.x).",
      kShadingNames, [](const Scene& s) { return s.shading; },
      [](Scene& s, Shading v) { s.shading = v; }));
  out.push_back(choice<LightingVariant>(
      "variant", "(the equation)",
      "opengl: GL 2.1 §2.14.1 (half vector, unclamped attenuation); textbook: the lecture's "
      "(R·V)^s and min(att, 1).",
      kVariantNames, [](const Scene& s) { return s.variant; },
      [](Scene& s, LightingVariant v) { s.variant = v; }));
  out.push_back(color(
      "light_model.ambient", "glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v)",
      "The global ambient a_cs, reflected by every surface's ambient a_cm.",
      [](const Scene& s) { return s.lighting.model.ambient(); },
      [](Scene& s, const glm::vec4& c) { s.lighting.model.setAmbient(c); }));
  out.push_back(toggle(
      "light_model.local_viewer", "glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, b)",
      "The viewer at the eye's origin (true) or infinitely far down +z (false): "
      "changes the highlight's direction V.",
      [](const Scene& s) { return s.lighting.model.localViewer; },
      [](Scene& s, bool b) { s.lighting.model.localViewer = b; }));
  out.push_back(toggle(
      "light_model.two_side", "glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, b)",
      "Back faces lit with the back material and the negated normal.",
      [](const Scene& s) { return s.lighting.model.twoSide; },
      [](Scene& s, bool b) { s.lighting.model.twoSide = b; }));
  out.push_back(choice<ColorControl>(
      "light_model.color_control", "glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, e)",
      "separate_specular_color keeps the highlight out of the texture's modulation.",
      kColorControlNames, [](const Scene& s) { return s.lighting.model.colorControl; },
      [](Scene& s, ColorControl c) { s.lighting.model.colorControl = c; }));
  for (std::size_t i = 0; i < scene.lighting.lights.size(); ++i) addLightParams(out, i, object);
  if (object < scene.objects.size()) {
    addMaterialParams(out, object, true);
    addMaterialParams(out, object, false);
    const std::string key = fmt::format("objects[{}]", object);
    out.push_back(toggle(
        key + ".color_material.enabled", "glEnable(GL_COLOR_MATERIAL)",
        "The current colour (glColor) replaces the tracked material colour(s).",
        [=](const Scene& s) { return s.objects[object].colorMaterial.enabled; },
        [=](Scene& s, bool b) { s.objects[object].colorMaterial.enabled = b; }));
    out.push_back(choice<Face>(
        key + ".color_material.face", "glColorMaterial(face, mode)",
        "Which side's material tracks the colour.", kFaceNames,
        [=](const Scene& s) { return s.objects[object].colorMaterial.face; },
        [=](Scene& s, Face f) { s.objects[object].colorMaterial.face = f; }));
    out.push_back(choice<ColorMaterialMode>(
        key + ".color_material.mode", "glColorMaterial(face, mode)",
        "Which material colour(s) the current colour replaces.", kColorMaterialModeNames,
        [=](const Scene& s) { return s.objects[object].colorMaterial.mode; },
        [=](Scene& s, ColorMaterialMode m) { s.objects[object].colorMaterial.mode = m; }));
    out.push_back(color(
        key + ".color", "glColor4fv(v)", "The current colour: read only under colour material.",
        [=](const Scene& s) { return s.objects[object].color; },
        [=](Scene& s, const glm::vec4& c) {
          for (int k = 0; k < 4; ++k) {
            if (!std::isfinite(c[k])) {
              throw ParameterError("glColor", "non-finite", "finite numbers");
            }
          }
          s.objects[object].color = c;
        }));
  }
  return out;
}

const Param* findParam(std::span<const Param> params, std::string_view path) {
  for (const Param& p : params) {
    if (p.path == path) return &p;
  }
  return nullptr;
}

namespace {

float parseNumber(const Param& param, const std::string& token) {
  float v = 0.0f;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw std::invalid_argument(
        fmt::format("{}: \"{}\" is not a finite number", param.path, token));
  }
  return v;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i ? ", " : "") + ("\"" + names[i] + "\"");
  }
  return out;
}

}  // namespace

void setFromTokens(Scene& scene, const Param& param, std::span<const std::string> tokens) {
  std::vector<float> v;
  switch (param.kind) {
    case ParamKind::Color:
      if (tokens.size() != 3 && tokens.size() != 4) {
        throw std::invalid_argument(fmt::format("{}: expected 3 or 4 numbers r g b [a], got {}",
                                                param.path, tokens.size()));
      }
      for (const std::string& t : tokens) v.push_back(parseNumber(param, t));
      if (v.size() == 3) v.push_back(1.0f);
      break;
    case ParamKind::Vector:
      if (tokens.size() != static_cast<std::size_t>(param.size)) {
        throw std::invalid_argument(
            fmt::format("{}: expected {} numbers, got {}", param.path, param.size, tokens.size()));
      }
      for (const std::string& t : tokens) v.push_back(parseNumber(param, t));
      break;
    case ParamKind::Scalar: {
      if (tokens.size() != 1) {
        throw std::invalid_argument(
            fmt::format("{}: expected one number, got {}", param.path, tokens.size()));
      }
      const float x = parseNumber(param, tokens[0]);
      if (x < param.min || x > param.max) {
        throw std::invalid_argument(
            fmt::format("{}: {} is outside [{}, {}]", param.path, x, param.min, param.max));
      }
      v.push_back(x);
      break;
    }
    case ParamKind::Toggle: {
      if (tokens.size() != 1) {
        throw std::invalid_argument(
            fmt::format("{}: expected on or off, got {} values", param.path, tokens.size()));
      }
      const std::string& t = tokens[0];
      if (t == "on" || t == "true" || t == "1") {
        v.push_back(1.0f);
      } else if (t == "off" || t == "false" || t == "0") {
        v.push_back(0.0f);
      } else {
        throw std::invalid_argument(
            fmt::format("{}: expected on/off (true/false, 1/0), got \"{}\"", param.path, t));
      }
      break;
    }
    case ParamKind::Choice: {
      if (tokens.size() != 1) {
        throw std::invalid_argument(fmt::format("{}: expected one of {}, got {} values", param.path,
                                                joined(param.choices), tokens.size()));
      }
      const auto it = std::find(param.choices.begin(), param.choices.end(), tokens[0]);
      if (it == param.choices.end()) {
        throw std::invalid_argument(fmt::format("{}: \"{}\" is not one of {}", param.path,
                                                tokens[0], joined(param.choices)));
      }
      v.push_back(static_cast<float>(it - param.choices.begin()));
      break;
    }
  }
  try {
    param.set(scene, v);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", param.path, e.what()));
  }
}

std::string formatValue(const Scene& scene, const Param& param) {
  const std::vector<float> v = param.get(scene);
  switch (param.kind) {
    case ParamKind::Toggle:
      return v[0] != 0.0f ? "on" : "off";
    case ParamKind::Choice:
      return param.choices[static_cast<std::size_t>(v[0])];
    default: {
      std::string out;
      for (std::size_t i = 0; i < v.size(); ++i) out += fmt::format("{}{}", i ? " " : "", v[i]);
      return out;
    }
  }
}

}  // namespace lightlab::studio
