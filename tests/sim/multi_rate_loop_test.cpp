// The zero-order-hold multi-rate loop: call schedule, held commands, the exact discrete-time
// closed loop it implies, timing validation, and a hovering quadrotor driven through it.
#include "arclmi/sim/multi_rate_loop.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "arclmi/sim/plant_step.hpp"

namespace arclmi::sim {
namespace {

TEST(LoopTiming, FromRatesNeedsAnIntegerRatio) {
  const LoopTiming t = LoopTiming::FromRates(1e-3, 250.0);
  EXPECT_EQ(t.plant_steps_per_control, 4);
  EXPECT_DOUBLE_EQ(t.ControlPeriodS(), 4e-3);
  EXPECT_EQ(LoopTiming::FromRates(1e-3, 1000.0).plant_steps_per_control, 1);
  try {
    (void)LoopTiming::FromRates(1e-3, 300.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("controller_rate_hz = 300"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[Hz]"), std::string::npos);
  }
  EXPECT_THROW((void)LoopTiming::FromRates(1e-3, 2000.0), std::invalid_argument);  // N < 1
  EXPECT_THROW((void)LoopTiming::FromRates(0.0, 100.0), std::invalid_argument);
  EXPECT_THROW((LoopTiming{1e-3, 0}.Validate()), std::invalid_argument);
}

TEST(ZeroOrderHoldLoop, CallsTheControllerEveryNStepsAndHoldsItsCommand) {
  const LoopTiming timing{1e-3, 5};
  std::vector<double> controller_times;
  std::vector<int> command_per_step;
  int calls = 0;
  const auto result = RunZeroOrderHoldLoop(
      0.0, 0.0, 0.1, timing,
      [&](double t, const double&) {
        controller_times.push_back(t);
        return ++calls;  // a new command value per call
      },
      [&](const double& x, double, double dt, const int& cmd) {
        command_per_step.push_back(cmd);
        return x + dt;
      },
      [](double, const double&, const int&) {});
  EXPECT_EQ(result.plant_steps, 100);
  EXPECT_EQ(result.controller_calls, 20);
  EXPECT_DOUBLE_EQ(result.t_s, 0.1);
  EXPECT_NEAR(result.state, 0.1, 1e-15);
  ASSERT_EQ(controller_times.size(), 20u);
  for (std::size_t j = 0; j < controller_times.size(); ++j) {
    EXPECT_DOUBLE_EQ(controller_times[j], static_cast<double>(j) * 5 * 1e-3);  // no drift
  }
  ASSERT_EQ(command_per_step.size(), 100u);
  for (std::size_t k = 0; k < command_per_step.size(); ++k) {
    EXPECT_EQ(command_per_step[k], static_cast<int>(k / 5) + 1) << k;
  }
}

TEST(ZeroOrderHoldLoop, ReproducesTheExactSampledDataClosedLoop) {
  // xdot = u with u = -k x held for N dt: x_{j+1} = (1 - k N dt) x_j exactly.
  const double k = 20.0;
  const LoopTiming timing = LoopTiming::FromRates(1e-3, 100.0);  // N = 10
  const auto r = RunZeroOrderHoldLoop(
      1.0, 0.0, 1.0, timing, [&](double, const double& x) { return -k * x; },
      [](const double& x, double, double dt, const double& u) { return x + dt * u; });
  EXPECT_NEAR(r.state, std::pow(1.0 - k * 10 * 1e-3, 100), 1e-14);
  // A continuous controller would give exp(-20) ~ 2e-9: the hold is visible.
  EXPECT_GT(r.state, 1e-10);
}

TEST(ZeroOrderHoldLoop, ObserverCanStopTheRun) {
  const auto r = RunZeroOrderHoldLoop(
      0, 0.0, 10.0, LoopTiming{0.01, 1}, [](double, const int&) { return 1; },
      [](const int& x, double, double, const int& u) { return x + u; },
      [](double t, const int&, const int&) { return t < 0.5 - 1e-12; });
  EXPECT_TRUE(r.stopped_by_observer);
  EXPECT_EQ(r.plant_steps, 50);
  EXPECT_EQ(r.state, 50);
  EXPECT_THROW((void)RunZeroOrderHoldLoop(
                   0, 1.0, 0.5, LoopTiming{}, [](double, const int&) { return 0; },
                   [](const int& x, double, double, const int&) { return x; }),
               std::invalid_argument);
}

TEST(ZeroOrderHoldLoop, DrivesThePlantWithWindSampledPerStep) {
  const vehicle::QuadrotorParams p = vehicle::IrisTable31();
  const vehicle::QuadrotorState s0 = vehicle::HoverState(Eigen::Vector3d(0, 0, -10), 0.0, p);
  int wind_samples = 0;
  // Hover commands at 250 Hz; drag in a steady 2 m/s wind from the south pushes it north.
  const auto r = RunZeroOrderHoldLoop(
      s0, 0.0, 2.0, LoopTiming::FromRates(1e-3, 250.0),
      [&](double, const vehicle::QuadrotorState&) { return s0.omega_radps; },
      [&](const vehicle::QuadrotorState& x, double t, double dt, const Eigen::Vector4d& cmd) {
        ++wind_samples;
        return StepPlantRk4(x, t, dt, PlantInput{cmd, Eigen::Vector3d(2.0, 0.0, 0.0)}, p);
      });
  EXPECT_EQ(wind_samples, 2000);
  EXPECT_EQ(r.controller_calls, 500);
  // Drag pushes it downwind (north), starting at k_s v^2 / m = 0.78 m/s^2.
  EXPECT_GT(r.state.p_N.x(), 0.5);
  EXPECT_LT(r.state.p_N.x(), 0.5 * 0.78 * 4.0);
}

TEST(ZeroOrderHoldLoop, ExactEndShortensTheLastStepToEndAtT1) {
  // 0.0105 s in steps of 1 ms: 11 steps, the last 0.5 ms; the nearest-step end takes 10 or 11
  // whole steps and never a short one.
  std::vector<double> steps;
  const LoopTiming exact{1e-3, 1, LoopEnd::kExactEnd};
  const auto r = RunZeroOrderHoldLoop(
      0.0, 0.0, 0.0105, exact, [](double, const double&) { return 0; },
      [&](const double& x, double t, double h, const int&) {
        steps.push_back(h);
        EXPECT_GE(t, 0.0);
        return x + h;
      });
  EXPECT_EQ(exact.StepCount(0.0, 0.0105), 11);
  ASSERT_EQ(steps.size(), 11u);
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) EXPECT_NEAR(steps[k], 1e-3, 1e-15) << k;
  EXPECT_NEAR(steps.back(), 0.5e-3, 1e-15);
  EXPECT_DOUBLE_EQ(r.t_s, 0.0105);  // ends at t1, not on the step grid
  EXPECT_NEAR(r.state, 0.0105, 1e-15);
  // A whole number of steps: both ends agree, every step dt.
  EXPECT_EQ((LoopTiming{1e-3, 1, LoopEnd::kExactEnd}.StepCount(0.0, 0.01)), 10);
  EXPECT_EQ((LoopTiming{1e-3, 1}.StepCount(0.0, 0.01)), 10);
  EXPECT_DOUBLE_EQ(exact.TimeAt(0.0, 0.0105, 11), 0.0105);
  EXPECT_DOUBLE_EQ((LoopTiming{1e-3, 1}.TimeAt(0.0, 0.0105, 11)), 0.011);
}

TEST(ZeroOrderHoldLoop, AControllerReturningNulloptStopsBeforeTheStep) {
  int steps = 0;
  const auto r = RunZeroOrderHoldLoop(
      0, 0.0, 1.0, LoopTiming{0.01, 2},
      [](double t, const int& x) -> std::optional<int> {
        if (t > 0.1 - 1e-12) return std::nullopt;  // the call at t = 0.1 s refuses
        return x + 1;
      },
      [&](const int& x, double, double, const int& u) {
        ++steps;
        return x + u;
      });
  EXPECT_TRUE(r.stopped_by_controller);
  EXPECT_FALSE(r.stopped_by_observer);
  EXPECT_EQ(r.controller_calls, 6);  // t = 0, 0.02, ..., 0.1: the sixth refused
  EXPECT_EQ(steps, 10);              // no step after the refusal
  EXPECT_NEAR(r.t_s, 0.1, 1e-12);
  // u = x + 1 held over two steps: x -> 3 x + 2 per control period, 0 2 8 26 80 242.
  EXPECT_EQ(r.state, 242);
}

}  // namespace
}  // namespace arclmi::sim
