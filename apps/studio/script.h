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

/// One line per command: its syntax and what it does.
std::string scriptHelp();

}  // namespace lightlab::studio
