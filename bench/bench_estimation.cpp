// The cost of the sensors and of the navigation filter per simulated second, at 1 kHz IMU, 5 Hz
// GPS, 50 Hz barometer, 75 Hz magnetometer (profile `rtk`; `gps` costs the same). The filter is
// fed readings recorded beforehand, so its benchmark times the estimator alone: the share it adds
// to the closed loop is this figure over bench_missions' microseconds per simulated second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "arclmi/estimation/navigation_filter.hpp"
#include "arclmi/sensors/sensor_models.hpp"
#include "arclmi/sensors/sensor_specs.hpp"

namespace {

using namespace arclmi;

constexpr double kG = 9.81;
constexpr double kDt = 1e-3;

// A gentle circle after a 5 s rest (the cost does not depend on the motion).
sensors::TruthSample Truth(double t) {
  sensors::TruthSample s;
  s.t_s = t;
  const double r = t > 0.0 ? 2.0 : 0.0, w = 0.5;
  s.p_N_m = Eigen::Vector3d(r * std::sin(w * t), r * (1.0 - std::cos(w * t)), -10.0);
  s.v_N_mps = Eigen::Vector3d(r * w * std::cos(w * t), r * w * std::sin(w * t), 0.0);
  const Eigen::Vector3d a(-r * w * w * std::sin(w * t), r * w * w * std::cos(w * t), 0.0);
  s.q_NB = Eigen::Quaterniond::Identity();
  s.f_B_mps2 = a - Eigen::Vector3d(0.0, 0.0, kG);
  return s;
}

std::vector<sensors::SensorReadings> Record(double t0, double t1) {
  sensors::SensorSuite suite(sensors::SensorProfile("rtk"), t0);
  std::vector<sensors::SensorReadings> out;
  for (long k = 0; t0 + k * kDt <= t1; ++k) {
    sensors::SensorReadings r;
    suite.Step(Truth(t0 + k * kDt), &r);
    out.push_back(r);
  }
  return out;
}

void BM_SensorSuite(benchmark::State& state) {
  sensors::SensorSuite suite(sensors::SensorProfile("rtk"), 0.0);
  std::vector<sensors::TruthSample> truth;
  for (int k = 0; k < 1000; ++k) truth.push_back(Truth(k * kDt));
  double t_offset = 0.0;
  for (auto _ : state) {  // one simulated second per iteration
    for (sensors::TruthSample s : truth) {
      s.t_s += t_offset;
      sensors::SensorReadings r;
      suite.Step(s, &r);
      benchmark::DoNotOptimize(r);
    }
    t_offset += 1.0;
  }
  state.counters["us_per_sim_s"] =
      benchmark::Counter(1e6 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_NavigationFilter(benchmark::State& state) {
  // 5 s of alignment, then 60 s of navigation per iteration (the navigation phase is timed).
  const std::vector<sensors::SensorReadings> readings = Record(-5.0, 60.0);
  const estimation::FilterConfig cfg = estimation::FilterConfigForSensors(
      sensors::SensorProfile("rtk"), kG, Eigen::Vector3d(0.0, 0.0, -10.0));
  const std::size_t n_align = 5000;
  for (auto _ : state) {
    state.PauseTiming();
    estimation::NavigationFilter f(cfg);
    for (std::size_t i = 0; i < n_align; ++i) f.Add(readings[i]);
    state.ResumeTiming();
    for (std::size_t i = n_align; i < readings.size(); ++i) f.Add(readings[i]);
    benchmark::DoNotOptimize(f.Output().p_N_m.x());
  }
  const double sim_s = 60.0 * static_cast<double>(state.iterations());
  state.counters["us_per_sim_s"] =
      benchmark::Counter(1e6 * sim_s, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_SensorSuite)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NavigationFilter)->Unit(benchmark::kMillisecond);

}  // namespace
