// The fixed-step plant integration: fourth-order convergence against the adaptive reference,
// quaternion renormalisation, hover kept over a long run.
#pragma GCC diagnostic ignored "-Wuninitialized"  // Odeint + fixed-size Eigen: see plant_step.cpp
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "arclmi/sim/plant_step.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace arclmi::sim {
namespace {

using Eigen::Vector3d;
using Eigen::Vector4d;
using vehicle::QuadrotorParams;
using vehicle::QuadrotorState;

QuadrotorState Tumbling(const QuadrotorParams& p) {
  QuadrotorState s = vehicle::HoverState(Vector3d(0, 0, -10), 0.2, p);
  s.q_NB = vehicle::QuaternionFromEuler({0.3, -0.4, 0.2});
  s.v_N = Vector3d(2.0, -1.0, 0.5);
  s.w_B = Vector3d(1.5, -2.0, 0.8);
  return s;
}

double StateError(const QuadrotorState& a, const QuadrotorState& b) {
  return (vehicle::PackState(a) - vehicle::PackState(b)).cwiseAbs().maxCoeff();
}

QuadrotorState RunSteps(QuadrotorState s, double duration_s, double dt_s, const PlantInput& in,
                        const QuadrotorParams& p) {
  const int n = static_cast<int>(std::lround(duration_s / dt_s));
  for (int k = 0; k < n; ++k) s = StepPlantRk4(s, k * dt_s, dt_s, in, p);
  return s;
}

TEST(StepPlantRk4, ConvergesAtFourthOrder) {
  const QuadrotorParams p = vehicle::IrisTable31();
  const QuadrotorState s0 = Tumbling(p);
  PlantInput in;
  in.omega_cmd_radps = Vector4d(480, 400, 450, 420);
  in.v_wind_N = Vector3d(3.0, 1.0, -0.5);
  const QuadrotorState ref = IntegratePlantAdaptive(s0, 0.0, 0.4, in, p, 1e-13, 1e-13);
  const double e4 = StateError(RunSteps(s0, 0.4, 4e-3, in, p), ref);
  const double e2 = StateError(RunSteps(s0, 0.4, 2e-3, in, p), ref);
  const double e1 = StateError(RunSteps(s0, 0.4, 1e-3, in, p), ref);
  // Renormalising the quaternion is an O(dt^5) projection and keeps the order.
  EXPECT_GT(e4 / e2, 12.0) << e4 << " " << e2;
  EXPECT_LT(e4 / e2, 20.0) << e4 << " " << e2;
  EXPECT_GT(e2 / e1, 12.0) << e2 << " " << e1;
  EXPECT_LT(e2 / e1, 20.0) << e2 << " " << e1;
  EXPECT_LT(e1, 1e-6);  // [state units] the 1 ms step of the mission runs is accurate
}

TEST(StepPlantRk4, RenormalisesTheQuaternion) {
  const QuadrotorParams p = vehicle::IrisTable31();
  QuadrotorState s = Tumbling(p);
  s.q_NB.coeffs() *= 1.1;  // a drifted norm
  const QuadrotorState e =
      StepPlantRk4(s, 0.0, 1e-3, PlantInput{s.omega_radps, Vector3d::Zero()}, p);
  EXPECT_NEAR(e.q_NB.norm(), 1.0, 1e-15);
  const QuadrotorState f = RunSteps(Tumbling(p), 2.0, 1e-3, PlantInput{}, p);
  EXPECT_NEAR(f.q_NB.norm(), 1.0, 1e-15);
}

TEST(StepPlantRk4, HoverStaysPutForAMinute) {
  const QuadrotorParams p = vehicle::IrisTable31();
  const QuadrotorState s = vehicle::HoverState(Vector3d(5, -3, -10), 1.0, p);
  const QuadrotorState e = RunSteps(s, 60.0, 1e-3, PlantInput{s.omega_radps, Vector3d::Zero()}, p);
  EXPECT_LT((e.p_N - s.p_N).norm(), 1e-6);
  EXPECT_LT(e.w_B.norm(), 1e-9);
}

TEST(StepPlantRk4, RotorSpeedsStayNonNegative) {
  const QuadrotorParams p = vehicle::IrisTable31();
  QuadrotorState s;
  s.omega_radps = Vector4d(0.0, 1e-3, 5.0, 0.0);
  // A step far longer than 1/k_m makes RK4 overshoot below zero; the wrapper clips.
  const QuadrotorState e = StepPlantRk4(s, 0.0, 0.2, PlantInput{}, p);
  EXPECT_GE(e.omega_radps.minCoeff(), 0.0);
}

}  // namespace
}  // namespace arclmi::sim
