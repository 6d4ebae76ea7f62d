// Open-loop plant throughput: hover commands, 1 ms RK4 steps (StepPlantRk4), wind held per step.
// Reported counters: plant steps per second and simulated seconds per wall second
// ("sim_s_per_wall_s", wall clock: UseRealTime). Dryden turbulence will be added here once the wind
// model exists.
#include <benchmark/benchmark.h>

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

}  // namespace
