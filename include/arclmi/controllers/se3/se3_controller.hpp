#pragma once
/// @file
/// The geometric tracking controller on SE(3) of Lee, Leok and McClamroch (CDC 2010), with an
/// optional position integral (Goodarzi, Lee and Lee, ECC 2013) as its own variant. NED, e3 down,
/// thrust f along -b3; equations as implemented in docs/baselines.md:
///   e_x = x - x_d, e_v = v - v_d
///   A   = -k_x e_x - k_v e_v - k_i sat(e_i) - m g e3 + m xdd_d        (k_i = 0 without integral)
///   b3_d = -A / |A|, tilted at most max_tilt_rad from e3,  f = -A . R e3
///   b1c = (cos psi_d, sin psi_d, 0), b2_d = b3_d x b1c / |.|, b1_d = b2_d x b3_d
///   e_R = vee(R_d^T R - R^T R_d) / 2,  e_W = W - R^T R_d W_d
///   M   = -k_R e_R - k_W e_W + W x J W - J (hat(W) R^T R_d W_d - R^T R_d Wdot_d)
/// W_d = vee(R_d^T Rdot_d) from the derivative of A (the measured acceleration in e_v's
/// derivative, the reference's jerk taken as zero: guidance provides up to acceleration);
/// Wdot_d = 0. Gains are diagonal (Lee's scalars are the equal-entry case). The tilt envelope is
/// not Lee's: it is the 45 deg every controller here flies with (ARC-LMI's (3.79), PX4's
/// MPC_TILTMAX_AIR, INDI's limit); max_tilt_rad = pi is the published law.
/// Deterministic, no I/O, never throws on the flight path.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/control/vehicle_state.hpp"
#include "arclmi/guidance/reference.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::controllers::se3 {

/// Gains per unit mass and inertia (k_x = m k_x_per_kg etc.): the rule of docs/baselines.md
/// makes the linearised error dynamics those of ARC-LMI's channels (u_s = K z): horizontal
/// K = [-5.5, -4.5] (k1 = 1.5, k2 = 3 with the -z1 term), vertical the altitude LMI's
/// [-9.591, -5.000], roll [-386.1, -32.09], pitch [-384.2, -32.00], yaw [-14.07, -6.087].
struct Se3Config {
  Eigen::Vector3d k_x_per_s2{5.5, 5.5, 9.591};      ///< [1/s^2] k_x / m (N, E, D)
  Eigen::Vector3d k_v_per_s{4.5, 4.5, 5.0};         ///< [1/s] k_v / m
  Eigen::Vector3d k_r_per_s2{386.1, 384.2, 14.07};  ///< [1/s^2] k_R / J (roll, pitch, yaw)
  Eigen::Vector3d k_w_per_s{32.09, 32.0, 6.087};    ///< [1/s] k_W / J
  /// Position integral (the "se3-i" variant): e_i_dot = e_x, A gains -k_i e_i with |k_i e_i|
  /// clamped to integral_limit (per axis, per unit mass).
  bool integral = false;
  Eigen::Vector3d k_i_per_s3 = Eigen::Vector3d::Zero();  ///< [1/s^3] k_i / m
  double integral_limit_mps2 = 0.5 * 9.81;               ///< [m/s^2] |k_i e_i| / m bound
  /// [rad] largest angle of b3_d from e3 (pi: none). While it limits, b3_d's derivative is taken
  /// as zero in W_d.
  double max_tilt_rad = 0.7853981633974483;
  /// Throws std::invalid_argument naming field, value, allowed range and unit.
  void Validate() const;
};

/// The published gains (no integral) for "se3".
[[nodiscard]] Se3Config DefaultSe3Config();
/// "se3-i": the integral added with the third pole at lambda = omega_n / 3 on each axis,
/// keeping ARC-LMI's pair: (s + lambda)(s^2 + 2 zeta omega_n s + omega_n^2), i.e.
/// k_v' = k_v + lambda, k_x' = k_x + k_v lambda, k_i' = lambda k_x.
[[nodiscard]] Se3Config DefaultSe3IntegralConfig();

struct Se3Output {
  double thrust_newton = 0.0;                             ///< [N] f
  Eigen::Vector3d moment_B_Nm = Eigen::Vector3d::Zero();  ///< [N m] M
  Eigen::Matrix3d R_d_NB = Eigen::Matrix3d::Identity();   ///< desired attitude
  Eigen::Vector3d W_d_B_radps = Eigen::Vector3d::Zero();  ///< [rad/s] desired body rates
  Eigen::Vector3d e_x_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_v_N_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_R = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_W_B_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d integral_N_mps2 = Eigen::Vector3d::Zero();  ///< k_i e_i / m as applied
  double psi_error = 0.0;                                     ///< Psi(R, R_d) = tr(I - R_d^T R) / 2
  bool integral_limited = false;
  bool tilt_limited = false;  ///< max_tilt_rad turned b3_d
};

class Se3Controller {
 public:
  Se3Controller() = default;
  /// Gains scaled by the nominal model's mass and inertia (what the law is told about them).
  /// Throws std::invalid_argument for an invalid config or model.
  Se3Controller(const Se3Config& config, const vehicle::QuadrotorParams& nominal_model);

  /// One step over dt_s [s] (the integral).
  Se3Output Update(const control::VehicleState& state, const guidance::Reference& ref, double dt_s);

  [[nodiscard]] const Se3Config& config() const { return config_; }
  [[nodiscard]] const Eigen::Vector3d& integral_state() const { return e_i_; }

 private:
  Eigen::Vector3d IntegratePositionError(const Eigen::Vector3d& e_x_N_m, double dt_s,
                                         Se3Output* out);
  void AttitudeMoment(const Eigen::Matrix3d& R_NB, const Eigen::Vector3d& w_B_radps,
                      Se3Output* out) const;

  Se3Config config_;
  double m_ = 1.0;
  double g_ = 9.81;
  Eigen::Matrix3d J_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d k_r_ = Eigen::Vector3d::Zero();  ///< [N m] k_R
  Eigen::Vector3d k_w_ = Eigen::Vector3d::Zero();  ///< [N m s] k_W
  Eigen::Vector3d e_i_ = Eigen::Vector3d::Zero();  ///< [m s] integral of e_x
};

}  // namespace arclmi::controllers::se3
