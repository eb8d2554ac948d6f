#include "lightlab/codegen/codegen.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/geometry/normals.h"

namespace lightlab::codegen {
namespace {

// GL_MAX_LIGHTS is at least 8 (GL 2.1 table 6.42), and Mesa's is 8.
constexpr std::size_t kMaxGlLights = 8;

// A float as a C double argument (gluLookAt, gluPerspective): its shortest decimal, which GLU
// rounds back to the same float where it stores floats.
std::string cDouble(float value) {
  std::string s = cFloat(value);
  s.pop_back();  // the f suffix
  return s;
}

std::string vecText(const float* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + cFloat(v[i]);
  return s;
}

std::string_view faceName(Face f) {
  return glNameOf(kFaceNames, f);
}

std::string_view colorMaterialModeName(ColorMaterialMode m) {
  return glNameOf(kColorMaterialModeNames, m);
}

std::string_view depthFuncName(DepthFunc f) {
  return glNameOf(kDepthFuncNames, f);
}

// A C identifier from an object's name ("diffuse sphere" → "diffuse_sphere"), unique in `used`.
std::string identifier(const std::string& name, std::size_t index, std::set<std::string>& used) {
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
std::string commentSafe(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '/' && !out.empty() && out.back() == '*') out += ' ';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

bool isIdentity(const glm::mat4& m) {
  return m == glm::mat4(1.0f);
}

// Translation and a diagonal scale only: glTranslatef + glScalef multiply the modelview to
// exactly the product V·W the renderer forms (each column is scaled or summed in the same order).
bool isTranslateScale(const glm::mat4& m) {
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (r != c && m[c][r] != 0.0f) return false;
    }
  }
  return m[3][3] == 1.0f;
}

// glLightfv's GL_POSITION must match what the scene stores, or the placement is stale.
bool close(const glm::vec4& a, const glm::vec4& b) {
  for (int k = 0; k < 4; ++k) {
    if (std::abs(a[k] - b[k]) > 1e-5f * std::max(1.0f, std::abs(b[k]))) return false;
  }
  return true;
}

// Where a light's GL_POSITION / GL_SPOT_DIRECTION calls stand, with the values in that space.
struct ResolvedPlacement {
  LightSpace space = LightSpace::Eye;
  glm::vec4 position{0.0f};
  glm::vec3 spotDirection{0.0f};
  std::size_t object = 0;
  bool given = false;  ///< from Scene::lightPlacements (not eye space by default)
  bool stale = false;  ///< a placement that no longer gives the stored light: eye space instead
};

glm::mat4 worldFromPlacementObject(const Object& o) {
  return o.source.model.empty() ? o.worldFromObject : o.source.worldFromModel;
}

ResolvedPlacement resolvePlacement(const Scene& scene, std::size_t i) {
  const Light& l = scene.lighting.lights[i];
  ResolvedPlacement r;
  r.position = l.position();
  r.spotDirection = l.spotDirection();
  if (i >= scene.lightPlacements.size()) return r;
  const LightPlacement& p = scene.lightPlacements[i];
  const glm::mat4 eyeFromSpace = eyeFromLightPlacement(scene, i);  // throws for a bad object
  Light placed = l;
  placed.setPosition(p.position, eyeFromSpace);
  placed.setSpotDirection(p.spotDirection, eyeFromSpace);
  if (!close(placed.position(), l.position()) ||
      !close(glm::vec4(placed.spotDirection(), 0.0f), glm::vec4(l.spotDirection(), 0.0f))) {
    r.stale = true;
    return r;
  }
  r.space = p.space;
  r.position = p.position;
  r.spotDirection = p.spotDirection;
  r.object = p.object;
  r.given = true;
  return r;
}

bool lookAtGivesView(const Camera& c) {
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
          p.stale   ? "its placement is out of date: eye space, as stored"
          : p.given ? "eye space: set before the view transform, it moves with the camera"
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
                     o.source.model.empty() ? objectIds_[oi] : objectIds_[oi] + "_model");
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

std::string objectLabel(const Object& o, std::size_t oi) {
  return o.name.empty() ? fmt::format("object {}", oi)
                        : fmt::format("object {} \"{}\"", oi, commentSafe(o.name));
}

std::vector<std::string> objectIdentifiers(const Scene& s) {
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

void checkMesh(const Object& o, std::size_t oi) {
  if (!o.mesh) throw std::invalid_argument(fmt::format("cProgram: {} has no mesh", oi));
  const Mesh& m = *o.mesh;
  const std::size_t n = m.positions.size();
  auto bad = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("cProgram: {}: {}", objectLabel(o, oi), what));
  };
  if (m.normals.size() != n) bad(fmt::format("{} normals for {} positions", m.normals.size(), n));
  if (!m.colors.empty() && m.colors.size() != n) bad("colours do not match positions");
  if (!m.texcoords.empty() && m.texcoords.size() != n) bad("texcoords do not match positions");
  if (m.indices.size() % 3 != 0) bad("index count is not a multiple of 3");
  for (const std::uint32_t i : m.indices) {
    if (i >= n) bad(fmt::format("index {} out of range ({} positions)", i, n));
  }
  for (const glm::vec3& p : m.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      bad("non-finite position");
  }
}

// One array of n floats per item, `per` items per line.
template <typename Get>
void appendFloats(std::string& out, const std::string& name, std::size_t count, int n, Get get) {
  out += fmt::format("static const GLfloat {}[{}] = {{\n", name, count * std::size_t(n));
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec4 v = get(i);
    out += "  ";
    for (int k = 0; k < n; ++k) out += cFloat(v[k]) + ",";
    out += '\n';
  }
  out += "};\n";
}

// The comment that says what the program is and how to build it, the includes, the size.
std::string programHeader(const Scene& s, const CallOptions& calls) {
  std::string out;
  out +=
      "/* Generated by lightlab (lightlab code): the scene drawn with OpenGL 1.x calls through\n";
  out += " * OSMesa, the picture written to the PNG file named by argv[1].\n";
  out += fmt::format(" * Build: cc -std=c99 prog.c $(pkg-config --cflags --libs {}) -lm\n",
                     calls.glu ? "osmesa glu" : "osmesa");
  out += " * Run:   ./a.out picture.png\n";
  const std::vector<std::string> notes = substitutions(s);
  if (!notes.empty()) {
    out += " *\n * Not OpenGL 1.x, drawn differently from the studio:\n";
    for (const std::string& n : notes) out += " * - " + commentSafe(n) + "\n";
  }
  out += " */\n";
  out += "#include <stdio.h>\n#include <stdlib.h>\n\n#include <GL/gl.h>\n";
  if (calls.glu) out += "#include <GL/glu.h>\n";
  out += "#include <GL/osmesa.h>\n\n";
  out += "#define STB_IMAGE_WRITE_IMPLEMENTATION\n#include <stb/stb_image_write.h>\n\n";
  out += fmt::format("#define WIDTH {}\n#define HEIGHT {}\n\n", s.width, s.height);
  return out;
}

// Interpolated shading's vertex arrays: each corner carries its triangle's face normal (as the
// renderer computes it), so the triangles are drawn unshared with glDrawArrays.
std::string cornerArrays(const Object& o, const std::string& id) {
  const Mesh& m = *o.mesh;
  std::string meshes;
  const std::size_t corners = m.indices.size();
  std::vector<glm::vec3> faceNormals(corners / 3);
  for (std::size_t t = 0; t < faceNormals.size(); ++t) faceNormals[t] = faceNormal(m, t);
  appendFloats(meshes, id + "_positions", corners, 3,
               [&](std::size_t c) { return glm::vec4(m.positions[m.indices[c]], 0.0f); });
  appendFloats(meshes, id + "_normals", corners, 3,
               [&](std::size_t c) { return glm::vec4(faceNormals[c / 3], 0.0f); });
  if (!m.colors.empty()) {
    appendFloats(meshes, id + "_colors", corners, 4,
                 [&](std::size_t c) { return m.colors[m.indices[c]]; });
  }
  if (o.texture && !m.texcoords.empty()) {
    appendFloats(meshes, id + "_texcoords", corners, 2,
                 [&](std::size_t c) { return glm::vec4(m.texcoords[m.indices[c]], 0.0f, 0.0f); });
  }
  return meshes;
}

// The vertex arrays and the index array glDrawElements reads.
std::string indexedArrays(const Object& o, const std::string& id) {
  const Mesh& m = *o.mesh;
  std::string meshes;
  const std::size_t n = m.positions.size();
  appendFloats(meshes, id + "_positions", n, 3,
               [&](std::size_t i) { return glm::vec4(m.positions[i], 0.0f); });
  appendFloats(meshes, id + "_normals", n, 3,
               [&](std::size_t i) { return glm::vec4(m.normals[i], 0.0f); });
  if (!m.colors.empty()) {
    appendFloats(meshes, id + "_colors", n, 4, [&](std::size_t i) { return m.colors[i]; });
  }
  if (o.texture && !m.texcoords.empty()) {
    appendFloats(meshes, id + "_texcoords", n, 2,
                 [&](std::size_t i) { return glm::vec4(m.texcoords[i], 0.0f, 0.0f); });
  }
  meshes += fmt::format("static const GLuint {}_indices[{}] = {{\n", id, m.indices.size());
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    meshes += fmt::format("  {},{},{},\n", m.indices[t], m.indices[t + 1], m.indices[t + 2]);
  }
  meshes += "};\n";
  return meshes;
}

// The texels glTexImage2D reads, 8 per line.
std::string texelArray(const Texture& t, const std::string& id) {
  std::string out = fmt::format(
      "/* {}x{} RGBA texels, bottom row first (glTexImage2D's order) */\n"
      "static const GLubyte {}_texels[{}] = {{\n",
      t.width, t.height, id, t.texels.size() * 4);
  for (std::size_t i = 0; i < t.texels.size(); ++i) {
    const glm::u8vec4 c = t.texels[i];
    out += fmt::format("{}{},{},{},{},{}", i % 8 == 0 ? "  " : "", c.r, c.g, c.b, c.a,
                       i % 8 == 7 || i + 1 == t.texels.size() ? "\n" : "");
  }
  out += "};\n";
  return out;
}

// One object's static arrays: its mesh as vertex arrays and its texture's texels.
std::string objectArrays(const Object& o, std::size_t oi, const std::string& id, Shading shading) {
  const Mesh& m = *o.mesh;
  std::string out =
      fmt::format("/* {}: {} triangles */\n", objectLabel(o, oi), m.indices.size() / 3);
  if (m.indices.empty()) return out;  // C has no empty arrays, and there is nothing to draw
  out += shading == Shading::Interpolated ? cornerArrays(o, id) : indexedArrays(o, id);
  if (o.texture) out += texelArray(*o.texture, id);
  return out + '\n';
}

// Viewport, clear and projection.
void frameCalls(Writer& w, const Scene& s, const CallOptions& calls) {
  w.line("glViewport(0, 0, WIDTH, HEIGHT);");
  w.line(fmt::format("glClearColor({});", vecText(&s.clearColor[0], 4)));
  if (calls.allParameters || s.raster.clearDepth != 1.0f) {
    w.line(fmt::format("glClearDepth({});", cDouble(s.raster.clearDepth)));
  }
  w.line("glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);");
  w.blank();
  w.line("glMatrixMode(GL_PROJECTION);");
  w.line("glLoadIdentity();");
  const Camera& cam = s.camera;
  const float aspect = float(s.width) / float(s.height);
  if (cam.projection == Projection::Orthographic) {
    const float h = cam.orthoHalfHeight, wd = cam.orthoHalfHeight * aspect;
    w.line(fmt::format("glOrtho({}, {}, {}, {}, {}, {});", cDouble(-wd), cDouble(wd), cDouble(-h),
                       cDouble(h), cDouble(cam.nearPlane), cDouble(cam.farPlane)));
    return;
  }
  const std::string glu =
      fmt::format("gluPerspective({}, (double)WIDTH / HEIGHT, {}, {})", cDouble(cam.fovyDegrees),
                  cDouble(cam.nearPlane), cDouble(cam.farPlane));
  if (calls.glu) {
    w.line(glu + ";");
  } else {
    const glm::mat4 clipFromView = cam.clipFromView(aspect);
    w.line(fmt::format("glLoadMatrixf({}); /* = {}, as the renderer computes it */",
                       w.floatArray("clipFromView", &clipFromView[0][0], 16), glu));
  }
}

// Depth test, culling and normal rescaling, each where it differs from GL's default.
void rasterCalls(Writer& w, const Scene& s, const CallOptions& calls) {
  if (s.raster.depthTest) w.line("glEnable(GL_DEPTH_TEST);");
  if (calls.allParameters || s.raster.depthFunc != DepthFunc::Less) {
    w.line(fmt::format("glDepthFunc({});", depthFuncName(s.raster.depthFunc)));
  }
  if (calls.allParameters || s.raster.depthNear != 0.0f || s.raster.depthFar != 1.0f) {
    w.line(fmt::format("glDepthRange({}, {});", cDouble(s.raster.depthNear),
                       cDouble(s.raster.depthFar)));
  }
  if (s.raster.cull != CullMode::None) {
    w.line("glEnable(GL_CULL_FACE);");
    const std::string_view face = glNameOf(kCullNames, s.raster.cull);
    if (calls.allParameters || s.raster.cull != CullMode::Back) {
      w.line(fmt::format("glCullFace({});", face));
    }
  }
  if (calls.allParameters || s.raster.frontFace != FrontFace::CounterClockwise) {
    w.line(fmt::format("glFrontFace({});", glNameOf(kFrontFaceNames, s.raster.frontFace)));
  }
  if (s.raster.normalize) w.line("glEnable(GL_NORMALIZE);");
  if (s.raster.rescaleNormal) w.line("glEnable(GL_RESCALE_NORMAL);");
}

// Whether the program makes a texture object for the object: it has a texture and triangles.
bool drawsTexture(const Object& o) {
  return o.texture != nullptr && !o.mesh->indices.empty();
}

// One texture object per textured object: its texels, filter and wrap modes.
void textureCalls(Writer& w, const Scene& s, const std::vector<std::string>& ids,
                  const CallOptions& calls) {
  if (std::none_of(s.objects.begin(), s.objects.end(), drawsTexture)) return;
  w.blank();
  for (std::size_t oi = 0; oi < s.objects.size(); ++oi) {
    const Object& o = s.objects[oi];
    if (!drawsTexture(o)) continue;
    const Texture& t = *o.texture;
    const std::string_view filter = glNameOf(kTextureFilterNames, t.filter);
    auto wrap = [](TextureWrap x) { return glNameOf(kTextureWrapNames, x); };
    w.line(fmt::format("glGenTextures(1, &{}_texture);", ids[oi]));
    w.line(fmt::format("glBindTexture(GL_TEXTURE_2D, {}_texture);", ids[oi]));
    w.line(
        fmt::format("glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, {}, {}, 0, GL_RGBA, "
                    "GL_UNSIGNED_BYTE, {}_texels);",
                    t.width, t.height, ids[oi]));
    w.line(
        fmt::format("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, {}); /* no "
                    "mipmaps */",
                    filter));
    w.line(fmt::format("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, {});", filter));
    if (calls.allParameters || t.wrapS != TextureWrap::Repeat) {
      w.line(fmt::format("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, {});", wrap(t.wrapS)));
    }
    if (calls.allParameters || t.wrapT != TextureWrap::Repeat) {
      w.line(fmt::format("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, {});", wrap(t.wrapT)));
    }
  }
}

// What the object draws with, changed from the previous object's: its texture binding and
// environment, and the arrays enabled (colours, texture coordinates).
struct DrawState {
  bool colorArray = false;
  bool texcoordArray = false;
  bool texturing = false;
};

// Object oi: its materials, texture and model transform, its arrays, the draw call.
void drawObject(Writer& w, const Scene& s, std::size_t oi, const std::string& id,
                DrawState& state) {
  const Object& o = s.objects[oi];
  const Mesh& m = *o.mesh;
  w.line(fmt::format("/* {} */", objectLabel(o, oi)));
  w.materialCalls(oi, id);
  if (o.texture) {
    w.line(fmt::format("glBindTexture(GL_TEXTURE_2D, {}_texture);", id));
    w.line(fmt::format("glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, {});",
                       glNameOf(kTexEnvNames, o.texEnv)));
    if (!state.texturing) w.line("glEnable(GL_TEXTURE_2D);");
    state.texturing = true;
  } else if (state.texturing) {
    w.line("glDisable(GL_TEXTURE_2D);");
    state.texturing = false;
  }
  const bool transformed = !isIdentity(o.worldFromObject);
  if (transformed) w.line("glPushMatrix();");
  w.modelTransform(o.worldFromObject, id);
  w.line(fmt::format("glVertexPointer(3, GL_FLOAT, 0, {}_positions);", id));
  w.line(fmt::format("glNormalPointer(GL_FLOAT, 0, {}_normals);", id));
  if (!m.colors.empty()) {
    if (!state.colorArray) w.line("glEnableClientState(GL_COLOR_ARRAY);");
    w.line(fmt::format("glColorPointer(4, GL_FLOAT, 0, {}_colors);", id));
    state.colorArray = true;
  } else if (state.colorArray) {
    w.line("glDisableClientState(GL_COLOR_ARRAY);");
    state.colorArray = false;
  }
  if (o.texture && !m.texcoords.empty()) {
    if (!state.texcoordArray) w.line("glEnableClientState(GL_TEXTURE_COORD_ARRAY);");
    w.line(fmt::format("glTexCoordPointer(2, GL_FLOAT, 0, {}_texcoords);", id));
    state.texcoordArray = true;
  } else {
    if (state.texcoordArray) w.line("glDisableClientState(GL_TEXTURE_COORD_ARRAY);");
    state.texcoordArray = false;
    if (o.texture) w.line("glTexCoord2f(0.0f, 0.0f);");
  }
  if (s.shading == Shading::Interpolated) {
    w.line(fmt::format("glDrawArrays(GL_TRIANGLES, 0, {});", m.indices.size()));
  } else {
    w.line(fmt::format("glDrawElements(GL_TRIANGLES, {}, GL_UNSIGNED_INT, {}_indices);",
                       m.indices.size(), id));
  }
  if (transformed) w.line("glPopMatrix();");
}

// The vertex and normal arrays every object uses, then each object in scene order.
void drawCalls(Writer& w, const Scene& s, const std::vector<std::string>& ids) {
  w.line("glEnableClientState(GL_VERTEX_ARRAY);");
  w.line("glEnableClientState(GL_NORMAL_ARRAY);");
  DrawState state;
  for (std::size_t oi = 0; oi < s.objects.size(); ++oi) {
    w.blank();
    if (s.objects[oi].mesh->indices.empty()) {
      w.line(
          fmt::format("/* {}: no triangles, nothing to draw */", objectLabel(s.objects[oi], oi)));
      continue;
    }
    drawObject(w, s, oi, ids[oi], state);
  }
}

// draw(): the texture object names, then the statements.
std::string drawFunction(const Scene& s, const std::vector<std::string>& ids,
                         const std::string& code) {
  std::string out = "static void draw(void) {\n";
  bool anyTexture = false;
  for (std::size_t oi = 0; oi < s.objects.size(); ++oi) {
    if (!drawsTexture(s.objects[oi])) continue;
    out += fmt::format("  GLuint {}_texture;\n", ids[oi]);
    anyTexture = true;
  }
  if (anyTexture) out += '\n';
  return out + code + "}\n\n";
}

// main(): the OSMesa context, draw(), the PNG.
constexpr std::string_view kMainFunction = R"(int main(int argc, char** argv) {
  OSMesaContext context;
  GLubyte* pixels;
  if (argc != 2) {
    fprintf(stderr, "usage: %s picture.png\n", argv[0]);
    return 2;
  }
  context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  pixels = malloc((size_t)WIDTH * HEIGHT * 4);
  if (context == NULL || pixels == NULL ||
      !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
    fprintf(stderr, "cannot create an OSMesa context\n");
    return 1;
  }
  draw();
  glFinish();
  stbi_flip_vertically_on_write(1); /* OSMesa's rows are bottom-up, PNG's top-down */
  if (!stbi_write_png(argv[1], WIDTH, HEIGHT, 4, pixels, WIDTH * 4)) {
    fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  OSMesaDestroyContext(context);
  free(pixels);
  return 0;
}
)";

}  // namespace

std::string cFloat(float value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("cFloat: {} has no C constant", value));
  }
  std::string s = fmt::format("{}", value);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

std::vector<std::string> substitutions(const Scene& scene) {
  std::vector<std::string> notes;
  if (scene.shading == Shading::Phong) {
    notes.push_back(
        "Phong shading: OpenGL 1.x has no per-pixel lighting; drawn with Gouraud shading "
        "(glShadeModel(GL_SMOOTH) with the vertex normals).");
  }
  if (scene.variant == LightingVariant::Textbook) {
    notes.push_back(
        "The textbook lighting equation (R.V)^s with min(1/(c1 + c2 d + c3 d^2), 1): OpenGL 1.x "
        "computes only its own (half vector, unclamped attenuation); drawn with that.");
  }
  for (std::size_t i = kMaxGlLights; i < scene.lighting.lights.size(); ++i) {
    if (scene.lighting.lights[i].enabled()) {
      notes.push_back(fmt::format(
          "Light {}: OpenGL 1.x guarantees GL_LIGHT0..GL_LIGHT7 only; it is left out.", i));
    }
  }
  return notes;
}

Scene representable(const Scene& scene) {
  Scene s = scene;
  if (s.shading == Shading::Phong) s.shading = Shading::Gouraud;
  s.variant = LightingVariant::OpenGL;
  for (std::size_t i = kMaxGlLights; i < s.lighting.lights.size(); ++i) {
    s.lighting.lights[i].setEnabled(false);
  }
  return s;
}

std::string lightingCalls(const Scene& scene, const CallOptions& options) {
  const std::vector<std::string> ids = objectIdentifiers(scene);
  Writer w(scene, options, ids, "");
  w.lightSetup();
  w.blank();
  w.viewAndLightPositions();
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    w.blank();
    w.line(fmt::format("/* {} */", objectLabel(scene.objects[oi], oi)));
    w.materialCalls(oi, ids[oi]);
    w.line(fmt::format("/* ... glPushMatrix(), its model transform, draw it, glPopMatrix() */"));
  }
  return w.decls.empty() ? w.code : w.decls + "\n" + w.code;
}

std::string cProgram(const Scene& scene, const ProgramOptions& options) {
  const CallOptions& calls = options.calls;
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) checkMesh(scene.objects[oi], oi);
  const std::vector<std::string> ids = objectIdentifiers(scene);

  // draw()'s statements first: they declare the arrays they pass, which precede draw().
  Writer w(scene, calls, ids, "  ");
  frameCalls(w, scene, calls);
  w.blank();
  rasterCalls(w, scene, calls);
  w.blank();
  w.lightSetup();
  w.blank();
  w.viewAndLightPositions();
  textureCalls(w, scene, ids, calls);
  w.blank();
  drawCalls(w, scene, ids);

  std::string out = programHeader(scene, calls);
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    out += objectArrays(scene.objects[oi], oi, ids[oi], scene.shading);
  }
  if (!w.decls.empty()) out += w.decls + "\n";
  out += drawFunction(scene, ids, w.code);
  out += kMainFunction;
  return out;
}

}  // namespace lightlab::codegen
