// libFuzzer target for loadScene (the scene format): the bytes are the document; model files it
// names are looked up relative to the working directory and are simply missing. InputError is the
// expected outcome for bad input; anything else (a crash, a sanitizer report, another exception) is
// a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "lightlab/scene/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    static_cast<void>(lightlab::loadScene(text, "fuzz.json"));
  } catch (const lightlab::InputError&) {
  }
  return 0;
}
