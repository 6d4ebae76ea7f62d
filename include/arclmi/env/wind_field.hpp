#pragma once
/// @file
/// The air a vehicle flies in: constant wind + Dryden turbulence + gusts (wind-models.md §3.3: the
/// thesis sums the Horizontal Wind, Dryden and two Discrete Wind Gust blocks).
///
/// Stepping: Step(t, p_N, v_N, dt) returns the air velocity for the step [t, t + dt) and then
/// advances the internal state (turbulence filters, gust distances) to t + dt. The plant derivative
/// sees this air velocity held over the whole step (zero-order hold), like the controller's
/// commands: call Step once per simulation step, before the integrator step, never inside it.
///
/// The turbulence is sampled at its own rate (WindFieldOptions::turbulence_sample_period_s, Ts):
/// at a sample time t_k the Dryden model (exact at any step) gives its output at t_k and advances
/// to t_k + Ts with the altitude and airspeed of t_k; a step in between gets the linear
/// interpolation of the two samples. The samples are exact samples of the continuous process; the
/// interpolation is the process seen through a triangle filter of width 2 Ts: its power at f is
/// kept within a factor sinc^2(f Ts) (>= 0.992 up to 5 Hz at Ts = 10 ms), and in the middle of an
/// interval a first-order channel with corner w [rad/s] has variance (1 + e^{-w Ts}) / 2 of its
/// own, at least 1 - w Ts / 2 (0.9985 for the low-altitude u at 10 m and 3 m/s). A step as long as
/// Ts or longer samples at every step, as before (bit for bit).

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "arclmi/env/constant_wind.hpp"
#include "arclmi/env/dryden.hpp"
#include "arclmi/env/gust.hpp"

namespace arclmi::env {

/// [s] The period at which the Dryden turbulence is sampled by default (docs/wind.md says why).
/// Its bandwidth needs far less than the plant's 1 ms: the filters' corners V / L are below
/// 0.5 Hz for L >= 5 m and V <= 15 m/s (the rate filters', pi V / (3 b), 2.9 Hz at 10 m/s for
/// b = 0.55 m); the Simulink block the thesis used holds its noise over 0.1 s, ten times longer.
inline constexpr double kTurbulenceSamplePeriodS = 0.01;

/// Everything that defines the air. Value type, built from a scenario's `wind:` section.
struct WindFieldOptions {
  ConstantWind constant;                         ///< mean horizontal wind
  std::optional<DrydenOptions> turbulence;       ///< Dryden turbulence, if any
  std::vector<TimeGust> time_gusts;              ///< gusts shaped over time
  std::vector<DistanceGustSpec> distance_gusts;  ///< gusts shaped over distance flown
  /// [m/s] floor of the airspeed fed to the turbulence and to distance gusts (§1.10), >= 0.
  double airspeed_floor_mps = 1.0;
  /// [s] the turbulence is sampled every this long (or every step, if the step is longer) and
  /// linearly interpolated in between; 0: every step. >= 0. See WindField for the error bound.
  /// The wind section's default is 0 in the zoh mode (the block's own output at every step).
  double turbulence_sample_period_s = kTurbulenceSamplePeriodS;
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
  /// The turbulence's last two samples: at sample_t_s_ and sample_t_s_ + sample_span_s_.
  DrydenOutput sample_a_, sample_b_;
  double sample_t_s_ = 0.0;
  double sample_span_s_ = 0.0;  ///< 0: no sample yet
  /// The turbulence at t_s (velocity and rates in N): a new sample pair when t_s reaches the end
  /// of the current span, then the interpolation.
  [[nodiscard]] std::pair<Eigen::Vector3d, Eigen::Vector3d> TurbulenceAt(double t_s, double dt_s,
                                                                          double h_m,
                                                                          double airspeed_mps);
};

}  // namespace arclmi::env
