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

/// The same step as Rk4Step, written out: Odeint's runge_kutta4 operation for operation
/// (stage sums 1 x + (a_ij dt) k_j including its zero coefficients, weights (1/6) dt, (1/3) dt),
/// so the result is bit-identical, without Odeint's state and resizer machinery (what a 1 kHz
/// plant loop pays for). `f(const State& x, double t) -> State` returns the derivative. For
/// Eigen vector states (the sums are Eigen coefficient-wise expressions, as in Odeint's
/// vector_space_algebra).
template <class State, class Derivative>
[[nodiscard]] State Rk4StepUnrolled(Derivative&& f, const State& x, double t_s, double dt_s) {
  // Odeint's Butcher tableau of runge_kutta4, the coefficients formed as it forms them.
  constexpr double kHalf = 1.0 / 2.0, kSixth = 1.0 / 6.0, kThird = 1.0 / 3.0;
  const double a_half = kHalf * dt_s, a_zero = 0.0 * dt_s, a_one = 1.0 * dt_s;
  const State k1 = f(x, t_s);
  State x_tmp = 1.0 * x + a_half * k1;
  const State k2 = f(x_tmp, t_s + kHalf * dt_s);
  x_tmp = 1.0 * x + a_zero * k1 + a_half * k2;
  const State k3 = f(x_tmp, t_s + kHalf * dt_s);
  x_tmp = 1.0 * x + a_zero * k1 + a_zero * k2 + a_one * k3;
  const State k4 = f(x_tmp, t_s + 1.0 * dt_s);
  return 1.0 * x + (kSixth * dt_s) * k1 + (kThird * dt_s) * k2 + (kThird * dt_s) * k3 +
         (kSixth * dt_s) * k4;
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
