// Private to image/: the POSIX file handling png.cpp (reading) and output_file.cpp (writing)
// share — an owned descriptor, errno as text, and the one error format "function: 'path': why".
#pragma once

#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

namespace lightlab::detail {

inline std::string errnoText(int error) {
  return std::error_code(error, std::generic_category()).message();
}

[[noreturn]] inline void fail(const char* function, const std::filesystem::path& path,
                              const std::string& reason) {
  throw std::runtime_error(fmt::format("{}: '{}': {}", function, path.string(), reason));
}

// An owned file descriptor, closed on destruction (errors there are ignored: the paths that
// care call closeChecked first).
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  /// Closes now; returns 0 or the errno of close().
  int closeChecked() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

/// The whole regular file at path (png.cpp); fail() names function, the path and the reason.
std::vector<unsigned char> readFile(const char* function, const std::filesystem::path& path);

}  // namespace lightlab::detail
