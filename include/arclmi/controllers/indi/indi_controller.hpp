#pragma once
/// @file
/// Cascaded incremental nonlinear dynamic inversion (INDI): the incremental attitude loop of
/// Smeur, Chu and de Croon (JGCD 2016) and the incremental outer loop on the filtered specific
/// force of Smeur, de Croon and Chu (CEP 2018). NED, B = FRD; equations as implemented in
/// docs/baselines.md:
///   outer: nu_a = a_d + K_v (v_d - v) + K_p (p_d - p)
///          [d phi, d theta, d T] = G(phi_f, theta_f, psi, T_f)^-1 sat(nu_a - a_f)
///          phi_c = phi_f + d phi, theta_c = theta_f + d theta (tilt-limited), T_c = T_f + d T
///   inner: w_ref = sat(K_eta e(q, q_c) + R^T e3 psi_dot_d),  nu_w = K_w (w_ref - w)
///          tau_c = tau_f + J (nu_w - wdot_f)
/// with a_f, phi_f, theta_f the filtered accelerometer-derived acceleration and attitude, wdot_f
/// the derivative of the filtered rates, and T_f, tau_f the thrust and torque of the filtered
/// measured rotor speeds: one filter H(s) on all of them, so the increments compare signals of
/// the same delay ("matched" filters, as both papers require). G is evaluated at T_f / m. The
/// only model the law uses is the nominal inertia J, the nominal mass (in G) and the rotor
/// coefficients (k_t, b, arms) that turn rotor speeds into thrust and torque.
/// Deterministic, no I/O, never throws on the flight path.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/control/filters.hpp"
#include "arclmi/control/vehicle_state.hpp"
#include "arclmi/guidance/reference.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::controllers::indi {

/// Gains of the linear parts (the rule of docs/baselines.md: the linearised error dynamics of
/// each loop are those of ARC-LMI's u_s = K z in the same channel) and the filter.
struct IndiConfig {
  /// [1/s] K_w and [1/s] K_eta of the attitude loop: nu = K_w (K_eta e - w), so the linear
  /// error dynamics are e'' = -K_w K_eta e - K_w e', i.e. ARC-LMI's roll, pitch and yaw K
  /// (K_w = -K2, K_w K_eta = -K1).
  Eigen::Vector3d k_rate_per_s{32.09, 32.0, 6.087};
  Eigen::Vector3d k_attitude_per_s{386.1 / 32.09, 384.2 / 32.0, 14.07 / 6.087};
  /// [1/s^2], [1/s] the outer loop's K_p, K_v (N, E, D): ARC-LMI's position K = [-5.5, -4.5]
  /// horizontally and the altitude LMI's [-9.591, -5.000] vertically.
  Eigen::Vector3d k_position_per_s2{5.5, 5.5, 9.591};
  Eigen::Vector3d k_velocity_per_s{4.5, 4.5, 5.0};
  /// [Hz] cutoff of the second-order Butterworth H(s) on every incremental signal (8 Hz: the
  /// default STABILIZATION_INDI_FILT_CUTOFF of Paparazzi's INDI, Smeur's implementation,
  /// which its guidance INDI reuses for the outer loop).
  double filter_cutoff_hz = 8.0;
  double max_tilt_rad = 0.7853981633974483;  ///< [rad] limit on phi_c, theta_c (ARC-LMI's 45 deg)
  /// [m/s^2] bound on each component of nu_a - a_f "so that the linearisation still holds"
  /// (Paparazzi's guidance INDI: 6, 6, 9).
  Eigen::Vector3d accel_increment_limit_mps2{6.0, 6.0, 9.0};
  /// [rad/s] bound on each component of the rate reference w_ref (Paparazzi's
  /// STABILIZATION_INDI_MAX_RATE, 6 rad/s).
  double max_rate_radps = 6.0;
  /// Throws std::invalid_argument naming field, value, allowed range and unit.
  void Validate() const;
};

struct IndiOutput {
  double thrust_newton = 0.0;                               ///< [N] T_c (>= 0, <= the rotors' max)
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();    ///< [N m] tau_c
  Eigen::Vector3d euler_cmd_rad = Eigen::Vector3d::Zero();  ///< [rad] phi_c, theta_c, psi_d
  Eigen::Vector3d accel_ref_N_mps2 = Eigen::Vector3d::Zero();          ///< nu_a
  Eigen::Vector3d accel_filtered_N_mps2 = Eigen::Vector3d::Zero();     ///< a_f
  Eigen::Vector3d angular_accel_ref_B = Eigen::Vector3d::Zero();       ///< [rad/s^2] nu_w
  Eigen::Vector3d angular_accel_filtered_B = Eigen::Vector3d::Zero();  ///< wdot_f
  double thrust_filtered_newton = 0.0;                                 ///< [N] T_f
  bool tilt_limited = false;
};

/// [m/s^2 per (rad, rad, N)] the outer loop's control effectiveness: the Jacobian of
/// a = g e3 - (T / m) R(phi, theta, psi) e3 with respect to (phi, theta, T), evaluated with the
/// specific thrust T / m = specific_thrust_mps2 and the thrust effectiveness 1 / mass_kg.
[[nodiscard]] Eigen::Matrix3d OuterEffectiveness(double phi_rad, double theta_rad, double psi_rad,
                                                 double specific_thrust_mps2, double mass_kg);

class IndiController {
 public:
  IndiController() = default;
  /// Throws std::invalid_argument for an invalid config or model.
  IndiController(const IndiConfig& config, const vehicle::QuadrotorParams& nominal_model);

  /// One step over dt_s [s] (the filters).
  IndiOutput Update(const control::VehicleState& state, const guidance::Reference& ref,
                    double dt_s);

  [[nodiscard]] const IndiConfig& config() const { return config_; }

 private:
  /// The incremental signals through the matched filter H(s), one step.
  struct FilteredSignals {
    Eigen::Vector3d w_dot_B_radps2;  ///< [rad/s^2] angular acceleration (filter derivative)
    Eigen::Vector4d wrench;          ///< [N, N m] thrust and torques of the rotor speeds
    Eigen::Vector3d accel_N_mps2;    ///< [m/s^2] acceleration
    Eigen::Vector2d roll_pitch_rad;  ///< [rad] phi, theta
  };
  FilteredSignals FilterSignals(const control::VehicleState& state, double phi_rad,
                                double theta_rad, double dt_s);
  void OuterLoop(const control::VehicleState& state, const guidance::Reference& ref,
                 const FilteredSignals& filtered, double psi_rad, IndiOutput* out) const;
  void InnerLoop(const control::VehicleState& state, const guidance::Reference& ref,
                 const Eigen::Matrix3d& R_NB, const FilteredSignals& filtered,
                 IndiOutput* out) const;
  IndiConfig config_;
  double m_ = 1.0;
  double g_ = 9.81;
  double thrust_max_newton_ = 0.0;
  Eigen::Matrix3d J_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix4d mixing_ = Eigen::Matrix4d::Identity();  ///< (T, tau) = M Omega^2
  control::SecondOrderLowPass<3> rate_filter_;            ///< w -> w_f, wdot_f
  control::SecondOrderLowPass<4> wrench_filter_;          ///< (T, tau)(Omega) -> T_f, tau_f
  control::SecondOrderLowPass<3> accel_filter_;           ///< a -> a_f
  control::SecondOrderLowPass<2> attitude_filter_;        ///< phi, theta -> phi_f, theta_f
};

}  // namespace arclmi::controllers::indi
