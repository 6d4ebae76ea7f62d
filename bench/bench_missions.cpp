// Simulated seconds per wall second of the whole closed loop (plant RK4 at 1 ms, wind, ARC-LMI
// autopilot, guidance, metrics and the 100 Hz log) on the thesis missions. The iteration time
// is the simulation loop's own wall time (FlightMetrics::wall_time_s, timed by the runner's
// FlyMissionTimed): the LMI design done once in Autopilot::Build() is excluded. On a shared
// machine sim_s_per_cpu_s (thread CPU time) is the figure to compare. Target (issue 4): >= 2000
// on package-delivery at 1 ms.
#include <benchmark/benchmark.h>

#include "arclmi/runner/timed_flight.hpp"
#include "arclmi/scenario/missions.hpp"
#include "arclmi/sensors/sensor_specs.hpp"

namespace {

using arclmi::scenario::FlightConfig;

void Fly(benchmark::State& state, FlightConfig config) {
  config.controller_rate_hz = static_cast<double>(state.range(0));
  double sim_s = 0.0, wall_s = 0.0, cpu_s = 0.0;
  for (auto _ : state) {
    const arclmi::scenario::FlightResult f = arclmi::scenario::FlyMissionTimed(config);
    benchmark::DoNotOptimize(f.metrics.max_position_error_m);
    if (!f.metrics.completed) state.SkipWithError(f.metrics.reason.c_str());
    state.SetIterationTime(f.metrics.wall_time_s);
    sim_s += f.metrics.sim_time_s;
    wall_s += f.metrics.wall_time_s;
    cpu_s += f.metrics.cpu_time_s;
  }
  // A plain value (kIsRate would divide by CPU time, not by the loop's wall time).
  state.counters["sim_s_per_wall_s"] = wall_s > 0.0 ? sim_s / wall_s : 0.0;
  // The same per second of this thread's CPU time: what an unloaded core would give.
  state.counters["sim_s_per_cpu_s"] = cpu_s > 0.0 ? sim_s / cpu_s : 0.0;
}

void BM_PackageDelivery(benchmark::State& state) {
  Fly(state, arclmi::scenario::PackageDeliveryConfig());
}
void BM_BuildingInspection(benchmark::State& state) {
  Fly(state, arclmi::scenario::BuildingInspectionConfig());
}
// The same delivery flown on the sensors and the navigation filter (thesis Figure 3.4): the
// estimator's share of the closed loop is 1 - ideal / these (per CPU second). The 5 s alignment
// before t = 0 is in the loop's time.
void BM_PackageDeliveryRtk(benchmark::State& state) {
  FlightConfig c = arclmi::scenario::PackageDeliveryConfig();
  c.navigation.sensors = arclmi::sensors::SensorProfile("rtk");
  Fly(state, c);
}
void BM_PackageDeliveryGps(benchmark::State& state) {
  FlightConfig c = arclmi::scenario::PackageDeliveryConfig();
  c.navigation.sensors = arclmi::sensors::SensorProfile("gps");
  Fly(state, c);
}

// Argument: controller rate [Hz] over the 1 ms plant (1000 = controller every plant step).
BENCHMARK(BM_PackageDelivery)
    ->Arg(1000)
    ->Arg(500)
    ->Arg(250)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildingInspection)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PackageDeliveryRtk)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PackageDeliveryGps)->Arg(1000)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
