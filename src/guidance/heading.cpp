#include "arclmi/guidance/heading.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace arclmi::guidance {

double WrapToPi(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double y = std::remainder(angle_rad, kTwoPi);  // in [-pi, pi]
  if (y <= -std::numbers::pi) y += kTwoPi;       // -pi belongs to +pi: (-pi, pi]
  return y;
}

HeadingProfile::HeadingProfile(double psi_i_rad, double dpsi_rad, double a_per_s)
    : psi_i_(psi_i_rad), dpsi_(dpsi_rad), a_(a_per_s) {
  if (!std::isfinite(psi_i_rad) || !std::isfinite(dpsi_rad)) {
    std::ostringstream msg;
    msg << "heading psi_i = " << psi_i_rad << " rad, dpsi = " << dpsi_rad << " rad: must be finite";
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(a_per_s) || a_per_s <= 0.0) {
    std::ostringstream msg;
    msg << "heading parameter a = " << a_per_s << " 1/s: must be finite and > 0 (Algorithm 1)";
    throw std::invalid_argument(msg.str());
  }
}

HeadingSample HeadingProfile::Evaluate(double t_s) const {
  const double t = t_s > 0.0 ? t_s : 0.0;
  return EvaluateWithDecay(std::exp(-a_ * t));
}

double HeadingProfile::MaxRate() const { return std::abs(dpsi_) * a_; }

HeadingProfile PlanHeading(double psi_i_rad, double d_north_m, double d_east_m, double a_per_s,
                           double min_horizontal_m) {
  if (!(std::hypot(d_north_m, d_east_m) >= min_horizontal_m)) {
    return HeadingProfile(psi_i_rad, 0.0, a_per_s);  // vertical segment (or NaN): hold
  }
  const double psi_wp = std::atan2(d_east_m, d_north_m);  // clockwise from north
  return HeadingProfile(psi_i_rad, WrapToPi(psi_wp - psi_i_rad), a_per_s);
}

}  // namespace arclmi::guidance
