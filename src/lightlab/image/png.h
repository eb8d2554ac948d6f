// PNG files for Image: encoding to memory, safe writing (output_file.h) and reading, on top of
// stb_image and stb_image_write (Debian's libstb). Images come in as RGBA8 and are written as 8-bit
// RGBA PNGs; any PNG stb can decode (grey, palette, 16-bit, with or without alpha) comes back as
// RGBA8. Failures throw std::runtime_error naming the path and the reason.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "lightlab/image/image.h"
#include "lightlab/image/output_file.h"  // writeFileAtomically, for the callers of writePng

namespace lightlab {

/// The PNG encoding (8-bit RGBA, top row first) of image, as the bytes of a .png file.
/// Throws std::runtime_error if stb_image_write fails.
std::vector<unsigned char> encodePng(const Image& image);

/// Writes image to path as an 8-bit RGBA PNG (whatever the extension; alpha as it is) with
/// writeFileAtomically (output_file.h): through symlinks, into a character device or FIFO,
/// atomically over a regular file, keeping its mode and group; anything else is refused. On any
/// failure path is untouched and std::runtime_error names path and the reason.
void writePng(const Image& image, const std::filesystem::path& path);

/// Reads the PNG at path, converted to RGBA8 (grey → (g,g,g), no alpha → 255, 16-bit → the high
/// byte). Throws std::runtime_error naming path and the reason: the file cannot be read (errno
/// text), is not a PNG (no PNG signature; other formats stb knows are refused too), fails to
/// decode (stbi_failure_reason()), or is larger than Image::kMaxSize in either dimension.
Image readPng(const std::filesystem::path& path);

}  // namespace lightlab
