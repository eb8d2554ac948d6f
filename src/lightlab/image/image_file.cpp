#include "lightlab/image/image_file.h"

#include <cctype>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <stb_image_write.h>

#include "lightlab/image/output_file.h"
#include "lightlab/image/png.h"

namespace lightlab {
namespace {

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

// The pixels as tightly packed 8-bit RGB (alpha dropped).
std::vector<unsigned char> rgbOf(const Image& image) {
  std::vector<unsigned char> rgb;
  rgb.reserve(image.pixels().size() * 3);
  for (const glm::u8vec4& p : image.pixels()) rgb.insert(rgb.end(), {p.r, p.g, p.b});
  return rgb;
}

}  // namespace

std::optional<ImageFormat> imageFormatFor(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext.empty() || ext == ".png") return ImageFormat::Png;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
  if (ext == ".bmp") return ImageFormat::Bmp;
  if (ext == ".tga") return ImageFormat::Tga;
  return std::nullopt;
}

std::string_view imageExtensions() {
  return ".png, .jpg, .jpeg, .bmp, .tga";
}

bool hasAlpha(ImageFormat format) {
  return format != ImageFormat::Jpeg;
}

std::vector<unsigned char> encodeImage(const Image& image, ImageFormat format, bool keepAlpha) {
  if (keepAlpha && !hasAlpha(format)) {
    throw std::invalid_argument("encodeImage: JPEG has no alpha channel");
  }
  const int w = image.width(), h = image.height();
  if (format == ImageFormat::Png) {
    if (keepAlpha) return encodePng(image);
    // Still RGBA, alpha 255: an opaque image's file is the same bytes either way.
    Image opaque = image;
    for (glm::u8vec4& p : opaque.pixels()) p.a = 255;
    return encodePng(opaque);
  }
  std::vector<unsigned char> out;
  const std::vector<unsigned char> rgb = keepAlpha ? std::vector<unsigned char>() : rgbOf(image);
  const void* pixels = keepAlpha ? static_cast<const void*>(image.data()) : rgb.data();
  const int channels = keepAlpha ? 4 : 3;
  int ok = 0;
  switch (format) {
    case ImageFormat::Jpeg:
      ok = stbi_write_jpg_to_func(appendBytes, &out, w, h, channels, pixels, 95);
      break;
    case ImageFormat::Bmp:
      ok = stbi_write_bmp_to_func(appendBytes, &out, w, h, channels, pixels);
      break;
    case ImageFormat::Tga:
      ok = stbi_write_tga_to_func(appendBytes, &out, w, h, channels, pixels);
      break;
    case ImageFormat::Png:
      break;
  }
  if (ok == 0) {
    throw std::runtime_error(
        fmt::format("encodeImage: stb_image_write failed on a {}x{} image", w, h));
  }
  return out;
}

void writeImage(const Image& image, const std::filesystem::path& path, bool keepAlpha) {
  const std::optional<ImageFormat> format = imageFormatFor(path);
  if (!format) {
    throw std::invalid_argument(
        fmt::format("writeImage: '{}': unknown image format \"{}\" (expected {})", path.string(),
                    path.extension().string(), imageExtensions()));
  }
  std::vector<unsigned char> bytes;
  try {
    bytes = encodeImage(image, *format, keepAlpha);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("writeImage: '{}': {}", path.string(), e.what()));
  }
  writeFileAtomically(path, bytes, "writeImage");
}

}  // namespace lightlab
