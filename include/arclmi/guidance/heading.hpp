#pragma once
/// @file
/// Heading guidance: thesis Algorithm 1 (Section 3.2.3) in the robust form of errata 20.
///
///   psi_wp = atan2(dE, dN)                       heading of the segment, clockwise from north
///   dpsi   = wrap_(-pi, pi](psi_wp - psi_i)      always the short way round
///   psi_d  = psi_i + dpsi (1 - e^{-a t})         so |psi_dot_d| <= |dpsi| a <= pi a
///
/// psi_i is the heading command at the restart, kept unwrapped so psi_d is continuous; it may
/// leave (-pi, pi] after several turns, so the yaw channel must wrap its error (errata 20).
/// A segment with (almost) no horizontal extent, e.g. the vertical descent of the package
/// delivery, holds the heading instead of turning to atan2(0, 0) = north.

namespace arclmi::guidance {

/// [rad] angle wrapped into (-pi, pi].
[[nodiscard]] double WrapToPi(double angle_rad);

/// Desired heading and its derivatives at one time.
struct HeadingSample {
  double psi_rad = 0.0;          ///< [rad] psi_d
  double psi_dot_radps = 0.0;    ///< [rad/s] psi_dot_d = dpsi a e^{-a t}
  double psi_ddot_radps2 = 0.0;  ///< [rad/s^2] psi_ddot_d = -dpsi a^2 e^{-a t}
};

/// One heading manoeuvre from psi_i by dpsi with rate parameter a.
class HeadingProfile {
 public:
  HeadingProfile() = default;
  /// Throws std::invalid_argument unless a_per_s > 0 and the angles are finite.
  HeadingProfile(double psi_i_rad, double dpsi_rad, double a_per_s);

  /// [rad, rad/s, rad/s^2] t_s seconds after the start (t_s < 0 is clamped to 0).
  [[nodiscard]] HeadingSample Evaluate(double t_s) const;
  /// The same at t = max(t_s, 0) with decay = exp(-a t) supplied by the caller (shared with the
  /// axes when their a is the same): bit-identical to Evaluate(t_s).
  [[nodiscard]] HeadingSample EvaluateWithDecay(double decay) const {
    const double e = decay;
    return {psi_i_ + dpsi_ * (1.0 - e), dpsi_ * a_ * e, -dpsi_ * a_ * a_ * e};
  }
  /// [rad/s] the largest |psi_dot_d| of this manoeuvre, |dpsi| a (at t = 0).
  [[nodiscard]] double MaxRate() const;

  [[nodiscard]] double psi_i_rad() const { return psi_i_; }
  [[nodiscard]] double dpsi_rad() const { return dpsi_; }
  [[nodiscard]] double a_per_s() const { return a_; }

 private:
  double psi_i_ = 0.0;
  double dpsi_ = 0.0;
  double a_ = 1.0;
};

/// Algorithm 1 with errata 20: the manoeuvre from heading command psi_i towards a waypoint
/// displaced by (dN, dE) [m]. If hypot(dN, dE) < min_horizontal_m the heading is held (dpsi = 0).
[[nodiscard]] HeadingProfile PlanHeading(double psi_i_rad, double d_north_m, double d_east_m,
                                         double a_per_s, double min_horizontal_m);

}  // namespace arclmi::guidance
