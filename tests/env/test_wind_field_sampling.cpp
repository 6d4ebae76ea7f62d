// The turbulence sampled at its own rate in WindField (turbulence_sample_period_s): exact samples of
// the Dryden model at the sample times, their linear interpolation in between, every step as
// before when the step is as long as the period, and the turbulence's time kept the flight's when
// the step does not divide the period.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "arclmi/env/dryden.hpp"
#include "arclmi/env/wind_field.hpp"

namespace arclmi::env {
namespace {

// The interpolation computed two ways: a few ulps of the samples' size.
constexpr double kLerpTol = 1e-14;
// The same steps written two ways (0.002 against k * 0.003 - (t + 0.01)) differ in their last bits.
constexpr double kCatchUpTol = 1e-9;

const Eigen::Vector3d kP_N(0.0, 0.0, -10.0);  // 10 m above the ground
const Eigen::Vector3d kV_N(3.0, 0.0, 0.0);    // [m/s] steady, in calm mean air: airspeed 3 m/s

DrydenOptions Turbulence() {
  DrydenOptions d;
  d.seed = 7;
  d.rates = true;  // the rates are sampled and interpolated too
  return d;
}

WindField Field(double period_s) {
  WindFieldOptions o;
  o.turbulence = Turbulence();
  o.turbulence_sample_period_s = period_s;
  return WindField(o);
}

TEST(WindFieldSampling, AStepAsLongAsThePeriodSamplesEveryStepBitForBit) {
  for (const double period_s : {0.0, 0.01}) {
    WindField field = Field(period_s);
    DrydenTurbulence direct(Turbulence());
    for (int k = 0; k < 500; ++k) {
      const double t = k * 0.01;
      const WindSample s = field.Step(t, kP_N, kV_N, 0.01);
      const DrydenOutput d = direct.Step(t, 0.01, 10.0, 3.0);
      ASSERT_EQ(s.v_turbulence_N, d.v_N) << "period " << period_s << ", step " << k;
      ASSERT_EQ(s.w_turbulence_N, d.w_N) << "period " << period_s << ", step " << k;
    }
  }
}

TEST(WindFieldSampling, ExactSamplesAtThePeriodLinearInBetween) {
  WindField field = Field(0.01);
  DrydenTurbulence direct(Turbulence());  // the same model stepped at the period
  DrydenOutput a, b;
  int checked_inside = 0;
  for (int k = 0; k < 3000; ++k) {  // 1 ms steps: 3 s
    const double t = k * 0.001;
    const WindSample s = field.Step(t, kP_N, kV_N, 0.001);
    if (k % 10 == 0) {
      a = direct.Step(t, 0.01, 10.0, 3.0);
      b = direct.Output(10.0);
      ASSERT_EQ(s.v_turbulence_N, a.v_N) << "sample at step " << k;
      ASSERT_EQ(s.w_turbulence_N, a.w_N) << "sample at step " << k;
      continue;
    }
    const double w = (k % 10) / 10.0;
    const Eigen::Vector3d v = a.v_N + w * (b.v_N - a.v_N), r = a.w_N + w * (b.w_N - a.w_N);
    const double v_size = 1.0 + a.v_N.norm() + b.v_N.norm();
    const double r_size = 1.0 + a.w_N.norm() + b.w_N.norm();
    ASSERT_LE((s.v_turbulence_N - v).norm(), kLerpTol * v_size) << "step " << k;
    ASSERT_LE((s.w_turbulence_N - r).norm(), kLerpTol * r_size) << "step " << k;
    ++checked_inside;
  }
  EXPECT_EQ(checked_inside, 2700);
  EXPECT_GT(b.v_N.norm(), 0.0);
}

TEST(WindFieldSampling, AStepThatDoesNotDivideThePeriodKeepsTheFlightsTime) {
  // 3 ms steps, 10 ms period: samples at 0, 12, 24, ... ms; before each, the filters catch up
  // over the 2 ms the span overshot.
  WindField field = Field(0.01);
  DrydenTurbulence direct(Turbulence());
  int samples = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = k * 0.003;
    const WindSample s = field.Step(t, kP_N, kV_N, 0.003);
    if (k % 4 != 0) continue;  // t = 0, 12 ms, 24 ms, ...: the first step at or after a span's end
    if (k > 0) (void)direct.Step(t - 0.002, 0.002, 10.0, 3.0);
    const DrydenOutput d = direct.Step(t, 0.01, 10.0, 3.0);
    // The catch-up's step is 0.002 s here and a difference of sums of 0.003 there.
    ASSERT_LE((s.v_turbulence_N - d.v_N).norm(), kCatchUpTol * (1.0 + d.v_N.norm())) << t;
    ++samples;
  }
  EXPECT_EQ(samples, 100);
}

TEST(WindFieldSampling, ANegativeOrNonFinitePeriodIsRefused) {
  for (const double bad : {-0.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
    WindFieldOptions o;
    o.turbulence_sample_period_s = bad;
    EXPECT_THROW((void)WindField(o), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace arclmi::env
