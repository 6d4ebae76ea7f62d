// PX4's cascade in one step: estimator, position, attitude and rate loops, normalisation.
// docs/baselines.md.

#include "arclmi/controllers/px4/px4_cascade.hpp"

#include <algorithm>
#include <cmath>

#include "arclmi/vehicle/rotor_geometry.hpp"

namespace arclmi::controllers::px4 {

namespace {
constexpr double kSaturationEpsilon = 1e-7;  // [norm] PX4 tests unallocated torque > FLT_EPSILON
}  // namespace

ActuatorNormalisation NormalisationFor(const vehicle::QuadrotorParams& model) {
  model.Validate();
  // Effectiveness of u = Omega^2 / Omega_max^2: rows T, tau_phi, tau_theta, tau_psi.
  const double omega_max_sq = model.omega_max_radps * model.omega_max_radps;
  const Eigen::Matrix4d mix = (vehicle::MixingMatrix(model) * omega_max_sq).inverse();
  const double n = 4.0;
  const double rp_scale =
      std::sqrt(std::max(mix.col(1).squaredNorm(), mix.col(2).squaredNorm()) / (n / 2.0));
  const double yaw_scale = mix.col(3).maxCoeff();
  const double thrust_scale = mix.col(0).sum() / n;  // PX4: -sum of the z column (z = -T) / n
  ActuatorNormalisation a;
  a.thrust_newton_per_norm = 1.0 / thrust_scale;
  a.torque_nm_per_norm << 1.0 / rp_scale, 1.0 / rp_scale, 1.0 / yaw_scale;
  return a;
}

Px4Cascade::Px4Cascade(const Px4Params& params, const vehicle::QuadrotorParams& model)
    : params_(params), norm_(NormalisationFor(model)), g_(model.g_mps2) {
  params.Validate();
  // MPC_THR_HOVER: the nominal model's hover thrust unless given, within PX4's [0.1, 0.8].
  const double h = params.mpc_thr_hover > 0.0
                       ? params.mpc_thr_hover
                       : model.mass_kg * model.g_mps2 / norm_.thrust_newton_per_norm;
  hover_thrust_param_ = std::clamp(h, 0.1, 0.8);
  position_ = PositionControl(params, hover_thrust_param_, g_);
  attitude_ = AttitudeControl(params);
  rate_ = RateControl(params);
  hte_ = HoverThrustEstimator(params, hover_thrust_param_, g_);
  gyro_filter_ = control::SecondOrderLowPass<3>::ButterworthHz(params.imu_gyro_cutoff_hz);
  dgyro_filter_ = control::SecondOrderLowPass<3>::ButterworthHz(params.imu_dgyro_cutoff_hz);
  veld_filter_ = control::FirstOrderLowPass<Eigen::Vector3d>::FromCutoffHz(params.mpc_veld_lp_hz);
  veld_filter_.Reset(Eigen::Vector3d::Zero());  // BlockLowPass starts at 0
  last_thrust_up_norm_ = hover_thrust_param_;
}

void Px4Cascade::ReportAllocation(const Eigen::Vector3d& realised) {
  std::array<bool, 3> pos{}, neg{};
  for (int i = 0; i < 3; ++i) {
    // Unallocated torque in PX4's normalised units.
    const double unallocated = (torque_cmd_B_Nm_(i) - realised(i)) / norm_.torque_nm_per_norm(i);
    pos[static_cast<std::size_t>(i)] = unallocated > kSaturationEpsilon;
    neg[static_cast<std::size_t>(i)] = unallocated < -kSaturationEpsilon;
  }
  rate_.SetSaturation(pos, neg);
}

// Sensors: gyro low-pass for the P and I terms; the D term differentiates the raw rates and
// low-passes the derivative (vehicle_angular_velocity); the velocity derivative of the position
// controller (BlockDerivative: 0 on the first step, then low-passed differences).
Px4Cascade::FilteredSignals Px4Cascade::FilterSignals(const control::VehicleState& s, double dt) {
  const Eigen::Vector3d w_raw = s.w_B_radps;
  const Eigen::Vector3d angular_accel_raw =
      has_previous_ ? Eigen::Vector3d((w_raw - w_prev_) / dt) : Eigen::Vector3d::Zero();
  FilteredSignals f;
  f.vel_dot_N_mps2 = has_previous_ ? veld_filter_.Update((s.v_N_mps - v_prev_) / dt, dt)
                                   : veld_filter_.Update(Eigen::Vector3d::Zero(), dt);
  w_prev_ = w_raw;
  v_prev_ = s.v_N_mps;
  has_previous_ = true;
  f.w_B_radps = gyro_filter_.Update(w_raw, dt);
  f.angular_accel_B_radps2 = dgyro_filter_.Update(angular_accel_raw, dt);
  return f;
}

// Hover-thrust estimator at its own period, with the last vertical thrust setpoint.
void Px4Cascade::RunHoverThrustEstimator(const control::VehicleState& s, double dt) {
  hte_elapsed_s_ += dt;
  if (params_.mpc_use_hte && hte_elapsed_s_ >= params_.hte_period_s - 1e-12) {
    const double acc_up = -control::AccelerationNed(s, g_).z();
    const bool valid = hte_.Update(acc_up, last_thrust_up_norm_, s.v_N_mps.head<2>().norm(),
                                   s.v_N_mps.z(), hte_elapsed_s_);
    hte_elapsed_s_ = 0.0;
    if (valid) position_.UpdateHoverThrust(hte_.hover_thrust());
  }
}

Px4Output Px4Cascade::Update(const control::VehicleState& s, const PositionSetpoint& sp,
                             double dt) {
  Px4Output out;
  const FilteredSignals f = FilterSignals(s, dt);
  const Eigen::Vector3d& w = f.w_B_radps;
  const Eigen::Vector3d& angular_accel = f.angular_accel_B_radps2;
  const Eigen::Vector3d& vel_dot = f.vel_dot_N_mps2;
  RunHoverThrustEstimator(s, dt);

  // --- Position and velocity loops -> thrust vector and attitude setpoint.
  const PositionControlOutput pc = position_.Update(s.p_N_m, s.v_N_mps, vel_dot, sp, dt);
  last_thrust_up_norm_ = -pc.thrust_sp_N.z();
  // --- Attitude loop -> body-rate setpoint; rate loop -> normalised torque.
  const Eigen::Vector3d rate_sp = attitude_.Update(s.q_NB, pc.q_sp_NB, sp.psi_dot_d_radps);
  const Eigen::Vector3d torque_norm = rate_.Update(w, rate_sp, angular_accel, dt);

  out.thrust_norm = pc.thrust_norm;
  out.torque_norm = torque_norm;
  out.thrust_newton = pc.thrust_norm * norm_.thrust_newton_per_norm;
  out.torque_B_Nm = torque_norm.cwiseProduct(norm_.torque_nm_per_norm);
  out.q_sp_NB = pc.q_sp_NB;
  out.rate_sp_B_radps = rate_sp;
  out.vel_sp_N_mps = pc.vel_sp_N_mps;
  out.vel_int_N_mps2 = position_.velocity_integral();
  out.rate_int = rate_.integral();
  out.hover_thrust = position_.hover_thrust();
  out.hover_thrust_valid = params_.mpc_use_hte && hte_.valid();
  out.mass_estimate_kg = out.hover_thrust * norm_.thrust_newton_per_norm / g_;
  out.tilt_limited = pc.tilt_limited;
  out.thrust_limited = pc.thrust_limited;
  torque_cmd_B_Nm_ = out.torque_B_Nm;
  return out;
}

}  // namespace arclmi::controllers::px4
