// Demo 1, lights and materials (the lecture's first demo, DESIGN.md §1.11): the lit model beside
// the OpenGL calls that light it — the light model, GL_LIGHT0..7 and the front and back
// material — every number editable in place. Buttons copy the calls or a whole C program and
// save the state as a scene file that `lightlab render` draws the same.
#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "demos/widgets.h"
#include "lightlab/codegen/codegen.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/image/png.h"
#include "lightlab/scene/materials.h"
#include "lightlab/scene/model_import.h"
#include "lightlab/scene/scene_json.h"
#include "overlay.h"
#include "script.h"

namespace lightlab::studio {
namespace {

constexpr const char* kShapes[] = {"teapot", "torus", "uvSphere", "cube", "planeGrid"};

ShapeParams defaultParams(std::string_view shape) {
  ShapeParams p;
  if (shape == "teapot") p.grid = 8;
  if (shape == "torus") {
    p.innerRadius = 0.35f;
    p.outerRadius = 0.9f;
    p.sides = 24;
    p.rings = 48;
  }
  if (shape == "uvSphere") {
    p.slices = 48;
    p.stacks = 24;
  }
  if (shape == "cube") p.size = 1.4f;
  if (shape == "planeGrid") {
    p.width = p.depth = 2.5f;
    p.divisionsX = p.divisionsZ = 16;
  }
  return p;
}

// The shipped models: beside an installed binary (../share/lightlab/models), else the source
// tree's data/models.
std::vector<std::filesystem::path> shippedModels() {
  static const std::vector<std::filesystem::path> models = [] {
    std::vector<std::filesystem::path> out;
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() /
                                "../share/lightlab/models";
    if (ec || !std::filesystem::is_directory(dir, ec)) dir = LIGHTLAB_SHIPPED_MODELS_DIR;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      if (e.path().extension() == ".obj") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
  }();
  return models;
}

class LightsMaterialsDemo final : public Demo {
 public:
  LightsMaterialsDemo() { reset(); }

  std::string_view id() const override { return "lights"; }
  std::string_view title() const override { return "Lights & materials"; }
  std::size_t viewCount() const override { return 1; }
  View& view(std::size_t) override { return view_; }
  const Scene& sceneOfView(std::size_t) const override { return scene_; }
  const SceneSources& sourcesOfView(std::size_t) const override { return sources_; }
  std::vector<Param> params() const override { return lightingParams(scene_, 0); }
  Scene& paramScene() override { return scene_; }

  void reset() override {
    scene_ = Scene();
    scene_.width = 640;
    scene_.height = 480;
    scene_.clearColor = glm::vec4(0.12f, 0.12f, 0.14f, 1.0f);
    scene_.camera.fovyDegrees = 40.0f;
    scene_.shading = Shading::Gouraud;
    // As the lecture's code: glLightfv(GL_POSITION) after gluLookAt, light 0 on.
    scene_.lightPlacements.assign(scene_.lighting.lights.size(), LightPlacement{});
    for (LightPlacement& p : scene_.lightPlacements) p.space = LightSpace::World;
    scene_.lighting.lights[0].setPosition(glm::vec4(2.0f, 3.0f, 4.0f, 1.0f));  // world space
    scene_.lighting.lights[0].setEnabled(true);
    orbit_ = OrbitCamera{};
    orbit_.distance = 4.5f;
    worldOrbit_ = OrbitCamera{};
    worldOrbit_.yawDegrees = 70.0f;
    worldOrbit_.pitchDegrees = 35.0f;
    worldOrbit_.distance = 9.0f;
    setShape("teapot", defaultParams("teapot"));
    applyPreset(Face::FrontAndBack, "brass");
    updateCamera();
    dirty_ = true;
  }

  bool command(std::span<const std::string> t) override {
    if (t[0] == "shape") {
      if (t.size() < 2) throw std::invalid_argument("shape: expected a shape name");
      ShapeParams params = defaultParams(t[1]);
      for (std::size_t i = 2; i < t.size(); ++i) setShapeParam(params, t[i]);
      setShape(t[1], params);
      return true;
    }
    if (t[0] == "model") {
      if (t.size() != 2) throw std::invalid_argument("model: expected one file name");
      loadModel(t[1]);
      return true;
    }
    if (t[0] == "preset") {
      if (t.size() != 3) throw std::invalid_argument("preset: expected front|back|both NAME");
      const Face face = t[1] == "front"  ? Face::Front
                        : t[1] == "back" ? Face::Back
                        : t[1] == "both" ? Face::FrontAndBack
                                         : throw std::invalid_argument(fmt::format(
                                               "preset: \"{}\" is not front, back or both", t[1]));
      applyPreset(face, t[2]);
      return true;
    }
    if (t[0] == "orbit") {
      orbit_.setFromCommand(t);
      updateCamera();
      return true;
    }
    return false;
  }

  void ui(DemoContext& ctx) override {
    if (dirty_) {
      view_.render(scene_, ctx.renderers);
      renderWorld(ctx);
      dirty_ = false;
    }
    ImGui::BeginGroup();
    bool moved = false;
    showView(view_, "view", &orbit_, &moved);
    if (moved) updateCamera();
    if (ctx.renderers.difference) {  // wrapped to the picture's width: the panel stays put
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + static_cast<float>(view_.width()));
      ImGui::TextWrapped("CPU vs GPU: %s", describe(view_.comparison()).c_str());
      ImGui::PopTextWrapPos();
    }
    modelControls(ctx);
    ImGui::BeginChild("below", ImVec2(static_cast<float>(view_.width()), 0), false);
    if (ImGui::BeginTabBar("below")) {
      if (ImGui::BeginTabItem("World view")) {
        worldPanel(ctx);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("The calls in C")) {
        // The calls as a program would make them (what "Copy calls" copies).
        ImGui::BeginChild("code", ImVec2(static_cast<float>(view_.width()), 0), true,
                          ImGuiWindowFlags_HorizontalScrollbar);
        codeBlock(codegen::lightingCalls(scene_), "glLightfv");
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
    ImGui::EndChild();
    ImGui::EndGroup();
    ImGui::SameLine();
    ImGui::BeginChild("calls", ImVec2(0, 0), true);
    if (panel(ctx)) dirty_ = true;
    ImGui::EndChild();
  }

 private:
  // The scene from outside (as the tutors' world-space view): the model, each light with its
  // line to the origin, the eye (gluLookAt) and its frustum. Sized to the room under the
  // controls; drag to orbit it.
  void renderWorld(DemoContext& ctx) {
    Camera observer = scene_.camera;
    observer.farPlane = 200.0f;
    worldOrbit_.apply(observer);
    world_ = observed(scene_, observer);
    world_.width = worldSize_.x;
    world_.height = worldSize_.y;
    Renderers r = ctx.renderers;
    r.difference = false;  // the difference is the main view's
    worldView_.render(world_, r);
  }

  void worldPanel(DemoContext& ctx) {
    const float room = ImGui::GetContentRegionAvail().y - ImGui::GetTextLineHeightWithSpacing();
    const int h = std::clamp(static_cast<int>(room), 120, 360);
    const glm::ivec2 size(std::min(h * 2, view_.width() - 240), h);
    if (size != worldSize_) {
      worldSize_ = size;
      renderWorld(ctx);
    }
    ImGui::BeginGroup();
    bool moved = false;
    const ShownView shown = showView(worldView_, "world", &worldOrbit_, &moved);
    if (moved) renderWorld(ctx);
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->PushClipRect(shown.origin,
                       ImVec2(shown.origin.x + shown.size.x, shown.origin.y + shown.size.y), true);
    const Projector p = projectorFor(world_, shown.origin, shown.size);
    drawFrustum(list, p, scene_, 0.6f * orbit_.distance, IM_COL32(120, 200, 255, 255));
    if (const auto e = p.toScreen(orbit_.eye())) {
      list->AddText(ImVec2(e->x + 8, e->y), IM_COL32(120, 200, 255, 255), "eye");
    }
    const glm::mat4 worldFromEye = glm::inverse(scene_.camera.viewFromWorld);
    const LightingState eye = eyeLighting(scene_);
    for (std::size_t i = 0; i < eye.lights.size(); ++i) {
      const Light& l = eye.lights[i];
      if (!l.enabled()) continue;
      const ImU32 c = IM_COL32(255, 220, 80, 255);
      drawLightGizmo(list, p, scene_, i, glm::vec3(0.0f), c);
      const glm::vec4 pw = worldFromEye * l.position();
      if (pw.w != 0.0f) p.line(list, glm::vec3(pw) / pw.w, glm::vec3(0.0f), c, 1.0f);
      const glm::vec3 label =
          pw.w != 0.0f ? glm::vec3(pw) / pw.w : 2.5f * glm::normalize(glm::vec3(pw));
      if (const auto s = p.toScreen(label)) {
        list->AddText(ImVec2(s->x + 10, s->y + 6), c, fmt::format("GL_LIGHT{}", i).c_str());
      }
    }
    list->PopClipRect();
    ImGui::EndGroup();
    ImGui::SameLine();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled(
        "The scene from outside: each light on (yellow; a cone for a spot, an arrow for w = 0) "
        "with its line to the origin, and the eye gluLookAt puts the camera at (blue, with its "
        "frustum). Drag to orbit, the wheel zooms.");
    ImGui::PopTextWrapPos();
  }

  void updateCamera() {
    orbit_.apply(scene_.camera);
    dirty_ = true;
  }

  static void setShapeParam(ShapeParams& p, const std::string& kv) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) {
      throw std::invalid_argument(fmt::format("shape: \"{}\" is not KEY=VALUE", kv));
    }
    const std::string k = kv.substr(0, eq);
    const float v = scriptNumber("shape", kv.substr(eq + 1));
    const int n = static_cast<int>(v);
    if (k == "grid")
      p.grid = n;
    else if (k == "slices")
      p.slices = n;
    else if (k == "stacks")
      p.stacks = n;
    else if (k == "sides")
      p.sides = n;
    else if (k == "rings")
      p.rings = n;
    else if (k == "size")
      p.size = v;
    else if (k == "radius")
      p.radius = v;
    else
      throw std::invalid_argument(fmt::format(
          "shape: unknown parameter \"{}\" (expected grid, slices, stacks, sides, rings, size, "
          "radius)",
          k));
  }

  void setShape(const std::string& name, const ShapeParams& params) {
    Object o = scene_.objects.empty() ? Object{} : scene_.objects[0];
    o.mesh = std::make_shared<const Mesh>(makeShape(name, params));  // throws invalid_argument
    ObjectSource src;
    src.shape = name;
    src.params = params;
    sources_.objects.assign(1, src);
    o.name = name;
    o.worldFromObject = glm::mat4(1.0f);
    if (name == "torus") {  // GLUT's torus lies in xy; stand it up to face the camera at an angle
      o.worldFromObject = glm::rotate(glm::mat4(1.0f), glm::radians(-60.0f), glm::vec3(1, 0, 0));
    }
    scene_.objects.assign(1, o);
    shape_ = name;
    modelPath_.clear();
    dirty_ = true;
  }

  void loadModel(const std::string& path) {
    const ImportedModel model = importModel(path);  // throws InputError
    const Object proto = scene_.objects.empty() ? Object{} : scene_.objects[0];
    std::vector<Object> objects;
    SceneSources sources;
    for (std::size_t i = 0; i < model.parts.size(); ++i) {
      Object o = proto;
      o.mesh = model.parts[i].mesh;
      o.name = model.parts[i].name;
      o.worldFromObject = model.parts[i].worldFromObject;
      o.modelFrame = glm::mat4(1.0f);  // the model's transform: none
      ObjectSource src;
      src.model = std::filesystem::absolute(path).string();
      src.modelPart = i;
      src.materialGiven = true;
      sources.objects.push_back(std::move(src));
      objects.push_back(std::move(o));
    }
    scene_.objects = std::move(objects);
    sources_ = std::move(sources);
    shape_.clear();
    modelPath_ = path;
    dirty_ = true;
  }

  void applyPreset(Face face, const std::string& name) {
    const MaterialPreset* preset = findMaterialPreset(name);
    if (preset == nullptr) {
      throw std::invalid_argument(fmt::format("preset: no material preset named \"{}\"", name));
    }
    if (face != Face::Back) scene_.objects[0].front = preset->material;
    if (face != Face::Front) scene_.objects[0].back = preset->material;
    shareMaterial(scene_);
    dirty_ = true;
  }

  void modelControls(DemoContext& ctx) {
    ImGui::SetNextItemWidth(140);
    const std::string shown = !shape_.empty() ? shape_
                              : modelPath_.empty()
                                  ? "(file)"
                                  : std::filesystem::path(modelPath_).stem().string();
    if (ImGui::BeginCombo("model", shown.c_str())) {
      for (const char* s : kShapes) {
        if (ImGui::Selectable(s, shape_ == s)) setShape(s, defaultParams(s));
      }
      // The models lightlab ships (data/models: generated by scripts/make-models.py).
      for (const std::filesystem::path& m : shippedModels()) {
        const std::string name = m.stem().string();
        if (ImGui::Selectable(name.c_str(), modelPath_ == m.string())) {
          try {
            loadModel(m.string());
          } catch (const std::exception& e) {
            ctx.say(e.what(), true);
          }
        }
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(260);
    ImGui::InputTextWithHint("##modelfile", "model file (OBJ, PLY, STL, glTF ...)", modelFile_,
                             sizeof modelFile_);
    ImGui::SameLine();
    if (ImGui::Button("Load")) {
      try {
        loadModel(modelFile_);
        ctx.say(fmt::format("loaded {} ({} parts)", modelFile_, scene_.objects.size()));
      } catch (const std::exception& e) {
        ctx.say(e.what(), true);
      }
    }
    ImGui::SetNextItemWidth(200);
    if (ImGui::BeginCombo("preset", presetShown().c_str())) {
      for (const MaterialPreset& p : materialPresets()) {
        if (ImGui::Selectable(p.name.c_str())) {
          applyPreset(editBack_ ? Face::Back : Face::FrontAndBack, p.name);
          ctx.say(fmt::format("material preset \"{}\" ({})", p.name, p.source));
        }
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::Checkbox("preset to back face only", &editBack_);

    if (ImGui::Button("Copy calls")) {
      glfwSetClipboardString(nullptr, codegen::lightingCalls(scene_).c_str());
      ctx.say("the lighting calls are on the clipboard");
    }
    ImGui::SameLine();
    if (ImGui::Button("Copy C program")) {
      glfwSetClipboardString(nullptr, codegen::cProgram(scene_).c_str());
      ctx.say("a whole OSMesa C program is on the clipboard");
    }
    ImGui::SetNextItemWidth(300);
    ImGui::InputText("##savepath", savePath_, sizeof savePath_);
    ImGui::SameLine();
    if (ImGui::Button("Save scene")) {
      try {
        writeFileAtomically(savePath_, saveScene(scene_, sources_).dump(2) + "\n");
        ctx.say(fmt::format("wrote {}: lightlab render {} -o out.png", savePath_, savePath_));
      } catch (const std::exception& e) {
        ctx.say(e.what(), true);
      }
    }
    for (const std::string& s : codegen::substitutions(scene_))
      ImGui::TextDisabled("%s", s.c_str());
  }

  // The preset the edited face's material is (after a pick, or typed in to the same numbers).
  std::string presetShown() const {
    const Material& m = editBack_ ? scene_.objects[0].back : scene_.objects[0].front;
    for (const MaterialPreset& p : materialPresets()) {
      if (p.material == m) return p.name;
    }
    return "(own numbers): choose a preset...";
  }

  bool panel(DemoContext& ctx) {
    const std::vector<Param> ps = params();
    bool changed = false;
    auto row = [&](std::string_view path) {
      if (const Param* p = findParam(ps, path)) changed |= paramWidget(*p, scene_, ctx);
    };
    ImGui::TextDisabled("// hover any call for its meaning and range; drag numbers to change");
    row("shading");
    row("variant");
    if (ImGui::CollapsingHeader("glLightModel", ImGuiTreeNodeFlags_DefaultOpen)) {
      row("light_model.ambient");
      row("light_model.local_viewer");
      row("light_model.two_side");
      row("light_model.color_control");
    }
    for (std::size_t i = 0; i < scene_.lighting.lights.size(); ++i) {
      const std::string key = fmt::format("lights[{}]", i);
      const bool on = scene_.lighting.lights[i].enabled();
      const std::string header = fmt::format("GL_LIGHT{}{}###light{}", i, on ? "  (on)" : "", i);
      if (ImGui::CollapsingHeader(header.c_str(), i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
        ImGui::Indent();
        for (const char* k :
             {".enabled", ".type", ".ambient", ".diffuse", ".specular", ".position",
              ".spot_direction", ".spot_exponent", ".spot_cutoff", ".constant_attenuation",
              ".linear_attenuation", ".quadratic_attenuation"}) {
          row(key + k);
        }
        ImGui::Unindent();
      }
    }
    const bool many = scene_.objects.size() > 1;
    for (const char* face : {"front", "back"}) {
      const std::string header =
          fmt::format("glMaterial(GL_{}){}", face[0] == 'f' ? "FRONT" : "BACK",
                      many ? "  (every part of the model)" : "");
      if (ImGui::CollapsingHeader(header.c_str(),
                                  face[0] == 'f' ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
        for (const char* k : {".ambient", ".diffuse", ".specular", ".emission", ".shininess"}) {
          row(fmt::format("objects[0].{}_material{}", face, k));
        }
      }
    }
    if (ImGui::CollapsingHeader("glColorMaterial")) {
      row("objects[0].color_material.enabled");
      row("objects[0].color_material.face");
      row("objects[0].color_material.mode");
      row("objects[0].color");
    }
    if (changed) shareMaterial(scene_);
    return changed;
  }

  Scene scene_, world_;
  SceneSources sources_;  // scene_'s objects: the shape or the model's parts
  View view_, worldView_;
  OrbitCamera orbit_, worldOrbit_;
  glm::ivec2 worldSize_{240, 180};
  std::string shape_, modelPath_;
  char modelFile_[512] = "";
  char savePath_[512] = "studio-scene.json";
  bool editBack_ = false;
};

}  // namespace

std::unique_ptr<Demo> makeLightsMaterialsDemo() {
  return std::make_unique<LightsMaterialsDemo>();
}

}  // namespace lightlab::studio
