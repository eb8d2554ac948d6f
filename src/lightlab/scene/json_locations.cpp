#include "lightlab/scene/json_locations.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace lightlab {
namespace {

// Walks JSON text byte by byte, keeping line and column (nlohmann's convention: a byte after
// '\n' is column 1 of the next line).
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}

  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[pos_]; }
  SourceLocation here() const { return {line_, column_}; }
  std::size_t offset() const { return pos_; }
  std::string_view slice(std::size_t from) const { return text_.substr(from, pos_ - from); }

  void advance() {
    if (atEnd()) return;
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  void skipWhitespace() {
    while (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r') advance();
  }

  // From an opening quote to just past the closing one.
  void skipString() {
    advance();
    while (!atEnd() && peek() != '"') {
      if (peek() == '\\') advance();
      advance();
    }
    advance();
  }

  // A number or literal: everything up to the next delimiter.
  void skipScalar() {
    while (!atEnd()) {
      const char c = peek();
      if (c == ',' || c == ']' || c == '}' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        break;
      }
      advance();
    }
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

// A quoted key as nlohmann decodes it; only keys with escapes need the full JSON decoder.
std::string decodeKey(std::string_view quoted) {
  if (quoted.size() < 2) return std::string(quoted);  // only in text nlohmann rejected
  if (quoted.find('\\') == std::string_view::npos) {
    return std::string(quoted.substr(1, quoted.size() - 2));
  }
  const auto decoded = nlohmann::json::parse(quoted, nullptr, /*allow_exceptions=*/false);
  return decoded.is_string() ? decoded.get<std::string>() : std::string(quoted);
}

// The reference tokens of a JSON Pointer, root first. (Not from to_string(), which nlohmann
// builds by repeated concatenation: quadratic in the depth.)
std::vector<std::string> tokensOf(nlohmann::json::json_pointer pointer) {
  std::vector<std::string> tokens;
  for (; !pointer.empty(); pointer.pop_back()) tokens.push_back(pointer.back());
  std::reverse(tokens.begin(), tokens.end());
  return tokens;
}

}  // namespace

std::size_t JsonLocations::ChildHash::operator()(const Child& c) const {
  return std::hash<std::string>()(c.token) ^ (std::size_t{c.parent} * 0x9E3779B97F4A7C15u);
}

// An explicit stack of open containers rather than recursion: depth is the input's to choose.
struct JsonLocations::Walk {
  // An open container. Each keeps the token it is reached by, for the pointer of a duplicate key.
  struct Container {
    std::uint32_t node = 0;
    bool isObject = false;
    std::size_t nextIndex = 0;
    std::string token;
  };

  JsonLocations& index;
  Cursor cur;
  std::vector<Container> open;
  std::uint32_t current = 0;  // the node of the value about to be read
  std::string currentToken;
  bool expectValue = true;

  // Adds the root's node and walks the whole text.
  void run() {
    index.nodes_.push_back({});
    while (!cur.atEnd()) {
      cur.skipWhitespace();
      if (expectValue) {
        readValue();
      } else if (!afterValue()) {
        break;
      }
    }
  }

  // At the start of a value: records where it starts, then opens a container (entering its first
  // child unless it is empty) or skips a string or scalar.
  void readValue() {
    index.nodes_[current].value = cur.here();
    const char c = cur.peek();
    if (c == '{' || c == '[') {
      cur.advance();
      open.push_back({current, c == '{', 0, currentToken});
      cur.skipWhitespace();
      if (cur.peek() == '}' || cur.peek() == ']') {
        cur.advance();
        open.pop_back();
        expectValue = false;
      } else {
        enterChild();
      }
    } else {
      if (c == '"') {
        cur.skipString();
      } else {
        cur.skipScalar();
      }
      expectValue = false;
    }
  }

  // After a value: a ',' enters the next child, a '}' or ']' closes the innermost container.
  // Returns false after the root value (nothing is open).
  bool afterValue() {
    if (open.empty()) return false;
    const char c = cur.peek();
    cur.advance();
    if (c == ',') {
      enterChild();
      expectValue = true;
    } else {
      open.pop_back();  // '}' or ']'
    }
    return true;
  }

  // Positions the cursor on the next member's value (or element) of the innermost container,
  // with a new node for it.
  void enterChild() {
    Container& c = open.back();
    cur.skipWhitespace();
    current = static_cast<std::uint32_t>(index.nodes_.size());
    index.nodes_.push_back({});
    if (!c.isObject) {
      currentToken = std::to_string(c.nextIndex++);
      index.children_[Child{c.node, currentToken}] = current;
      return;
    }
    const SourceLocation keyAt = cur.here();
    const std::size_t start = cur.offset();
    cur.skipString();
    currentToken = decodeKey(cur.slice(start));
    index.nodes_[current].key = keyAt;
    // A repeated key: nlohmann keeps the last value, so the index points at the new node.
    auto [it, added] = index.children_.try_emplace(Child{c.node, currentToken}, current);
    if (!added) {
      if (!index.duplicate_) {
        nlohmann::json::json_pointer p;
        for (std::size_t i = 1; i < open.size(); ++i) p /= open[i].token;
        index.duplicate_ = DuplicateKey{p / currentToken, *index.nodes_[it->second].key, keyAt};
      }
      it->second = current;
    }
    cur.skipWhitespace();
    cur.advance();  // ':'
  }
};

JsonLocations::JsonLocations(std::string_view text) {
  Walk walk{*this, Cursor(text), {}, 0, {}, true};
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    for (int i = 0; i < 3; ++i) walk.cur.advance();
  }
  walk.run();
  if (nodes_.size() == 1 && nodes_[0].value == SourceLocation{}) nodes_.clear();  // no value
}

std::optional<std::uint32_t> JsonLocations::find(
    const nlohmann::json::json_pointer& pointer) const {
  if (nodes_.empty()) return std::nullopt;
  std::uint32_t node = 0;
  for (std::string& token : tokensOf(pointer)) {
    const auto it = children_.find(Child{node, std::move(token)});
    if (it == children_.end()) return std::nullopt;
    node = it->second;
  }
  return node;
}

std::optional<SourceLocation> JsonLocations::value(
    const nlohmann::json::json_pointer& pointer) const {
  const auto node = find(pointer);
  return node ? std::optional(nodes_[*node].value) : std::nullopt;
}

std::optional<SourceLocation> JsonLocations::key(
    const nlohmann::json::json_pointer& pointer) const {
  const auto node = find(pointer);
  return node ? nodes_[*node].key : std::nullopt;
}

std::optional<SourceLocation> locateNesting(std::string_view text, int depth) {
  Cursor cur(text);
  int open = 0;
  while (!cur.atEnd()) {
    const char c = cur.peek();
    if (c == '"') {
      cur.skipString();
      continue;
    }
    if (c == '[' || c == '{') {
      if (++open == depth) return cur.here();
    } else if (c == ']' || c == '}') {
      --open;
    }
    cur.advance();
  }
  return std::nullopt;
}

}  // namespace lightlab
