// Demo 3, shading models (DESIGN.md §1.7): flat, interpolated, Gouraud and Phong side by side on
// the same mesh and light, a tessellation slider, wireframe and normal overlays, and the
// intensity along one scan line of each picture — where Gouraud's kinks show as Mach bands and
// flat shading's steps as facets.
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include "demos/widgets.h"
#include "lightlab/fixed/names.h"
#include "lightlab/geometry/shapes.h"
#include "overlay.h"
#include "script.h"

namespace lightlab::studio {
namespace {

constexpr std::array<Shading, 4> kModels = {Shading::Flat, Shading::Interpolated, Shading::Gouraud,
                                            Shading::Phong};
constexpr const char* kShapes[] = {"uvSphere", "torus", "teapot", "cylinder"};

class ShadingModelsDemo final : public Demo {
 public:
  ShadingModelsDemo() { reset(); }

  std::string_view id() const override { return "shading"; }
  std::string_view title() const override { return "Shading models"; }
  std::size_t viewCount() const override { return 4; }
  View& view(std::size_t i) override { return views_[std::min<std::size_t>(i, 3)]; }
  const Scene& sceneOfView(std::size_t i) const override {
    return scenes_[std::min<std::size_t>(i, 3)];
  }
  const SceneSources& sourcesOfView(std::size_t) const override { return sources_; }
  std::vector<Param> params() const override { return lightingParams(base_, 0); }
  Scene& paramScene() override { return base_; }

  void reset() override {
    base_ = Scene();
    base_.width = base_.height = 300;
    base_.clearColor = glm::vec4(0.08f, 0.08f, 0.1f, 1.0f);
    base_.camera.fovyDegrees = 35.0f;
    base_.lighting.lights[0].setEnabled(true);
    base_.lightPlacements.assign(1, LightPlacement{});
    base_.lightPlacements[0].space = LightSpace::World;
    base_.lighting.lights[0].setPosition(glm::vec4(2.0f, 2.5f, 3.0f, 1.0f));  // world space
    Object o;
    o.front.setDiffuse(glm::vec4(0.25f, 0.45f, 0.85f, 1.0f));
    o.front.setSpecular(glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
    o.front.setShininess(40.0f);
    o.back = o.front;
    base_.objects = {o};
    shape_ = "uvSphere";
    tessellation_ = 12;
    orbit_ = OrbitCamera{};
    orbit_.yawDegrees = 0.0f;
    orbit_.pitchDegrees = 10.0f;
    orbit_.distance = 4.2f;
    scanline_ = 150;
    wireframe_ = false;
    normals_ = false;
    rebuildMesh();
    updateCamera();
  }

  bool command(std::span<const std::string> t) override {
    auto on = [&](const std::string& v) {
      if (v == "on") return true;
      if (v == "off") return false;
      throw std::invalid_argument(fmt::format("expected on or off, got \"{}\"", v));
    };
    if (t[0] == "tessellation") {
      if (t.size() != 2) throw std::invalid_argument("tessellation: expected N in [3, 128]");
      const int n = scriptInteger(t[0], t[1]);
      if (n < 3 || n > 128) {
        throw std::invalid_argument(fmt::format("tessellation: {} is outside [3, 128]", n));
      }
      tessellation_ = n;
      rebuildMesh();
      return true;
    }
    if (t[0] == "shape") {
      if (t.size() != 2)
        throw std::invalid_argument("shape: expected uvSphere, torus, teapot or cylinder");
      if (std::find(std::begin(kShapes), std::end(kShapes), t[1]) == std::end(kShapes)) {
        throw std::invalid_argument(
            fmt::format("shape: \"{}\" is not one of uvSphere, torus, teapot, cylinder", t[1]));
      }
      shape_ = t[1];
      rebuildMesh();
      return true;
    }
    if (t[0] == "overlay") {
      if (t.size() != 3) throw std::invalid_argument("overlay: expected wireframe|normals on|off");
      if (t[1] == "wireframe") {
        wireframe_ = on(t[2]);
      } else if (t[1] == "normals") {
        normals_ = on(t[2]);
      } else {
        throw std::invalid_argument(
            fmt::format("overlay: \"{}\" is not wireframe or normals", t[1]));
      }
      return true;
    }
    if (t[0] == "scanline") {
      if (t.size() != 2) throw std::invalid_argument("scanline: expected ROW");
      const int row = scriptInteger(t[0], t[1]);
      if (row < 0 || row >= base_.height) {
        throw std::invalid_argument(
            fmt::format("scanline: {} is outside [0, {}]", row, base_.height - 1));
      }
      scanline_ = row;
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
    if (dirty_) renderViews(ctx);
    bool moved = false;
    for (std::size_t i = 0; i < 4; ++i) {
      if (i > 0) ImGui::SameLine();
      modelView(i, &moved);
    }
    if (moved) updateCamera();
    if (ctx.renderers.difference) {
      ImGui::Text("CPU vs GPU (Phong): %s", describe(views_[3].comparison()).c_str());
    }
    ImGui::Separator();
    controls(ctx);
  }

 private:
  // Renders base_ into the four views, one per shading model (kModels).
  void renderViews(DemoContext& ctx) {
    for (std::size_t i = 0; i < 4; ++i) {
      scenes_[i] = base_;
      scenes_[i].shading = kModels[i];
      views_[i].render(scenes_[i], ctx.renderers);
    }
    dirty_ = false;
  }

  // View i as one group: its label, its picture (a drag orbits the camera and sets *moved), the
  // overlays and, under it, the plot along the scan line.
  void modelView(std::size_t i, bool* moved) {
    ImGui::BeginGroup();
    const std::string label(displayNameOf(kShadingNames, kModels[i]));
    // Every label on the same baseline (SameLine would keep the plot frames' offset for all
    // but the first, which then sat 3 px higher).
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label.c_str());
    const ShownView shown = showView(views_[i], label.c_str(), &orbit_, moved);
    drawOverlays(i, shown);
    plotScanline(views_[i].image(), shown.size.x);
    ImGui::EndGroup();
  }

  // Over view i's picture where `shown` put it: the wireframe and normals when on, the scan line.
  void drawOverlays(std::size_t i, const ShownView& shown) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->PushClipRect(shown.origin,
                       ImVec2(shown.origin.x + shown.size.x, shown.origin.y + shown.size.y), true);
    const Projector p = projectorFor(scenes_[i], shown.origin, shown.size);
    if (wireframe_) drawWireframe(list, p, scenes_[i], 0, IM_COL32(255, 255, 255, 90));
    if (normals_) {
      // Front-facing ones only, shorter on finer meshes, at most one per 12 × 12 pixels:
      // readable at 64 slices too.
      const float length = std::clamp(2.4f / static_cast<float>(tessellation_), 0.06f, 0.2f);
      drawNormals(list, p, scenes_[i], 0, length, i < 2, IM_COL32(255, 200, 60, 220), 20000, 12.0f);
    }
    const float y = shown.origin.y + static_cast<float>(scanline_) + 0.5f;
    list->AddLine(ImVec2(shown.origin.x, y), ImVec2(shown.origin.x + shown.size.x, y),
                  IM_COL32(255, 60, 60, 160));
    list->PopClipRect();
  }

  // The intensity along the scan line (Rec. 601 luma of the picture's pixels), `width` wide.
  void plotScanline(const Image& img, float width) const {
    std::vector<float> luma(static_cast<std::size_t>(img.width()));
    for (int x = 0; x < img.width(); ++x) {
      const glm::u8vec4 c = img.at(x, std::min(scanline_, img.height() - 1));
      luma[static_cast<std::size_t>(x)] = (0.299f * c.r + 0.587f * c.g + 0.114f * c.b) / 255.0f;
    }
    ImGui::PlotLines("##luma", luma.data(), static_cast<int>(luma.size()), 0, nullptr, 0.0f, 1.0f,
                     ImVec2(width, 110));
  }

  // The controls under the views: shape, tessellation, overlays, scan line, the explanation and
  // the light's and material's parameters (a change marks the views dirty).
  void controls(DemoContext& ctx) {
    ImGui::SetNextItemWidth(140);
    if (ImGui::BeginCombo("shape", shape_.c_str())) {
      for (const char* s : kShapes) {
        if (ImGui::Selectable(s, shape_ == s)) {
          shape_ = s;
          rebuildMesh();
        }
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(300);
    if (ImGui::SliderInt("tessellation", &tessellation_, 3, 128)) rebuildMesh();
    ImGui::SameLine();
    ImGui::Checkbox("wireframe", &wireframe_);
    ImGui::SameLine();
    ImGui::Checkbox("normals", &normals_);
    ImGui::SetNextItemWidth(300);
    ImGui::SliderInt("scan line (red; the plots under each picture)", &scanline_, 0,
                     base_.height - 1);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled(
        "%zu triangles. Flat: the last vertex's colour fills each triangle. "
        "Interpolated: face normals, colours blended. Gouraud: vertex normals, "
        "colours blended (the highlight can fall between vertices; the kinks "
        "in the plot are the Mach bands). Phong: normals blended, lit per pixel.",
        base_.objects[0].mesh->indices.size() / 3);
    ImGui::PopTextWrapPos();
    const std::vector<Param> ps = params();
    for (const char* k : {"lights[0].position", "objects[0].front_material.diffuse",
                          "objects[0].front_material.specular",
                          "objects[0].front_material.shininess", "light_model.local_viewer"}) {
      if (const Param* p = findParam(ps, k)) {
        if (paramWidget(*p, base_, ctx)) dirty_ = true;
      }
    }
  }

  void rebuildMesh() {
    ShapeParams p;
    const int n = tessellation_;
    if (shape_ == "uvSphere") {
      p.slices = n;
      p.stacks = std::max(2, n / 2);
    } else if (shape_ == "torus") {
      p.innerRadius = 0.4f;
      p.outerRadius = 1.0f;
      p.sides = std::max(3, n / 2);
      p.rings = n;
    } else if (shape_ == "teapot") {
      p.size = 1.0f;
      p.grid = std::max(1, n / 4);
    } else {
      p.radius = 0.8f;
      p.height = 1.6f;
      p.slices = n;
      p.stacks = 1;
    }
    Object& o = base_.objects[0];
    o.mesh = std::make_shared<const Mesh>(makeShape(shape_, p));
    ObjectSource src;
    src.shape = shape_;
    src.params = p;
    sources_.objects.assign(1, src);
    o.name = shape_;
    o.worldFromObject =
        shape_ == "cylinder"
            ? glm::translate(glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0)),
                             glm::vec3(0, 0, -0.8f))
        : shape_ == "torus" ? glm::rotate(glm::mat4(1.0f), glm::radians(-60.0f), glm::vec3(1, 0, 0))
        : shape_ == "uvSphere"
            ? glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0))
            : glm::mat4(1.0f);
    dirty_ = true;
  }

  void updateCamera() {
    orbit_.apply(base_.camera);
    dirty_ = true;
  }

  Scene base_;
  SceneSources sources_;  // base_'s object, shared by the four views
  std::array<Scene, 4> scenes_;
  std::array<View, 4> views_;
  OrbitCamera orbit_;
  std::string shape_;
  int tessellation_ = 12, scanline_ = 150;
  bool wireframe_ = false, normals_ = false;
};

}  // namespace

std::unique_ptr<Demo> makeShadingModelsDemo() {
  return std::make_unique<ShadingModelsDemo>();
}

}  // namespace lightlab::studio
