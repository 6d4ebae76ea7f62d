#pragma once
/// @file
/// Control allocation: the collective thrust and body torques a controller asks for -> the four
/// rotor speed commands, within the rotor limits. Every flight controller calls Allocate(), the
/// one shared allocation, and gets back what the rotors will realise (the wrench of the clamped
/// speeds) and the fraction of each axis delivered, so a controller can adapt on what was flown
/// rather than on what was asked.
///
/// It knows the vehicle only through its parameters (the rotor geometry of (3.18)-(3.22) and the
/// speed limits): it does not depend on the plant model. The plant does the forward mixing with
/// the same matrix (vehicle/rotor_geometry.hpp).
///
/// The algorithm is the sequential desaturation of allocation/desaturation.hpp (PX4's order with
/// airmode on roll and pitch): yaw is given up first, then the collective thrust is moved, and
/// the roll/pitch torque pair is kept (scaled, never reversed, only when no collective fits it).
/// MixClamped() and MixYawLast() remain as the references it is compared with.

#include <array>

#include <Eigen/Core>

#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::allocation {

/// What the allocation knows of the vehicle.
struct AllocationModel {
  Eigen::Matrix4d mixing = Eigen::Matrix4d::Identity();          ///< M of (3.18)
  Eigen::Matrix4d inverse_mixing = Eigen::Matrix4d::Identity();  ///< (3.19)-(3.22)
  double omega_min_radps = 0.0;    ///< [rad/s] lowest rotor speed command
  double omega_max_radps = 750.0;  ///< [rad/s] highest rotor speed command
};
/// The model of `params`: its mixing matrices and rotor limits. Does not validate params.
[[nodiscard]] AllocationModel MakeAllocationModel(const vehicle::QuadrotorParams& params);

/// The axes of a wrench [T, tau_phi, tau_theta, tau_psi], the index order of the vectors below.
enum Axis : int { kThrust = 0, kRoll = 1, kPitch = 2, kYaw = 3 };

/// Rotor speeds of one of the mixers below.
struct RotorSpeeds {
  Eigen::Vector4d omega_radps = Eigen::Vector4d::Zero();  ///< [rad/s] within the limits
  std::array<bool, 4> saturated{};  ///< rotor i was clamped (at either limit, or Omega_i^2 < 0)
  /// [-] the share of the commanded yaw torque mixed: 1 except in MixYawLast() when the full yaw
  /// torque would push a rotor past a limit.
  double yaw_fraction = 1.0;
  [[nodiscard]] bool AnySaturated() const {
    return saturated[0] || saturated[1] || saturated[2] || saturated[3];
  }
};

/// Motor mixing (3.19): speeds that realise thrust T [N] and torques tau_B [N m], with each
/// Omega_i^2 clamped into [omega_min^2, omega_max^2] (a negative Omega_i^2 counts as saturated,
/// errata 14). Never throws; NaN inputs give omega_min with every rotor flagged.
[[nodiscard]] RotorSpeeds MixClamped(double thrust_newton, const Eigen::Vector3d& tau_B,
                                     const AllocationModel& model);

/// Motor mixing (3.19) with yaw de-prioritised at the rotor limits (as PX4's mixer does): thrust T
/// [N] and the roll and pitch torques are mixed first; the yaw torque tau_B(2) [N m] is then
/// scaled by the largest yaw_fraction in [0, 1] that keeps every Omega_i^2 inside
/// [omega_min^2, omega_max^2]. Yaw acts through the drag coefficient b alone (b / k_t = 6.6 mm
/// against 0.21 m roll arms for Table 3.1), so a yaw demand past the limit would otherwise pin a
/// diagonal rotor pair at its limits and take the roll and pitch authority the vehicle needs to
/// stay up. When thrust, roll and pitch alone already violate a limit the yaw torque is dropped
/// (yaw_fraction 0) and the rest is clamped per rotor as in MixClamped(). Identical to
/// MixClamped() whenever that saturates no rotor. Never throws.
[[nodiscard]] RotorSpeeds MixYawLast(double thrust_newton, const Eigen::Vector3d& tau_B,
                                     const AllocationModel& model);

/// What the allocation made of a commanded wrench.
struct Allocation {
  Eigen::Vector4d omega_cmd_radps = Eigen::Vector4d::Zero();  ///< [rad/s] within the limits
  double thrust_newton = 0.0;  ///< [N] T the commanded speeds realise (M Omega^2, row 1)
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();  ///< [N m] the torques they realise
  /// [-] per axis (Axis order) the share of the command delivered: exactly 1 when the plain
  /// inverse (3.19) fits the limits; otherwise the desaturation's shares: thrust T'/T (> 1 when
  /// the collective was raised to make room near zero thrust), roll and pitch the same s in
  /// [0, 1] (their direction kept), yaw y in [0, 1]. All 0 for a non-finite command.
  Eigen::Vector4d axis_fraction = Eigen::Vector4d::Ones();
  /// The command did not fit the rotor limits: some axis was given up (in part).
  bool desaturated = false;
  std::array<bool, 4> rotor_saturated{};  ///< rotor i at a limit (only when desaturated)
  [[nodiscard]] bool AnySaturated() const {
    return rotor_saturated[0] || rotor_saturated[1] || rotor_saturated[2] || rotor_saturated[3];
  }
};

/// The allocation every controller calls: DesaturateSequentially() and what it realises (the
/// wrench of the commanded speeds, M Omega^2). Never throws.
[[nodiscard]] Allocation Allocate(double thrust_newton, const Eigen::Vector3d& torque_B_Nm,
                                  const AllocationModel& model);

}  // namespace arclmi::allocation
