// The single-link manipulator run of thesis Section 2.3: the claims of Theorem 2.2.1 and of
// the text around Figures 2.2-2.4, checked on the simulated closed loop.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/reported_figure.hpp"
#include "arclmi/control/arc_channel.hpp"
#include "arclmi/scenario/manipulator.hpp"

namespace arclmi::scenario {
namespace {

using arclmi::testing::MatchesReported;
using arclmi::testing::ReportedFigure;

// README.md, "What it reproduces", the manipulator rows (tests/support/reported_figure.hpp): a
// change that moves one past its margin updates README.md and the constant together. 10 %
// covers the printed digits (0.10 for 0.1025) and catches what the thesis's thresholds (ratio
// <= 1, |z1| <= 1e-3) let through.
constexpr double kReadmeMargin = 0.10;
constexpr ReportedFigure kBoundRatio{"README.md, Figure 2.2: max ||z|| / bound = 0.10 (eps = 0.01)",
                                     0.10, kReadmeMargin};
constexpr ReportedFigure kLateAbsZ1{"README.md, Figure 2.2: max |z1| over 20-25 s = 1.25e-4 rad",
                                    1.25e-4, kReadmeMargin};
// theta_hat(25 s) = [5.015, 0.9987] with true [5, 1]: the estimation errors 0.015 and 0.0013.
constexpr ReportedFigure kThetaHatError[2] = {
    {"README.md, Figure 2.3: theta_hat(25 s)(1) = 5.015 (true 5)", 0.015, kReadmeMargin},
    {"README.md, Figure 2.3: theta_hat(25 s)(2) = 0.9987 (true 1)", 0.0013, kReadmeMargin}};

// One run per configuration, shared by the tests (each is ~0.1 s; the design ~1 ms).
const ManipulatorResult& CachedRun(double epsilon, bool robust, bool adaptation, double dt_s = 1e-3) {
  struct Key {
    double eps, dt;
    bool robust, adaptation;
  };
  static std::vector<std::pair<Key, ManipulatorResult>> cache;
  for (const auto& [k, r] : cache) {
    if (k.eps == epsilon && k.dt == dt_s && k.robust == robust && k.adaptation == adaptation) {
      return r;
    }
  }
  ManipulatorOptions o;
  o.epsilon = epsilon;
  o.robust_term = robust;
  o.adaptation = adaptation;
  o.dt_s = dt_s;
  cache.emplace_back(Key{epsilon, dt_s, robust, adaptation}, RunManipulator(o));
  return cache.back().second;
}

const double kDefaultEps = ManipulatorOptions{}.epsilon;

TEST(ManipulatorDesign, GainIsSynthesisedFromThePolytopeAndMatchesTheThesis) {
  const ManipulatorResult& r = CachedRun(kDefaultEps, true, true);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_TRUE(r.synthesis.ok()) << r.synthesis.reason;
  // Thesis Section 2.3: K = [-152.9, -20.2], P = [[0.996, 0.066], [0.066, 0.007]];
  // thesis-errata.md: K = [-152.950, -20.167], lambda_min(P) = 0.002199 (SDP: ~1e-4 relative).
  constexpr double kSdpRel = 1e-3;
  EXPECT_NEAR(r.config.K(0), -152.950, 152.950 * kSdpRel);
  EXPECT_NEAR(r.config.K(1), -20.167, 20.167 * kSdpRel);
  EXPECT_NEAR(r.config.P(0, 0), 0.995650, 0.995650 * kSdpRel);
  EXPECT_NEAR(r.config.P(0, 1), 0.065738, 0.065738 * kSdpRel);
  EXPECT_NEAR(r.config.P(1, 1), 0.006549, 0.006549 * kSdpRel);
  EXPECT_NEAR(r.config.lambda_min_P, 0.002199, 0.002199 * kSdpRel);
  EXPECT_EQ(r.config.alpha, 10.0);
  // The polytope is (2.54) with psi1 in [-1, 1].
  const lmi::PolytopicSystem sys = ManipulatorPolytope(ManipulatorOptions{});
  ASSERT_EQ(sys.uncertain.size(), 1u);
  EXPECT_EQ(sys.uncertain[0].min, -1.0);
  EXPECT_EQ(sys.uncertain[0].max, 1.0);
  EXPECT_EQ(sys.uncertain[0].dA(1, 0), 1.0);
}

TEST(ManipulatorDesign, OtherAlphaGivesOtherGain) {
  ManipulatorOptions o;
  o.alpha_per_s = 5.0;
  o.duration_s = 0.1;
  const ManipulatorResult r = RunManipulator(o);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.config.alpha, 5.0);
  // Errata item 5: lambda_min(P) grows as alpha falls (~alpha^-2).
  EXPECT_GT(r.config.lambda_min_P, 2.0 * 0.002199);
  EXPECT_GT(r.config.K(0), -152.950 * 0.8);  // a slower design needs less gain
}

TEST(ManipulatorRun, ErrorNormStaysWithinThePrescribedBound) {
  // Theorem 2.2.1 I, (2.40) corrected (errata item 4), z(0) = 0: at every sample t > 0.
  const ManipulatorResult& r = CachedRun(kDefaultEps, true, true);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_TRUE(r.summary.all_outputs_valid);
  EXPECT_LE(r.summary.max_error_to_bound_ratio, 1.0);
  EXPECT_TRUE(MatchesReported(r.summary.max_error_to_bound_ratio, kBoundRatio));
  // The level bound (2.39) behind it, z^T P z <= eps/alpha (1 - e^{-2 alpha t}), holds too.
  EXPECT_LE(r.summary.max_lyapunov_to_bound_ratio, 1.0);
  // Check from the log itself rather than the summary.
  const auto t = r.log.Column("t_s"), nz = r.log.Column("norm_z"), b = r.log.Column("bound");
  ASSERT_GT(t.size(), 25000u);
  for (std::size_t i = 1; i < t.size(); ++i) {
    ASSERT_LE(nz[i], control::ErrorBound(r.config, t[i])) << "t = " << t[i];
    ASSERT_EQ(b[i], control::ErrorBound(r.config, t[i]));
  }
  // Trajectory initialisation: z(0) = 0.
  EXPECT_EQ(nz[0], 0.0);
}

TEST(ManipulatorRun, BoundHoldsForSmallEpsilonWhereItIsTight) {
  // At eps = 1e-5 the level bound is nearly reached (the guarantee is not vacuous) and still
  // holds: the ZOH of 1 ms is fast enough for the tanh layer's gain ~kappa rho^2 p22 / eps.
  const ManipulatorResult& r = CachedRun(1e-5, true, true);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LE(r.summary.max_error_to_bound_ratio, 1.0);
  EXPECT_LE(r.summary.max_lyapunov_to_bound_ratio, 1.0);
  EXPECT_GT(r.summary.max_lyapunov_to_bound_ratio, 0.5);
}

TEST(ManipulatorRun, VerySmallEpsilonNeedsAShorterStep) {
  // eps = 1e-6: the tanh layer's gain kappa rho^2 p22 / eps ~ 1.5e4 1/s. With dt = 0.1 ms the
  // sampled loop still keeps the continuous-time bounds (at 1 ms it does not: see the
  // max_robust_gain_dt diagnostic).
  ManipulatorOptions o;
  o.epsilon = 1e-6;
  o.dt_s = 1e-4;
  o.duration_s = 16.0;  // covers the whole disturbance
  const ManipulatorResult r = RunManipulator(o);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LE(r.summary.max_error_to_bound_ratio, 1.0);
  EXPECT_LE(r.summary.max_lyapunov_to_bound_ratio, 1.0);
  EXPECT_LT(r.summary.max_robust_gain_dt, 2.0);
  EXPECT_LT(CachedRun(kDefaultEps, true, true).summary.max_robust_gain_dt, 0.01);
}

TEST(ManipulatorRun, NearAsymptoticTrackingAfterTheDisturbanceStops) {
  // Theorem 2.2.1 II: Delta = 0 after 15 s -> z -> 0; over 20-25 s |z1| <= 1e-3 rad.
  const ManipulatorResult& r = CachedRun(kDefaultEps, true, true);
  EXPECT_LE(r.summary.max_abs_z1_after_disturbance_rad, 1e-3);
  EXPECT_TRUE(MatchesReported(r.summary.max_abs_z1_after_disturbance_rad, kLateAbsZ1));
  // ... and it keeps improving: the error over 20-25 s is well below the error under d.
  EXPECT_LT(r.summary.max_abs_z1_after_disturbance_rad, 0.1 * r.summary.max_abs_z1_rad);
}

TEST(ManipulatorRun, EstimatesConvergeAndNeverLeaveTheirBounds) {
  const ManipulatorResult& r = CachedRun(kDefaultEps, true, true);
  const ManipulatorOptions o;
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(r.summary.theta_hat_final(i), o.theta(i), 0.01 * o.theta(i)) << "theta " << i;
    EXPECT_TRUE(
        MatchesReported(std::abs(r.summary.theta_hat_final(i) - o.theta(i)), kThetaHatError[i]));
    EXPECT_GE(r.summary.theta_hat_min_seen(i), o.theta_min(i));
    EXPECT_LE(r.summary.theta_hat_max_seen(i), o.theta_max(i));
  }
  // From the log too.
  for (const char* c : {"theta_hat_1_per_s2", "theta_hat_2_per_rad"}) {
    const int i = c[10] - '1';
    for (double v : r.log.Column(c)) {
      ASSERT_GE(v, o.theta_min(i));
      ASSERT_LE(v, o.theta_max(i));
    }
  }
}

TEST(ManipulatorComparison, WithoutAdaptationEstimatesStayAndLateErrorIsLarger) {
  const ManipulatorResult& arc = CachedRun(kDefaultEps, true, true);
  const ManipulatorResult& drc = CachedRun(kDefaultEps, true, false);
  ASSERT_TRUE(drc.ok()) << drc.reason;
  for (double v : drc.log.Column("theta_hat_1_per_s2")) ASSERT_EQ(v, 5.25);
  for (double v : drc.log.Column("theta_hat_2_per_rad")) ASSERT_EQ(v, 0.95);
  EXPECT_EQ(drc.summary.theta_hat_final, Eigen::Vector2d(5.25, 0.95));
  // Without learning the parameter error persists: no asymptotic tracking after 15 s.
  EXPECT_GT(drc.summary.max_abs_z1_after_disturbance_rad,
            5.0 * arc.summary.max_abs_z1_after_disturbance_rad);
  EXPECT_GT(drc.summary.max_abs_z1_after_disturbance_rad, 1e-3);
  // The robust term alone still keeps the prescribed bound (Theorem 2.2.1 I needs no learning).
  EXPECT_LE(drc.summary.max_error_to_bound_ratio, 1.0);
}

TEST(ManipulatorComparison, WithoutTheRobustTermTheBoundIsNotGuaranteed) {
  // At the default eps the bound is so conservative (lambda_min(P) = 0.0022) that the direct
  // adaptive law happens to stay inside it, and u_r's effect is small: report that honestly.
  const ManipulatorResult& arc = CachedRun(kDefaultEps, true, true);
  const ManipulatorResult& dac = CachedRun(kDefaultEps, false, true);
  ASSERT_TRUE(dac.ok()) << dac.reason;
  for (double v : dac.log.Column("u_r_Nm")) ASSERT_EQ(v, 0.0);
  EXPECT_GE(dac.summary.max_lyapunov_to_bound_ratio, arc.summary.max_lyapunov_to_bound_ratio);
  // At eps = 1e-4 the bound is tight enough to matter: with u_r it holds, without it fails.
  const ManipulatorResult& arc_tight = CachedRun(1e-4, true, true);
  const ManipulatorResult& dac_tight = CachedRun(1e-4, false, true);
  EXPECT_LE(arc_tight.summary.max_error_to_bound_ratio, 1.0);
  EXPECT_GT(dac_tight.summary.max_error_to_bound_ratio, 1.0);
  EXPECT_GT(dac_tight.summary.max_lyapunov_to_bound_ratio, 1.0);
  EXPECT_LT(arc_tight.summary.max_error_norm, 0.6 * dac_tight.summary.max_error_norm);
}

TEST(ManipulatorRun, ResultIsConvergedInTheStepSize) {
  // A 4x smaller step changes the metrics only at the level of the discretisation.
  const ManipulatorResult& coarse = CachedRun(kDefaultEps, true, true, 1e-3);
  const ManipulatorResult& fine = CachedRun(kDefaultEps, true, true, 2.5e-4);
  EXPECT_NEAR(coarse.summary.max_error_norm, fine.summary.max_error_norm,
              0.02 * fine.summary.max_error_norm);
  EXPECT_NEAR(coarse.summary.max_abs_z1_rad, fine.summary.max_abs_z1_rad,
              0.02 * fine.summary.max_abs_z1_rad);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(coarse.summary.theta_hat_final(i), fine.summary.theta_hat_final(i), 3e-3);
  }
}

TEST(ManipulatorRun, LogDecompositionAndDisturbanceAreConsistent) {
  const ManipulatorResult& r = CachedRun(kDefaultEps, true, true);
  const ManipulatorOptions o;
  const auto t = r.log.Column("t_s"), d = r.log.Column("d_Nm"), u = r.log.Column("u_Nm"),
             um = r.log.Column("u_m_Nm"), us = r.log.Column("u_s_Nm"), ur = r.log.Column("u_r_Nm"),
             rho = r.log.Column("rho_Nm"), x2 = r.log.Column("x2_radps"),
             xd = r.log.Column("x_d_rad");
  for (std::size_t i = 0; i < t.size(); ++i) {
    ASSERT_NEAR(u[i], um[i] + us[i] + ur[i], 1e-12 * (1.0 + std::abs(u[i])));  // g = 1
    // rho (2.56), errata item 7: |sin x_d| + 0.2 x2^2 + 1.
    ASSERT_NEAR(rho[i], std::abs(std::sin(xd[i])) + 0.2 * x2[i] * x2[i] + 1.0, 1e-12);
    ASSERT_LE(std::abs(ur[i]), rho[i]);
    if (t[i] > 15.0) {
      ASSERT_EQ(d[i], 0.0);
    } else {
      ASSERT_EQ(std::abs(d[i]), 1.0);
    }
  }
  EXPECT_EQ(d[0], 1.0);  // (-1)^round(0) = 1
  EXPECT_EQ(t.back(), 25.0);
}

TEST(DisturbanceSwitchTimes, FindsEverySwitchAndOnlySwitches) {
  const ManipulatorOptions o;
  // Every returned instant is a switch of d, and each t = sqrt(k + 1/2) <= 15 s is returned by
  // the 1 ms window that holds it. Windows offset by 0.3 ms so that t = 15 s is inside one.
  std::vector<double> found;
  for (int k = 0; k < 16000; ++k) {
    const double a = k * 1e-3 + 3e-4, b = a + 1e-3;
    for (double ts : DisturbanceSwitchTimes(o, a, b)) {
      ASSERT_GT(ts, a);
      ASSERT_LT(ts, b);
      ASSERT_NE(ManipulatorDisturbance(o, ts - 1e-12), ManipulatorDisturbance(o, ts + 1e-12))
          << "not a switch: " << ts;
      found.push_back(ts);
    }
  }
  ASSERT_EQ(found.size(), 225u + 1u);  // k = 0..224 (sqrt(224.5) < 15 < sqrt(225.5)), and 15 s
  for (int k = 0; k < 225; ++k) EXPECT_DOUBLE_EQ(found[k], std::sqrt(k + 0.5));
  EXPECT_EQ(found.back(), 15.0);
  // A switch on a window's end is not inside it (the step is not split there).
  EXPECT_TRUE(DisturbanceSwitchTimes(o, 14.999, 15.0).empty());
  EXPECT_TRUE(DisturbanceSwitchTimes(o, 15.0, 15.001).empty());
}

TEST(ManipulatorOptions, ValidateNamesFieldValueAndUnit) {
  ManipulatorOptions o;
  o.epsilon = -1.0;
  try {
    o.Validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("epsilon = -1"), std::string::npos) << e.what();
  }
  o = ManipulatorOptions{};
  o.theta_hat0(1) = 2.0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = ManipulatorOptions{};
  o.dt_s = 0.05;
  EXPECT_THROW(RunManipulator(o), std::invalid_argument);
}

// The log is bounded (1e6 rows, 160 MB): 1e5 s at 1 ms logged every step would be 1e8 rows
// (16 GB reserved before the first step); logged every 100th step it is 1e6 and accepted.
TEST(ManipulatorOptions, TheLogIsBoundedToAMillionRows) {
  ManipulatorOptions o;
  o.duration_s = 1e5;
  try {
    o.Validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1000000 log rows"), std::string::npos) << e.what();
  }
  o.log_every_steps = 100;
  EXPECT_NO_THROW(o.Validate());
}

// The monitor is called every kManipulatorMonitorSteps steps with the time reached; false
// stops the run as "aborted" with the time, the log ending there.
TEST(ManipulatorRun, TheMonitorStopsTheSimulation) {
  ManipulatorOptions o;
  o.duration_s = 10.0;
  std::vector<double> seen;
  const ManipulatorResult r = RunManipulator(o, [&](double t_s) {
    seen.push_back(t_s);
    return t_s < 2.0;
  });
  EXPECT_EQ(r.status, "aborted");
  EXPECT_NE(r.reason.find("t = 2"), std::string::npos) << r.reason;
  ASSERT_EQ(seen.size(), 3u);  // t = 0, 1, 2 s at dt 1 ms
  EXPECT_DOUBLE_EQ(seen[1], kManipulatorMonitorSteps * o.dt_s);
  EXPECT_NEAR(r.log.Column("t_s").back(), 2.0, 1e-12);
  EXPECT_EQ(r.summary.steps, 2 * kManipulatorMonitorSteps);
}

}  // namespace
}  // namespace arclmi::scenario
