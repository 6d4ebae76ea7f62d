// arclmi list: the shipped missions of `arclmi run`, one line each (name, description).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "arclmi/scenario/manipulator.hpp"
#include "arclmi/scenario/missions.hpp"
#include "commands.hpp"

namespace arclmi::app {

void RegisterListCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "list", "List the shipped missions of `arclmi run`, one line each: name and description");
  cmd->callback([] {
    struct Row {
      std::string name, description;
    };
    std::vector<Row> rows = {{"manipulator", scenario::kManipulatorDescription}};
    for (const scenario::BuiltInMission& m : scenario::BuiltInMissions())
      rows.push_back({m.name, m.description});
    std::size_t width = 0;
    for (const Row& r : rows) width = std::max(width, r.name.size());
    for (const Row& r : rows)
      std::printf("%-*s  %s\n", static_cast<int>(width), r.name.c_str(), r.description.c_str());
    std::printf(
        "\nThe quadrotor missions are also files: arclmi run scenarios/NAME.yaml --out DIR "
        "(docs/missions.md)\n");
    PendingExitCode() = kExitOk;
  });
}

}  // namespace arclmi::app
