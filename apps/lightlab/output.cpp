#include "output.h"

#include <sys/stat.h>

#include <cstdio>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "lightlab/image/image_file.h"
#include "lightlab/image/output_file.h"
#include "lightlab/scene/input_error.h"
#include "scene_source.h"

namespace lightlab::cli {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const OutputOptions& out, const std::string& message) {
  throw InputError(out.path.empty() ? "--output" : "--output " + out.path, 0, 0, message);
}

void writeStdout(std::span<const unsigned char> bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() ||
      std::fflush(stdout) != 0) {
    throw std::runtime_error("cannot write to standard output");
  }
}

}  // namespace

void addOutputOptions(CLI::App& app, OutputOptions& out, OutputKind kind,
                      const std::string& defaultPath) {
  out.kind = kind;
  out.path = defaultPath;
  if (kind == OutputKind::Image) {
    app.add_option("-o,--output", out.path,
                   fmt::format("Output picture; its extension picks the format: {} (none: PNG); "
                               "- is standard output (PNG). Written atomically, through "
                               "symlinks, into a device or FIFO as it is; never over an input",
                               imageExtensions()))
        ->capture_default_str();
    app.add_flag("--alpha", out.alpha,
                 "Keep the framebuffer's alpha in the picture (PNG, BMP, TGA). Default: opaque, "
                 "alpha 255 everywhere, the colours a window shows");
  } else {
    app.add_option("-o,--output", out.path,
                   "Output file; - is standard output. Written atomically, through symlinks, "
                   "into a device or FIFO as it is; never over an input")
        ->capture_default_str();
  }
}

std::vector<fs::path> sceneInputs(const SceneOptions& options, const SceneSources& sources) {
  std::vector<fs::path> inputs;
  if (options.file.empty()) return inputs;  // the built-in scene names no files of its own
  const fs::path file(options.file);
  inputs.push_back(file);
  const fs::path base = file.parent_path();
  for (const ObjectSource& src : sources.objects) {
    if (!src.model.empty()) inputs.push_back(base / src.model);
    if (!src.texture.file.empty()) inputs.push_back(base / src.texture.file);
  }
  return inputs;
}

void checkOutput(const OutputOptions& out, const std::vector<fs::path>& inputs) {
  if (out.path.empty()) {
    refuse(out, "the path is empty: expected a file name, or - for standard output");
  }
  if (out.path == "-") return;
  // The same file as an input (the path itself, through symlinks, or a hard link): writing it
  // would replace what the command reads.
  struct stat os {};
  if (::stat(out.path.c_str(), &os) == 0) {
    for (const fs::path& input : inputs) {
      struct stat is {};
      if (::stat(input.c_str(), &is) == 0 && is.st_dev == os.st_dev && is.st_ino == os.st_ino) {
        refuse(out, fmt::format("is the input '{}': choose another output", input.string()));
      }
    }
  }
  if (out.kind == OutputKind::Image && isLinearOutput(out)) {
    if (out.alpha) refuse(out, "--alpha: .pfm and .exr hold RGB only: use .png, .bmp or .tga");
  } else if (out.kind == OutputKind::Image) {
    const std::optional<ImageFormat> format = imageFormatFor(out.path);
    if (!format) {
      refuse(out, fmt::format("unknown image format \"{}\": expected {}{} (or no extension for "
                              "PNG, or - for standard output)",
                              fs::path(out.path).extension().string(), imageExtensions(),
                              out.acceptsLinear ? fmt::format(", {}", hdrExtensions()) : ""));
    }
    if (out.alpha && !hasAlpha(*format)) {
      refuse(out, "--alpha: JPEG has no alpha channel: use .png, .bmp or .tga");
    }
  }
  const OutputTarget target = inspectOutput(out.path);
  if (target.kind == OutputTarget::Kind::Refused) refuse(out, target.problem);
}

void writeOutput(const OutputOptions& out, const Image& image) {
  if (out.path == "-") {
    writeStdout(encodeImage(image, ImageFormat::Png, out.alpha));
  } else {
    writeImage(image, out.path, out.alpha);
  }
}

bool isLinearOutput(const OutputOptions& out) {
  return out.acceptsLinear && out.path != "-" && hdrFormatFor(out.path).has_value();
}

void writeOutput(const OutputOptions& out, const HdrImage& image) {
  writeHdrImage(image, out.path);
}

void writeOutput(const OutputOptions& out, std::string_view text) {
  if (out.path == "-") {
    writeStdout(std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(text.data()),
                                               text.size()));
  } else {
    writeFileAtomically(out.path, text);
  }
}

}  // namespace lightlab::cli
