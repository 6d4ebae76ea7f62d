// PX4's position controller (mc_pos_control): position P, velocity PID with acceleration
// feed-forward and anti-windup, thrust vector and attitude setpoint. docs/baselines.md.

#include "arclmi/controllers/px4/position_control.hpp"

#include <algorithm>
#include <cmath>

#include "arclmi/control/attitude_geometry.hpp"

namespace arclmi::controllers::px4 {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kTinyNorm = 1e-7;  // PX4's FLT_EPSILON tests on squared norms, in double

/// Vertical priority, keeping MPC_THR_XY_MARG (xy_margin) for the horizontal: the vertical
/// thrust within what leaves the margin of thr_max, then the horizontal within what remains.
/// True when either was cut.
bool PrioritiseVerticalThrust(double thr_max, double xy_margin, Eigen::Vector3d* thr_sp_ptr) {
  Eigen::Vector3d& thr_sp = *thr_sp_ptr;
  const Eigen::Vector2d thr_xy = thr_sp.head<2>();
  const double thr_xy_norm = thr_xy.norm();
  const double thr_max_sq = thr_max * thr_max;
  const double allocated_xy = std::min(thr_xy_norm, xy_margin);
  const double thr_z_max_sq = thr_max_sq - allocated_xy * allocated_xy;
  const double thr_z_before = thr_sp.z();
  thr_sp.z() = std::max(thr_sp.z(), -std::sqrt(std::max(thr_z_max_sq, 0.0)));
  const double thr_max_xy_sq = thr_max_sq - thr_sp.z() * thr_sp.z();
  const double thr_max_xy = thr_max_xy_sq > 0.0 ? std::sqrt(thr_max_xy_sq) : 0.0;
  bool limited = thr_sp.z() != thr_z_before;
  if (thr_xy_norm > thr_max_xy) {
    thr_sp.head<2>() = thr_xy / thr_xy_norm * thr_max_xy;
    limited = true;
  }
  return limited;
}

}  // namespace

Eigen::Quaterniond BodyZToAttitude(Eigen::Vector3d body_z, double yaw_rad) {
  if (body_z.squaredNorm() < kTinyNorm) body_z = Eigen::Vector3d::UnitZ();  // no direction: level
  body_z.normalize();
  const Eigen::Vector3d y_c(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
  Eigen::Vector3d body_x = y_c.cross(body_z);
  if (body_z.z() < 0.0) body_x = -body_x;  // keep the nose forward when upside down
  if (std::abs(body_z.z()) < 1e-6) body_x = Eigen::Vector3d::UnitZ();  // thrust horizontal
  body_x.normalize();
  const Eigen::Vector3d body_y = body_z.cross(body_x);
  Eigen::Matrix3d R;
  R.col(0) = body_x;
  R.col(1) = body_y;
  R.col(2) = body_z;
  return Eigen::Quaterniond(R);
}

Eigen::Vector2d ConstrainXY(const Eigen::Vector2d& v0, const Eigen::Vector2d& v1, double max) {
  const Eigen::Vector2d sum = v0 + v1;
  if (sum.norm() <= max) return sum;
  if (v0.norm() >= max) return v0.normalized() * max;  // v0 alone already exceeds the limit
  if ((v1 - v0).norm() < 0.001) return v0.normalized() * max;
  if (v0.norm() < 0.001) return v1.normalized() * max;
  // v0 + s u1 with |v0 + s u1| = max, s > 0: s = -m + sqrt(m^2 - c), m = u1.v0, c = |v0|^2 - max^2.
  const Eigen::Vector2d u1 = v1.normalized();
  const double m = u1.dot(v0);
  const double c = v0.squaredNorm() - max * max;
  const double s = -m + std::sqrt(m * m - c);
  return v0 + u1 * s;
}

PositionControl::PositionControl(const Px4Params& params, double hover_thrust, double g_mps2)
    : params_(params), g_(g_mps2), hover_thrust_(hover_thrust) {
  gain_pos_p_ << params.mpc_xy_p, params.mpc_xy_p, params.mpc_z_p;
  gain_vel_p_ << params.mpc_xy_vel_p_acc, params.mpc_xy_vel_p_acc, params.mpc_z_vel_p_acc;
  gain_vel_i_ << params.mpc_xy_vel_i_acc, params.mpc_xy_vel_i_acc, params.mpc_z_vel_i_acc;
  gain_vel_d_ << params.mpc_xy_vel_d_acc, params.mpc_xy_vel_d_acc, params.mpc_z_vel_d_acc;
  lim_tilt_rad_ = params.mpc_tiltmax_air_deg * kDegToRad;
  lim_thr_min_ =
      std::max(params.mpc_thr_min, 10e-4);  // a thrust vector long enough for a direction
}

void PositionControl::UpdateHoverThrust(double hover_thrust) {
  vel_int_.z() += (hover_thrust - hover_thrust_) * g_ / hover_thrust;
  hover_thrust_ = hover_thrust;
}

// Position P with velocity feed-forward; the position share of the horizontal velocity first,
// the feed-forward scaled down to MPC_XY_VEL_MAX; vertical clamped.
Eigen::Vector3d PositionControl::VelocitySetpoint(const Eigen::Vector3d& p,
                                                  const PositionSetpoint& sp) const {
  const Eigen::Vector3d vel_sp_position = (sp.p_d_N_m - p).cwiseProduct(gain_pos_p_);
  Eigen::Vector3d vel_sp = sp.v_d_N_mps + vel_sp_position;
  vel_sp.head<2>() =
      ConstrainXY(vel_sp_position.head<2>(), sp.v_d_N_mps.head<2>(), params_.mpc_xy_vel_max_mps);
  vel_sp.z() = std::clamp(vel_sp.z(), -params_.mpc_z_vel_max_up_mps, params_.mpc_z_vel_max_dn_mps);
  return vel_sp;
}

// Acceleration to thrust: the attitude from the horizontal demand against g, tilt limited; the
// collective thrust from the vertical demand with the hover thrust, projected on z_B.
Eigen::Vector3d PositionControl::ThrustSetpoint(const Eigen::Vector3d& acc_sp,
                                                bool* tilt_limited) const {
  const double g = g_;
  Eigen::Vector3d body_z = Eigen::Vector3d(-acc_sp.x(), -acc_sp.y(), g).normalized();
  *tilt_limited = control::LimitTilt(&body_z, Eigen::Vector3d::UnitZ(), lim_tilt_rad_);
  double collective = acc_sp.z() * (hover_thrust_ / g) - hover_thrust_;
  collective /= body_z.z();
  collective = std::min(collective, -lim_thr_min_);
  return body_z * collective;
}

// The velocity integrator with both anti-windups: the vertical stops integrating into a thrust
// limit; the horizontal (Rundqwist 1990) unwinds what the thrust limit took away.
void PositionControl::IntegrateVelocityError(Eigen::Vector3d vel_error,
                                             const Eigen::Vector3d& acc_sp,
                                             const Eigen::Vector3d& thr_sp_unlimited,
                                             const Eigen::Vector3d& thr_sp, double dt) {
  const double g = g_;
  if ((thr_sp_unlimited.z() >= -lim_thr_min_ && vel_error.z() >= 0.0) ||
      (thr_sp_unlimited.z() <= -params_.mpc_thr_max && vel_error.z() <= 0.0)) {
    vel_error.z() = 0.0;
  }
  const Eigen::Vector2d acc_sp_xy_limited = thr_sp.head<2>() * (g / hover_thrust_);
  const double arw_gain = 2.0 / gain_vel_p_.x();
  vel_error.head<2>() -= arw_gain * (acc_sp.head<2>() - acc_sp_xy_limited);
  if (vel_error.allFinite()) vel_int_ += vel_error.cwiseProduct(gain_vel_i_) * dt;
  vel_int_.z() = std::clamp(vel_int_.z(), -g, g);  // the vertical integral stays within g
}

PositionControlOutput PositionControl::Update(const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                              const Eigen::Vector3d& vel_dot,
                                              const PositionSetpoint& sp, double dt) {
  PositionControlOutput out;
  const Eigen::Vector3d vel_sp = VelocitySetpoint(p, sp);
  out.vel_sp_N_mps = vel_sp;

  // --- Velocity PID (derivative on the measured velocity) plus the acceleration feed-forward.
  const Eigen::Vector3d vel_error = vel_sp - v;
  const Eigen::Vector3d acc_sp = sp.a_d_N_mps2 + vel_error.cwiseProduct(gain_vel_p_) + vel_int_ -
                                 vel_dot.cwiseProduct(gain_vel_d_);
  out.acc_sp_N_mps2 = acc_sp;

  const Eigen::Vector3d thr_sp_unlimited = ThrustSetpoint(acc_sp, &out.tilt_limited);
  Eigen::Vector3d thr_sp = thr_sp_unlimited;
  out.thrust_limited =
      PrioritiseVerticalThrust(params_.mpc_thr_max, params_.mpc_thr_xy_marg, &thr_sp);
  IntegrateVelocityError(vel_error, acc_sp, thr_sp_unlimited, thr_sp, dt);

  out.thrust_sp_N = thr_sp;
  out.thrust_norm = thr_sp.norm();
  out.q_sp_NB = BodyZToAttitude(-thr_sp, sp.psi_d_rad);
  return out;
}

}  // namespace arclmi::controllers::px4
