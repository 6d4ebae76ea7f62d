// Placeholder registration, replaced by the real `arclmi design` command.
#include <iostream>

#include "commands.hpp"

namespace arclmi::app {
void RegisterDesignCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("design", "(not built yet)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "arclmi design: not built yet\n";
    PendingExitCode() = kExitInternal;
  });
}
}  // namespace arclmi::app
