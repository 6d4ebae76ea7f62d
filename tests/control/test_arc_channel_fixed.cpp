// The channel law is evaluated by compile-time-size code for p = 1..3 (EvaluateArcChannelFixed,
// inlined into the autopilot) and by a run-time-size loop otherwise. Both must give what the
// straightforward Eigen formulation of (2.23)-(2.35) gives, bit for bit: the closed-loop logs
// must not change. The oracle below is that formulation (the law as first written, before the
// fixed-size paths), with Eigen's dot() on ParamVector and the law's Tanh (control/tanh.hpp).
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "arclmi/control/arc_channel.hpp"

namespace arclmi::control {
namespace {

ArcChannelOutput Oracle(const ArcChannelConfig& config, const ArcChannelState& state,
                        const ArcChannelInput& input) {
  ArcChannelOutput out;
  const Eigen::Index p = config.theta_min.size();
  out.theta_hat_dot = ParamVector::Zero(p);
  const Eigen::Vector2d z(input.z1, input.z2);
  out.eta = config.P(1, 0) * z(0) + config.P(1, 1) * z(1);
  out.u_m = input.xdd_d - input.f_known - input.phi_model.dot(state.theta_hat);
  out.u_s = config.K.dot(z);
  double rho0 = input.delta;
  for (Eigen::Index i = 0; i < p; ++i) {
    rho0 += std::abs(input.phi_adapt(i)) * (config.theta_max(i) - config.theta_min(i));
  }
  double gain = input.g_u;
  if (config.input_gain_uncertain &&
      (config.theta_u_max - config.theta_u_min) / config.theta_u_min >=
          config.max_input_gain_ratio) {
    // A box wider than errata 9's closed form: rho = (rho0 + r |u_m + u_s|) / f_min.
    const double f_min = config.theta_u_min / state.theta_u_hat;
    const double f_max = config.theta_u_max / state.theta_u_hat;
    out.input_gain_ratio = std::max(f_max - 1.0, 1.0 - f_min);
    out.rho = (rho0 + out.input_gain_ratio * std::abs(out.u_m + out.u_s)) / f_min;
    gain *= state.theta_u_hat;
  } else if (config.input_gain_uncertain) {
    const double r_raw = (config.theta_u_max - config.theta_u_min) / state.theta_u_hat;
    out.input_gain_ratio = std::min(r_raw, config.max_input_gain_ratio);
    out.input_gain_ratio_capped = r_raw > config.max_input_gain_ratio;
    out.rho =
        (rho0 + out.input_gain_ratio * std::abs(out.u_m + out.u_s)) / (1.0 - out.input_gain_ratio);
    gain *= state.theta_u_hat;
  } else {
    out.rho = rho0;
  }
  out.u_r =
      config.robust_term ? -out.rho * Tanh(config.kappa * out.rho * out.eta / config.epsilon) : 0.0;
  out.u_bar = out.u_m + out.u_s + out.u_r;
  out.u = out.u_bar / gain;
  out.valid = std::isfinite(out.u) && std::isfinite(out.rho) && std::isfinite(out.eta) &&
              input.delta >= 0.0 && gain != 0.0;
  if (!config.adaptation || !out.valid) return out;
  for (Eigen::Index i = 0; i < p; ++i) {
    out.theta_hat_dot(i) =
        ProjectRate(state.theta_hat(i), config.gamma(i) * input.phi_adapt(i) * out.eta,
                    config.theta_min(i), config.theta_max(i));
  }
  if (config.input_gain_uncertain) {
    out.theta_u_hat_dot =
        ProjectRate(state.theta_u_hat, config.gamma_u * input.g_u * out.u * out.eta,
                    config.theta_u_min, config.theta_u_max);
  }
  for (Eigen::Index i = 0; i < p; ++i) {
    if (!std::isfinite(out.theta_hat_dot(i))) out.valid = false;
  }
  if (!std::isfinite(out.theta_u_hat_dot)) out.valid = false;
  if (!out.valid) {
    out.theta_hat_dot.setZero();
    out.theta_u_hat_dot = 0.0;
  }
  return out;
}

void ExpectSame(const ArcChannelOutput& a, const ArcChannelOutput& b, const std::string& what) {
  // EXPECT_EQ on doubles: bit-identity is the requirement (NaN never occurs for valid cases).
  EXPECT_EQ(a.u, b.u) << what;
  EXPECT_EQ(a.u_bar, b.u_bar) << what;
  EXPECT_EQ(a.u_m, b.u_m) << what;
  EXPECT_EQ(a.u_s, b.u_s) << what;
  EXPECT_EQ(a.u_r, b.u_r) << what;
  EXPECT_EQ(a.rho, b.rho) << what;
  EXPECT_EQ(a.eta, b.eta) << what;
  ASSERT_EQ(a.theta_hat_dot.size(), b.theta_hat_dot.size()) << what;
  for (Eigen::Index i = 0; i < a.theta_hat_dot.size(); ++i) {
    EXPECT_EQ(a.theta_hat_dot(i), b.theta_hat_dot(i)) << what << " rate " << i;
  }
  EXPECT_EQ(a.theta_u_hat_dot, b.theta_u_hat_dot) << what;
  EXPECT_EQ(a.input_gain_ratio, b.input_gain_ratio) << what;
  EXPECT_EQ(a.input_gain_ratio_capped, b.input_gain_ratio_capped) << what;
  EXPECT_EQ(a.valid, b.valid) << what;
}

TEST(EvaluateArcChannelFixedSizes, AgreeBitForBitWithTheEigenFormulation) {
  std::mt19937 rng(2015);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int p = 1; p <= kMaxParams; ++p) {
    for (int trial = 0; trial < 300; ++trial) {
      ArcChannelConfig c;
      c.K << -20.0 * (1.5 + u(rng)), -8.0 * (1.5 + u(rng));
      c.P << 3.0 + u(rng), 0.4 * u(rng), 0.0, 1.0 + 0.5 * u(rng);
      c.P(1, 0) = c.P(0, 1);
      c.epsilon = 0.1 * (1.5 + u(rng));
      c.theta_min.resize(p);
      c.theta_max.resize(p);
      c.gamma.resize(p);
      ArcChannelState s;
      s.theta_hat.resize(p);
      ArcChannelInput in;
      in.phi_model.resize(p);
      in.phi_adapt.resize(p);
      for (int i = 0; i < p; ++i) {
        c.theta_min(i) = -1.0 + 0.5 * u(rng);
        c.theta_max(i) = 1.0 + 0.5 * u(rng);
        c.gamma(i) = 10.0 * (1.1 + u(rng));
        // Some estimates on a bound, so the projection switches.
        s.theta_hat(i) = trial % 5 == 0 ? c.theta_max(i) : 0.9 * u(rng);
        in.phi_model(i) = 3.0 * u(rng);
        in.phi_adapt(i) = trial % 3 == 0 ? 0.0 : in.phi_model(i);
      }
      c.input_gain_uncertain = trial % 2 == 0;
      c.theta_u_min = 0.5;
      c.theta_u_max = 0.5 + 0.4 * (1.0 + u(rng));  // sometimes beyond the ratio cap
      c.gamma_u = 5.0;
      s.theta_u_hat = 0.5 + 0.3 * (1.0 + u(rng));
      c.robust_term = trial % 7 != 1;
      c.adaptation = trial % 11 != 2;
      in.z1 = 0.3 * u(rng);
      in.z2 = u(rng);
      in.xdd_d = 2.0 * u(rng);
      in.f_known = 9.81 * u(rng);
      in.delta = 2.0 * (1.0 + u(rng));
      in.g_u = trial % 13 == 4 ? 0.0 : 1.0 + u(rng);  // g_u = 0 is flagged invalid
      const std::string what = "p = " + std::to_string(p) + ", trial " + std::to_string(trial);
      const ArcChannelOutput expected = Oracle(c, s, in);
      ExpectSame(EvaluateArcChannel(c, s, in), expected, what);
      ArcChannelOutput into;
      into.u = std::numeric_limits<double>::quiet_NaN();  // stale contents must be overwritten
      into.input_gain_ratio_capped = true;
      EvaluateArcChannelInto(c, s, in, &into);
      ExpectSame(into, expected, what + " (Into)");
      // The estimate step: the in-place form against AdvanceEstimates on a copy by hand.
      ArcChannelState a = s, b = s;
      AdvanceEstimatesInPlace(c, expected, 1e-3, &a);
      if (c.adaptation) {
        for (int i = 0; i < p; ++i) {
          b.theta_hat(i) = std::clamp(b.theta_hat(i) + 1e-3 * expected.theta_hat_dot(i),
                                      c.theta_min(i), c.theta_max(i));
        }
        if (c.input_gain_uncertain) {
          b.theta_u_hat = std::clamp(b.theta_u_hat + 1e-3 * expected.theta_u_hat_dot, c.theta_u_min,
                                     c.theta_u_max);
        }
      }
      for (int i = 0; i < p; ++i) EXPECT_EQ(a.theta_hat(i), b.theta_hat(i)) << what;
      EXPECT_EQ(a.theta_u_hat, b.theta_u_hat) << what;
    }
  }
}

}  // namespace
}  // namespace arclmi::control
