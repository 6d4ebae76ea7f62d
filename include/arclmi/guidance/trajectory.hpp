#pragma once
/// @file
/// The per-axis trajectory generator of thesis Section 3.2.4, (3.81)-(3.85).
///
/// x_d(t) = x_f - (x_f - x_i)(1 + a t) e^{-a t} + xdot_i t e^{-a t}            (3.81)
/// starts at the vehicle's position and velocity (x_d(0) = x_i, xdot_d(0) = xdot_i, so the
/// tracking errors start at zero) and converges to x_f. The parameter a [1/s] is either fixed or
/// chosen by the optimisation (3.85), made well-posed as in errata 21 (a in [a_min, a_max]).
///
/// Symbols: the generator's a, a_min (the thesis's epsilon of (3.85)) and the mismatch of
/// (3.85) are unrelated to the LMI's alpha, eps and delta; the code names them apart.

#include <string>

namespace arclmi::guidance {

/// Desired position, velocity and acceleration of one axis at one time.
struct AxisSample {
  double x = 0.0;       ///< [m] x_d (3.81)
  double x_dot = 0.0;   ///< [m/s] xdot_d (3.82)
  double x_ddot = 0.0;  ///< [m/s^2] xddot_d (3.83)
};

/// One axis of the generator (3.81)-(3.83), from (x_i, xdot_i) at t = 0 towards x_f.
class AxisTrajectory {
 public:
  AxisTrajectory() = default;
  /// Throws std::invalid_argument if a_per_s is not finite and > 0 or an input is not finite.
  AxisTrajectory(double x_i, double x_dot_i, double x_f, double a_per_s);

  /// [m, m/s, m/s^2] the desired state t_s seconds after the start (t_s < 0 is clamped to 0).
  [[nodiscard]] AxisSample Evaluate(double t_s) const;
  /// The same at t = max(t_s, 0) with decay = exp(-a t) supplied by the caller, who may share one
  /// exp between axes (and the heading) with the same a: bit-identical to Evaluate(t_s).
  [[nodiscard]] AxisSample EvaluateWithDecay(double t_clamped_s, double decay) const {
    const double t = t_clamped_s;
    const double a = a_;
    const double move = x_f_ - x_i_;
    const double e = decay;
    AxisSample s;
    s.x = x_f_ - move * (1.0 + a * t) * e + x_dot_i_ * t * e;                   // (3.81)
    s.x_dot = e * (x_dot_i_ + a * t * (move * a - x_dot_i_));                   // (3.82)
    s.x_ddot = -a * e * (move * a * (a * t - 1.0) + x_dot_i_ * (2.0 - a * t));  // (3.83)
    return s;
  }
  /// [m/s^2] xddot_d(0) = (x_f - x_i) a^2 - 2 xdot_i a, (3.84).
  [[nodiscard]] double InitialAcceleration() const;

  [[nodiscard]] double x_i() const { return x_i_; }
  [[nodiscard]] double x_dot_i() const { return x_dot_i_; }
  [[nodiscard]] double x_f() const { return x_f_; }
  [[nodiscard]] double a_per_s() const { return a_; }

 private:
  double x_i_ = 0.0;
  double x_dot_i_ = 0.0;
  double x_f_ = 0.0;
  double a_ = 1.0;
};

/// [m/s^2] (3.84) as a free function of the move D = x_f - x_i, the initial velocity and a.
[[nodiscard]] double InitialDesiredAcceleration(double move_m, double x_dot_i_mps, double a_per_s);

/// Which candidate of the well-posed (3.85) was chosen.
enum class ParameterChoice {
  kRoot,        ///< a root of (3.84) = xddot_i inside [a_min, a_max]: zero mismatch
  kStationary,  ///< the stationary point a = xdot_i / D of (3.84) (no root in range)
  kLowerBound,  ///< a_min (e.g. from rest, where (3.85) is minimised by the smallest a)
  kUpperBound,  ///< a_max
};

/// Result of the optimisation (3.85).
struct ParameterResult {
  double a_per_s = 0.0;        ///< [1/s] the chosen a
  double mismatch_mps2 = 0.0;  ///< [m/s^2] |xddot_d(0) - xddot_i| at that a
  ParameterChoice choice = ParameterChoice::kLowerBound;
};

/// Solves min over a in [a_min, a_max] of |D a^2 - 2 xdot_i a - xddot_i|, (3.85) with errata 21.
/// The candidates are the roots a = (xdot_i +- sqrt(xdot_i^2 + D xddot_i)) / D (the + root first,
/// as errata 21 writes it), the stationary point xdot_i / D, and both bounds; the first candidate
/// with the smallest mismatch wins. D = 0 (no move on this axis) is handled as the linear case.
/// Throws std::invalid_argument unless 0 < a_min <= a_max and every input is finite.
[[nodiscard]] ParameterResult OptimalTrajectoryParameter(double move_m, double x_dot_i_mps,
                                                         double x_ddot_i_mps2, double a_min_per_s,
                                                         double a_max_per_s);

/// How the generator's a is chosen at each (re)start.
enum class ParameterMode {
  kFixed,    ///< a = fixed_a_per_s on every axis
  kOptimal,  ///< per axis, (3.85) over [a_min_per_s, a_max_per_s]
};

/// "fixed" or "optimal".
[[nodiscard]] std::string ParameterModeName(ParameterMode mode);

/// Configuration of the choice of a.
struct TrajectoryParameterConfig {
  ParameterMode mode = ParameterMode::kFixed;
  /// [1/s] a in fixed mode. 0.5 as Section 3.2.4's gentler example; the design notes found
  /// a <= 0.6 necessary (each restart commands xddot_d(0) = D a^2, and the robust gain of the
  /// position channel grows with it).
  double fixed_a_per_s = 0.5;
  double a_min_per_s = 0.2;  ///< [1/s] the thesis's epsilon of (3.85): slowest acceptable a
  double a_max_per_s = 0.6;  ///< [1/s] fastest acceptable a (errata 21), see fixed_a_per_s
  /// Throws std::invalid_argument naming the field, value, allowed range and unit.
  void Validate() const;
};

/// Chooses a for one axis by `config` (fixed, or (3.85) with the given initial state).
[[nodiscard]] double ChooseTrajectoryParameter(const TrajectoryParameterConfig& config,
                                               double move_m, double x_dot_i_mps,
                                               double x_ddot_i_mps2);

}  // namespace arclmi::guidance
