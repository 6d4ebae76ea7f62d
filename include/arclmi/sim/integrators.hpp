#pragma once
/// @file
/// Integration of pure derivative functions xdot = f(x, t) with Boost.Odeint, for Eigen
/// state vectors. The controller's commands are held over each step (zero-order hold) by
/// capturing them in f: call Rk4Step once per simulation step with the held input.
/// For the quadrotor use sim/plant_step.hpp (StepPlantRk4 renormalises the quaternion).
/// Note: with fixed-size Eigen states, GCC reports -Wmaybe-uninitialized inside Eigen for
/// IntegrateAdaptive (Odeint copies its not-yet-written work vectors): a false positive. Silence it
/// in the translation unit with `#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"` (and
/// "-Wuninitialized") placed before the first include, as src/sim/plant_step.cpp does.

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen_algebra.hpp>

namespace arclmi::sim {

/// One classical fourth-order Runge-Kutta step of size dt_s from (x, t_s).
/// `f(const State& x, State& dxdt, double t)` is the Odeint system signature.
template <class State, class System>
[[nodiscard]] State Rk4Step(System&& f, const State& x, double t_s, double dt_s) {
  using Stepper = boost::numeric::odeint::runge_kutta4<State, double, State, double,
                                                       boost::numeric::odeint::vector_space_algebra>;
  Stepper stepper;
  State out = x;
  stepper.do_step(f, out, t_s, dt_s);
  return out;
}

/// Integrates from t0 to t1 with the error-controlled Dormand-Prince 5(4) stepper (dense
/// output), for reference runs against which fixed-step results are checked.
template <class State, class System>
[[nodiscard]] State IntegrateAdaptive(System&& f, const State& x0, double t0_s, double t1_s,
                                      double abs_tol, double rel_tol, double initial_dt_s = 1e-4) {
  namespace ode = boost::numeric::odeint;
  using Stepper = ode::runge_kutta_dopri5<State, double, State, double, ode::vector_space_algebra>;
  State x = x0;
  ode::integrate_adaptive(ode::make_dense_output(abs_tol, rel_tol, Stepper()), f, x, t0_s, t1_s,
                          initial_dt_s);
  return x;
}

}  // namespace arclmi::sim
