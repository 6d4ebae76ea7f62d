// arclmi run MISSION --out DIR [flags]: runs a thesis scenario and writes its result directory.
// Missions are rows of kMissions (name -> flags + runner); the quadrotor missions
// package-delivery, controller-comparison and building-inspection are added as rows.
// Exit 0 for a completed run, 1 if the run failed (design infeasible, diverged), 2 bad flags,
// 4 if the output cannot be written, 5 internal error.
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "arclmi/scenario/manipulator.hpp"
#include "arclmi/scenario/missions.hpp"
#include "commands.hpp"

namespace arclmi::app {
namespace {

// ------------------------------------------------------------------ manipulator (Section 2.3)

struct ManipulatorFlags {
  scenario::ManipulatorOptions options;
  std::string out_dir;
  bool no_robust = false;
  bool no_adaptation = false;
  bool no_plots = false;
  bool no_locate = false;
};

void AddManipulatorMission(CLI::App& run) {
  auto flags = std::make_shared<ManipulatorFlags>();
  const scenario::ManipulatorOptions defaults;
  auto* cmd = run.add_subcommand(
      "manipulator",
      "Single-link manipulator of thesis Section 2.3 under ARC-LMI: K synthesised from the "
      "polytope (2.52)-(2.54) by Lemma 2.1.1, 25 s with the switching disturbance until 15 s. "
      "Writes log.csv, summary.json and figures 2.2-2.4 into --out.");
  cmd->add_option("--out", flags->out_dir, "Output directory (replaced atomically) [path]")
      ->required();
  cmd->add_option("--alpha", flags->options.alpha_per_s,
                  "Decay rate alpha of the LMI design [1/s], > 0")
      ->default_val(defaults.alpha_per_s)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--epsilon", flags->options.epsilon,
                  "eps of the tanh smoothing (2.32)-(2.33) [rad/s * N m], > 0; the certified "
                  "radius is sqrt(eps / (lambda_min(P) alpha))")
      ->default_val(defaults.epsilon)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dt-s", flags->options.dt_s,
                  "Control period = RK4 step, control held over it [s], in (0, 0.01]")
      ->default_val(defaults.dt_s)
      ->check(CLI::Range(1e-7, 1e-2));
  cmd->add_option("--duration-s", flags->options.duration_s, "Simulated time [s], > 0")
      ->default_val(defaults.duration_s)
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-robust", flags->no_robust,
                "Turn the robust term u_r off (the thesis's direct adaptive comparison); "
                "default: on");
  cmd->add_flag("--no-adaptation", flags->no_adaptation,
                "Freeze the estimates at theta_hat(0) = [5.25, 0.95] (deterministic robust "
                "comparison); default: adapting");
  cmd->add_flag("--no-locate-switches", flags->no_locate,
                "Do not split RK4 steps at the switching instants of d (default: split)");
  cmd->add_flag("--no-plots", flags->no_plots, "Skip the PNG figures (default: write them)");
  cmd->callback([flags] {
    scenario::ManipulatorOptions o = flags->options;
    o.robust_term = !flags->no_robust;
    o.adaptation = !flags->no_adaptation;
    o.locate_disturbance_switches = !flags->no_locate;
    scenario::ManipulatorResult result;
    try {
      result = scenario::RunManipulator(o);
    } catch (const std::invalid_argument& e) {
      std::cerr << "arclmi run manipulator: " << e.what() << "\n";
      PendingExitCode() = kExitUsage;
      return;
    }
    std::vector<std::string> warnings;
    try {
      warnings = scenario::WriteManipulatorRun(result, flags->out_dir, {!flags->no_plots});
    } catch (const std::exception& e) {
      std::cerr << "arclmi run manipulator: cannot write " << flags->out_dir << ": " << e.what()
                << "\n";
      PendingExitCode() = kExitIoError;
      return;
    }
    for (const auto& w : warnings) std::cerr << "arclmi run manipulator: warning: " << w << "\n";
    const auto& s = result.summary;
    if (!result.ok()) {
      std::cerr << "arclmi run manipulator: " << result.status << ": " << result.reason << "\n";
      PendingExitCode() = kExitRunFailed;
      return;
    }
    std::cout << "manipulator: K = [" << result.config.K(0) << ", " << result.config.K(1)
              << "], lambda_min(P) = " << result.config.lambda_min_P
              << ", max ||z|| = " << s.max_error_norm
              << ", max ||z||/bound = " << s.max_error_to_bound_ratio
              << ", max |z1| (t >= " << o.settle_window_start_s
              << " s) = " << s.max_abs_z1_after_disturbance_rad << " rad, theta_hat(end) = ["
              << s.theta_hat_final(0) << ", " << s.theta_hat_final(1) << "]\n"
              << "wrote " << flags->out_dir << "\n";
    PendingExitCode() = kExitOk;
  });
}

// ------------------------------------------------------------------ quadrotor missions (Section 3.3)
// Rows of scenario::BuiltInMissions(): package-delivery, controller-comparison, building-inspection.

void AddBuiltInMission(CLI::App& run, const scenario::BuiltInMission& mission) {
  auto options = std::make_shared<scenario::MissionRunOptions>();
  auto out = std::make_shared<std::string>();
  auto no_plots = std::make_shared<bool>(false);
  auto* cmd = run.add_subcommand(mission.name, mission.description +
                                                   ". Writes log.csv, summary.json and figures "
                                                   "into --out (docs/missions.md).");
  cmd->add_option("--out", *out, "Output directory (replaced atomically) [path]")->required();
  cmd->add_flag("--no-plots", *no_plots, "Skip the PNG figures (default: write them)");
  if (mission.name == "building-inspection") {
    cmd->add_option("--seed", options->seed, "Seed of the Dryden turbulence [-]")
        ->default_val(scenario::kDefaultInspectionSeed);
  }
  const std::string name = mission.name;
  const auto runner = mission.run;
  cmd->callback([options, out, no_plots, name, runner] {
    options->out_dir = *out;
    options->plots = !*no_plots;
    scenario::MissionRunReport report;
    try {
      report = runner(*options);
    } catch (const std::invalid_argument& e) {
      std::cerr << "arclmi run " << name << ": " << e.what() << "\n";
      PendingExitCode() = kExitInternal;  // the built-in definitions are ours: a bug
      return;
    } catch (const std::exception& e) {
      std::cerr << "arclmi run " << name << ": cannot write " << *out << ": " << e.what() << "\n";
      PendingExitCode() = kExitIoError;
      return;
    }
    (report.ok ? std::cout : std::cerr) << report.message;
    PendingExitCode() = report.ok ? kExitOk : kExitRunFailed;
  });
}

template <int kIndex>
void AddQuadrotorMission(CLI::App& run) {
  AddBuiltInMission(run, scenario::BuiltInMissions().at(kIndex));
}

// ------------------------------------------------------------------ the mission table

struct Mission {
  const char* name;
  void (*add)(CLI::App& run);  // registers the mission's subcommand, flags and runner
};

constexpr Mission kMissions[] = {
    {"manipulator", AddManipulatorMission},
    {"package-delivery", AddQuadrotorMission<0>},
    {"controller-comparison", AddQuadrotorMission<1>},
    {"building-inspection", AddQuadrotorMission<2>},
};

}  // namespace

void RegisterRunCommand(CLI::App& app) {
  auto* run = app.add_subcommand("run", "Run a thesis scenario and write its result directory");
  std::string names;
  for (const Mission& m : kMissions) {
    m.add(*run);
    names += names.empty() ? m.name : std::string(", ") + m.name;
  }
  run->require_subcommand(1);
  run->footer("Missions: " + names + ". `arclmi run MISSION --help` lists each mission's flags.");
}

}  // namespace arclmi::app
