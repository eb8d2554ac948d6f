// Image files in the formats stb_image_write writes — PNG, JPEG, BMP, TGA — chosen by the file
// name's extension, opaque or with the framebuffer's alpha, and written as output_file.h writes
// (through symlinks, into devices and FIFOs, atomically over files). In: an RGBA8 Image. Out:
// the encoded bytes or the file; std::runtime_error naming the path and the reason on failure.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "lightlab/image/image.h"

namespace lightlab {

enum class ImageFormat { Png, Jpeg, Bmp, Tga };

/// The format a path's extension names, in any case: .png, .jpg/.jpeg, .bmp, .tga; a name
/// without an extension (/dev/null, a FIFO) is PNG. nullopt for any other extension.
std::optional<ImageFormat> imageFormatFor(const std::filesystem::path& path);

/// The extensions imageFormatFor accepts, for messages: ".png, .jpg, .jpeg, .bmp, .tga".
std::string_view imageExtensions();

/// Whether the format keeps an alpha channel (JPEG has none).
bool hasAlpha(ImageFormat format);

/// The bytes of the file: with keepAlpha, 8-bit RGBA (PNG, TGA, 32-bit BMP with a V4 header);
/// without, every pixel's RGB as it is and alpha 255 — an opaque picture, what a window shows
/// of the framebuffer (RGBA PNG, RGB BMP, TGA and JPEG). JPEG is written at quality 95 and never
/// has alpha (keepAlpha must be false: std::invalid_argument otherwise). Throws
/// std::runtime_error if stb_image_write fails.
std::vector<unsigned char> encodeImage(const Image& image, ImageFormat format, bool keepAlpha);

/// encodeImage in the format of path's extension (imageFormatFor), written with
/// writeFileAtomically. Throws std::invalid_argument for an extension no format has.
void writeImage(const Image& image, const std::filesystem::path& path, bool keepAlpha);

}  // namespace lightlab
