#include "lightlab/scene/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "lightlab/scene/input_error.h"

namespace lightlab {
namespace {

std::string_view kindOf(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void tooLarge(const std::string& name, std::string_view what, std::uintmax_t size,
                           std::uintmax_t maxBytes) {
  throw InputError(name, 0, 0,
                   fmt::format("{} is too large: {} bytes (at most {}, {} MiB)", what, size,
                               maxBytes, maxBytes >> 20));
}

// The checks on a file's status, from stat or fstat.
void check(const std::string& name, const struct stat& st, std::uintmax_t maxBytes,
           std::string_view what) {
  if (S_ISDIR(st.st_mode)) {
    throw InputError(name, 0, 0, fmt::format("cannot read {}: it is a directory", what));
  }
  if (!S_ISREG(st.st_mode)) {
    throw InputError(name, 0, 0,
                     fmt::format("cannot read {}: it is {} (expected a regular file)", what,
                                 kindOf(st.st_mode)));
  }
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) {
    tooLarge(name, what, static_cast<std::uintmax_t>(st.st_size), maxBytes);
  }
}

[[noreturn]] void cannotOpen(const std::string& name, std::string_view what, int error) {
  throw InputError(name, 0, 0, fmt::format("cannot open {}: {}", what, std::strerror(error)));
}

}  // namespace

void requireRegularFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                        std::string_view what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) cannotOpen(path.string(), what, errno);
  check(path.string(), st, maxBytes, what);
}

std::string readRegularFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                            std::string_view what) {
  const std::string name = path.string();
  // stat first, so that a FIFO or device is never opened (opening one can block); fstat again
  // after opening, for the file actually opened.
  requireRegularFile(path, maxBytes, what);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) cannotOpen(name, what, errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) cannotOpen(name, what, errno);
  check(name, st, maxBytes, what);

  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw InputError(name, 0, 0, fmt::format("cannot read {}: {}", what, std::strerror(errno)));
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > maxBytes) tooLarge(name, what, text.size(), maxBytes);
  }
  return text;
}

}  // namespace lightlab
