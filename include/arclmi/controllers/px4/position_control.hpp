#pragma once
/// @file
/// PX4's multicopter position controller (mc_pos_control, PositionControl and ControlMath),
/// written from its published sources; equations in docs/baselines.md:
///   v_sp = v_ff + K_p (p_sp - p)            horizontal part limited (ConstrainXY), vertical
///   clamped a_sp = a_ff + (K_vp (v_sp - v) + i - K_vd dv/dt) g / h     (h: hover thrust [norm])
///   z_B,d = normalise(-a_x, -a_y, g), tilt-limited;  t = (a_z h / g - h) / z_B,d.z
///   thr_sp = z_B,d t  (<= -MPC_THR_MIN along z), vertical priority with MPC_THR_XY_MARG,
///   horizontal tracking anti-windup (gain 2 / K_vp), vertical anti-windup at the thrust limits.
/// NED; thrust vectors in normalised thrust ("norm": 1 = all rotors at full thrust). Pure state
/// machine, no I/O, never throws on the flight path.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/controllers/px4/params.hpp"
#include "arclmi/guidance/reference.hpp"

namespace arclmi::controllers::px4 {

/// The trajectory setpoint (PX4's trajectory_setpoint: position, velocity and acceleration
/// feed-forward, heading and its rate) is guidance's Reference.
using PositionSetpoint = guidance::Reference;

struct PositionControlOutput {
  Eigen::Vector3d vel_sp_N_mps = Eigen::Vector3d::Zero();       ///< [m/s] velocity setpoint
  Eigen::Vector3d acc_sp_N_mps2 = Eigen::Vector3d::Zero();      ///< [m/s^2] acceleration setpoint
  Eigen::Vector3d thrust_sp_N = Eigen::Vector3d::Zero();        ///< [norm] thrust vector in N
  Eigen::Quaterniond q_sp_NB = Eigen::Quaterniond::Identity();  ///< attitude setpoint
  double thrust_norm = 0.0;     ///< [norm] |thrust_sp_N|, the collective thrust setpoint
  bool thrust_limited = false;  ///< the vertical or horizontal thrust was limited this step
  bool tilt_limited = false;    ///< MPC_TILTMAX_AIR was active
};

/// ControlMath::bodyzToAttitude: the attitude whose z_B is body_z (normalised; zero -> level)
/// and whose x_B lies in the vertical plane of heading yaw_rad (x_B = y_C x z_B with
/// y_C = (-sin yaw, cos yaw, 0)); nose kept forward when upside down.
[[nodiscard]] Eigen::Quaterniond BodyZToAttitude(Eigen::Vector3d body_z, double yaw_rad);
/// ControlMath::constrainXY: v0 + v1 limited to magnitude max, v0 (the position error's
/// share) kept first and v1 (the feed-forward) scaled along its own direction.
[[nodiscard]] Eigen::Vector2d ConstrainXY(const Eigen::Vector2d& v0, const Eigen::Vector2d& v1,
                                          double max);

class PositionControl {
 public:
  PositionControl() = default;
  /// hover_thrust [norm]: MPC_THR_HOVER (the estimator updates it later); g_mps2: the gravity
  /// the controller assumes (PX4's CONSTANTS_ONE_G; here the nominal model's g).
  PositionControl(const Px4Params& params, double hover_thrust, double g_mps2);

  /// One step: position p, velocity v, velocity derivative vel_dot (filtered), the setpoint,
  /// the step dt_s [s] (integrators).
  PositionControlOutput Update(const Eigen::Vector3d& p_N_m, const Eigen::Vector3d& v_N_mps,
                               const Eigen::Vector3d& vel_dot_N_mps2, const PositionSetpoint& sp,
                               double dt_s);
  /// PositionControl::updateHoverThrust: the vertical integrator takes the change, so the
  /// thrust does not jump.
  void UpdateHoverThrust(double hover_thrust);
  [[nodiscard]] double hover_thrust() const { return hover_thrust_; }
  [[nodiscard]] const Eigen::Vector3d& velocity_integral() const { return vel_int_; }

 private:
  Eigen::Vector3d VelocitySetpoint(const Eigen::Vector3d& p_N_m, const PositionSetpoint& sp) const;
  Eigen::Vector3d ThrustSetpoint(const Eigen::Vector3d& acc_sp_N_mps2, bool* tilt_limited) const;
  void IntegrateVelocityError(Eigen::Vector3d vel_error_N_mps,
                              const Eigen::Vector3d& acc_sp_N_mps2,
                              const Eigen::Vector3d& thrust_sp_unlimited_N,
                              const Eigen::Vector3d& thrust_sp_N, double dt_s);

  Px4Params params_;
  double g_ = 9.81;
  Eigen::Vector3d gain_pos_p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gain_vel_p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gain_vel_i_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gain_vel_d_ = Eigen::Vector3d::Zero();
  double hover_thrust_ = 0.5;
  double lim_tilt_rad_ = 0.0;
  double lim_thr_min_ = 0.12;
  Eigen::Vector3d vel_int_ = Eigen::Vector3d::Zero();  ///< [m/s^2] velocity integral
};

}  // namespace arclmi::controllers::px4
