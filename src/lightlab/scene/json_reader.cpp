#include "lightlab/scene/json_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace lightlab {
namespace {

using json = nlohmann::json;

// Levenshtein distance, one row at a time.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string quotedList(std::span<const std::string_view> names) {
  std::string out;
  for (const std::string_view n : names) {
    out += out.empty() ? "" : ", ";
    out += fmt::format("\"{}\"", n);
  }
  return out;
}

std::string describeType(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return fmt::format("an array of {} value{}", v.size(), v.size() == 1 ? "" : "s");
    default:
      return "a number";
  }
}

int parseInt(std::string_view& s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  s.remove_prefix(ec == std::errc() ? static_cast<std::size_t>(end - s.data()) : 0);
  return v;
}

bool consume(std::string_view& s, std::string_view prefix) {
  if (!s.starts_with(prefix)) return false;
  s.remove_prefix(prefix.size());
  return true;
}

// The 1-based line and column of byte `offset` of text, counted as nlohmann counts them.
SourceLocation locationOf(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const std::size_t lineStart = before.rfind('\n');
  const auto line = 1 + std::count(before.begin(), before.end(), '\n');
  const std::size_t column = lineStart == std::string_view::npos ? offset + 1 : offset - lineStart;
  return {static_cast<int>(line), static_cast<int>(column)};
}

// nlohmann's DOM builder (json_sax_dom_parser) with a depth limit, and with the positions that
// its exceptions leave out. nlohmann's own parser loop is iterative; so is this.
class BoundedBuilder final : public json::json_sax_t {
 public:
  explicit BoundedBuilder(json& root) : root_(root) {}

  bool null() override { return put(nullptr); }
  bool boolean(bool v) override { return put(v); }
  bool number_integer(number_integer_t v) override { return put(v); }
  bool number_unsigned(number_unsigned_t v) override { return put(v); }
  bool number_float(number_float_t v, const string_t&) override { return put(v); }
  bool string(string_t& v) override { return put(std::move(v)); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool key(string_t& k) override {
    member_ = &(*stack_.back())[k];  // a repeated key replaces the value, as nlohmann does
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& lastToken,
                   const json::exception& e) override {
    errorAt_ = position;
    errorToken_ = lastToken;
    error_ = e.what();
    errorId_ = e.id;
    syntax_ = dynamic_cast<const json::parse_error*>(&e) != nullptr;
    return false;
  }

  bool tooDeep() const { return tooDeep_; }
  bool syntax() const { return syntax_; }
  std::size_t errorAt() const { return errorAt_; }
  const std::string& errorToken() const { return errorToken_; }
  const std::string& error() const { return error_; }
  int errorId() const { return errorId_; }

 private:
  json* put(json&& v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    *member_ = std::move(v);
    return member_;
  }
  bool open(json&& container) {
    if (stack_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      tooDeep_ = true;
      return false;
    }
    stack_.push_back(put(std::move(container)));
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  json& root_;
  std::vector<json*> stack_;  // the open containers
  json* member_ = nullptr;    // the value of the object member being read
  bool tooDeep_ = false;
  bool syntax_ = false;
  std::size_t errorAt_ = 0;
  std::string errorToken_;
  std::string error_;
  int errorId_ = 0;
};

// nlohmann's exception text without its "[json.exception.parse_error.101] " prefix.
std::string_view withoutPrefix(std::string_view w) {
  if (const std::size_t close = w.find("] "); close != std::string_view::npos) {
    w.remove_prefix(close + 2);
  }
  return w;
}

}  // namespace

std::string_view closestName(std::string_view given, std::span<const std::string_view> names) {
  std::string_view best;
  std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
  for (const std::string_view n : names) {
    const std::size_t d = editDistance(given, n);
    if (d < bestDistance && d <= 1 + n.size() / 4) {
      best = n;
      bestDistance = d;
    }
  }
  return best;
}

json parseJson(std::string_view text, const std::string& fileName) {
  json root;
  BoundedBuilder builder(root);
  if (json::sax_parse(text.begin(), text.end(), &builder)) return root;
  if (builder.tooDeep()) {
    const SourceLocation at = locateNesting(text, kMaxJsonDepth + 1).value_or(SourceLocation{});
    throw InputError(fileName, at.line, at.column,
                     fmt::format("arrays and objects nested more than {} levels deep (at most {})",
                                 kMaxJsonDepth, kMaxJsonDepth));
  }
  std::string_view w = builder.error();
  if (builder.syntax()) {
    // nlohmann formats "[json.exception.parse_error.101] parse error at line L, column C: what";
    // take its line and column from there, where they are counted as nlohmann counts them.
    const std::size_t at = w.find(" at line ");
    if (at != std::string_view::npos) {
      std::string_view rest = w.substr(at);
      consume(rest, " at line ");
      const int line = parseInt(rest);
      if (consume(rest, ", column ")) {
        const int column = parseInt(rest);
        if (consume(rest, ": ")) throw JsonSyntaxError(fileName, line, column, std::string(rest));
      }
    }
    throw JsonSyntaxError(fileName, 0, 0, std::string(withoutPrefix(w)));
  }
  // A value nlohmann cannot hold (out_of_range.406: a number beyond a double), reported at the
  // token's first character: the position given is just past it.
  const std::size_t end = builder.errorAt();
  const std::size_t length = std::min(builder.errorToken().size(), end);
  const SourceLocation at = locationOf(text, end - length);
  throw InputError(fileName, at.line, at.column,
                   builder.errorId() == 406
                       ? fmt::format("number {} is out of range (expected a magnitude <= 1.8e308)",
                                     builder.errorToken())
                       : std::string(withoutPrefix(w)));
}

JsonReader::JsonReader(std::string_view text, std::string fileName)
    : fileName_(std::move(fileName)), root_(parseJson(text, fileName_)), locations_(text) {
  if (const auto& dup = locations_.duplicateKey()) {
    const Pointer parent = dup->pointer.parent_pointer();
    fail(dup->second, fmt::format("duplicate key \"{}\" {} (first given at line {}, column {})",
                                  dup->pointer.back(),
                                  parent.empty() ? "at the top level" : "in " + describe(parent),
                                  dup->first.line, dup->first.column));
  }
}

bool JsonReader::has(const Pointer& p, std::string_view key) const {
  const json& v = at(p);
  return v.is_object() && v.contains(std::string(key));
}

void JsonReader::expectObject(const Pointer& p, std::span<const std::string_view> allowed) const {
  const json& v = at(p);
  if (!v.is_object()) failValue(p, fmt::format("expected an object, got {}", describeType(v)));
  for (const auto& [key, value] : v.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const std::string where = p.empty() ? "at the top level" : "in " + describe(p);
    const std::string_view close = closestName(key, allowed);
    failKey(p / key, close.empty() ? fmt::format("unknown key \"{}\" {} (expected one of {})", key,
                                                 where, quotedList(allowed))
                                   : fmt::format("unknown key \"{}\" {} (did you mean \"{}\"?)",
                                                 key, where, close));
  }
}

void JsonReader::requireKey(const Pointer& p, std::string_view key,
                            std::string_view expected) const {
  if (!has(p, key)) failValue(p, fmt::format("missing key \"{}\" (expected {})", key, expected));
}

std::size_t JsonReader::arraySize(const Pointer& p) const {
  const json& v = at(p);
  if (!v.is_array()) failValue(p, fmt::format("expected an array, got {}", describeType(v)));
  return v.size();
}

float JsonReader::number(const Pointer& p) const {
  const json& v = at(p);
  if (!v.is_number()) failValue(p, fmt::format("expected a number, got {}", describeType(v)));
  const double d = v.get<double>();
  const auto f = static_cast<float>(d);
  if (!std::isfinite(f)) {
    failValue(p, fmt::format("{} is outside the float range (expected a magnitude <= 3.4e38)", d));
  }
  return f;
}

bool JsonReader::boolean(const Pointer& p) const {
  const json& v = at(p);
  if (!v.is_boolean()) {
    failValue(p, fmt::format("expected true or false, got {}", describeType(v)));
  }
  return v.get<bool>();
}

std::string JsonReader::string(const Pointer& p) const {
  const json& v = at(p);
  if (!v.is_string()) failValue(p, fmt::format("expected a string, got {}", describeType(v)));
  return v.get<std::string>();
}

void JsonReader::readNumbers(const Pointer& p, std::span<float> out, std::size_t minCount,
                             std::string_view expected) const {
  const json& v = at(p);
  if (!v.is_array() || v.size() < minCount || v.size() > out.size()) {
    failValue(p, fmt::format("expected {}, got {}", expected, describeType(v)));
  }
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = number(p / i);
}

glm::vec3 JsonReader::vec3(const Pointer& p, std::string_view expected) const {
  glm::vec3 v(0.0f);
  readNumbers(p, std::span<float>(&v[0], 3), 3, expected);
  return v;
}

glm::vec4 JsonReader::vec4(const Pointer& p, std::string_view expected) const {
  glm::vec4 v(0.0f);
  readNumbers(p, std::span<float>(&v[0], 4), 4, expected);
  return v;
}

glm::vec4 JsonReader::color(const Pointer& p) const {
  glm::vec4 c(1.0f);  // alpha stays 1 when three values are given
  readNumbers(p, std::span<float>(&c[0], 4), 3,
              "an array of 4 numbers [r, g, b, a] (or 3: alpha = 1)");
  return c;
}

glm::mat4 JsonReader::matrix(const Pointer& p) const {
  glm::mat4 m(1.0f);
  // GLM stores column-major, like OpenGL: element k is column k/4, row k%4.
  readNumbers(p, std::span<float>(&m[0][0], 16), 16,
              "an array of 16 numbers (a 4x4 matrix, column-major as glLoadMatrixf reads it)");
  return m;
}

void JsonReader::failValue(const Pointer& p, std::string_view message) const {
  fail(locations_.value(p), fmt::format("{}: {}", describe(p), message));
}

void JsonReader::failKey(const Pointer& p, std::string_view message) const {
  const auto key = locations_.key(p);
  fail(key ? key : locations_.value(p), std::string(message));
}

void JsonReader::fail(std::optional<SourceLocation> at, std::string message) const {
  const SourceLocation loc = at.value_or(SourceLocation{});
  throw InputError(fileName_, loc.line, loc.column, std::move(message));
}

void JsonReader::failNotOneOf(const Pointer& p, const std::string& given,
                              std::span<const std::string_view> names) const {
  const std::string_view close = closestName(given, names);
  failValue(p, fmt::format("\"{}\" is not one of {}{}", given, quotedList(names),
                           close.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", close)));
}

std::string JsonReader::oneOf(const Pointer& p, std::span<const std::string_view> names) const {
  std::string given = string(p);
  if (std::find(names.begin(), names.end(), given) == names.end()) failNotOneOf(p, given, names);
  return given;
}

std::string JsonReader::describe(const Pointer& p) {
  if (p.empty()) return "the document";
  std::vector<std::string> tokens;
  for (Pointer q = p; !q.empty(); q.pop_back()) tokens.push_back(q.back());
  std::string out;
  for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) {
    const bool isIndex = !it->empty() && std::all_of(it->begin(), it->end(),
                                                     [](char c) { return c >= '0' && c <= '9'; });
    if (isIndex) {
      out += fmt::format("[{}]", *it);
    } else {
      out += out.empty() ? *it : "." + *it;
    }
  }
  return out;
}

}  // namespace lightlab
