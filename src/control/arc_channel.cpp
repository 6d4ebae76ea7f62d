#include "arclmi/control/arc_channel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace arclmi::control {

namespace {

[[noreturn]] void Fail(const std::string& field, double value, const std::string& allowed) {
  std::ostringstream s;
  s << "ArcChannelConfig." << field << " = " << value << ": must be " << allowed;
  throw std::invalid_argument(s.str());
}

void RequireFinite(const std::string& field, double value) {
  if (!std::isfinite(value)) Fail(field, value, "finite");
}

// K, P, alpha, lambda_min(P), epsilon, kappa: the design's numbers.
void ValidateDesign(const ArcChannelConfig& c) {
  const auto& K = c.K;
  const auto& P = c.P;
  for (int j = 0; j < 2; ++j) RequireFinite("K(" + std::to_string(j) + ")", K(j));
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      RequireFinite("P(" + std::to_string(i) + "," + std::to_string(j) + ")", P(i, j));
    }
  }
  // P comes from an SDP: symmetric to solver accuracy, not bit for bit.
  constexpr double kSymmetryTol = 1e-9;
  if (std::abs(P(0, 1) - P(1, 0)) > kSymmetryTol * (1.0 + P.cwiseAbs().maxCoeff())) {
    Fail("P(0,1) - P(1,0)", P(0, 1) - P(1, 0), "0 (P symmetric)");
  }
  const double eig_min = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues()(0);
  if (!(eig_min > 0.0)) Fail("lambda_min(P)", eig_min, "> 0 (P positive definite)");
  if (!(c.alpha > 0.0) || !std::isfinite(c.alpha)) Fail("alpha", c.alpha, "> 0 and finite [1/s]");
  if (!(c.lambda_min_P > 0.0)) Fail("lambda_min_P", c.lambda_min_P, "> 0");
  // A value above the true eigenvalue would make ErrorBound() promise too much.
  constexpr double kEigRelTol = 1e-9;
  if (c.lambda_min_P > eig_min * (1.0 + kEigRelTol)) {
    Fail("lambda_min_P", c.lambda_min_P,
         "<= the smallest eigenvalue of P (" + std::to_string(eig_min) + ")");
  }
  if (!(c.epsilon > 0.0) || !std::isfinite(c.epsilon)) {
    Fail("epsilon", c.epsilon, "> 0 and finite");
  }
  if (!(c.kappa > 0.0) || !std::isfinite(c.kappa)) Fail("kappa", c.kappa, "> 0 and finite");
}

// The parameter box [theta_min, theta_max], Gamma and the robust term's cover.
void ValidateParameterBox(const ArcChannelConfig& c) {
  const auto& theta_min = c.theta_min;
  const auto& theta_max = c.theta_max;
  const auto& gamma = c.gamma;
  const auto& robust_cover = c.robust_cover;
  const auto p = theta_min.size();
  if (theta_max.size() != p) {
    Fail("theta_max.size()", static_cast<double>(theta_max.size()),
         "theta_min.size() = " + std::to_string(p));
  }
  if (gamma.size() != p) {
    Fail("gamma.size()", static_cast<double>(gamma.size()),
         "theta_min.size() = " + std::to_string(p));
  }
  for (Eigen::Index i = 0; i < p; ++i) {
    // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "(" + std::string.
    std::string idx = "(";
    idx += std::to_string(i);
    idx += ")";
    RequireFinite("theta_min" + idx, theta_min(i));
    RequireFinite("theta_max" + idx, theta_max(i));
    if (theta_max(i) < theta_min(i)) {
      Fail("theta_max" + idx, theta_max(i),
           ">= theta_min" + idx + " = " + std::to_string(theta_min(i)));
    }
    if (!(gamma(i) > 0.0) || !std::isfinite(gamma(i))) Fail("gamma" + idx, gamma(i), "> 0");
    if (robust_cover.size() == p &&
        !(robust_cover(i) >= 0.0 && robust_cover(i) <= theta_max(i) - theta_min(i))) {
      Fail("robust_cover" + idx, robust_cover(i),
           "in [0, theta_max - theta_min = " + std::to_string(theta_max(i) - theta_min(i)) + "]");
    }
  }
  if (robust_cover.size() != 0 && robust_cover.size() != p) {
    Fail("robust_cover.size()", static_cast<double>(robust_cover.size()),
         "0 (the whole box) or theta_min.size() = " + std::to_string(p));
  }
}

// The bounds and gain of an uncertain input gain (checked only when it is uncertain).
void ValidateInputGain(const ArcChannelConfig& c) {
  if (!c.input_gain_uncertain) return;
  RequireFinite("theta_u_max", c.theta_u_max);
  if (!(c.theta_u_min > 0.0) || !std::isfinite(c.theta_u_min)) {
    Fail("theta_u_min", c.theta_u_min, "> 0 (the input gain must keep its sign)");
  }
  if (c.theta_u_max < c.theta_u_min) {
    Fail("theta_u_max", c.theta_u_max, ">= theta_u_min = " + std::to_string(c.theta_u_min));
  }
  if (!(c.gamma_u >= 0.0) || !std::isfinite(c.gamma_u)) Fail("gamma_u", c.gamma_u, ">= 0");
  if (!(c.max_input_gain_ratio > 0.0 && c.max_input_gain_ratio < 1.0)) {
    Fail("max_input_gain_ratio", c.max_input_gain_ratio, "in (0, 1)");
  }
  if (!(c.input_gain_cover_ratio >= 0.0 && c.input_gain_cover_ratio < 1.0)) {
    Fail("input_gain_cover_ratio", c.input_gain_cover_ratio, "in [0, 1) (0: the box)");
  }
}

}  // namespace

void ArcChannelConfig::Validate() const {
  ValidateDesign(*this);
  ValidateParameterBox(*this);
  ValidateInputGain(*this);
}

double ErrorBound(const ArcChannelConfig& config, double t_s) {
  if (!(t_s > 0.0)) return 0.0;
  // -expm1(-x) = 1 - exp(-x) without cancellation for small t.
  const double growth = -std::expm1(-2.0 * config.alpha * t_s);
  return std::sqrt(config.epsilon / (config.lambda_min_P * config.alpha) * growth);
}

double LyapunovLevelBound(const ArcChannelConfig& config, double t_s) {
  if (!(t_s > 0.0)) return 0.0;
  return config.epsilon / config.alpha * -std::expm1(-2.0 * config.alpha * t_s);
}

void EvaluateArcChannelInto(const ArcChannelConfig& config, const ArcChannelState& state,
                            const ArcChannelInput& input, ArcChannelOutput* out) {
  *out = ArcChannelOutput{};
  const Eigen::Index p = config.theta_min.size();
  if (state.theta_hat.size() != p || input.phi_model.size() != p || input.phi_adapt.size() != p ||
      config.theta_max.size() != p || config.gamma.size() != p) {
    out->theta_hat_dot = ParamVector::Zero(p);
    out->valid = false;  // sizes disagree: a wiring bug; command nothing rather than read past ends
    return;
  }
  // The channel sizes in use (quadrotor 1 and 3, manipulator 2) get unrolled loops.
  switch (p) {
    case 1:
      return EvaluateArcChannelFixed<1>(config, state, input, out);
    case 2:
      return EvaluateArcChannelFixed<2>(config, state, input, out);
    case 3:
      return EvaluateArcChannelFixed<3>(config, state, input, out);
    default:
      return EvaluateArcChannelFixed<0>(config, state, input, out);
  }
}

ArcChannelOutput EvaluateArcChannel(const ArcChannelConfig& config, const ArcChannelState& state,
                                    const ArcChannelInput& input) {
  ArcChannelOutput out;
  EvaluateArcChannelInto(config, state, input, &out);
  return out;
}

ArcChannelState AdvanceEstimates(const ArcChannelConfig& config, const ArcChannelState& state,
                                 const ArcChannelOutput& output, double dt_s) {
  ArcChannelState next = state;
  AdvanceEstimatesInPlace(config, output, dt_s, &next);
  return next;
}

namespace {

template <int kP>
void AdvanceImpl(const ArcChannelConfig& config, const ArcChannelOutput& output, double dt_s,
                 ArcChannelState* state) {
  const Eigen::Index p = kP > 0 ? kP : config.theta_min.size();
  for (Eigen::Index i = 0; i < p; ++i) {
    const double rate = output.theta_hat_dot(i);
    if (!std::isfinite(rate)) continue;
    // Forward Euler, then the clamp of errata item 8 (one step can overshoot a bound).
    state->theta_hat(i) =
        std::clamp(state->theta_hat(i) + dt_s * rate, config.theta_min(i), config.theta_max(i));
  }
  if (config.input_gain_uncertain && std::isfinite(output.theta_u_hat_dot)) {
    state->theta_u_hat = std::clamp(state->theta_u_hat + dt_s * output.theta_u_hat_dot,
                                    config.theta_u_min, config.theta_u_max);
  }
}

}  // namespace

void AdvanceEstimatesInPlace(const ArcChannelConfig& config, const ArcChannelOutput& output,
                             double dt_s, ArcChannelState* state) {
  const Eigen::Index p = config.theta_min.size();
  if (!config.adaptation || !(dt_s > 0.0) || !std::isfinite(dt_s) || state->theta_hat.size() != p ||
      output.theta_hat_dot.size() != p || config.theta_max.size() != p) {
    return;
  }
  switch (p) {  // unrolled loops for the sizes in use, as in EvaluateArcChannelInto
    case 1:
      return AdvanceEstimatesFixed<1>(config, output, dt_s, state);
    case 2:
      return AdvanceEstimatesFixed<2>(config, output, dt_s, state);
    case 3:
      return AdvanceEstimatesFixed<3>(config, output, dt_s, state);
    default:
      return AdvanceImpl<0>(config, output, dt_s, state);
  }
}

}  // namespace arclmi::control
