// arclmi compare MISSION --controllers arc-lmi,direct-adaptive,drc [--seeds 1,7,42] --out DIR:
// one mission flown by each controller, seed for seed; writes comparison.json, comparison.md,
// overlay figures of the errors and every flight's own results (scenario::RunComparison).
// MISSION is a mission file or a built-in mission name. Exit codes as `arclmi run`.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "arclmi/controllers/registry.hpp"
#include "arclmi/scenario/comparison.hpp"
#include "arclmi/runner/mission_runs.hpp"
#include "cli_numbers.hpp"
#include "commands.hpp"
#include "run_support.hpp"

namespace arclmi::app {
namespace {

struct CompareFlags {
  std::string mission;
  std::vector<std::string> controllers;
  std::vector<std::uint64_t> seeds;
  RunOutputFlags output;
};

// The base flight and the file's own controller list (empty for a built-in mission), or nullopt
// with the exit code set.
struct Base {
  std::string name;
  scenario::FlightConfig flight;
  std::vector<std::string> file_controllers;
  bool from_file = false;
};

std::optional<Base> LoadBase(const std::string& who, const std::string& mission) {
  for (const scenario::BuiltInMission& m : scenario::BuiltInMissions()) {
    if (m.name == mission) return Base{m.name, m.config(), {}, false};
  }
  std::optional<config::MissionFile> file = LoadMissionFileOrReport(who, mission);
  if (!file) return std::nullopt;
  Base b{file->name, file->flights.front(), {}, true};
  if (file->flights.size() > 1) {
    for (const scenario::FlightConfig& f : file->flights)
      b.file_controllers.push_back(f.controller);
  }
  return b;
}

}  // namespace

void RegisterCompareCommand(CLI::App& app) {
  auto f = std::make_shared<CompareFlags>();
  auto* cmd = app.add_subcommand(
      "compare",
      "Fly one mission with several controllers, seed for seed, and compare them: writes "
      "comparison.md and comparison.json (one row per flight, the best in bold), overlay "
      "figures of the errors, report.html, and each flight's own results (docs/missions.md)");
  std::string builtin;
  for (const scenario::BuiltInMission& m : scenario::BuiltInMissions())
    builtin += (builtin.empty() ? "" : ", ") + m.name;
  cmd->add_option("MISSION", f->mission,
                  "Mission file (YAML, e.g. scenarios/building-inspection.yaml) or built-in "
                  "mission (" +
                      builtin + ") [path or name]")
      ->required();
  cmd->add_option("--out", f->output.out,
                  "Output directory [path]: new, empty, or earlier results of arclmi (replaced as "
                  "a whole when complete); anything else is refused (README \"Output "
                  "directories\")")
      ->required();
  cmd->add_option("--controllers", f->controllers,
                  "Controllers to fly, comma-separated, distinct, in table order: " +
                      controllers::ControllerNameList() +
                      " [-] (`arclmi list` describes them); default: the file's controller list "
                      "when it names several, else every controller")
      ->delimiter(',')
      ->check(CLI::IsMember(controllers::ControllerNames()));
  cmd->add_option("--seeds", f->seeds,
                  "Dryden turbulence seeds, comma-separated, distinct [-]: every controller flies "
                  "every seed (needs turbulence in the mission's wind); default: the mission's "
                  "own wind, one flight per controller")
      ->delimiter(',')
      ->check(Seed());
  f->output.payload =
      cmd->add_option("--payload-kg", f->output.payload_kg,
                      "Payload mass [kg], >= 0, for every flight (default: the mission's)")
          ->check(NumberIn(0.0, 1000.0, "kg"));
  cmd->add_flag("--no-plots", f->output.no_plots, "Skip the PNG figures (default: write them)");
  cmd->add_flag("--no-report", f->output.no_report,
                "Skip the report.html files (default: write them)");
  cmd->add_flag("--mat", f->output.mat,
                "Also write log.mat (MATLAB/Octave) beside every log.csv; default: off");
  cmd->footer(
      "Exit status: 0 every flight ran to the end (completed or unfinished), 1 a flight crashed or "
      "was infeasible (the results "
      "are still written), 2 bad flags or a refused --out, 3 bad mission file, 4 I/O error or "
      "--out busy, 130/143 interrupted.");
  cmd->callback([f] {
    const std::string who = "arclmi compare";
    std::optional<Base> base = LoadBase(who, f->mission);
    if (!base) return;
    scenario::ComparisonPlan plan;
    if (f->controllers.empty()) {
      plan.controllers =
          base->file_controllers.empty() ? controllers::ControllerNames() : base->file_controllers;
    } else {
      plan.controllers = f->controllers;
    }
    plan.seeds = f->seeds;
    try {
      (void)scenario::ComparisonFlights(base->flight, plan);  // checks the plan before flying
    } catch (const std::invalid_argument& e) {
      std::cerr << who << ": --" << e.what() << "\n";
      PendingExitCode() = kExitUsage;
      return;
    }
    const scenario::MissionRunOptions options = f->output.Options();
    const std::string name = base->name;
    auto flight = std::make_shared<scenario::FlightConfig>(base->flight);
    std::vector<std::filesystem::path> inputs;
    if (base->from_file) inputs.push_back(f->mission);
    RunAndReport(
        who + " " + name, name, options,
        [name, flight, plan](const scenario::MissionRunOptions& o) {
          return scenario::RunComparison(name, *flight, plan, o);
        },
        inputs);
    if (PendingExitCode() == kExitOk || PendingExitCode() == kExitRunFailed)
      std::cout << "table: " << (std::filesystem::path(f->output.out) / "comparison.md").string()
                << "\n";
  });
}

}  // namespace arclmi::app
