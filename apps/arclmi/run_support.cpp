// Shared by `arclmi run` and `arclmi compare` (run_support.hpp).
#include "run_support.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "arclmi/report/interrupt.hpp"
#include "arclmi/report/output_directory.hpp"
#include "commands.hpp"

namespace arclmi::app {
namespace {

// ------------------------------------------------------------------ progress

// A one-line `\r` percentage of simulated time on stderr, at most 10 updates per wall second,
// only when stderr is a terminal. Returns false (abort) once a stop signal arrived.
class ProgressLine {
 public:
  explicit ProgressLine(std::string name) : name_(std::move(name)), tty_(isatty(STDERR_FILENO)) {}
  bool operator()(const scenario::RunProgress& p) {
    if (report::StopSignal() != 0) return false;
    if (!tty_) return true;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(100)) return true;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\r%s: %3.0f %%  %s %5.1f / %.0f s simulated\033[K", name_.c_str(),
                 100.0 * p.Fraction(), p.label.c_str(), p.t_s, p.duration_s);
    std::fflush(stderr);
    return true;
  }
  // Erases the line before the run's own messages.
  void Clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  std::string name_;
  bool tty_ = false;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

void RunAndReport(
    const std::string& who, const std::string& name, scenario::MissionRunOptions options,
    const std::function<scenario::MissionRunReport(const scenario::MissionRunOptions&)>& runner,
    std::span<const std::filesystem::path> inputs) {
  if (!CheckOutOrReport(who, options.out_dir, inputs)) return;
  report::StopSignals signals;
  auto progress = std::make_shared<ProgressLine>(name);
  options.progress = [progress](const scenario::RunProgress& p) { return (*progress)(p); };
  scenario::MissionRunReport report;
  try {
    report = runner(options);
  } catch (const report::OutputRefused& e) {
    progress->Clear();
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitUsage;
    return;
  } catch (const report::OutputBusy& e) {
    progress->Clear();
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitIoError;
    return;
  } catch (const std::invalid_argument& e) {
    progress->Clear();
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitInternal;  // the flags and files were checked: a bug
    return;
  } catch (const std::exception& e) {
    progress->Clear();
    if (const int sig = report::StopSignal(); sig != 0) {  // e.g. gnuplot stopped by the signal
      std::cerr << who << ": interrupted by " << report::SignalName(sig) << " (" << e.what()
                << "); nothing committed to " << options.out_dir.string()
                << LeftoverNote(options.out_dir) << "\n";
      PendingExitCode() = 128 + sig;
      return;
    }
    std::cerr << who << ": cannot write " << options.out_dir.string() << ": " << e.what()
              << "; nothing committed" << LeftoverNote(options.out_dir) << "\n";
    PendingExitCode() = kExitIoError;
    return;
  }
  progress->Clear();
  for (const auto& w : report.warnings) std::cerr << who << ": warning: " << w << "\n";
  if (!report.committed) {
    const int sig = report::StopSignal() != 0 ? report::StopSignal() : SIGINT;
    std::cerr << who << ": interrupted by " << report::SignalName(sig) << "\n" << report.message;
    PendingExitCode() = 128 + sig;
    return;
  }
  (report.ok ? std::cout : std::cerr) << report.message;
  PendingExitCode() = report.ok ? kExitOk : kExitRunFailed;
}

std::string LeftoverNote(const std::filesystem::path& out) {
  std::string note;
  for (const std::filesystem::path& p : report::StagingOfThisProcess(out))
    note += (note.empty() ? "; partial results (not committed) in " : ", ") + p.string();
  return note;
}

bool CheckOutOrReport(const std::string& who, const std::filesystem::path& out,
                      std::span<const std::filesystem::path> inputs) {
  try {
    (void)report::CheckOutputTarget(out, inputs);
    return true;
  } catch (const report::OutputRefused& e) {
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitUsage;
    return false;
  }
}

scenario::MissionRunOptions RunOutputFlags::Options() const {
  scenario::MissionRunOptions options;
  options.out_dir = out;
  options.plots = !no_plots;
  options.html_report = !no_report;
  options.mat = mat;
  if (payload != nullptr && payload->count() > 0) options.payload_mass_kg = payload_kg;
  return options;
}

std::optional<config::MissionFile> LoadMissionFileOrReport(const std::string& who,
                                                           const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {  // a stat, not an open: the file is opened once
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext != ".yaml" && ext != ".yml") {  // a mistyped mission name, not a file
      std::cerr << who << ": unknown mission '" << path
                << "' (`arclmi list` shows them) and no such mission file\n";
      PendingExitCode() = kExitUsage;
      return std::nullopt;
    }
    std::cerr << who << " " << path << ": cannot read the file (no such file)\n";
    PendingExitCode() = kExitIoError;
    return std::nullopt;
  }
  try {
    return config::LoadMissionFile(path);
  } catch (const config::FileReadError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = e.too_large() ? kExitBadInput : kExitIoError;
    return std::nullopt;
  } catch (const config::ConfigError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitBadInput;
    return std::nullopt;
  }
}

}  // namespace arclmi::app
