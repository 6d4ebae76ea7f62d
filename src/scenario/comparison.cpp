// The comparison of controllers on one mission: which flights, which figures of merit, the table.
#include "arclmi/scenario/comparison.hpp"

#include <algorithm>
#include <vector>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "arclmi/controllers/registry.hpp"

namespace arclmi::scenario {
namespace {

using nlohmann::json;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A payload is released if the mission carries one and drops it by the clock or a waypoint.
bool ReleasesPayload(const FlightConfig& c) {
  if (!c.payload || c.payload->mass_kg <= 0.0) return false;
  if (std::isfinite(c.payload->release_time_s)) return true;
  const auto* plan = std::get_if<WaypointPlan>(&c.reference);
  if (plan == nullptr) return false;
  return std::any_of(plan->waypoints.begin(), plan->waypoints.end(), [](const auto& w) {
    return w.action == guidance::WaypointAction::kReleasePayload;
  });
}

// Ran for the whole duration (no crash, no infeasible design, not aborted): its figures of
// merit cover the same time as the others', so it is ranked and aggregated.
bool RanToEnd(const FlightResult& f) { return RanToEnd(f.metrics.status); }

std::string FormatSeconds(double t_s) {
  std::ostringstream s;
  s << t_s;
  return s.str();
}

// 4 significant digits; "–" for a value that does not exist.
std::string Cell(const json& v) {
  if (!v.is_number()) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
  return buf;
}

// A Markdown table cell: '|' (as in |h_e|) would end the cell.
std::string MarkdownEscape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

std::string Heading(const json& metric) {
  const std::string unit = metric.at("unit").get<std::string>();
  return MarkdownEscape(metric.at("label").get<std::string>() + " [" + unit + "]");
}

// The status cell: the flight's status (completed, unfinished, crashed, infeasible, aborted)
// plus the waypoints reached.
std::string StatusCell(const json& row) {
  std::string s = row.at("status").get<std::string>();
  const auto total = row.value("waypoints_total", 0);
  if (total > 0) {
    s += " (" + std::to_string(row.value("waypoints_reached", 0)) + "/" + std::to_string(total) +
         " wp)";
  }
  return s;
}

}  // namespace

void ComparisonPlan::Validate() const {
  if (controllers.empty()) {
    throw std::invalid_argument("controllers: empty; name at least one of " +
                                arclmi::controllers::ControllerNameList());
  }
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    if (arclmi::controllers::FindController(controllers[i]) == nullptr) {
      throw std::invalid_argument("controllers: '" + controllers[i] + "' is not a controller; " +
                                  "allowed " + arclmi::controllers::ControllerNameList());
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (controllers[i] == controllers[j]) {
        throw std::invalid_argument(std::string("controllers: '") + controllers[i] +
                                    "' is listed twice; each controller flies once per seed");
      }
    }
  }
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (seeds[i] == seeds[j]) {
        throw std::invalid_argument("seeds: " + std::to_string(seeds[i]) +
                                    " is listed twice; each seed is flown once per controller");
      }
    }
  }
}

std::vector<FlightConfig> ComparisonFlights(const FlightConfig& base, const ComparisonPlan& plan) {
  plan.Validate();
  if (!plan.seeds.empty() && !base.wind.turbulence) {
    throw std::invalid_argument(
        "seeds: the mission '" + base.name +
        "' has no Dryden turbulence in its wind, so a seed would change nothing; add "
        "wind: {turbulence: ...} or leave the seeds out");
  }
  std::vector<FlightConfig> flights;
  const std::size_t seed_count = std::max<std::size_t>(plan.seeds.size(), 1);
  for (std::size_t s = 0; s < seed_count; ++s) {
    for (const std::string& controller : plan.controllers) {
      FlightConfig c = base;
      c.controller = controller;
      // The mission's design values that this controller accepts (those of another one's
      // schema, e.g. the ARC-LMI's altitude.gamma_c_m flown by px4, are not its to read).
      c.design_values = controllers::AcceptedValues(controllers::RequireController(controller),
                                                    base.design_values);
      if (!plan.seeds.empty()) c.wind.turbulence->seed = plan.seeds[s];
      flights.push_back(std::move(c));
    }
  }
  return flights;
}

std::vector<ComparisonMetric> ComparisonMetrics(const FlightConfig& base) {
  std::vector<ComparisonMetric> m;
  m.push_back({"max_position_error_m", "max ‖ξ_e‖", "m", true});
  m.push_back({"rms_position_error_m", "rms ‖ξ_e‖", "m", true});
  m.push_back({"max_altitude_error_m", "max |h_e|", "m", true});
  // Beside the tracking error: what a restart of the trajectory generator cannot reset.
  m.push_back({"max_path_deviation_m", "max path dev.", "m", true});
  m.push_back({"rms_path_deviation_m", "rms path dev.", "m", true});
  if (std::holds_alternative<WaypointPlan>(base.reference)) {
    m.push_back({"completion_time_s", "mission time", "s", true});
  }
  if (base.gust_window_s) {
    m.push_back({"max_altitude_error_gust_m",
                 "max |h_e| " + FormatSeconds(base.gust_window_s->first) + "–" +
                     FormatSeconds(base.gust_window_s->second) + " s",
                 "m", true});
  }
  if (base.late_window_start_s) {
    m.push_back({"mean_altitude_error_after_m",
                 "mean |h_e| after " + FormatSeconds(*base.late_window_start_s) + " s", "m", true});
  }
  if (ReleasesPayload(base)) {
    m.push_back({"mass_estimate_error_5s_after_release", "mass error 5 s after release", "%", true,
                 true, 100.0});
  }
  m.push_back({"max_rotor_speed_ratio", "max Ω/Ω_max", "-", true});
  m.push_back({"rotor_saturation_fraction", "rotor clamped", "%", true, true, 100.0});
  m.push_back({"max_tilt_deg", "max tilt", "deg", true});
  if (!base.buildings.empty())
    m.push_back({"min_building_clearance_m", "min clearance", "m", false});
  m.push_back({"cpu_time_s", "CPU time", "s", true, false});
  return m;
}

double MetricValue(const FlightResult& f, const ComparisonMetric& metric) {
  const FlightMetrics& m = f.metrics;
  static const std::map<std::string, std::function<double(const FlightMetrics&)>> kGetters = {
      {"max_position_error_m", [](const FlightMetrics& x) { return x.max_position_error_m; }},
      {"rms_position_error_m", [](const FlightMetrics& x) { return x.rms_position_error_m; }},
      {"max_altitude_error_m", [](const FlightMetrics& x) { return x.max_altitude_error_m; }},
      {"max_path_deviation_m", [](const FlightMetrics& x) { return x.max_path_deviation_m; }},
      {"rms_path_deviation_m", [](const FlightMetrics& x) { return x.rms_path_deviation_m; }},
      {"completion_time_s", [](const FlightMetrics& x) { return x.completion_time_s; }},
      {"max_altitude_error_gust_m",
       [](const FlightMetrics& x) { return x.max_altitude_error_gust_m; }},
      {"mean_altitude_error_after_m",
       [](const FlightMetrics& x) { return x.mean_altitude_error_after_m; }},
      {"mass_estimate_error_5s_after_release",
       [](const FlightMetrics& x) { return x.mass_error_5s_after_release; }},
      {"max_rotor_speed_ratio", [](const FlightMetrics& x) { return x.max_rotor_speed_ratio; }},
      {"rotor_saturation_fraction",
       [](const FlightMetrics& x) { return x.rotor_saturation_fraction; }},
      {"max_tilt_deg", [](const FlightMetrics& x) { return x.max_tilt_deg; }},
      {"min_building_clearance_m",
       [](const FlightMetrics& x) { return x.min_building_clearance_m; }},
      {"cpu_time_s", [](const FlightMetrics& x) { return x.cpu_time_s; }},
  };
  const auto it = kGetters.find(metric.key);
  if (it == kGetters.end())
    throw std::invalid_argument("MetricValue: unknown metric '" + metric.key + "'");
  if (metric.key == "mass_estimate_error_5s_after_release" && !m.release_time_s) return kNan;
  return it->second(m);
}

namespace {

// Metric values as shown (scaled), [flight][metric]; NaN where undefined.
using ShownValues = std::vector<std::vector<double>>;

bool Better(const ComparisonMetric& m, double a, double b) {
  return m.lower_is_better ? a < b : a > b;
}

json MetricsJson(const std::vector<ComparisonMetric>& metrics) {
  json out = json::array();
  for (const ComparisonMetric& m : metrics) {
    out.push_back({{"key", m.key},
                   {"label", m.label},
                   {"unit", m.unit},
                   {"lower_is_better", m.lower_is_better},
                   {"ranked", m.ranked}});
  }
  return out;
}

// What each controller was told about the mass (its design summary's "told"), from its first
// flight: the same design for every seed.
json ToldAboutMassJson(std::span<const FlightResult> flights, std::size_t per_seed) {
  json out = json::object();
  for (std::size_t c = 0; c < std::min(per_seed, flights.size()); ++c) {
    const json& details = flights[c].design.details;
    if (!details.contains("told")) continue;
    const json& told = details.at("told");
    out[flights[c].config.controller] = {{"mass_kg", told.value("mass_kg", kNan)},
                                         {"mass", told.value("mass", std::string())}};
  }
  return out;
}

ShownValues Shown(std::span<const FlightResult> flights,
                  const std::vector<ComparisonMetric>& metrics) {
  ShownValues shown(flights.size(), std::vector<double>(metrics.size()));
  for (std::size_t i = 0; i < flights.size(); ++i) {
    for (std::size_t k = 0; k < metrics.size(); ++k)
      shown[i][k] = MetricValue(flights[i], metrics[k]) * metrics[k].scale;
  }
  return shown;
}

// Flight i's value of metric k is the best of its seed's group among those that ran to the end.
bool IsBestOfGroup(std::span<const FlightResult> flights, const ShownValues& shown,
                   const ComparisonMetric& metric, std::size_t per_seed, std::size_t i,
                   std::size_t k) {
  const std::size_t group = i / per_seed;
  for (std::size_t j = group * per_seed; j < std::min(flights.size(), (group + 1) * per_seed);
       ++j) {
    if (j != i && RanToEnd(flights[j]) && std::isfinite(shown[j][k]) &&
        Better(metric, shown[j][k], shown[i][k])) {
      return false;
    }
  }
  return true;
}

json RowJson(std::span<const FlightResult> flights, const ShownValues& shown,
             const std::vector<ComparisonMetric>& metrics, const ComparisonPlan& plan,
             std::size_t i) {
  const std::size_t per_seed = plan.controllers.size();
  const FlightResult& f = flights[i];
  json row;
  row["controller"] = f.config.controller;
  if (!plan.seeds.empty()) row["seed"] = plan.seeds[i / per_seed];
  row["status"] = RunStatus(f.metrics);
  row["reason"] = f.metrics.reason;
  row["completed"] = f.metrics.completed;
  row["ran_to_end"] = RanToEnd(f);
  row["waypoints_reached"] = f.metrics.waypoints_reached;
  row["waypoints_total"] = f.metrics.waypoints_total;
  json values = json::object();
  json best = json::array();
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    const double v = shown[i][k];
    values[metrics[k].key] = std::isfinite(v) ? json(v) : json(nullptr);
    if (!metrics[k].ranked || !RanToEnd(f) || !std::isfinite(v)) continue;
    if (IsBestOfGroup(flights, shown, metrics[k], per_seed, i, k))
      best.push_back(metrics[k].key);
  }
  row["values"] = values;
  row["best"] = best;
  return row;
}

// Over controller c's flights (every per_seed-th from c) that ran to the end: the mean, median
// and worst of each metric (null if none has a value).
void AddMetricStatistics(std::span<const FlightResult> flights, const ShownValues& shown,
                         const std::vector<ComparisonMetric>& metrics, std::size_t per_seed,
                         std::size_t c, json& agg) {
  json mean = json::object(), median = json::object(), worst = json::object();
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    double sum = 0.0, w = kNan;
    std::vector<double> values;
    for (std::size_t i = c; i < flights.size(); i += per_seed) {
      const double v = shown[i][k];
      if (!RanToEnd(flights[i]) || !std::isfinite(v)) continue;
      sum += v;
      values.push_back(v);
      if (!std::isfinite(w) || Better(metrics[k], w, v)) w = v;
    }
    const std::size_t n = values.size();
    std::sort(values.begin(), values.end());
    const double mid = n == 0 ? kNan
                       : n % 2 == 1 ? values[n / 2]
                                    : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    mean[metrics[k].key] = n > 0 ? json(sum / static_cast<double>(n)) : json(nullptr);
    median[metrics[k].key] = n > 0 ? json(mid) : json(nullptr);
    worst[metrics[k].key] = n > 0 ? json(w) : json(nullptr);
  }
  agg["mean"] = mean;
  agg["median"] = median;
  agg["worst"] = worst;
}

// Controller c over the seeds: its flights' outcomes and its metrics' statistics.
json AggregateJson(std::span<const FlightResult> flights, const ShownValues& shown,
                   const std::vector<ComparisonMetric>& metrics, const ComparisonPlan& plan,
                   std::size_t c) {
  const std::size_t per_seed = plan.controllers.size();
  json agg;
  agg["controller"] = plan.controllers[c];
  std::size_t count = 0, ran = 0, completed = 0, unfinished = 0, crashed = 0;
  for (std::size_t i = c; i < flights.size(); i += per_seed) {
    ++count;
    if (RanToEnd(flights[i])) ++ran;
    const std::string status = RunStatus(flights[i].metrics);
    completed += status == "completed" ? 1 : 0;
    unfinished += status == "unfinished" ? 1 : 0;
    crashed += status == "crashed" ? 1 : 0;
  }
  agg["flights"] = count;
  agg["ran_to_end"] = ran;
  agg["completed"] = completed;
  agg["unfinished"] = unfinished;
  agg["crashed"] = crashed;
  AddMetricStatistics(flights, shown, metrics, per_seed, c, agg);
  return agg;
}

}  // namespace

json ComparisonTableJson(const std::string& mission, std::span<const FlightResult> flights,
                         const ComparisonPlan& plan) {
  plan.Validate();
  const std::size_t per_seed = plan.controllers.size();
  const std::size_t seed_count = std::max<std::size_t>(plan.seeds.size(), 1);
  if (flights.size() > per_seed * seed_count) {
    throw std::invalid_argument("ComparisonTableJson: " + std::to_string(flights.size()) +
                                " flights for " + std::to_string(per_seed * seed_count) +
                                " planned");
  }
  const std::vector<ComparisonMetric> metrics =
      flights.empty() ? std::vector<ComparisonMetric>{} : ComparisonMetrics(flights.front().config);

  json table;
  table["mission"] = mission;
  table["controllers"] = json::array();
  for (const std::string& controller : plan.controllers) table["controllers"].push_back(controller);
  if (!plan.seeds.empty()) table["seeds"] = plan.seeds;
  table["metrics"] = MetricsJson(metrics);
  table["told_about_mass"] = ToldAboutMassJson(flights, per_seed);
  const ShownValues shown = Shown(flights, metrics);
  table["rows"] = json::array();
  for (std::size_t i = 0; i < flights.size(); ++i)
    table["rows"].push_back(RowJson(flights, shown, metrics, plan, i));
  if (plan.seeds.size() > 1) {
    table["aggregate"] = json::array();
    for (std::size_t c = 0; c < per_seed; ++c)
      table["aggregate"].push_back(AggregateJson(flights, shown, metrics, plan, c));
  }
  return table;
}

namespace {

// The title and the paragraph saying who flew what and how to read the table.
void WriteIntro(const json& table, bool seeded, std::ostringstream& md) {
  md << "# Controller comparison: " << table.at("mission").get<std::string>() << "\n\n";
  md << "Controllers: ";
  for (std::size_t i = 0; i < table.at("controllers").size(); ++i)
    md << (i ? ", " : "") << table["controllers"][i].get<std::string>();
  if (seeded) {
    md << "; Dryden seeds: ";
    for (std::size_t i = 0; i < table["seeds"].size(); ++i)
      md << (i ? ", " : "") << table["seeds"][i].get<std::uint64_t>();
    md << " (every controller flies every seed)";
  }
  md << ". Bold: the best" << (seeded ? " of its seed" : "")
     << " among the flights that ran to the end (a crashed flight is never best); ‖ξ_e‖ is the "
        "3-D position error, |h_e| the altitude error; status: completed (every waypoint and "
        "hold done), unfinished (ran to the end, the mission not done), crashed, infeasible "
        "(nothing flown) or aborted.\n\n";
}

// One row per flight, the best values bold.
void WriteFlightTable(const json& table, bool seeded, std::ostringstream& md) {
  const json& metrics = table.at("metrics");
  md << "| controller |" << (seeded ? " seed |" : "") << " status |";
  for (const json& m : metrics) md << " " << Heading(m) << " |";
  md << "\n|---|" << (seeded ? "---:|" : "") << "---|";
  for (std::size_t k = 0; k < metrics.size(); ++k) md << "---:|";
  md << "\n";
  for (const json& row : table.at("rows")) {
    md << "| " << row.at("controller").get<std::string>() << " |";
    if (seeded) md << " " << row.at("seed").get<std::uint64_t>() << " |";
    md << " " << StatusCell(row) << " |";
    for (const json& m : metrics) {
      const std::string key = m.at("key").get<std::string>();
      const json& best = row.at("best");
      const bool bold = std::find(best.begin(), best.end(), json(key)) != best.end();
      const std::string cell = Cell(row.at("values").at(key));
      md << " " << (bold ? "**" + cell + "**" : cell) << " |";
    }
    md << "\n";
  }
}

void WriteToldAboutMass(const json& table, std::ostringstream& md) {
  if (!table.contains("told_about_mass") || table.at("told_about_mass").empty()) return;
  md << "\nWhat each controller was told about the mass (every one the nominal model's; "
        "no controller is told the payload):\n\n";
  for (const json& controller : table.at("controllers")) {
    const std::string name = controller.get<std::string>();
    if (!table.at("told_about_mass").contains(name)) continue;
    const json& told = table.at("told_about_mass").at(name);
    md << "- " << name << ": " << Cell(told.at("mass_kg")) << " kg; "
       << MarkdownEscape(told.at("mass").get<std::string>()) << "\n";
  }
}

void WriteFailedFlights(const json& table, bool seeded, std::ostringstream& md) {
  bool any_failed = false;
  for (const json& row : table.at("rows")) any_failed = any_failed || !row.at("completed");
  if (!any_failed) return;
  md << "\nFlights that did not complete their mission:\n\n";
  for (const json& row : table.at("rows")) {
    if (row.at("completed")) continue;
    md << "- " << row.at("controller").get<std::string>();
    if (seeded) md << ", seed " << row.at("seed").get<std::uint64_t>();
    md << ": " << StatusCell(row) << ", " << MarkdownEscape(row.at("reason").get<std::string>())
       << "\n";
  }
}

// One row per controller over the seeds: outcomes, then each metric's median (worst).
void WriteAggregateTable(const json& table, std::ostringstream& md) {
  const json& metrics = table.at("metrics");
  md << "\nOver the seeds, median (worst) of the flights that ran to the end (completed or "
        "unfinished; not crashed, infeasible or aborted):\n\n"
     << "| controller | ran to the end | completed | unfinished | crashed |";
  for (const json& m : metrics) md << " " << Heading(m) << " |";
  md << "\n|---|---:|---:|---:|---:|";
  for (std::size_t k = 0; k < metrics.size(); ++k) md << "---:|";
  md << "\n";
  for (const json& agg : table.at("aggregate")) {
    const std::string of = "/" + std::to_string(agg.at("flights").get<std::size_t>());
    md << "| " << agg.at("controller").get<std::string>() << " | "
       << agg.at("ran_to_end").get<std::size_t>() << of << " | "
       << agg.at("completed").get<std::size_t>() << of << " | "
       << agg.value("unfinished", std::size_t{0}) << of << " | "
       << agg.value("crashed", std::size_t{0}) << of << " |";
    for (const json& m : metrics) {
      const std::string key = m.at("key").get<std::string>();
      md << " " << Cell(agg.at("median").at(key)) << " (" << Cell(agg.at("worst").at(key))
         << ") |";
    }
    md << "\n";
  }
}

}  // namespace

std::string ComparisonTableMarkdown(const json& table) {
  std::ostringstream md;
  const bool seeded = table.contains("seeds");
  WriteIntro(table, seeded, md);
  WriteFlightTable(table, seeded, md);
  WriteToldAboutMass(table, md);
  WriteFailedFlights(table, seeded, md);
  if (seeded && table.contains("aggregate")) WriteAggregateTable(table, md);
  return md.str();
}

}  // namespace arclmi::scenario
