// The studio: the three demos in one window, the toolbar they share (demo, renderer GPU/CPU,
// difference view, reset, screenshot, frame time), the status line, and the script runner that
// drives it all through the same code paths as the widgets. Needs a current GL 3.3 core context
// and an initialised ImGui (main.cpp).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "demos/demo.h"
#include "lightlab/gpu/renderer.h"
#include "script.h"

namespace lightlab::studio {

struct StudioOptions {
  std::string demo = "lights";  ///< lights | positioning | shading | global
  RendererKind renderer = RendererKind::Gpu;
  std::vector<ScriptCommand> script;
  std::string scriptName;        ///< for messages
  bool quitAfterScript = false;  ///< close when the script ends (else stay interactive)
};

/// The keyboard shortcuts and mouse gestures, as the help window and --help list them.
std::string shortcutHelp();

class Studio {
 public:
  /// Throws std::invalid_argument for an unknown demo name.
  explicit Studio(StudioOptions options);
  ~Studio();

  /// Runs the script's next commands, then builds this frame's UI (rendering views as needed).
  void frame(int windowWidth, int windowHeight);
  /// After the UI has been drawn into the back buffer, before swapping: takes a pending window
  /// screenshot. Call once per frame.
  void afterRender(int framebufferWidth, int framebufferHeight);

  bool quitRequested() const { return quit_; }
  /// 0, or 2 after a script error (printed to stderr as "script:line: message").
  int exitCode() const { return exitCode_; }

  /// Runs one script command now (as the script runner does). Throws std::invalid_argument.
  void execute(const std::vector<std::string>& tokens);

 private:
  void runScript();
  void toolbar();
  void shortcuts();
  void screenshot();
  Demo& demo() { return *demos_[current_]; }
  void screenshotView(const std::string& file, std::size_t index);
  // The pieces of execute(), one per group of script commands: each runs `tokens` and returns
  // true when its first token names a command of its group, or returns false having done nothing.
  bool executeRendering(const std::vector<std::string>& tokens);  // demo, renderer, difference
  bool executeParameter(const std::vector<std::string>& tokens);  // set, print, echo, locate
  bool executeControl(const std::vector<std::string>& tokens);    // frames, reset, quit
  bool executeFile(const std::vector<std::string>& tokens);  // screenshot, save-scene, save-code

  std::unique_ptr<gpu::Renderer> gpu_;
  std::vector<std::unique_ptr<Demo>> demos_;
  std::size_t current_ = 0;
  DemoContext context_;
  StudioOptions options_;
  std::size_t next_ = 0;  // next script command
  int waitFrames_ = 0;    // `frames N`
  int framesSinceChange_ = 0;
  std::optional<std::string> pendingWindowShot_;
  bool quit_ = false;
  int exitCode_ = 0;
  std::chrono::steady_clock::time_point lastFrame_{};
  double frameMs_ = 0.0;
  int shotCounter_ = 0;
  bool showHelp_ = false;
  std::optional<std::string> afterShot_;  // the status message of the pending window shot
};

}  // namespace lightlab::studio
