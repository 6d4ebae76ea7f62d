#include "arclmi/allocation/allocation.hpp"

#include <algorithm>
#include <cmath>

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

/// realised / commanded; 1 for nothing commanded, 0 for a non-finite command.
double Fraction(double realised, double commanded) {
  if (!std::isfinite(commanded)) return 0.0;
  if (commanded == 0.0) return 1.0;
  return realised / commanded;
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
  const RotorSpeeds r = MixYawLast(thrust_newton, torque_B_Nm, model);
  Allocation a;
  a.omega_cmd_radps = r.omega_radps;
  a.rotor_saturated = r.saturated;
  const Vector4d realised = model.mixing * r.omega_radps.cwiseAbs2();
  a.thrust_newton = realised(kThrust);
  a.torque_B_Nm = realised.tail<3>();
  if (!r.AnySaturated()) return a;  // every axis delivered (fractions 1)
  Vector4d commanded;
  commanded << thrust_newton, torque_B_Nm;
  // Yaw scaled into the room thrust, roll and pitch left: those three are mixed exactly and the
  // scale is the yaw's share. Yaw dropped (thrust, roll, pitch alone do not fit): yaw's share is
  // 0 and the per-rotor clamp decided the other three. Non-finite input: the clamp decided all.
  const bool finite = std::isfinite(thrust_newton) && torque_B_Nm.allFinite();
  const bool exact_but_yaw = finite && r.yaw_fraction > 0.0;
  for (int k = 0; k < 4; ++k) {
    if (finite && k == kYaw) {
      a.axis_fraction(k) = r.yaw_fraction;
    } else {
      a.axis_fraction(k) = exact_but_yaw ? 1.0 : Fraction(realised(k), commanded(k));
    }
  }
  return a;
}

}  // namespace arclmi::allocation
