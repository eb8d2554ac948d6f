// Errors raised by the lighting module's validating setters.
// A ParameterError names the OpenGL parameter, the rejected value and the valid range; the object
// that raised it is left unchanged (OpenGL's GL_INVALID_VALUE contract).
#pragma once

#include <stdexcept>
#include <string>

namespace lightlab {

class ParameterError : public std::invalid_argument {
 public:
  /// parameter: OpenGL's name (e.g. "GL_SHININESS"); value: the rejected value as text;
  /// validRange: human-readable (e.g. "[0, 128]").
  ParameterError(std::string parameter, std::string value, std::string validRange);

  const std::string& parameter() const { return parameter_; }
  const std::string& value() const { return value_; }
  const std::string& validRange() const { return validRange_; }

 private:
  std::string parameter_, value_, validRange_;
};

}  // namespace lightlab
