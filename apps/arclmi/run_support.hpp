#pragma once
/// @file
/// What `arclmi run` and `arclmi compare` share: stop signals, the progress line, running a
/// quadrotor mission runner with both and turning its report into a message and an exit code,
/// and reading a mission file with the documented exit codes.

#include <csignal>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/report/interrupt.hpp"
#include "arclmi/runner/mission_runs.hpp"

namespace arclmi::app {

/// While alive, SIGINT and SIGTERM set StopSignal() to the signal's number instead of killing
/// the process (SA_RESETHAND: a second one kills at once); the old handlers come back after.
/// The one of report/interrupt.hpp, so that gnuplot's wait, the writers and the commit see it.
using report::StopSignals;
/// The signal that arrived under StopSignals (0: none), as a flag a loop can poll.
[[nodiscard]] inline const volatile std::sig_atomic_t& StopSignal() {
  return report::StopSignalFlag();
}

/// The output flags of a quadrotor run from a file or of a comparison: --out, --no-plots,
/// --no-report, --mat, --payload-kg (registered by each command with its own help text).
struct RunOutputFlags {
  std::string out;
  bool no_plots = false, no_report = false, mat = false;
  double payload_kg = 0.0;
  CLI::Option* payload = nullptr;  ///< --payload-kg, to tell "given" from its default
  /// The runner's options: out_dir, plots, report, mat, and the payload mass if given.
  [[nodiscard]] scenario::MissionRunOptions Options() const;
};

/// Checks --out against the output contract (report/output_directory.hpp) with the command's
/// input files; on refusal prints why and sets exit 2. Before any work.
[[nodiscard]] bool CheckOutOrReport(const std::string& who, const std::filesystem::path& out,
                                    std::span<const std::filesystem::path> inputs = {});

/// "; partial results (not committed) in DIR" naming what this process left beside `out` when a
/// run failed or was interrupted before its commit, or "" if it left nothing.
[[nodiscard]] std::string LeftoverNote(const std::filesystem::path& out);

/// Checks --out (CheckOutOrReport, `inputs` are the mission file if any), then runs
/// `runner(options)` with a progress line on a terminal and SIGINT / SIGTERM turned into an
/// abort (the run keeps its staging directory), prints its message to stdout (completed) or
/// stderr, and sets the exit code: 0 completed, 1 failed (results committed), 2 --out refused,
/// 4 I/O or --out busy, 5 internal, 128 + signal when interrupted. `who` prefixes every message
/// ("arclmi run NAME").
void RunAndReport(
    const std::string& who, const std::string& name, scenario::MissionRunOptions options,
    const std::function<scenario::MissionRunReport(const scenario::MissionRunOptions&)>& runner,
    std::span<const std::filesystem::path> inputs = {});

/// Reads a mission file for `who`; on failure prints why and sets the exit code: 2 when `path`
/// is neither a file nor named like one (a mistyped mission name), 4 for a missing or unreadable
/// file, 3 for a malformed or inconsistent one (ConfigError with file:line:column) or one beyond
/// the size limit. The file is opened once (a FIFO works).
[[nodiscard]] std::optional<config::MissionFile> LoadMissionFileOrReport(const std::string& who,
                                                                         const std::string& path);

}  // namespace arclmi::app
