#pragma once
// The plant's state as an ideal sensor set measures it (no specific force): what the ARC-LMI
// tests hand the controller.
#include "arclmi/controllers/flight_controller.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::controllers::arc_lmi::testing {

inline Measurement Measure(const vehicle::QuadrotorState& s, double t) {
  Measurement m;
  m.t_s = t;
  m.p_N_m = s.p_N;
  m.v_N_mps = s.v_N;
  const vehicle::EulerAngles e = vehicle::EulerFromQuaternion(s.q_NB);
  m.euler_rad << e.phi_rad, e.theta_rad, e.psi_rad;
  m.w_B_radps = s.w_B;
  m.omega_radps = s.omega_radps;
  return m;
}

}  // namespace arclmi::controllers::arc_lmi::testing
