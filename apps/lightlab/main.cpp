// lightlab's entry point: builds the CLI11 app, lets each subcommand register (command.h), runs
// the chosen one, and maps the outcome to the exit status: 0 ok, 1 failure, 2 bad usage or bad
// input. Every error goes to stderr as "lightlab: message" (file:line:column first for input).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "command.h"
#include "lightlab/scene/input_error.h"
#include "options.h"

int main(int argc, char** argv) {
  using namespace lightlab::cli;

  CLI::App app{
      "lightlab: OpenGL's fixed-function lighting (GL 2.1 section 2.14.1) computed, explained "
      "term by term, and rendered.",
      "lightlab"};
  app.set_version_flag("--version", std::string("lightlab ") + LIGHTLAB_VERSION,
                       "Print the version and exit");
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 ok, 1 failure, 2 bad usage or bad input (reported on stderr as\n"
      "'lightlab: file:line:column: message').\n"
      "Run 'lightlab <command> --help' for a command's options.");
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    const auto chosen = a->get_subcommands();
    const std::string help = chosen.empty()
                                 ? "lightlab --help"
                                 : fmt::format("lightlab {} --help", chosen[0]->get_name());
    return fmt::format("lightlab: {}\nRun '{}' for usage.\n", e.what(), help);
  });

  const std::vector<Command> commands{addShadeCommand(app),   addRenderCommand(app),
                                      addCompareCommand(app), addMaterialsCommand(app),
                                      addInfoCommand(app),    addProfileCommand(app),
                                      addCodeCommand(app)};
  // The first word that is not an option names the command: an unknown one is a typo to point
  // out, not a missing command.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.starts_with("-")) continue;
    std::vector<std::string> names;
    for (const Command& c : commands) names.push_back(c.app->get_name());
    if (std::find(names.begin(), names.end(), word) != names.end()) break;
    const std::string close = closestChoice(word, names);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    fmt::print(stderr, "lightlab: unknown command \"{}\" ({})\nRun 'lightlab --help' for usage.\n",
               word,
               close.empty() ? "expected one of " + list
                             : fmt::format("did you mean \"{}\"? The commands: {}", close, list));
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;  // help and version exit 0
  }

  for (const Command& command : commands) {
    if (!command.app->parsed()) continue;
    try {
      const int status = command.run();
      if (std::fflush(stdout) != 0) throw std::runtime_error("cannot write to standard output");
      return status;
    } catch (const lightlab::InputError& e) {
      fmt::print(stderr, "lightlab: {}\n", e.what());
      return kExitBadInput;
    } catch (const std::exception& e) {
      fmt::print(stderr, "lightlab: error: {}\n", e.what());
      return kExitFailure;
    }
  }
  return kExitBadInput;  // not reached: require_subcommand(1) makes parse() throw
}
