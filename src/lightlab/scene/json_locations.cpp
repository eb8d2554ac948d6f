#include "lightlab/scene/json_locations.h"

#include <cstddef>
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

// RFC 6901 §3: '~' is written "~0" and '/' is written "~1" in a reference token.
std::string escapeToken(const std::string& key) {
  std::string out;
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

JsonLocations::JsonLocations(std::string_view text) {
  Cursor cur(text);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    for (int i = 0; i < 3; ++i) cur.advance();
  }

  // An explicit stack of open containers rather than recursion: depth is the input's to choose.
  struct Container {
    std::string pointer;
    bool isObject = false;
    std::size_t nextIndex = 0;
  };
  std::vector<Container> open;
  std::string pointer;  // of the value about to be read
  bool expectValue = true;

  // Positions the cursor on the next member's value (or element) of the innermost container.
  auto enterChild = [&] {
    Container& c = open.back();
    cur.skipWhitespace();
    if (!c.isObject) {
      pointer = c.pointer + "/" + std::to_string(c.nextIndex++);
      return;
    }
    const SourceLocation keyAt = cur.here();
    const std::size_t start = cur.offset();
    cur.skipString();
    pointer = c.pointer + "/" + escapeToken(decodeKey(cur.slice(start)));
    if (const auto it = keys_.find(pointer); it != keys_.end() && !duplicate_) {
      duplicate_ = DuplicateKey{nlohmann::json::json_pointer(pointer), it->second, keyAt};
    }
    keys_[pointer] = keyAt;
    cur.skipWhitespace();
    cur.advance();  // ':'
  };

  while (!cur.atEnd()) {
    cur.skipWhitespace();
    if (expectValue) {
      values_[pointer] = cur.here();
      const char c = cur.peek();
      if (c == '{' || c == '[') {
        cur.advance();
        open.push_back({pointer, c == '{'});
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
    } else {
      if (open.empty()) break;
      const char c = cur.peek();
      cur.advance();
      if (c == ',') {
        enterChild();
        expectValue = true;
      } else {
        open.pop_back();  // '}' or ']'
      }
    }
  }
}

std::optional<SourceLocation> JsonLocations::value(
    const nlohmann::json::json_pointer& pointer) const {
  const auto it = values_.find(pointer.to_string());
  return it == values_.end() ? std::nullopt : std::optional(it->second);
}

std::optional<SourceLocation> JsonLocations::key(
    const nlohmann::json::json_pointer& pointer) const {
  const auto it = keys_.find(pointer.to_string());
  return it == keys_.end() ? std::nullopt : std::optional(it->second);
}

}  // namespace lightlab
