#pragma once
/// @file
/// Running a campaign into a directory, resuming it, merging shards and replaying one run (the
/// I/O edge of campaigns: files, processes). `arclmi campaign run|merge|replay` call these.
///
/// A campaign directory (`--out DIR`):
///   campaign-manifest.json  the campaign file's and the base mission's text, the shard K/N, the
///                           columns: what DIR was flown from (written first; a DIR with it is
///                           this tool's)
///   journal/*.csv           the rows as they were flown, in any order (a header line each)
///   runs.csv                every row of DIR's runs, by run id (written when they are all in)
///   campaign.json           the statistics (summary.hpp); not for a shard of N > 1
///   report.html             the report (report/campaign_report.hpp); not for a shard
///   runs/run-<id>/          the kept runs (failures, worst): mission.yaml, log.csv,
///                           summary.json, report.html (and PNGs with plots)
/// Started again with the same campaign file, a DIR flies only the runs its journals lack and
/// ends with the same files. A different campaign file (or mission file, or shard) is refused
/// unless `restart` (which removes only the files listed above). A DIR that exists without a
/// manifest must be empty.

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "arclmi/campaign/plan.hpp"
#include "arclmi/runner/mission_runs.hpp"

namespace arclmi::campaign {

/// What a campaign is flown from: its file's text and its base mission.
struct CampaignSource {
  std::string campaign_source;  ///< shown in messages: the campaign file's path
  std::string campaign_stem;    ///< the campaign's name when the file has none
  std::string campaign_text;
  BaseMission mission;
};

/// Reads a campaign file and the mission it names: a file relative to the campaign file's
/// directory, or a built-in mission name. Throws config::ConfigError (also for a missing file;
/// the mission's at the `mission:` key).
[[nodiscard]] CampaignSource ReadCampaignSource(const std::filesystem::path& file);
/// Parses and checks the campaign (CampaignPlan::Build). Throws config::ConfigError.
[[nodiscard]] CampaignPlan PlanOf(const CampaignSource& source);

/// A directory that cannot take this campaign (exit 2): not empty and not a campaign's, another
/// campaign's, another shard's, in use by another process, or shards that do not fit together.
class CampaignDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The share of a campaign one machine flies: runs with run % count == index - 1.
struct Shard {
  std::uint64_t index = 1;  ///< 1-based
  std::uint64_t count = 1;
  [[nodiscard]] bool Contains(std::uint64_t run) const { return run % count == index - 1; }
  /// How many of `runs` runs (0 .. runs - 1) are in this shard.
  [[nodiscard]] std::uint64_t RunCount(std::uint64_t runs) const;
  /// "K/N" with 1 <= K <= N; throws std::invalid_argument saying what is wrong.
  static Shard Parse(const std::string& text);
};

/// Which runs keep their full outputs (summary.hpp ChooseKeptRuns) and how they are written.
struct KeepOptions {
  std::size_t failures = 20;  ///< the first N runs that did not run to the end
  std::size_t worst = 5;      ///< the N largest `metric` of the runs that did
  std::string metric = "max_position_error_m";
  bool plots = false;  ///< PNG figures too (report.html is always written)
};

struct CampaignProgress {
  std::uint64_t done = 0;    ///< rows in DIR (before this call and flown since)
  std::uint64_t total = 0;   ///< rows DIR needs (its shard's runs)
  std::uint64_t flown = 0;   ///< flown by this call
  std::uint64_t failed = 0;  ///< of those, not `completed`
  double elapsed_s = 0.0;    ///< [s] wall time of this call's flying
};

struct CampaignRunOptions {
  std::filesystem::path out_dir;
  unsigned jobs = 0;  ///< worker processes; 0: one per CPU this process may use
  Shard shard;
  bool restart = false;  ///< discard a DIR flown from another campaign file (or shard)
  KeepOptions keep;
  bool report = true;  ///< write report.html
  /// Called while flying (about every 0.1 s) and once when the flying ends.
  std::function<void(const CampaignProgress&)> progress;
  /// Non-zero: stop taking runs (the rows flown stay; the same command resumes).
  const volatile std::sig_atomic_t* stop = nullptr;
};

struct CampaignRunResult {
  std::filesystem::path out_dir;
  std::uint64_t runs = 0;         ///< the shard's runs
  std::uint64_t done_before = 0;  ///< rows DIR had when the call started
  std::uint64_t flown = 0;        ///< flown by this call
  bool complete = false;          ///< every row is in and runs.csv (and the summary) written
  std::map<std::string, std::uint64_t> statuses;  ///< rows per status (when complete)
  std::uint64_t kept = 0;                         ///< runs kept with full outputs
  /// Per controller that checks the certified bound (2.40): {runs outside it in some channel,
  /// runs checked} (when complete).
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> bound_outside;
  std::vector<std::string> warnings;
};

/// Flies (or resumes) a campaign or a shard of it into options.out_dir. Throws CampaignDirError,
/// config::ConfigError (the campaign file) and std::runtime_error (I/O).
CampaignRunResult RunCampaign(const CampaignSource& source, const CampaignRunOptions& options);

/// Merges the shard directories of one campaign (every shard 1..N once, each complete) into
/// options.out_dir, which then holds what a single-machine run writes (runs.csv, campaign.json,
/// report.html, the kept runs). options.shard, jobs and stop are not used. Throws
/// CampaignDirError (shards of different campaigns, missing or repeated shards, incomplete
/// shards) and std::runtime_error (I/O).
CampaignRunResult MergeCampaign(const std::vector<std::filesystem::path>& shard_dirs,
                                const CampaignRunOptions& options);

struct ReplayResult {
  scenario::MissionRunReport report;  ///< of the flight into the run directory
  std::string row;                    ///< the replayed flight's row
  std::string campaign_row;           ///< the row in DIR/runs.csv (or DIR's journals)
  /// The rows are equal apart from the timing columns.
  bool matches = false;
};

/// Writes run `run` of the campaign in `campaign_dir` as a complete mission file
/// (options.out_dir/mission.yaml: every grid and drawn value filled in, its controller named)
/// and flies that file with full outputs into options.out_dir. Throws CampaignDirError (not a
/// campaign directory, no such run), std::runtime_error (I/O).
ReplayResult ReplayRun(const std::filesystem::path& campaign_dir, std::uint64_t run,
                       const scenario::MissionRunOptions& options);

/// The complete mission file of a run (what replay writes as mission.yaml).
[[nodiscard]] std::string RunMissionText(const CampaignPlan& plan, std::uint64_t run);

/// A row without its timing columns (what two flights of one run have in common).
[[nodiscard]] std::string WithoutTiming(const std::string& row);

}  // namespace arclmi::campaign
