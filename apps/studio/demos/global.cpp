// Demo 4, beyond the local model (the lecture's last shading slides, DESIGN.md §1): "the models
// presented are local — objects do not cast shadows on other objects", and "global models (ray
// tracing, shadows, radiosity, photon mapping) are not usable in real time". The same scene three
// ways, with the one lighting equation: local (OpenGL's), with shadow maps (the CPU rasterizer),
// and ray traced (Whitted: shadow rays, a mirror and a glass ball), the light draggable on any of
// the pictures, every picture's frame time under it. The ray-traced view is progressive: one ray
// per pixel while things move, antialiased while the view is still.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "demos/widgets.h"
#include "lightlab/fixed/names.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/scene/materials.h"
#include "lightlab/trace/trace.h"
#include "overlay.h"
#include "script.h"

namespace lightlab::studio {
namespace {

enum Way : std::size_t { kLocal, kMaps, kRays, kWays };
constexpr std::array<const char*, kWays> kWayIds = {"local", "map", "ray"};
constexpr std::array<const char*, kWays> kWayTitles = {
    "Local (OpenGL): no object shadows another", "Shadow maps (CPU rasterizer)",
    "Ray traced (shadow rays, reflection, refraction)"};
// The objects whose optics the panel edits.
constexpr std::size_t kMirror = 3, kGlass = 4;

class GlobalDemo final : public Demo {
 public:
  GlobalDemo() { reset(); }

  std::string_view id() const override { return "global"; }
  std::string_view title() const override { return "Beyond the local model"; }
  std::size_t viewCount() const override { return kWays; }
  View& view(std::size_t i) override { return views_[std::min<std::size_t>(i, kRays)]; }
  const Scene& sceneOfView(std::size_t i) const override {
    return scenes_[std::min<std::size_t>(i, kRays)];
  }
  const SceneSources& sourcesOfView(std::size_t) const override { return sources_; }
  std::vector<Param> params() const override { return lightingParams(base_, kGlass + 1); }
  Scene& paramScene() override { return base_; }

  void reset() override {
    base_ = Scene();
    base_.width = 400;
    base_.height = 300;
    base_.clearColor = glm::vec4(0.05f, 0.05f, 0.07f, 1.0f);
    base_.camera.fovyDegrees = 40.0f;
    base_.shading = Shading::Phong;
    base_.lighting.model.setAmbient(glm::vec4(0.15f, 0.15f, 0.15f, 1.0f));
    // The slide's light, coming from the left; and a dim fill light that casts no shadow.
    Light& key = base_.lighting.lights[0];
    key.setEnabled(true);
    key.setPosition(glm::vec4(-1.8f, 1.1f, 1.0f, 1.0f));
    Light& fill = base_.lighting.lights[1];
    fill.setEnabled(true);
    fill.setPosition(glm::vec4(0.3f, 1.0f, 1.0f, 0.0f));
    fill.setDiffuse(glm::vec4(0.15f, 0.15f, 0.18f, 1.0f));
    base_.lightPlacements.assign(2, LightPlacement{LightSpace::World});
    base_.lightShadows.assign(2, LightShadow{});
    base_.lightShadows[1].mode = ShadowMode::Off;
    base_.shadows.mapSize = 2048;
    base_.trace.maxDepth = 4;
    base_.trace.samples = 3;
    base_.objects.clear();
    sources_.objects.clear();
    auto add = [&](const std::string& shape, const ShapeParams& p, const glm::mat4& m,
                   const std::string& material, const std::string& name) {
      Object o;
      o.mesh = std::make_shared<const Mesh>(makeShape(shape, p));
      o.worldFromObject = m;
      o.front = o.back = findMaterialPreset(material)->material;
      o.name = name;
      base_.objects.push_back(o);
      ObjectSource src;
      src.shape = shape;
      src.params = p;
      sources_.objects.push_back(src);
    };
    ShapeParams floor;
    floor.width = floor.depth = 8.0f;
    floor.divisionsX = floor.divisionsZ = 8;
    add("planeGrid", floor, glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0)), "pewter",
        "floor");
    ShapeParams ball;
    ball.radius = 0.7f;
    ball.slices = 48;
    ball.stacks = 24;
    add("uvSphere", ball, glm::translate(glm::mat4(1.0f), glm::vec3(-0.4f, -0.3f, 0.2f)),
        "red plastic", "ball");
    ShapeParams box;
    box.size = 0.9f;
    add("cube", box,
        glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1.3f, -0.55f, -0.6f)),
                    glm::radians(30.0f), glm::vec3(0, 1, 0)),
        "jade", "box");
    ShapeParams mirror;
    mirror.size = 1.0f;
    add("cube", mirror,
        glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0.2f, -2.2f)),
                   glm::vec3(4.0f, 2.4f, 0.05f)),
        "chrome", "mirror");
    ShapeParams glass;
    glass.radius = 0.45f;
    glass.slices = 48;
    glass.stacks = 24;
    add("uvSphere", glass, glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, -0.55f, 1.1f)),
        "white plastic", "glass");
    base_.objects[kMirror].optics.reflectance = glm::vec3(0.8f);
    Optics& g = base_.objects[kGlass].optics;
    g.transmittance = glm::vec3(0.9f);
    g.reflectance = glm::vec3(0.1f);
    g.ior = 1.5f;
    g.fresnel = true;
    orbit_ = OrbitCamera{};
    orbit_.yawDegrees = 15.0f;
    orbit_.pitchDegrees = 22.0f;
    orbit_.distance = 6.5f;
    orbit_.target = glm::vec3(0.2f, -0.4f, 0.0f);
    shown_ = {true, true, true};
    dragging_ = false;
    updateCamera();
  }

  bool command(std::span<const std::string> t) override {
    if (t[0] == "orbit") {
      orbit_.setFromCommand(t);
      updateCamera();
      return true;
    }
    if (t[0] == "show") {  // show local|map|ray on|off
      if (t.size() != 3) throw std::invalid_argument("show: expected local|map|ray on|off");
      const auto it = std::find(kWayIds.begin(), kWayIds.end(), t[1]);
      if (it == kWayIds.end()) {
        throw std::invalid_argument(fmt::format("show: \"{}\" is not local, map or ray", t[1]));
      }
      if (t[2] != "on" && t[2] != "off") {
        throw std::invalid_argument(fmt::format("show: expected on or off, got \"{}\"", t[2]));
      }
      shown_[static_cast<std::size_t>(it - kWayIds.begin())] = t[2] == "on";
      return true;
    }
    if (t[0] == "light") {  // light X Y Z: light 0's world position
      if (t.size() != 4) throw std::invalid_argument("light: expected X Y Z (world space)");
      const glm::vec3 p(scriptNumber(t[0], t[1]), scriptNumber(t[0], t[2]),
                        scriptNumber(t[0], t[3]));
      base_.lighting.lights[0].setPosition(glm::vec4(p, 1.0f));
      dirty_ = true;
      return true;
    }
    if (t[0] == "optics") {  // optics mirror|glass reflectance|transmittance|ior|fresnel VALUE
      if (t.size() != 4) {
        throw std::invalid_argument(
            "optics: expected mirror|glass reflectance|transmittance|ior|fresnel VALUE");
      }
      if (t[1] != "mirror" && t[1] != "glass") {
        throw std::invalid_argument(fmt::format("optics: \"{}\" is not mirror or glass", t[1]));
      }
      Optics& o = base_.objects[t[1] == "mirror" ? kMirror : kGlass].optics;
      if (t[2] == "fresnel") {
        if (t[3] != "on" && t[3] != "off") {
          throw std::invalid_argument(fmt::format("optics: expected on or off, got \"{}\"", t[3]));
        }
        o.fresnel = t[3] == "on";
      } else if (t[2] == "ior") {
        const float v = scriptNumber(t[0], t[3]);
        if (!(v >= 1.0f && v <= 10.0f)) {
          throw std::invalid_argument(fmt::format("optics: ior {} is outside [1, 10]", t[3]));
        }
        o.ior = v;
      } else if (t[2] == "reflectance" || t[2] == "transmittance") {
        const float v = scriptNumber(t[0], t[3]);
        if (!(v >= 0.0f && v <= 1.0f)) {
          throw std::invalid_argument(fmt::format("optics: {} {} is outside [0, 1]", t[2], t[3]));
        }
        (t[2] == "reflectance" ? o.reflectance : o.transmittance) = glm::vec3(v);
      } else {
        throw std::invalid_argument(
            fmt::format("optics: \"{}\" is not reflectance, transmittance, ior or fresnel", t[2]));
      }
      dirty_ = true;
      return true;
    }
    return false;
  }

  void ui(DemoContext& ctx) override {
    render(ctx);
    bool moved = false;
    bool first = true;
    for (std::size_t i = 0; i < kWays; ++i) {
      if (!shown_[i]) continue;
      if (!first) ImGui::SameLine();
      first = false;
      ImGui::BeginGroup();
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted(kWayTitles[i]);
      const bool grab = grabLight(i);
      const ShownView shown = showView(views_[i], kWayIds[i], grab ? nullptr : &orbit_, &moved);
      lightMarker(shown, i);
      dragLight(shown);
      if (i == kRays) {
        ImGui::TextDisabled("%s, %.1f Mrays/s", rayPasses().c_str(), stats_.raysPerSecond() * 1e-6);
      }
      ImGui::EndGroup();
    }
    if (moved) updateCamera();
    ImGui::Separator();
    panel(ctx);
  }

 private:
  // Renders the views whose scene changed, and one refinement of the ray-traced picture a frame
  // while nothing changes.
  void render(DemoContext& ctx) {
    if (dirty_) {
      for (std::size_t i = 0; i < kWays; ++i) scenes_[i] = base_;
      scenes_[kLocal].shadows.mode = ShadowMode::Off;
      scenes_[kMaps].shadows.mode = ShadowMode::Map;
      scenes_[kRays].shadows.mode = ShadowMode::Ray;
      Renderers cpu = ctx.renderers;  // shadow maps: the CPU rasterizer's
      cpu.kind = RendererKind::Cpu;
      cpu.difference = false;
      if (shown_[kLocal]) views_[kLocal].render(scenes_[kLocal], ctx.renderers);
      if (shown_[kMaps]) views_[kMaps].render(scenes_[kMaps], cpu);
      if (shown_[kRays]) {
        tracer_.render(scenes_[kRays], &stats_);
        views_[kRays].show(tracer_.image(), 1e3 * (stats_.buildSeconds + stats_.traceSeconds),
                           "ray traced, 1 sample");
        passes_ = 1;
      }
      dirty_ = false;
      return;
    }
    if (shown_[kRays] && !tracer_.converged()) {
      trace::TraceStats pass;
      if (tracer_.refine(&pass)) {
        ++passes_;
        stats_ = pass;
        views_[kRays].show(tracer_.image(), 1e3 * (pass.buildSeconds + pass.traceSeconds),
                           fmt::format("ray traced, pass {}", passes_));
      }
    }
  }

  std::string rayPasses() const {
    const int n = base_.trace.samples;
    return tracer_.converged() ? fmt::format("{}x{} samples per pixel: final", n, n)
                               : fmt::format("refining: {} of {} passes", passes_, n * n);
  }

  // The light's marker on view i; a left press within 18 pixels of it starts dragging the light
  // (true: the view's orbit is left alone this frame).
  bool grabLight(std::size_t i) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 size(static_cast<float>(base_.width), static_cast<float>(base_.height));
    const auto s = projectorFor(base_, origin, size).toScreen(lightWorld());
    if (!s) return dragging_;
    remember(fmt::format("light:{}", kWayIds[i]), ImVec2(s->x - 1, s->y - 1),
             ImVec2(s->x + 1, s->y + 1));
    const ImGuiIO& io = ImGui::GetIO();
    if (!dragging_ && ImGui::IsWindowHovered() &&
        ImGui::IsMouseHoveringRect(origin, ImVec2(origin.x + size.x, origin.y + size.y)) &&
        ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      const float dx = io.MousePos.x - s->x, dy = io.MousePos.y - s->y;
      dragging_ = dx * dx + dy * dy < 18.0f * 18.0f;
    }
    return dragging_;
  }

  void lightMarker(const ShownView& shown, std::size_t) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->PushClipRect(shown.origin,
                       ImVec2(shown.origin.x + shown.size.x, shown.origin.y + shown.size.y), true);
    if (const auto s = projectorFor(base_, shown.origin, shown.size).toScreen(lightWorld())) {
      list->AddCircleFilled(*s, 6.0f, IM_COL32(255, 230, 120, 255));
      list->AddCircle(*s, 10.0f, IM_COL32(255, 230, 120, dragging_ ? 255 : 140), 0, 2.0f);
    }
    list->PopClipRect();
  }

  // A drag that started on the marker moves the light parallel to the picture plane.
  void dragLight(const ShownView& shown) {
    const ImGuiIO& io = ImGui::GetIO();
    if (dragging_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) dragging_ = false;
    if (!dragging_ || (io.MouseDelta.x == 0.0f && io.MouseDelta.y == 0.0f)) return;
    if (!ImGui::IsMouseHoveringRect(
            shown.origin, ImVec2(shown.origin.x + shown.size.x, shown.origin.y + shown.size.y)) &&
        !ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
      return;
    }
    const glm::vec3 at = lightWorld();
    const glm::mat4 worldFromEye = glm::inverse(base_.camera.viewFromWorld);
    const float depth = glm::length(orbit_.eye() - at);
    const float unitsPerPixel =
        2.0f * depth * std::tan(glm::radians(base_.camera.fovyDegrees) * 0.5f) / shown.size.y;
    const glm::vec3 move = unitsPerPixel * (io.MouseDelta.x * glm::vec3(worldFromEye[0]) -
                                            io.MouseDelta.y * glm::vec3(worldFromEye[1]));
    base_.lighting.lights[0].setPosition(glm::vec4(at + move, 1.0f));
    dirty_ = true;
  }

  glm::vec3 lightWorld() const {
    const glm::vec4 p = base_.lighting.lights[0].position();  // world space (its placement)
    return glm::vec3(p) / p.w;
  }

  void panel(DemoContext& ctx) {
    for (std::size_t i = 0; i < kWays; ++i) {
      if (i > 0) ImGui::SameLine();
      bool on = shown_[i];
      if (ImGui::Checkbox(fmt::format("show {}", kWayIds[i]).c_str(), &on)) {
        shown_[i] = on;
        dirty_ = true;
      }
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    if (ImGui::SliderInt("ray bounces", &base_.trace.maxDepth, 0, 8)) dirty_ = true;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    if (ImGui::SliderInt("n x n samples", &base_.trace.samples, 1, 4)) dirty_ = true;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    float radius = base_.lightShadows[0].radius;
    if (ImGui::SliderFloat("light radius (soft shadows)", &radius, 0.0f, 0.5f)) {
      base_.lightShadows[0].radius = radius;
      dirty_ = true;
    }
    auto optics = [&](const char* label, Optics& o) {
      ImGui::PushID(label);
      ImGui::TextUnformatted(label);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(180);
      dirty_ |= ImGui::ColorEdit3("reflectance", &o.reflectance.x, ImGuiColorEditFlags_Float);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(180);
      dirty_ |= ImGui::ColorEdit3("transmittance", &o.transmittance.x, ImGuiColorEditFlags_Float);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(100);
      dirty_ |= ImGui::SliderFloat("index of refraction", &o.ior, 1.0f, 2.5f);
      ImGui::SameLine();
      dirty_ |= ImGui::Checkbox("Fresnel (Schlick)", &o.fresnel);
      ImGui::PopID();
    };
    optics("mirror", base_.objects[kMirror].optics);
    optics("glass ball", base_.objects[kGlass].optics);
    const std::vector<Param> ps = params();
    for (const char* k : {"lights[0].position", "lights[0].diffuse",
                          "objects[1].front_material.diffuse", "light_model.ambient"}) {
      if (const Param* p = findParam(ps, k)) {
        if (paramWidget(*p, base_, ctx)) dirty_ = true;
      }
    }
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled(
        "One equation, three renderers. Each light's visibility from the shaded point (0 hidden "
        "... 1 seen) scales its diffuse and specular terms; its ambient term and the global "
        "ambient stay, so shadows are not black. Local: OpenGL's model, every light seen. Shadow "
        "maps: a depth picture from the light, compared per pixel. Ray traced: a shadow ray per "
        "light and hit, and the mirror and the glass ball's reflected and refracted rays lit with "
        "the same equation. Drag the yellow marker to move the light; drag elsewhere to orbit.");
    ImGui::PopTextWrapPos();
  }

  void updateCamera() {
    orbit_.apply(base_.camera);
    dirty_ = true;
  }

  Scene base_;
  SceneSources sources_;
  std::array<Scene, kWays> scenes_;
  std::array<View, kWays> views_;
  std::array<bool, kWays> shown_{true, true, true};
  trace::Renderer tracer_;
  trace::TraceStats stats_;
  int passes_ = 0;
  OrbitCamera orbit_;
  bool dragging_ = false;
};

}  // namespace

std::unique_ptr<Demo> makeGlobalDemo() {
  return std::make_unique<GlobalDemo>();
}

}  // namespace lightlab::studio
