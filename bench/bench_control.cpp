// Cost of the ARC-LMI channel: one EvaluateArcChannel + AdvanceEstimates step, and the whole
// 25 s manipulator run of thesis Section 2.3 (LMI design + 25 000 steps of 1 ms RK4).
#include <benchmark/benchmark.h>

#include <cmath>

#include "arclmi/control/arc_channel.hpp"
#include "arclmi/scenario/manipulator.hpp"

namespace {

using namespace arclmi;

control::ArcChannelConfig ManipulatorChannel() {
  control::ArcChannelConfig c;
  c.K << -152.950, -20.167;
  c.P << 0.995650, 0.065738, 0.065738, 0.006549;
  c.alpha = 10.0;
  c.lambda_min_P = 0.002199;
  c.epsilon = 0.01;
  c.theta_min = Eigen::Vector2d(4.5, 0.9);
  c.theta_max = Eigen::Vector2d(5.5, 1.1);
  c.gamma = Eigen::Vector2d(500.0, 100.0);
  return c;
}

void BM_ChannelStep(benchmark::State& bench) {
  const control::ArcChannelConfig c = ManipulatorChannel();
  control::ArcChannelState s;
  s.theta_hat = Eigen::Vector2d(5.25, 0.95);
  control::ArcChannelInput in;
  in.phi_model = Eigen::Vector2d::Zero();
  in.phi_adapt = Eigen::Vector2d::Zero();
  in.delta = 1.0;
  double t = 0.0;
  for (auto _ : bench) {
    // Inputs change every call so nothing is hoisted out of the loop.
    t += 1e-3;
    in.z1 = 1e-3 * std::sin(t);
    in.z2 = 1e-2 * std::cos(t);
    in.phi_model << std::sin(t), -0.5;
    in.phi_adapt << std::sin(t + 0.1), -0.5;
    const control::ArcChannelOutput out = control::EvaluateArcChannel(c, s, in);
    s = control::AdvanceEstimates(c, s, out, 1e-3);
    benchmark::DoNotOptimize(s.theta_hat.data());
  }
}
BENCHMARK(BM_ChannelStep);

void BM_ManipulatorRun25s(benchmark::State& bench) {
  scenario::ManipulatorOptions o;
  for (auto _ : bench) {
    const scenario::ManipulatorResult r = scenario::RunManipulator(o);
    benchmark::DoNotOptimize(r.summary.max_error_norm);
  }
}
BENCHMARK(BM_ManipulatorRun25s)->Unit(benchmark::kMillisecond);

void BM_ManipulatorSimulateOnly25s(benchmark::State& bench) {
  scenario::ManipulatorOptions o;
  control::ArcChannelConfig c = ManipulatorChannel();
  c.lambda_min_P = 0.002198;
  for (auto _ : bench) {
    const scenario::ManipulatorResult r = scenario::SimulateManipulator(o, c);
    benchmark::DoNotOptimize(r.summary.max_error_norm);
  }
}
BENCHMARK(BM_ManipulatorSimulateOnly25s)->Unit(benchmark::kMillisecond);

}  // namespace
