#include "studio.h"

#include <cstdio>
#include <stdexcept>
#include <utility>

#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include "demos/widgets.h"
#include "lightlab/codegen/codegen.h"
#include "lightlab/image/image_file.h"
#include "lightlab/image/png.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::studio {
namespace {

std::size_t indexArg(const std::vector<std::string>& t, std::size_t at, std::size_t count) {
  if (t.size() <= at) return 0;
  const int i = scriptInteger(t[0], t[at]);
  if (i < 0 || static_cast<std::size_t>(i) >= count) {
    throw std::invalid_argument(fmt::format("{}: view {} is outside [0, {}]", t[0], i, count - 1));
  }
  return static_cast<std::size_t>(i);
}

}  // namespace

std::string shortcutHelp() {
  return R"(Keys (when no text field is being typed into):
  1 2 3 4 5  the demos: lights & materials, light positioning, shading models, beyond the
             local model (shadows and ray tracing), diffuse interreflection (radiosity)
  r          reset the demo to its defaults
  g c        draw with the GPU / the CPU renderer
  d          the difference view |CPU - GPU| on or off
  s          screenshot: the view and the window as PNG in the working directory
  h F1       this help
  Esc        quit (in a text field: drop what was typed)
Mouse: drag a picture to orbit its camera, the wheel zooms; in the positioning demo's world
view and on the pictures of the beyond-the-local-model demo, drag the light's marker to move
the light. Double-click a number (or ctrl+click) to type
it: Enter or a click elsewhere applies it, Esc drops it; drag a number to change it at once.
)";
}

Studio::Studio(StudioOptions options) : options_(std::move(options)) {
  try {
    gpu_ = std::make_unique<gpu::Renderer>();
  } catch (const std::exception& e) {
    context_.say(
        fmt::format("GPU renderer unavailable ({}); drawing with the CPU renderer", e.what()),
        true);
    options_.renderer = RendererKind::Cpu;
  }
  context_.renderers.gpu = gpu_.get();
  context_.renderers.kind = options_.renderer;
  demos_.push_back(makeLightsMaterialsDemo());
  demos_.push_back(makeLightPositioningDemo());
  demos_.push_back(makeShadingModelsDemo());
  demos_.push_back(makeGlobalDemo());
  demos_.push_back(makeInterreflectionDemo());
  execute({"demo", options_.demo});
}

Studio::~Studio() {
  demos_.clear();  // views free their GL objects while the context is current
  gpu_.reset();
}

void Studio::execute(const std::vector<std::string>& t) {
  framesSinceChange_ = 0;
  if (executeRendering(t) || executeParameter(t) || executeControl(t) || executeFile(t)) return;
  if (!demo().command(t)) {
    throw std::invalid_argument(
        fmt::format("unknown command \"{}\" for the {} demo (see lightlab-studio --help-script)",
                    t[0], demo().id()));
  }
  demo().markDirty();
}

bool Studio::executeRendering(const std::vector<std::string>& t) {
  const std::string& c = t[0];
  if (c == "demo") {
    if (t.size() != 2)
      throw std::invalid_argument(
          "demo: expected lights, positioning, shading, global or interreflection");
    for (std::size_t i = 0; i < demos_.size(); ++i) {
      if (demos_[i]->id() == t[1]) {
        current_ = i;
        demos_[i]->markDirty();
        return true;
      }
    }
    throw std::invalid_argument(fmt::format(
        "demo: \"{}\" is not lights, positioning, shading, global or interreflection", t[1]));
  }
  if (c == "renderer") {
    if (t.size() != 2 || (t[1] != "gpu" && t[1] != "cpu")) {
      throw std::invalid_argument("renderer: expected gpu or cpu");
    }
    if (t[1] == "gpu" && gpu_ == nullptr) {
      throw std::invalid_argument("renderer: the GPU renderer is unavailable in this session");
    }
    context_.renderers.kind = t[1] == "gpu" ? RendererKind::Gpu : RendererKind::Cpu;
    for (auto& d : demos_) d->markDirty();
    return true;
  }
  if (c == "difference") {
    if (t.size() != 2 || (t[1] != "on" && t[1] != "off")) {
      throw std::invalid_argument(fmt::format("{}: expected on or off", c));
    }
    const bool on = t[1] == "on";
    if (on && gpu_ == nullptr) {
      throw std::invalid_argument("difference: needs the GPU renderer, unavailable here");
    }
    context_.renderers.difference = on;
    for (auto& d : demos_) d->markDirty();
    return true;
  }
  return false;
}

bool Studio::executeParameter(const std::vector<std::string>& t) {
  const std::string& c = t[0];
  if (c == "set") {
    if (t.size() < 3) throw std::invalid_argument("set: expected PATH VALUE...");
    const std::vector<Param> ps = demo().params();
    const Param* p = findParam(ps, t[1]);
    if (p == nullptr) {
      throw std::invalid_argument(
          fmt::format("set: the {} demo has no parameter \"{}\"", demo().id(), t[1]));
    }
    setFromTokens(demo().paramScene(), *p, std::span<const std::string>(t).subspan(2));
    demo().markDirty();
    return true;
  }
  if (c == "print") {
    if (t.size() != 2) throw std::invalid_argument("print: expected PATH");
    const std::vector<Param> ps = demo().params();
    const Param* p = findParam(ps, t[1]);
    if (p == nullptr) throw std::invalid_argument(fmt::format("print: no parameter \"{}\"", t[1]));
    std::printf("%s = %s\n", p->path.c_str(), formatValue(demo().paramScene(), *p).c_str());
    std::fflush(stdout);
    return true;
  }
  if (c == "echo") {
    std::string line;
    for (std::size_t i = 1; i < t.size(); ++i) line += (i > 1 ? " " : "") + t[i];
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
    return true;
  }
  if (c == "locate") {
    if (t.size() != 2) throw std::invalid_argument("locate: expected PATH or view:ID");
    const auto r = laidOut(t[1]);
    if (!r) {
      throw std::invalid_argument(
          fmt::format("locate: \"{}\" was not drawn in the last frame", t[1]));
    }
    std::printf("%s\n", fmt::format("{} {:.0f} {:.0f} {:.0f} {:.0f}", t[1], (*r)[0], (*r)[1],
                                    (*r)[2], (*r)[3])
                            .c_str());
    std::fflush(stdout);
    return true;
  }
  return false;
}

bool Studio::executeControl(const std::vector<std::string>& t) {
  const std::string& c = t[0];
  if (c == "frames") {
    waitFrames_ = t.size() > 1 ? std::max(0, scriptInteger("frames", t[1])) : 1;
    return true;
  }
  if (c == "reset") {
    demo().reset();
    return true;
  }
  if (c == "quit") {
    quit_ = true;
    return true;
  }
  return false;
}

bool Studio::executeFile(const std::vector<std::string>& t) {
  const std::string& c = t[0];
  if (c == "screenshot") {
    if (t.size() < 3) throw std::invalid_argument("screenshot: expected view|window FILE [N]");
    if (t[1] == "window") {
      pendingWindowShot_ = t[2];
    } else if (t[1] == "view") {
      screenshotView(t[2], indexArg(t, 3, demo().viewCount()));
    } else {
      throw std::invalid_argument("screenshot: expected view or window");
    }
    return true;
  }
  if (c == "save-scene") {
    if (t.size() < 2) throw std::invalid_argument("save-scene: expected FILE [N]");
    const Scene& s = demo().sceneOfView(indexArg(t, 2, demo().viewCount()));
    writeFileAtomically(
        t[1],
        saveScene(s, demo().sourcesOfView(indexArg(t, 2, demo().viewCount()))).dump(2) + "\n");
    return true;
  }
  if (c == "save-code") {
    if (t.size() < 2) throw std::invalid_argument("save-code: expected FILE [N]");
    const Scene& s = demo().sceneOfView(indexArg(t, 2, demo().viewCount()));
    writeFileAtomically(t[1], codegen::cProgram(s));
    return true;
  }
  return false;
}

void Studio::screenshotView(const std::string& file, std::size_t index) {
  writeImage(demo().view(index).image(), file, /*keepAlpha=*/false);  // opaque, as the CLI
}

void Studio::runScript() {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return;
  }
  while (next_ < options_.script.size() && !quit_) {
    const ScriptCommand& cmd = options_.script[next_];
    // Screenshots wait until two frames have drawn the state the commands before them set
    // (ImGui lays out new widgets on their first frame).
    if (cmd.tokens[0] == "screenshot" && framesSinceChange_ < 2) return;
    try {
      const int since = framesSinceChange_;
      execute(cmd.tokens);
      if (cmd.tokens[0] == "screenshot") framesSinceChange_ = since;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s:%d: %s\n", options_.scriptName.c_str(), cmd.line, e.what());
      exitCode_ = 2;
      quit_ = true;
      return;
    }
    ++next_;
    if (waitFrames_ > 0 || pendingWindowShot_) return;
  }
  if (next_ >= options_.script.size() && options_.quitAfterScript && !options_.script.empty() &&
      !pendingWindowShot_) {
    quit_ = true;
  }
}

void Studio::toolbar() {
  for (std::size_t i = 0; i < demos_.size(); ++i) {
    if (i > 0) ImGui::SameLine();
    const bool active = i == current_;
    if (active)
      ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(std::string(demos_[i]->title()).c_str()))
      execute({"demo", std::string(demos_[i]->id())});
    if (active) ImGui::PopStyleColor();
  }
  ImGui::SameLine(0, 30);
  int kind = context_.renderers.kind == RendererKind::Gpu ? 0 : 1;
  ImGui::BeginDisabled(gpu_ == nullptr);
  if (ImGui::RadioButton("GPU", &kind, 0)) execute({"renderer", "gpu"});
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::RadioButton("CPU", &kind, 1)) execute({"renderer", "cpu"});
  ImGui::SameLine();
  bool diff = context_.renderers.difference;
  ImGui::BeginDisabled(gpu_ == nullptr);
  if (ImGui::Checkbox("difference |CPU - GPU|", &diff))
    execute({"difference", diff ? "on" : "off"});
  ImGui::EndDisabled();
  ImGui::SameLine(0, 30);
  if (ImGui::Button("Reset")) execute({"reset"});
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) screenshot();
  ImGui::SameLine();
  if (ImGui::Button("Help")) showHelp_ = !showHelp_;
  ImGui::SameLine(0, 30);
  ImGui::TextDisabled("frame %.1f ms", frameMs_);
}

void Studio::screenshot() {
  const std::string view = fmt::format("studio-{}-{}.png", demo().id(), shotCounter_);
  const std::string window = fmt::format("studio-{}-{}-window.png", demo().id(), shotCounter_);
  ++shotCounter_;
  try {
    screenshotView(view, 0);
    pendingWindowShot_ = window;
    // Said after the window shot is taken: it shows the window as it was when asked for.
    afterShot_ = fmt::format("wrote {} (the view) and {} (the window)", view, window);
  } catch (const std::exception& e) {
    context_.say(e.what(), true);
  }
}

void Studio::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  // Keys belong to a text field being typed into (Esc cancels it there), to an open popup
  // (Esc closes a combo), and to no one while ctrl/alt/super is held.
  if (io.WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId) || io.KeyCtrl ||
      io.KeyAlt || io.KeySuper) {
    return;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
    quit_ = true;
    return;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) showHelp_ = !showHelp_;
  // Characters, not key codes: the letter the keyboard layout types.
  for (const ImWchar c : io.InputQueueCharacters) {
    try {
      switch (c) {
        case '1':
        case '2':
        case '3':
        case '4':
        case '5':
          execute({"demo", std::string(demos_[static_cast<std::size_t>(c - '1')]->id())});
          break;
        case 'r':
          execute({"reset"});
          context_.say(fmt::format("{}: back to the defaults", demo().title()));
          break;
        case 'g':
          execute({"renderer", "gpu"});
          break;
        case 'c':
          execute({"renderer", "cpu"});
          break;
        case 'd':
          execute({"difference", context_.renderers.difference ? "off" : "on"});
          break;
        case 's':
          screenshot();
          break;
        case 'h':
        case '?':
          showHelp_ = !showHelp_;
          break;
        default:
          break;
      }
    } catch (const std::exception& e) {
      context_.say(e.what(), true);
    }
  }
}

void Studio::frame(int windowWidth, int windowHeight) {
  const auto now = std::chrono::steady_clock::now();
  if (lastFrame_.time_since_epoch().count() != 0) {
    frameMs_ = std::chrono::duration<double, std::milli>(now - lastFrame_).count();
  }
  lastFrame_ = now;
  runScript();
  // While a script runs, the pointer (wherever the X server left it) must not hover widgets:
  // screenshots show the state the script set, not a tooltip.
  ImGuiIO& io = ImGui::GetIO();
  if (next_ < options_.script.size()) {
    io.ConfigFlags |= ImGuiConfigFlags_NoMouse;
  } else {
    io.ConfigFlags &= ~ImGuiConfigFlags_NoMouse;
  }
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(
      ImVec2(static_cast<float>(windowWidth), static_cast<float>(windowHeight)));
  ImGui::Begin("lightlab studio", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings);
  shortcuts();
  toolbar();
  // The status line always takes its one line, so a message never moves the UI under it.
  ImGui::Separator();
  if (context_.statusIsError) {
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", context_.status.c_str());
  } else {
    ImGui::TextDisabled("%s", context_.status.empty() ? " " : context_.status.c_str());
  }
  remember("status", ImGui::GetItemRectMin(),
           ImVec2(static_cast<float>(windowWidth), ImGui::GetItemRectMax().y));
  try {
    demo().ui(context_);
  } catch (const std::exception& e) {
    context_.say(e.what(), true);
  }
  ImGui::End();
  if (showHelp_) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(windowWidth) * 0.5f, 80.0f),
                            ImGuiCond_Appearing, ImVec2(0.5f, 0.0f));
    ImGui::Begin("Help: keys and mouse", &showHelp_,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImFontAtlas* fonts = ImGui::GetIO().Fonts;  // the monospace font keeps the columns
    if (fonts->Fonts.Size > 1) ImGui::PushFont(fonts->Fonts[1]);
    ImGui::TextUnformatted(shortcutHelp().c_str());
    if (fonts->Fonts.Size > 1) ImGui::PopFont();
    ImGui::End();
  }
  ++framesSinceChange_;
}

void Studio::afterRender(int framebufferWidth, int framebufferHeight) {
  if (!pendingWindowShot_) return;
  std::vector<unsigned char> rgba(static_cast<std::size_t>(framebufferWidth) *
                                  static_cast<std::size_t>(framebufferHeight) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, framebufferWidth, framebufferHeight, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  Image shot = Image::fromBottomUp(rgba.data(), framebufferWidth, framebufferHeight);
  for (glm::u8vec4& p : shot.pixels()) p.a = 255;
  try {
    writeImage(shot, *pendingWindowShot_, /*keepAlpha=*/false);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", options_.scriptName.c_str(), e.what());
    exitCode_ = 2;
    quit_ = true;
  }
  pendingWindowShot_.reset();
  if (afterShot_) context_.say(*std::exchange(afterShot_, std::nullopt));
}

}  // namespace lightlab::studio
