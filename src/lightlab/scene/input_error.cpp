#include "lightlab/scene/input_error.h"

#include <utility>

#include <fmt/format.h>

namespace lightlab {
namespace {

std::string located(const std::string& file, int line, int column, const std::string& message) {
  return line > 0 ? fmt::format("{}:{}:{}: {}", file, line, column, message)
                  : fmt::format("{}: {}", file, message);
}

}  // namespace

InputError::InputError(std::string file, int line, int column, std::string message)
    : std::runtime_error(located(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

}  // namespace lightlab
