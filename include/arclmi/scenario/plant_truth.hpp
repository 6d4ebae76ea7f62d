#pragma once
/// @file
/// What the sensor models see of the plant: the sensors::TruthSample of a plant state.

#include <Eigen/Core>

#include "arclmi/sensors/sensor_models.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::scenario {

/// The plant's motion at t_s (position, velocity, attitude normalised, body rates) without its
/// specific force: what the estimation errors are measured against.
[[nodiscard]] sensors::TruthSample TruthMotion(double t_s, const vehicle::QuadrotorState& state);

/// TruthMotion() and the accelerometer's specific force of the plant's own forces in the air
/// v_wind_N [m/s] (vehicle::SpecificForceBody); `derived` = DeriveParams(params).
[[nodiscard]] sensors::TruthSample TruthOf(double t_s, const vehicle::QuadrotorState& state,
                                           const Eigen::Vector3d& v_wind_N,
                                           const vehicle::QuadrotorParams& params,
                                           const vehicle::QuadrotorDerivedParams& derived);

}  // namespace arclmi::scenario
