#include "arclmi/allocation/allocation.hpp"

#include <algorithm>
#include <cmath>

#include "arclmi/allocation/desaturation.hpp"
#include "arclmi/vehicle/rotor_geometry.hpp"

namespace arclmi::allocation {
namespace {

using Eigen::Vector3d;
using Eigen::Vector4d;

/// Squares clamped to [lo^2, hi^2]; returns the speed and whether it was clamped.
double ClampSquaredSpeed(double omega_sq, double lo, double hi, bool& saturated) {
  if (!std::isfinite(omega_sq)) {
    saturated = true;
    return lo;
  }
  if (omega_sq < lo * lo || omega_sq < 0.0) {
    saturated = true;
    return lo;
  }
  if (omega_sq > hi * hi) {
    saturated = true;
    return hi;
  }
  saturated = false;
  return std::sqrt(omega_sq);
}

}  // namespace

AllocationModel MakeAllocationModel(const vehicle::QuadrotorParams& params) {
  AllocationModel m;
  m.mixing = vehicle::MixingMatrix(params);
  m.inverse_mixing = vehicle::InverseMixingMatrix(params);
  m.omega_min_radps = params.omega_min_radps;
  m.omega_max_radps = params.omega_max_radps;
  return m;
}

RotorSpeeds MixClamped(double thrust_newton, const Vector3d& tau_B, const AllocationModel& model) {
  Vector4d wrench;
  wrench << thrust_newton, tau_B;
  const Vector4d omega_sq = model.inverse_mixing * wrench;
  RotorSpeeds out;
  for (int i = 0; i < 4; ++i) {
    bool sat = false;
    out.omega_radps(i) =
        ClampSquaredSpeed(omega_sq(i), model.omega_min_radps, model.omega_max_radps, sat);
    out.saturated[static_cast<std::size_t>(i)] = sat;
  }
  return out;
}

RotorSpeeds MixYawLast(double thrust_newton, const Vector3d& tau_B, const AllocationModel& model) {
  RotorSpeeds full = MixClamped(thrust_newton, tau_B, model);
  if (!full.AnySaturated() || !std::isfinite(thrust_newton) || !tau_B.allFinite()) return full;
  // Omega^2 = a0 + s dy: a0 without yaw, dy the yaw column (3.19) times tau_psi.
  Vector4d wrench;
  wrench << thrust_newton, tau_B(0), tau_B(1), 0.0;
  const Vector4d a0 = model.inverse_mixing * wrench;
  const Vector4d dy = model.inverse_mixing.col(3) * tau_B(2);
  const double lo = std::max(model.omega_min_radps, 0.0);
  const double lo_sq = lo * lo, hi_sq = model.omega_max_radps * model.omega_max_radps;
  double s = 1.0;
  int binding = -1;
  for (int i = 0; i < 4; ++i) {
    if (!(a0(i) >= lo_sq && a0(i) <= hi_sq)) {  // thrust, roll, pitch alone are infeasible
      s = 0.0;
      binding = -1;
      break;
    }
    const double room = dy(i) > 0.0 ? hi_sq - a0(i) : lo_sq - a0(i);  // same sign as dy(i)
    if (dy(i) != 0.0 && a0(i) + s * dy(i) != std::clamp(a0(i) + s * dy(i), lo_sq, hi_sq)) {
      s = std::clamp(room / dy(i), 0.0, 1.0);
      binding = i;
    }
  }
  RotorSpeeds out = MixClamped(thrust_newton, Vector3d(tau_B(0), tau_B(1), s * tau_B(2)), model);
  out.yaw_fraction = s;
  if (binding >= 0) out.saturated[static_cast<std::size_t>(binding)] = true;  // at its limit
  return out;
}

Allocation Allocate(double thrust_newton, const Vector3d& torque_B_Nm,
                    const AllocationModel& model) {
  const DesaturatedWrench d = DesaturateSequentially(thrust_newton, torque_B_Nm, model);
  Allocation a;
  a.omega_cmd_radps = d.omega_radps;
  // The wrench the commanded speeds realise, from the speeds themselves (the plant's mixing).
  const Vector4d realised = model.mixing * d.omega_radps.cwiseAbs2();
  a.thrust_newton = realised(kThrust);
  a.torque_B_Nm = realised.tail<3>();
  a.desaturated = d.desaturated;
  if (!d.desaturated) return a;  // every axis delivered (fractions 1)
  a.rotor_saturated = d.at_limit;
  a.axis_fraction << d.thrust_fraction, d.roll_pitch_fraction, d.roll_pitch_fraction,
      d.yaw_fraction;
  return a;
}

}  // namespace arclmi::allocation
