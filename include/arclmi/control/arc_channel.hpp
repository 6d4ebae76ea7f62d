#pragma once
/// @file
/// The ARC-LMI law for one uncertain second-order channel (thesis Section 2.2):
///   z1_dot = z2,  z2_dot = f_known + phi^T theta + Delta - xdd_d + g_u theta_u u,
///   u   = (g_u theta_u_hat)^-1 (u_m + u_s + u_r)                           (2.34), Remark 2.2.1
///   u_m = xdd_d - f_known - phi_model^T theta_hat                          (2.23)
///   u_s = K z, K = L S^-1 from Lemma 2.1.1 (thesis sign, errata item 3)    (2.24)
///   u_r = -rho tanh(kappa rho eta / eps), eta = p12 z1 + p22 z2           (2.29)-(2.32)
///   theta_hat_dot = Proj(Gamma phi_adapt eta)                              (2.35), (2.20)
/// The same law, with two switches, is the thesis's "direct adaptive" (no u_r) and
/// "deterministic robust" (estimates frozen) comparison controllers.
/// Pure functions of (config, state, input): no I/O, no hidden state; never throws on the
/// flight path (Validate() is the one place that throws).
///
/// Sign conventions (derived in arc_channel.cpp):
///   theta_tilde = theta - theta_hat, so the closed loop is
///   z2_dot = u_s + u_r + phi_model^T theta_tilde + Delta   (known input gain), and with
///   g = g_u theta_u:  g u = u_bar + (g_u u) theta_u_tilde, i.e. the input-gain regressor is
///   phi_u = g_u u and theta_u_hat_dot = Proj(gamma_u g_u u eta).
/// The part of phi_model^T theta_tilde that is not phi_adapt^T theta_tilde must be covered by
/// the polytope the gain K was synthesised for (e.g. (2.52) for the manipulator).
/// With an uncertain input gain (errata item 9) rho is taken in closed form,
///   r = min((theta_u_max - theta_u_min) / theta_u_hat, max_input_gain_ratio),
///   rho = (rho0 + r |u_m + u_s|) / (1 - r),  rho0 = delta + |phi_adapt|^T (theta_max - theta_min),
/// which satisfies rho >= rho0 + r (|u_m + u_s| + |u_r|) because |u_r| <= rho. The guarantee
/// needs the cap inactive: (theta_u_max - theta_u_min) / theta_u_min < max_input_gain_ratio
/// (ArcChannelOutput::input_gain_ratio_capped reports when it is not). A wider box (and no
/// declared cover) takes the form that holds for any box with theta_u_min > 0:
///   r = max(f_max - 1, 1 - f_min),  rho = (rho0 + r |u_m + u_s|) / f_min,
///   f = theta_u / theta_u_hat in [f_min, f_max] (SetRobustBound derives it).

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "arclmi/control/tanh.hpp"

namespace arclmi::control {

/// kappa of (2.32): the smallest 4-digit value with max_y y (1 - tanh y) <= kappa.
inline constexpr double kKappa = 0.2785;

/// The largest number p of adapted parameters a channel may have. The quadrotor's attitude
/// channels have 3, the manipulator 2; 6 leaves room without costing the 1 kHz loop anything.
inline constexpr int kMaxParams = 6;

/// A parameter-sized vector (size p <= kMaxParams, set at run time) stored inline: copying,
/// resizing or returning one never touches the heap, so the flight path is allocation-free.
/// Resizing beyond kMaxParams is a precondition violation (Validate() reports it for configs).
using ParamVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParams, 1>;

struct ArcChannelConfig {
  Eigen::RowVector2d K = Eigen::RowVector2d::Zero();  ///< u_s = K z
  Eigen::Matrix2d P = Eigen::Matrix2d::Identity();    ///< Lyapunov matrix P = S^-1
  double alpha = 1.0;                                 ///< [1/s] decay rate K was designed for
  double lambda_min_P = 1.0;  ///< smallest eigenvalue of P, for the bound (2.40)
  double epsilon = 1.0;       ///< eps of (2.33): bound on eta (rho sgn - S(rho sgn))
  double kappa = kKappa;

  ParamVector theta_min;  ///< lower bounds of theta (size p <= kMaxParams)
  ParamVector theta_max;  ///< upper bounds of theta (size p)
  ParamVector gamma;      ///< diagonal of Gamma (size p), > 0
  /// The estimate error rho covers per parameter (size p), or empty: the whole box
  /// theta_max - theta_min (the thesis). A smaller cover declares the estimate error bounded
  /// by it (e.g. a wind estimate whose box is the largest wind but whose error, once adapted,
  /// is the wind's variation): the transient bound then assumes |theta_tilde_i| <= cover_i.
  ParamVector robust_cover;

  /// Remark 2.2.1: g = g_u theta_u with theta_u uncertain in [theta_u_min, theta_u_max].
  /// When false, theta_u_hat is ignored and u = u_bar / g_u.
  bool input_gain_uncertain = false;
  double theta_u_min = 1.0;
  double theta_u_max = 1.0;
  double gamma_u = 0.0;
  /// Cap on r = (theta_u_max - theta_u_min) / theta_u_hat in the closed form of rho that
  /// breaks its dependence on u (errata item 9): rho = (rho0 + r |u_m + u_s|) / (1 - r).
  double max_input_gain_ratio = 0.9;
  /// r the robust term covers, declared (0: the box, r = (theta_u_max - theta_u_min) /
  /// theta_u_hat): an input-gain estimate taken from elsewhere (the position channels' 1/m is
  /// the altitude channel's) with a declared relative error. The transient bound then assumes
  /// |theta_u_tilde| <= r theta_u_hat.
  double input_gain_cover_ratio = 0.0;

  bool robust_term = true;  ///< false: u_r = 0 ("direct adaptive")
  bool adaptation = true;   ///< false: estimates frozen ("deterministic robust")

  /// Throws std::invalid_argument naming the field and its allowed range.
  void Validate() const;
};

/// What the channel carries from step to step: its parameter estimates.
struct ArcChannelState {
  ParamVector theta_hat;     ///< size p, inside [theta_min, theta_max]
  double theta_u_hat = 1.0;  ///< estimate of the input gain (1 if known)
};

/// The signals of one evaluation, supplied by the plant-specific wrapper.
struct ArcChannelInput {
  double z1 = 0.0;        ///< x1 - x_d
  double z2 = 0.0;        ///< x2 - xdot_d
  double xdd_d = 0.0;     ///< desired acceleration
  double f_known = 0.0;   ///< known part of the drift
  ParamVector phi_model;  ///< regressor used in u_m (size p)
  ParamVector
      phi_adapt;  ///< regressor of the non-polytopic remainder, used in rho and adaptation (size p)
  double delta = 0.0;  ///< bound on |Delta| (2.7)
  double g_u = 1.0;    ///< known input function, nonzero
};

struct ArcChannelOutput {
  double u = 0.0;      ///< control input
  double u_bar = 0.0;  ///< u_m + u_s + u_r
  double u_m = 0.0;
  double u_s = 0.0;
  double u_r = 0.0;
  double rho = 0.0;
  double eta = 0.0;
  ParamVector theta_hat_dot;  ///< projected rates (zero when adaptation is off)
  double theta_u_hat_dot = 0.0;
  /// r of the closed-form rho (errata item 9); 0 when the input gain is known.
  double input_gain_ratio = 0.0;
  /// True when r hit max_input_gain_ratio: rho then no longer bounds the input-gain error.
  bool input_gain_ratio_capped = false;
  /// False when the input was unusable: vector sizes disagree with the config (then every
  /// output is zero), delta < 0, g_u theta_u_hat = 0, or a non-finite result. When false the
  /// rates are zero, so AdvanceEstimates() keeps the estimates.
  bool valid = true;
};

/// Evaluates the law at one instant.
[[nodiscard]] ArcChannelOutput EvaluateArcChannel(const ArcChannelConfig& config,
                                                  const ArcChannelState& state,
                                                  const ArcChannelInput& input);

/// The same evaluation written into `*out` (every field overwritten): what a 1 kHz loop calls,
/// so the result is not copied out of a temporary. Bit-identical to EvaluateArcChannel().
void EvaluateArcChannelInto(const ArcChannelConfig& config, const ArcChannelState& state,
                            const ArcChannelInput& input, ArcChannelOutput* out);

/// One forward-Euler step of the estimates over dt, then a clamp into [theta_min, theta_max]
/// (errata item 8: a fixed step can overshoot a bound by one step).
[[nodiscard]] ArcChannelState AdvanceEstimates(const ArcChannelConfig& config,
                                               const ArcChannelState& state,
                                               const ArcChannelOutput& output, double dt_s);
/// The same step applied to `state` in place (what a 1 kHz loop calls: no copy of the state).
void AdvanceEstimatesInPlace(const ArcChannelConfig& config, const ArcChannelOutput& output,
                             double dt_s, ArcChannelState* state);

/// Discontinuous projection (2.20) with the bounds theta_min/theta_max (errata item 6) and
/// >= / <= switching (errata item 8).
[[nodiscard]] inline double ProjectRate(double theta_hat, double rate, double theta_min,
                                        double theta_max) {
  // (2.20) with >= / <= (errata item 8): after a clamp the estimate sits exactly on the
  // bound, and a discrete step may even leave it a rounding error outside.
  if (theta_hat >= theta_max && rate > 0.0) return 0.0;
  if (theta_hat <= theta_min && rate < 0.0) return 0.0;
  return rate;
}

/// u_r = -rho tanh(kappa rho eta / eps) (2.32).
[[nodiscard]] inline double SmoothedRobustTerm(double rho, double eta, double epsilon,
                                               double kappa = kKappa) {
  // (2.32): S(rho sgn eta) = rho tanh(kappa rho eta / eps); u_r = -S (2.28). Tanh: within
  // 1e-15 of std::tanh with (2.33) kept (control/tanh.hpp).
  return -rho * Tanh(kappa * rho * eta / epsilon);
}

/// The estimate error of parameter i that rho covers: robust_cover(i) when given, else the
/// projection box theta_max(i) - theta_min(i).
[[nodiscard]] inline double CoveredError(const ArcChannelConfig& config, Eigen::Index i) {
  return config.robust_cover.size() == config.theta_min.size()
             ? config.robust_cover(i)
             : config.theta_max(i) - config.theta_min(i);
}

/// rho of (2.31) from rho0 and, for an uncertain input gain, Remark 2.2.1 (errata item 9): sets
/// out.rho and out.input_gain_ratio(_capped); needs out.u_m and out.u_s. Shared by both laws.
inline void SetRobustBound(const ArcChannelConfig& config, double theta_u_hat, double rho0,
                           ArcChannelOutput& out) {
  if (config.input_gain_uncertain) {
    // With u = u_bar / (g_u theta_u_hat),
    //   g_u theta_u u = u_bar + (g_u u) theta_u_tilde,   theta_u_tilde = theta_u - theta_u_hat,
    // so the extra uncertainty is |g_u u| |theta_u_tilde| <= r |u_m + u_s + u_r| with
    // r = (theta_u_max - theta_u_min) / theta_u_hat. Using |u_r| <= rho,
    //   rho >= rho0 + r (|u_m + u_s| + rho)  <=>  rho >= (rho0 + r |u_m + u_s|) / (1 - r).
    if (config.input_gain_cover_ratio == 0.0 &&
        !((config.theta_u_max - config.theta_u_min) / config.theta_u_min <
          config.max_input_gain_ratio)) {
      // A box wider than that closed form holds for (docs/autopilot.md "Model mismatch"): with
      // f = theta_u / theta_u_hat in [f_min, f_max], g_u theta_u u = f u_bar, so the error is
      // f u_r + h, h = (f - 1)(u_m + u_s) + d, |h| <= rho0 + r |u_m + u_s|,
      // r = max(f_max - 1, 1 - f_min). As eta u_r <= 0 and f >= f_min > 0,
      //   eta (f u_r + h) <= f_min (eta u_r + |eta| |h| / f_min) <= f_min eps <= eps
      // for rho = (rho0 + r |u_m + u_s|) / f_min (f_min <= 1: theta_u_hat in the box).
      const double f_min = config.theta_u_min / theta_u_hat;
      const double f_max = config.theta_u_max / theta_u_hat;
      out.input_gain_ratio = std::max(f_max - 1.0, 1.0 - f_min);
      out.input_gain_ratio_capped = false;
      out.rho = (rho0 + out.input_gain_ratio * std::abs(out.u_m + out.u_s)) / f_min;
      return;
    }
    const double r_raw = config.input_gain_cover_ratio > 0.0
                             ? config.input_gain_cover_ratio
                             : (config.theta_u_max - config.theta_u_min) / theta_u_hat;
    out.input_gain_ratio = std::min(r_raw, config.max_input_gain_ratio);
    out.input_gain_ratio_capped = r_raw > config.max_input_gain_ratio;
    out.rho =
        (rho0 + out.input_gain_ratio * std::abs(out.u_m + out.u_s)) / (1.0 - out.input_gain_ratio);
  } else {
    out.input_gain_ratio = 0.0;
    out.input_gain_ratio_capped = false;
    out.rho = rho0;
  }
}

/// EvaluateArcChannelInto() for a channel whose size p = kP (1..3) is known at compile time:
/// the loops unroll and, being inline, a controller's channels are scheduled together. kP = 0
/// takes p from config.theta_min at run time (EvaluateArcChannelInto() for p > 3). The dot
/// product is summed left to right, which for p <= 3 is the order of Eigen's dot() on
/// ParamVector, and is Eigen's dot() for kP = 0: bit-identical whichever path. Precondition
/// (not checked): every vector of config, state and input has size p, as a controller that
/// built them guarantees; EvaluateArcChannelInto() checks and dispatches here.
///
/// It runs in three phases, which a controller may call itself to put the robust terms (a tanh
/// each, the longest latency of the law) of two independent channels side by side:
/// ArcChannelFixedBegin (everything up to rho), ArcChannelRobustTerm (u_r), ArcChannelFixedEnd
/// (u and the adaptation rates). Only the last reads input.g_u, so a channel whose input
/// function comes from another channel (the position laws' -T) can begin before it is known.
template <int kP>
inline void ArcChannelFixedBegin(const ArcChannelConfig& config, const ArcChannelState& state,
                                 const ArcChannelInput& input, ArcChannelOutput* out_ptr) {
  static_assert(kP >= 0 && kP <= 3, "the summation order is Eigen's only for p <= 3");
  ArcChannelOutput& out = *out_ptr;
  const Eigen::Index p = kP > 0 ? kP : config.theta_min.size();
  out.theta_hat_dot.resize(p);
  for (Eigen::Index i = 0; i < p; ++i) out.theta_hat_dot(i) = 0.0;
  out.theta_u_hat_dot = 0.0;
  const double z1 = input.z1, z2 = input.z2;

  // eta = [0 1] P z (2.29): the Lyapunov gradient along the input direction.
  out.eta = config.P(1, 0) * z1 + config.P(1, 1) * z2;
  // u_m (2.23): feedback-linearising model compensation with the current estimates.
  double model_term;
  if constexpr (kP > 0) {
    model_term = input.phi_model(0) * state.theta_hat(0);
    for (int i = 1; i < kP; ++i) model_term += input.phi_model(i) * state.theta_hat(i);
  } else {
    model_term = input.phi_model.dot(state.theta_hat);
  }
  out.u_m = input.xdd_d - input.f_known - model_term;
  // u_s = +K z (2.25), thesis sign (errata item 3): K has negative entries.
  out.u_s = config.K(0) * z1 + config.K(1) * z2;

  // rho0 (2.31): |phi_adapt|^T (theta_max - theta_min) + delta >= |phi_adapt^T theta_tilde +
  // Delta| (or the declared cover instead of the box).
  double rho0 = input.delta;
  for (Eigen::Index i = 0; i < p; ++i)
    rho0 += std::abs(input.phi_adapt(i)) * CoveredError(config, i);

  SetRobustBound(config, state.theta_u_hat, rho0, out);
}

/// The second phase: u_r (2.32), or 0 without the robust term.
inline void ArcChannelRobustTerm(const ArcChannelConfig& config, ArcChannelOutput* out) {
  out->u_r = config.robust_term
                 ? SmoothedRobustTerm(out->rho, out->eta, config.epsilon, config.kappa)
                 : 0.0;
}

/// The third phase.
template <int kP>
inline void ArcChannelFixedEnd(const ArcChannelConfig& config, const ArcChannelState& state,
                               const ArcChannelInput& input, ArcChannelOutput* out_ptr) {
  ArcChannelOutput& out = *out_ptr;
  const Eigen::Index p = kP > 0 ? kP : config.theta_min.size();
  // Input gain of the plant: g = g_u theta_u (Remark 2.2.1).
  double gain = input.g_u;
  if (config.input_gain_uncertain) gain *= state.theta_u_hat;
  out.u_bar = out.u_m + out.u_s + out.u_r;
  out.u = out.u_bar / gain;  // (2.34) / Remark 2.2.1

  out.valid = std::isfinite(out.u) && std::isfinite(out.rho) && std::isfinite(out.eta) &&
              input.delta >= 0.0 && gain != 0.0;
  if (!config.adaptation || !out.valid) return;  // rates stay zero: estimates protected

  // (2.35) with (2.20): theta_hat_dot = Proj(Gamma phi_adapt eta). From the Lyapunov
  // function V = z^T P z / 2 + theta_tilde^T Gamma^-1 theta_tilde / 2 the cross term is
  // eta phi_adapt^T theta_tilde, and theta_tilde_dot = -theta_hat_dot cancels it.
  bool rates_finite = true;
  for (Eigen::Index i = 0; i < p; ++i) {
    out.theta_hat_dot(i) =
        ProjectRate(state.theta_hat(i), config.gamma(i) * input.phi_adapt(i) * out.eta,
                    config.theta_min(i), config.theta_max(i));
    rates_finite = rates_finite && std::isfinite(out.theta_hat_dot(i));
  }
  if (config.input_gain_uncertain) {
    // Regressor of theta_u_tilde is phi_u = g_u u (above): theta_u_hat_dot = Proj(gamma_u g_u u
    // eta).
    out.theta_u_hat_dot =
        ProjectRate(state.theta_u_hat, config.gamma_u * input.g_u * out.u * out.eta,
                    config.theta_u_min, config.theta_u_max);
  }
  if (!rates_finite || !std::isfinite(out.theta_u_hat_dot)) {
    out.valid = false;
    for (Eigen::Index i = 0; i < p; ++i) out.theta_hat_dot(i) = 0.0;
    out.theta_u_hat_dot = 0.0;
  }
}

template <int kP>
inline void EvaluateArcChannelFixed(const ArcChannelConfig& config, const ArcChannelState& state,
                                    const ArcChannelInput& input, ArcChannelOutput* out) {
  ArcChannelFixedBegin<kP>(config, state, input, out);
  ArcChannelRobustTerm(config, out);
  ArcChannelFixedEnd<kP>(config, state, input, out);
}

/// AdvanceEstimatesInPlace() for a channel of compile-time size kP (1..3), inline. The same
/// arithmetic; the same precondition as EvaluateArcChannelFixed() (sizes kP, not checked).
template <int kP>
inline void AdvanceEstimatesFixed(const ArcChannelConfig& config, const ArcChannelOutput& output,
                                  double dt_s, ArcChannelState* state) {
  if (!config.adaptation || !(dt_s > 0.0) || !std::isfinite(dt_s)) return;
  for (int i = 0; i < kP; ++i) {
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

/// The prescribed bound (2.40), errata item 4:
/// ||z(t)|| <= sqrt(eps / (lambda_min(P) alpha) (1 - exp(-2 alpha t))), valid for z(0) = 0.
[[nodiscard]] double ErrorBound(const ArcChannelConfig& config, double t_s);

/// The level bound behind (2.40), (2.39) times 2: z^T P z <= eps / alpha (1 - exp(-2 alpha t))
/// for z(0) = 0. Tighter than ErrorBound() in every direction but the weakest one of P.
[[nodiscard]] double LyapunovLevelBound(const ArcChannelConfig& config, double t_s);

}  // namespace arclmi::control
