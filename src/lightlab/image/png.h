// PNG files for Image: encoding to memory, atomic writing and reading, on top of stb_image and
// stb_image_write (Debian's libstb). Images come in as RGBA8 and are written as 8-bit RGBA
// PNGs; any PNG stb can decode (grey, palette, 16-bit, with or without alpha) comes back as RGBA8.
// Failures throw std::runtime_error naming the path and the reason.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "lightlab/image/image.h"

namespace lightlab {

/// The PNG encoding (8-bit RGBA, top row first) of image, as the bytes of a .png file.
/// Throws std::runtime_error if stb_image_write fails.
std::vector<unsigned char> encodePng(const Image& image);

/// Writes image to path as an 8-bit RGBA PNG, atomically: the encoding goes to a temporary file
/// `.<name>.tmp-<pid>-<n>` in the same directory, which is fsynced and renamed over path. Readers
/// see either the old file or the complete new one, never a partial file. An existing file at
/// path is replaced (its permissions are not kept: the new file gets 0666 less the umask). On
/// any failure (missing directory, no permission, disk full, path is a directory) the temporary
/// file is removed, path is untouched, and std::runtime_error names path and the errno text.
void writePng(const Image& image, const std::filesystem::path& path);

/// Writes bytes (any file: text, JSON, C source) to path atomically, as writePng does, with the
/// same failure behaviour; std::runtime_error messages start with "writeFileAtomically".
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// Reads the PNG at path, converted to RGBA8 (grey → (g,g,g), no alpha → 255, 16-bit → the high
/// byte). Throws std::runtime_error naming path and the reason: the file cannot be read (errno
/// text), is not a PNG (no PNG signature; other formats stb knows are refused too), fails to
/// decode (stbi_failure_reason()), or is larger than Image::kMaxSize in either dimension.
Image readPng(const std::filesystem::path& path);

}  // namespace lightlab
