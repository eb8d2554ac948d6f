// Writing an output file without losing or exposing what is at its path: symlinks are written
// through to their target, a character device or FIFO is written into as cp(1) does, anything
// else that is not a regular file is refused, a replaced file keeps its mode, owner and group,
// and the new content appears atomically (O_TMPFILE + linkat, or a temporary file + rename).
// In: a path and the bytes. Out: the file, or std::runtime_error naming the path and the reason.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace lightlab {

/// What an output path leads to, found before anything is written (so that a command can
/// refuse a bad output before its work, and say why).
struct OutputTarget {
  enum class Kind {
    Absent,   ///< nothing there yet: a new file will be created (its directory exists)
    Regular,  ///< a regular file, to be replaced atomically
    Stream,   ///< a character device (/dev/null, a terminal) or a FIFO: written into directly
    Refused,  ///< anything else (see problem)
  };
  Kind kind = Kind::Refused;
  /// Absent, Regular: the path with every symlink at its end followed (relative targets taken
  /// from the link's directory), where the new file is linked in. Stream, Refused: the path as
  /// given (a stream is opened through it, /proc's links such as /dev/stdout included).
  std::filesystem::path target;
  /// Kind::Refused: why, e.g. "is a directory", "is a socket", "is a block device", "cannot be
  /// created: directory 'x': No such file or directory", "Too many levels of symbolic links"; ""
  /// otherwise.
  std::string problem;
};

/// Looks at path without changing anything: follows symlinks at its end (at most 40), then
/// classifies what is there. An empty path is Refused ("the path is empty").
OutputTarget inspectOutput(const std::filesystem::path& path);

/// Writes bytes to path:
/// - through symlinks, to the file they name (a dangling link's target is created);
/// - into a character device or FIFO directly, in order, as cp(1) does (opening a FIFO waits for
///   a reader);
/// - a regular file (or nothing) is replaced atomically: readers see the old file or the whole
///   new one. The data goes to an unnamed O_TMPFILE file in the target's directory, is fsynced
///   and linked in (linkat, then rename(2) over an existing file); where the file system has no
///   O_TMPFILE, to a temporary file `.<name>.tmp-<pid>-<n>` beside the target. Such temporaries
///   left by a killed earlier process (pid no longer running) are removed on the next write to
///   the same target. A replaced file keeps its permission bits, and its owner and group where
///   the process may set them (root; or a group the user belongs to); a new one gets 0666 less
///   the umask.
/// Anything else (a directory, socket, block device, a missing directory) is refused. On any
/// failure path is untouched (a stream may have received part of the data), no temporary is
/// left, and std::runtime_error says "<function>: '<path>': <reason>" with the errno text.
void writeFileAtomically(const std::filesystem::path& path, std::span<const unsigned char> bytes,
                         const char* function = "writeFileAtomically");

/// The same for text (JSON, C source, ...).
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace lightlab
