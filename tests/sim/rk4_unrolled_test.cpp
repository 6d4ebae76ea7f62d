// Rk4StepUnrolled is meant to be Odeint's runge_kutta4 written out: the same result bit for
// bit (the mission logs must not change). Checked against Rk4Step (Odeint) on the quadrotor and
// on a stiff-ish nonlinear system, and the plant step against the same step composed from the
// un-clamped derivative through Odeint.
#pragma GCC diagnostic ignored "-Wuninitialized"  // Odeint + fixed-size Eigen: see plant_step.cpp
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "arclmi/sim/integrators.hpp"
#include "arclmi/sim/plant_step.hpp"

namespace arclmi::sim {
namespace {

using Eigen::Vector3d;
using Eigen::Vector4d;
using vehicle::QuadrotorStateVector;

// Exact equality, element by element: the point is bit-identity, not closeness.
void ExpectBitIdentical(const QuadrotorStateVector& a, const QuadrotorStateVector& b) {
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a(i), b(i)) << "element " << i;
}

TEST(Rk4StepUnrolled, EqualsOdeintRk4BitForBitOnANonlinearSystem) {
  using V = Eigen::Matrix<double, 5, 1>;
  // Nonlinear, time-dependent, with terms of very different scale.
  auto deriv = [](const V& x, double t) {
    V d;
    d << x(1), -std::sin(x(0)) - 0.3 * x(1) + std::cos(3.0 * t), x(3) * x(4) - 1e3 * x(2),
        -x(2) * x(4), std::exp(-x(0) * x(0)) - x(4);
    return d;
  };
  auto odeint_f = [&](const V& x, V& dxdt, double t) { dxdt = deriv(x, t); };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    V x;
    for (int i = 0; i < 5; ++i) x(i) = u(rng);
    const double t = 0.01 * trial, dt = 1e-3 * (1.0 + 0.01 * trial);
    const V a = Rk4Step(odeint_f, x, t, dt);
    const V b = Rk4StepUnrolled(deriv, x, t, dt);
    for (int i = 0; i < 5; ++i) ASSERT_EQ(a(i), b(i)) << "trial " << trial << " element " << i;
  }
}

TEST(Rk4StepUnrolled, PlantStepEqualsOdeintOnTheUnclampedDerivative) {
  // The plant step clamps the command once and integrates with Rk4StepUnrolled; here the same
  // step through Odeint with the derivative that clamps at each evaluation.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto frame : {vehicle::DragFrame::kInertial, vehicle::DragFrame::kBody}) {
    vehicle::QuadrotorParams p = vehicle::IrisTable31();
    p.drag_frame = frame;
    const vehicle::QuadrotorDerivedParams d = vehicle::DeriveParams(p);
    for (int trial = 0; trial < 100; ++trial) {
      vehicle::QuadrotorState s = vehicle::HoverState(Vector3d(u(rng), u(rng), -10.0), u(rng), p);
      s.q_NB = vehicle::QuaternionFromEuler({0.5 * u(rng), 0.5 * u(rng), 3.0 * u(rng)});
      s.v_N = 3.0 * Vector3d(u(rng), u(rng), u(rng));
      s.w_B = 2.0 * Vector3d(u(rng), u(rng), u(rng));
      // Commands inside and beyond both rotor limits.
      PlantInput in{Vector4d(p.omega_max_radps * (1.0 + 0.3 * u(rng)), 300.0 + 200.0 * u(rng),
                             p.omega_min_radps * (1.0 + u(rng)), 450.0 + 50.0 * u(rng)),
                    Vector3d(2.0 * u(rng), u(rng), 0.5 * u(rng))};
      const double t = 0.1 * trial, dt = 1e-3;
      auto f = [&](const QuadrotorStateVector& x, QuadrotorStateVector& dxdt, double tt) {
        dxdt = vehicle::QuadrotorDerivative(tt, x, in.omega_cmd_radps, in.v_wind_N, p);
      };
      QuadrotorStateVector ref = Rk4Step(f, vehicle::PackState(s), t, dt);
      // StepPlantRk4's finish: renormalised quaternion, rotor speeds >= 0.
      vehicle::QuadrotorState expected = vehicle::UnpackState(ref);
      expected.q_NB.normalize();
      expected.omega_radps = expected.omega_radps.cwiseMax(0.0);
      ExpectBitIdentical(vehicle::PackState(StepPlantRk4(s, t, dt, in, p, d)),
                         vehicle::PackState(expected));
      ExpectBitIdentical(vehicle::PackState(StepPlantRk4(s, t, dt, in, p)),
                         vehicle::PackState(expected));
    }
  }
}

}  // namespace
}  // namespace arclmi::sim
