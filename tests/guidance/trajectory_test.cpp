// Tests of the trajectory generator (3.81)-(3.85) and the well-posed optimisation (errata 21).
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "arclmi/guidance/trajectory.hpp"

namespace arclmi::guidance {
namespace {

constexpr double kExactTol = 1e-12;  // closed forms evaluated in double precision
constexpr double kFdStep = 1e-5;     // [s] central-difference step
constexpr double kFdTol = 1e-7;      // O(h^2) truncation + rounding of the central difference

struct Case {
  double x_i, x_dot_i, x_f, a;
};
const Case kCases[] = {{0, 0, 5, 0.5},    {0, 0, 5, 1.0},   {10, -0.3, 5, 0.5},
                       {-2, 1.5, 3, 0.7}, {4, 2.0, 4, 0.3}, {1, -1, -6, 2.0}};

TEST(AxisTrajectory, StartsAtTheInitialPositionAndVelocity) {
  for (const Case& c : kCases) {
    const AxisTrajectory traj(c.x_i, c.x_dot_i, c.x_f, c.a);
    const AxisSample s = traj.Evaluate(0.0);
    EXPECT_NEAR(s.x, c.x_i, kExactTol);          // z1(0) = 0
    EXPECT_NEAR(s.x_dot, c.x_dot_i, kExactTol);  // z2(0) = 0
  }
}

// Derivatives against numerical differentiation of (3.81) written out independently here.
TEST(AxisTrajectory, DerivativesMatchNumericalDifferentiationOf381) {
  for (const Case& c : kCases) {
    const AxisTrajectory traj(c.x_i, c.x_dot_i, c.x_f, c.a);
    auto x381 = [&](double t) {
      return c.x_f - (c.x_f - c.x_i) * (1 + c.a * t) * std::exp(-c.a * t) +
             c.x_dot_i * t * std::exp(-c.a * t);
    };
    for (double t = 0.05; t < 15.0; t += 0.37) {
      const AxisSample s = traj.Evaluate(t);
      EXPECT_NEAR(s.x, x381(t), kExactTol * 10);
      const double v_fd = (x381(t + kFdStep) - x381(t - kFdStep)) / (2 * kFdStep);
      const double a_fd =
          (traj.Evaluate(t + kFdStep).x_dot - traj.Evaluate(t - kFdStep).x_dot) / (2 * kFdStep);
      EXPECT_NEAR(s.x_dot, v_fd, kFdTol) << "t = " << t;
      EXPECT_NEAR(s.x_ddot, a_fd, kFdTol) << "t = " << t;
    }
  }
}

TEST(AxisTrajectory, ConvergesToTheFinalPosition) {
  for (const Case& c : kCases) {
    const AxisSample s = AxisTrajectory(c.x_i, c.x_dot_i, c.x_f, c.a).Evaluate(60.0 / c.a);
    EXPECT_NEAR(s.x, c.x_f, 1e-9);
    EXPECT_NEAR(s.x_dot, 0.0, 1e-9);
  }
}

// Section 3.2.4: x_f = 5 from rest gives xddot_d(0) = 1.25 m/s^2 for a = 0.5, 5 m/s^2 for a = 1.
TEST(AxisTrajectory, InitialAccelerationIsThesisValueAnd384) {
  EXPECT_NEAR(AxisTrajectory(0, 0, 5, 0.5).Evaluate(0).x_ddot, 1.25, kExactTol);
  EXPECT_NEAR(AxisTrajectory(0, 0, 5, 1.0).Evaluate(0).x_ddot, 5.0, kExactTol);
  for (const Case& c : kCases) {
    const AxisTrajectory traj(c.x_i, c.x_dot_i, c.x_f, c.a);
    const double by_384 = (c.x_f - c.x_i) * c.a * c.a - 2 * c.x_dot_i * c.a;
    EXPECT_NEAR(traj.InitialAcceleration(), by_384, kExactTol);
    EXPECT_NEAR(traj.Evaluate(0).x_ddot, by_384, kExactTol);
  }
}

// Errata 21: from rest x_d covers 96 % of the move at t = 5/a and 99 % at 6.64/a.
TEST(AxisTrajectory, FractionOfTheMoveAt5OverAAnd664OverA) {
  for (double a : {0.3, 0.5, 1.0}) {
    const AxisTrajectory traj(0, 0, 1.0, a);
    EXPECT_NEAR(traj.Evaluate(5.0 / a).x, 0.96, 0.001);     // 1 - 6 e^-5 = 0.9596
    EXPECT_NEAR(traj.Evaluate(6.64 / a).x, 0.990, 0.0005);  // 1 - 7.64 e^-6.64 = 0.9900
    EXPECT_LT(traj.Evaluate(4.9 / a).x, 0.96);
  }
}

TEST(AxisTrajectory, RejectsNonPositiveParameter) {
  EXPECT_THROW(AxisTrajectory(0, 0, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(AxisTrajectory(0, 0, 1, -1.0), std::invalid_argument);
  EXPECT_THROW(AxisTrajectory(0, std::nan(""), 1, 1.0), std::invalid_argument);
}

double BruteForceMinimum(double d, double v, double acc, double a_min, double a_max, double* arg) {
  double best = std::numeric_limits<double>::infinity();
  constexpr int kSamples = 200000;
  for (int k = 0; k <= kSamples; ++k) {
    const double a = a_min + (a_max - a_min) * k / kSamples;
    const double m = std::abs(d * a * a - 2 * v * a - acc);
    if (m < best) {
      best = m;
      *arg = a;
    }
  }
  return best;
}

// (3.85) against a brute-force scan of [a_min, a_max].
TEST(OptimalTrajectoryParameter, MatchesBruteForceScan) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> move(-10, 10), vel(-3, 3), acc(-4, 4);
  for (int trial = 0; trial < 300; ++trial) {
    const double d = move(rng), v = vel(rng), ac = acc(rng);
    const double a_min = 0.1, a_max = 2.0;
    const ParameterResult r = OptimalTrajectoryParameter(d, v, ac, a_min, a_max);
    double arg = 0;
    const double brute = BruteForceMinimum(d, v, ac, a_min, a_max, &arg);
    ASSERT_GE(r.a_per_s, a_min);
    ASSERT_LE(r.a_per_s, a_max);
    EXPECT_NEAR(r.mismatch_mps2, std::abs(InitialDesiredAcceleration(d, v, r.a_per_s) - ac), 1e-12);
    // The closed form is never worse than the grid (grid spacing 1e-5: slope <= 2|D|a_max+2|v|).
    EXPECT_LE(r.mismatch_mps2, brute + 1e-12) << d << " " << v << " " << ac;
    EXPECT_GE(r.mismatch_mps2, brute - 1e-5 * (2 * 10 * 2 + 2 * 3));
  }
}

TEST(OptimalTrajectoryParameter, FromRestChoosesTheLowerBound) {
  // Errata 21: |D| a^2 is minimised by the smallest allowed a.
  const ParameterResult r = OptimalTrajectoryParameter(5.0, 0.0, 0.0, 0.2, 0.6);
  EXPECT_EQ(r.choice, ParameterChoice::kLowerBound);
  EXPECT_DOUBLE_EQ(r.a_per_s, 0.2);
  EXPECT_NEAR(r.mismatch_mps2, 5.0 * 0.04, kExactTol);
}

TEST(OptimalTrajectoryParameter, UsesTheClosedFormRootWhenInRange) {
  // D = 5, xdot_i = 0.5, xddot_i = 1: a* = (0.5 + sqrt(0.25 + 5)) / 5 = 0.55826
  const double expected = (0.5 + std::sqrt(0.25 + 5.0)) / 5.0;
  const ParameterResult r = OptimalTrajectoryParameter(5.0, 0.5, 1.0, 0.1, 1.0);
  EXPECT_EQ(r.choice, ParameterChoice::kRoot);
  EXPECT_NEAR(r.a_per_s, expected, kExactTol);
  EXPECT_NEAR(r.mismatch_mps2, 0.0, 1e-12);
  EXPECT_NEAR(AxisTrajectory(0, 0.5, 5, r.a_per_s).Evaluate(0).x_ddot, 1.0, 1e-12);
}

TEST(OptimalTrajectoryParameter, StationaryPointWhenNoRealRoot) {
  // D = -4, xdot_i = -1, xddot_i = 1: disc = 1 - 4 < 0; f(a) = -4a^2 + 2a - 1 peaks at a = 0.25.
  const ParameterResult r = OptimalTrajectoryParameter(-4.0, -1.0, 1.0, 0.1, 1.0);
  EXPECT_EQ(r.choice, ParameterChoice::kStationary);
  EXPECT_NEAR(r.a_per_s, 0.25, kExactTol);
  EXPECT_NEAR(r.mismatch_mps2, 0.75, kExactTol);
}

TEST(OptimalTrajectoryParameter, RejectsBadRange) {
  EXPECT_THROW((void)OptimalTrajectoryParameter(1, 0, 0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW((void)OptimalTrajectoryParameter(1, 0, 0, 0.5, 0.4), std::invalid_argument);
}

TEST(TrajectoryParameterConfig, FixedAndOptimalModes) {
  TrajectoryParameterConfig c;
  c.fixed_a_per_s = 0.45;
  EXPECT_DOUBLE_EQ(ChooseTrajectoryParameter(c, 5.0, 0.5, 1.0), 0.45);
  c.mode = ParameterMode::kOptimal;
  c.a_min_per_s = 0.1;
  c.a_max_per_s = 1.0;
  EXPECT_NEAR(ChooseTrajectoryParameter(c, 5.0, 0.5, 1.0), (0.5 + std::sqrt(5.25)) / 5.0, 1e-12);
  c.a_max_per_s = 0.05;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace arclmi::guidance
