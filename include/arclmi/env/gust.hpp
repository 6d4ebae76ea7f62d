#pragma once
/// @file
/// 1-cosine discrete gusts (MIL-F-8785C; the Simulink "Discrete Wind Gust Model", wind-models.md
/// §2), in any direction of N, shaped over time or over the distance flown through the air.

#include <limits>

#include <Eigen/Core>

namespace arclmi::env {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

/// A gust shaped over time: a 1-cosine rise over rise_s from start_s, the peak held, and a 1-cosine
/// fall over fall_s from end_s. This is exactly the thesis's two-block construction in time: a gust
/// (+v, start_s) plus a cancelling gust (-v, end_s), so an end_s inside the rise cuts the peak.
struct TimeGust {
  double start_s = 0.0;   ///< [s] the rise begins
  double end_s = kNever;  ///< [s] the fall begins (kNever: the gust holds for ever)
  double rise_s = 1.0;    ///< [s] rise duration, >= 0 (0: a step)
  double fall_s = 1.0;    ///< [s] fall duration, >= 0 (0: a step)
  Eigen::Vector3d peak_N = Eigen::Vector3d::Zero();  ///< [m/s] peak air velocity in N
};

/// [1] the 1-cosine ramp (1 - cos(pi min(x, d)/d)) / 2 for x >= 0, 0 for x < 0; a step if d = 0.
[[nodiscard]] double OneMinusCosineRamp(double x, double d);

/// [m/s] the gust's air velocity in N at t_s. Pure. Throws std::invalid_argument on negative or
/// non-finite durations, end_s < start_s or a non-finite peak (checked by Validate).
[[nodiscard]] Eigen::Vector3d TimeGustN(const TimeGust& gust, double t_s);
void Validate(const TimeGust& gust);

/// A gust shaped over distance, as the Simulink block: per axis i of N, from start_s the distance
/// flown through the air x_i grows by the airspeed, saturated at length_m(i), and the gust is
/// (peak_i/2)(1 - cos(pi x_i / length_i)). It never decays by itself; with end_s a second,
/// cancelling gust (-peak, end_s) is added, as the thesis does with a second block.
struct DistanceGustSpec {
  double start_s = 0.0;   ///< [s] t_0 of the block
  double end_s = kNever;  ///< [s] t_0 of the cancelling block (kNever: none)
  Eigen::Vector3d length_m = Eigen::Vector3d::Constant(120.0);  ///< [m] gust length d per axis, > 0
  Eigen::Vector3d peak_N = Eigen::Vector3d::Zero();             ///< [m/s] amplitude per axis of N
};

/// The state of a distance-shaped gust: the distances flown since start_s and since end_s.
class DistanceGust {
 public:
  /// Throws std::invalid_argument on a non-positive length, end_s < start_s or non-finite values.
  explicit DistanceGust(const DistanceGustSpec& spec);

  /// [m/s] the gust air velocity in N for the current distances.
  [[nodiscard]] Eigen::Vector3d VelocityN() const;

  /// Returns the gust at the start of [t_s, t_s + dt_s) and advances the distances by the airspeed
  /// (held over the step; only the part of the step after start_s / end_s counts), clamped at d.
  Eigen::Vector3d Step(double t_s, double dt_s, double airspeed_mps);

  [[nodiscard]] const DistanceGustSpec& spec() const { return spec_; }
  [[nodiscard]] double distance_m() const { return x_on_m_; }       ///< [m] flown since start_s
  [[nodiscard]] double distance_off_m() const { return x_off_m_; }  ///< [m] flown since end_s

 private:
  DistanceGustSpec spec_;
  double x_on_m_ = 0.0;
  double x_off_m_ = 0.0;
};

}  // namespace arclmi::env
