// Boost.Odeint's dense-output stepper copies fixed-size Eigen states before writing them, which
// GCC reports as -Wuninitialized inside Eigen's headers (a false positive: every element is
// assigned before use). The pragma must precede the includes because the warning is located in
// Eigen's code.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "arclmi/sim/plant_step.hpp"

#include "arclmi/sim/integrators.hpp"

namespace arclmi::sim {

using vehicle::QuadrotorParams;
using vehicle::QuadrotorState;
using vehicle::QuadrotorStateVector;

namespace {

/// Renormalises the quaternion (fixed-step integration lets its norm drift by O(dt^5) per
/// step) and keeps rotor speeds non-negative.
QuadrotorState Finish(const QuadrotorStateVector& x) {
  QuadrotorState s = vehicle::UnpackState(x);
  s.q_NB.normalize();
  s.omega_radps = s.omega_radps.cwiseMax(0.0);
  return s;
}

}  // namespace

QuadrotorState StepPlantRk4(const QuadrotorState& state, double t_s, double dt_s,
                            const PlantInput& input, const QuadrotorParams& params) {
  // The parameter constants once per step, not at each of the four evaluations.
  return StepPlantRk4(state, t_s, dt_s, input, params, vehicle::DeriveParams(params));
}

QuadrotorState StepPlantRk4(const QuadrotorState& state, double t_s, double dt_s,
                            const PlantInput& input, const QuadrotorParams& params,
                            const vehicle::QuadrotorDerivedParams& derived) {
  // The command is held over the step: clamp it once, not at each of the four evaluations.
  const Eigen::Vector4d omega_cmd =
      vehicle::ClampRotorCommand(input.omega_cmd_radps, params).omega_radps;
  auto f = [&](const QuadrotorStateVector& x, double /*t*/) {
    return vehicle::QuadrotorDerivativeClampedCommand(x, omega_cmd, input.v_wind_N, params,
                                                      derived);
  };
  // Rk4Step's arithmetic without Odeint's machinery (bit-identical, integrators.hpp).
  return Finish(Rk4StepUnrolled(f, vehicle::PackState(state), t_s, dt_s));
}

QuadrotorState IntegratePlantAdaptive(const QuadrotorState& state, double t0_s, double t1_s,
                                      const PlantInput& input, const QuadrotorParams& params,
                                      double abs_tol, double rel_tol) {
  const vehicle::QuadrotorDerivedParams derived = vehicle::DeriveParams(params);
  auto f = [&](const QuadrotorStateVector& x, QuadrotorStateVector& dxdt, double t) {
    dxdt = vehicle::QuadrotorDerivative(t, x, input.omega_cmd_radps, input.v_wind_N, params,
                                        derived);
  };
  return Finish(IntegrateAdaptive(f, vehicle::PackState(state), t0_s, t1_s, abs_tol, rel_tol));
}

}  // namespace arclmi::sim
