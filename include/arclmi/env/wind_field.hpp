#pragma once
/// @file
/// The air a vehicle flies in: constant wind + Dryden turbulence + gusts (wind-models.md §3.3: the
/// thesis sums the Horizontal Wind, Dryden and two Discrete Wind Gust blocks).
///
/// Stepping: Step(t, p_N, v_N, dt) returns the air velocity for the step [t, t + dt) and then
/// advances the internal state (turbulence filters, gust distances) to t + dt. The plant derivative
/// sees this air velocity held over the whole step (zero-order hold), like the controller's
/// commands: call Step once per simulation step, before the integrator step, never inside it.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "arclmi/env/constant_wind.hpp"
#include "arclmi/env/dryden.hpp"
#include "arclmi/env/gust.hpp"

namespace arclmi::env {

/// Everything that defines the air. Value type, built from a scenario's `wind:` section.
struct WindFieldOptions {
  ConstantWind constant;                         ///< mean horizontal wind
  std::optional<DrydenOptions> turbulence;       ///< Dryden turbulence, if any
  std::vector<TimeGust> time_gusts;              ///< gusts shaped over time
  std::vector<DistanceGustSpec> distance_gusts;  ///< gusts shaped over distance flown
  /// [m/s] floor of the airspeed fed to the turbulence and to distance gusts (§1.10), >= 0.
  double airspeed_floor_mps = 1.0;
};

/// One step's air, with its parts (all in N).
struct WindSample {
  Eigen::Vector3d v_wind_N = Eigen::Vector3d::Zero();        ///< [m/s] total air velocity
  Eigen::Vector3d v_constant_N = Eigen::Vector3d::Zero();    ///< [m/s] constant wind
  Eigen::Vector3d v_turbulence_N = Eigen::Vector3d::Zero();  ///< [m/s] Dryden turbulence
  Eigen::Vector3d v_gust_N = Eigen::Vector3d::Zero();        ///< [m/s] sum of the gusts
  Eigen::Vector3d w_turbulence_N = Eigen::Vector3d::Zero();  ///< [rad/s] turbulence rates (if on)
  double airspeed_mps = 0.0;  ///< [m/s] |v_N - mean wind| fed to the models (after the floor)
};

/// The stateful sum of the wind models. Deterministic: equal options and inputs give bit-identical
/// samples. Copy it to branch a simulation.
class WindField {
 public:
  /// Throws std::invalid_argument naming the field if an option is out of range.
  explicit WindField(const WindFieldOptions& options);

  /// Air velocity held over [t_s, t_s + dt_s) for a vehicle at p_N [m] (NED, h = -D above flat
  /// ground) moving at v_N [m/s]; then advances the state. The airspeed that scales the turbulence
  /// and drives distance gusts is |v_N - (constant + gusts)|, floored. dt_s > 0 or throws.
  WindSample Step(double t_s, const Eigen::Vector3d& p_N, const Eigen::Vector3d& v_N, double dt_s);

  [[nodiscard]] const WindFieldOptions& options() const { return options_; }
  [[nodiscard]] const std::optional<DrydenTurbulence>& turbulence() const { return turbulence_; }

 private:
  WindFieldOptions options_;
  Eigen::Vector3d v_constant_N_;
  std::optional<DrydenTurbulence> turbulence_;
  std::vector<DistanceGust> distance_gusts_;
};

}  // namespace arclmi::env
