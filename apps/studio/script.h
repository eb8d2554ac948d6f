// Studio scripts: a sequence of commands, one per line, that drive the studio through the same
// code paths its widgets use (tests and documentation screenshots run on them). `#` starts a
// comment; tokens are separated by blanks, "double quotes" keep blanks in a token. The commands
// are listed in docs/studio.md and by `lightlab-studio --help-script`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace lightlab::studio {

struct ScriptCommand {
  int line = 0;                     ///< 1-based, in the script file
  std::vector<std::string> tokens;  ///< tokens[0] is the command
};

/// Splits `text` into commands. Throws lightlab::InputError at "fileName:line:column" for an
/// unterminated quote.
std::vector<ScriptCommand> parseScript(std::string_view text, std::string_view fileName);

/// A script argument as a finite number / an integer. Throws std::invalid_argument
/// "COMMAND: \"TOKEN\" is not a number" (or "not an integer").
float scriptNumber(std::string_view command, const std::string& token);
int scriptInteger(std::string_view command, const std::string& token);

/// One line per command: its syntax and what it does.
std::string scriptHelp();

}  // namespace lightlab::studio
