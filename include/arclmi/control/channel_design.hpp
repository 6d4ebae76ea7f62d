#pragma once
/// @file
/// Design of the feedback part of an ARC-LMI channel (thesis Section 2.2, (2.25)-(2.27)):
/// solve Lemma 2.1.1 for the channel's polytopic error dynamics and copy K, P, alpha and
/// lambda_min(P) into an ArcChannelConfig.

#include <string>

#include <Eigen/Core>

#include "arclmi/control/arc_channel.hpp"
#include "arclmi/lmi/synthesis.hpp"

namespace arclmi::control {

/// A designed channel: the synthesis (with its verification) and the config built from it.
struct ArcChannelDesign {
  lmi::SynthesisResult synthesis;
  /// The base config with K, P, alpha, lambda_min_P replaced; unchanged unless ok().
  ArcChannelConfig config;
  std::string reason;  ///< why the design failed; empty when ok()
  [[nodiscard]] bool ok() const { return synthesis.ok() && reason.empty(); }
};

/// Returns `base` with the feedback of (2.25): u_s = K z, V = z^T P z / 2 decaying at
/// `alpha_per_s` [1/s]; lambda_min_P is computed from P. Throws std::invalid_argument if P is
/// not symmetric positive definite or alpha_per_s <= 0.
[[nodiscard]] ArcChannelConfig WithFeedback(ArcChannelConfig base, const Eigen::RowVector2d& K,
                                            const Eigen::Matrix2d& P, double alpha_per_s);

/// Solves Lemma 2.1.1 (lmi::SynthesizeStateFeedback) for `system` and builds the channel
/// config from `base`. The channel law assumes the input enters z2_dot with unit gain after
/// the division by g (2.24), so `system` must have n = 2, m = 1, B0 = [0; 1] and no dB;
/// otherwise std::invalid_argument is thrown (as it is for a malformed system). An infeasible
/// or unverified synthesis is a result (ok() false, reason set), not an exception.
[[nodiscard]] ArcChannelDesign DesignArcChannel(const lmi::PolytopicSystem& system,
                                                const lmi::SynthesisOptions& options,
                                                const ArcChannelConfig& base);

}  // namespace arclmi::control
