#pragma once
/// @file
/// The desired motion guidance hands to the autopilot at one controller step. One struct for
/// both sides: guidance (waypoints, the sinusoidal reference) produces it and the autopilot
/// consumes it as controllers::arc_lmi::Reference (an alias). It lives in guidance because guidance is the
/// lower layer (Eigen only, no controller in it): the autopilot depends on its reference
/// generator, not the other way round. NED; h_d = -p_d_N_m.z().

#include <Eigen/Core>

namespace arclmi::guidance {

/// The desired motion at one instant.
struct Reference {
  Eigen::Vector3d p_d_N_m = Eigen::Vector3d::Zero();     ///< [m] desired position in N (NED)
  Eigen::Vector3d v_d_N_mps = Eigen::Vector3d::Zero();   ///< [m/s] desired velocity in N
  Eigen::Vector3d a_d_N_mps2 = Eigen::Vector3d::Zero();  ///< [m/s^2] desired acceleration in N
  double psi_d_rad = 0.0;  ///< [rad] desired heading (unwrapped, continuous)
  /// [rad/s] its rate (the autopilot uses it only with its command filter off)
  double psi_dot_d_radps = 0.0;
  /// [rad/s^2] its acceleration (the autopilot uses it only with its command filter off)
  double psi_ddot_d_radps2 = 0.0;
};

}  // namespace arclmi::guidance
