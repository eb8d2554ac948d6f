// Demo 2, light positioning (the lecture's second demo): where glLightfv(GL_POSITION) stands
// decides what the light moves with. Before gluLookAt the light rides with the eye, after it it
// stays in the world, after the model transform it turns with the object. A world view (the eye's
// frustum, the light as a gizmo, its spot cone or its direction for w = 0) beside the eye's view;
// move the eye and turn the object to see which lights follow; drag the light in the world view.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "demos/widgets.h"
#include "lightlab/geometry/shapes.h"
#include "overlay.h"
#include "script.h"

namespace lightlab::studio {
namespace {

constexpr const char* kSpaceNames[] = {"eye", "world", "object"};

class LightPositioningDemo final : public Demo {
 public:
  LightPositioningDemo() { reset(); }

  std::string_view id() const override { return "positioning"; }
  std::string_view title() const override { return "Light positioning"; }
  std::size_t viewCount() const override { return 2; }
  View& view(std::size_t i) override { return i == 0 ? worldView_ : eyeView_; }
  const Scene& sceneOfView(std::size_t i) const override { return i == 0 ? world_ : eye_; }
  // Both views show the same objects (the world view is the eye scene observed).
  const SceneSources& sourcesOfView(std::size_t) const override { return sources_; }
  std::vector<Param> params() const override { return lightingParams(eye_, kObject); }
  Scene& paramScene() override { return eye_; }

  void reset() override {
    eye_ = Scene();
    eye_.width = 520;
    eye_.height = 400;
    eye_.clearColor = glm::vec4(0.10f, 0.10f, 0.12f, 1.0f);
    eye_.shading = Shading::Phong;  // the light's pool on the floor, per pixel
    eye_.camera.fovyDegrees = 45.0f;
    eye_.camera.farPlane = 50.0f;
    eye_.lighting.model.setAmbient(glm::vec4(0.3f, 0.3f, 0.3f, 1.0f));
    eye_.lighting.model.localViewer = true;

    Object floor;
    ShapeParams fp;
    fp.width = fp.depth = 8.0f;
    fp.divisionsX = fp.divisionsZ = 16;
    floor.mesh = std::make_shared<const Mesh>(makeShape("planeGrid", fp));

    floor.name = "floor";
    floor.front.setAmbient(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    floor.front.setDiffuse(glm::vec4(0.7f, 0.7f, 0.7f, 1.0f));
    floor.back = floor.front;
    Object pot;
    ShapeParams tp;
    tp.grid = 8;
    pot.mesh = std::make_shared<const Mesh>(makeShape("teapot", tp));

    pot.name = "teapot";
    pot.front.setDiffuse(glm::vec4(0.8f, 0.45f, 0.2f, 1.0f));
    pot.front.setSpecular(glm::vec4(0.6f, 0.6f, 0.6f, 1.0f));
    pot.front.setShininess(40.0f);
    pot.back = pot.front;
    eye_.objects = {floor, pot};
    sources_.objects.assign(2, ObjectSource{});
    sources_.objects[0].shape = "planeGrid";
    sources_.objects[0].params = fp;
    sources_.objects[1].shape = "teapot";
    sources_.objects[1].params = tp;

    Light& l = eye_.lighting.lights[0];
    l.setEnabled(true);
    l.setDiffuse(glm::vec4(1.0f, 0.95f, 0.85f, 1.0f));
    l.setQuadraticAttenuation(0.02f);
    l.setSpotCutoff(35.0f);
    l.setSpotExponent(8.0f);
    l.setPosition(glm::vec4(1.5f, 3.0f, 1.0f, 1.0f));  // in the world (the placement's space)
    l.setSpotDirection(glm::vec3(-0.4f, -1.0f, -0.3f));
    eye_.lightPlacements.assign(1, LightPlacement{});
    eye_.lightPlacements[0].space = LightSpace::World;
    eye_.lightPlacements[0].object = kObject;

    eyeAngle_ = 0.0f;
    objectAngle_ = 0.0f;
    lookCenter_ = glm::vec3(0.0f, 0.6f, 0.0f);
    lookUp_ = glm::vec3(0.0f, 1.0f, 0.0f);
    lookEye_ = eyeOnCircle(eyeAngle_);
    observer_ = OrbitCamera{};
    observer_.yawDegrees = 75.0f;
    observer_.pitchDegrees = 30.0f;
    observer_.distance = 12.5f;
    observer_.target = glm::vec3(0.0f, 0.8f, 2.2f);
    update();
  }

  bool command(std::span<const std::string> t) override {
    auto number = [&](const char* what) {
      if (t.size() != 2) throw std::invalid_argument(fmt::format("{}: expected DEGREES", what));
      return scriptNumber(t[0], t[1]);
    };
    if (t[0] == "space") {
      if (t.size() != 2) throw std::invalid_argument("space: expected eye, world or object");
      for (int i = 0; i < 3; ++i) {
        if (t[1] == kSpaceNames[i]) {
          setSpace(static_cast<LightSpace>(i));
          return true;
        }
      }
      throw std::invalid_argument(fmt::format("space: \"{}\" is not eye, world or object", t[1]));
    }
    if (t[0] == "eye-angle") {
      eyeAngle_ = number("eye-angle");
      lookEye_ = eyeOnCircle(eyeAngle_);
      update();
      return true;
    }
    if (t[0] == "look-at") {
      if (t.size() != 10) {
        throw std::invalid_argument("look-at: expected EYE_X EYE_Y EYE_Z CENTER_X ... UP_Z (9)");
      }
      float v[9];
      for (int k = 0; k < 9; ++k)
        v[k] = scriptNumber("look-at", t[static_cast<std::size_t>(k) + 1]);
      setLookAt(glm::vec3(v[0], v[1], v[2]), glm::vec3(v[3], v[4], v[5]),
                glm::vec3(v[6], v[7], v[8]));  // throws invalid_argument
      return true;
    }
    if (t[0] == "object-angle") {
      objectAngle_ = number("object-angle");
      update();
      return true;
    }
    if (t[0] == "orbit") {
      observer_.setFromCommand(t);
      update();
      return true;
    }
    return false;
  }

  void ui(DemoContext& ctx) override {
    if (dirty_) {
      makeWorldScene();
      eyeView_.render(eye_, ctx.renderers);
      worldView_.render(world_, ctx.renderers);
      dirty_ = false;
    }
    bool moved = false;
    ImGui::BeginGroup();
    ImGui::TextUnformatted("World view (an observer's camera; drag to orbit, drag the light)");
    // A press on the light's marker drags the light, anywhere else the observer's camera.
    grabLight(ImGui::GetCursorScreenPos(), ImVec2(static_cast<float>(worldView_.width()),
                                                  static_cast<float>(worldView_.height())));
    const ShownView shown = showView(worldView_, "world", dragging_ ? nullptr : &observer_, &moved);
    overlays(shown);
    dragLight(shown);
    ImGui::EndGroup();
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::TextUnformatted("Eye view (what gluLookAt's camera sees)");
    showView(eyeView_, "eye", nullptr, nullptr);
    ImGui::EndGroup();
    if (moved) update();
    if (ctx.renderers.difference) {
      ImGui::Text("CPU vs GPU (world view): %s", describe(worldView_.comparison()).c_str());
    }

    ImGui::BeginChild("controls", ImVec2(600, 0), true);
    controls(ctx);
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("listing", ImVec2(0, 0), true);
    ImGui::TextDisabled(
        "// where glLightfv(GL_LIGHT0, GL_POSITION, pos) stands decides what it follows");
    codeBlock(listing(), "glLightfv");
    ImGui::EndChild();
  }

 private:
  static constexpr std::size_t kObject = 1;

  LightSpace space() const { return eye_.lightPlacements[0].space; }

  void setSpace(LightSpace s) {
    if (keepPlace_) {
      // Keep the light where it is: express its eye-space values in the new space.
      const Light placed = eyeLight(eye_, 0);
      const glm::mat4 spaceFromEye = glm::inverse(eyeFromSpace(s));
      Light& l = eye_.lighting.lights[0];
      l.setPosition(spaceFromEye * placed.position());
      l.setSpotDirection(glm::mat3(spaceFromEye) * placed.spotDirection());
    }
    eye_.lightPlacements[0].space = s;
    update();
  }

  glm::mat4 eyeFromSpace(LightSpace s) const {
    Scene probe = eye_;
    probe.lightPlacements[0].space = s;
    return eyeFromLightPlacement(probe, 0);
  }

  // The eye `degrees` around the centre, 6.5 units away and 22° up (the eye-angle slider).
  glm::vec3 eyeOnCircle(float degrees) const {
    OrbitCamera c;
    c.yawDegrees = degrees;
    c.pitchDegrees = 22.0f;
    c.distance = 6.5f;
    c.target = lookCenter_;
    return c.eye();
  }

  /// gluLookAt(eye, center, up); throws std::invalid_argument (nothing changed) when they give
  /// no view: eye = center, or up along the line of sight.
  void setLookAt(const glm::vec3& e, const glm::vec3& c, const glm::vec3& u) {
    const glm::vec3 f = c - e;
    if (glm::length(f) < 1e-6f || glm::length(glm::cross(f, u)) < 1e-6f * glm::length(f)) {
      throw std::invalid_argument(
          "gluLookAt: eye and center must differ and up must not lie along center - eye");
    }
    lookEye_ = e;
    lookCenter_ = c;
    lookUp_ = u;
    const glm::vec3 off = e - c;
    eyeAngle_ = glm::degrees(std::atan2(off.x, off.z));
    update();
  }

  void update() {
    Camera::LookAt la;
    la.eye = lookEye_;
    la.center = lookCenter_;
    la.up = lookUp_;
    eye_.camera.lookAt = la;
    eye_.camera.viewFromWorld = glm::lookAt(la.eye, la.center, la.up);
    eye_.objects[kObject].worldFromObject =
        glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.75f, 0.0f)) *
        glm::rotate(glm::mat4(1.0f), glm::radians(objectAngle_), glm::vec3(0, 1, 0));
    dirty_ = true;
  }

  // The same world seen by the observer: each light where the eye scene has it, in the world.
  void makeWorldScene() {
    Camera observer = eye_.camera;
    observer_.apply(observer);
    world_ = observed(eye_, observer);
  }

  void overlays(const ShownView& shown) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->PushClipRect(shown.origin,
                       ImVec2(shown.origin.x + shown.size.x, shown.origin.y + shown.size.y), true);
    const Projector p = projectorFor(world_, shown.origin, shown.size);
    drawFrustum(list, p, eye_, 3.0f, IM_COL32(120, 200, 255, 255));
    drawLightGizmo(list, p, eye_, 0, glm::vec3(0.0f, 0.5f, 0.0f), IM_COL32(255, 220, 80, 255));
    if (space() == LightSpace::Object) {
      const glm::mat4& m = eye_.objects[kObject].worldFromObject;
      const glm::vec3 o = glm::vec3(m[3]);
      p.line(list, o, o + glm::vec3(m[0]) * 1.2f, IM_COL32(255, 80, 80, 255), 2.0f);
      p.line(list, o, o + glm::vec3(m[1]) * 1.2f, IM_COL32(80, 255, 80, 255), 2.0f);
      p.line(list, o, o + glm::vec3(m[2]) * 1.2f, IM_COL32(80, 120, 255, 255), 2.0f);
    }
    if (const auto s = p.toScreen(glm::vec3(glm::inverse(eye_.camera.viewFromWorld)[3]))) {
      list->AddText(ImVec2(s->x + 8, s->y), IM_COL32(120, 200, 255, 255), "eye");
    }
    list->PopClipRect();
  }

  // Where the light's marker is on the world view shown at origin; a press within 18 pixels of
  // it starts a drag of the light.
  void grabLight(ImVec2 origin, ImVec2 size) {
    const Light light = eyeLight(eye_, 0);
    if (light.isDirectional()) {
      dragging_ = false;
      return;
    }
    const glm::vec4 pw = glm::inverse(eye_.camera.viewFromWorld) * light.position();
    const auto s = projectorFor(world_, origin, size).toScreen(glm::vec3(pw) / pw.w);
    if (!s) return;
    remember("light:0", ImVec2(s->x - 1, s->y - 1), ImVec2(s->x + 1, s->y + 1));
    const ImGuiIO& io = ImGui::GetIO();
    if (!dragging_ && ImGui::IsWindowHovered() &&
        ImGui::IsMouseHoveringRect(origin, ImVec2(origin.x + size.x, origin.y + size.y)) &&
        ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      const float dx = io.MousePos.x - s->x, dy = io.MousePos.y - s->y;
      dragging_ = dx * dx + dy * dy < 18.0f * 18.0f;
    }
  }

  // Left-drag that started on the light's marker moves the light parallel to the world view's
  // image plane; its placement's coordinates change by the same motion in the placement space.
  void dragLight(const ShownView& shown) {
    const ImGuiIO& io = ImGui::GetIO();
    const glm::mat4 worldFromEye = glm::inverse(eye_.camera.viewFromWorld);
    const Light light = eyeLight(eye_, 0);
    if (light.isDirectional()) {
      dragging_ = false;
      return;
    }
    const glm::vec4 pw = worldFromEye * light.position();
    const glm::vec3 at = glm::vec3(pw) / pw.w;
    if (dragging_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) dragging_ = false;
    if (!dragging_ || (io.MouseDelta.x == 0.0f && io.MouseDelta.y == 0.0f)) return;
    const glm::mat4 worldFromObserver = glm::inverse(world_.camera.viewFromWorld);
    const float depth = glm::length(observer_.eye() - at);
    const float unitsPerPixel =
        2.0f * depth * std::tan(glm::radians(world_.camera.fovyDegrees) * 0.5f) / shown.size.y;
    const glm::vec3 moveWorld = unitsPerPixel * (io.MouseDelta.x * glm::vec3(worldFromObserver[0]) -
                                                 io.MouseDelta.y * glm::vec3(worldFromObserver[1]));
    const glm::mat4 spaceFromWorld =
        glm::inverse(eyeFromSpace(space())) * eye_.camera.viewFromWorld;
    Light& l = eye_.lighting.lights[0];
    l.setPosition(l.position() + spaceFromWorld * glm::vec4(moveWorld, 0.0f) * l.position().w);
    dirty_ = true;
  }

  void controls(DemoContext& ctx) {
    LightPlacement& pl = eye_.lightPlacements[0];
    ImGui::TextUnformatted("glLightfv(GL_LIGHT0, GL_POSITION) is called");
    int s = static_cast<int>(pl.space);
    bool changed = false;
    changed |= ImGui::RadioButton("before gluLookAt: fixed to the eye", &s, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("after it: fixed in the world", &s, 1);
    changed |= ImGui::RadioButton("after the teapot's model transform: rides on the teapot", &s, 2);
    if (changed) setSpace(static_cast<LightSpace>(s));
    ImGui::Checkbox("keep the light in place when switching (recompute the numbers)", &keepPlace_);
    const std::vector<Param> ps = params();
    for (const char* k : {"lights[0].position", "lights[0].type", "lights[0].spot_direction",
                          "lights[0].spot_cutoff", "lights[0].spot_exponent",
                          "lights[0].quadratic_attenuation", "shading"}) {
      if (const Param* p = findParam(ps, k)) {
        if (paramWidget(*p, eye_, ctx)) dirty_ = true;
      }
    }
    Light& light = eye_.lighting.lights[0];  // its position in the placement's space
    bool w = light.position().w != 0.0f;
    if (ImGui::Checkbox("w = 1 (a point; off: w = 0, a direction)", &w)) {
      glm::vec4 position = light.position();
      position.w = w ? 1.0f : 0.0f;
      light.setPosition(position);
      dirty_ = true;
    }
    lookAtControls(ctx);
    ImGui::SetNextItemWidth(300);
    if (ImGui::SliderFloat("eye angle (move the eye)", &eyeAngle_, -180.0f, 180.0f, "%.0f°")) {
      lookEye_ = eyeOnCircle(eyeAngle_);
      update();
    }
    ImGui::SetNextItemWidth(300);
    if (ImGui::SliderFloat("object angle (turn the teapot)", &objectAngle_, -180.0f, 180.0f,
                           "%.0f°")) {
      update();
    }
    ImGui::Checkbox("animate both", &animate_);
    if (animate_) {
      eyeAngle_ = std::fmod(eyeAngle_ + 0.5f + 180.0f, 360.0f) - 180.0f;
      lookEye_ = eyeOnCircle(eyeAngle_);
      objectAngle_ = std::fmod(objectAngle_ + 1.0f + 180.0f, 360.0f) - 180.0f;
      update();
    }
    const glm::vec4 e = eyeLight(eye_, 0).position();
    ImGui::TextDisabled("%s", fmt::format("stored (eye space, as OpenGL keeps it): ({:.2f}, "
                                          "{:.2f}, {:.2f}, {:.0f})",
                                          e.x, e.y, e.z, e.w)
                                  .c_str());
  }

  // gluLookAt's nine arguments, each a number to drag or type (typed: applied on Enter).
  void lookAtControls(DemoContext& ctx) {
    glm::vec3 v[3] = {lookEye_, lookCenter_, lookUp_};
    const char* names[3] = {"eye", "center", "up"};
    bool apply = false;
    ImGui::TextUnformatted("gluLookAt(");
    for (int k = 0; k < 3; ++k) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(135);
      const std::string id = fmt::format("##lookat_{}", names[k]);
      std::vector<float> f = {v[k].x, v[k].y, v[k].z};
      const bool changed = ImGui::DragFloat3(id.c_str(), f.data(), 0.02f, 0.0f, 0.0f, "%.2f");
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("gluLookAt's %s (world space)%s", names[k],
                          k == 2 ? ": which way is up in the picture" : "");
      }
      remember(fmt::format("look_at.{}", names[k]), ImGui::GetItemRectMin(),
               ImGui::GetItemRectMax());
      if (typedEdit(fmt::format("look_at.{}", names[k]), changed, f)) {
        v[k] = glm::vec3(f[0], f[1], f[2]);
        apply = true;
      }
      ImGui::SameLine();
      ImGui::TextUnformatted(k < 2 ? "," : ");");
    }
    if (apply) {
      try {
        setLookAt(v[0], v[1], v[2]);
        if (ctx.statusIsError) ctx.say("");
      } catch (const std::invalid_argument& e) {
        ctx.say(e.what(), true);
      }
    }
  }

  std::string listing() const {
    const LightPlacement& pl = eye_.lightPlacements[0];
    const Camera::LookAt& la = *eye_.camera.lookAt;
    const glm::vec4& lp = eye_.lighting.lights[0].position();  // in the placement's space
    const std::string pos =
        fmt::format("GLfloat pos[] = {{{:.2f}, {:.2f}, {:.2f}, {:.0f}}};", lp.x, lp.y, lp.z, lp.w);
    const std::string call = "glLightfv(GL_LIGHT0, GL_POSITION, pos);";
    std::string out = pos + "\n\nglMatrixMode(GL_MODELVIEW);\nglLoadIdentity();\n";
    if (pl.space == LightSpace::Eye) out += call + "   // moves with the eye\n";
    out += fmt::format(
        "gluLookAt({:.2f}, {:.2f}, {:.2f},  {:.2f}, {:.2f}, {:.2f},  {:.2f}, {:.2f}, {:.2f});\n",
        la.eye.x, la.eye.y, la.eye.z, la.center.x, la.center.y, la.center.z, la.up.x, la.up.y,
        la.up.z);
    if (pl.space == LightSpace::World) out += call + "   // stays in the world\n";
    out += "drawFloor();\nglPushMatrix();\n";
    out +=
        fmt::format("  glTranslatef(0, 0.75, 0);\n  glRotatef({:.0f}, 0, 1, 0);\n", objectAngle_);
    if (pl.space == LightSpace::Object) out += "  " + call + "   // turns with the teapot\n";
    out += "  glutSolidTeapot(1);\nglPopMatrix();\n";
    if (pl.space == LightSpace::Object) {
      out +=
          "\n// (OpenGL lights everything with the position set last: in a real program\n"
          "//  this call comes before drawing the floor too, inside its own\n"
          "//  glPushMatrix/glPopMatrix with the teapot's transform.)\n";
    }
    return out;
  }

  Scene eye_, world_;
  SceneSources sources_;  // the floor and the teapot
  View eyeView_, worldView_;
  OrbitCamera observer_;
  float eyeAngle_ = 0.0f, objectAngle_ = 0.0f;
  glm::vec3 lookEye_{0.0f}, lookCenter_{0.0f, 0.6f, 0.0f}, lookUp_{0.0f, 1.0f, 0.0f};
  bool keepPlace_ = false, animate_ = false, dragging_ = false;
};

}  // namespace

std::unique_ptr<Demo> makeLightPositioningDemo() {
  return std::make_unique<LightPositioningDemo>();
}

}  // namespace lightlab::studio
