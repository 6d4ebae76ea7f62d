// Tests of heading guidance: Algorithm 1 with errata 20.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "arclmi/guidance/heading.hpp"

namespace arclmi::guidance {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kExactTol = 1e-12;
constexpr double kFdStep = 1e-5;  // [s]
constexpr double kFdTol = 1e-7;   // central-difference truncation + rounding

TEST(WrapToPi, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(WrapToPi(kPi), kPi, kExactTol);
  EXPECT_NEAR(WrapToPi(-kPi), kPi, kExactTol);  // -pi is not in (-pi, pi]
  EXPECT_NEAR(WrapToPi(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapToPi(-340 * kDeg), 20 * kDeg, kExactTol);
  EXPECT_NEAR(WrapToPi(7.0), 7.0 - 2 * kPi, kExactTol);
  for (double x = -20.0; x < 20.0; x += 0.173) {
    const double y = WrapToPi(x);
    EXPECT_GT(y, -kPi);
    EXPECT_LE(y, kPi);
    const double turns = (x - y) / (2 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-12);
  }
}

// From 170 deg to a waypoint bearing -170 deg: the short way is +20 deg, not -340 deg.
TEST(PlanHeading, TurnsTheShortWayAcrossTheBranchCut) {
  const double psi_i = 170 * kDeg;
  const double bearing = -170 * kDeg;
  const HeadingProfile h =
      PlanHeading(psi_i, 10 * std::cos(bearing), 10 * std::sin(bearing), 0.5, 0.5);
  EXPECT_NEAR(h.dpsi_rad(), 20 * kDeg, 1e-12);
  EXPECT_NEAR(h.Evaluate(100.0).psi_rad, 190 * kDeg, 1e-12);  // unwrapped, continuous
  EXPECT_NEAR(WrapToPi(h.Evaluate(100.0).psi_rad), bearing, 1e-12);
  // And the mirror case: from -170 deg towards 170 deg turns -20 deg.
  const HeadingProfile m =
      PlanHeading(-170 * kDeg, 10 * std::cos(psi_i), 10 * std::sin(psi_i), 0.5, 0.5);
  EXPECT_NEAR(m.dpsi_rad(), -20 * kDeg, 1e-12);
}

TEST(PlanHeading, BearingIsClockwiseFromNorth) {
  EXPECT_NEAR(PlanHeading(0, 0, 5, 1, 0.5).dpsi_rad(), 90 * kDeg, kExactTol);    // east
  EXPECT_NEAR(PlanHeading(0, -5, 0, 1, 0.5).dpsi_rad(), 180 * kDeg, kExactTol);  // south
  EXPECT_NEAR(PlanHeading(0, 0, -5, 1, 0.5).dpsi_rad(), -90 * kDeg, kExactTol);  // west
  // psi_i unwrapped by several turns: still the short way (errata 20's failure of line 3).
  EXPECT_NEAR(PlanHeading(4 * kPi + 0.1, 5, 0, 1, 0.5).dpsi_rad(), -0.1, 1e-12);
}

TEST(PlanHeading, VerticalSegmentHoldsTheHeading) {
  const HeadingProfile h = PlanHeading(1.2, 0.0, 0.0, 0.5, 0.5);  // atan2(0,0) would say north
  EXPECT_DOUBLE_EQ(h.dpsi_rad(), 0.0);
  for (double t : {0.0, 1.0, 10.0}) EXPECT_DOUBLE_EQ(h.Evaluate(t).psi_rad, 1.2);
  EXPECT_DOUBLE_EQ(PlanHeading(1.2, 0.3, -0.2, 0.5, 0.5).dpsi_rad(), 0.0);  // below 0.5 m
}

// Algorithm 1 promises |psi_dot_d| <= pi a; the actual bound is |dpsi| a, reached at t = 0.
TEST(HeadingProfile, RateNeverExceedsPiA) {
  const double a = 0.5;
  for (double bearing = -179.0; bearing <= 180.0; bearing += 7.0) {
    for (double psi_i_deg : {-175.0, -30.0, 0.0, 95.0, 178.0, 545.0}) {
      const HeadingProfile h =
          PlanHeading(psi_i_deg * kDeg, std::cos(bearing * kDeg), std::sin(bearing * kDeg), a, 0.5);
      EXPECT_LE(std::abs(h.dpsi_rad()), kPi + 1e-12);
      EXPECT_LE(h.MaxRate(), kPi * a + 1e-12);
      EXPECT_NEAR(std::abs(h.Evaluate(0).psi_dot_radps), h.MaxRate(), kExactTol);
      for (double t = 0.0; t < 20.0; t += 0.25)
        EXPECT_LE(std::abs(h.Evaluate(t).psi_dot_radps), h.MaxRate() + kExactTol);
    }
  }
}

TEST(HeadingProfile, DerivativesMatchNumericalDifferentiation) {
  const HeadingProfile h(0.3, -2.5, 0.7);
  EXPECT_NEAR(h.Evaluate(0).psi_rad, 0.3, kExactTol);
  for (double t = 0.1; t < 10.0; t += 0.31) {
    const double fd_rate =
        (h.Evaluate(t + kFdStep).psi_rad - h.Evaluate(t - kFdStep).psi_rad) / (2 * kFdStep);
    const double fd_acc =
        (h.Evaluate(t + kFdStep).psi_dot_radps - h.Evaluate(t - kFdStep).psi_dot_radps) /
        (2 * kFdStep);
    EXPECT_NEAR(h.Evaluate(t).psi_dot_radps, fd_rate, kFdTol);
    EXPECT_NEAR(h.Evaluate(t).psi_ddot_radps2, fd_acc, kFdTol);
  }
}

}  // namespace
}  // namespace arclmi::guidance
