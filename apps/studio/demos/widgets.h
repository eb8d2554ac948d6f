// Widgets the demos share: a parameter drawn as the OpenGL call that sets it (its numbers
// editable in place, its range and help on hover), a rendered view with an orbit camera and its
// frame time, and small text helpers.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <imgui.h>

#include "demos/demo.h"
#include "orbit.h"

namespace lightlab::studio {

/// Draws `param` as "glLightfv(GL_LIGHT0, GL_DIFFUSE, [widgets]);" and sets it on `scene`
/// through Param::set, as a script's `set` does. True when the value changed. Rejected values
/// (outside the range) leave the scene unchanged and say why on the status line.
bool paramWidget(const Param& param, Scene& scene, DemoContext& context);

/// Drag fields apply while dragged; typed into (double-click or ctrl+click), they apply on Enter
/// or focus loss, and Esc drops what was typed (`*cancelled` then true). Call after a numeric
/// widget with what it returned and its value; `key` names the widget (one field is typed into
/// at a time). True when `value` is to be applied now.
bool typedEdit(const std::string& key, bool changed, std::vector<float>& value,
               bool* cancelled = nullptr);

/// Where the widget of parameter `key` (its path) or the view "view:ID" (showView's id) was laid
/// out in the last frame: x, y, width, height in window pixels; nullopt when it was not drawn.
std::optional<std::array<float, 4>> laidOut(std::string_view key);
/// Records where `key` was drawn this frame (for laidOut).
void remember(const std::string& key, ImVec2 min, ImVec2 max);

/// Where a view was drawn on screen, for overlays.
struct ShownView {
  ImVec2 origin{0, 0};
  ImVec2 size{0, 0};
  bool hovered = false;
};

/// Shows `view` at its pixel size with a caption of who drew it and how long it took. Dragging
/// with the left button turns `orbit` (if given) and the wheel zooms; returns true in `moved`.
ShownView showView(View& view, const char* id, OrbitCamera* orbit, bool* moved);

/// A monospace block of code, lines starting with `highlight` drawn in colour.
void codeBlock(const std::string& text, std::string_view highlight = {});

/// Sets every object's materials from objects[0] (a loaded model's parts share one material).
void shareMaterial(Scene& scene);

}  // namespace lightlab::studio
