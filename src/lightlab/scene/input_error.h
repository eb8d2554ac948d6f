// InputError: a problem in a user's input file, located as file:line:column so that editors and
// terminals can jump to it. The scene module's loaders throw it for every syntax and semantic
// error; the CLI prints what() after "lightlab: " and exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace lightlab {

class InputError : public std::runtime_error {
 public:
  /// file: the name as the user gave it. line, column: 1-based, columns counted in bytes (as
  /// nlohmann counts them for syntax errors); both 0 when the problem has no position (e.g. the
  /// file cannot be read). message: what is wrong and, in parentheses or after "expected", what
  /// would be right. what() is "file:line:column: message", or "file: message" without a position.
  InputError(std::string file, int line, int column, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_ = 0;
  int column_ = 0;
  std::string message_;
};

}  // namespace lightlab
