// JsonLocations: where each value and each object key of a JSON text starts, by JSON Pointer
// (RFC 6901, e.g. "/lights/2/spot_cutoff"). nlohmann::json records no source positions, so a
// loader indexes the text once after nlohmann has accepted it, then looks positions up to report
// a semantic error at the offending value. In: the text. Out: line:column per pointer.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include <nlohmann/json.hpp>

namespace lightlab {

/// 1-based line and column; columns count bytes, as nlohmann's syntax errors do.
struct SourceLocation {
  int line = 0;
  int column = 0;

  bool operator==(const SourceLocation&) const = default;
};

/// A key given twice in one object (nlohmann keeps the last value silently).
struct DuplicateKey {
  nlohmann::json::json_pointer pointer;  ///< the member both keys name
  SourceLocation first;                  ///< the earlier key's opening quote
  SourceLocation second;                 ///< the later key's opening quote
};

class JsonLocations {
 public:
  /// text: a document nlohmann::json::parse accepted (a UTF-8 byte order mark is skipped, and
  /// counted in columns, as nlohmann does). On text that is not valid JSON the index is
  /// incomplete, never out of bounds.
  explicit JsonLocations(std::string_view text);

  /// Where the value at `pointer` starts (its first character); nullopt if there is none.
  std::optional<SourceLocation> value(const nlohmann::json::json_pointer& pointer) const;
  /// Where the key of the object member at `pointer` starts (its opening quote); nullopt for the
  /// root, array elements and members that do not exist.
  std::optional<SourceLocation> key(const nlohmann::json::json_pointer& pointer) const;
  /// The first repeated key in document order, if any.
  const std::optional<DuplicateKey>& duplicateKey() const { return duplicate_; }

 private:
  std::unordered_map<std::string, SourceLocation> values_;  // by json_pointer::to_string()
  std::unordered_map<std::string, SourceLocation> keys_;
  std::optional<DuplicateKey> duplicate_;
};

}  // namespace lightlab
