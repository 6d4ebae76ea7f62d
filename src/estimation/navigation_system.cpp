#include "arclmi/estimation/navigation_system.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>
#include <stdexcept>
#include <string>

namespace arclmi::estimation {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct OptionLimit {
  const char* key;
  sensors::SpecLimit limit;
  double EstimatorOptions::*value;
};

// The allowed values (docs/estimation.md "Allowed values"): a prediction period of 1-50 ms, an
// assumed GPS delay like the receiver's latency (0-0.5 s), an alignment of 0.5-60 s (it costs
// alignment_s / plant_dt_s steps before the flight) with a coarse part of 0.1-10 s, gates of
// 1-1000 standard deviations (1000: in effect no gate), output time constants of 1 ms to 10 s.
const std::vector<OptionLimit>& OptionLimits() {
  static const std::vector<OptionLimit> kLimits = {
      {"estimator.predict_period_s", {1e-3, 0.05, "s"}, &EstimatorOptions::predict_period_s},
      {"estimator.gps_delay_s", {0.0, 0.5, "s"}, nullptr},
      {"estimator.alignment_s", {0.5, 60.0, "s"}, &EstimatorOptions::alignment_s},
      {"estimator.coarse_alignment_s", {0.1, 10.0, "s"}, &EstimatorOptions::coarse_alignment_s},
      {"estimator.gps_position_gate_sd", {1.0, 1000.0, "SD"}, &EstimatorOptions::gps_position_gate},
      {"estimator.gps_velocity_gate_sd", {1.0, 1000.0, "SD"}, &EstimatorOptions::gps_velocity_gate},
      {"estimator.baro_gate_sd", {1.0, 1000.0, "SD"}, &EstimatorOptions::baro_gate},
      {"estimator.mag_gate_sd", {1.0, 1000.0, "SD"}, &EstimatorOptions::mag_gate},
      {"estimator.output_velocity_tau_s", {1e-3, 10.0, "s"},
       &EstimatorOptions::output_velocity_tau_s},
      {"estimator.output_position_tau_s", {1e-3, 10.0, "s"},
       &EstimatorOptions::output_position_tau_s},
  };
  return kLimits;
}

}  // namespace

std::vector<sensors::SpecValue> BoundedValues(const EstimatorOptions& options) {
  std::vector<sensors::SpecValue> out;
  for (const OptionLimit& e : OptionLimits()) {
    if (e.value != nullptr) {
      out.push_back({e.key, options.*e.value, e.limit});
    } else if (options.gps_delay_s) {
      out.push_back({e.key, *options.gps_delay_s, e.limit});
    }
  }
  return out;
}

sensors::SpecLimit EstimatorLimitOf(std::string_view key) {
  for (const OptionLimit& e : OptionLimits()) {
    if (key == e.key) return e.limit;
  }
  throw std::out_of_range("sensors." + std::string(key) + ": no such bounded key");
}

FilterConfig FilterConfigForFlight(const NavigationSpec& spec, double g_mps2,
                                   const Eigen::Vector3d& start_p_N_m,
                                   const Eigen::Vector3d& start_v_N_mps) {
  FilterConfig c = FilterConfigForSensors(spec.sensors, g_mps2, start_p_N_m);
  const EstimatorOptions& o = spec.estimator;
  for (const sensors::SpecValue& v : BoundedValues(o)) sensors::RequireWithinLimit(v);
  // Every prediction frame holds at least one IMU sample.
  if (o.predict_period_s < (1.0 - 1e-9) / spec.sensors.imu.rate_hz)
    sensors::ThrowNotAllowed("estimator.predict_period_s", o.predict_period_s,
              ">= one IMU period (1 / imu.rate_hz)",
              "s");
  // The coarse alignment averages at least one barometer and one magnetometer period.
  const double slowest_period_s = 1.0 / std::min(spec.sensors.baro.rate_hz, spec.sensors.mag.rate_hz);
  if (o.coarse_alignment_s < slowest_period_s * (1.0 - 1e-9))
    sensors::ThrowNotAllowed("estimator.coarse_alignment_s", o.coarse_alignment_s,
              ">= the longer of the barometer's and the magnetometer's periods (1 / rate_hz)",
              "s");
  c.start_v_N_mps = start_v_N_mps;
  c.predict_period_s = o.predict_period_s;
  if (o.gps_delay_s) c.gps_delay_s = *o.gps_delay_s;
  c.delay_horizon_s =
      std::max({c.gps_delay_s, c.baro_delay_s, c.mag_delay_s}) + 0.5 * c.predict_period_s;
  c.alignment_s = o.alignment_s;
  c.coarse_alignment_s = o.coarse_alignment_s;
  c.gps_position_gate = o.gps_position_gate;
  c.gps_velocity_gate = o.gps_velocity_gate;
  c.baro_gate = o.baro_gate;
  c.mag_gate = o.mag_gate;
  c.output_velocity_tau_s = o.output_velocity_tau_s;
  c.output_position_tau_s = o.output_position_tau_s;
  c.Validate();
  return c;
}

void RequireSensorsWithinPlantRate(const sensors::SensorSuiteSpec& sensors, double plant_dt_s) {
  const std::pair<const char*, double> rates[] = {{"imu", sensors.imu.rate_hz},
                                                  {"baro", sensors.baro.rate_hz},
                                                  {"mag", sensors.mag.rate_hz},
                                                  {"gps", sensors.gps.rate_hz}};
  for (const auto& [name, rate_hz] : rates) {
    if (1.0 / rate_hz < plant_dt_s * (1.0 - 1e-9)) {
      std::ostringstream msg;
      msg << "sensors." << name << ".rate_hz = " << rate_hz
          << ": allowed <= 1 / plant_dt_s = " << 1.0 / plant_dt_s
          << " [Hz] (one sample per plant step at most)";
      throw std::invalid_argument(msg.str());
    }
  }
}

NavigationSystem::NavigationSystem(const NavigationSpec& spec, double g_mps2,
                                   const Eigen::Vector3d& start_p_N_m,
                                   const Eigen::Vector3d& start_v_N_mps,
                                   const Eigen::Quaterniond& start_q_NB, double t0_s,
                                   double plant_dt_s)
    // The first alignment sample is one plant step after t0 - alignment_s, so the alignment
    // (measured by the filter from the instant before its first sample) ends exactly at t0.
    : suite_(spec.sensors, t0_s - spec.estimator.alignment_s + plant_dt_s),
      filter_(FilterConfigForFlight(spec, g_mps2, start_p_N_m, start_v_N_mps)) {
  if (!(plant_dt_s > 0.0) || !std::isfinite(plant_dt_s))
    throw std::invalid_argument("NavigationSystem: plant_dt_s must be > 0 [s]");
  RequireSensorsWithinPlantRate(spec.sensors, plant_dt_s);
  // Held at the start pose, moving at the start velocity, with no acceleration.
  sensors::TruthSample truth;
  truth.q_NB = start_q_NB.normalized();
  truth.v_N_mps = start_v_N_mps;
  truth.f_B_mps2 = sensors::SpecificForceAtRest(truth.q_NB, g_mps2);
  const auto n = static_cast<std::int64_t>(std::llround(spec.estimator.alignment_s / plant_dt_s));
  for (std::int64_t k = n - 1; k >= 1; --k) {
    truth.t_s = t0_s - static_cast<double>(k) * plant_dt_s;
    truth.p_N_m = start_p_N_m + start_v_N_mps * (truth.t_s - t0_s);
    Step(truth);
  }
}

void NavigationSystem::Step(const sensors::TruthSample& truth) {
  suite_.Step(truth, &readings_);
  filter_.Add(readings_);
}

void NavigationSystem::AccumulateErrors(const Eigen::Vector3d& p_N_m, const Eigen::Vector3d& v_N_mps,
                                        const Eigen::Quaterniond& q_NB) {
  const NavigationOutput& o = filter_.Output();
  // Squared norms: the maxima's square roots are taken once, in Errors() (sqrt is monotone and
  // correctly rounded, so sqrt(max e^2) = max e exactly). The angle reads q_NB's direction only.
  const double e_p2 = (o.p_N_m - p_N_m).squaredNorm();
  const double e_v2 = (o.v_N_mps - v_N_mps).squaredNorm();
  const double e_a = AttitudeErrorAngle(q_NB, o.q_NB) * kRadToDeg;
  if (!std::isfinite(e_p2) || !std::isfinite(e_v2) || !std::isfinite(e_a)) return;
  max_sq_position_ = std::max(max_sq_position_, e_p2);
  max_sq_velocity_ = std::max(max_sq_velocity_, e_v2);
  errors_.max_attitude_error_deg = std::max(errors_.max_attitude_error_deg, e_a);
  sum_sq_position_ += e_p2;
  sum_sq_velocity_ += e_v2;
  sum_sq_attitude_ += e_a * e_a;
  ++errors_.samples;
}

EstimationErrors NavigationSystem::Errors() const {
  EstimationErrors e = errors_;
  e.max_position_error_m = std::sqrt(max_sq_position_);
  e.max_velocity_error_mps = std::sqrt(max_sq_velocity_);
  if (e.samples > 0) {
    const double n = static_cast<double>(e.samples);
    e.rms_position_error_m = std::sqrt(sum_sq_position_ / n);
    e.rms_velocity_error_mps = std::sqrt(sum_sq_velocity_ / n);
    e.rms_attitude_error_deg = std::sqrt(sum_sq_attitude_ / n);
  }
  return e;
}

}  // namespace arclmi::estimation
