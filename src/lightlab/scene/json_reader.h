// JsonReader: typed access to a parsed JSON document, for the scene module's loaders. Every
// accessor checks the value's type (and an array's length) and throws InputError at the value's
// file:line:column; an unknown key gets the nearest valid key suggested. In: JSON text. Out:
// floats, GLM vectors and enums, so that a loader states only its format's structure.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/lighting/errors.h"
#include "lightlab/scene/input_error.h"
#include "lightlab/scene/json_locations.h"

namespace lightlab {

/// One spelling of an enum value in a file format (the fixed-function enums' tables, with their
/// GLenums, are fixed/names.h's EnumName; nameOf and oneOf take either).
template <class E>
struct NamedValue {
  std::string_view name;
  E value;
};

/// The deepest nesting of arrays and objects a JSON input may have. The formats need a handful
/// of levels; the limit keeps every recursive walk of a document (nlohmann's copy, dump and
/// comparison among them) far from the stack's end, and the work on any input linear.
inline constexpr int kMaxJsonDepth = 256;

/// A JSON syntax error (as opposed to valid JSON that cannot be taken: a number out of range,
/// too deep a nesting).
class JsonSyntaxError : public InputError {
 public:
  using InputError::InputError;
};

/// Parses `text` as strict JSON (no comments, no trailing commas; a UTF-8 byte order mark is
/// skipped). Throws JsonSyntaxError at nlohmann's line:column for a syntax error, and InputError
/// at the value's line:column for a number beyond a double's range ("1e400") and for arrays and
/// objects nested deeper than kMaxJsonDepth (at the first bracket too deep). Never recurses:
/// time and memory are linear in the text. fileName is used only in messages.
nlohmann::json parseJson(std::string_view text, const std::string& fileName);

/// The entry of `names` closest to `given` by edit distance, if close enough to be a likely typo
/// (at most 1 + length/4 edits); "" otherwise.
std::string_view closestName(std::string_view given, std::span<const std::string_view> names);

class JsonReader {
 public:
  using Pointer = nlohmann::json::json_pointer;

  /// Parses `text` as parseJson does, and throws its errors. Throws InputError at the later key
  /// for a key given twice in one object. fileName is used only in messages.
  JsonReader(std::string_view text, std::string fileName);

  /// The parsed document.
  const nlohmann::json& root() const { return root_; }
  /// The value at p, which must exist.
  const nlohmann::json& at(const Pointer& p) const { return root_.at(p); }
  /// Whether the value at p is an object with member `key`.
  bool has(const Pointer& p, std::string_view key) const;

  /// Requires an object at p whose keys are all in `allowed`. An unknown key is reported at the
  /// key: `unknown key "difuse" in material (did you mean "diffuse"?)`.
  void expectObject(const Pointer& p, std::span<const std::string_view> allowed) const;
  /// Requires member `key` of the object at p; `expected` describes its value for the message.
  void requireKey(const Pointer& p, std::string_view key, std::string_view expected) const;
  /// Requires an array at p; returns its length.
  std::size_t arraySize(const Pointer& p) const;

  /// The value at p as the type named; anything else throws InputError at the value, e.g.
  /// `material.shininess: expected a number, got a string`. Numbers must be finite as floats
  /// (|x| <= FLT_MAX); booleans are JSON true/false only.
  float number(const Pointer& p) const;
  bool boolean(const Pointer& p) const;
  std::string string(const Pointer& p) const;
  /// Exactly 3 (vec3) or 4 (vec4) numbers; `expected` describes them for the message, e.g.
  /// "an array of 3 numbers [x, y, z]". A wrong element is reported at the element.
  glm::vec3 vec3(const Pointer& p, std::string_view expected) const;
  glm::vec4 vec4(const Pointer& p, std::string_view expected) const;
  /// RGBA: 4 numbers, or 3 with alpha = 1.
  glm::vec4 color(const Pointer& p) const;
  /// 16 numbers, column-major (the order glLoadMatrixf reads).
  glm::mat4 matrix(const Pointer& p) const;

  /// A string that is one of `names` (entries with .name and .value); anything else is reported
  /// with the spellings it may be.
  template <class Entry, std::size_t N>
  decltype(Entry::value) oneOf(const Pointer& p, const std::array<Entry, N>& names) const {
    const std::string given = string(p);
    std::array<std::string_view, N> spellings;
    for (std::size_t i = 0; i < N; ++i) {
      if (names[i].name == given) return names[i].value;
      spellings[i] = names[i].name;
    }
    failNotOneOf(p, given, spellings);
  }
  /// A string that is one of `names` (a list known only at run time, e.g. the shape names), as
  /// oneOf above reports it.
  std::string oneOf(const Pointer& p, std::span<const std::string_view> names) const;

  /// If the object at p has member `key`, calls read(pointer to the member). A ParameterError
  /// from read (a lighting setter's validation) becomes an InputError at the member's value.
  template <class F>
  void member(const Pointer& p, std::string_view key, F&& read) const {
    if (!has(p, key)) return;
    const Pointer child = p / std::string(key);
    try {
      read(child);
    } catch (const ParameterError& e) {
      failValue(child, e.what());
    }
  }

  /// Throws InputError at the value at p, with message "<describe(p)>: <message>".
  [[noreturn]] void failValue(const Pointer& p, std::string_view message) const;
  /// Throws InputError at the key of the member at p, with `message` as given.
  [[noreturn]] void failKey(const Pointer& p, std::string_view message) const;

  /// How messages name the value at p: "lights[2].spot_cutoff"; the root is "the document".
  static std::string describe(const Pointer& p);

 private:
  [[noreturn]] void fail(std::optional<SourceLocation> at, std::string message) const;
  [[noreturn]] void failNotOneOf(const Pointer& p, const std::string& given,
                                 std::span<const std::string_view> names) const;
  void readNumbers(const Pointer& p, std::span<float> out, std::size_t minCount,
                   std::string_view expected) const;

  std::string fileName_;
  nlohmann::json root_;
  JsonLocations locations_;
};

}  // namespace lightlab
