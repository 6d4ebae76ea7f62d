#include "arclmi/campaign/run_row.hpp"

#include <cmath>
#include <exception>

#include "arclmi/runner/mission_runs.hpp"
#include "arclmi/runner/timed_flight.hpp"

namespace arclmi::campaign {
namespace {

using nlohmann::json;

// The late-window metric's summary key carries its start ("mean_altitude_error_after_15s_m");
// its column does not, so that one campaign keeps one column whatever the window.
constexpr std::string_view kLatePrefix = "mean_altitude_error_after_";
constexpr const char* kLateColumn = "mean_altitude_error_after_m";

std::string ValueText(const json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_unsigned()) return std::to_string(v.get<std::uint64_t>());
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  if (v.is_number_float()) {
    const double x = v.get<double>();
    return std::isfinite(x) ? config::ShortestNumber(x) : "";
  }
  if (v.is_string()) return CsvField(v.get<std::string>());
  return CsvField(v.dump());
}

// The certified bound (2.40) of the ARC-LMI cascade, from summary.json's flight_checks:
// channels_outside_bound (how many channels left it) and CHANNEL_error_to_bound (the largest
// ||z|| / bound). Empty for a controller that checks no bound.
constexpr const char* kBoundOutsideColumn = "channels_outside_bound";
constexpr std::string_view kBoundRatioSuffix = "_error_to_bound";

const json& Lookup(const json& summary, const std::string& key) {
  static const json kNull;
  const bool bound_ratio =
      key.size() > kBoundRatioSuffix.size() && key.ends_with(kBoundRatioSuffix);
  if (key == kBoundOutsideColumn || bound_ratio) {
    const json::json_pointer at("/flight_checks/certified_bound");
    if (!summary.contains(at)) return kNull;
    const json& bound = summary.at(at);
    if (key == kBoundOutsideColumn)
      return bound.contains("channels_outside") ? bound.at("channels_outside") : kNull;
    const std::string channel = key.substr(0, key.size() - kBoundRatioSuffix.size());
    if (!bound.contains(channel)) return kNull;
    const json& c = bound.at(channel);
    return c.contains("max_error_to_bound") ? c.at("max_error_to_bound") : kNull;
  }
  if (key == kLateColumn) {
    for (auto it = summary.begin(); it != summary.end(); ++it) {
      if (it.key().rfind(kLatePrefix, 0) == 0) return it.value();
    }
    return kNull;
  }
  const auto it = summary.find(key);
  return it == summary.end() ? kNull : *it;
}

// run .. controller, the grid and drawn values, seed.
std::vector<std::string> Lead(const CampaignPlan& plan, const RunValues& v) {
  std::vector<std::string> f = {std::to_string(v.at.run), std::to_string(v.at.sample),
                                std::to_string(v.at.cell), std::to_string(v.at.replicate),
                                CsvField(plan.controllers()[v.at.controller])};
  for (const YAML::Node& g : v.grid) f.push_back(CsvField(NodeText(g)));
  for (const YAML::Node& d : v.drawn) f.push_back(CsvField(NodeText(d)));
  f.push_back(std::to_string(v.sample_seed));
  return f;
}

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace

const std::vector<std::string>& RowMetrics() {
  static const std::vector<std::string> kMetrics = {
      "max_position_error_m",
      "rms_position_error_m",
      "max_altitude_error_m",
      "max_pre_restart_error_m",
      "max_path_deviation_m",
      "rms_path_deviation_m",
      "completion_time_s",
      "max_rotor_speed_ratio",
      "rotor_saturation_fraction",
      "max_roll_pitch_torque_shortfall_nm",
      "max_tilt_deg",
      "min_building_clearance_m",
      "mass_estimate_final_kg",
      "true_mass_final_kg",
      "release_time_s",
      "mass_estimate_error_before_release",
      "mass_estimate_error_5s_after_release",
      "max_altitude_error_gust_m",
      kLateColumn,
      "waypoints_reached",
      "waypoints_total",
      "sim_time_s",
      "time_s",
      kBoundOutsideColumn,
      "roll_error_to_bound",
      "pitch_error_to_bound",
      "yaw_error_to_bound",
      "altitude_error_to_bound",
  };
  return kMetrics;
}

const std::vector<std::string>& TimingColumns() {
  static const std::vector<std::string> kTiming = {"cpu_time_s", "wall_time_s"};
  return kTiming;
}

std::vector<std::string> RowColumns(const CampaignPlan& plan) {
  std::vector<std::string> c = {"run", "sample", "cell", "replicate", "controller"};
  for (const GridAxis& a : plan.spec().grid) c.push_back(a.path.text());
  for (const VaryItem& v : plan.spec().vary) c.push_back(v.path.text());
  for (const char* k : {"seed", "status", "stop", "reason", "completed", "channel"})
    c.emplace_back(k);
  c.insert(c.end(), RowMetrics().begin(), RowMetrics().end());
  c.insert(c.end(), TimingColumns().begin(), TimingColumns().end());
  return c;
}

std::string FormatRow(const CampaignPlan& plan, const RunValues& values, const json& summary) {
  std::vector<std::string> f = Lead(plan, values);
  for (const char* k : {"status", "stop", "reason", "completed", "channel"})
    f.push_back(ValueText(Lookup(summary, k)));
  for (const std::string& k : RowMetrics()) f.push_back(ValueText(Lookup(summary, k)));
  for (const std::string& k : TimingColumns()) f.push_back(ValueText(Lookup(summary, k)));
  return CsvLine(f);
}

std::string FormatRow(const CampaignPlan& plan, const RunValues& values,
                      const RunFailure& failure) {
  std::vector<std::string> f = Lead(plan, values);
  f.push_back(CsvField(failure.status));
  f.push_back(CsvField(failure.status));
  f.push_back(CsvField(OneLine(failure.reason)));
  f.push_back("false");
  f.emplace_back();
  f.resize(f.size() + RowMetrics().size() + TimingColumns().size());
  return CsvLine(f);
}

FlownRun FlyRun(const CampaignPlan& plan, std::uint64_t run) {
  const RunValues values = plan.Values(run);
  scenario::FlightConfig flight;
  try {
    flight = plan.Flight(values);
  } catch (const config::ConfigError& e) {
    return {FormatRow(plan, values, RunFailure{"invalid", e.message()}), "invalid"};
  }
  try {
    const scenario::FlightResult result = scenario::FlyMissionTimed(flight);
    const json summary = scenario::SummaryJson(result);
    return {FormatRow(plan, values, summary), summary.value("status", "")};
  } catch (const std::exception& e) {
    return {
        FormatRow(plan, values, RunFailure{"error", std::string("the flight threw: ") + e.what()}),
        "error"};
  }
}

std::vector<std::string> SplitCsvLine(std::string_view line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(field));
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(std::move(field));
  return out;
}

std::string CsvField(std::string_view text) {
  const bool quote = text.find_first_of(",\"\n\r") != std::string_view::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvLine(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += fields[i];
  }
  return out;
}

}  // namespace arclmi::campaign
