#include "lightlab/scene/warnings.h"

#include <cstdio>
#include <utility>

#include <fmt/format.h>

namespace lightlab {
namespace {

WarningHandler& handler() {
  static WarningHandler h;
  return h;
}

}  // namespace

WarningHandler setWarningHandler(WarningHandler h) {
  return std::exchange(handler(), std::move(h));
}

void warn(const std::string& message) {
  if (handler()) {
    handler()(message);
  } else {
    fmt::print(stderr, "lightlab: warning: {}\n", message);
  }
}

}  // namespace lightlab
