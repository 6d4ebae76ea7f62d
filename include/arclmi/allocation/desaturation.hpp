#pragma once
/// @file
/// Sequential desaturation of the quadrotor's wrench at the rotor limits: the rotors cannot
/// realise every thrust and torque, so the axes are given up in a fixed order of priority:
/// roll and pitch are kept (their direction always, their size as far as any collective thrust
/// allows), then the collective thrust (moved as little as possible), and yaw is given up first.
/// The order is PX4's (its control allocator's sequential desaturation with airmode on roll and
/// pitch: PX4-Autopilot src/modules/control_allocator/ControlAllocation/); the algorithm is
/// exact for the four-rotor geometry instead of PX4's iterated gains:
///
///   Omega_i^2 = a_i T + r_i + d_i tau_psi            (3.19): a, r, d columns of M^-1 applied
///                                                    to T, (tau_phi, tau_theta), tau_psi
///   1. s  = the largest s in [0, 1] for which some T' keeps every
///           lo <= a_i T' + s r_i <= hi               (roll/pitch scaled by s, direction kept)
///   2. T' = T clamped into that interval [max_i (lo - s r_i)/a_i, min_i (hi - s r_i)/a_i]
///   3. y  = the largest y in [0, 1] with lo <= a_i T' + s r_i + y d_i tau_psi <= hi
///
/// with lo = omega_min^2, hi = omega_max^2 and a_i > 0 (every rotor lifts). Whatever the demand,
/// the delivered roll and pitch torques are s times the demanded ones: never reversed, never
/// turned (with a per-rotor clamp a pinned rotor pair can reverse them: the flip of a saturated
/// quadrotor). When the plain inverse (3.19) fits the limits it is returned bit for bit.
///
/// Pure functions, no I/O, never throw.

#include <array>

#include <Eigen/Core>

#include "arclmi/allocation/allocation.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::allocation {

/// The wrench the rotors deliver, and how much of each demanded axis that is.
struct DesaturatedWrench {
  Eigen::Vector4d omega_sq_radps2 = Eigen::Vector4d::Zero();  ///< [rad^2/s^2] Omega_i^2 in limits
  Eigen::Vector4d omega_radps = Eigen::Vector4d::Zero();      ///< [rad/s] rotor speed commands
  double thrust_newton = 0.0;                                 ///< [N] realised T'
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();      ///< [N m] realised torques
  /// [-] s: the fraction of the demanded roll and pitch torque realised (the same for both, so
  /// the direction of the pair is kept), in [0, 1].
  double roll_pitch_fraction = 1.0;
  /// [-] T' / T: the realised over the demanded thrust (> 1 when the collective was raised to make
  /// room for the roll/pitch torque near zero thrust; 1 for a zero demand that was realised).
  double thrust_fraction = 1.0;
  double yaw_fraction = 1.0;  ///< [-] y: the fraction of the demanded yaw torque realised, [0, 1]
  /// True when the demand did not fit the limits (some fraction differs from 1).
  bool desaturated = false;
  std::array<bool, 4> at_limit{};  ///< rotor i ends at omega_min or omega_max (when desaturated)
};

/// Realises thrust T [N] and body torques tau_B [N m] with the rotors of `params` (the limits
/// omega_min_radps, omega_max_radps) through `inverse_mixing` = vehicle::InverseMixingMatrix,
/// by the sequential desaturation above. A non-finite input gives every rotor omega_min, all
/// fractions 0 and every rotor flagged.
[[nodiscard]] DesaturatedWrench DesaturateSequentially(double thrust_newton,
                                                       const Eigen::Vector3d& tau_B_Nm,
                                                       const vehicle::QuadrotorParams& params,
                                                       const Eigen::Matrix4d& inverse_mixing);
/// The same with the limits and inverse mixing of an AllocationModel (what Allocate() calls).
[[nodiscard]] DesaturatedWrench DesaturateSequentially(double thrust_newton,
                                                       const Eigen::Vector3d& tau_B_Nm,
                                                       const AllocationModel& model);

}  // namespace arclmi::allocation
