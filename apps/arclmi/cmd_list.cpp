// arclmi list: the shipped missions of `arclmi run` and the registered controllers of
// `arclmi compare` and mission files, one line each (name, description).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "arclmi/controllers/registry.hpp"
#include "arclmi/runner/manipulator_run.hpp"
#include "arclmi/runner/mission_runs.hpp"
#include "commands.hpp"

namespace arclmi::app {

void RegisterListCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "list",
      "List the shipped missions of `arclmi run` and the controllers (of `arclmi compare "
      "--controllers` and a mission file's controller: type), one line each: name and "
      "description");
  cmd->callback([] {
    struct Row {
      std::string name, description;
    };
    std::vector<Row> missions = {{"manipulator", scenario::kManipulatorDescription}};
    for (const scenario::BuiltInMission& m : scenario::BuiltInMissions())
      missions.push_back({m.name, m.description});
    std::vector<Row> controllers;
    for (const controllers::ControllerEntry& c : controllers::Registry())
      controllers.push_back({c.name, c.description});
    std::size_t width = 0;
    for (const std::vector<Row>* rows : {&missions, &controllers}) {
      for (const Row& r : *rows) width = std::max(width, r.name.size());
    }
    auto print = [width](const std::vector<Row>& rows) {
      for (const Row& r : rows)
        std::printf("%-*s  %s\n", static_cast<int>(width), r.name.c_str(), r.description.c_str());
    };
    print(missions);
    std::printf(
        "\nThe quadrotor missions are also files: arclmi run scenarios/NAME.yaml --out DIR "
        "(docs/missions.md)\n\nControllers (arclmi compare MISSION --controllers A,B; "
        "controller: {type: NAME} in a mission file):\n");
    print(controllers);
    PendingExitCode() = kExitOk;
  });
}

}  // namespace arclmi::app
