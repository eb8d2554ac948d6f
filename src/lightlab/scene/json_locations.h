// JsonLocations: where each value and each object key of a JSON text starts, by JSON Pointer
// (RFC 6901, e.g. "/lights/2/spot_cutoff"). nlohmann::json records no source positions, so a
// loader indexes the text once after nlohmann has accepted it, then looks positions up to report
// a semantic error at the offending value. In: the text. Out: line:column per pointer. The index
// is a tree (each value knows its parent and its key or index), so its size is linear in the
// text's, however deep the nesting.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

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
  // A value of the document: where it starts and, for an object member, where its key starts.
  struct Node {
    SourceLocation value;
    std::optional<SourceLocation> key;
  };
  // A value's place: its parent's node index and its reference token (the decoded key, or the
  // array index in decimal), as JSON Pointer names it.
  struct Child {
    std::uint32_t parent;
    std::string token;
    bool operator==(const Child&) const = default;
  };
  struct ChildHash {
    std::size_t operator()(const Child& c) const;
  };

  // The constructor's walk over the text (json_locations.cpp).
  struct Walk;

  // The node `pointer` names, if the document has it.
  std::optional<std::uint32_t> find(const nlohmann::json::json_pointer& pointer) const;

  std::vector<Node> nodes_;  // nodes_[0] is the root
  std::unordered_map<Child, std::uint32_t, ChildHash> children_;
  std::optional<DuplicateKey> duplicate_;
};

/// Where the first array or object that is nested `depth` levels deep starts (the root array or
/// object is at depth 1), in text as JsonLocations reads it; nullopt if nothing nests that deep.
std::optional<SourceLocation> locateNesting(std::string_view text, int depth);

}  // namespace lightlab
