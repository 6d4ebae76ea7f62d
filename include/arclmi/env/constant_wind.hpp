#pragma once
/// @file
/// The Horizontal Wind Model (wind-models.md §3.1): constant speed and the direction the wind comes
/// FROM.

#include <Eigen/Core>

namespace arclmi::env {

/// A constant, horizontal wind: no altitude dependence, no shear (like the Simulink block).
struct ConstantWind {
  double speed_mps = 0.0;  ///< [m/s] wind speed, >= 0
  double from_deg = 0.0;   ///< [deg] direction the wind comes FROM, clockwise from north
};

/// [m/s] air velocity in N: v_wind_N = [-W cos psi, -W sin psi, 0] (wind-models.md §3.1).
/// A wind from the north (psi = 0) blows south. Throws std::invalid_argument on a negative or
/// non-finite speed or a non-finite direction.
[[nodiscard]] Eigen::Vector3d ConstantWindN(const ConstantWind& wind);

}  // namespace arclmi::env
