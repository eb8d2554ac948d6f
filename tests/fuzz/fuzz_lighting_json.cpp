// libFuzzer target for loadLightingState: the bytes are the document. InputError is the expected
// outcome for bad input; anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lightlab/scene/lighting_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    static_cast<void>(lightlab::loadLightingState(text, "fuzz.json"));
  } catch (const lightlab::InputError&) {
  }
  return 0;
}
