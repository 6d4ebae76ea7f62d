#include "arclmi/allocation/desaturation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arclmi::allocation {
namespace {

using Eigen::Vector3d;
using Eigen::Vector4d;

/// Every rotor at omega_min, nothing realised: the answer to a non-finite demand.
DesaturatedWrench Idle(double omega_min_radps) {
  DesaturatedWrench out;
  const double lo = std::max(omega_min_radps, 0.0);
  out.omega_radps.setConstant(lo);
  out.omega_sq_radps2.setConstant(lo * lo);
  out.roll_pitch_fraction = 0.0;
  out.thrust_fraction = 0.0;
  out.yaw_fraction = 0.0;
  out.desaturated = true;
  out.at_limit.fill(true);
  return out;
}

/// The largest s in [0, 1] for which an interval of T' remains: every pair (i, j) needs
/// (lo - s r_i) / a_i <= (hi - s r_j) / a_j, i.e. s (r_i/a_i - r_j/a_j) >= lo/a_i - hi/a_j.
double LargestRollPitchShare(const Vector4d& a, const Vector4d& r, double lo, double hi) {
  double s = 1.0;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double c = r(i) / a(i) - r(j) / a(j);
      const double b = lo / a(i) - hi / a(j);  // <= 0 whenever the limits allow any thrust
      if (c < 0.0) s = std::min(s, b / c);
    }
  }
  return std::max(s, 0.0);
}

/// The largest y in [0, 1] with lo <= u0_i + y delta_i <= hi for every rotor.
double LargestShare(const Vector4d& u0, const Vector4d& delta, double lo, double hi) {
  double y = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (delta(i) > 0.0 && u0(i) + delta(i) > hi) y = std::min(y, (hi - u0(i)) / delta(i));
    if (delta(i) < 0.0 && u0(i) + delta(i) < lo) y = std::min(y, (lo - u0(i)) / delta(i));
  }
  return std::max(y, 0.0);
}

/// The collective thrust closest to the demand in the interval the roll-pitch share s leaves:
/// lo <= a_i T + s r_i <= hi for every rotor.
double FitCollective(double thrust_newton, const Vector4d& a, const Vector4d& r, double s,
                     double lo, double hi) {
  double t_lo = -std::numeric_limits<double>::infinity();
  double t_hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    t_lo = std::max(t_lo, (lo - s * r(i)) / a(i));
    t_hi = std::min(t_hi, (hi - s * r(i)) / a(i));
  }
  return std::clamp(thrust_newton, t_lo, std::max(t_lo, t_hi));
}

/// The squared rotor speeds u (clamped against rounding) and the rotors at a limit.
void SetRotorSpeeds(const Vector4d& u, double lo, double hi, DesaturatedWrench* out) {
  out->omega_sq_radps2 = u.cwiseMax(lo).cwiseMin(hi);  // rounding only
  out->omega_radps = out->omega_sq_radps2.cwiseSqrt();
  const double tol = 1e-9 * hi;
  for (int i = 0; i < 4; ++i) {
    out->at_limit[static_cast<std::size_t>(i)] =
        out->omega_sq_radps2(i) <= lo + tol || out->omega_sq_radps2(i) >= hi - tol;
  }
}

}  // namespace

DesaturatedWrench DesaturateSequentially(double thrust_newton, const Vector3d& tau_B_Nm,
                                         const vehicle::QuadrotorParams& params,
                                         const Eigen::Matrix4d& inverse_mixing) {
  AllocationModel model;
  model.inverse_mixing = inverse_mixing;
  model.omega_min_radps = params.omega_min_radps;
  model.omega_max_radps = params.omega_max_radps;
  return DesaturateSequentially(thrust_newton, tau_B_Nm, model);
}

DesaturatedWrench DesaturateSequentially(double thrust_newton, const Vector3d& tau_B_Nm,
                                         const AllocationModel& model) {
  if (!std::isfinite(thrust_newton) || !tau_B_Nm.allFinite()) return Idle(model.omega_min_radps);
  const Eigen::Matrix4d& inverse_mixing = model.inverse_mixing;
  const double lo_speed = std::max(model.omega_min_radps, 0.0);
  const double lo = lo_speed * lo_speed;
  const double hi = model.omega_max_radps * model.omega_max_radps;

  DesaturatedWrench out;
  Vector4d wrench;
  wrench << thrust_newton, tau_B_Nm;
  const Vector4d plain = inverse_mixing * wrench;
  if ((plain.array() >= lo).all() && (plain.array() <= hi).all()) {
    // The plain inverse (3.19) fits: nothing to give up.
    out.omega_sq_radps2 = plain;
    out.omega_radps = plain.cwiseSqrt();
    out.thrust_newton = thrust_newton;
    out.torque_B_Nm = tau_B_Nm;
    return out;
  }

  const Vector4d a = inverse_mixing.col(0);
  const Vector4d r = inverse_mixing.col(1) * tau_B_Nm(0) + inverse_mixing.col(2) * tau_B_Nm(1);
  const Vector4d d = inverse_mixing.col(3) * tau_B_Nm(2);

  // 1. Roll and pitch: the largest share s of the pair that some collective thrust admits.
  const double s = LargestRollPitchShare(a, r, lo, hi);
  // 2. Collective: the demanded thrust moved into the interval s leaves.
  const double thrust = FitCollective(thrust_newton, a, r, s, lo, hi);
  // 3. Yaw: the largest share that still fits.
  const Vector4d u0 = a * thrust + s * r;
  const double y = LargestShare(u0, d, lo, hi);

  SetRotorSpeeds(u0 + y * d, lo, hi, &out);
  out.thrust_newton = thrust;
  out.torque_B_Nm << s * tau_B_Nm(0), s * tau_B_Nm(1), y * tau_B_Nm(2);
  out.roll_pitch_fraction = s;
  out.yaw_fraction = y;
  if (thrust_newton > 0.0) {
    out.thrust_fraction = thrust / thrust_newton;
  } else {
    out.thrust_fraction = thrust == thrust_newton ? 1.0 : 0.0;
  }
  out.desaturated = true;
  return out;
}

}  // namespace arclmi::allocation
