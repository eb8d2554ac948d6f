// The output of every lightlab command that writes a file (render, compare, materials, profile,
// code): one -o/--output option with one meaning everywhere. `-` is standard output; a picture's
// format is its extension's (PNG, JPEG, BMP, TGA), opaque unless --alpha; the path is checked
// before the work (exit 2 for an empty path, an unknown extension, a directory, socket or block
// device, a missing directory, or one of the command's own inputs) and written safely
// (lightlab/image/output_file.h: through symlinks, into devices and FIFOs, atomically, keeping a
// replaced file's mode and group).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "lightlab/image/hdr.h"
#include "lightlab/image/image.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::cli {

struct SceneOptions;

/// What a command writes.
enum class OutputKind {
  Image,  ///< a picture: -o by extension, --alpha
  Text,   ///< text (C source): -o only
};

struct OutputOptions {
  std::string path;    ///< -o; "-" = standard output
  bool alpha = false;  ///< --alpha: keep the framebuffer's alpha (images only)
  OutputKind kind = OutputKind::Image;
  /// The command can write linear pictures too (.pfm, .exr: lightlab render's global renderers).
  bool acceptsLinear = false;
};

/// Whether out.path names a linear picture (.pfm, .exr; image/hdr.h) rather than an 8-bit one.
bool isLinearOutput(const OutputOptions& out);

/// Registers -o,--output (default `defaultPath`) and, for images, --alpha on app.
void addOutputOptions(CLI::App& app, OutputOptions& out, OutputKind kind,
                      const std::string& defaultPath);

/// The files a scene was read from: the scene file (when not the built-in one), every model
/// and texture file its objects name.
std::vector<std::filesystem::path> sceneInputs(const SceneOptions& options,
                                               const SceneSources& sources);

/// Refuses, before any work, an output that cannot or must not be written: throws InputError
/// at "--output PATH" (exit 2) when the path is empty, its extension names no image format
/// (images), --alpha asks JPEG for alpha, it is a directory, socket or block device or its
/// directory does not exist, or it is (through symlinks or a hard link) one of `inputs`.
void checkOutput(const OutputOptions& out, const std::vector<std::filesystem::path>& inputs);

/// Writes the picture (opaque unless --alpha) to out.path, or to standard output as PNG.
void writeOutput(const OutputOptions& out, const Image& image);
/// Writes the linear picture to out.path (.pfm or .exr, isLinearOutput).
void writeOutput(const OutputOptions& out, const HdrImage& image);
/// Writes text to out.path, or to standard output.
void writeOutput(const OutputOptions& out, std::string_view text);

}  // namespace lightlab::cli
