#pragma once
/// @file
/// What a campaign's rows add up to: campaign.json (outcome fractions with Wilson 95 %
/// intervals and min / median / p95 / max of every metric, per controller and per grid cell and
/// controller), the runs kept with full logs, and the data the report draws. Pure: the rows come
/// in as the fields of runs.csv.
///
/// Outcomes: completed (every waypoint and hold done), unfinished (ran to the end without
/// finishing the mission), crashed, infeasible (nothing flown: a failed design, or a hover trim
/// beyond the rotor limit), aborted, invalid (the drawn values make an invalid
/// mission), error (the flight threw or its process died). The metric statistics are over the
/// runs that ran to the end (completed or unfinished): a crashed flight's maximum covers only the
/// time it flew, so it is counted in the outcome fractions instead.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "arclmi/campaign/plan.hpp"

namespace arclmi::campaign {

enum class Outcome : std::uint8_t {
  kCompleted,
  kUnfinished,
  kCrashed,
  kInfeasible,
  kAborted,
  kInvalid,
  kError,
};
inline constexpr int kOutcomeCount = 7;
/// "completed", "unfinished", "crashed", "infeasible", "aborted", "invalid", "error".
[[nodiscard]] const char* ToString(Outcome outcome);
/// The outcome of a row's status field (the flight's summary.json `status`); kError for any
/// other text.
[[nodiscard]] Outcome ClassifyOutcome(std::string_view status);
/// Completed or unfinished: the flight ran for its whole duration.
[[nodiscard]] bool RanToEnd(Outcome outcome);

/// The numbers of runs.csv a summary needs, column by column (about 200 bytes per run).
class RunTable {
 public:
  explicit RunTable(const CampaignPlan& plan);
  /// Adds a row of runs.csv (its fields in RowColumns order). Throws std::invalid_argument
  /// naming the run for a row of the wrong length or with a run, cell or controller outside the
  /// campaign.
  void Add(const std::vector<std::string>& fields);

  [[nodiscard]] std::size_t size() const { return run_.size(); }
  [[nodiscard]] std::uint64_t run(std::size_t i) const { return run_[i]; }
  [[nodiscard]] std::uint64_t cell(std::size_t i) const { return cell_[i]; }
  [[nodiscard]] std::size_t controller(std::size_t i) const { return controller_[i]; }
  [[nodiscard]] Outcome outcome(std::size_t i) const { return outcome_[i]; }
  /// Metric m (index into RowMetrics()) of row i; NaN where the row has none.
  [[nodiscard]] double metric(std::size_t m, std::size_t i) const { return metrics_[m][i]; }
  /// The drawn value of vary item v of row i as a number; NaN if it is not one.
  [[nodiscard]] double drawn(std::size_t v, std::size_t i) const { return drawn_[v][i]; }

 private:
  const CampaignPlan* plan_;
  std::size_t columns_ = 0;
  std::size_t first_drawn_ = 0, status_ = 0, first_metric_ = 0;
  std::vector<std::uint64_t> run_, cell_;
  std::vector<std::uint16_t> controller_;
  std::vector<Outcome> outcome_;
  std::vector<std::vector<double>> metrics_;
  std::vector<std::vector<double>> drawn_;
};

/// A run whose full outputs the campaign keeps (runs/run-<id>/).
struct KeptRun {
  std::uint64_t run = 0;
  std::string why;  ///< "crashed", "infeasible", ... or "worst max_position_error_m"
};

/// Which runs keep their full outputs: the first `failures` runs (by run id) that did not run to
/// the end, and the `worst` runs with the largest `metric` among those that did (ties: lower
/// run id first), in run order. Throws std::invalid_argument for a metric not in RowMetrics().
[[nodiscard]] std::vector<KeptRun> ChooseKeptRuns(const RunTable& table, std::size_t failures,
                                                  std::size_t worst, const std::string& metric);

/// campaign.json:
///   {"campaign", "description", "mission", "seed", "runs_per_cell", "runs": N,
///    "controllers": [...], "grid": [{"key", "values": [...]}],
///    "vary": [{"key", "distribution"}], "metrics": [...], "outcomes": [...],
///    "overall": {controller: GROUP}, "cells": [{"cell", "values": {key: value},
///    "controllers": {controller: GROUP}}], "kept_runs": [{"run", "why", "dir"}]}
/// GROUP = {"runs", "outcomes": {outcome: {"count", "fraction", "wilson95": [lo, hi]}},
///          "metrics": {metric: {"count", "min", "median", "p95", "max"}}}
/// (a metric no run of the group has is left out). Throws std::invalid_argument if the table
/// does not hold every run of the plan exactly once.
[[nodiscard]] nlohmann::json CampaignSummaryJson(const CampaignPlan& plan, const RunTable& table,
                                                 const std::vector<KeptRun>& kept);

/// The data report.html draws (report/campaign_report.hpp), bounded whatever the run count:
///   "heatmaps": per pair of grid keys that take several values (or the one such key) and
///               controller, per value pair, the runs,
///               the completed and crashed fractions and each metric's median, pooled over the
///               other keys;
///   "cdfs":     per controller and metric, at most 400 points of the empirical CDF;
///   "scatter":  per controller, at most 4000 runs (evenly by run id) with their drawn values and
///               metrics, for each metric against each drawn value;
///   "kept":     the kept runs with their outcome and metrics, linked to runs/run-<id>/.
[[nodiscard]] nlohmann::json CampaignReportData(const CampaignPlan& plan, const RunTable& table,
                                                const std::vector<KeptRun>& kept);

/// "run-000042": the directory of a kept run under runs/.
[[nodiscard]] std::string KeptRunDirName(std::uint64_t run);

}  // namespace arclmi::campaign
