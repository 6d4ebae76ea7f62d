// arclmi run MISSION --out DIR [flags]: runs a thesis scenario and writes its result directory.
// Missions are rows of kMissions (name -> flags + runner); the quadrotor missions
// package-delivery, controller-comparison and building-inspection are added as rows.
// Exit 0 for a completed run, 1 if the run failed (unfinished, crashed, infeasible; the results are
// still committed), 2 bad flags or a refused --out (README "Output directories"), 4 if the output
// cannot be written or another run is writing it, 5 internal error, 128 + the signal number (130
// SIGINT, 143 SIGTERM) for an interrupted run (only the staging directory .NAME.partial-* is
// left). Progress goes to stderr when it is a terminal.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/report/interrupt.hpp"
#include "arclmi/report/output_directory.hpp"
#include "arclmi/runner/manipulator_run.hpp"
#include "arclmi/runner/mission_runs.hpp"
#include "cli_numbers.hpp"
#include "commands.hpp"
#include "run_support.hpp"

namespace arclmi::app {
namespace {

constexpr const char* kOutHelp =
    "Output directory [path]: new, empty, or earlier results of arclmi (replaced as a whole "
    "when the run is complete); anything else is refused (README \"Output directories\")";

// ------------------------------------------------------------------ manipulator (Section 2.3)

struct ManipulatorFlags {
  scenario::ManipulatorOptions options;
  std::string out_dir;
  bool no_robust = false;
  bool no_adaptation = false;
  bool no_plots = false;
  bool no_locate = false;
  bool no_report = false;
  bool mat = false;
};

void AddManipulatorMission(CLI::App& run) {
  auto flags = std::make_shared<ManipulatorFlags>();
  const scenario::ManipulatorOptions defaults;
  auto* cmd = run.add_subcommand(
      "manipulator",
      "Single-link manipulator of thesis Section 2.3 under ARC-LMI: K synthesised from the "
      "polytope (2.52)-(2.54) by Lemma 2.1.1, 25 s with the switching disturbance until 15 s. "
      "Writes log.csv, summary.json, report.html and figures 2.2-2.4 into --out.");
  cmd->add_option("--out", flags->out_dir, kOutHelp)->required();
  cmd->add_option("--alpha", flags->options.alpha_per_s,
                  "Decay rate alpha of the LMI design [1/s], > 0")
      ->default_val(defaults.alpha_per_s)
      ->check(PositiveNumber("1/s"));
  cmd->add_option("--epsilon", flags->options.epsilon,
                  "eps of the tanh smoothing (2.32)-(2.33) [rad/s * N m], > 0; the certified "
                  "radius is sqrt(eps / (lambda_min(P) alpha))")
      ->default_val(defaults.epsilon)
      ->check(PositiveNumber("rad/s N m"));
  cmd->add_option("--dt-s", flags->options.dt_s,
                  "Control period = RK4 step, control held over it [s], in (0, 0.01]")
      ->default_val(defaults.dt_s)
      ->check(NumberIn(1e-7, 1e-2, "s"));
  cmd->add_option("--duration-s", flags->options.duration_s, "Simulated time [s], > 0")
      ->default_val(defaults.duration_s)
      ->check(PositiveNumber("s"));
  cmd->add_option("--log-every", flags->options.log_every_steps,
                  "Write every N-th control step to log.csv [-], >= 1 (the summary and the "
                  "bound check use every step; 10 gives a 1 MB log instead of 9 MB)")
      ->default_val(defaults.log_every_steps)
      ->check(IntegerIn(1, 100'000'000, "steps"));
  cmd->add_flag("--no-robust", flags->no_robust,
                "Turn the robust term u_r off (the thesis's direct adaptive comparison); "
                "default: on");
  cmd->add_flag("--no-adaptation", flags->no_adaptation,
                "Freeze the estimates at theta_hat(0) = [5.25, 0.95] (deterministic robust "
                "comparison); default: adapting");
  cmd->add_flag("--no-locate-switches", flags->no_locate,
                "Do not split RK4 steps at the switching instants of d (default: split)");
  cmd->add_flag("--no-plots", flags->no_plots, "Skip the PNG figures (default: write them)");
  cmd->add_flag("--no-report", flags->no_report, "Skip report.html (default: write it)");
  cmd->add_flag("--mat", flags->mat,
                "Also write log.mat (MATLAB/Octave, the columns of log.csv); default: off");
  cmd->callback([flags] {
    scenario::ManipulatorOptions o = flags->options;
    o.robust_term = !flags->no_robust;
    o.adaptation = !flags->no_adaptation;
    o.locate_disturbance_switches = !flags->no_locate;
    const std::string who = "arclmi run manipulator";
    if (!CheckOutOrReport(who, flags->out_dir)) return;
    report::StopSignals signals;
    scenario::ManipulatorResult result;
    try {
      result = scenario::RunManipulator(o, [](double) { return report::StopSignal() == 0; });
    } catch (const std::invalid_argument& e) {
      std::cerr << "arclmi run manipulator: " << e.what() << "\n";
      PendingExitCode() = kExitUsage;
      return;
    }
    // Stopped: what was simulated goes to the staging directory as an aborted summary (the
    // commit refuses once a signal arrived), never to --out.
    if (const int sig = report::StopSignal(); sig != 0 && result.status == "aborted") {
      result.reason = std::string("interrupted by ") + report::SignalName(sig) + ", " +
                      result.reason;
    }
    std::vector<std::string> warnings;
    try {
      warnings = scenario::WriteManipulatorRun(result, flags->out_dir,
                                               {!flags->no_plots, !flags->no_report, flags->mat});
    } catch (const report::OutputRefused& e) {
      std::cerr << who << ": " << e.what() << "\n";
      PendingExitCode() = kExitUsage;
      return;
    } catch (const report::OutputBusy& e) {
      std::cerr << who << ": " << e.what() << "\n";
      PendingExitCode() = kExitIoError;
      return;
    } catch (const std::exception& e) {
      if (const int sig = report::StopSignal(); sig != 0) {
        std::cerr << who << ": interrupted by " << report::SignalName(sig) << " (" << e.what()
                  << "); nothing committed to " << flags->out_dir << LeftoverNote(flags->out_dir)
                  << "\n";
        PendingExitCode() = 128 + sig;
        return;
      }
      std::cerr << "arclmi run manipulator: cannot write " << flags->out_dir << ": " << e.what()
                << "; nothing committed" << LeftoverNote(flags->out_dir) << "\n";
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

// ------------------------------------------------------------------ quadrotor missions
// (Section 3.3) Rows of scenario::BuiltInMissions(): package-delivery, controller-comparison,
// building-inspection.

void AddBuiltInMission(CLI::App& run, const scenario::BuiltInMission& mission) {
  auto options = std::make_shared<scenario::MissionRunOptions>();
  auto out = std::make_shared<std::string>();
  auto no_plots = std::make_shared<bool>(false);
  auto no_report = std::make_shared<bool>(false);
  auto payload_kg = std::make_shared<double>(0.0);
  auto* cmd = run.add_subcommand(mission.name, mission.description +
                                                   ". Writes log.csv, summary.json, report.html "
                                                   "and figures into --out (docs/missions.md).");
  cmd->add_option("--out", *out, kOutHelp)->required();
  cmd->add_flag("--no-plots", *no_plots, "Skip the PNG figures (default: write them)");
  cmd->add_flag("--no-report", *no_report, "Skip report.html (default: write it)");
  cmd->add_flag("--mat", options->mat,
                "Also write log.mat (MATLAB/Octave, the columns of log.csv) beside every log.csv; "
                "default: off");
  auto* payload =
      cmd->add_option("--payload-kg", *payload_kg,
                      "Payload mass [kg], >= 0, replacing the mission's (default: the mission's; "
                      "a payload the rotors cannot hold in hover makes the run infeasible)")
          ->check(NumberIn(0.0, 1000.0, "kg"));
  if (mission.name == "building-inspection") {
    cmd->add_option("--seed", options->seed, "Seed of the Dryden turbulence [-], 0 to 2^64 - 1")
        ->default_val(scenario::kDefaultInspectionSeed)
        ->check(Seed());
  }
  const std::string name = mission.name;
  const auto runner = mission.run;
  cmd->callback([options, out, no_plots, no_report, payload_kg, payload, name, runner] {
    options->out_dir = *out;
    options->plots = !*no_plots;
    options->html_report = !*no_report;
    if (payload->count() > 0) options->payload_mass_kg = *payload_kg;
    RunAndReport("arclmi run " + name, name, *options, runner);
  });
}

template <int kIndex>
void AddQuadrotorMission(CLI::App& run) {
  AddBuiltInMission(run, scenario::BuiltInMissions().at(kIndex));
}

// ------------------------------------------------------------------ mission files
// `arclmi run FILE.yaml --out DIR`: a positional of `run` itself (a subcommand name wins).

void AddMissionFileMode(CLI::App& run) {
  struct FileFlags {
    std::string file;
    RunOutputFlags output;
    std::uint64_t seed = 0;
  };
  auto f = std::make_shared<FileFlags>();
  run.add_option("MISSION_FILE", f->file,
                 "Mission file (YAML; scenarios/*.yaml are the shipped missions) [path]");
  run.add_option("--out", f->output.out, std::string("With MISSION_FILE: ") + kOutHelp);
  run.add_flag("--no-plots", f->output.no_plots, "With MISSION_FILE: skip the PNG figures");
  run.add_flag("--no-report", f->output.no_report, "With MISSION_FILE: skip report.html");
  run.add_flag("--mat", f->output.mat,
               "With MISSION_FILE: also write log.mat beside every log.csv");
  f->output.payload =
      run.add_option("--payload-kg", f->output.payload_kg,
                     "With MISSION_FILE: payload mass [kg], >= 0, replacing the file's")
          ->check(NumberIn(0.0, 1000.0, "kg"));
  auto* seed = run.add_option("--seed", f->seed,
                              "With MISSION_FILE: Dryden seed [-], replacing the file's (needs "
                              "turbulence in its wind:)")
                   ->check(Seed());
  CLI::App* self = &run;
  run.callback([f, seed, self] {
    if (!self->get_subcommands().empty()) return;  // a built-in mission ran
    if (f->file.empty()) {
      std::cerr << "arclmi run: give a MISSION (arclmi list) or a MISSION_FILE\n";
      PendingExitCode() = kExitUsage;
      return;
    }
    const std::string who = "arclmi run " + f->file;
    if (f->output.out.empty()) {
      std::cerr << who << ": --out is required\n";
      PendingExitCode() = kExitUsage;
      return;
    }
    std::optional<config::MissionFile> loaded = LoadMissionFileOrReport("arclmi run", f->file);
    if (!loaded) return;
    config::MissionFile& mission = *loaded;
    if (seed->count() > 0) {
      for (scenario::FlightConfig& c : mission.flights) {
        if (!c.wind.turbulence) {
          std::cerr << who << ": --seed: the mission has no turbulence in its wind: section\n";
          PendingExitCode() = kExitUsage;
          return;
        }
        c.wind.turbulence->seed = f->seed;
      }
    }
    const scenario::MissionRunOptions options = f->output.Options();
    auto flights = std::make_shared<std::vector<scenario::FlightConfig>>(mission.flights);
    const std::string name = mission.name;
    const std::vector<std::filesystem::path> inputs = {f->file};
    RunAndReport(
        who, name, options,
        [flights, name](const scenario::MissionRunOptions& o) {
          return scenario::RunFlights(name, *flights, o);
        },
        inputs);
  });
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
  AddMissionFileMode(*run);
  run->require_subcommand(0, 1);
  run->footer("Missions: " + names +
              ". `arclmi run MISSION --help` lists each mission's flags; `arclmi list` describes "
              "them. A MISSION_FILE (scenarios/*.yaml, docs/missions.md) takes the flags above.");
}

}  // namespace arclmi::app
