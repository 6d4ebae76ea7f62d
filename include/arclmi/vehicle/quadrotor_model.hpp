#pragma once
/// @file
/// The 6-DOF quadrotor plant of thesis Section 3.1 / Appendix B as a pure derivative function,
/// with the errata of shared/docs/thesis-errata.md items 10-14 applied:
///   p_N_dot = v_N
///   v_N_dot = g e3 + (R_NB (-T e3) + F_drag_N) / m              (3.4), m on gravity (errata 12)
///   q_NB_dot = 1/2 q_NB (x) (0, w_B)                              (replaces (3.3)/(B.2))
///   w_B_dot = I^-1 (-w_B x I w_B + I_r Omega_r [q, -p, 0] + tau)  (3.8), (3.9)
///   Omega_i_dot = k_m (clamp(Omega_i,d) - Omega_i)                (3.23), errata 14
/// with T, tau from (3.18) (tau_psi = b (O1^2 - O2^2 + O3^2 - O4^2), errata 12) and
/// Omega_r = Omega1 - Omega2 + Omega3 - Omega4 (errata 10: rotors 1, 3 spin counter-clockwise seen
/// from above, so with this sign (3.7) conserves angular momentum as printed).
///
/// Frames: N = local NED, B = FRD body (x forward, y right, z down). R_NB maps B to N (thesis
/// R_I^b of (3.2)). Rotors: 1 front-right, 2 front-left, 3 back-left, 4 back-right (from (3.13),
/// (3.14)). Wind torques tau_w are not defined by the thesis and are zero here.
/// See docs/conventions.md.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/vehicle/quadrotor_params.hpp"
#include "arclmi/vehicle/rotor_geometry.hpp"

namespace arclmi::vehicle {

/// The plant state. Altitude is derived (h = -D), not stored.
struct QuadrotorState {
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();  ///< [m] position of the centre of mass in N
  Eigen::Vector3d v_N = Eigen::Vector3d::Zero();  ///< [m/s] inertial velocity in N
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();  ///< attitude, rotates B into N
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();             ///< [rad/s] body rates (p, q, r) in B
  Eigen::Vector4d omega_radps = Eigen::Vector4d::Zero();  ///< [rad/s] rotor speeds Omega_1..4, >= 0

  /// [m] altitude h = -D.
  [[nodiscard]] double AltitudeM() const { return -p_N.z(); }
  /// [m/s] body-frame velocity (u, v, w) = R_NB^T v_N.
  [[nodiscard]] Eigen::Vector3d VelocityBody() const;
};

/// Size of the packed state vector: p_N (3), v_N (3), q_NB (w, x, y, z) (4), w_B (3), Omega (4).
inline constexpr int kQuadrotorStateSize = 17;
using QuadrotorStateVector = Eigen::Matrix<double, kQuadrotorStateSize, 1>;

/// Offsets into QuadrotorStateVector.
namespace state_index {
inline constexpr int kPosition = 0;
inline constexpr int kVelocity = 3;
inline constexpr int kQuaternion = 6;  ///< w, x, y, z
inline constexpr int kBodyRate = 10;
inline constexpr int kRotorSpeed = 13;
}  // namespace state_index

[[nodiscard]] QuadrotorStateVector PackState(const QuadrotorState& state);
/// Unpacks; the quaternion is copied as stored (not normalised).
[[nodiscard]] QuadrotorState UnpackState(const QuadrotorStateVector& x);

/// Thrust and body torques produced by the rotors, (3.12)-(3.18).
struct RotorWrench {
  double thrust_newton = 0.0;                       ///< [N] T along -z_B
  Eigen::Vector3d tau_B = Eigen::Vector3d::Zero();  ///< [N m] (tau_phi, tau_theta, tau_psi)
};

/// [N, N m] (3.18) evaluated at rotor speeds Omega [rad/s].
[[nodiscard]] RotorWrench RotorWrenchFromSpeeds(const Eigen::Vector4d& omega_radps,
                                                const QuadrotorParams& params);

/// The constants of the plant derivative that depend only on the parameters: computed once per
/// parameter set (DeriveParams) instead of at every derivative evaluation. Holding them apart
/// keeps QuadrotorDerivative a pure function of (state, input, params, derived).
struct QuadrotorDerivedParams {
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Identity();  ///< [kg m^2] I of (3.7)
  Eigen::Matrix3d inverse_inertia_per_kgm2 = Eigen::Matrix3d::Identity();  ///< I^-1 (3.9)
  Eigen::Matrix4d mixing = Eigen::Matrix4d::Identity();  ///< M of (3.18)
  Eigen::Matrix4d inverse_mixing = Eigen::Matrix4d::Identity();  ///< (3.19)-(3.22)
};

/// The constants above for `params` (InertiaMatrix, InverseInertiaMatrix, MixingMatrix,
/// InverseMixingMatrix): the same numbers, bit for bit, as computing them at each use.
[[nodiscard]] QuadrotorDerivedParams DeriveParams(const QuadrotorParams& params);

/// [rad/s] rotor speed commands after the plant's clamping to [omega_min, omega_max] (the
/// controllers' allocation is allocation/allocation.hpp).
struct RotorCommand {
  Eigen::Vector4d omega_radps = Eigen::Vector4d::Zero();  ///< [rad/s] clamped commands
  std::array<bool, 4> saturated{};  ///< rotor i was clamped (at either limit, or Omega_i^2 < 0)
  [[nodiscard]] bool AnySaturated() const {
    return saturated[0] || saturated[1] || saturated[2] || saturated[3];
  }
};

/// Clamps commanded speeds [rad/s] to [omega_min, omega_max] and flags the clamped rotors; a NaN
/// command becomes omega_min (flagged). This is what the plant applies before the motor lag.
[[nodiscard]] RotorCommand ClampRotorCommand(const Eigen::Vector4d& omega_cmd_radps,
                                             const QuadrotorParams& params);

/// [rad/s] equal rotor speeds whose thrust balances the weight: sqrt(m g / (4 k_t)).
[[nodiscard]] double MeanHoverRotorSpeed(const QuadrotorParams& params);
/// [rad/s] the per-rotor hover speeds from (3.19) with T = m g, tau = 0 (front pair faster when
/// l_theta_b > l_theta_f, errata 14: 430.7 / 421.1 rad/s for Table 3.1).
[[nodiscard]] Eigen::Vector4d HoverRotorSpeeds(const QuadrotorParams& params);

/// The pure derivative of the plant: d/dt of the packed state at time t_s for commanded rotor
/// speeds omega_cmd_radps (clamped inside, (3.23)) and the air velocity v_wind_N [m/s] in N.
/// The attitude rotation is taken from the normalised quaternion, so a drifting quaternion norm
/// does not change the physics; the integrator wrapper renormalises after each step. Does not
/// validate params (call Validate() at the edge); never throws.
[[nodiscard]] QuadrotorStateVector QuadrotorDerivative(double t_s, const QuadrotorStateVector& x,
                                                       const Eigen::Vector4d& omega_cmd_radps,
                                                       const Eigen::Vector3d& v_wind_N,
                                                       const QuadrotorParams& params);
/// The same with the constants of `params` precomputed: `derived` must be DeriveParams(params).
/// This is the form a fixed-step integrator calls (four times per RK4 step).
[[nodiscard]] QuadrotorStateVector QuadrotorDerivative(double t_s, const QuadrotorStateVector& x,
                                                       const Eigen::Vector4d& omega_cmd_radps,
                                                       const Eigen::Vector3d& v_wind_N,
                                                       const QuadrotorParams& params,
                                                       const QuadrotorDerivedParams& derived);
/// The same with the command already clamped: `omega_cmd_clamped_radps` must be
/// ClampRotorCommand(omega_cmd_radps, params).omega_radps. The command is held over a step, so a
/// fixed-step integrator clamps it once per step instead of at each of its four evaluations;
/// bit-identical to the forms above.
[[nodiscard]] QuadrotorStateVector QuadrotorDerivativeClampedCommand(
    const QuadrotorStateVector& x, const Eigen::Vector4d& omega_cmd_clamped_radps,
    const Eigen::Vector3d& v_wind_N, const QuadrotorParams& params,
    const QuadrotorDerivedParams& derived);

/// [N] the drag force in N for air-relative velocity v_rel_N = v_N - v_wind_N, in the frame
/// params.drag_frame selects ((3.4) or (B.1)); R_NB is the attitude.
[[nodiscard]] Eigen::Vector3d DragForceNed(const Eigen::Vector3d& v_rel_N,
                                           const Eigen::Matrix3d& R_NB,
                                           const QuadrotorParams& params);

/// [m/s^2] the specific force in B, what an accelerometer at the centre of mass measures: the
/// acceleration less gravity, (-T e3 + R_NB^T F_drag) / m, with T from the state's rotor speeds
/// (3.18) and the drag of the air-relative velocity v_N - v_wind_N ((3.4) or (B.1)); the same
/// forces as QuadrotorDerivative, i.e. R_NB^T (a_N - g e3). `derived` = DeriveParams(params).
[[nodiscard]] Eigen::Vector3d SpecificForceBody(const QuadrotorState& state,
                                                const Eigen::Vector3d& v_wind_N,
                                                const QuadrotorParams& params,
                                                const QuadrotorDerivedParams& derived);

/// [kg m^2/s] total angular momentum of body and rotors in N: R_NB (I w_B - I_r Omega_r e3)
/// (rotors 1, 3 spin about -z_B, rotors 2, 4 about +z_B).
[[nodiscard]] Eigen::Vector3d TotalAngularMomentumNed(const QuadrotorState& state,
                                                      const QuadrotorParams& params);
/// [J] rotational kinetic energy of the body 1/2 w_B^T I w_B (the rotors' spin energy is
/// constant at constant speed and is left out).
[[nodiscard]] double BodyRotationalEnergy(const QuadrotorState& state,
                                          const QuadrotorParams& params);

/// ZYX Euler angles of (3.1): yaw psi, then pitch theta, then roll phi.
struct EulerAngles {
  double phi_rad = 0.0;    ///< [rad] roll, in (-pi, pi]
  double theta_rad = 0.0;  ///< [rad] pitch, in [-pi/2, pi/2]
  double psi_rad = 0.0;    ///< [rad] yaw, in (-pi, pi]
};

/// R_NB = R_I^b of (3.2) (B to N) from ZYX Euler angles.
[[nodiscard]] Eigen::Matrix3d RotationNedFromBody(const EulerAngles& euler);
/// q_NB from ZYX Euler angles: q = q_z(psi) q_y(theta) q_x(phi).
[[nodiscard]] Eigen::Quaterniond QuaternionFromEuler(const EulerAngles& euler);
/// ZYX Euler angles of a (not necessarily unit) quaternion q_NB, read from R_NB:
/// theta = -asin(R31), phi = atan2(R32, R33), psi = atan2(R21, R11). At |theta| = pi/2 phi is
/// set to 0 and psi carries the remaining rotation.
[[nodiscard]] EulerAngles EulerFromQuaternion(const Eigen::Quaterniond& q_NB);
/// [rad/s] Euler angle rates (phi_dot, theta_dot, psi_dot) from body rates, (3.3)/(B.2).
/// Singular at |theta| = pi/2.
[[nodiscard]] Eigen::Vector3d EulerRatesFromBodyRates(const EulerAngles& euler,
                                                      const Eigen::Vector3d& w_B);
/// [rad/s] body rates from Euler angle rates, first matrix of (3.3).
[[nodiscard]] Eigen::Vector3d BodyRatesFromEulerRates(const EulerAngles& euler,
                                                      const Eigen::Vector3d& euler_rates);

/// A hover state at position p_N with yaw psi_rad: zero velocity and rates, rotors at
/// HoverRotorSpeeds (zero-torque trim).
[[nodiscard]] QuadrotorState HoverState(const Eigen::Vector3d& p_N, double psi_rad,
                                        const QuadrotorParams& params);

}  // namespace arclmi::vehicle
