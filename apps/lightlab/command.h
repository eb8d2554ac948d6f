// lightlab's subcommands. Each lives in <name>_command.cpp and registers its options on the
// main CLI11 app through one add<Name>Command function; main() parses the command line, runs
// the chosen subcommand and turns what it returns or throws into the exit status.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace lightlab::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< anything unexpected (e.g. stdout cannot be written)
inline constexpr int kExitBadInput = 2;  ///< bad usage, or an InputError from a loader

struct Command {
  CLI::App* app = nullptr;   ///< the subcommand, owned by the main app
  std::function<int()> run;  ///< runs it with the parsed options; may throw InputError
};

/// `lightlab shade [state.json] [--json] [--variant ...] [--point ... --normal ... [--color ...]]`
Command addShadeCommand(CLI::App& parent);

}  // namespace lightlab::cli
