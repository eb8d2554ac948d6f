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
/// `lightlab render [scene.json] -o out.png [--size WxH] [--shading ...] [--set k=v] [--json]`
Command addRenderCommand(CLI::App& parent);
/// `lightlab compare [scene.json] -o out.png`: one panel per shading model, coarse and fine
Command addCompareCommand(CLI::App& parent);
/// `lightlab materials -o sheet.png [--shape ...]`: every material preset, labelled
Command addMaterialsCommand(CLI::App& parent);
/// `lightlab info [scene.json] [--json]`: what a scene holds
Command addInfoCommand(CLI::App& parent);
/// `lightlab profile [scene.json] --row Y -o out.png`: intensity along a scan line
Command addProfileCommand(CLI::App& parent);
/// `lightlab code [scene.json] [-o out.c] [--calls-only] [--all] [--exact-matrices]`: OpenGL 1.x C
/// code
Command addCodeCommand(CLI::App& parent);

}  // namespace lightlab::cli
