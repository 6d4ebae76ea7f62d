// arclmi campaign run FILE --out DIR [--jobs N] [--shard K/N]: a mission flown many times over a
// grid and random draws (docs/campaigns.md); merge SHARD_DIR... --out DIR; replay DIR --run ID
// --out RUN_DIR; check FILE. Exit 0 complete (whatever the runs did: their statuses are the
// result), 2 bad flags or an unusable DIR, 3 bad campaign or mission file, 4 I/O, 130/143
// interrupted (the rows flown stay; the same command resumes). replay: 0 when the replayed row
// equals the campaign's, 1 when it differs.
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "arclmi/campaign/campaign_run.hpp"
#include "arclmi/campaign/run_row.hpp"
#include "arclmi/config/yaml_view.hpp"
#include "arclmi/report/output_directory.hpp"
#include "commands.hpp"
#include "run_support.hpp"

namespace arclmi::app {
namespace {

namespace fs = std::filesystem;

// "1 min 05 s", "3 h 02 min", "12 s".
std::string Duration(double s) {
  char buf[48];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", t / 3600, (t % 3600) / 60);
  } else if (t >= 60) {
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", t / 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld s", t);
  }
  return buf;
}

// The `\r` line on a terminal: runs done, failures, rate and the time left.
class CampaignProgressLine {
 public:
  explicit CampaignProgressLine(std::string name)
      : name_(std::move(name)), tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const campaign::CampaignProgress& p) {
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(200) && p.done < p.total) return;
    last_ = now;
    shown_ = true;
    const double rate = p.elapsed_s > 0.0 ? static_cast<double>(p.flown) / p.elapsed_s : 0.0;
    std::string eta = "ETA -";
    if (rate > 0.0) eta = "ETA " + Duration(static_cast<double>(p.total - p.done) / rate);
    std::fprintf(stderr,
                 "\r%s: %llu / %llu runs (%3.0f %%), %llu not completed, %.1f runs/s, %s\033[K",
                 name_.c_str(), static_cast<unsigned long long>(p.done),
                 static_cast<unsigned long long>(p.total),
                 p.total > 0 ? 100.0 * static_cast<double>(p.done) / p.total : 100.0,
                 static_cast<unsigned long long>(p.failed), rate, eta.c_str());
    std::fflush(stderr);
  }
  void Clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  std::string name_;
  bool tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

struct KeepFlags {
  std::size_t failures = 20, worst = 5;
  std::string metric = "max_position_error_m";
  bool plots = false, no_report = false, restart = false;
};

void AddKeepFlags(CLI::App* cmd, KeepFlags& k) {
  std::string metrics;
  for (const std::string& m : campaign::RowMetrics()) metrics += (metrics.empty() ? "" : ", ") + m;
  cmd->add_option("--keep-failures", k.failures,
                  "Keep the full outputs (log, summary, report) of the first N runs that did not "
                  "run to the end [-], >= 0")
      ->default_val(k.failures);
  cmd->add_option("--keep-worst", k.worst,
                  "Keep the full outputs of the N runs with the largest --worst-by [-], >= 0")
      ->default_val(k.worst);
  cmd->add_option("--worst-by", k.metric, "The metric that ranks the worst runs: " + metrics)
      ->default_val(k.metric)
      ->check(CLI::IsMember(campaign::RowMetrics()));
  cmd->add_flag("--plots", k.plots,
                "Also draw the kept runs' PNG figures (default: report.html only)");
  cmd->add_flag("--no-report", k.no_report, "Skip the campaign's report.html (default: write it)");
  cmd->add_flag("--restart", k.restart,
                "DIR holds a campaign flown from another campaign file (or shard): discard its "
                "runs and fly this one from the start (only the campaign's own files are removed)");
}

campaign::CampaignRunOptions Options(const std::string& out, const KeepFlags& k) {
  campaign::CampaignRunOptions o;
  o.out_dir = out;
  o.keep.failures = k.failures;
  o.keep.worst = k.worst;
  o.keep.metric = k.metric;
  o.keep.plots = k.plots;
  o.report = !k.no_report;
  o.restart = k.restart;
  return o;
}

// The shard from SLURM_ARRAY_TASK_ID / _COUNT (/ _MIN, _STEP) when they are set.
std::optional<campaign::Shard> ShardFromSlurm(std::string& why) {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return std::nullopt;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const char* step = std::getenv("SLURM_ARRAY_TASK_STEP");
  const long i = std::atol(id), n = std::atol(count), lo = min ? std::atol(min) : 1,
             st = step ? std::max(1L, std::atol(step)) : 1;
  why = std::string("SLURM_ARRAY_TASK_ID=") + id + ", SLURM_ARRAY_TASK_COUNT=" + count;
  if (n < 1 || i < lo || (i - lo) % st != 0 || (i - lo) / st + 1 > n) {
    throw std::invalid_argument(why + " do not make a shard K/N; give --shard K/N");
  }
  return campaign::Shard{static_cast<std::uint64_t>((i - lo) / st + 1),
                         static_cast<std::uint64_t>(n)};
}

// Runs `body`, mapping the campaign's exceptions to exit codes with `who` in the message.
template <class Body>
void Guarded(const std::string& who, Body body) {
  try {
    body();
  } catch (const config::ConfigError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitBadInput;
  } catch (const campaign::CampaignDirError& e) {
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitUsage;
  } catch (const report::OutputRefused& e) {  // the output contract (README "Output directories")
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitUsage;
  } catch (const std::exception& e) {
    if (const int sig = StopSignal(); sig != 0) {
      std::cerr << who << ": interrupted by " << report::SignalName(sig) << " (" << e.what()
                << ")\n";
      PendingExitCode() = 128 + sig;
      return;
    }
    std::cerr << who << ": " << e.what() << "\n";
    PendingExitCode() = kExitIoError;
  }
}

void Report(const std::string& who, const campaign::CampaignRunResult& r, const std::string& what) {
  for (const std::string& w : r.warnings) std::cerr << who << ": warning: " << w << "\n";
  if (!r.complete) return;
  std::cout << what << ": " << r.runs << " runs (" << r.done_before << " already in "
            << r.out_dir.string() << ", " << r.flown << " now)";
  std::string sep = "; ";
  for (const auto& [status, n] : r.statuses) {
    std::cout << sep << n << " " << status;
    sep = ", ";
  }
  std::cout << "\n";
  if (!r.bound_outside.empty()) {
    std::cout << "certified bound (2.40):";
    sep = " ";
    for (const auto& [controller, n] : r.bound_outside) {
      std::cout << sep << controller << " " << n.first << " of " << n.second << " runs outside";
      sep = ", ";
    }
    std::cout << "\n";
  }
  if (!r.statuses.empty()) {
    std::cout << "wrote " << (r.out_dir / "runs.csv").string() << ", "
              << (r.out_dir / "campaign.json").string() << " and " << r.kept << " kept runs under "
              << (r.out_dir / "runs").string() << "\n";
  } else {
    std::cout << "wrote " << (r.out_dir / "runs.csv").string()
              << " (a shard: merge the shards with `arclmi campaign merge`)\n";
  }
}

void AddRun(CLI::App& campaign) {
  struct Flags {
    std::string file, out, shard;
    unsigned jobs = 0;
    KeepFlags keep;
  };
  auto f = std::make_shared<Flags>();
  auto* cmd = campaign.add_subcommand(
      "run",
      "Fly a campaign file (docs/campaigns.md) into DIR: runs.csv, campaign.json, report.html "
      "and the kept runs. Started again, it flies only the runs DIR lacks.");
  cmd->add_option("FILE", f->file, "Campaign file (YAML; campaigns/*.yaml are shipped) [path]")
      ->required();
  cmd->add_option("--out", f->out, "Campaign directory: new, empty, or one to resume [path]")
      ->required();
  cmd->add_option("--jobs", f->jobs,
                  "Worker processes [-], >= 1; default: one per CPU this process may use")
      ->check(CLI::Range(1U, 256U));
  cmd->add_option("--shard", f->shard,
                  "Fly only shard K of N (runs with run % N == K - 1) into DIR, for `arclmi "
                  "campaign merge` [K/N]; default: SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT "
                  "when set, else the whole campaign");
  AddKeepFlags(cmd, f->keep);
  cmd->footer(
      "Exit status: 0 the campaign (or shard) is complete, whatever its runs did; 2 bad flags or "
      "a DIR that holds something else; 3 bad campaign or mission file (nothing flown); 4 I/O "
      "error; 130/143 interrupted (the same command resumes).");
  cmd->callback([f] {
    const std::string who = "arclmi campaign run " + f->file;
    Guarded(who, [&] {
      campaign::CampaignRunOptions o = Options(f->out, f->keep);
      o.jobs = f->jobs;
      std::string slurm;
      if (!f->shard.empty()) {
        o.shard = campaign::Shard::Parse(f->shard);
      } else if (const auto s = ShardFromSlurm(slurm)) {
        o.shard = *s;
        std::cerr << who << ": shard " << s->index << "/" << s->count << " (" << slurm << ")\n";
      }
      const campaign::CampaignSource source = campaign::ReadCampaignSource(f->file);
      StopSignals signals;
      auto line = std::make_shared<CampaignProgressLine>(
          campaign::ReadCampaignSpec(
              config::YamlView::LoadString(source.campaign_text, source.campaign_source),
              source.campaign_stem)
              .name);
      o.progress = [line](const campaign::CampaignProgress& p) { (*line)(p); };
      o.stop = &StopSignal();
      campaign::CampaignRunResult r;
      try {
        r = campaign::RunCampaign(source, o);
      } catch (...) {
        line->Clear();
        throw;
      }
      line->Clear();
      if (StopSignal() != 0 && !r.complete) {
        std::cerr << who << ": interrupted; " << r.done_before + r.flown << " of " << r.runs
                  << " runs are in " << o.out_dir.string() << "; the same command flies the rest\n";
        PendingExitCode() = 128 + StopSignal();
        return;
      }
      Report(who, r, "campaign");
      PendingExitCode() = r.complete ? kExitOk : kExitIoError;
    });
  });
}

void AddMerge(CLI::App& campaign) {
  struct Flags {
    std::vector<std::string> shards;
    std::string out;
    KeepFlags keep;
  };
  auto f = std::make_shared<Flags>();
  auto* cmd = campaign.add_subcommand(
      "merge",
      "Merge the shard directories of one campaign (`campaign run --shard K/N`) into DIR: the "
      "same runs.csv, campaign.json, report.html and kept runs as a single-machine run");
  cmd->add_option("SHARD_DIR", f->shards, "Every shard directory of the campaign, once [path]")
      ->required();
  cmd->add_option("--out", f->out, "Campaign directory for the merged campaign [path]")->required();
  AddKeepFlags(cmd, f->keep);
  cmd->callback([f] {
    const std::string who = "arclmi campaign merge";
    Guarded(who, [&] {
      std::vector<fs::path> dirs(f->shards.begin(), f->shards.end());
      const campaign::CampaignRunResult r = campaign::MergeCampaign(dirs, Options(f->out, f->keep));
      Report(who, r, "merged campaign");
      PendingExitCode() = r.complete ? kExitOk : kExitIoError;
    });
  });
}

void AddReplay(CLI::App& campaign) {
  struct Flags {
    std::string dir;
    std::uint64_t run = 0;
    RunOutputFlags output;
  };
  auto f = std::make_shared<Flags>();
  auto* cmd = campaign.add_subcommand(
      "replay",
      "Write run ID of the campaign in DIR as a complete mission file (RUN_DIR/mission.yaml, every "
      "drawn value filled in) and fly it with full outputs into RUN_DIR; checks that its row "
      "equals the campaign's");
  cmd->add_option("DIR", f->dir, "Campaign directory (of `campaign run` or `merge`) [path]")
      ->required();
  cmd->add_option("--run", f->run, "The run's id (the run column of runs.csv) [-]")->required();
  cmd->add_option("--out", f->output.out,
                  "Output directory of the flight [path]: new, empty, or earlier results of "
                  "arclmi (replaced as a whole when complete); anything else is refused (README "
                  "\"Output directories\")")
      ->required();
  cmd->add_flag("--no-plots", f->output.no_plots, "Skip the PNG figures (default: write them)");
  cmd->add_flag("--no-report", f->output.no_report, "Skip report.html (default: write it)");
  cmd->add_flag("--mat", f->output.mat, "Also write log.mat (MATLAB/Octave)");
  cmd->footer(
      "Exit status: 0 the replayed row equals the campaign's (apart from the timing "
      "columns), 1 it differs, 2 no such run or not a campaign directory, 4 I/O error.");
  cmd->callback([f] {
    const std::string who = "arclmi campaign replay " + f->dir;
    const fs::path inputs[] = {f->dir};  // the campaign directory is protected like an input
    if (!CheckOutOrReport(who, f->output.out, inputs)) return;
    StopSignals signals;
    Guarded(who, [&] {
      const campaign::ReplayResult r = campaign::ReplayRun(f->dir, f->run, f->output.Options());
      for (const auto& w : r.report.warnings) std::cerr << who << ": warning: " << w << "\n";
      if (!r.report.committed) {
        const int sig = StopSignal() != 0 ? StopSignal() : SIGINT;
        std::cerr << who << ": interrupted by " << report::SignalName(sig) << "\n"
                  << r.report.message;
        PendingExitCode() = 128 + sig;
        return;
      }
      std::cout << r.report.message
                << "mission file: " << (fs::path(f->output.out) / "mission.yaml").string() << "\n";
      if (r.matches) {
        std::cout << "run " << f->run << " reproduced: its row equals the campaign's\n";
        PendingExitCode() = kExitOk;
      } else {
        std::cerr << who << ": run " << f->run
                  << " did NOT reproduce its row\n  campaign: " << r.campaign_row
                  << "\n  replayed: " << r.row << "\n";
        PendingExitCode() = kExitRunFailed;
      }
    });
  });
}

void AddCheck(CLI::App& campaign) {
  auto file = std::make_shared<std::string>();
  auto* cmd = campaign.add_subcommand(
      "check",
      "Read and check a campaign file as `campaign run` does before it flies (every grid cell "
      "with each drawn key at its extremes), and print its size; flies nothing");
  cmd->add_option("FILE", *file, "Campaign file (YAML) [path]")->required();
  cmd->footer(
      "Exit status: 0 the file is valid, 3 it is not or cannot be read (the message says "
      "where).");
  cmd->callback([file] {
    Guarded("arclmi campaign check " + *file, [&] {
      const campaign::CampaignPlan plan = campaign::PlanOf(campaign::ReadCampaignSource(*file));
      std::cout << *file << ": campaign '" << plan.spec().name << "', mission '"
                << plan.mission_name() << "': " << plan.run_count()
                << " runs = " << plan.cell_count() << " grid cells x " << plan.spec().runs
                << " draws x " << plan.controllers().size() << " controllers (";
      for (std::size_t i = 0; i < plan.controllers().size(); ++i)
        std::cout << (i ? ", " : "") << plan.controllers()[i];
      std::cout << ")\n";
      PendingExitCode() = kExitOk;
    });
  });
}

}  // namespace

void RegisterCampaignCommand(CLI::App& app) {
  auto* campaign = app.add_subcommand(
      "campaign",
      "Campaigns: one mission flown many times over a grid of conditions and random draws, on "
      "all cores or as a Slurm job array (docs/campaigns.md)");
  campaign->require_subcommand(1);
  AddRun(*campaign);
  AddMerge(*campaign);
  AddReplay(*campaign);
  AddCheck(*campaign);
}

}  // namespace arclmi::app
