#include "lightlab/image/png.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_write.h>

namespace lightlab {
namespace {

// The first eight bytes of every PNG file (PNG spec, §5.2).
constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P',  'N',  'G',
                                                        '\r', '\n', 0x1a, '\n'};

std::string errnoText(int error) {
  return std::error_code(error, std::generic_category()).message();
}

[[noreturn]] void fail(const char* function, const std::filesystem::path& path,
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

// Writes all of bytes to fd, resuming after short writes and EINTR; returns 0 or the errno.
int writeAll(int fd, const unsigned char* bytes, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, bytes, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

// Makes a rename in dir durable. Best effort: the rename itself has already succeeded, and some
// file systems refuse fsync on directories.
void syncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Writes bytes to path through a temporary file in the same directory and rename(2), which
// replaces the target atomically on POSIX file systems.
void writeFileAtomically(const char* function, const std::filesystem::path& path,
                         const std::vector<unsigned char>& bytes) {
  if (!path.has_filename()) fail(function, path, "the path names no file");
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";

  // pid keeps processes apart, the counter keeps threads of one process apart; O_EXCL makes sure
  // we never write into someone else's temporary file.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = dir / fmt::format(".{}.tmp-{}-{}", path.filename().string(), ::getpid(), counter++);
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    fail(function, path, fmt::format("cannot create '{}': {}", tmp.string(), errnoText(errno)));
  }

  Fd file(fd);
  auto failRemoving = [&](const char* step, int error) {
    if (file.get() >= 0) file.closeChecked();
    ::unlink(tmp.c_str());
    fail(function, path, fmt::format("{} failed: {}", step, errnoText(error)));
  };
  if (const int e = writeAll(file.get(), bytes.data(), bytes.size())) failRemoving("write", e);
  if (::fsync(file.get()) != 0) failRemoving("fsync", errno);
  if (const int e = file.closeChecked()) failRemoving("close", e);
  if (::rename(tmp.c_str(), path.c_str()) != 0) failRemoving("rename", errno);
  syncDirectory(dir);
}

std::vector<unsigned char> readFile(const char* function, const std::filesystem::path& path) {
  Fd file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (file.get() < 0) fail(function, path, fmt::format("cannot open: {}", errnoText(errno)));
  struct stat st {};
  if (::fstat(file.get(), &st) != 0) {
    fail(function, path, fmt::format("cannot stat: {}", errnoText(errno)));
  }
  if (!S_ISREG(st.st_mode)) fail(function, path, "not a regular file");
  // stb takes the length as an int.
  if (st.st_size > INT_MAX) fail(function, path, "file too large");

  std::vector<unsigned char> bytes(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(file.get(), bytes.data() + got, bytes.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(function, path, fmt::format("read failed: {}", errnoText(errno)));
    }
    if (n == 0) break;  // the file shrank under us: decode what there is, stb will complain
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  return bytes;
}

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<unsigned char> encodePng(const Image& image) {
  std::vector<unsigned char> out;
  const int stride = image.width() * static_cast<int>(sizeof(glm::u8vec4));
  if (stbi_write_png_to_func(appendBytes, &out, image.width(), image.height(), 4, image.data(),
                             stride) == 0) {
    throw std::runtime_error(
        fmt::format("encodePng: stb_image_write failed on a {}x{} image (out of memory?)",
                    image.width(), image.height()));
  }
  return out;
}

void writePng(const Image& image, const std::filesystem::path& path) {
  std::vector<unsigned char> bytes;
  try {
    bytes = encodePng(image);
  } catch (const std::runtime_error& e) {
    fail("writePng", path, e.what());
  }
  writeFileAtomically("writePng", path, bytes);
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  writeFileAtomically("writeFileAtomically", path,
                      std::vector<unsigned char>(data, data + bytes.size()));
}

Image readPng(const std::filesystem::path& path) {
  const std::vector<unsigned char> bytes = readFile("readPng", path);
  if (bytes.size() < kPngSignature.size() ||
      !std::equal(kPngSignature.begin(), kPngSignature.end(), bytes.begin())) {
    fail("readPng", path, "not a PNG file (no PNG signature)");
  }

  // Only the header first, so an oversized image is refused before it is decoded.
  int width = 0, height = 0, channels = 0;
  const int length = static_cast<int>(bytes.size());
  if (stbi_info_from_memory(bytes.data(), length, &width, &height, &channels) == 0) {
    fail("readPng", path, fmt::format("cannot decode: {}", stbi_failure_reason()));
  }
  if (width < 1 || width > Image::kMaxSize || height < 1 || height > Image::kMaxSize) {
    fail("readPng", path,
         fmt::format("{}x{} is outside the supported sizes [1, {}]", width, height,
                     Image::kMaxSize));
  }

  std::unique_ptr<stbi_uc, void (*)(void*)> decoded(
      stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4), stbi_image_free);
  if (!decoded) fail("readPng", path, fmt::format("cannot decode: {}", stbi_failure_reason()));

  Image image(width, height);
  std::memcpy(image.data(), decoded.get(),
              static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  return image;
}

}  // namespace lightlab
