#pragma once
/// @file
/// The rotor geometry of (3.18)-(3.22): how the four rotor speeds make the collective thrust and
/// the body torques. Parameters only (no plant state): the plant (quadrotor_model.hpp) uses it
/// forwards, the allocation (allocation/allocation.hpp) inverts it, so both share one matrix.
/// Rotors: 1 front-right, 2 front-left, 3 back-left, 4 back-right; 1 and 3 spin counter-clockwise
/// seen from above (errata 10, 12).

#include <Eigen/Core>

#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::vehicle {

/// The matrix M of (3.18): [T, tau_phi, tau_theta, tau_psi] = M [Omega_1^2 .. Omega_4^2].
[[nodiscard]] Eigen::Matrix4d MixingMatrix(const QuadrotorParams& params);
/// The closed form (3.19)-(3.22), the exact inverse of MixingMatrix.
[[nodiscard]] Eigen::Matrix4d InverseMixingMatrix(const QuadrotorParams& params);

/// [rad/s] Omega_r = Omega1 - Omega2 + Omega3 - Omega4 (errata 10).
[[nodiscard]] inline double RelativeRotorSpeed(const Eigen::Vector4d& omega_radps) {
  return omega_radps(0) - omega_radps(1) + omega_radps(2) - omega_radps(3);
}

}  // namespace arclmi::vehicle
