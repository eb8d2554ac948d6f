// Demo 5, beyond the local model, part 2 (the lecture's "radiosity (diffuse interactions)", issue
// 27): the Cornell box as published (examples/scenes/cornell_box.json, written by
// scripts/cornell-box.py), drawn by OpenGL's local model — where the global ambient term stands in
// for all interreflected light — beside progressive radiosity shooting step by step: the patch
// that shot last outlined on the picture, the unshot power falling in a plot, the partial
// solution drawn at every step with Cohen's ambient term. Change a wall's colour and the solution
// starts again, the colour bleeding onto the floor, the ceiling and the blocks following it. The
// solution is view-independent: orbit the box and it is only drawn again. Beside them the path
// tracer, the unbiased reference, converging sample by sample, and the photons of photon mapping
// (Jensen 1996) as points where they landed: with the glass sphere, the caustic photons crowd
// under it where it focuses the light.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "demos/widgets.h"
#include "lightlab/global/pathtrace.h"
#include "lightlab/global/photon.h"
#include "lightlab/global/radiosity.h"
#include "overlay.h"
#include "script.h"

namespace lightlab::studio {
namespace {

enum Way : std::size_t { kLocal, kRadiosity, kPath, kPhotons, kWays };
constexpr std::array<const char*, kWays> kWayIds = {"local", "radiosity", "path", "photons"};
constexpr std::array<const char*, kWays> kWayTitles = {
    "Local (OpenGL): ambient for interreflection", "Radiosity: progressive refinement",
    "Path traced: the reference", "Photon map: the photons"};
constexpr int kSize = 340;
// The studio's photon counts (the scene's defaults take seconds): enough to see where they land.
constexpr int kStudioPhotons = 20000;
// How long a frame may shoot for before the partial solution is drawn.
constexpr double kShootMilliseconds = 25.0;

// Where the Cornell box scenes are: $LIGHTLAB_EXAMPLES_DIR, else the source tree's examples/.
std::string cornellBoxPath(bool glass) {
  const char* env = std::getenv("LIGHTLAB_EXAMPLES_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : LIGHTLAB_EXAMPLES_DIR;
  return dir + (glass ? "/scenes/cornell_box_glass.json" : "/scenes/cornell_box.json");
}

class InterreflectionDemo final : public Demo {
 public:
  InterreflectionDemo() { reset(); }

  std::string_view id() const override { return "interreflection"; }
  std::string_view title() const override { return "Diffuse interreflection (radiosity)"; }
  std::size_t viewCount() const override { return kWays; }
  View& view(std::size_t i) override { return views_[std::min<std::size_t>(i, kWays - 1)]; }
  const Scene& sceneOfView(std::size_t i) const override {
    return i == kLocal ? local_ : radiosityScene_;  // the global views draw the same scene
  }
  const SceneSources& sourcesOfView(std::size_t) const override { return sources_; }
  std::vector<Param> params() const override { return lightingParams(base_, kLeftWall); }
  Scene& paramScene() override { return base_; }

  void reset() override {
    glass_ = false;
    load();
  }

  void load() {
    error_.clear();
    photonMapper_.reset();
    tracer_.reset();
    try {
      SceneFile file = loadSceneFileWithSources(cornellBoxPath(glass_));
      base_ = std::move(file.scene);
      sources_ = std::move(file.sources);
    } catch (const std::exception& e) {
      error_ = fmt::format("the Cornell box scene could not be loaded: {}", e.what());
      base_ = Scene();
      sources_ = SceneSources();
    }
    base_.width = base_.height = kSize;
    findWalls();
    // The published camera, as an orbit about the box's centre: yaw 180° looks down +z.
    orbit_ = OrbitCamera{};
    orbit_.maxDistance = 5000.0f;
    orbit_.target = glm::vec3(278.0f, 273.0f, 279.6f);
    orbit_.yawDegrees = 180.0f;
    orbit_.pitchDegrees = 0.0f;
    orbit_.distance = 1079.6f;
    playing_ = true;
    solveAgain_ = true;
    updateCamera();
  }

  bool command(std::span<const std::string> t) override {
    if (t[0] == "orbit") {
      orbit_.setFromCommand(t);
      updateCamera();
      return true;
    }
    if (t[0] == "radiosity") {  // radiosity play|pause|restart|step N
      if (t.size() == 2 && (t[1] == "play" || t[1] == "pause")) {
        playing_ = t[1] == "play";
      } else if (t.size() == 2 && t[1] == "restart") {
        solveAgain_ = true;
        dirty_ = true;
      } else if (t.size() == 3 && t[1] == "step") {
        const float n = scriptNumber("radiosity step", t[2]);
        if (!(n >= 1.0f && n <= 1e6f) || n != std::floor(n)) {
          throw std::invalid_argument(
              fmt::format("radiosity step: {} is not a whole number in [1, 1000000]", t[2]));
        }
        playing_ = false;
        pendingShots_ += std::size_t(n);
      } else {
        throw std::invalid_argument("radiosity: expected play, pause, restart or step N");
      }
      return true;
    }
    if (t[0] == "box") {  // box plain|glass: the Cornell box, or with the glass sphere
      if (t.size() != 2 || (t[1] != "plain" && t[1] != "glass")) {
        throw std::invalid_argument("box: expected plain or glass");
      }
      glass_ = t[1] == "glass";
      load();
      return true;
    }
    if (t[0] == "wall") {  // wall left|right R G B: the wall's reflectance
      if (t.size() != 5 || (t[1] != "left" && t[1] != "right")) {
        throw std::invalid_argument("wall: expected left|right R G B (each in [0, 1])");
      }
      glm::vec3 rho;
      for (int c = 0; c < 3; ++c) {
        rho[c] = scriptNumber("wall", t[std::size_t(2 + c)]);
        if (!(rho[c] >= 0.0f && rho[c] <= 1.0f)) {
          throw std::invalid_argument(
              fmt::format("wall: {} is outside [0, 1]", t[std::size_t(2 + c)]));
        }
      }
      setWall(t[1] == "left" ? kLeftWall : kRightWall, rho);
      return true;
    }
    return false;
  }

  void ui(DemoContext& ctx) override {
    if (!error_.empty()) {
      ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", error_.c_str());
      ImGui::TextDisabled(
          "Set LIGHTLAB_EXAMPLES_DIR to the directory that holds "
          "scenes/cornell_box.json.");
      return;
    }
    render(ctx);
    bool moved = false;
    for (std::size_t i = 0; i < kWays; ++i) {
      if (i > 0) ImGui::SameLine();
      ImGui::BeginGroup();
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted(kWayTitles[i]);
      const ShownView shown = showView(views_[i], kWayIds[i], &orbit_, &moved);
      if (i == kRadiosity) {
        outlineShooter(shown);
        progress();
      } else if (i == kPath && tracer_) {
        const global::PathTraceStats& st = tracer_->stats();
        ImGui::Text("%d paths a pixel, %.1f M rays/s", tracer_->samples(),
                    st.raysPerSecond() * 1e-6);
      } else if (i == kPhotons) {
        drawPhotons(shown);
      }
      ImGui::EndGroup();
    }
    if (moved) updateCamera();
    ImGui::Separator();
    panel();
  }

 private:
  static constexpr std::size_t kLeftWall = 4, kRightWall = 3;  // cornell_box.json's order

  // The walls by name (the scene's objects "left_wall" and "right_wall").
  void findWalls() {
    walls_ = {kLeftWall, kRightWall};
    for (std::size_t i = 0; i < base_.objects.size(); ++i) {
      if (base_.objects[i].name == "left_wall") walls_[0] = i;
      if (base_.objects[i].name == "right_wall") walls_[1] = i;
    }
  }
  std::size_t wall(std::size_t which) const { return walls_[which == kLeftWall ? 0 : 1]; }

  // A Lambertian wall: ambient and diffuse reflectance the same (as the script writes them).
  void setWall(std::size_t which, const glm::vec3& rho) {
    const std::size_t i = wall(which);
    if (i >= base_.objects.size()) return;
    for (Material* m : {&base_.objects[i].front, &base_.objects[i].back}) {
      m->setAmbient(glm::vec4(rho, 1.0f));
      m->setDiffuse(glm::vec4(rho, 1.0f));
    }
    solveAgain_ = true;
    dirty_ = true;
  }

  // The scenes of both views when something changed; the solver started again when the scene's
  // light changed (not for a camera move: the solution is view-independent); then, while it
  // plays, shots for up to kShootMilliseconds a frame and the partial solution drawn.
  void render(DemoContext& ctx) {
    if (dirty_) {
      local_ = base_;
      local_.shadows.mode = ShadowMode::Off;
      radiosityScene_ = base_;
      // The light quad emits: the spot light standing in for it in the local model is off.
      if (!radiosityScene_.lighting.lights.empty()) {
        radiosityScene_.lighting.lights[0].setEnabled(false);
      }
      views_[kLocal].render(local_, ctx.renderers);
      if (solveAgain_ || changesTheSolution(solvedFrom_, radiosityScene_)) {
        solvedFrom_ = radiosityScene_;
        try {
          solver_.emplace(radiosityScene_, radiosityScene_.radiosity);
        } catch (const std::exception& e) {
          error_ = fmt::format("radiosity: {}", e.what());
          solver_.reset();
          dirty_ = false;
          return;
        }
        history_.clear();
        history_.push_back(1.0f);
        solveAgain_ = false;
      }
      dirty_ = false;
      redraw_ = true;
      startPathTracer();
      photonsStale_ = true;
    }
    pathTrace();
    if (photonsStale_) tracePhotons(ctx);
    if (!solver_) return;
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
      return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
          .count();
    };
    while (!solver_->done() &&
           (pendingShots_ > 0 || (playing_ && elapsed() < kShootMilliseconds))) {
      solver_->step(1);
      if (pendingShots_ > 0) --pendingShots_;
      history_.push_back(float(solver_->unshotFraction()));
      redraw_ = true;
      if (elapsed() > 4.0 * kShootMilliseconds) break;  // a long step queue: keep the UI alive
    }
    if (solver_->done()) pendingShots_ = 0;
    if (!redraw_) return;
    global::RadiositySolution solution = solver_->solution();
    global::exposeRadiosity(solution, radiosityScene_.toneMap.exposure);
    display_ = global::radiosityDisplayScene(radiosityScene_, solution, radiosityScene_.radiosity);
    display_.toneMap.exposure = 1.0f;  // applied to the vertex radiosities above
    views_[kRadiosity].render(display_, ctx.renderers);
    redraw_ = false;
  }

  // The path tracer starts again for any change (its picture depends on the view too).
  void startPathTracer() {
    try {
      tracer_ = std::make_unique<global::PathTracer>(radiosityScene_, radiosityScene_.pathtrace);
    } catch (const std::exception& e) {
      error_ = fmt::format("path tracer: {}", e.what());
      tracer_.reset();
    }
  }

  // One more path a pixel a frame, until the scene's samples per pixel.
  void pathTrace() {
    if (!tracer_ || tracer_->samples() >= radiosityScene_.pathtrace.samples) return;
    tracer_->addSamples(1);
    const global::PathTraceStats& st = tracer_->stats();
    views_[kPath].show(toneMap(tracer_->image(), radiosityScene_.toneMap),
                       1e3 * st.traceSeconds / std::max(1, tracer_->samples()),
                       fmt::format("{} paths a pixel", tracer_->samples()));
  }

  // The photons of both maps (fewer than the scene's defaults), drawn over the local picture
  // dimmed; traced again when the scene changes (not when the camera moves: they are where they
  // landed).
  void tracePhotons(DemoContext& ctx) {
    photonsStale_ = false;
    if (changesTheSolution(photonsFrom_, radiosityScene_) || photonMapper_ == nullptr) {
      photonMapper_.reset();  // it reads photonsFrom_, replaced next
      photonsFrom_ = radiosityScene_;
      PhotonSettings settings = photonsFrom_.photon;
      settings.globalPhotons = kStudioPhotons;
      settings.causticPhotons = glass_ ? kStudioPhotons : 0;
      try {
        photonMapper_ = std::make_unique<global::PhotonMapper>(photonsFrom_, settings);
        photons_ = photonMapper_->photons(global::PhotonMapKind::Global);
        caustic_ = photonMapper_->photons(global::PhotonMapKind::Caustic);
        // Eye space of the scene they were traced in, to world space (the camera moves later).
        const glm::mat4 worldFromEye = glm::inverse(photonsFrom_.camera.viewFromWorld);
        for (auto* list : {&photons_, &caustic_}) {
          for (global::PhotonMapper::StoredPhoton& ph : *list) {
            ph.pEye = glm::vec3(worldFromEye * glm::vec4(ph.pEye, 1.0f));
          }
        }
      } catch (const std::exception& e) {
        error_ = fmt::format("photon mapping: {}", e.what());
        photonMapper_.reset();
        return;
      }
    }
    Scene dim = local_;
    dim.lighting.model.setAmbient(glm::vec4(0.02f, 0.02f, 0.02f, 1.0f));
    if (!dim.lighting.lights.empty()) {
      Light& l = dim.lighting.lights[0];
      l.setDiffuse(l.diffuse() * 0.25f);
    }
    views_[kPhotons].render(dim, ctx.renderers);
  }

  // Each photon a dot at its world position, coloured by its power's hue; caustic photons
  // brighter and larger.
  void drawPhotons(const ShownView& shown) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->PushClipRect(shown.origin,
                       ImVec2(shown.origin.x + shown.size.x, shown.origin.y + shown.size.y), true);
    const Projector proj = projectorFor(local_, shown.origin, shown.size);
    auto dots = [&](const std::vector<global::PhotonMapper::StoredPhoton>& ps, float size,
                    int alpha) {
      for (const global::PhotonMapper::StoredPhoton& ph : ps) {
        const auto s = proj.toScreen(ph.pEye);
        if (!s) continue;
        const float m = std::max({ph.power.r, ph.power.g, ph.power.b, 1e-12f});
        const glm::vec3 c = ph.power / m;
        list->AddRectFilled(ImVec2(s->x, s->y), ImVec2(s->x + size, s->y + size),
                            IM_COL32(int(255 * c.r), int(255 * c.g), int(255 * c.b), alpha));
      }
    };
    dots(photons_, 1.0f, 160);
    dots(caustic_, 1.5f, 255);
    list->PopClipRect();
    ImGui::Text("%zu global photons, %zu caustic", photons_.size(), caustic_.size());
  }

  // What the solution depends on: the lights, the materials, the radiosity settings — not the
  // camera (a `set` from a script changes any of them).
  static bool changesTheSolution(const Scene& a, const Scene& b) {
    if (a.lighting != b.lighting || a.radiosity != b.radiosity ||
        a.objects.size() != b.objects.size()) {
      return true;
    }
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      const Object &p = a.objects[i], &q = b.objects[i];
      if (p.front != q.front || p.back != q.back || p.mesh != q.mesh ||
          p.worldFromObject != q.worldFromObject) {
        return true;
      }
    }
    return false;
  }

  // The last shooter's triangle, outlined in yellow on the radiosity picture.
  void outlineShooter(const ShownView& shown) {
    if (!solver_ || solver_->done()) return;
    const std::optional<global::RadiosityShooter> s = solver_->lastShooter();
    if (!s) return;
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->PushClipRect(shown.origin,
                       ImVec2(shown.origin.x + shown.size.x, shown.origin.y + shown.size.y), true);
    const Projector proj = projectorFor(display_, shown.origin, shown.size);
    for (int k = 0; k < 3; ++k) {
      proj.line(list, s->cornersWorld[std::size_t(k)], s->cornersWorld[std::size_t((k + 1) % 3)],
                IM_COL32(255, 230, 120, 255), 2.0f);
    }
    list->PopClipRect();
    if (const auto c =
            proj.toScreen((s->cornersWorld[0] + s->cornersWorld[1] + s->cornersWorld[2]) / 3.0f)) {
      remember("shooter", ImVec2(c->x - 1, c->y - 1), ImVec2(c->x + 1, c->y + 1));
    }
  }

  // Shots, the unshot power and its fall (log10 of the unshot fraction), the elements.
  void progress() {
    if (!solver_) return;
    const global::RadiosityStats st = solver_->stats();
    ImGui::Text("%zu shots, unshot %.3f %%%s", solver_->shots(), 100.0 * solver_->unshotFraction(),
                solver_->done() ? ": converged" : "");
    ImGui::Text("%zu elements, %.2f s", st.elements, st.seconds);
    std::vector<float> logs(history_.size());
    std::transform(history_.begin(), history_.end(), logs.begin(),
                   [](float f) { return std::log10(std::max(f, 1e-6f)); });
    ImGui::PlotLines("##unshot", logs.data(), int(logs.size()), 0, "log10 unshot power / emitted",
                     -4.0f, 0.0f, ImVec2(float(kSize), 60.0f));
  }

  void panel() {
    if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
    ImGui::SameLine();
    if (ImGui::Button("Step")) {
      playing_ = false;
      ++pendingShots_;
    }
    ImGui::SameLine();
    if (ImGui::Button("Restart")) {
      solveAgain_ = true;
      dirty_ = true;
    }
    ImGui::SameLine();
    if (ImGui::Checkbox("glass sphere", &glass_)) load();
    for (std::size_t which : {kLeftWall, kRightWall}) {
      const std::size_t i = wall(which);
      if (i >= base_.objects.size()) continue;
      ImGui::SameLine();
      glm::vec3 rho(base_.objects[i].front.diffuse());
      ImGui::SetNextItemWidth(220);
      if (ImGui::ColorEdit3(which == kLeftWall ? "left wall" : "right wall", &rho.x,
                            ImGuiColorEditFlags_Float)) {
        setWall(which, glm::clamp(rho, glm::vec3(0.0f), glm::vec3(1.0f)));
      }
    }
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled(
        "Progressive radiosity (Cohen, Chen, Wallace & Greenberg 1988): the patch with the most "
        "unshot power shoots it to every element vertex it sees (form factors exact per polygon, "
        "visibility by shadow rays), and the picture shows the solution so far, with the power "
        "not yet shot spread as an ambient term. The light quad shoots first, then the walls "
        "it lit: the ceiling, dark in the local model, fills with light, and the red and green "
        "walls bleed onto the floor and the blocks. Change a wall's colour and watch the "
        "bleeding follow; drag to orbit (the solution does not depend on the view). The path "
        "tracer (next-event estimation, MIS, Russian roulette) is the unbiased reference both "
        "converge to, a path per pixel per frame; the photon map's photons are drawn where they "
        "landed (with the glass sphere, its caustic photons bright under it).");
    ImGui::PopTextWrapPos();
  }

  void updateCamera() {
    orbit_.apply(base_.camera);
    local_.camera = base_.camera;
    radiosityScene_.camera = base_.camera;
    display_.camera = base_.camera;
    dirty_ = true;  // only drawn again: the solver is kept
  }

  Scene base_, local_, radiosityScene_, display_, solvedFrom_;
  SceneSources sources_;
  std::array<View, kWays> views_;
  std::array<std::size_t, 2> walls_{kLeftWall, kRightWall};
  std::optional<global::RadiositySolver> solver_;
  std::unique_ptr<global::PathTracer> tracer_;
  Scene photonsFrom_;  // the scene the photon mapper reads (it must outlive it)
  std::unique_ptr<global::PhotonMapper> photonMapper_;
  std::vector<global::PhotonMapper::StoredPhoton> photons_, caustic_;
  bool photonsStale_ = true;
  bool glass_ = false;
  std::vector<float> history_;
  std::size_t pendingShots_ = 0;
  bool playing_ = true;
  bool solveAgain_ = true;
  bool redraw_ = false;
  OrbitCamera orbit_;
  std::string error_;
};

}  // namespace

std::unique_ptr<Demo> makeInterreflectionDemo() {
  return std::make_unique<InterreflectionDemo>();
}

}  // namespace lightlab::studio
