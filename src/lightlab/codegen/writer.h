// The codegen module's private writer: C text for the lighting calls of a scene (light setup,
// the view with each light's position where its placement stands, materials), shared by
// lightingCalls (codegen.cpp) and cProgram (program.cpp), with the small text helpers both use.
// Private to codegen/ (not installed).
#pragma once

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>
#include "lightlab/fixed/names.h"
#include "lightlab/geometry/normals.h"

#include "lightlab/codegen/codegen.h"

namespace lightlab::codegen::detail {

// GL_MAX_LIGHTS is at least 8 (GL 2.1 table 6.42), and Mesa's is 8.
constexpr std::size_t kMaxGlLights = 8;

// A float as a C double argument (gluLookAt, gluPerspective): its shortest decimal, which GLU
// rounds back to the same float where it stores floats.
inline std::string cDouble(float value) {
  std::string s = cFloat(value);
  s.pop_back();  // the f suffix
  return s;
}

inline std::string vecText(const float* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + cFloat(v[i]);
  return s;
}

inline std::string_view faceName(Face f) {
  return glNameOf(kFaceNames, f);
}

inline std::string_view colorMaterialModeName(ColorMaterialMode m) {
  return glNameOf(kColorMaterialModeNames, m);
}

inline std::string_view depthFuncName(DepthFunc f) {
  return glNameOf(kDepthFuncNames, f);
}

// A C identifier from an object's name ("diffuse sphere" → "diffuse_sphere"), unique in `used`.
inline std::string identifier(const std::string& name, std::size_t index,
                              std::set<std::string>& used) {
  std::string id;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    id += ok ? c : '_';
  }
  while (!id.empty() && id.back() == '_') id.pop_back();
  if (id.empty() || (id[0] >= '0' && id[0] <= '9') || id.size() > 40) {
    id = fmt::format("object{}", index);
  }
  std::string unique = id;
  for (int k = 2; used.count(unique) != 0; ++k) unique = fmt::format("{}_{}", id, k);
  used.insert(unique);
  return unique;
}

// The text of a C comment: "*/" inside it would end it early.
inline std::string commentSafe(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '/' && !out.empty() && out.back() == '*') out += ' ';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

inline bool isIdentity(const glm::mat4& m) {
  return m == glm::mat4(1.0f);
}

// Translation and a diagonal scale only: glTranslatef + glScalef multiply the modelview to
// exactly the product V·W the renderer forms (each column is scaled or summed in the same order).
inline bool isTranslateScale(const glm::mat4& m) {
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (r != c && m[c][r] != 0.0f) return false;
    }
  }
  return m[3][3] == 1.0f;
}

// Where a light's GL_POSITION / GL_SPOT_DIRECTION calls stand, with the values in that space.
struct ResolvedPlacement {
  LightSpace space = LightSpace::Eye;
  glm::vec4 position{0.0f};
  glm::vec3 spotDirection{0.0f};
  std::size_t object = 0;
  bool given = false;  ///< from Scene::lightPlacements (not eye space by default)
};

inline glm::mat4 worldFromPlacementObject(const Object& o) {
  return o.modelFrame.value_or(o.worldFromObject);
}

inline ResolvedPlacement resolvePlacement(const Scene& scene, std::size_t i) {
  const Light& l = scene.lighting.lights[i];
  ResolvedPlacement r;
  r.position = l.position();
  r.spotDirection = l.spotDirection();
  if (i >= scene.lightPlacements.size()) return r;
  const LightPlacement& p = scene.lightPlacements[i];
  const glm::mat4 eyeFromSpace = eyeFromLightPlacement(scene, i);  // throws for a bad object
  // A value never given is OpenGL's eye-space default: written in the space, it is carried back.
  const glm::mat4 spaceFromEye = glm::inverse(eyeFromSpace);
  if (!p.positionGiven) r.position = spaceFromEye * l.position();
  if (!p.spotDirectionGiven) r.spotDirection = glm::mat3(spaceFromEye) * l.spotDirection();
  r.space = p.space;
  r.object = p.object;
  r.given = true;
  return r;
}

inline bool lookAtGivesView(const Camera& c) {
  return c.lookAt && glm::lookAt(c.lookAt->eye, c.lookAt->center, c.lookAt->up) == c.viewFromWorld;
}

// A material as GL tracks it while the program runs: nullopt = not known (colour material
// wrote the last vertex colour into it).
struct TrackedMaterial {
  std::optional<glm::vec4> ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
  std::optional<glm::vec4> diffuse = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  std::optional<glm::vec4> specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  std::optional<glm::vec4> emission = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  std::optional<float> shininess = 0.0f;
};

// Collects C text: `decls` the static const arrays (file or block scope), `code` the statements.
class Writer {
 public:
  Writer(const Scene& scene, const CallOptions& options, std::vector<std::string> objectIds,
         std::string indent)
      : scene_(scene),
        options_(options),
        objectIds_(std::move(objectIds)),
        indent_(std::move(indent)) {}

  std::string decls;
  std::string code;

  void line(std::string_view s) {
    if (s.empty()) {
      code += '\n';
    } else {
      code += indent_;
      code += s;
      code += '\n';
    }
  }

  void blank() {
    if (!code.empty() && code.size() >= 2 && code.substr(code.size() - 2) != "\n\n") code += '\n';
  }

  // `static const GLfloat name[] = {…};`, returning name; declared once when the same name
  // comes with the same values again (an object's matrix for its light and for its drawing).
  std::string floatArray(const std::string& name, const float* v, int n) {
    const std::string values = vecText(v, n);
    std::string unique = name;
    for (int k = 2; arrays_.count(unique) != 0; ++k) {
      if (arrays_[unique] == values) return unique;
      unique = fmt::format("{}_{}", name, k);
    }
    arrays_[unique] = values;
    decls += fmt::format("static const GLfloat {}[] = {{{}}};\n", unique, values);
    return unique;
  }

  // glShadeModel, glLightModel*, glEnable(GL_LIGHTING), every enabled light's parameters.
  void lightSetup() {
    const Scene& s = scene_;
    const bool all = options_.allParameters;
    if (s.shading == Shading::Phong) {
      line("/* Phong shading is not OpenGL 1.x: per-vertex (Gouraud) lighting instead. */");
    }
    if (s.variant == LightingVariant::Textbook) {
      line("/* OpenGL lights with the half vector and unclamped attenuation (GL 2.1 2.14.1), not");
      line("   the lecture's textbook (R.V)^s and min(1/(c1 + c2 d + c3 d^2), 1). */");
    }
    if (s.shading == Shading::Flat) {
      line("glShadeModel(GL_FLAT); /* each triangle takes its last vertex's colour */");
    } else if (all) {
      line("glShadeModel(GL_SMOOTH);");
    }
    const LightModel& lm = s.lighting.model;
    const LightModel defaults;
    if (all || lm.ambient() != defaults.ambient()) {
      line(fmt::format("glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {});",
                       floatArray("light_model_ambient", &lm.ambient()[0], 4)));
    }
    if (all || lm.localViewer) {
      line(fmt::format("glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, {});",
                       lm.localViewer ? "GL_TRUE" : "GL_FALSE"));
    }
    if (all || lm.twoSide) {
      line(fmt::format("glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, {});",
                       lm.twoSide ? "GL_TRUE" : "GL_FALSE"));
    }
    if (all || lm.colorControl != defaults.colorControl) {
      line(fmt::format("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, {});",
                       lm.colorControl == ColorControl::SingleColor
                           ? "GL_SINGLE_COLOR"
                           : "GL_SEPARATE_SPECULAR_COLOR"));
    }
    line("glEnable(GL_LIGHTING);");
    for (std::size_t i = 0; i < s.lighting.lights.size() && i < kMaxGlLights; ++i) {
      const Light& l = s.lighting.lights[i];
      if (!l.enabled()) continue;
      const Light d = Light::makeDefault(int(i));
      blank();
      const std::string id = fmt::format("GL_LIGHT{}", i);
      auto color = [&](const char* pname, const char* suffix, const glm::vec4& v,
                       const glm::vec4& def) {
        if (!all && v == def) return;
        line(fmt::format("glLightfv({}, {}, {});", id, pname,
                         floatArray(fmt::format("light{}_{}", i, suffix), &v[0], 4)));
      };
      color("GL_AMBIENT", "ambient", l.ambient(), d.ambient());
      color("GL_DIFFUSE", "diffuse", l.diffuse(), d.diffuse());
      color("GL_SPECULAR", "specular", l.specular(), d.specular());
      auto scalar = [&](const char* pname, float v, float def) {
        if (all || v != def) line(fmt::format("glLightf({}, {}, {});", id, pname, cFloat(v)));
      };
      scalar("GL_SPOT_CUTOFF", l.spotCutoff(), d.spotCutoff());
      scalar("GL_SPOT_EXPONENT", l.spotExponent(), d.spotExponent());
      scalar("GL_CONSTANT_ATTENUATION", l.constantAttenuation(), d.constantAttenuation());
      scalar("GL_LINEAR_ATTENUATION", l.linearAttenuation(), d.linearAttenuation());
      scalar("GL_QUADRATIC_ATTENUATION", l.quadraticAttenuation(), d.quadraticAttenuation());
      line(fmt::format("glEnable({});", id));
    }
  }

  // The model transform of an object, as glTranslatef/glScalef where that is exact, else
  // glMultMatrixf. Nothing for the identity.
  void modelTransform(const glm::mat4& worldFromObject, const std::string& name) {
    if (isIdentity(worldFromObject)) return;
    if (isTranslateScale(worldFromObject)) {
      const glm::vec4& t = worldFromObject[3];
      if (t.x != 0.0f || t.y != 0.0f || t.z != 0.0f) {
        line(fmt::format("glTranslatef({});", vecText(&t[0], 3)));
      }
      const glm::vec3 k(worldFromObject[0][0], worldFromObject[1][1], worldFromObject[2][2]);
      if (k != glm::vec3(1.0f)) line(fmt::format("glScalef({});", vecText(&k[0], 3)));
      return;
    }
    line(fmt::format("glMultMatrixf({}); /* column-major */",
                     floatArray(name + "_worldFromObject", &worldFromObject[0][0], 16)));
  }

  // glMatrixMode(GL_MODELVIEW) … the view transform with each light's GL_POSITION and
  // GL_SPOT_DIRECTION where its placement stands: eye-space lights before the view, world-space
  // ones after it, object-space ones after their object's model transform.
  void viewAndLightPositions() {
    placements_.clear();
    for (std::size_t i = 0; i < scene_.lighting.lights.size() && i < kMaxGlLights; ++i) {
      placements_.push_back(resolvePlacement(scene_, i));
    }
    line("glMatrixMode(GL_MODELVIEW);");
    line("glLoadIdentity();");
    eyeLightPositions();
    viewTransform();
    worldLightPositions();
    objectLightPositions();
  }

  // glMaterialfv / glColorMaterial for object `oi`, given the state the earlier objects left.
  void materialCalls(std::size_t oi, const std::string& name) {
    const Object& o = scene_.objects[oi];
    const ColorMaterial& cm = o.colorMaterial;
    const bool sameColorMaterial = cm.face == colorMaterial_.face && cm.mode == colorMaterial_.mode;
    if (colorMaterial_.enabled && (!cm.enabled || !sameColorMaterial)) {
      line("glDisable(GL_COLOR_MATERIAL);");
      colorMaterial_.enabled = false;
    }
    materialParam(
        o, name, "GL_AMBIENT", "ambient", [](const Material& m) { return m.ambient(); },
        [](TrackedMaterial & t) -> auto& { return t.ambient; });
    materialParam(
        o, name, "GL_DIFFUSE", "diffuse", [](const Material& m) { return m.diffuse(); },
        [](TrackedMaterial & t) -> auto& { return t.diffuse; });
    materialParam(
        o, name, "GL_SPECULAR", "specular", [](const Material& m) { return m.specular(); },
        [](TrackedMaterial & t) -> auto& { return t.specular; });
    materialParam(
        o, name, "GL_EMISSION", "emission", [](const Material& m) { return m.emission(); },
        [](TrackedMaterial & t) -> auto& { return t.emission; });
    materialParam(
        o, name, "GL_SHININESS", "shininess", [](const Material& m) { return m.shininess(); },
        [](TrackedMaterial & t) -> auto& { return t.shininess; });
    if (cm.enabled) colorMaterialCalls(o, sameColorMaterial);
  }

 private:
  // Light i's GL_POSITION and GL_SPOT_DIRECTION calls, in its placement's space; nothing for
  // values GL's defaults already give.
  void positionCalls(std::size_t i) {
    const bool all = options_.allParameters;
    const Light& l = scene_.lighting.lights[i];
    const ResolvedPlacement& p = placements_[i];
    const Light d = Light::makeDefault(int(i));
    const bool eyeDefault = p.space == LightSpace::Eye;
    if (all || !eyeDefault || p.position != d.position()) {
      line(fmt::format("glLightfv(GL_LIGHT{}, GL_POSITION, {});{}", i,
                       floatArray(fmt::format("light{}_position", i), &p.position[0], 4),
                       p.position.w == 0.0f ? " /* w = 0: a direction */" : ""));
    }
    if (all || (l.isSpot() && (!eyeDefault || p.spotDirection != d.spotDirection()))) {
      line(fmt::format(
          "glLightfv(GL_LIGHT{}, GL_SPOT_DIRECTION, {});", i,
          floatArray(fmt::format("light{}_spot_direction", i), &p.spotDirection[0], 3)));
    }
  }

  // The enabled lights placed in `space`, in GL_LIGHTi order.
  std::vector<std::size_t> enabledIn(LightSpace space) const {
    std::vector<std::size_t> v;
    for (std::size_t i = 0; i < placements_.size(); ++i) {
      if (scene_.lighting.lights[i].enabled() && placements_[i].space == space) v.push_back(i);
    }
    return v;
  }

  // Eye-space lights, under the identity modelview, each with a comment saying why.
  void eyeLightPositions() {
    for (const std::size_t i : enabledIn(LightSpace::Eye)) {
      const std::size_t at = code.size();
      positionCalls(i);
      if (code.size() == at) continue;
      const ResolvedPlacement& p = placements_[i];
      const std::string why =
          p.given ? "eye space: set before the view transform, it moves with the camera"
                  : "eye space, as stored";
      code.insert(at, indent_ + fmt::format("/* GL_LIGHT{}: {} */\n", i, why));
    }
    for (const std::size_t i : enabledIn(LightSpace::Eye)) {
      if (placements_[i].given && !options_.allParameters &&
          placements_[i].position == Light::makeDefault(int(i)).position()) {
        line(
            fmt::format("/* GL_LIGHT{}: eye space at its default (0, 0, 1, 0): a light from the "
                        "viewer, moving with the camera */",
                        i));
      }
    }
  }

  // gluLookAt where it gives the camera's view (and GLU is wanted), else glMultMatrixf.
  void viewTransform() {
    const Camera& cam = scene_.camera;
    std::string gluCall;
    if (cam.lookAt) {
      const Camera::LookAt& la = *cam.lookAt;
      gluCall = fmt::format("gluLookAt({}, {}, {}, {}, {}, {}, {}, {}, {})", cDouble(la.eye.x),
                            cDouble(la.eye.y), cDouble(la.eye.z), cDouble(la.center.x),
                            cDouble(la.center.y), cDouble(la.center.z), cDouble(la.up.x),
                            cDouble(la.up.y), cDouble(la.up.z));
    }
    if (lookAtGivesView(cam) && options_.glu) {
      line(gluCall + ";");
    } else if (isIdentity(cam.viewFromWorld)) {
      line("/* the view transform is the identity: world space is eye space */");
    } else {
      line(fmt::format(
          "glMultMatrixf({}); /* {} */", floatArray("viewFromWorld", &cam.viewFromWorld[0][0], 16),
          lookAtGivesView(cam) ? "= " + gluCall + ", as the renderer computes it"
                               : std::string("the camera's view matrix, column-major")));
    }
  }

  // World-space lights, after the view transform.
  void worldLightPositions() {
    const std::vector<std::size_t> world = enabledIn(LightSpace::World);
    if (world.empty()) return;
    std::string names;
    for (const std::size_t i : world)
      names += fmt::format("{}GL_LIGHT{}", names.empty() ? "" : ", ", i);
    line(fmt::format("/* {}: world space: set after the view transform, {} in the scene */", names,
                     world.size() == 1 ? "it stays" : "they stay"));
    for (const std::size_t i : world) positionCalls(i);
  }

  // Object-space lights, each after its object's model transform.
  void objectLightPositions() {
    for (const std::size_t i : enabledIn(LightSpace::Object)) {
      const std::size_t oi = placements_[i].object;
      const Object& o = scene_.objects[oi];
      line(fmt::format(
          "/* GL_LIGHT{}: object space of {}: set after its model transform, it rides "
          "with it.",
          i, o.name.empty() ? fmt::format("object {}", oi) : '"' + commentSafe(o.name) + '"'));
      line("   Set before anything is drawn: a vertex is lit with the position then in force. */");
      line("glPushMatrix();");
      modelTransform(worldFromPlacementObject(o),
                     o.modelFrame ? objectIds_[oi] + "_model" : objectIds_[oi]);
      positionCalls(i);
      line("glPopMatrix();");
    }
  }

  // One material parameter of object o, for the faces where it differs from what GL holds.
  template <typename Get, typename Tracked>
  void materialParam(const Object& o, const std::string& name, const char* pname,
                     const char* suffix, Get get, Tracked tracked) {
    const bool all = options_.allParameters;
    const bool twoSide = scene_.lighting.model.twoSide;
    const auto fv = get(o.front);
    const auto bv = get(o.back);
    auto& fcur = tracked(front_);
    auto& bcur = tracked(back_);
    bool needFront = all || !fcur || *fcur != fv;
    // Without two-sided lighting the back material is never read: it is set only where the
    // scene gives both faces the same value (the scene file's "material", GL_FRONT_AND_BACK).
    bool needBack = twoSide && (all || !bcur || *bcur != bv);
    if (!twoSide && needFront && fv == bv) needBack = true;
    auto emit = [&](const char* face, const std::string& arrayName, const auto& v) {
      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, float>) {
        line(fmt::format("glMaterialf({}, {}, {});", face, pname, cFloat(v)));
      } else {
        line(
            fmt::format("glMaterialfv({}, {}, {});", face, pname, floatArray(arrayName, &v[0], 4)));
      }
    };
    if (needFront && needBack && fv == bv) {
      emit("GL_FRONT_AND_BACK", fmt::format("{}_{}", name, suffix), fv);
      fcur = fv;
      bcur = bv;
      return;
    }
    if (needFront) {
      emit("GL_FRONT", fmt::format("{}_front_{}", name, suffix), fv);
      fcur = fv;
    }
    if (needBack) {
      emit("GL_BACK", fmt::format("{}_back_{}", name, suffix), bv);
      bcur = bv;
    }
  }

  // glColorMaterial and its enable for object o, whose colour material is enabled; the current
  // colour it takes when the mesh has none.
  void colorMaterialCalls(const Object& o, bool sameColorMaterial) {
    const ColorMaterial& cm = o.colorMaterial;
    if (options_.allParameters || !sameColorMaterial) {
      line(fmt::format("glColorMaterial({}, {});", faceName(cm.face),
                       colorMaterialModeName(cm.mode)));
    }
    if (!colorMaterial_.enabled) line("glEnable(GL_COLOR_MATERIAL);");
    if (o.mesh && o.mesh->colors.empty()) {
      line(fmt::format("glColor4f({}); /* glColorMaterial takes the current colour */",
                       vecText(&o.color[0], 4)));
    } else {
      line("/* the per-vertex colours (glColorPointer) feed glColorMaterial */");
    }
    colorMaterial_ = cm;
    // Drawing writes the vertex colours into the tracked parameters: unknown afterwards.
    for (TrackedMaterial* t : {&front_, &back_}) {
      const bool side = (t == &front_) ? cm.face != Face::Back : cm.face != Face::Front;
      if (!side) continue;
      switch (cm.mode) {
        case ColorMaterialMode::Emission:
          t->emission.reset();
          break;
        case ColorMaterialMode::Ambient:
          t->ambient.reset();
          break;
        case ColorMaterialMode::Diffuse:
          t->diffuse.reset();
          break;
        case ColorMaterialMode::Specular:
          t->specular.reset();
          break;
        case ColorMaterialMode::AmbientAndDiffuse:
          t->ambient.reset();
          t->diffuse.reset();
          break;
      }
    }
  }

  const Scene& scene_;
  const CallOptions& options_;
  std::vector<std::string> objectIds_;
  std::string indent_;
  std::map<std::string, std::string> arrays_;  // declared name → its values
  TrackedMaterial front_;
  TrackedMaterial back_;
  ColorMaterial colorMaterial_;  // GL's default: disabled, GL_FRONT_AND_BACK, AMBIENT_AND_DIFFUSE
  std::vector<ResolvedPlacement> placements_;  // GL_LIGHT0..7's, for viewAndLightPositions
};

inline std::string objectLabel(const Object& o, std::size_t oi) {
  return o.name.empty() ? fmt::format("object {}", oi)
                        : fmt::format("object {} \"{}\"", oi, commentSafe(o.name));
}

inline std::vector<std::string> objectIdentifiers(const Scene& s) {
  std::set<std::string> used = {"light_model",   "light_model_ambient",
                                "viewFromWorld", "textures",
                                "pixels",        "main",
                                "draw",          "width",
                                "height"};
  for (std::size_t i = 0; i < kMaxGlLights; ++i) used.insert(fmt::format("light{}", i));
  std::vector<std::string> ids;
  for (std::size_t oi = 0; oi < s.objects.size(); ++oi) {
    ids.push_back(identifier(s.objects[oi].name, oi, used));
  }
  return ids;
}

}  // namespace lightlab::codegen::detail
