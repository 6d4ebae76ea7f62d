#include "arclmi/estimation/navigation_system.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace arclmi::estimation {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace

FilterConfig FilterConfigForFlight(const NavigationSpec& spec, double g_mps2,
                                   const Eigen::Vector3d& start_p_N_m,
                                   const Eigen::Vector3d& start_v_N_mps) {
  FilterConfig c = FilterConfigForSensors(spec.sensors, g_mps2, start_p_N_m);
  const EstimatorOptions& o = spec.estimator;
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

void RequireImuWithinPlantRate(const sensors::SensorSuiteSpec& sensors, double plant_dt_s) {
  if (1.0 / sensors.imu.rate_hz < plant_dt_s * (1.0 - 1e-9)) {
    throw std::invalid_argument(
        "sensors.imu.rate_hz = " + std::to_string(sensors.imu.rate_hz) +
        ": allowed <= 1 / plant_dt_s = " + std::to_string(1.0 / plant_dt_s) +
        " [Hz] (one sample per plant step at most)");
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
  RequireImuWithinPlantRate(spec.sensors, plant_dt_s);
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

void NavigationSystem::AccumulateErrors(const sensors::TruthSample& truth) {
  const NavigationOutput& o = filter_.Output();
  const double e_p = (o.p_N_m - truth.p_N_m).norm();
  const double e_v = (o.v_N_mps - truth.v_N_mps).norm();
  const double e_a = AttitudeErrorNed(truth.q_NB, o.q_NB).norm() * kRadToDeg;
  if (!std::isfinite(e_p) || !std::isfinite(e_v) || !std::isfinite(e_a)) return;
  errors_.max_position_error_m = std::max(errors_.max_position_error_m, e_p);
  errors_.max_velocity_error_mps = std::max(errors_.max_velocity_error_mps, e_v);
  errors_.max_attitude_error_deg = std::max(errors_.max_attitude_error_deg, e_a);
  sum_sq_position_ += e_p * e_p;
  sum_sq_velocity_ += e_v * e_v;
  sum_sq_attitude_ += e_a * e_a;
  ++errors_.samples;
}

EstimationErrors NavigationSystem::Errors() const {
  EstimationErrors e = errors_;
  if (e.samples > 0) {
    const double n = static_cast<double>(e.samples);
    e.rms_position_error_m = std::sqrt(sum_sq_position_ / n);
    e.rms_velocity_error_mps = std::sqrt(sum_sq_velocity_ / n);
    e.rms_attitude_error_deg = std::sqrt(sum_sq_attitude_ / n);
  }
  return e;
}

}  // namespace arclmi::estimation
