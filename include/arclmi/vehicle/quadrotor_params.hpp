#pragma once
/// @file
/// Physical parameters of the quadrotor plant (thesis Table 3.1, IRIS in X configuration) and
/// the plant's modelling options. Every field carries its unit in its name; the thesis symbol is
/// given in the comment. The table in docs/conventions.md maps symbols to these names.
///
/// Units: k_t is printed as "kg m" in Table 3.1, i.e. N s^2 per rad^2 (f_i = k_t Omega_i^2 with
/// Omega_i in rad/s, errata 12); b is printed as "kg m^2", i.e. N m s^2.
///
/// Assumptions (not in the thesis, errata section 3): omega_max_radps = 750 rad/s (T/W = 3.1 bare,
/// clear of the ~703 rad/s the front pair needs climbing into a 7 m/s gust with 0.5 kg);
/// omega_min_radps = 0 (no idle speed). Both are configurable.

#include <string>

#include <Eigen/Core>

namespace arclmi::vehicle {

/// Frame in which the quadratic drag (k_s sideways, k_u up/down) acts (errata 13).
enum class DragFrame {
  kInertial,  ///< (3.4): k_s on N and E, k_u on D of the air-relative velocity in N (default)
  kBody,      ///< (B.1): k_s on x and y, k_u on z of the air-relative velocity in B
};

/// Name of a DragFrame as used in vehicle files: "inertial" or "body".
[[nodiscard]] std::string DragFrameName(DragFrame frame);

struct QuadrotorParams {
  double mass_kg = 1.282;          ///< [kg] m, total mass carried by the rotors (incl. any payload)
  double g_mps2 = 9.81;            ///< [m/s^2] g, gravitational acceleration (along +D)
  double ixx_kgm2 = 4.856e-3;      ///< [kg m^2] I_xx
  double iyy_kgm2 = 4.856e-3;      ///< [kg m^2] I_yy
  double izz_kgm2 = 8.801e-3;      ///< [kg m^2] I_zz
  double ixz_kgm2 = 2.428e-4;      ///< [kg m^2] I_xz; inertia matrix has -I_xz off-diagonal (3.7)
  double i_r_kgm2 = 8.801e-5;      ///< [kg m^2] I_r, rotor moment of inertia about its axis
  double k_t_ns2 = 1.733e-5;       ///< [N s^2] k_t, thrust factor f_i = k_t Omega_i^2 (3.16)
  double b_nms2 = 1.140e-7;        ///< [N m s^2] b, drag-torque factor tau_i = b Omega_i^2 (3.17)
  double l_phi_f_m = 0.222;        ///< [m] l_phi,f, roll arm of the front rotors 1, 2 (3.13)
  double l_phi_b_m = 0.206;        ///< [m] l_phi,b, roll arm of the back rotors 3, 4 (3.13)
  double l_theta_f_m = 0.130;      ///< [m] l_theta,f, pitch arm of the front rotors 1, 2 (3.14)
  double l_theta_b_m = 0.136;      ///< [m] l_theta,b, pitch arm of the back rotors 3, 4 (3.14)
  double k_s_kg_per_m = 0.250;     ///< [kg/m] k_s, sideways quadratic drag (3.4)
  double k_u_kg_per_m = 0.250;     ///< [kg/m] k_u, up/down quadratic drag (3.4)
  double k_m_per_s = 20.0;         ///< [1/s] k_m, first-order motor gain (3.23)
  double omega_min_radps = 0.0;    ///< [rad/s] lowest commanded rotor speed (assumption)
  double omega_max_radps = 750.0;  ///< [rad/s] highest commanded rotor speed (assumption)

  // Modelling options of the plant (not physical parameters).
  DragFrame drag_frame = DragFrame::kInertial;  ///< errata 13; (3.4) by default
  /// Add the rotors' spin-up reaction torque I_r Omega_r_dot about z_B (plant only). The thesis
  /// neglects it (Appendix B), so the default is false.
  bool rotor_reaction_torque = false;

  /// [kg m^2] the body inertia matrix I of (3.7): [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]].
  [[nodiscard]] Eigen::Matrix3d InertiaMatrix() const;
  /// [1/(kg m^2)] its inverse, closed form (3.9).
  [[nodiscard]] Eigen::Matrix3d InverseInertiaMatrix() const;

  /// Checks every field (finite, sign, I positive definite, I_xz^2 < I_xx I_zz, triangle
  /// inequalities of I, 0 <= omega_min < omega_max). Throws std::invalid_argument whose message
  /// names the field, its value, the allowed range and the unit.
  void Validate() const;
};

/// Table 3.1 of the thesis (bare vehicle, m = 1.282 kg) with the documented speed limits.
[[nodiscard]] QuadrotorParams IrisTable31();

/// [kg] the package mass m_p of Table 3.1 (0.500 kg).
inline constexpr double kIrisPackageMassKg = 0.5;

}  // namespace arclmi::vehicle
