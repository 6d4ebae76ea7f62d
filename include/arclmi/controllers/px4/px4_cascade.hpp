#pragma once
/// @file
/// PX4's multicopter cascade as one law: hover-thrust estimator -> position controller ->
/// attitude controller -> rate controller -> normalised thrust and torques, mapped to newtons
/// and newton metres by PX4's control-allocation normalisation for this vehicle. The rotor
/// speeds come from the shared allocation (PX4's mixer with sequential desaturation), which the
/// caller applies to wrench(); it reports back what it realised (ReportAllocation), as PX4's
/// control_allocator_status does for the rate integrators. docs/baselines.md has the equations,
/// the sources and the parameters. Deterministic, no I/O, never throws on the flight path.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/control/filters.hpp"
#include "arclmi/control/vehicle_state.hpp"
#include "arclmi/controllers/px4/attitude_control.hpp"
#include "arclmi/controllers/px4/hover_thrust_estimator.hpp"
#include "arclmi/controllers/px4/params.hpp"
#include "arclmi/controllers/px4/position_control.hpp"
#include "arclmi/controllers/px4/rate_control.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::controllers::px4 {

/// PX4's control-allocation normalisation (ControlAllocationPseudoInverse::
/// normalizeControlAllocationMatrix) for a vehicle: with u_i = Omega_i^2 / Omega_max^2 in [0, 1]
/// the effectiveness B maps u to (T, tau); the columns of B^-1 are scaled so that a normalised
/// collective thrust of 1 is every rotor at full thrust, roll and pitch share one scale (the
/// larger, sqrt(|col|^2 / (n/2))) and yaw has its own (the largest entry). Physical = normalised
/// times these factors.
struct ActuatorNormalisation {
  double thrust_newton_per_norm = 0.0;                           ///< [N] T_max
  Eigen::Vector3d torque_nm_per_norm = Eigen::Vector3d::Zero();  ///< [N m] roll, pitch, yaw
};
/// Throws std::invalid_argument for an invalid model (QuadrotorParams::Validate).
[[nodiscard]] ActuatorNormalisation NormalisationFor(const vehicle::QuadrotorParams& model);

/// What one step of the cascade produced, for the command and the log.
struct Px4Output {
  double thrust_newton = 0.0;                             ///< [N] collective thrust setpoint
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();  ///< [N m] torque setpoint
  double thrust_norm = 0.0;                               ///< [norm] the same, normalised
  Eigen::Vector3d torque_norm = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_sp_NB = Eigen::Quaterniond::Identity();  ///< attitude setpoint
  Eigen::Vector3d rate_sp_B_radps = Eigen::Vector3d::Zero();    ///< body-rate setpoint
  Eigen::Vector3d vel_sp_N_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_int_N_mps2 = Eigen::Vector3d::Zero();  ///< velocity integrator
  Eigen::Vector3d rate_int = Eigen::Vector3d::Zero();        ///< [norm] rate integrators
  double hover_thrust = 0.0;        ///< [norm] in use by the position controller
  bool hover_thrust_valid = false;  ///< the estimator's estimate is valid (and in use)
  /// [kg] the mass the hover thrust in use implies: h T_max / g.
  double mass_estimate_kg = 0.0;
  bool tilt_limited = false;
  bool thrust_limited = false;
};

class Px4Cascade {
 public:
  Px4Cascade() = default;
  /// The cascade for `nominal_model` (its mass sets MPC_THR_HOVER when params.mpc_thr_hover
  /// <= 0; its geometry, k_t, b and Omega_max the normalisation). Throws std::invalid_argument
  /// for invalid params or model.
  Px4Cascade(const Px4Params& params, const vehicle::QuadrotorParams& nominal_model);

  /// One step of every loop over dt_s [s] (> 0) for the measured state and the setpoint.
  Px4Output Update(const control::VehicleState& state, const PositionSetpoint& sp, double dt_s);
  /// The torque [N m] the allocation realised of the last output's torque_B_Nm: the axes it
  /// fell short on stop the rate integrators, as PX4's saturation flags do.
  void ReportAllocation(const Eigen::Vector3d& realised_torque_B_Nm);

  [[nodiscard]] const Px4Params& params() const { return params_; }
  [[nodiscard]] const ActuatorNormalisation& normalisation() const { return norm_; }
  /// [norm] MPC_THR_HOVER as used (the estimator's start).
  [[nodiscard]] double hover_thrust_param() const { return hover_thrust_param_; }

 private:
  /// The filtered rates, their derivative and the velocity derivative of one step.
  struct FilteredSignals {
    Eigen::Vector3d w_B_radps;               ///< [rad/s] low-passed gyro
    Eigen::Vector3d angular_accel_B_radps2;  ///< [rad/s^2] low-passed rate derivative
    Eigen::Vector3d vel_dot_N_mps2;          ///< [m/s^2] low-passed velocity derivative
  };
  FilteredSignals FilterSignals(const control::VehicleState& state, double dt_s);
  void RunHoverThrustEstimator(const control::VehicleState& state, double dt_s);
  Px4Params params_;
  ActuatorNormalisation norm_;
  double g_ = 9.81;
  double hover_thrust_param_ = 0.5;
  PositionControl position_;
  AttitudeControl attitude_;
  RateControl rate_;
  HoverThrustEstimator hte_;
  double hte_elapsed_s_ = 0.0;
  control::SecondOrderLowPass<3> gyro_filter_;
  control::SecondOrderLowPass<3> dgyro_filter_;
  control::FirstOrderLowPass<Eigen::Vector3d> veld_filter_;
  Eigen::Vector3d w_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_prev_ = Eigen::Vector3d::Zero();
  bool has_previous_ = false;
  Eigen::Vector3d torque_cmd_B_Nm_ = Eigen::Vector3d::Zero();
  double last_thrust_up_norm_ = 0.0;
};

}  // namespace arclmi::controllers::px4
