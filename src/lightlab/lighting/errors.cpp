#include "lightlab/lighting/errors.h"

#include <utility>

#include <fmt/format.h>

namespace lightlab {

ParameterError::ParameterError(std::string parameter, std::string value, std::string validRange)
    : std::invalid_argument(
          fmt::format("{} = {} is invalid: expected {}", parameter, value, validRange)),
      parameter_(std::move(parameter)),
      value_(std::move(value)),
      validRange_(std::move(validRange)) {}

}  // namespace lightlab
