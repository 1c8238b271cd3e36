#pragma once
// The subcommands of `cndt` and their registry. A subcommand is one file in
// commands/ that registers itself at start-up:
//
//   namespace {
//   const bool registered = cndt::cli::registerCommand(
//       {"map", "Build a map from point-cloud logs", 10, &setupMapCommand});
//   }
//
// setup() declares the subcommand's options on its CLI::App, binding them to
// state it owns, and returns the function that runs the command once the
// command line is parsed. The registry lives in a function-local static, so
// registration does not depend on the order in which files initialise.

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cndt::cli {

/// Exit codes of every subcommand.
enum ExitCode : int {
  kExitOk = 0,
  kExitError = 1,     ///< bad input, unreadable or unwritable file, corrupt map
  kExitUsage = 2,     ///< bad command line
  /// Stopped by a signal before writing anything; main turns it into 128 +
  /// the signal (130 SIGINT, 143 SIGTERM, 129 SIGHUP).
  kExitInterrupted = 130
};

using CommandRunner = std::function<int()>;

struct Command {
  std::string name;         ///< as typed: `cndt NAME`
  std::string description;  ///< one line, shown in `cndt --help`
  int order = 100;          ///< position in `cndt --help` (smaller first)
  std::function<CommandRunner(CLI::App&)> setup;
};

/// Adds a command; returns true so that files can register from a static
/// initialiser. Registering a name twice is a programming error and aborts.
bool registerCommand(Command command);

/// All registered commands, by `order` then name.
std::vector<Command> registeredCommands();

}  // namespace cndt::cli
