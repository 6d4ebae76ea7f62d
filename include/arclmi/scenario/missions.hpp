#pragma once
/// @file
/// The thesis missions of Section 3.3 as built-in flight configurations, and their runners for
/// `arclmi run NAME --out DIR`. Every value the thesis does not give is chosen in missions.cpp
/// next to the definition, with its reason, and listed in docs/missions.md.
///
///   package-delivery       Section 3.3.1, Figures 3.9-3.15
///   controller-comparison  Figures 3.16-3.17, flown by arc-lmi, direct-adaptive and drc
///   building-inspection    Section 3.3.2, Figures 3.18-3.23 (Dryden seed selectable)

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arclmi/autopilot/autopilot.hpp"
#include "arclmi/scenario/flight.hpp"

namespace arclmi::scenario {

/// Default Dryden seed of the building inspection.
inline constexpr std::uint64_t kDefaultInspectionSeed = 42;

/// Section 3.3.1: 10 m -> 5 m, release 0.5 kg, back to 10 m, 1 m/s wind from the north-west.
[[nodiscard]] FlightConfig PackageDeliveryConfig();
/// Figures 3.16-3.17 for one controller: h_d = 10 + sin(0.5 t), 1 m/s NW wind, 7 m/s downward
/// gust 5-12 s, 0.5 kg released at 10 s, 30 s.
[[nodiscard]] FlightConfig ControllerComparisonConfig(autopilot::ControllerType type);
/// Section 3.3.2: 0.25 kg on board, around a right-angle corner at 10 m, Dryden turbulence (seed)
/// and a 7 m/s downward gust 6-12 s, 45 s.
[[nodiscard]] FlightConfig BuildingInspectionConfig(std::uint64_t seed = kDefaultInspectionSeed);

/// The three controllers of the comparison in report order.
[[nodiscard]] std::vector<autopilot::ControllerType> ComparisonControllers();

/// Options of a mission run from the command line.
struct MissionRunOptions {
  std::filesystem::path out_dir;                ///< result directory (replaced atomically)
  bool plots = true;                            ///< PNG figures (gnuplot); false for --no-plots
  std::uint64_t seed = kDefaultInspectionSeed;  ///< Dryden seed (building-inspection)
};

/// What a mission run reports to the CLI.
struct MissionRunReport {
  bool ok = false;                ///< every flight ran to the end and completed its mission
  std::string message;            ///< one paragraph for the terminal
  nlohmann::json summary;         ///< the content of summary.json
  std::filesystem::path out_dir;  ///< where the results are (after the commit)
};

/// summary.json object of one flight (the keys of issue 4 plus context).
[[nodiscard]] nlohmann::json SummaryJson(const FlightResult& result);

/// Writes log.csv, events.csv, waypoints.csv, summary.json (unless `summary` is null) and, if
/// `plots`, the figures of the mission into `dir` (an existing directory).
void WriteFlightOutputs(const std::filesystem::path& dir, const FlightResult& result, bool plots,
                        const nlohmann::json* summary);

/// The comparison's combined outputs in `dir`: log.csv (t_s, h_d_m and per controller h, |h_e|,
/// mass estimate) and, if `plots`, Figures 3.16 and 3.17 and the mass estimates.
void WriteComparisonOutputs(const std::filesystem::path& dir,
                            const std::vector<FlightResult>& flights, bool plots);

/// Runners: fly, write everything into a StagedDirectory, commit it. Throw std::runtime_error on
/// I/O failure (the directory is then left untouched).
MissionRunReport RunPackageDelivery(const MissionRunOptions& options);
MissionRunReport RunControllerComparison(const MissionRunOptions& options);
MissionRunReport RunBuildingInspection(const MissionRunOptions& options);

/// A built-in mission: name, one-line description, runner.
struct BuiltInMission {
  std::string name;
  std::string description;
  std::function<MissionRunReport(const MissionRunOptions&)> run;
};
/// package-delivery, controller-comparison, building-inspection.
[[nodiscard]] const std::vector<BuiltInMission>& BuiltInMissions();

}  // namespace arclmi::scenario
