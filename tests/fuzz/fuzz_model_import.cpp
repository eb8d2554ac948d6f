// libFuzzer target for importModel: the first byte picks the format (its value mod 5 indexes
// kExtensions, so the seeds start with 'A' obj, 'B' ply, 'C' stl, 'D' gltf, 'E' dae), the rest is
// written to a temporary file with that extension and imported. InputError is the expected
// outcome for bad input; anything else (a crash, a sanitizer report, another exception) is a bug.
// The import runs in this process (time limit 0), where libFuzzer sees its coverage. Debian's
// libassimp has crashes and hangs of its own, which lightlab contains by importing in a child
// process with a time limit: run.sh fuzzes in fork mode, keeps going past crashes and timeouts,
// and then replays each one found, failing unless the crash lies in libassimp and lightlab's own
// import (LIGHTLAB_FUZZ_CHILD=1: the child process, as the CLI runs it) turns it into an
// InputError.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "lightlab/scene/model_import.h"

namespace {

constexpr std::array<const char*, 5> kExtensions{"obj", "ply", "stl", "gltf", "dae"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // One file per process, so that parallel fuzzing jobs do not share it.
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("lightlab_fuzz_model_" + std::to_string(getpid()) + "." + kExtensions[data[0] % 5]);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    static const bool inChild = std::getenv("LIGHTLAB_FUZZ_CHILD") != nullptr;
    const lightlab::ImportedModel model = lightlab::importModel(path, inChild ? 5.0 : 0.0);
    // Touch what came back, so that a bad value would show under the sanitizers.
    std::size_t indices = 0;
    for (const lightlab::ImportedPart& part : model.parts) {
      for (std::uint32_t i : part.mesh->indices) indices += part.mesh->positions.at(i).x > 0.0f;
    }
    static_cast<void>(indices);
  } catch (const lightlab::InputError&) {
  }
  std::error_code ec;
  std::filesystem::remove(path, ec);
  return 0;
}
