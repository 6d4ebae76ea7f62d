#pragma once
/// @file
/// Fixed-step integration of the quadrotor plant: one classical RK4 step (Rk4Step over
/// Boost.Odeint) with the rotor commands and the air velocity held over the step (zero-order
/// hold), then the attitude quaternion renormalised.

#include <Eigen/Core>

#include "arclmi/vehicle/quadrotor_model.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::sim {

/// What the plant sees during one step; held constant over it. Note: Eigen vectors are not
/// zeroed by `{}`: write PlantInput{cmd, Eigen::Vector3d::Zero()}, not PlantInput{cmd, {}}.
struct PlantInput {
  Eigen::Vector4d omega_cmd_radps = Eigen::Vector4d::Zero();  ///< [rad/s] commanded rotor speeds
  Eigen::Vector3d v_wind_N =
      Eigen::Vector3d::Zero();  ///< [m/s] air velocity in N, sampled per step
};

/// Advances the plant from (state, t_s) by dt_s [s] with one RK4 step of QuadrotorDerivative,
/// then renormalises q_NB. The derivative clamps the commands to [omega_min, omega_max]; to log
/// saturation, call vehicle::ClampRotorCommand(input.omega_cmd_radps, params) on the same input. Rotor speeds are kept >= 0. Never throws (dt_s must be > 0 and
/// finite; checked by the caller, e.g. LoopTiming::Validate).
[[nodiscard]] vehicle::QuadrotorState StepPlantRk4(const vehicle::QuadrotorState& state, double t_s,
                                                   double dt_s, const PlantInput& input,
                                                   const vehicle::QuadrotorParams& params);
/// The same with the parameter constants precomputed (`derived` = vehicle::DeriveParams(params),
/// computed once per parameter set, e.g. again at a payload release): saves their computation at
/// every step. Bit-identical to the form above.
[[nodiscard]] vehicle::QuadrotorState StepPlantRk4(const vehicle::QuadrotorState& state, double t_s,
                                                   double dt_s, const PlantInput& input,
                                                   const vehicle::QuadrotorParams& params,
                                                   const vehicle::QuadrotorDerivedParams& derived);

/// Reference integration from t0_s to t1_s with the adaptive Dormand-Prince 5(4) stepper, input
/// held constant; for accuracy checks of the fixed-step plant. Quaternion renormalised at the end.
[[nodiscard]] vehicle::QuadrotorState IntegratePlantAdaptive(
    const vehicle::QuadrotorState& state, double t0_s, double t1_s, const PlantInput& input,
    const vehicle::QuadrotorParams& params, double abs_tol = 1e-10, double rel_tol = 1e-10);

}  // namespace arclmi::sim
