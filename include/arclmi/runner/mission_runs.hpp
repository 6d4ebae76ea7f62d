#pragma once
/// @file
/// The runners of the built-in missions and of mission files (`arclmi run`, `arclmi compare`):
/// each flies its flights (timed: runner/timed_flight.hpp), stages the result directory and
/// writes the logs, summary.json, the figures and report.html (the I/O edge of a mission run).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "arclmi/scenario/comparison.hpp"
#include "arclmi/scenario/flight.hpp"
#include "arclmi/scenario/missions.hpp"

namespace arclmi::scenario {

/// Where a mission run is, for a progress display (the I/O edge decides how to show it).
struct RunProgress {
  std::string label;             ///< the flight: mission name, or controller in a comparison
  std::size_t flight_index = 0;  ///< 0-based index of the flight in the run
  std::size_t flight_count = 1;  ///< flights in the run (3 for the comparison)
  double t_s = 0.0;              ///< [s] simulated time reached in this flight
  double duration_s = 0.0;       ///< [s] simulated time of this flight
  /// [-] fraction of the whole run's simulated time done, in [0, 1].
  [[nodiscard]] double Fraction() const;
};
/// Called during the flights (every kFlightMonitorPeriodS simulated) and once more before the
/// results are committed; returning false aborts the run: the flight stops, what was logged is
/// written to the staging directory, and nothing is committed (status "aborted").
using ProgressCallback = std::function<bool(const RunProgress&)>;

/// Options of a mission run from the command line.
struct MissionRunOptions {
  std::filesystem::path out_dir;                ///< result directory (replaced atomically)
  bool plots = true;                            ///< PNG figures (gnuplot); false for --no-plots
  bool html_report = true;                      ///< report.html in every result directory
  bool mat = false;                             ///< log.mat (MATLAB/Octave) beside every log.csv
  std::uint64_t seed = kDefaultInspectionSeed;  ///< Dryden seed (building-inspection)
  /// [kg] replaces the mission's payload mass (>= 0; one the rotors cannot hold in hover makes
  /// the run infeasible).
  std::optional<double> payload_mass_kg;
  ProgressCallback progress;  ///< none: no progress, never aborted
  /// Files (name relative to the result directory, content) written into the staging directory
  /// with the run's own, so that they are committed (and listed in the manifest) with it: e.g. a
  /// campaign run's mission.yaml.
  std::vector<std::pair<std::string, std::string>> extra_files;
};

/// What a mission run reports to the CLI.
struct MissionRunReport {
  /// a single flight: it completed its mission (every waypoint and hold); a comparison: every
  /// flight ran to the end (no crash, no infeasible design)
  bool ok = false;
  /// "completed", "unfinished", "crashed", "infeasible" or "aborted" (the worst over the
  /// flights: aborted > infeasible > crashed > unfinished > completed).
  std::string status;
  bool committed = false;             ///< the results are in out_dir (false: aborted, staging kept)
  std::string message;                ///< one paragraph for the terminal
  nlohmann::json summary;             ///< the content of summary.json
  std::filesystem::path out_dir;      ///< where the results are: the target, or the staging dir
  std::vector<std::string> warnings;  ///< e.g. report.html could not be written
};

/// summary.json object of one flight (the keys of issue 4 plus context).
[[nodiscard]] nlohmann::json SummaryJson(const FlightResult& result);

/// The gnuplot scripts of a flight's figures (path_3d.png, altitude.png, errors.png, angles.png,
/// wind.png, rotors.png, mass.png), each for report::RunGnuplot in the flight's directory (they
/// read its waypoints.csv and release.csv). A time curve is its own data block `$<column>` of
/// (t, value) rows, the log thinned by report::MinMaxDecimate to two samples per pixel column of
/// the figure: every extreme the full-rate log has, the figure shows.
[[nodiscard]] std::vector<std::string> FlightFigureScripts(const FlightResult& result);

/// Writes log.csv, events.csv, waypoints.csv, summary.json (unless `summary` is null) and, if
/// `plots`, the figures of the mission into `dir` (an existing directory).
void WriteFlightOutputs(const std::filesystem::path& dir, const FlightResult& result, bool plots,
                        const nlohmann::json* summary);

/// The comparison's combined outputs in `dir`: log.csv (t_s, h_d_m and per controller h, |h_e|,
/// mass estimate) and, if `plots`, Figures 3.16 and 3.17 and the mass estimates. Returns the
/// combined log (empty without flights).
report::TimeSeriesLog WriteComparisonOutputs(const std::filesystem::path& dir,
                                             std::span<const FlightResult> flights, bool plots);

/// Runners: fly, write everything (log.csv, summary.json, figures, log.mat, report.html) into a
/// StagedDirectory and commit it, also for a crashed or infeasible run. An aborted run (the
/// progress callback returned false) leaves only the staging directory. Throw
/// std::runtime_error on I/O failure (the directory is then left untouched) and
/// std::invalid_argument for an invalid payload_mass_kg.
MissionRunReport RunPackageDelivery(const MissionRunOptions& options);
MissionRunReport RunControllerComparison(const MissionRunOptions& options);
MissionRunReport RunBuildingInspection(const MissionRunOptions& options);
/// Flights of a mission file: one is run like package-delivery (summary.json of the flight, plus
/// dryden_seed with turbulence); several (one per controller type, distinct, otherwise the same
/// config) are RunComparison of the first with their types. options.seed is not applied (set it
/// in the configs). RunControllerComparison is this with ControllerComparisonConfig.
MissionRunReport RunFlights(const std::string& name, std::vector<FlightConfig> flights,
                            const MissionRunOptions& options);

/// `arclmi compare`: flies ComparisonFlights(base, plan) and writes, into a StagedDirectory
/// committed at the end (also when a flight crashed):
///   comparison.json, comparison.md   the table (ComparisonTableJson / ComparisonTableMarkdown)
///   summary.json                     mission, status (worst flight), reason; without seeds one
///                                    object per controller (as the controller comparison)
///   report.html                      the table, links to every flight's report
/// and per seed group (the run directory itself without seeds, `seed-<N>/` with seeds):
///   <controller>/                    the flight's own outputs (log.csv, summary.json, figures,
///                                    report.html, log.mat with options.mat)
///   log.csv, comparison_*.png        the overlaid errors, altitudes, mass estimates, paths
///   summary.json, report.html        (seed groups only) that seed's flights
/// options.payload_mass_kg applies to every flight; options.seed is not used (plan.seeds is).
/// Throws std::invalid_argument for an invalid plan (before anything is written).
MissionRunReport RunComparison(const std::string& name, const FlightConfig& base,
                               const ComparisonPlan& plan, const MissionRunOptions& options);

/// A built-in mission: name, one-line description, runner, and the flight `arclmi compare NAME`
/// starts from (the comparison's: its arc-lmi flight; the inspection's: the default seed).
struct BuiltInMission {
  std::string name;
  std::string description;
  std::function<MissionRunReport(const MissionRunOptions&)> run;
  std::function<FlightConfig()> config;
};
/// package-delivery, controller-comparison, building-inspection.
[[nodiscard]] const std::vector<BuiltInMission>& BuiltInMissions();

}  // namespace arclmi::scenario
