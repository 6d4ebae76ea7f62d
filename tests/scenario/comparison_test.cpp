// The comparison of `arclmi compare` (scenario/comparison.hpp): which flights are flown, which
// figures of merit apply, and the table's ranking, aggregates and Markdown. The table is fed
// flight results with hand-set metrics, so every expected value is known without flying.
#include "arclmi/scenario/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "arclmi/controllers/registry.hpp"
#include "arclmi/scenario/missions.hpp"

namespace arclmi::scenario {
namespace {

using nlohmann::json;

const std::string kArc = "arc-lmi";
const std::string kDa = "direct-adaptive";
const std::string kDrc = "drc";

std::vector<std::string> Keys(const std::vector<ComparisonMetric>& metrics) {
  std::vector<std::string> keys;
  for (const ComparisonMetric& m : metrics) keys.push_back(m.key);
  return keys;
}

bool Has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// A flight of the comparison mission with the given controller and figures of merit.
FlightResult Flight(const std::string& type, double max_error_m, double clearance_m = 1.0,
                    FlightStatus status = FlightStatus::kOk) {
  FlightResult f;
  f.config = BuildingInspectionConfig(1);
  f.config.controller = type;
  f.metrics.status = status;
  f.metrics.completed = status == FlightStatus::kOk;
  f.metrics.reason = status == FlightStatus::kOk ? "ran 45 s" : "ground contact at 3 s";
  f.metrics.max_position_error_m = max_error_m;
  f.metrics.rms_position_error_m = max_error_m / 3.0;
  f.metrics.min_building_clearance_m = clearance_m;
  f.metrics.rotor_saturation_fraction = 0.25;
  f.metrics.waypoints_reached = f.metrics.waypoints_total = 5;
  return f;
}

const json& Row(const json& table, std::size_t i) { return table.at("rows").at(i); }

bool IsBest(const json& row, const std::string& key) {
  const json& best = row.at("best");
  return std::find(best.begin(), best.end(), json(key)) != best.end();
}

TEST(ComparisonPlan, RejectsEmptyAndRepeatedEntriesNamingThem) {
  ComparisonPlan plan;
  EXPECT_THROW(plan.Validate(), std::invalid_argument);
  plan.controllers = {kArc, kDrc, kArc};
  try {
    plan.Validate();
    FAIL() << "a controller listed twice was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("controllers: 'arc-lmi' is listed twice"),
              std::string::npos)
        << e.what();
  }
  plan.controllers = {kArc, kDrc};
  plan.seeds = {7, 42, 7};
  try {
    plan.Validate();
    FAIL() << "a seed listed twice was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seeds: 7 is listed twice"), std::string::npos)
        << e.what();
  }
  plan.seeds = {7, 42};
  EXPECT_NO_THROW(plan.Validate());
}

TEST(ComparisonFlights, SeedMajorAndOtherwiseTheBaseFlight) {
  const FlightConfig base = BuildingInspectionConfig(42);
  const ComparisonPlan plan{{kDrc, kArc}, {1, 7, 2024}};
  const std::vector<FlightConfig> flights = ComparisonFlights(base, plan);
  ASSERT_EQ(flights.size(), 6u);
  const std::uint64_t seeds[] = {1, 1, 7, 7, 2024, 2024};
  const std::string types[] = {kDrc, kArc, kDrc, kArc, kDrc, kArc};
  for (std::size_t i = 0; i < flights.size(); ++i) {
    EXPECT_EQ(flights[i].controller, types[i]) << i;
    ASSERT_TRUE(flights[i].wind.turbulence.has_value());
    EXPECT_EQ(flights[i].wind.turbulence->seed, seeds[i]) << i;
    // Nothing else differs: the design values, the duration, the gust, the start.
    EXPECT_EQ(flights[i].design_values, base.design_values);
    EXPECT_EQ(flights[i].duration_s, base.duration_s);
    EXPECT_EQ(flights[i].wind.time_gusts.size(), base.wind.time_gusts.size());
    EXPECT_EQ(flights[i].initial_p_N_m, base.initial_p_N_m);
    EXPECT_EQ(flights[i].payload->mass_kg, base.payload->mass_kg);
  }
  // Without seeds: the base's own seed, one flight per controller.
  const std::vector<FlightConfig> unseeded = ComparisonFlights(base, {{kArc, kDa, kDrc}, {}});
  ASSERT_EQ(unseeded.size(), 3u);
  for (const FlightConfig& c : unseeded) EXPECT_EQ(c.wind.turbulence->seed, 42u);
}

TEST(ComparisonFlights, EachControllerGetsTheDesignValuesItsSchemaAccepts) {
  // The missions' ARC-LMI value altitude.gamma_c_m = 5: kept for the ARC-LMI family, left out
  // for a baseline whose schema does not have it.
  const FlightConfig base = PackageDeliveryConfig();
  ASSERT_EQ(base.design_values.count("altitude.gamma_c_m"), 1u);
  const std::vector<std::string> names = controllers::ControllerNames();
  const std::vector<FlightConfig> flights = ComparisonFlights(base, {names, {}});
  ASSERT_EQ(flights.size(), names.size());
  bool some_dropped = false;
  for (const FlightConfig& f : flights) {
    const controllers::ControllerEntry& e = controllers::RequireController(f.controller);
    for (const auto& [path, value] : base.design_values) {
      const std::size_t dot = path.find('.');
      const bool accepted = controllers::Accepts(e, path.substr(0, dot), path.substr(dot + 1));
      EXPECT_EQ(f.design_values.count(path), accepted ? 1u : 0u) << f.controller << " " << path;
      if (accepted) {
        EXPECT_EQ(f.design_values.at(path), value);
      }
      some_dropped = some_dropped || !accepted;
    }
    for (const auto& [path, value] : f.design_values) EXPECT_EQ(base.design_values.count(path), 1u);
  }
  EXPECT_TRUE(some_dropped);  // a baseline flew it
}

TEST(ComparisonFlights, SeedsNeedTurbulence) {
  const FlightConfig delivery = PackageDeliveryConfig();  // constant wind only
  ASSERT_FALSE(delivery.wind.turbulence.has_value());
  try {
    (void)ComparisonFlights(delivery, {{kArc}, {3}});
    FAIL() << "seeds were accepted for a mission without turbulence";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no Dryden turbulence"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ComparisonFlights(delivery, {{kArc, kDrc}, {}}).size(), 2u);
}

TEST(ComparisonMetrics, OnlyWhatTheMissionHas) {
  // Inspection: a building and a gust window; the payload stays on board (no release).
  const auto inspection = Keys(ComparisonMetrics(BuildingInspectionConfig(1)));
  EXPECT_TRUE(Has(inspection, "min_building_clearance_m"));
  EXPECT_TRUE(Has(inspection, "max_altitude_error_gust_m"));
  EXPECT_FALSE(Has(inspection, "mass_estimate_error_5s_after_release"));
  EXPECT_FALSE(Has(inspection, "mean_altitude_error_after_m"));
  // Delivery: released by a waypoint action; no building, no gust window.
  const auto delivery = Keys(ComparisonMetrics(PackageDeliveryConfig()));
  EXPECT_TRUE(Has(delivery, "mass_estimate_error_5s_after_release"));
  EXPECT_FALSE(Has(delivery, "min_building_clearance_m"));
  EXPECT_FALSE(Has(delivery, "max_altitude_error_gust_m"));
  // The thesis comparison: released by the clock, gust and late windows.
  const auto comparison = Keys(ComparisonMetrics(ControllerComparisonConfig(kArc)));
  EXPECT_TRUE(Has(comparison, "mass_estimate_error_5s_after_release"));
  EXPECT_TRUE(Has(comparison, "max_altitude_error_gust_m"));
  EXPECT_TRUE(Has(comparison, "mean_altitude_error_after_m"));
  // Always.
  for (const auto* keys : {&inspection, &delivery, &comparison}) {
    for (const char* k : {"max_position_error_m", "rms_position_error_m", "max_altitude_error_m",
                          "max_path_deviation_m", "rms_path_deviation_m",
                          "max_rotor_speed_ratio", "rotor_saturation_fraction", "cpu_time_s"}) {
      EXPECT_TRUE(Has(*keys, k)) << k;
    }
  }
  // The mission time where there are waypoints to complete; not for the sinusoidal reference.
  EXPECT_TRUE(Has(inspection, "completion_time_s"));
  EXPECT_TRUE(Has(delivery, "completion_time_s"));
  EXPECT_FALSE(Has(comparison, "completion_time_s"));
}

TEST(ComparisonMetrics, EveryMetricHasAValueAndTheMassErrorNeedsARelease) {
  FlightResult f = Flight(kArc, 0.1);
  f.config = ControllerComparisonConfig(kArc);
  f.metrics.mass_error_5s_after_release = 0.002;
  for (const ComparisonMetric& m : ComparisonMetrics(f.config)) {
    EXPECT_NO_THROW((void)MetricValue(f, m)) << m.key;
  }
  const auto metrics = ComparisonMetrics(f.config);
  const auto mass = *std::find_if(metrics.begin(), metrics.end(), [](const ComparisonMetric& m) {
    return m.key == "mass_estimate_error_5s_after_release";
  });
  EXPECT_TRUE(std::isnan(MetricValue(f, mass)));  // never released
  f.metrics.release_time_s = 10.0;
  EXPECT_DOUBLE_EQ(MetricValue(f, mass), 0.002);
  EXPECT_THROW((void)MetricValue(f, {"no_such_metric", "x", "m", true}), std::invalid_argument);
}

TEST(ComparisonTable, BestIsTheLowestErrorAndTheLargestClearanceWithinASeed) {
  const ComparisonPlan plan{{kArc, kDa, kDrc}, {1, 7}};
  // Seed 1: arc-lmi best error, drc best clearance. Seed 7: da best error, arc-lmi best clearance.
  const std::vector<FlightResult> flights = {Flight(kArc, 0.10, 0.8), Flight(kDa, 0.40, 0.7),
                                             Flight(kDrc, 0.25, 0.9), Flight(kArc, 0.08, 0.95),
                                             Flight(kDa, 0.05, 0.9),  Flight(kDrc, 0.31, 0.9)};
  const json t = ComparisonTableJson("building-inspection", flights, plan);
  ASSERT_EQ(t.at("rows").size(), 6u);
  EXPECT_EQ(Row(t, 0).at("seed"), 1);
  EXPECT_EQ(Row(t, 4).at("seed"), 7);
  EXPECT_EQ(Row(t, 4).at("controller"), "direct-adaptive");
  const std::string err = "max_position_error_m", clr = "min_building_clearance_m";
  EXPECT_TRUE(IsBest(Row(t, 0), err));
  EXPECT_FALSE(IsBest(Row(t, 1), err));
  EXPECT_FALSE(IsBest(Row(t, 2), err));
  EXPECT_TRUE(IsBest(Row(t, 2), clr));  // 0.9 > 0.8, 0.7: larger is better
  EXPECT_FALSE(IsBest(Row(t, 0), clr));
  // Seed 7 is ranked on its own: 0.05 beats 0.08 there although 0.08 < 0.10 of seed 1.
  EXPECT_TRUE(IsBest(Row(t, 4), err));
  EXPECT_FALSE(IsBest(Row(t, 3), err));
  EXPECT_TRUE(IsBest(Row(t, 3), clr));
  // A tie: every tied flight is best (rotor_saturation_fraction is 0.25 for all).
  for (std::size_t i = 0; i < 6; ++i) EXPECT_TRUE(IsBest(Row(t, i), "rotor_saturation_fraction"));
  // CPU time is shown, never ranked.
  for (std::size_t i = 0; i < 6; ++i) EXPECT_FALSE(IsBest(Row(t, i), "cpu_time_s"));
  // Fractions are shown in percent.
  EXPECT_DOUBLE_EQ(Row(t, 0).at("values").at("rotor_saturation_fraction").get<double>(), 25.0);
}

TEST(ComparisonTable, ACrashedFlightIsNeverBestNorAveraged) {
  const ComparisonPlan plan{{kArc, kDa}, {1, 7}};
  // The direct adaptive flight of seed 1 crashed early with a small error so far.
  const std::vector<FlightResult> flights = {Flight(kArc, 0.10),
                                             Flight(kDa, 0.01, 1.0, FlightStatus::kGroundContact),
                                             Flight(kArc, 0.20), Flight(kDa, 0.30)};
  const json t = ComparisonTableJson("m", flights, plan);
  EXPECT_TRUE(IsBest(Row(t, 0), "max_position_error_m"));
  EXPECT_TRUE(Row(t, 1).at("best").empty());
  EXPECT_EQ(Row(t, 1).at("status"), "crashed");
  EXPECT_FALSE(Row(t, 1).at("ran_to_end").get<bool>());
  ASSERT_EQ(t.at("aggregate").size(), 2u);
  const json& arc = t["aggregate"][0];
  const json& da = t["aggregate"][1];
  EXPECT_NEAR(arc.at("mean").at("max_position_error_m").get<double>(), 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(arc.at("worst").at("max_position_error_m").get<double>(), 0.20);
  EXPECT_EQ(arc.at("ran_to_end"), 2);
  // Only the seed-7 flight of the direct adaptive controller counts.
  EXPECT_DOUBLE_EQ(da.at("mean").at("max_position_error_m").get<double>(), 0.30);
  EXPECT_DOUBLE_EQ(da.at("worst").at("max_position_error_m").get<double>(), 0.30);
  EXPECT_EQ(da.at("ran_to_end"), 1);
  EXPECT_EQ(da.at("flights"), 2);
  // Worst of a larger-is-better metric is the smallest.
  EXPECT_DOUBLE_EQ(arc.at("worst").at("min_building_clearance_m").get<double>(), 1.0);
}

TEST(ComparisonTable, TheAggregateHasTheMedianAndAnUnfinishedFlightHasNoMissionTime) {
  const ComparisonPlan plan{{kArc}, {1, 7, 42, 2024}};
  std::vector<FlightResult> flights = {Flight(kArc, 0.10), Flight(kArc, 0.50), Flight(kArc, 0.20),
                                       Flight(kArc, 0.30)};
  const double times[] = {40.0, 44.0, 41.0, 43.0};
  for (std::size_t i = 0; i < flights.size(); ++i) flights[i].metrics.completion_time_s = times[i];
  flights[3].metrics.completed = false;  // ran to the end, unfinished: no mission time
  flights[3].metrics.completion_time_s = std::numeric_limits<double>::quiet_NaN();
  const json t = ComparisonTableJson("building-inspection", flights, plan);
  const json& agg = t.at("aggregate").at(0);
  // An even count: the mean of the middle two (0.20, 0.30); the mean is (0.1+0.5+0.2+0.3)/4.
  EXPECT_NEAR(agg.at("median").at("max_position_error_m").get<double>(), 0.25, 1e-15);
  EXPECT_NEAR(agg.at("mean").at("max_position_error_m").get<double>(), 0.275, 1e-15);
  // The mission time over the three that completed: median 41, worst 44.
  EXPECT_DOUBLE_EQ(agg.at("median").at("completion_time_s").get<double>(), 41.0);
  EXPECT_DOUBLE_EQ(agg.at("worst").at("completion_time_s").get<double>(), 44.0);
  EXPECT_TRUE(Row(t, 3).at("values").at("completion_time_s").is_null());
  EXPECT_NE(ComparisonTableMarkdown(t).find("median (worst)"), std::string::npos);
}

TEST(ComparisonTable, SaysWhatEachControllerWasToldAboutTheMass) {
  const ComparisonPlan plan{{kArc, kDrc}, {1, 7}};
  std::vector<FlightResult> flights = {Flight(kArc, 0.1), Flight(kDrc, 0.2), Flight(kArc, 0.1),
                                       Flight(kDrc, 0.2)};
  flights[0].design.details["told"] = {{"mass_kg", 1.282}, {"mass", "adapted"}};
  flights[1].design.details["told"] = {{"mass_kg", 1.282}, {"mass", "frozen | fixed"}};
  const json t = ComparisonTableJson("m", flights, plan);
  EXPECT_EQ(t.at("told_about_mass").at(kArc).at("mass"), "adapted");
  EXPECT_DOUBLE_EQ(t.at("told_about_mass").at(kDrc).at("mass_kg").get<double>(), 1.282);
  const std::string md = ComparisonTableMarkdown(t);
  EXPECT_NE(md.find("- arc-lmi: 1.282 kg; adapted"), std::string::npos) << md;
  EXPECT_NE(md.find("- drc: 1.282 kg; frozen \\| fixed"), std::string::npos) << md;
  // A controller whose summary says nothing is left out, not invented.
  flights[1].design.details.erase("told");
  EXPECT_FALSE(ComparisonTableJson("m", flights, plan).at("told_about_mass").contains(kDrc));
}

TEST(ComparisonTable, UndefinedValuesAreNullAndOneSeedHasNoAggregate) {
  const ComparisonPlan plan{{kArc, kDrc}, {}};
  FlightResult a = Flight(kArc, 0.1), b = Flight(kDrc, 0.2);
  a.config = b.config = PackageDeliveryConfig();
  a.config.controller = kArc;
  b.config.controller = kDrc;
  a.metrics.release_time_s = 20.0;
  a.metrics.mass_error_5s_after_release = 0.001;  // b never released its package
  const json t = ComparisonTableJson("package-delivery", std::vector<FlightResult>{a, b}, plan);
  EXPECT_FALSE(t.contains("seeds"));
  EXPECT_FALSE(t.contains("aggregate"));
  EXPECT_FALSE(Row(t, 0).contains("seed"));
  EXPECT_DOUBLE_EQ(Row(t, 0).at("values").at("mass_estimate_error_5s_after_release").get<double>(),
                   0.1);  // percent
  EXPECT_TRUE(Row(t, 1).at("values").at("mass_estimate_error_5s_after_release").is_null());
  EXPECT_TRUE(IsBest(Row(t, 0), "mass_estimate_error_5s_after_release"));
  // More flights than planned is a caller's bug.
  EXPECT_THROW((void)ComparisonTableJson("m", std::vector<FlightResult>{a, b, a}, plan), std::invalid_argument);
}

// Cells of a Markdown table row: split at '|' not preceded by a backslash.
std::vector<std::string> MarkdownCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) {
      cells.push_back(cur);
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  cells.push_back(cur);
  return cells;
}

TEST(ComparisonMarkdown, EveryRowHasTheHeadersCellsAndTheBestIsBold) {
  const ComparisonPlan plan{{kArc, kDa}, {1, 7}};
  const std::vector<FlightResult> flights = {Flight(kArc, 0.10), Flight(kDa, 0.40),
                                             Flight(kArc, 0.08), Flight(kDa, 0.05)};
  const std::string md = ComparisonTableMarkdown(ComparisonTableJson("inspection", flights, plan));
  std::istringstream in(md);
  std::string line;
  std::size_t header_cells = 0;
  int table_lines = 0, aggregate_lines = 0;
  bool in_table = false, second = false;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      if (in_table) second = true;
      in_table = false;
      continue;
    }
    const auto cells = MarkdownCells(line);
    if (!in_table) header_cells = cells.size();
    in_table = true;
    EXPECT_EQ(cells.size(), header_cells) << line;  // an unescaped | in |h_e| would add one
    (second ? aggregate_lines : table_lines)++;
  }
  EXPECT_EQ(table_lines, 2 + 4);      // header, rule, a row per flight
  EXPECT_EQ(aggregate_lines, 2 + 2);  // header, rule, a row per controller
  EXPECT_NE(md.find("\\|h_e\\|"), std::string::npos);
  EXPECT_NE(md.find("| arc-lmi | 1 | completed (5/5 wp) | **0.1** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| direct-adaptive | 7 | completed (5/5 wp) | **0.05** |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| direct-adaptive | 1 | completed (5/5 wp) | 0.4 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace arclmi::scenario
