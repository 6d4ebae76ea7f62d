// Tests of the ARC-LMI channel law (thesis Section 2.2).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "arclmi/control/arc_channel.hpp"

namespace arclmi::control {
namespace {

// The manipulator design of Section 2.3 to the 6 digits of thesis-errata.md section 1.
ArcChannelConfig ManipulatorConfig() {
  ArcChannelConfig c;
  c.K << -152.950, -20.167;
  c.P << 0.995650, 0.065738, 0.065738, 0.006549;
  c.alpha = 10.0;
  c.lambda_min_P = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(c.P).eigenvalues()(0);
  c.epsilon = 0.01;
  c.theta_min = Eigen::Vector2d(4.5, 0.9);
  c.theta_max = Eigen::Vector2d(5.5, 1.1);
  c.gamma = Eigen::Vector2d(500.0, 100.0);
  return c;
}

// ---------------------------------------------------------------- projection (2.20)

TEST(ProjectRate, SwitchesOffOnlyOutwardRatesAtOrBeyondTheBounds) {
  EXPECT_EQ(ProjectRate(1.0, 2.0, 0.0, 1.0), 0.0);    // at max, pushing out
  EXPECT_EQ(ProjectRate(1.0, -2.0, 0.0, 1.0), -2.0);  // at max, pulling in
  EXPECT_EQ(ProjectRate(1.5, 2.0, 0.0, 1.0), 0.0);    // beyond max (>=): still off
  EXPECT_EQ(ProjectRate(0.0, -2.0, 0.0, 1.0), 0.0);   // at min, pushing out
  EXPECT_EQ(ProjectRate(0.0, 2.0, 0.0, 1.0), 2.0);    // at min, pulling in
  EXPECT_EQ(ProjectRate(-0.5, -2.0, 0.0, 1.0), 0.0);  // beyond min (<=)
  EXPECT_EQ(ProjectRate(0.5, 2.0, 0.0, 1.0), 2.0);    // interior: untouched
  EXPECT_EQ(ProjectRate(0.5, -2.0, 0.0, 1.0), -2.0);
  EXPECT_EQ(ProjectRate(1.0, 0.0, 0.0, 1.0), 0.0);
}

TEST(ProjectRate, NeverIncreasesTheParameterErrorTerm) {
  // (2.46): theta_tilde_i (phi_i eta - Proj(gamma_i phi_i eta) / gamma_i) <= 0 for every
  // true theta_i in the bounds and every estimate in the bounds.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> any(-100.0, 100.0);
  for (int k = 0; k < 20000; ++k) {
    const double lo = any(rng), hi = lo + 10.0 * unit(rng);
    const double theta = lo + (hi - lo) * unit(rng);
    // Estimates on the bounds are the interesting cases: pick them half of the time.
    const double pick = unit(rng);
    const double theta_hat = pick < 0.25 ? lo : pick < 0.5 ? hi : lo + (hi - lo) * unit(rng);
    const double gamma = 0.1 + 100.0 * unit(rng);
    const double phi_eta = any(rng);
    const double term =
        (theta - theta_hat) * (phi_eta - ProjectRate(theta_hat, gamma * phi_eta, lo, hi) / gamma);
    EXPECT_LE(term, 1e-12 * (1.0 + std::abs(phi_eta) * (hi - lo)));  // rounding of the division
  }
}

TEST(AdvanceEstimates, KeepsEstimatesInBoundsForAnyRateAndStep) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> log_mag(-3.0, 9.0);
  ArcChannelConfig c = ManipulatorConfig();
  c.input_gain_uncertain = true;
  c.theta_u_min = 0.5;
  c.theta_u_max = 0.7;
  c.gamma_u = 1.0;
  ArcChannelState s;
  s.theta_hat = Eigen::Vector2d(5.25, 0.95);
  s.theta_u_hat = 0.6;
  for (int k = 0; k < 100000; ++k) {
    ArcChannelOutput out;
    const auto random_rate = [&] {
      return (unit(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, log_mag(rng));
    };
    out.theta_hat_dot = Eigen::Vector2d(random_rate(), random_rate());
    // Apply the projection as the law does, sometimes skip it (a raw rate must still be clamped).
    if (unit(rng) < 0.5) {
      for (int i = 0; i < 2; ++i) {
        out.theta_hat_dot(i) =
            ProjectRate(s.theta_hat(i), out.theta_hat_dot(i), c.theta_min(i), c.theta_max(i));
      }
    }
    out.theta_u_hat_dot = random_rate();
    const double dt = std::pow(10.0, -6.0 + 6.0 * unit(rng));  // 1 us .. 1 s
    s = AdvanceEstimates(c, s, out, dt);
    for (int i = 0; i < 2; ++i) {
      ASSERT_GE(s.theta_hat(i), c.theta_min(i)) << "step " << k;
      ASSERT_LE(s.theta_hat(i), c.theta_max(i)) << "step " << k;
    }
    ASSERT_GE(s.theta_u_hat, c.theta_u_min);
    ASSERT_LE(s.theta_u_hat, c.theta_u_max);
  }
}

TEST(AdvanceEstimates, ClosedLoopEstimatesStayInBoundsWithHugeGains) {
  // The law's own rates with an adaptation gain far too large for the step: every step
  // overshoots, the >= / <= switching and the clamp must still hold the bounds.
  ArcChannelConfig c = ManipulatorConfig();
  c.gamma = Eigen::Vector2d(1e9, 1e9);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> any(-3.0, 3.0);
  ArcChannelState s;
  s.theta_hat = Eigen::Vector2d(5.25, 0.95);
  ArcChannelInput in;
  in.delta = 1.0;
  int hits_max = 0, hits_min = 0;
  for (int k = 0; k < 20000; ++k) {
    in.z1 = any(rng);
    in.z2 = any(rng);
    in.phi_model = Eigen::Vector2d(std::sin(any(rng)), any(rng));
    in.phi_adapt = Eigen::Vector2d(std::sin(any(rng)), any(rng));
    const ArcChannelOutput out = EvaluateArcChannel(c, s, in);
    s = AdvanceEstimates(c, s, out, 1e-3);
    for (int i = 0; i < 2; ++i) {
      ASSERT_GE(s.theta_hat(i), c.theta_min(i));
      ASSERT_LE(s.theta_hat(i), c.theta_max(i));
      hits_max += s.theta_hat(i) == c.theta_max(i);
      hits_min += s.theta_hat(i) == c.theta_min(i);
    }
  }
  EXPECT_GT(hits_max, 0);  // the test really drove the estimates into both bounds
  EXPECT_GT(hits_min, 0);
}

// ---------------------------------------------------------------- tanh smoothing (2.32), (2.33)

// max over y >= 0 of y (1 - tanh y), by golden-section search (the function is unimodal).
double MaxYOneMinusTanh() {
  const auto f = [](double y) { return y * (1.0 - std::tanh(y)); };
  double a = 0.0, b = 5.0;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int k = 0; k < 200; ++k) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (f(c) > f(d)) b = d; else a = c;
  }
  return f(0.5 * (a + b));
}

TEST(Kappa, IsTheSmallestFourDigitValueAboveMaxOfYOneMinusTanhY) {
  const double m = MaxYOneMinusTanh();
  // Cross-check the optimum on a dense grid (an independent method).
  double grid_max = 0.0;
  for (double y = 0.0; y < 10.0; y += 1e-5) grid_max = std::max(grid_max, y * (1.0 - std::tanh(y)));
  EXPECT_NEAR(m, grid_max, 1e-9);
  EXPECT_LE(m, kKappa);
  EXPECT_GT(m, 0.2784);  // 0.2784 fails
  EXPECT_DOUBLE_EQ(std::ceil(m * 1e4) / 1e4, kKappa);
}

// Grid of magnitudes from 0 to 1e8 with points near every decade.
std::vector<double> MagnitudeGrid() {
  std::vector<double> g{0.0};
  for (double e = -8.0; e <= 8.0; e += 0.25) g.push_back(std::pow(10.0, e));
  return g;
}

TEST(SmoothedRobustTerm, PropertyOneEtaTimesURIsNeverPositive) {
  // (2.33 i): eta S(rho sgn eta) >= 0, i.e. eta u_r <= 0.
  for (double eps : {1e-6, 1e-3, 1.0, 10.0}) {
    for (double rho : MagnitudeGrid()) {
      for (double mag : MagnitudeGrid()) {
        for (double eta : {mag, -mag}) {
          EXPECT_LE(eta * SmoothedRobustTerm(rho, eta, eps), 0.0) << rho << " " << eta;
        }
      }
    }
  }
}

// eta (rho sgn(eta) - S(rho sgn eta)) with S = -u_r.
double PropertyTwoLhs(double rho, double eta, double eps, double kappa) {
  const double sgn = eta > 0.0 ? 1.0 : eta < 0.0 ? -1.0 : 0.0;
  return eta * (rho * sgn + SmoothedRobustTerm(rho, eta, eps, kappa));
}

TEST(SmoothedRobustTerm, PropertyTwoIsBoundedByEpsilonEverywhere) {
  // (2.33 ii) on a grid including huge values and the worst case y = argmax y (1 - tanh y).
  double y_star = 0.0, best = 0.0;
  for (double y = 0.0; y < 3.0; y += 1e-6) {  // the peak is at y = 0.6392
    if (y * (1.0 - std::tanh(y)) > best) best = y * (1.0 - std::tanh(y)), y_star = y;
  }
  ASSERT_GT(y_star, 0.5);
  ASSERT_LT(y_star, 0.8);
  constexpr double kRound = 1e-12;  // relative rounding of the products
  double worst_ratio = 0.0;
  for (double eps : {1e-6, 1e-3, 1.0, 10.0}) {
    for (double rho : MagnitudeGrid()) {
      std::vector<double> etas = MagnitudeGrid();
      // The eta where kappa rho |eta| / eps = y_star, where the left side peaks.
      if (rho > 0.0) etas.push_back(y_star * eps / (kKappa * rho));
      for (double mag : etas) {
        for (double eta : {mag, -mag}) {
          const double lhs = PropertyTwoLhs(rho, eta, eps, kKappa);
          EXPECT_LE(lhs, eps * (1.0 + kRound)) << "rho " << rho << " eta " << eta;
          worst_ratio = std::max(worst_ratio, lhs / eps);
        }
      }
    }
  }
  // The grid reached the peak: the bound is nearly tight (max y(1-tanh y) / kappa = 0.99986).
  EXPECT_GT(worst_ratio, 0.9998);
}

TEST(SmoothedRobustTerm, PropertyTwoFailsWithKappa2784) {
  const double eps = 0.01, rho = 2.0;
  bool violated = false;
  for (double y = 0.5; y < 0.8; y += 1e-4) {  // around the peak y = 0.6392
    const double eta = y * eps / (0.2784 * rho);
    violated |= PropertyTwoLhs(rho, eta, eps, 0.2784) > eps;
  }
  EXPECT_TRUE(violated);
}

// ---------------------------------------------------------------- rho with an uncertain input gain

// The worst of eta (f u_r + (f - 1) v + d) over f in the box / theta_u_hat, |d| <= rho0 and a grid
// of eta, for rho from SetRobustBound (scaled by `rho_scale`): the closed loop's uncertain part
// must stay below eps for the transient bound (2.40).
double WorstRobustResidual(const ArcChannelConfig& c, double theta_u_hat, double rho0, double v,
                           double rho_scale) {
  ArcChannelOutput out;
  out.u_m = v;
  out.u_s = 0.0;
  SetRobustBound(c, theta_u_hat, rho0, out);
  const double rho = out.rho * rho_scale;
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 20; ++i) {
    const double f = (c.theta_u_min + (c.theta_u_max - c.theta_u_min) * i / 20.0) / theta_u_hat;
    for (double d : {-rho0, rho0}) {
      for (double y = -3.0; y <= 3.0; y += 0.005) {  // kappa rho eta / eps over the peak
        const double eta = y * c.epsilon / (kKappa * std::max(rho, 1e-12));
        const double u_r = SmoothedRobustTerm(rho, eta, c.epsilon, c.kappa);
        worst = std::max(worst, eta * (f * u_r + (f - 1.0) * v + d));
      }
    }
  }
  return worst;
}

// A mass box wider than errata 9's closed form holds for (-30 % .. +60 % of the model: theta_u
// spread 1.29 > 0.9) takes rho = (rho0 + r |u_m + u_s|) / f_min, r = max(f_max - 1, 1 - f_min):
// it keeps the residual below eps over the whole box, and 0.8 of it does not.
TEST(SetRobustBound, AnyInputGainBoxKeepsTheResidualBelowEpsilon) {
  ArcChannelConfig c;
  c.epsilon = 1.0;
  c.input_gain_uncertain = true;
  c.theta_u_min = 1.0 / 1.6;
  c.theta_u_max = 1.0 / 0.7;
  bool too_small_violates = false;
  for (double hat : {c.theta_u_min, 1.0, c.theta_u_max}) {
    for (double v : {-15.0, -1.0, 0.0, 9.81, 30.0}) {
      for (double rho0 : {0.0, 2.0, 10.0}) {
        SCOPED_TRACE(::testing::Message() << "hat " << hat << " v " << v << " rho0 " << rho0);
        EXPECT_LE(WorstRobustResidual(c, hat, rho0, v, 1.0), c.epsilon * (1.0 + 1e-9));
        too_small_violates |= WorstRobustResidual(c, hat, rho0, v, 0.8) > c.epsilon;
      }
    }
  }
  EXPECT_TRUE(too_small_violates);
  // Within the closed form's range (the thesis's 1.2 .. 2.0 kg) rho is errata 9's, unchanged.
  c.theta_u_min = 1.0 / 2.0;
  c.theta_u_max = 1.0 / 1.2;
  ArcChannelOutput out;
  out.u_m = 9.81;
  SetRobustBound(c, 1.0 / 1.282, 10.0, out);
  const double r = (c.theta_u_max - c.theta_u_min) * 1.282;
  EXPECT_EQ(out.input_gain_ratio, r);
  EXPECT_EQ(out.rho, (10.0 + r * 9.81) / (1.0 - r));
  EXPECT_LE(WorstRobustResidual(c, 1.0 / 1.282, 10.0, 9.81, 1.0), c.epsilon * (1.0 + 1e-9));
}

// ---------------------------------------------------------------- the law (2.23)-(2.35)

TEST(EvaluateArcChannel, DecompositionMatchesHandComputedValues) {
  ArcChannelConfig c;
  c.K << -152.9, -20.2;
  c.P << 0.996, 0.066, 0.066, 0.007;
  c.alpha = 10.0;
  c.lambda_min_P = 0.002;
  c.epsilon = 0.01;
  c.theta_min = Eigen::Vector2d(4.5, 0.9);
  c.theta_max = Eigen::Vector2d(5.5, 1.1);
  c.gamma = Eigen::Vector2d(500.0, 100.0);
  c.Validate();
  ArcChannelState s;
  s.theta_hat = Eigen::Vector2d(5.0, 1.0);
  ArcChannelInput in;
  in.z1 = 0.01;
  in.z2 = -0.02;
  in.xdd_d = 2.0;
  in.f_known = 0.5;
  in.phi_model = Eigen::Vector2d(0.5, -0.25);
  in.phi_adapt = Eigen::Vector2d(0.3, -0.25);
  in.delta = 1.0;
  in.g_u = 2.0;
  const ArcChannelOutput o = EvaluateArcChannel(c, s, in);
  constexpr double kTol = 1e-12;  // a few roundings of O(1) numbers
  EXPECT_TRUE(o.valid);
  EXPECT_NEAR(o.u_m, 2.0 - 0.5 - (0.5 * 5.0 - 0.25 * 1.0), kTol);  // -0.75
  EXPECT_NEAR(o.u_s, -152.9 * 0.01 - 20.2 * -0.02, kTol);          // -1.125
  EXPECT_NEAR(o.eta, 0.066 * 0.01 + 0.007 * -0.02, kTol);          // 5.2e-4
  EXPECT_NEAR(o.rho, 1.0 + 0.3 * 1.0 + 0.25 * 0.2, kTol);          // 1.35
  // u_r = -1.35 tanh(0.2785 * 1.35 * 5.2e-4 / 0.01) = -1.35 tanh(0.0195507), worked out by hand
  // (tanh x = x - x^3/3 + 2x^5/15 for this small x).
  EXPECT_NEAR(o.u_r, -0.0263900827, 1e-9);
  EXPECT_NEAR(o.u_bar, -0.75 - 1.125 - 0.0263900827, 1e-9);
  EXPECT_NEAR(o.u, o.u_bar / 2.0, kTol);
  EXPECT_NEAR(o.theta_hat_dot(0), 500.0 * 0.3 * 5.2e-4, kTol);    // 0.078
  EXPECT_NEAR(o.theta_hat_dot(1), 100.0 * -0.25 * 5.2e-4, kTol);  // -0.013
  EXPECT_EQ(o.theta_u_hat_dot, 0.0);
  EXPECT_EQ(o.input_gain_ratio, 0.0);

  // Estimates on a bound: the outward component is projected away, the other is kept.
  s.theta_hat = Eigen::Vector2d(5.5, 0.9);
  const ArcChannelOutput at_bounds = EvaluateArcChannel(c, s, in);
  EXPECT_EQ(at_bounds.theta_hat_dot(0), 0.0);
  EXPECT_EQ(at_bounds.theta_hat_dot(1), 0.0);
  s.theta_hat = Eigen::Vector2d(4.5, 1.1);
  const ArcChannelOutput inward = EvaluateArcChannel(c, s, in);
  EXPECT_NEAR(inward.theta_hat_dot(0), 0.078, kTol);
  EXPECT_NEAR(inward.theta_hat_dot(1), -0.013, kTol);
}

TEST(EvaluateArcChannel, RobustSwitchOffRemovesOnlyUr) {
  ArcChannelConfig c = ManipulatorConfig();
  ArcChannelState s;
  s.theta_hat = Eigen::Vector2d(5.25, 0.95);
  ArcChannelInput in;
  in.z1 = 0.02;
  in.z2 = 0.3;
  in.xdd_d = 1.0;
  in.phi_model = Eigen::Vector2d(0.4, -0.1);
  in.phi_adapt = Eigen::Vector2d(0.2, -0.1);
  in.delta = 1.0;
  const ArcChannelOutput on = EvaluateArcChannel(c, s, in);
  c.robust_term = false;
  const ArcChannelOutput off = EvaluateArcChannel(c, s, in);
  EXPECT_NE(on.u_r, 0.0);
  EXPECT_EQ(off.u_r, 0.0);
  EXPECT_EQ(off.u_m, on.u_m);
  EXPECT_EQ(off.u_s, on.u_s);
  EXPECT_EQ(off.u, off.u_m + off.u_s);
  EXPECT_EQ(off.rho, on.rho);  // still reported
  EXPECT_EQ(off.theta_hat_dot, on.theta_hat_dot);
}

TEST(EvaluateArcChannel, AdaptationSwitchOffFreezesEstimates) {
  ArcChannelConfig c = ManipulatorConfig();
  c.input_gain_uncertain = true;
  c.theta_u_min = 0.9;
  c.theta_u_max = 1.1;
  c.gamma_u = 10.0;
  ArcChannelState s;
  s.theta_hat = Eigen::Vector2d(5.25, 0.95);
  s.theta_u_hat = 1.0;
  ArcChannelInput in;
  in.z1 = 0.02;
  in.z2 = 0.3;
  in.phi_model = Eigen::Vector2d(0.4, -0.1);
  in.phi_adapt = Eigen::Vector2d(0.2, -0.1);
  in.delta = 1.0;
  const ArcChannelOutput adapting = EvaluateArcChannel(c, s, in);
  EXPECT_NE(adapting.theta_hat_dot.norm(), 0.0);
  EXPECT_NE(adapting.theta_u_hat_dot, 0.0);
  c.adaptation = false;
  const ArcChannelOutput frozen = EvaluateArcChannel(c, s, in);
  EXPECT_EQ(frozen.theta_hat_dot.norm(), 0.0);
  EXPECT_EQ(frozen.theta_u_hat_dot, 0.0);
  EXPECT_EQ(frozen.u, adapting.u);  // the control itself is unchanged
  // Even a stale non-zero rate does not move frozen estimates.
  const ArcChannelState next = AdvanceEstimates(c, s, adapting, 1e-3);
  EXPECT_EQ(next.theta_hat, s.theta_hat);
  EXPECT_EQ(next.theta_u_hat, s.theta_u_hat);
}

TEST(EvaluateArcChannel, InputGainClosedFormCoversTheGainError) {
  ArcChannelConfig c = ManipulatorConfig();
  c.input_gain_uncertain = true;
  c.theta_u_min = 0.8;
  c.theta_u_max = 1.2;
  c.gamma_u = 5.0;
  ArcChannelState s;
  s.theta_hat = Eigen::Vector2d(5.0, 1.0);
  ArcChannelInput in;
  in.z1 = 0.05;
  in.z2 = -0.4;
  in.xdd_d = 3.0;
  in.phi_model = Eigen::Vector2d(0.5, -0.2);
  in.phi_adapt = Eigen::Vector2d(0.5, -0.2);
  in.delta = 0.5;
  in.g_u = 1.5;

  // Hand case: theta_u_hat = 1 gives r = 0.4 and rho = (rho0 + 0.4 |u_m + u_s|) / 0.6.
  s.theta_u_hat = 1.0;
  const ArcChannelOutput o = EvaluateArcChannel(c, s, in);
  const double rho0 = 0.5 + 0.5 * 1.0 + 0.2 * 0.2;
  const double um_us = (3.0 - (0.5 * 5.0 - 0.2)) + (-152.950 * 0.05 - 20.167 * -0.4);
  constexpr double kTol = 1e-12;
  EXPECT_NEAR(o.input_gain_ratio, 0.4, kTol);
  EXPECT_FALSE(o.input_gain_ratio_capped);
  EXPECT_NEAR(o.u_m + o.u_s, um_us, kTol);
  EXPECT_NEAR(o.rho, (rho0 + 0.4 * std::abs(um_us)) / 0.6, kTol);
  EXPECT_NEAR(o.u, o.u_bar / (1.5 * 1.0), kTol);
  EXPECT_NEAR(o.theta_u_hat_dot, 5.0 * 1.5 * o.u * o.eta, kTol);

  // Over random inputs and estimates: rho >= rho0 + r (|u_m + u_s| + |u_r|), and for every
  // true theta_u in the bounds the gain error (g_u u) theta_u_tilde is inside rho - rho0.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> any(-5.0, 5.0);
  for (int k = 0; k < 20000; ++k) {
    in.z1 = 0.1 * any(rng);
    in.z2 = any(rng);
    in.xdd_d = any(rng);
    in.phi_model = Eigen::Vector2d(any(rng), any(rng));
    in.phi_adapt = Eigen::Vector2d(any(rng), any(rng));
    s.theta_u_hat = 0.8 + 0.4 * unit(rng);
    const ArcChannelOutput r = EvaluateArcChannel(c, s, in);
    const double rho0_k = in.delta + std::abs(in.phi_adapt(0)) * 1.0 + std::abs(in.phi_adapt(1)) * 0.2;
    const double ratio = 0.4 / s.theta_u_hat;
    ASSERT_NEAR(r.input_gain_ratio, ratio, kTol);
    const double need = rho0_k + ratio * (std::abs(r.u_m + r.u_s) + std::abs(r.u_r));
    ASSERT_GE(r.rho, need * (1.0 - 1e-12));
    for (double theta_u : {0.8, 1.0, 1.2}) {
      const double gain_error = in.g_u * r.u * (theta_u - s.theta_u_hat);
      ASSERT_LE(std::abs(gain_error), (r.rho - rho0_k) * (1.0 + 1e-12) + 1e-12);
    }
  }

  // Bounds so wide that r would exceed max_input_gain_ratio (spread (1.2 - 0.2) / 0.2 = 5): the
  // general form, r = max(f_max - 1, 1 - f_min) = max(1.2 / 0.5 - 1, 1 - 0.2 / 0.5) = 1.4 and
  // rho = (rho0 + r |u_m + u_s|) / f_min, never capped.
  c.theta_u_min = 0.2;
  s.theta_u_hat = 0.5;
  const ArcChannelOutput wide = EvaluateArcChannel(c, s, in);
  EXPECT_FALSE(wide.input_gain_ratio_capped);
  EXPECT_DOUBLE_EQ(wide.input_gain_ratio, 1.4);
  const double rho0_w = in.delta + std::abs(in.phi_adapt(0)) * 1.0 + std::abs(in.phi_adapt(1)) * 0.2;
  EXPECT_DOUBLE_EQ(wide.rho, (rho0_w + 1.4 * std::abs(wide.u_m + wide.u_s)) / 0.4);
  // The cap remains for a declared cover above it.
  c.input_gain_cover_ratio = 0.95;
  const ArcChannelOutput capped = EvaluateArcChannel(c, s, in);
  EXPECT_TRUE(capped.input_gain_ratio_capped);
  EXPECT_DOUBLE_EQ(capped.input_gain_ratio, c.max_input_gain_ratio);
}

// The instantaneous Lyapunov inequality behind (2.37): for the closed loop of a plant in
// the channel's form, V_dot <= -alpha z^T P z + eps whenever the parameters are in their
// bounds and |Delta| <= delta (no polytopic term: A = A0).
TEST(EvaluateArcChannel, LyapunovDerivativeInequalityHolds) {
  ArcChannelConfig c = ManipulatorConfig();
  c.input_gain_uncertain = true;
  c.theta_u_min = 0.8;
  c.theta_u_max = 1.2;
  c.gamma_u = 1.0;
  // The 6-digit K, P satisfy the decay LMI for alpha only to rounding: certify a smaller one.
  const Eigen::Matrix2d A0 = (Eigen::Matrix2d() << 0, 1, 0, 0).finished();
  const Eigen::Vector2d B0(0, 1);
  const Eigen::Matrix2d Acl = A0 + B0 * c.K;
  const double alpha_cert = 9.99;
  const Eigen::Matrix2d decay = c.P * Acl + Acl.transpose() * c.P + 2 * alpha_cert * c.P;
  ASSERT_LE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(decay).eigenvalues()(1), 0.0);

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> any(-1.0, 1.0);
  int robust_active = 0;
  for (int k = 0; k < 50000; ++k) {
    const double scale = std::pow(10.0, -4.0 + 4.0 * unit(rng));
    ArcChannelInput in;
    in.z1 = scale * any(rng);
    in.z2 = 10.0 * scale * any(rng);
    in.xdd_d = 3.0 * any(rng);
    in.f_known = any(rng);
    in.phi_adapt = Eigen::Vector2d(any(rng), 2.0 * any(rng));
    in.phi_model = in.phi_adapt;  // no polytopic part in this check
    in.delta = 1.0;
    in.g_u = 0.5 + unit(rng);
    ArcChannelState s;
    s.theta_hat = Eigen::Vector2d(4.5 + unit(rng), 0.9 + 0.2 * unit(rng));
    s.theta_u_hat = 0.8 + 0.4 * unit(rng);
    const Eigen::Vector2d theta(4.5 + unit(rng), 0.9 + 0.2 * unit(rng));
    const double theta_u = 0.8 + 0.4 * unit(rng);
    const double Delta = any(rng);

    const ArcChannelOutput o = EvaluateArcChannel(c, s, in);
    // Plant: z2_dot = f_known + phi^T theta + Delta - xdd_d + g_u theta_u u.
    const Eigen::Vector2d z(in.z1, in.z2);
    const double z2_dot =
        in.f_known + in.phi_model.dot(theta) + Delta - in.xdd_d + in.g_u * theta_u * o.u;
    const Eigen::Vector2d z_dot(z(1), z2_dot);
    const double V_dot = z.dot(c.P * z_dot);  // V = z^T P z / 2
    const double zPz = z.dot(c.P * z);
    const double rhs = -alpha_cert * zPz + c.epsilon;
    ASSERT_LE(V_dot, rhs + 1e-12 * (1.0 + std::abs(V_dot))) << "case " << k;
    robust_active += std::abs(o.u_r) > 0.5 * o.rho;
  }
  EXPECT_GT(robust_active, 1000);  // the saturated region of the tanh was exercised
}

TEST(EvaluateArcChannel, MismatchedSizesAndBadInputsAreFlaggedNotThrown) {
  const ArcChannelConfig c = ManipulatorConfig();
  ArcChannelState s;
  s.theta_hat = Eigen::Vector2d(5.0, 1.0);
  ArcChannelInput in;
  in.phi_model = Eigen::Vector3d(1, 2, 3);
  in.phi_adapt = Eigen::Vector2d(1, 2);
  ArcChannelOutput o = EvaluateArcChannel(c, s, in);
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(o.u, 0.0);
  EXPECT_EQ(o.theta_hat_dot.size(), 2);
  EXPECT_EQ(o.theta_hat_dot.norm(), 0.0);

  in.phi_model = Eigen::Vector2d(1, 2);
  in.z1 = std::numeric_limits<double>::quiet_NaN();
  o = EvaluateArcChannel(c, s, in);
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(o.theta_hat_dot.norm(), 0.0);
  EXPECT_EQ(AdvanceEstimates(c, s, o, 1e-3).theta_hat, s.theta_hat);

  in.z1 = 0.0;
  in.delta = -1.0;
  EXPECT_FALSE(EvaluateArcChannel(c, s, in).valid);
  in.delta = 1.0;
  in.g_u = 0.0;
  EXPECT_FALSE(EvaluateArcChannel(c, s, in).valid);
  in.g_u = 1.0;
  EXPECT_TRUE(EvaluateArcChannel(c, s, in).valid);
}

// ---------------------------------------------------------------- bound (2.40) and validation

TEST(ErrorBound, MatchesTheCorrectedFormula) {
  ArcChannelConfig c = ManipulatorConfig();
  c.lambda_min_P = 0.002;
  c.epsilon = 0.05;
  EXPECT_EQ(ErrorBound(c, 0.0), 0.0);
  EXPECT_EQ(ErrorBound(c, -1.0), 0.0);
  // t = 1/(2 alpha): 1 - e^-1.
  EXPECT_NEAR(ErrorBound(c, 0.05), std::sqrt(0.05 / (0.002 * 10.0) * (1.0 - std::exp(-1.0))), 1e-14);
  EXPECT_NEAR(ErrorBound(c, 100.0), std::sqrt(2.5), 1e-14);
  // Small t: sqrt(2 eps t / lambda) (the square root covers the whole product).
  EXPECT_NEAR(ErrorBound(c, 1e-9) / std::sqrt(2 * 0.05 * 1e-9 / 0.002), 1.0, 1e-8);
  EXPECT_NEAR(LyapunovLevelBound(c, 0.05), 0.05 / 10.0 * (1.0 - std::exp(-1.0)), 1e-15);
  EXPECT_EQ(LyapunovLevelBound(c, 0.0), 0.0);
}

TEST(ArcChannelConfig, ValidateNamesTheField) {
  const auto message = [](const ArcChannelConfig& c) {
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  ArcChannelConfig c = ManipulatorConfig();
  EXPECT_EQ(message(c), "no throw");
  ArcChannelConfig bad = c;
  bad.epsilon = 0.0;
  EXPECT_NE(message(bad).find("epsilon"), std::string::npos);
  bad = c;
  bad.theta_max(1) = 0.5;
  EXPECT_NE(message(bad).find("theta_max(1)"), std::string::npos);
  bad = c;
  bad.gamma = Eigen::Vector3d(1, 1, 1);
  EXPECT_NE(message(bad).find("gamma.size()"), std::string::npos);
  bad = c;
  bad.lambda_min_P = 0.01;  // above the true 0.0022: the bound would promise too much
  EXPECT_NE(message(bad).find("lambda_min_P"), std::string::npos);
  bad = c;
  bad.P(1, 1) = -1.0;
  EXPECT_NE(message(bad).find("positive definite"), std::string::npos);
  bad = c;
  bad.input_gain_uncertain = true;
  bad.theta_u_min = -0.1;
  EXPECT_NE(message(bad).find("theta_u_min"), std::string::npos);
  bad.theta_u_min = 1.0;
  bad.max_input_gain_ratio = 1.0;
  EXPECT_NE(message(bad).find("max_input_gain_ratio"), std::string::npos);
}

}  // namespace
}  // namespace arclmi::control
