#include "arclmi/control/channel_design.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace arclmi::control {

ArcChannelConfig WithFeedback(ArcChannelConfig base, const Eigen::RowVector2d& K,
                              const Eigen::Matrix2d& P, double alpha_per_s) {
  if (!(alpha_per_s > 0.0) || !std::isfinite(alpha_per_s)) {
    std::ostringstream s;
    s << "WithFeedback: alpha = " << alpha_per_s << " 1/s: must be > 0 and finite";
    throw std::invalid_argument(s.str());
  }
  if (!K.allFinite() || !P.allFinite()) {
    throw std::invalid_argument("WithFeedback: K and P must be finite");
  }
  // Symmetrise away the SDP's rounding before the eigenvalue solve.
  const Eigen::Matrix2d P_sym = 0.5 * (P + P.transpose());
  const double eig_min = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P_sym).eigenvalues()(0);
  if (!(eig_min > 0.0)) {
    std::ostringstream s;
    s << "WithFeedback: lambda_min(P) = " << eig_min << ": P must be positive definite";
    throw std::invalid_argument(s.str());
  }
  base.K = K;
  base.P = P_sym;
  base.alpha = alpha_per_s;
  base.lambda_min_P = eig_min;
  return base;
}

ArcChannelDesign DesignArcChannel(const lmi::PolytopicSystem& system,
                                  const lmi::SynthesisOptions& options,
                                  const ArcChannelConfig& base) {
  system.Validate();
  if (system.n() != 2 || system.m() != 1) {
    std::ostringstream s;
    s << "DesignArcChannel: system is " << system.n() << " states x " << system.m()
      << " inputs: an ARC channel needs n = 2, m = 1";
    throw std::invalid_argument(s.str());
  }
  // B0 and dB are structural (typed in by the designer), so compare exactly.
  if (system.B0(0, 0) != 0.0 || system.B0(1, 0) != 1.0) {
    throw std::invalid_argument("DesignArcChannel: B0 must be [0; 1] (the input enters z2_dot)");
  }
  for (std::size_t i = 0; i < system.uncertain.size(); ++i) {
    const auto& dB = system.uncertain[i].dB;
    if (dB.size() != 0 && !dB.isZero(0.0)) {
      throw std::invalid_argument("DesignArcChannel: uncertain[" + std::to_string(i) +
                                  "].dB must be zero (an uncertain input gain belongs in "
                                  "ArcChannelConfig::theta_u, Remark 2.2.1)");
    }
  }

  ArcChannelDesign design;
  design.config = base;
  design.synthesis = lmi::SynthesizeStateFeedback(system, options);
  if (!design.synthesis.ok()) {
    design.reason = std::string("LMI synthesis ") + lmi::ToString(design.synthesis.status) + ": " +
                    design.synthesis.reason;
    return design;
  }
  const Eigen::RowVector2d K = design.synthesis.K;
  const Eigen::Matrix2d P = design.synthesis.P;
  design.config = WithFeedback(base, K, P, options.alpha);
  return design;
}

}  // namespace arclmi::control
