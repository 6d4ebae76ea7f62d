#pragma once
/// @file
/// Unit conversions at the edge of the MIL-spec formulas, which are written in feet (wind-models.md
/// §0).

namespace arclmi::env {

inline constexpr double kMetersPerFoot = 0.3048;  ///< [m/ft], exact by definition
inline constexpr double kFeetPerMeter =
    3.280839895013123;  ///< [ft/m], 1/0.3048 as the blocks use it
inline constexpr double kMetersPerSecondPerKnot = 1852.0 / 3600.0;  ///< [m/s per kt], exact

/// [ft] from [m].
[[nodiscard]] constexpr double MetersToFeet(double m) { return m * kFeetPerMeter; }
/// [m] from [ft].
[[nodiscard]] constexpr double FeetToMeters(double ft) { return ft * kMetersPerFoot; }

}  // namespace arclmi::env
