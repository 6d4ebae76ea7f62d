// Open-loop plant throughput: hover commands, 1 ms RK4 steps (StepPlantRk4), wind held per step.
// Reported counters: plant steps per second and simulated seconds per wall second
// ("sim_s_per_wall_s", wall clock: UseRealTime). The last case adds the wind field (1 m/s constant
// wind + Dryden MIL-F-8785C turbulence, exact discretisation) sampled once per step.
#include <benchmark/benchmark.h>

#include "arclmi/env/wind_field.hpp"
#include "arclmi/sim/multi_rate_loop.hpp"
#include "arclmi/sim/plant_step.hpp"

namespace {

using arclmi::sim::PlantInput;
using arclmi::vehicle::QuadrotorState;

constexpr double kDt = 1e-3;              // [s] plant step
constexpr int kStepsPerIteration = 1000;  // one simulated second per iteration

void BM_PlantRk4Hover(benchmark::State& bench) {
  const auto p = arclmi::vehicle::IrisTable31();
  const QuadrotorState s0 = arclmi::vehicle::HoverState(Eigen::Vector3d(0, 0, -10), 0.0, p);
  const PlantInput in{s0.omega_radps, Eigen::Vector3d(1.0, -0.5, 0.0)};
  QuadrotorState s = s0;
  for (auto _ : bench) {
    for (int k = 0; k < kStepsPerIteration; ++k) {
      s = arclmi::sim::StepPlantRk4(s, k * kDt, kDt, in, p);
    }
    benchmark::DoNotOptimize(s);
  }
  const double steps = static_cast<double>(bench.iterations()) * kStepsPerIteration;
  bench.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  bench.counters["sim_s_per_wall_s"] = benchmark::Counter(steps * kDt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantRk4Hover)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same through the ZOH loop helper (controller at 250 Hz returning the hover command), to
// show the loop's own overhead.
void BM_PlantRk4HoverThroughLoop(benchmark::State& bench) {
  const auto p = arclmi::vehicle::IrisTable31();
  const QuadrotorState s0 = arclmi::vehicle::HoverState(Eigen::Vector3d(0, 0, -10), 0.0, p);
  const auto timing = arclmi::sim::LoopTiming::FromRates(kDt, 250.0);
  const Eigen::Vector3d wind(1.0, -0.5, 0.0);
  for (auto _ : bench) {
    const auto r = arclmi::sim::RunZeroOrderHoldLoop(
        s0, 0.0, kStepsPerIteration * kDt, timing,
        [&](double, const QuadrotorState&) { return s0.omega_radps; },
        [&](const QuadrotorState& x, double t, double dt, const Eigen::Vector4d& cmd) {
          return arclmi::sim::StepPlantRk4(x, t, dt, PlantInput{cmd, wind}, p);
        });
    benchmark::DoNotOptimize(r.state);
  }
  const double steps = static_cast<double>(bench.iterations()) * kStepsPerIteration;
  bench.counters["sim_s_per_wall_s"] = benchmark::Counter(steps * kDt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantRk4HoverThroughLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

// Open-loop plant with the wind field on: constant 1 m/s from the north-west plus Dryden
// turbulence (MIL-F-8785C, W20 = 7.7 m/s, exact mode, seed 42), sampled per step.
void BM_PlantRk4HoverWithDryden(benchmark::State& bench) {
  const auto p = arclmi::vehicle::IrisTable31();
  const QuadrotorState s0 = arclmi::vehicle::HoverState(Eigen::Vector3d(0, 0, -10), 0.0, p);
  arclmi::env::WindFieldOptions wind_options;
  wind_options.constant = {1.0, 315.0};
  arclmi::env::DrydenOptions dryden;
  dryden.w20_mps = 7.7;
  dryden.seed = 42;
  wind_options.turbulence = dryden;
  arclmi::env::WindField wind(wind_options);
  QuadrotorState s = s0;
  double t = 0.0;
  for (auto _ : bench) {
    for (int k = 0; k < kStepsPerIteration; ++k) {
      const auto air = wind.Step(t, s.p_N, s.v_N, kDt);
      s = arclmi::sim::StepPlantRk4(s, t, kDt, PlantInput{s0.omega_radps, air.v_wind_N}, p);
      t += kDt;
    }
    benchmark::DoNotOptimize(s);
    // Open loop the vehicle drifts and eventually tumbles; restart to keep the work comparable.
    s = s0;
  }
  const double steps = static_cast<double>(bench.iterations()) * kStepsPerIteration;
  bench.counters["sim_s_per_wall_s"] = benchmark::Counter(steps * kDt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantRk4HoverWithDryden)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
