// `--set key=value` overrides of a scene document: parsed, applied to the parsed JSON, and the
// changed document read with each error reported where it came from (the override, or the file).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "lightlab/scene/input_error.h"
#include "lightlab/scene/json_locations.h"
#include "scene_json_internal.h"

namespace lightlab {
namespace {

using json = nlohmann::json;
using Pointer = JsonReader::Pointer;

struct OverrideStep {
  std::string key;                   // an object member, when index is empty
  std::optional<std::size_t> index;  // an array element ([n])
};

struct Override {
  std::string text;  // as given, for messages
  std::vector<OverrideStep> steps;
  Pointer pointer;  // the same path
  json value;
};

[[noreturn]] void failOverride(const std::string& text, std::string message) {
  throw InputError("--set " + text, 0, 0, std::move(message));
}

Override parseOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    failOverride(text, "expected key=value, e.g. camera.fovy_degrees=30");
  }
  Override o{text, {}, Pointer(), json()};
  const std::string_view path = std::string_view(text).substr(0, eq);
  const auto isKeyChar = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == ' ';
  };
  const std::string badPath = fmt::format(
      "bad path \"{}\" (expected keys separated by '.', with [n] for array elements)", path);
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      const std::string_view digits =
          close == std::string_view::npos ? std::string_view() : path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        failOverride(text, badPath);
      }
      const std::size_t index = std::stoul(std::string(digits));
      o.steps.push_back({"", index});
      o.pointer /= index;
      i = close + 1;
      continue;
    }
    if (!o.steps.empty()) {
      if (path[i] != '.') failOverride(text, badPath);
      ++i;
    }
    std::size_t end = i;
    while (end < path.size() && isKeyChar(path[end])) ++end;
    if (end == i) failOverride(text, badPath);
    o.steps.push_back({std::string(path.substr(i, end - i)), std::nullopt});
    o.pointer /= o.steps.back().key;
    i = end;
  }
  if (o.steps.size() > static_cast<std::size_t>(kMaxJsonDepth)) {
    failOverride(text, fmt::format("the path has {} keys and indices (at most {})", o.steps.size(),
                                   kMaxJsonDepth));
  }
  const std::string value = text.substr(eq + 1);
  try {
    o.value = parseJson(value, "--set " + text);
  } catch (const JsonSyntaxError&) {
    o.value = value;  // not JSON: a plain string, so that shading=phong works
  } catch (const InputError& e) {
    failOverride(text, e.message());  // JSON that cannot be taken, e.g. 1e999
  }
  return o;
}

// Sets the value at the override's path: missing members are created (as objects, or as an
// array for a missing member followed by [0]); an index may name an element or append one (n =
// the array's length), never leave a gap.
void applyOverride(json& doc, const Override& o) {
  json* node = &doc;
  Pointer at;
  for (const OverrideStep& step : o.steps) {
    if (step.index) {
      if (node->is_null()) *node = json::array();
      if (!node->is_array()) {
        failOverride(o.text, fmt::format("{} is not an array (cannot take element [{}])",
                                         JsonReader::describe(at), *step.index));
      }
      if (*step.index > node->size()) {
        failOverride(o.text,
                     fmt::format("{}[{}] is out of range: {} has {} element{}",
                                 JsonReader::describe(at), *step.index, JsonReader::describe(at),
                                 node->size(), node->size() == 1 ? "" : "s"));
      }
      if (*step.index == node->size()) node->push_back(json());
      node = &(*node)[*step.index];
      at /= *step.index;
    } else {
      if (node->is_null()) *node = json::object();
      if (!node->is_object()) {
        failOverride(o.text, fmt::format("{} is not an object (cannot set \"{}\" in it)",
                                         JsonReader::describe(at), step.key));
      }
      node = &(*node)[step.key];
      at /= step.key;
    }
  }
  *node = o.value;
}

bool startsWith(const Pointer& p, const Pointer& prefix) {
  const std::string a = p.to_string(), b = prefix.to_string();
  return a == b || (a.size() > b.size() && a.compare(0, b.size(), b) == 0 && a[b.size()] == '/');
}

void collectPointers(const json& v, const Pointer& p, std::vector<Pointer>& out) {
  out.push_back(p);
  if (v.is_object()) {
    for (const auto& [k, child] : v.items()) collectPointers(child, p / k, out);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) collectPointers(v[i], p / i, out);
  }
}

// Loads a document changed by overrides. It is validated as a compact one-line dump; an error's
// column there tells which value it is about, which is then reported where it came from: the
// override that set it, or its place in the original text.
SceneFile loadParsedOverrides(std::string_view text, std::string_view fileName,
                              const json& original, const std::vector<Override>& overrides,
                              const std::filesystem::path& baseDir) {
  json doc = original;
  for (const Override& o : overrides) applyOverride(doc, o);
  const std::string dumped = doc.dump();
  try {
    const JsonReader r(dumped, std::string(fileName));
    return detail::readScene(r, baseDir);
  } catch (const InputError& e) {
    if (e.file() != fileName || e.line() == 0) throw;
    const JsonLocations inDump(dumped);
    std::vector<Pointer> pointers;
    collectPointers(doc, Pointer(), pointers);
    std::optional<Pointer> about;
    bool atKey = false;
    for (const Pointer& p : pointers) {
      const SourceLocation here{e.line(), e.column()};
      if (inDump.key(p) == here) {
        about = p;
        atKey = true;
        break;
      }
      if (inDump.value(p) == here) about = p;  // the deepest value starting here
    }
    if (about) {
      for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
        if (startsWith(*about, it->pointer)) failOverride(it->text, e.message());
      }
      const JsonLocations inText(text);
      const auto loc = atKey ? inText.key(*about) : inText.value(*about);
      if (loc) throw InputError(std::string(fileName), loc->line, loc->column, e.message());
      for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
        if (startsWith(it->pointer, *about)) failOverride(it->text, e.message());
      }
    }
    throw InputError(std::string(fileName), 0, 0, e.message());
  }
}

}  // namespace

SceneFile detail::loadOverridden(std::string_view text, std::string_view fileName,
                                 const json& original, const std::vector<std::string>& overrides,
                                 const std::filesystem::path& baseDir) {
  std::vector<Override> parsed;
  for (const std::string& o : overrides) parsed.push_back(parseOverride(o));
  return loadParsedOverrides(text, fileName, original, parsed, baseDir);
}

}  // namespace lightlab
