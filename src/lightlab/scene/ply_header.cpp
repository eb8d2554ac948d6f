#include "lightlab/scene/ply_header.h"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace lightlab {
namespace {

// The size in bytes of a PLY scalar type (PLY's names and the sized aliases); 1 for a name
// this does not know, so that the bound stays a lower bound (Assimp reports such types itself).
std::uintmax_t typeSize(std::string_view type) {
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  return 1;
}

struct Element {
  std::string name;
  std::uintmax_t count = 0;
  std::uintmax_t binaryBytes = 0;  // the least size of one binary record
  std::uintmax_t properties = 0;
};

}  // namespace

std::optional<std::string> plyHeaderProblem(std::istream& in, std::uintmax_t fileSize) {
  std::string line;
  auto next = [&] {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!next() || line != "ply") return std::nullopt;

  bool ascii = false;
  std::vector<Element> elements;
  bool ended = false;
  while (next()) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") {
      ended = true;
      break;
    }
    if (keyword == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    } else if (keyword == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (ec != std::errc() || end != count.data() + count.size()) {
        return fmt::format("PLY header: element \"{}\" has count \"{}\" (expected a whole number)",
                           e.name, count);
      }
      elements.push_back(std::move(e));
    } else if (keyword == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      if (type == "list") {
        std::string countType;
        words >> countType;
        type = countType;  // a list may be empty: only its count is sure to be there
      }
      elements.back().binaryBytes += typeSize(type);
      ++elements.back().properties;
    }
  }
  if (!ended) return "PLY header has no end_header line";

  const std::streamoff at = in.tellg();
  const std::uintmax_t data = at < 0 || static_cast<std::uintmax_t>(at) > fileSize
                                  ? 0
                                  : fileSize - static_cast<std::uintmax_t>(at);
  // ASCII: the last value of the file needs no separator after it.
  const std::uintmax_t available = ascii ? data + 1 : data;
  std::uintmax_t needed = 0;
  for (const Element& e : elements) {
    const std::uintmax_t least =
        std::max<std::uintmax_t>(1, ascii ? 2 * e.properties : e.binaryBytes);
    if (e.count > (available - std::min(needed, available)) / least) {
      return fmt::format(
          "PLY header says {} \"{}\" elements of at least {} bytes each, but the file has {} "
          "bytes after end_header",
          e.count, e.name, least, data);
    }
    needed += e.count * least;
  }
  return std::nullopt;
}

}  // namespace lightlab
