// The studio's demos. Each draws its own views and panels inside the studio window, owns its
// scenes, lists the parameters scripts can set, and answers its own script commands. Shared
// widgets (a parameter as its OpenGL call, a view with an orbit camera) live in widgets.h.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lightlab/scene/scene_json.h"
#include "params.h"
#include "view.h"

namespace lightlab::studio {

/// What every demo shares with the studio in a frame.
struct DemoContext {
  Renderers renderers;
  std::string status;  ///< the last message shown in the status line (errors included)
  bool statusIsError = false;
  void say(std::string message, bool error = false) {
    status = std::move(message);
    statusIsError = error;
  }
};

class Demo {
 public:
  virtual ~Demo() = default;
  /// The name scripts use: "lights", "positioning", "shading".
  virtual std::string_view id() const = 0;
  virtual std::string_view title() const = 0;
  /// One frame of the demo's UI; renders the views whose scene changed.
  virtual void ui(DemoContext& context) = 0;
  virtual std::size_t viewCount() const = 0;
  /// View i (after the frame that rendered it). i < viewCount().
  virtual View& view(std::size_t i) = 0;
  /// The scene view i shows, as save-scene writes it and save-code turns it into C.
  virtual const Scene& sceneOfView(std::size_t i) const = 0;
  /// Where that scene's objects came from (one source per object: shape and parameters, or
  /// model file), what save-scene writes them back as.
  virtual const SceneSources& sourcesOfView(std::size_t i) const = 0;
  /// The parameters `set` reaches, on the scene they act on.
  virtual std::vector<Param> params() const = 0;
  virtual Scene& paramScene() = 0;
  /// A demo-specific script command; false if the demo has no such command. Throws
  /// std::invalid_argument for bad arguments.
  virtual bool command(std::span<const std::string> tokens) = 0;
  /// Back to the demo's defaults.
  virtual void reset() = 0;
  /// Scenes changed outside the demo's widgets (a script's `set`): render again.
  void markDirty() { dirty_ = true; }

 protected:
  bool dirty_ = true;
};

std::unique_ptr<Demo> makeLightsMaterialsDemo();
std::unique_ptr<Demo> makeLightPositioningDemo();
std::unique_ptr<Demo> makeShadingModelsDemo();
std::unique_ptr<Demo> makeGlobalDemo();
std::unique_ptr<Demo> makeInterreflectionDemo();

}  // namespace lightlab::studio
