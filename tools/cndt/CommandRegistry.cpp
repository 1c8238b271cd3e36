#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "Command.h"

namespace cndt::cli {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

}  // namespace

bool registerCommand(Command command) {
  auto& commands = registry();
  for (const Command& c : commands)
    if (c.name == command.name) {
      std::fprintf(stderr, "cndt: internal error: subcommand '%s' registered twice\n", command.name.c_str());
      std::abort();
    }
  commands.push_back(std::move(command));
  return true;
}

std::vector<Command> registeredCommands() {
  std::vector<Command> commands = registry();
  std::stable_sort(commands.begin(), commands.end(), [](const Command& a, const Command& b) {
    return a.order != b.order ? a.order < b.order : a.name < b.name;
  });
  return commands;
}

}  // namespace cndt::cli
