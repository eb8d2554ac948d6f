#include "lightlab/image/png.h"

#include "lightlab/image/output_file.h"
#include "posix_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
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

namespace detail {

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

}  // namespace detail

namespace {

// The first eight bytes of every PNG file (PNG spec, §5.2).
constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P',  'N',  'G',
                                                        '\r', '\n', 0x1a, '\n'};

using detail::errnoText;
using detail::fail;
using detail::Fd;
using detail::readFile;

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
  writeFileAtomically(path, bytes, "writePng");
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
