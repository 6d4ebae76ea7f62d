// Constant wind sign convention, 1-cosine gusts and their sum (wind-models.md §2, §3.1, §6.8-6.9).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "arclmi/env/constant_wind.hpp"
#include "arclmi/env/gust.hpp"
#include "arclmi/env/wind_field.hpp"

namespace arclmi::env {
namespace {

constexpr double kTol = 1e-12;     // exact formulas, a few roundings
constexpr double kPrinted = 5e-5;  // reference values printed with 4 decimals

TEST(ConstantWind, FromConventionNed) {
  const Eigen::Vector3d north = ConstantWindN({1.0, 0.0});
  EXPECT_NEAR(north(0), -1.0, kTol);  // from the north: blows south
  EXPECT_NEAR(north(1), 0.0, kTol);
  const Eigen::Vector3d east = ConstantWindN({1.0, 90.0});
  EXPECT_NEAR(east(0), 0.0, kTol);
  EXPECT_NEAR(east(1), -1.0, kTol);
  const Eigen::Vector3d nw = ConstantWindN({2.0, 315.0});  // from the north-west: to the south-east
  EXPECT_NEAR(nw(0), -std::sqrt(2.0), kTol);
  EXPECT_NEAR(nw(1), std::sqrt(2.0), kTol);
  EXPECT_EQ(nw(2), 0.0);
  // Yawing the body by psi_b: V_body = C_z(psi_b) V_N (§6.9), e.g. nose east sees a north wind
  // from the left: body y = +1 for a wind blowing south.
  const double psi_b = std::numbers::pi / 2.0;
  Eigen::Matrix3d c_bn;
  c_bn << std::cos(psi_b), std::sin(psi_b), 0, -std::sin(psi_b), std::cos(psi_b), 0, 0, 0, 1;
  const Eigen::Vector3d body = c_bn * north;
  EXPECT_NEAR(body(0), 0.0, kTol);
  EXPECT_NEAR(body(1), 1.0, kTol);
  EXPECT_THROW((void)ConstantWindN({-1.0, 0.0}), std::invalid_argument);
}

TEST(DistanceGust, ReferenceShapeAtConstantAirspeed) {
  // §6.8: V = 1, d = 80, v = 7, t0 = 5 gives 0, 1.0251, 3.5, 5.9749, 7 at t = 5, 25, 45, 65, 85.
  DistanceGustSpec spec;
  spec.start_s = 5.0;
  spec.length_m = Eigen::Vector3d(120.0, 120.0, 80.0);
  spec.peak_N = Eigen::Vector3d(0.0, 0.0, 7.0);
  DistanceGust g(spec);
  const double dt = 0.01;
  const int n = 12000;  // 120 s
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d v = g.Step(t, dt, 1.0);
    EXPECT_EQ(v(0), 0.0);  // disabled axes stay zero
    EXPECT_EQ(v(1), 0.0);
    if (t < 5.0) {
      EXPECT_EQ(v(2), 0.0);
    }
    const double exact =
        3.5 * (1.0 - std::cos(std::numbers::pi * std::min(std::max(t - 5.0, 0.0), 80.0) / 80.0));
    EXPECT_NEAR(v(2), exact, 1e-9) << "t = " << t;
    if (k == 500) {
      EXPECT_NEAR(v(2), 0.0, kPrinted);
    }
    if (k == 2500) {
      EXPECT_NEAR(v(2), 1.0251, kPrinted);
    }
    if (k == 4500) {
      EXPECT_NEAR(v(2), 3.5, kPrinted);
    }
    if (k == 6500) {
      EXPECT_NEAR(v(2), 5.9749, kPrinted);
    }
    if (k == 8500) {
      EXPECT_NEAR(v(2), 7.0, kPrinted);
    }
    if (t > 85.0) {
      EXPECT_DOUBLE_EQ(v(2), 7.0);
    }  // holds at v after d, never decays
  }
}

TEST(DistanceGust, NeverStartsAtZeroAirspeed) {
  DistanceGustSpec spec;
  spec.start_s = 1.0;
  spec.peak_N = Eigen::Vector3d(3.5, 3.5, 3.0);
  DistanceGust g(spec);
  for (int k = 0; k < 10000; ++k) EXPECT_EQ(g.Step(k * 0.01, 0.01, 0.0).norm(), 0.0);
}

TEST(DistanceGust, CancellingSecondBlockEndsIt) {
  // (v, t0) + (-v, t1) is zero again once t >= t1 + d/V (§6.8); the fall mirrors the rise.
  DistanceGustSpec spec;
  spec.start_s = 6.0;
  spec.end_s = 12.0;
  spec.length_m = Eigen::Vector3d::Constant(4.0);
  spec.peak_N = Eigen::Vector3d(-1.0, 2.0, 7.0);
  DistanceGust g(spec);
  const double v_air = 2.0;  // d / V = 2 s
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 0.01;
    const Eigen::Vector3d v = g.Step(t, 0.01, v_air);
    const double f =
        OneMinusCosineRamp(v_air * (t - 6.0), 4.0) - OneMinusCosineRamp(v_air * (t - 12.0), 4.0);
    EXPECT_NEAR((v - f * spec.peak_N).norm(), 0.0, 1e-9) << "t = " << t;
    if (t >= 14.0 + 1e-9) {
      EXPECT_NEAR(v.norm(), 0.0, 1e-12);
    }
    if (t >= 8.0 && t <= 12.0) {
      EXPECT_NEAR((v - spec.peak_N).norm(), 0.0, 1e-12);
    }
  }
}

TEST(TimeGust, RiseHoldFallShape) {
  TimeGust g;
  g.start_s = 6.0;
  g.end_s = 12.0;
  g.rise_s = 1.0;
  g.fall_s = 2.0;
  g.peak_N = Eigen::Vector3d(0.0, 0.0, 7.0);
  EXPECT_EQ(TimeGustN(g, 5.999).norm(), 0.0);
  EXPECT_NEAR(TimeGustN(g, 6.5)(2), 3.5, kTol);
  EXPECT_NEAR(TimeGustN(g, 6.25)(2), 3.5 * (1.0 - std::cos(std::numbers::pi / 4.0)), kTol);
  EXPECT_NEAR(TimeGustN(g, 7.0)(2), 7.0, kTol);
  EXPECT_NEAR(TimeGustN(g, 12.0)(2), 7.0, kTol);
  EXPECT_NEAR(TimeGustN(g, 13.0)(2), 3.5, kTol);  // the fall takes fall_s = 2 s
  EXPECT_NEAR(TimeGustN(g, 14.0).norm(), 0.0, kTol);
  EXPECT_NEAR(TimeGustN(g, 100.0).norm(), 0.0, kTol);
  // The JSBSim form of the fall (§4.1) on its whole range.
  for (double t = 12.0; t <= 14.0; t += 0.05) {
    const double jsb = (1.0 - std::cos(std::numbers::pi * (1.0 - (t - 12.0) / 2.0))) / 2.0;
    EXPECT_NEAR(TimeGustN(g, t)(2), 7.0 * jsb, 1e-12);
  }
  // An end inside the rise cuts the peak, as the two-block construction does.
  g.end_s = 6.5;
  g.fall_s = 1.0;
  EXPECT_LT(TimeGustN(g, 6.75)(2), 7.0 * 0.75);
  EXPECT_NEAR(TimeGustN(g, 7.6).norm(), 0.0, kTol);
  // Zero rise: a step.
  g.rise_s = 0.0;
  g.end_s = kNever;
  EXPECT_NEAR(TimeGustN(g, 6.0)(2), 7.0, kTol);
  g.end_s = 3.0;
  EXPECT_THROW((void)TimeGustN(g, 1.0), std::invalid_argument);
}

TEST(WindField, SumOfConstantAndGustsWithoutTurbulence) {
  WindFieldOptions o;
  o.constant = {1.0, 315.0};
  TimeGust tg;
  tg.start_s = 2.0;
  tg.end_s = 4.0;
  tg.peak_N = Eigen::Vector3d(0.0, 0.0, 7.0);
  o.time_gusts.push_back(tg);
  DistanceGustSpec dg;
  dg.start_s = 1.0;
  dg.length_m = Eigen::Vector3d::Constant(10.0);
  dg.peak_N = Eigen::Vector3d(1.0, 0.0, 0.0);
  o.distance_gusts.push_back(dg);
  o.airspeed_floor_mps = 0.0;
  WindField field(o);
  const Eigen::Vector3d p_N(0.0, 0.0, -10.0);
  double flown = 0.0;  // distance flown through the air since t = 1
  for (int k = 0; k < 800; ++k) {
    const double t = k * 0.01;
    const Eigen::Vector3d v_N(3.0, 0.0, 0.0);
    const WindSample s = field.Step(t, p_N, v_N, 0.01);
    const Eigen::Vector3d expected = ConstantWindN(o.constant) + TimeGustN(tg, t) +
                                     Eigen::Vector3d(OneMinusCosineRamp(flown, 10.0), 0.0, 0.0);
    EXPECT_NEAR((s.v_wind_N - expected).norm(), 0.0, 1e-9) << "t = " << t;
    EXPECT_NEAR(s.airspeed_mps, (v_N - expected).norm(), 1e-9);
    if (t >= 1.0 - 1e-12) flown += s.airspeed_mps * 0.01;
  }
}

}  // namespace
}  // namespace arclmi::env
