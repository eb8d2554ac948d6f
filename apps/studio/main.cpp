// lightlab-studio: the lecture's demos in a window (GLFW + Dear ImGui, OpenGL 3.3 core through
// libepoxy). `--script FILE` drives it from a file of commands (tests, screenshots for the docs);
// see `--help-script`.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "key_events.h"
#include "lightlab/scene/input_error.h"
#include "lightlab/scene/lighting_json.h"
#include "studio.h"

namespace {

std::string glfwError;

void onGlfwError(int code, const char* text) {
  glfwError = fmt::format("{} (GLFW error 0x{:x})", text, code);
}

void loadFonts() {
  ImGuiIO& io = ImGui::GetIO();
  const char* sans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  const char* mono = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x00B0, 0x00B7, 0x2013, 0x2014, 0x2190,
                                   0x2193, 0x2212, 0x2212, 0x221E, 0x221E, 0x2264, 0x2265,
                                   0x00B2, 0x00B2, 0x00D7, 0x00D7, 0x03B8, 0x03B8, 0};
  if (std::filesystem::exists(sans)) io.Fonts->AddFontFromFileTTF(sans, 15.0f, nullptr, ranges);
  if (std::filesystem::exists(mono)) io.Fonts->AddFontFromFileTTF(mono, 14.0f, nullptr, ranges);
}

// What the command line asks for.
struct CommandLine {
  lightlab::studio::StudioOptions options;
  int width = 0, height = 0;  // the window's, in screen coordinates
  double timeout = 0.0;       // seconds; 0 = never
};

/// Parses argv into `out`. Returns the exit status when the program ends here (after --help or
/// --help-script: 0; bad input: 2, with the message printed), or nullopt to go on.
std::optional<int> parseCommandLine(int argc, char** argv, CommandLine& out) {
  using namespace lightlab;
  CLI::App app{
      "lightlab-studio: the lecture's lighting demos — lights & materials, light positioning, "
      "shading models, shadows and ray tracing, radiosity — drawn by lightlab's GPU renderer "
      "(OpenGL 3.3) or its CPU renderer.",
      "lightlab-studio"};
  std::string demo = "lights", renderer = "gpu", scriptFile, size = "1500x900";
  bool helpScript = false, quitAfter = false;
  double timeout = 0.0;
  app.add_option("--demo", demo, "The demo to start in")
      ->check(CLI::IsMember({"lights", "positioning", "shading", "global", "interreflection"}));
  app.add_option("--renderer", renderer, "Which renderer draws the views")
      ->check(CLI::IsMember({"gpu", "cpu"}));
  app.add_option("--script", scriptFile, "Run the commands in FILE (see --help-script)");
  app.add_flag("--quit-after-script", quitAfter, "Close when the script has run");
  app.add_option("--size", size, "Window size WxH")->default_val("1500x900");
  app.add_option("--timeout", timeout, "Give up (exit status 3) after this many seconds; 0 = never")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--help-script", helpScript, "List the script commands and exit");
  app.footer("\n" + studio::shortcutHelp());
  CLI11_PARSE(app, argc, argv);
  if (helpScript) {
    std::fputs(studio::scriptHelp().c_str(), stdout);
    return 0;
  }
  int width = 0, height = 0;
  if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 320 || height < 240 ||
      width > 8192 || height > 8192) {
    std::fprintf(stderr,
                 "lightlab-studio: --size %s: expected WxH, each in [320, 8192] x [240, 8192]\n",
                 size.c_str());
    return 2;
  }
  out.width = width;
  out.height = height;
  out.timeout = timeout;

  studio::StudioOptions& options = out.options;
  options.demo = demo;
  options.renderer = renderer == "cpu" ? studio::RendererKind::Cpu : studio::RendererKind::Gpu;
  options.quitAfterScript = quitAfter;
  if (!scriptFile.empty()) {
    try {
      options.script = studio::parseScript(readInputFile(scriptFile), scriptFile);
      options.scriptName = scriptFile;
    } catch (const InputError& e) {
      std::fprintf(stderr, "lightlab-studio: %s\n", e.what());
      return 2;
    }
  }
  return std::nullopt;
}

/// Initialises GLFW and opens a width x height window with a current OpenGL 3.3 core context.
/// Returns nullptr (with the reason printed, GLFW terminated) when there is no display or no
/// such context.
GLFWwindow* openWindow(int width, int height) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "lightlab-studio: cannot open a window: %s\n  (no display? run it on a desktop, "
                 "or headless under xvfb-run)\n",
                 glfwError.c_str());
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "lightlab studio", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "lightlab-studio: cannot create an OpenGL 3.3 core window: %s\n",
                 glfwError.c_str());
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  return window;
}

/// The key events of the window, held for ImGui a change of a key a frame (key_events.h).
lightlab::studio::KeyEvents keyEvents;
void queueKey(GLFWwindow*, int key, int scancode, int action, int mods) {
  keyEvents.push({key, scancode, action, mods});
}

/// Starts Dear ImGui on `window` (its GLFW and OpenGL 3 backends, the fonts, no ini file).
void startImGui(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the same layout every start (and in tests)
  ImGui::StyleColorsDark();
  loadFonts();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  // Over the backend's key callback (it is called from drawFrame, a key change a frame).
  glfwSetKeyCallback(window, queueKey);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

/// Ends what startImGui and openWindow began.
void closeWindow(GLFWwindow* window) {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
}

/// One frame: events, the studio's UI, drawn and swapped into `window`.
void drawFrame(GLFWwindow* window, lightlab::studio::Studio& studio) {
  glfwPollEvents();
  keyEvents.deliver([window](const lightlab::studio::KeyEvents::Event& e) {
    ImGui_ImplGlfw_KeyCallback(window, e.key, e.scancode, e.action, e.mods);
  });
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  int w = 0, h = 0;
  glfwGetWindowSize(window, &w, &h);
  studio.frame(w, h);
  ImGui::Render();
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window, &fw, &fh);
  glViewport(0, 0, fw, fh);
  glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  studio.afterRender(fw, fh);
  glfwSwapBuffers(window);
}

/// Runs the studio in `window` until it or the window closes. Returns the exit status: 2 when the
/// studio cannot start (bad demo), 3 past `timeout` seconds (> 0), else the studio's.
int runStudio(GLFWwindow* window, const CommandLine& line) {
  std::unique_ptr<lightlab::studio::Studio> studio;
  try {
    studio = std::make_unique<lightlab::studio::Studio>(line.options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lightlab-studio: %s\n", e.what());
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(window) && !studio->quitRequested()) {
    if (line.timeout > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            line.timeout) {
      std::fprintf(stderr, "lightlab-studio: gave up after --timeout %g s\n", line.timeout);
      return 3;
    }
    drawFrame(window, *studio);
  }
  return studio->exitCode();
}

}  // namespace

int main(int argc, char** argv) {
  CommandLine line;
  if (const std::optional<int> done = parseCommandLine(argc, argv, line)) return *done;
  GLFWwindow* window = openWindow(line.width, line.height);
  if (window == nullptr) return 1;
  startImGui(window);
  const int status = runStudio(window, line);
  closeWindow(window);
  return status;
}
