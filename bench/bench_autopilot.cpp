// Cost of one Autopilot::Update() (all six channels, angle inversion, command filter, mixing)
// and, for comparison, of Build() (four LMI syntheses). Run: build-*/bench/bench_autopilot.
#include <benchmark/benchmark.h>

#include <cmath>

#include "arclmi/controllers/arc_lmi/autopilot.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace {

using arclmi::controllers::arc_lmi::Autopilot;
using arclmi::controllers::arc_lmi::ControllerType;

// A flight-like sequence: the measurement moves every step so that no branch is constant.
void BM_AutopilotUpdate(benchmark::State& state) {
  const auto type = static_cast<ControllerType>(state.range(0));
  const arclmi::vehicle::QuadrotorParams model = arclmi::vehicle::IrisTable31();
  Autopilot ap =
      Autopilot::Build(arclmi::controllers::arc_lmi::DefaultAutopilotConfig(type), model);
  arclmi::controllers::arc_lmi::Measurement m;
  m.p_N_m = {0.0, 0.0, -10.0};
  m.omega_radps = arclmi::vehicle::HoverRotorSpeeds(model);
  arclmi::controllers::arc_lmi::Reference r;
  r.p_d_N_m = {0.5, -0.3, -10.2};
  double t = 0.0;
  constexpr double kDt = 1e-3;
  for (auto _ : state) {
    t += kDt;
    const double s = std::sin(t), c = std::cos(t);
    m.t_s = t;
    m.v_N_mps = {0.2 * s, 0.1 * c, -0.05 * s};
    m.euler_rad = {0.02 * s, -0.03 * c, 0.1 * s};
    m.w_B_radps = {0.1 * c, 0.05 * s, -0.02 * c};
    const auto& cmd = ap.Update(m, r, kDt);  // written in place (Autopilot::last_output())
    benchmark::DoNotOptimize(cmd.omega_cmd_radps.data());
  }
  state.SetLabel(arclmi::controllers::arc_lmi::ToString(type));
}
BENCHMARK(BM_AutopilotUpdate)->DenseRange(0, 2);

void BM_AutopilotBuild(benchmark::State& state) {
  const arclmi::vehicle::QuadrotorParams model = arclmi::vehicle::IrisTable31();
  for (auto _ : state) {
    Autopilot ap = Autopilot::Build(arclmi::controllers::arc_lmi::DefaultAutopilotConfig(), model);
    benchmark::DoNotOptimize(&ap);
  }
}
BENCHMARK(BM_AutopilotBuild)->Unit(benchmark::kMillisecond);

}  // namespace
