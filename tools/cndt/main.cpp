// cndt: the command of the cndt_octomap library. Git-style subcommands, each
// registered by its own file in commands/ (see Command.h).

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <new>

#include "Command.h"
#include "Console.h"
#include "Interrupt.h"
#include "cndt_octomap/Errors.h"
#include "cndt_tool/Version.h"

namespace {

using namespace cndt::cli;

// Every failure a subcommand can meet ends here as one stderr line.
int runGuarded(const CommandRunner& run) {
  try {
    const int code = run();
    // Commands say "interrupted"; the signal that did it sets the number.
    return code == kExitInterrupted ? interruptExitCode() : code;
  } catch (const cndt::Error& e) {  // InputError, FileError, MapFormatError: "<file>: <problem>"
    printError(e.what());
  } catch (const UsageError& e) {
    printError(e.what());
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    printError("out of memory");
  } catch (const std::exception& e) {
    printError(e.what());
  }
  return kExitError;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cndt " CNDT_VERSION
               " - Clustered NDT Occupancy Maps (C-NDT-OM) for OctoMap: build maps from labelled "
               "point-cloud logs, export them for octovis and octomap-tools, inspect them.",
               "cndt"};
  app.set_version_flag("--version", "cndt " CNDT_VERSION " (cndt_octomap " CNDT_VERSION ")",
                       "Print the version and exit");
  app.require_subcommand(1);
  app.footer("Run `cndt COMMAND --help` for the options of a command.\n"
             "Exit status: 0 success, 1 error (bad input, unreadable or unwritable file, corrupt map), "
             "2 bad command line, 130/143/129 interrupted by SIGINT/SIGTERM/SIGHUP (nothing written).");
  // Every subcommand shows the default of each option in its --help.
  app.option_defaults()->always_capture_default();

  struct Entry {
    CLI::App* app;
    CommandRunner run;
  };
  std::vector<Entry> entries;
  for (const Command& command : registeredCommands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    entries.push_back({sub, command.setup(*sub)});
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    printError(e.what());
    std::cerr << "Run `cndt --help` or `cndt COMMAND --help` for usage." << std::endl;
    return kExitUsage;
  }
  for (const Entry& entry : entries)
    if (entry.app->parsed()) return runGuarded(entry.run);
  return kExitUsage;  // require_subcommand(1) makes this unreachable
}
