// Input files: what the loaders agree to read. Only regular files (a device, FIFO or socket can
// block or never end; a directory has no contents), and no more than a cap per kind of file, so
// that no input can make a loader wait or grow without bound. In: a path. Out: its contents, or
// InputError naming the path, what it is and the cap.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace lightlab {

/// The caps: a scene or lighting-state file (JSON), a model file (and each file it refers to:
/// MTL, glTF buffers), a texture image.
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{16} << 20;
inline constexpr std::uintmax_t kMaxModelFileBytes = std::uintmax_t{256} << 20;
inline constexpr std::uintmax_t kMaxTextureFileBytes = std::uintmax_t{64} << 20;

/// Throws InputError(path as given, no position) unless `path` names, after symbolic links, a
/// regular file of at most maxBytes. `what` names the kind of file in the messages:
///   "cannot open <what>: No such file or directory" (any error of stat, by strerror);
///   "cannot read <what>: it is a directory";
///   "cannot read <what>: it is a character device (expected a regular file)" (block device,
///   FIFO, socket likewise);
///   "<what> is too large: 17825792 bytes (at most 16777216, 16 MiB)".
void requireRegularFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                        std::string_view what);

/// The whole file at `path`, checked as requireRegularFile checks it, and read no further than
/// maxBytes should it grow meanwhile (then "too large" as above).
std::string readRegularFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                            std::string_view what);

}  // namespace lightlab
