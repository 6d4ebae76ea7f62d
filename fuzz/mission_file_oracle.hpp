#pragma once
/// @file
/// The oracle of the mission-file fuzzer (fuzz/mission_file_fuzzer.cpp), shared with the gcc
/// replay test of fuzz/regressions/ (tests/scenario/mission_file_test.cpp). For any bytes, the
/// parser must either throw config::ConfigError whose one-line message starts with a location
/// ("fuzz.yaml:LINE:COLUMN: ", or "fuzz.yaml: the file is empty"), or return a MissionFile whose
/// every flight passes FlightConfig::Validate(), whose numbers are finite (the documented "never"
/// times may be +inf), whose sensors and estimator values lie inside their documented ranges
/// (sensors::BoundedValues, estimation::BoundedValues: docs/sensors.md "Allowed values") with every
/// sensor at most at the plant rate, and which the
/// runner's constructors accept (wind field, waypoint guidance, loop timing, the filter's
/// configuration). Anything else (another exception, a crash, a sanitizer report, a hang) is a
/// finding. Header-only so the fuzzer and the test need no extra library.

#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/env/wind_field.hpp"
#include "arclmi/estimation/navigation_system.hpp"
#include "arclmi/guidance/waypoints.hpp"
#include "arclmi/scenario/flight.hpp"
#include "arclmi/sim/multi_rate_loop.hpp"

namespace arclmi::fuzz {

/// The name the fuzzed text stands under in messages.
inline constexpr const char* kFuzzSourceName = "fuzz.yaml";

namespace oracle_detail {

// Collects the first non-finite number, with its field name.
class FiniteCheck {
 public:
  void operator()(const char* field, double v) {
    if (!bad_ && !std::isfinite(v)) bad_ = std::string(field) + " = " + std::to_string(v);
  }
  // A time that may be +inf ("never") but not NaN or -inf.
  void Never(const char* field, double v) {
    if (!bad_ && !(std::isfinite(v) || v == std::numeric_limits<double>::infinity()))
      bad_ = std::string(field) + " = " + std::to_string(v);
  }
  template <class V>
  void Vec(const char* field, const V& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) (*this)(field, v(i));
  }
  [[nodiscard]] const std::optional<std::string>& bad() const { return bad_; }

 private:
  std::optional<std::string> bad_;
};

inline void CheckParams(FiniteCheck& f, const vehicle::QuadrotorParams& p) {
  for (double v :
       {p.mass_kg, p.g_mps2, p.ixx_kgm2, p.iyy_kgm2, p.izz_kgm2, p.ixz_kgm2, p.i_r_kgm2, p.k_t_ns2,
        p.b_nms2, p.l_phi_f_m, p.l_phi_b_m, p.l_theta_f_m, p.l_theta_b_m, p.k_s_kg_per_m,
        p.k_u_kg_per_m, p.k_m_per_s, p.omega_min_radps, p.omega_max_radps})
    f("vehicle parameter", v);
}

inline std::optional<std::string> NonFinite(const scenario::FlightConfig& c) {
  FiniteCheck f;
  CheckParams(f, c.plant);
  CheckParams(f, c.controller_model);
  if (c.payload) {
    f("payload.mass_kg", c.payload->mass_kg);
    // release_time_s may be anything finite, or +inf (released by a waypoint or never).
    f.Never("payload.release_time_s", c.payload->release_time_s);
    const auto& r = c.payload->factors;
    for (double v : {r.ixx, r.iyy, r.izz, r.ixz, r.k_s, r.k_u}) f("payload.release_factors", v);
  }
  for (const auto& [path, v] : c.design_values) f(path.c_str(), v);
  if (const auto* plan = std::get_if<scenario::WaypointPlan>(&c.reference)) {
    const guidance::GuidanceConfig& g = plan->config;
    for (double v : {g.trajectory.fixed_a_per_s, g.trajectory.a_min_per_s, g.trajectory.a_max_per_s,
                     g.heading_a_per_s, g.reached_radius_m, g.heading_min_horizontal_m})
      f("guidance value", v);
    for (const guidance::Waypoint& w : plan->waypoints) {
      for (double v : {w.north_m, w.east_m, w.altitude_m, w.hold_s, w.action_delay_s})
        f("waypoint value", v);
    }
  } else {
    const auto& s = std::get<guidance::SinusoidalAltitudeReference>(c.reference);
    for (double v :
         {s.north_m, s.east_m, s.mean_altitude_m, s.amplitude_m, s.omega_radps, s.psi_rad})
      f("reference value", v);
  }
  const env::WindFieldOptions& w = c.wind;
  f("wind.constant.speed_mps", w.constant.speed_mps);
  f("wind.constant.from_deg", w.constant.from_deg);
  f("wind.airspeed_floor_mps", w.airspeed_floor_mps);
  f("wind.turbulence.sample_period_s", w.turbulence_sample_period_s);
  if (w.turbulence) {
    const env::DrydenOptions& d = *w.turbulence;
    for (double v : {d.w20_mps, d.from_deg, d.l_high_m, d.wingspan_m, d.noise_sample_time_s,
                     d.airspeed_floor_mps})
      f("wind.turbulence value", v);
  }
  for (const env::TimeGust& g : w.time_gusts) {
    f("gust.start_s", g.start_s);
    f.Never("gust.end_s", g.end_s);
    f("gust.rise_s", g.rise_s);
    f("gust.fall_s", g.fall_s);
    f.Vec("gust.peak_ned_mps", g.peak_N);
  }
  for (const env::DistanceGustSpec& g : w.distance_gusts) {
    f("gust.start_s", g.start_s);
    f.Never("gust.end_s", g.end_s);
    f.Vec("gust.length_m", g.length_m);
    f.Vec("gust.peak_ned_mps", g.peak_N);
  }
  f.Vec("start position", c.initial_p_N_m);
  f.Vec("start velocity", c.initial_v_N_mps);
  f("start.psi", c.initial_psi_rad);
  for (double v : {c.duration_s, c.plant_dt_s, c.controller_rate_hz, c.log_period_s, c.max_tilt_deg,
                   c.ground_altitude_m, c.claimed_max_position_error_m})
    f("simulation value", v);
  if (c.gust_window_s) {
    f("metrics.gust_window_s", c.gust_window_s->first);
    f("metrics.gust_window_s", c.gust_window_s->second);
  }
  if (c.late_window_start_s) f("metrics.late_window_start_s", *c.late_window_start_s);
  for (const scenario::Building& b : c.buildings) {
    for (double v : {b.north_min_m, b.north_max_m, b.east_min_m, b.east_max_m, b.height_m})
      f("building value", v);
  }
  return f.bad();
}

}  // namespace oracle_detail

/// The first sensors or estimator value of an accepted flight outside its documented range, or a
/// rule the runner relies on broken (each sensor at most once a plant step, the filter's
/// configuration valid); std::nullopt if none (always for the ideal profile, which has no
/// sensors). The alignment's bound (estimator.alignment_s <= 60 s) bounds the plant steps it costs
/// before the flight to 60 / plant_dt_s.
inline std::optional<std::string> SensorsOutOfBounds(const scenario::FlightConfig& c) {
  const estimation::NavigationSpec& n = c.navigation;
  if (n.Ideal()) return std::nullopt;
  std::vector<sensors::SpecValue> values = sensors::BoundedValues(n.sensors);
  for (sensors::SpecValue& v : estimation::BoundedValues(n.estimator)) values.push_back(v);
  for (const sensors::SpecValue& v : values) {
    if (!(std::isfinite(v.value) && v.value >= v.limit.min && v.value <= v.limit.max))
      return "sensors." + v.key + " = " + std::to_string(v.value) + " outside [" +
             std::to_string(v.limit.min) + ", " + std::to_string(v.limit.max) + "] " + v.limit.unit;
  }
  const sensors::SensorSuiteSpec& s = n.sensors;
  for (const double rate_hz : {s.imu.rate_hz, s.baro.rate_hz, s.mag.rate_hz, s.gps.rate_hz}) {
    if (rate_hz * c.plant_dt_s > 1.0 + 1e-9)
      return "a sensor at " + std::to_string(rate_hz) + " Hz above the plant rate";
  }
  try {
    (void)estimation::FilterConfigForFlight(n, c.plant.g_mps2, c.initial_p_N_m, c.initial_v_N_mps);
  } catch (const std::exception& e) {
    return std::string("a filter configuration the runner rejects: ") + e.what();
  }
  return std::nullopt;
}

namespace oracle_detail {

// "fuzz.yaml:L:C: " with L, C >= 1; only the whole-file "empty" error has no position.
inline bool StartsWithLocation(std::string_view what) {
  const std::string prefix = std::string(kFuzzSourceName) + ":";
  if (what.substr(0, prefix.size()) != std::string_view(prefix)) return false;
  what.remove_prefix(prefix.size());
  if (what == " the file is empty") return true;
  for (int field = 0; field < 2; ++field) {
    std::size_t digits = 0;
    while (digits < what.size() && what[digits] >= '0' && what[digits] <= '9') ++digits;
    if (digits == 0 || what[0] == '0' || digits >= what.size() || what[digits] != ':') return false;
    what.remove_prefix(digits + 1);
  }
  return what.substr(0, 1) == " ";
}

}  // namespace oracle_detail

/// Parses `text` as a mission file and judges the outcome: std::nullopt if acceptable, else a
/// description of the finding.
inline std::optional<std::string> CheckMissionText(const std::string& text) {
  config::MissionFile m;
  try {
    m = config::ReadMissionFile(config::YamlView::LoadString(text, kFuzzSourceName));
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    if (!oracle_detail::StartsWithLocation(what)) return "ConfigError without a location: " + what;
    if (what.find('\n') != std::string::npos || what.find('\r') != std::string::npos)
      return "ConfigError message is not one line: " + what;
    return std::nullopt;
  } catch (const std::exception& e) {
    return std::string("not a ConfigError: ") + e.what();
  } catch (...) {
    return std::string("a non-std exception");
  }
  if (m.flights.empty()) return std::string("a mission without flights");
  for (const scenario::FlightConfig& f : m.flights) {
    try {
      f.Validate();
    } catch (const std::exception& e) {
      return std::string("accepted, but FlightConfig::Validate throws: ") + e.what();
    }
    if (const auto bad = oracle_detail::NonFinite(f)) return "accepted a non-finite " + *bad;
    if (const auto bad = SensorsOutOfBounds(f)) return "accepted " + *bad;
    // What the runner builds before it flies (FlyMission): each must accept the accepted file.
    try {
      const env::WindField wind(f.wind);
      (void)wind;
      const sim::LoopTiming timing = sim::LoopTiming::FromRates(f.plant_dt_s, f.controller_rate_hz);
      timing.Validate();
      const double steps = std::round(f.duration_s / f.plant_dt_s);
      if (!(steps >= 1.0 && steps < 9.2e18))
        return "accepted a duration of " + std::to_string(steps) + " plant steps";
      // FlyMission reserves duration_s / log_period_s log rows before it flies.
      const double rows = f.duration_s / f.log_period_s;
      if (!(rows <= steps + 1.0 && rows <= config::kMaxLogRows))
        return "accepted a log of " + std::to_string(rows) + " rows for " + std::to_string(steps) +
               " plant steps";
      if (const auto* plan = std::get_if<scenario::WaypointPlan>(&f.reference)) {
        const guidance::WaypointGuidance g(plan->config, plan->waypoints, 0.0, f.initial_p_N_m,
                                           f.initial_v_N_mps, f.initial_psi_rad);
        (void)g;
      }
    } catch (const std::exception& e) {
      return std::string("accepted, but the runner rejects it: ") + e.what();
    }
  }
  return std::nullopt;
}

}  // namespace arclmi::fuzz
