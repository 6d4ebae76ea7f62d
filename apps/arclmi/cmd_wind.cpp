// Placeholder registration, replaced by the real `arclmi wind` command.
#include <iostream>

#include "commands.hpp"

namespace arclmi::app {
void RegisterWindCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("wind", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "arclmi wind: not built yet\n";
    PendingExitCode() = kExitInternal;
  });
}
}  // namespace arclmi::app
