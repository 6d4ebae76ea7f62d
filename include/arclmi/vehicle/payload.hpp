#pragma once
/// @file
/// A payload carried from the start and released at a time or by a mission event (thesis
/// Section 3.3.1, Table 3.2), with the semantics of errata 23: the base parameters (Table 3.1)
/// describe the inertias and drag of the vehicle WITH the package on board and the mass of the
/// vehicle WITHOUT it. So
///   attached: m = m_base + m_p, inertias and drag as in the base parameters;
///   released: m = m_base, I_xx, I_yy, I_zz, I_xz, k_s, k_u multiplied by the release factors
///             (Table 3.2: 0.95, 0.95, 0.90, 0.90, 0.90, 0.90).
/// A payload that is never released (building inspection, 0.25 kg) only adds its mass.

#include <limits>

#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::vehicle {

/// Multipliers applied to the base parameters when the payload is released (Table 3.2).
struct PayloadReleaseFactors {
  double ixx = 0.95;  ///< [-] I_xx after / I_xx base
  double iyy = 0.95;  ///< [-] I_yy after / I_yy base
  double izz = 0.90;  ///< [-] I_zz after / I_zz base
  double ixz = 0.90;  ///< [-] I_xz after / I_xz base
  double k_s = 0.90;  ///< [-] k_s after / k_s base
  double k_u = 0.90;  ///< [-] k_u after / k_u base
};

struct Payload {
  double mass_kg = kIrisPackageMassKg;  ///< [kg] m_p, >= 0
  /// [s] release time; +infinity = released only by an explicit event (or never).
  double release_time_s = std::numeric_limits<double>::infinity();
  PayloadReleaseFactors factors;  ///< Table 3.2

  /// Throws std::invalid_argument naming field, value, range and unit (mass >= 0, factors in
  /// (0, 2], release time not NaN).
  void Validate() const;
};

/// Plant parameters with the payload on board (errata 23): mass m + m_p, the rest unchanged.
[[nodiscard]] QuadrotorParams ParamsWithPayload(const QuadrotorParams& base,
                                                const Payload& payload);

/// Plant parameters after the release (Table 3.2): base mass, inertias and drag times the
/// factors. This is what a mission event "payload released" switches the plant to.
[[nodiscard]] QuadrotorParams ParamsAfterRelease(const QuadrotorParams& base,
                                                 const Payload& payload);

/// The parameters in force at time t_s: attached before payload.release_time_s, released from
/// it on (t_s >= release_time_s), or released at any time once `released_by_event` is true.
[[nodiscard]] QuadrotorParams ParamsAtTime(const QuadrotorParams& base, const Payload& payload,
                                           double t_s, bool released_by_event = false);

}  // namespace arclmi::vehicle
