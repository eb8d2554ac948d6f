// The checks on a PLY file's header that protect Assimp's PLY reader (5.2.5) from what it cannot
// survive: a header without end_header (read forever) and element counts larger than the file
// could hold (it allocates for the count first: 1e9 vertices in 214 bytes took 50-60 s and
// 11.7 GB before "File corrupted"). In: the file's stream and size. Out: what is wrong, if
// anything.
// Private to scene/ (not installed).
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>

namespace lightlab {

/// For a stream whose first line is PLY's magic "ply" (Assimp picks its PLY reader by it,
/// whatever the extension): the header's problem, if any, else nullopt (also for anything that
/// is not PLY). fileSize: the stream's length in bytes. Each element's count must fit in the
/// bytes after end_header: count × (its record's least size) summed over the elements, where a
/// binary record takes at least the sizes of its scalar properties plus each list's count, and
/// an ASCII record at least 2 bytes per property (a digit and a separator). Messages:
///   "PLY header has no end_header line";
///   "PLY header: element \"vertex\" has count \"x\" (expected a whole number)";
///   "PLY header says 1000000000 \"vertex\" elements of at least 12 bytes each, but the file
///   has 50 bytes after end_header".
std::optional<std::string> plyHeaderProblem(std::istream& in, std::uintmax_t fileSize);

}  // namespace lightlab
