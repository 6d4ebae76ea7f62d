#pragma once
/// @file
/// `arclmi compare`: one mission flown by several controllers, seed for seed, and the table that
/// compares them. Pure pieces here (which flights, which metrics, the table as JSON and
/// Markdown); the runner that flies and writes them is RunComparison (missions.hpp).
///
/// Every controller flies the same FlightConfig except its controller (the design values of the
/// mission apply to all: a DRC is the ARC-LMI with its estimates frozen, a direct adaptive one
/// the ARC-LMI without u_r, Section 3.3.1). With seeds, every controller flies every seed, so the
/// turbulence each one meets is the same sample path.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arclmi/scenario/flight.hpp"

namespace arclmi::scenario {

/// What to compare.
struct ComparisonPlan {
  /// Distinct controllers, in table order (at least one).
  std::vector<std::string> controllers;
  /// Dryden seeds, distinct; empty: the mission's wind as it is (one flight per controller).
  std::vector<std::uint64_t> seeds;
  /// Throws std::invalid_argument naming the field and the offending value.
  void Validate() const;
};

/// The flights of a comparison, seed-major (every controller of the first seed, then the next
/// seed): the base with its controller replaced and, with seeds, the turbulence seed replaced.
/// Throws std::invalid_argument for an invalid plan, or seeds for a mission without turbulence.
[[nodiscard]] std::vector<FlightConfig> ComparisonFlights(const FlightConfig& base,
                                                          const ComparisonPlan& plan);

/// One column of the comparison table: a figure of merit of FlightMetrics.
struct ComparisonMetric {
  std::string key;       ///< summary.json key, e.g. "max_position_error_m"
  std::string label;     ///< column heading without unit, e.g. "max ‖ξ_e‖"
  std::string unit;      ///< e.g. "m", "%", "-", "deg", "s"
  bool lower_is_better;  ///< direction of "best"; false for a clearance
  bool ranked = true;    ///< false: shown but never marked best (e.g. CPU time)
  double scale = 1.0;    ///< shown value = FlightMetrics value * scale (fractions as %)
};

/// The metrics that mean something for this mission: always the position, altitude and rotor
/// figures and CPU time; the gust window's max |h_e|, the late mean |h_e|, the mass-estimate
/// error after a release (by the clock or a waypoint action) and the building clearance only
/// where the mission has them.
[[nodiscard]] std::vector<ComparisonMetric> ComparisonMetrics(const FlightConfig& base);

/// The value of `metric` for a flight (unscaled, as in summary.json; NaN where undefined, e.g.
/// the mass error after a release that never happened).
[[nodiscard]] double MetricValue(const FlightResult& flight, const ComparisonMetric& metric);

/// The comparison table:
///   {"mission", "controllers": [...], "seeds": [...] (with seeds),
///    "metrics": [{key, label, unit, lower_is_better, ranked}],
///    "told_about_mass": {controller: {"mass_kg", "mass": one line}} (from each controller's
///              design summary, "told"; a controller whose summary has none is left out),
///    "rows": [{"controller", "seed" (with seeds), "status" (RunStatus), "reason", "completed"
///              (the mission: every waypoint and hold), "ran_to_end" (completed or unfinished),
///              "waypoints_reached", "waypoints_total", "values": {key: number | null},
///              "best": [keys where this row is best within its seed]}],
///    "aggregate": [{"controller", "flights", "ran_to_end", "completed", "unfinished",
///                   "crashed", "mean": {key: v},
///                   "median": {key: v}, "worst": {key: v}}]}
/// "values" are scaled (percent where the unit is %). Best = the smallest (largest where
/// !lower_is_better) among the flights of the same seed that ran to the end; ties are all best;
/// a crashed flight is never best. "aggregate" is over the seeds (only with two or more), of the
/// flights that ran to the end (null where none did; a metric undefined for a flight, e.g. the
/// mission time of an unfinished one, is left out of it: "completed" counts those).
/// The metrics include the distance to the planned path and the mission time, which a restart of
/// the trajectory generator at a waypoint cannot reset, beside the tracking error.
[[nodiscard]] nlohmann::json ComparisonTableJson(const std::string& mission,
                                                 std::span<const FlightResult> flights,
                                                 const ComparisonPlan& plan);

/// The same table as Markdown: a heading, one row per flight with the best value of each column
/// in bold, what each controller was told about the mass, and with seeds a second table of
/// median (worst) over the seeds. 4 significant digits.
[[nodiscard]] std::string ComparisonTableMarkdown(const nlohmann::json& table);

}  // namespace arclmi::scenario
