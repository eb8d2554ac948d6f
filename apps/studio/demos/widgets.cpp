#include "demos/widgets.h"

#include <array>
#include <cfloat>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <imgui_internal.h>

namespace lightlab::studio {
namespace {

// The one text field being typed into (a drag field turned into text by a double-click or
// ctrl+click): its value waits here until Enter or focus loss, so typing 95 never applies 9.
struct PendingEdit {
  std::string key;
  ImGuiID id = 0;
  std::vector<float> value;
};
std::optional<PendingEdit> pending;

// Where each parameter widget and view was laid out, and in which frame (for `locate`).
struct Placed {
  ImVec2 min, max;
  int frame = -1;
};
std::map<std::string, Placed, std::less<>> placed;

ImTextureID textureId(unsigned texture) {
  return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture));
}

void helpTooltip(const Param& p) {
  if (ImGui::IsItemHovered()) {
    std::string range;
    if (p.kind == ParamKind::Scalar) {
      range = p.max == std::numeric_limits<float>::infinity()
                  ? fmt::format("\nvalid: >= {}", p.min)
                  : fmt::format("\nvalid: [{}, {}]", p.min, p.max);
    }
    ImGui::SetTooltip("%s\n%s%s\nscript: set %s ...", p.call.c_str(), p.help.c_str(), range.c_str(),
                      p.path.c_str());
  }
}

// The widget for p's value `v` (p.size floats, as p.get gives them): a colour editor, drag
// fields, a checkbox or a combo by p.kind. Returns whether the user changed `v` this frame.
bool valueWidget(const Param& p, std::vector<float>& v) {
  bool changed = false;
  const float width = p.kind == ParamKind::Color    ? 250.0f
                      : p.kind == ParamKind::Vector ? 230.0f
                                                    : 110.0f;
  ImGui::SetNextItemWidth(width);
  switch (p.kind) {
    case ParamKind::Color:
      changed =
          ImGui::ColorEdit4("##v", v.data(), ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
      break;
    case ParamKind::Vector:
      changed = p.size == 4   ? ImGui::DragFloat4("##v", v.data(), p.speed, 0.0f, 0.0f, "%.2f")
                : p.size == 3 ? ImGui::DragFloat3("##v", v.data(), p.speed, 0.0f, 0.0f, "%.2f")
                              : ImGui::DragFloat("##v", v.data(), p.speed);
      break;
    case ParamKind::Scalar:
      changed = ImGui::DragFloat("##v", v.data(), p.speed, p.min,
                                 p.max == std::numeric_limits<float>::infinity() ? FLT_MAX : p.max,
                                 "%.3f", ImGuiSliderFlags_AlwaysClamp);
      break;
    case ParamKind::Toggle: {
      bool on = v[0] != 0.0f;
      changed = ImGui::Checkbox("##v", &on);
      v[0] = on ? 1.0f : 0.0f;
      break;
    }
    case ParamKind::Choice: {
      int index = static_cast<int>(v[0]);
      if (ImGui::BeginCombo("##v", p.choices[static_cast<std::size_t>(index)].c_str())) {
        for (std::size_t i = 0; i < p.choices.size(); ++i) {
          if (ImGui::Selectable(p.choices[i].c_str(), static_cast<int>(i) == index)) {
            index = static_cast<int>(i);
            changed = true;
          }
        }
        ImGui::EndCombo();
      }
      v[0] = static_cast<float>(index);
      break;
    }
  }
  return changed;
}

// The GL call's text after the widget: ");" when the widget stood inline for the last argument,
// else the whole call as `v` makes it (a toggle's glEnable/glDisable, GL_TRUE/GL_FALSE).
void callTail(const Param& p, bool inlined, const std::vector<float>& v) {
  if (inlined) {
    ImGui::TextUnformatted(");");
  } else if (p.kind == ParamKind::Toggle) {
    std::string call = p.call;
    if (v[0] == 0.0f && call.rfind("glEnable", 0) == 0) call = "glDisable" + call.substr(8);
    if (const std::size_t b = call.rfind(", b)"); b != std::string::npos) {
      call = call.substr(0, b) + (v[0] != 0.0f ? ", GL_TRUE)" : ", GL_FALSE)");
    }
    ImGui::TextUnformatted((call + ";").c_str());
  } else {
    ImGui::TextUnformatted(p.call.c_str());
  }
}

// Sets `v` into the scene. Returns true, or false when p.set refuses it (the refusal said in the
// status line as an error).
bool applyValue(const Param& p, const std::vector<float>& v, Scene& scene, DemoContext& context) {
  try {
    p.set(scene, v);
    if (context.statusIsError) context.say("");  // the last refusal no longer stands
    return true;
  } catch (const std::invalid_argument& e) {
    context.say(fmt::format("{}: {}", p.path, e.what()), true);
    return false;
  }
}

}  // namespace

void remember(const std::string& key, ImVec2 min, ImVec2 max) {
  placed[key] = Placed{min, max, ImGui::GetFrameCount()};
}

bool typedEdit(const std::string& key, bool changed, std::vector<float>& value, bool* cancelled) {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  const bool typing = g.ActiveId != 0 && g.TempInputId == g.ActiveId;
  if (cancelled != nullptr) *cancelled = false;
  if (typing && changed) {  // a keystroke in this widget's text field: wait
    pending = PendingEdit{key, g.ActiveId, value};
    return false;
  }
  if (!pending || pending->key != key) return changed;
  if (typing && g.ActiveId == pending->id) return false;  // still typing
  // The field closed: Enter or a click elsewhere applies what was typed, Esc drops it.
  if (!changed) value = pending->value;
  pending.reset();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    if (cancelled != nullptr) *cancelled = true;
    return false;
  }
  return true;
}

std::optional<std::array<float, 4>> laidOut(std::string_view key) {
  const auto it = placed.find(key);
  if (it == placed.end() || it->second.frame < ImGui::GetFrameCount() - 1) return std::nullopt;
  const Placed& r = it->second;
  return std::array<float, 4>{r.min.x, r.min.y, r.max.x - r.min.x, r.max.y - r.min.y};
}

bool paramWidget(const Param& p, Scene& scene, DemoContext& context) {
  ImGui::PushID(p.path.c_str());
  std::vector<float> v = p.get(scene);
  // The call's text around its last argument, which the widget replaces.
  const std::size_t comma = p.call.rfind(", ");
  const bool inline_ = comma != std::string::npos && p.kind != ParamKind::Toggle;
  if (inline_) {
    ImGui::TextUnformatted(p.call.substr(0, comma + 1).c_str());
    helpTooltip(p);
    ImGui::SameLine();
  }
  bool changed = valueWidget(p, v);
  helpTooltip(p);
  remember(p.path, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  if (p.kind == ParamKind::Color || p.kind == ParamKind::Vector || p.kind == ParamKind::Scalar) {
    bool cancelled = false;
    changed = typedEdit(p.path, changed, v, &cancelled);
    if (cancelled && context.statusIsError) context.say("");
  }
  ImGui::SameLine();
  callTail(p, inline_, v);
  helpTooltip(p);
  if (changed) changed = applyValue(p, v, scene, context);
  ImGui::PopID();
  return changed;
}

ShownView showView(View& view, const char* id, OrbitCamera* orbit, bool* moved) {
  ShownView shown;
  ImGui::PushID(id);
  const ImVec2 size(static_cast<float>(view.width()), static_cast<float>(view.height()));
  shown.origin = ImGui::GetCursorScreenPos();
  shown.size = size;
  const ImVec2 uv0 = view.bottomUp() ? ImVec2(0, 1) : ImVec2(0, 0);
  const ImVec2 uv1 = view.bottomUp() ? ImVec2(1, 0) : ImVec2(1, 1);
  // An image is not an item that takes the mouse: an invisible button over it is, and stays
  // active while the button that pressed on it is held (a drag that leaves the picture goes on).
  ImGui::InvisibleButton("##view", size);
  shown.hovered = ImGui::IsItemHovered();
  remember(std::string("view:") + id, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  const bool active = ImGui::IsItemActive();
  ImGui::GetWindowDrawList()->AddImage(textureId(view.texture()), shown.origin,
                                       ImVec2(shown.origin.x + size.x, shown.origin.y + size.y),
                                       uv0, uv1);
  if (orbit != nullptr && moved != nullptr) {
    const ImGuiIO& io = ImGui::GetIO();
    if (active && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
        (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
      orbit->drag(io.MouseDelta.x, io.MouseDelta.y);
      *moved = true;
    }
    if (shown.hovered && io.MouseWheel != 0.0f) {
      orbit->zoom(io.MouseWheel);
      *moved = true;
    }
  }
  ImGui::TextDisabled("%s  %.1f ms  %dx%d", view.drawnBy().c_str(), view.milliseconds(),
                      view.width(), view.height());
  ImGui::PopID();
  return shown;
}

void codeBlock(const std::string& text, std::string_view highlight) {
  // The second font main.cpp loads is DejaVu Sans Mono.
  ImFontAtlas* fonts = ImGui::GetIO().Fonts;
  const bool mono = fonts->Fonts.Size > 1;
  if (mono) ImGui::PushFont(fonts->Fonts[1]);
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t end = text.find('\n', i);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(i, end - i);
    const std::size_t first = line.find_first_not_of(' ');
    const bool hot = !highlight.empty() && first != std::string::npos &&
                     std::string_view(line).substr(first).rfind(highlight, 0) == 0;
    if (hot) {
      ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "%s", line.c_str());
    } else if (line.find("//") != std::string::npos &&
               line.find_first_not_of(' ') == line.find("//")) {
      ImGui::TextDisabled("%s", line.c_str());
    } else {
      ImGui::TextUnformatted(line.c_str());
    }
    i = end + 1;
  }
  if (mono) ImGui::PopFont();
}

void shareMaterial(Scene& scene) {
  for (std::size_t i = 1; i < scene.objects.size(); ++i) {
    scene.objects[i].front = scene.objects[0].front;
    scene.objects[i].back = scene.objects[0].back;
    scene.objects[i].colorMaterial = scene.objects[0].colorMaterial;
    scene.objects[i].color = scene.objects[0].color;
  }
}

}  // namespace lightlab::studio
