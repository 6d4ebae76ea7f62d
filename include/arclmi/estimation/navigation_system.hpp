#pragma once
/// @file
/// The sensors and the navigation filter of one flight, as the flight loop uses them: the
/// alignment before the flight (the vehicle held at its start pose), one step per plant step
/// (the true state in, the samples that arrive fused), the estimate out, and the estimation
/// errors against the truth accumulated for summary.json. Pure and deterministic.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/estimation/navigation_filter.hpp"
#include "arclmi/sensors/sensor_models.hpp"
#include "arclmi/sensors/sensor_specs.hpp"

namespace arclmi::estimation {

/// The estimator values a mission may set; the rest follows from the sensors
/// (FilterConfigForSensors).
struct EstimatorOptions {
  double predict_period_s = 0.01;       ///< [s] EKF prediction period
  std::optional<double> gps_delay_s;    ///< [s] assumed GPS latency (default: the sensor's)
  double alignment_s = 5.0;             ///< [s] at rest before the flight (coarse + fine)
  double coarse_alignment_s = 1.0;      ///< [s]
  double gps_position_gate = 5.0;       ///< [SD]
  double gps_velocity_gate = 5.0;       ///< [SD]
  double baro_gate = 5.0;               ///< [SD]
  double mag_gate = 3.0;                ///< [SD]
  double output_velocity_tau_s = 0.25;  ///< [s]
  double output_position_tau_s = 0.25;  ///< [s]
};

/// What a flight measures with: the sensors (or `ideal`) and the estimator's options.
struct NavigationSpec {
  sensors::SensorSuiteSpec sensors;  ///< profile "ideal" by default: the true state, no estimator
  EstimatorOptions estimator;
  [[nodiscard]] bool Ideal() const { return sensors.Ideal(); }
};

/// The filter configuration of `spec` for a flight with gravity g starting at start_p_N_m with
/// velocity start_v_N_mps: FilterConfigForSensors with the options applied. Throws
/// std::invalid_argument (ideal profile, or a value out of range).
[[nodiscard]] FilterConfig FilterConfigForFlight(const NavigationSpec& spec, double g_mps2,
                                                 const Eigen::Vector3d& start_p_N_m,
                                                 const Eigen::Vector3d& start_v_N_mps);

/// Every number of `options` by its mission-file key under `sensors.` ("estimator.alignment_s"; the
/// GPS delay only if set) with its allowed range (docs/estimation.md "Allowed values").
[[nodiscard]] std::vector<sensors::SpecValue> BoundedValues(const EstimatorOptions& options);
/// The allowed range of a key under `sensors.` that starts with "estimator." (e.g.
/// "estimator.alignment_s"). Throws std::out_of_range for a key without one.
[[nodiscard]] sensors::SpecLimit EstimatorLimitOf(std::string_view key);

/// Throws std::invalid_argument (naming sensors.<sensor>.rate_hz, its value, the allowed range and
/// the unit) unless every sensor samples at most once a plant step of plant_dt_s.
void RequireSensorsWithinPlantRate(const sensors::SensorSuiteSpec& sensors, double plant_dt_s);

/// Estimation errors against the truth, accumulated over the controller steps of a flight.
struct EstimationErrors {
  double max_position_error_m = 0.0;  ///< max ||p_hat - p||
  double rms_position_error_m = 0.0;
  double max_velocity_error_mps = 0.0;  ///< max ||v_hat - v||
  double rms_velocity_error_mps = 0.0;
  double max_attitude_error_deg = 0.0;  ///< max angle of q_true q_hat^-1
  double rms_attitude_error_deg = 0.0;
  std::int64_t samples = 0;
};

/// The sensor suite and the filter of one flight.
class NavigationSystem {
 public:
  /// Builds the sensors (seeded by spec.sensors.seed) and the filter, and runs the alignment:
  /// the sensors sample the vehicle at its start pose, moving at its start velocity with no
  /// acceleration, every plant_dt_s from t0_s - alignment_s to t0_s (exclusive). Throws
  /// std::invalid_argument for an ideal or invalid spec, or an IMU faster than the plant.
  NavigationSystem(const NavigationSpec& spec, double g_mps2, const Eigen::Vector3d& start_p_N_m,
                   const Eigen::Vector3d& start_v_N_mps, const Eigen::Quaterniond& start_q_NB,
                   double t0_s, double plant_dt_s);

  /// One plant step: the true state (with its specific force) at truth.t_s.
  void Step(const sensors::TruthSample& truth);

  /// The estimate at the latest IMU sample.
  [[nodiscard]] const NavigationOutput& Output() const { return filter_.Output(); }
  [[nodiscard]] const NavigationFilter& filter() const { return filter_; }
  [[nodiscard]] const sensors::SensorSuite& sensors() const { return suite_; }
  /// The readings of the last Step (for logs).
  [[nodiscard]] const sensors::SensorReadings& last_readings() const { return readings_; }

  /// Adds the error of the current estimate against the true position, velocity and attitude
  /// (q_NB need not be normalised: the error angle reads its direction only) to the running
  /// errors.
  void AccumulateErrors(const Eigen::Vector3d& p_N_m, const Eigen::Vector3d& v_N_mps,
                        const Eigen::Quaterniond& q_NB);
  /// The errors so far (rms over the accumulated samples).
  [[nodiscard]] EstimationErrors Errors() const;

 private:
  sensors::SensorSuite suite_;
  NavigationFilter filter_;
  sensors::SensorReadings readings_;
  EstimationErrors errors_;
  double max_sq_position_ = 0.0, max_sq_velocity_ = 0.0;
  double sum_sq_position_ = 0.0, sum_sq_velocity_ = 0.0, sum_sq_attitude_ = 0.0;
};

}  // namespace arclmi::estimation
