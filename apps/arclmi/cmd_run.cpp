// Placeholder registration, replaced by the real `arclmi run` command.
#include <iostream>

#include "commands.hpp"

namespace arclmi::app {
void RegisterRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "arclmi run: not built yet\n";
    PendingExitCode() = kExitInternal;
  });
}
}  // namespace arclmi::app
