#pragma once
/// @file
/// The navigation filter's covariance prediction P = F P F^T from the blocks of the error-state
/// transition F (docs/estimation.md, "States and equations" and "Cost").

#include <Eigen/Core>

#include "arclmi/estimation/navigation_filter.hpp"

namespace arclmi::estimation {

/// The error-state transition over one prediction of dt_s [s], F = I + G:
///   dp' = dp + dt dv, dv' = dv + A dtheta + B db_a, dtheta' = dtheta + B db_g,
///   db_gps' = phi db_gps (b_g, b_a, b_h unchanged),
/// with A = -[dv_N]x (dv_N [m/s] the frame's velocity increment in N: A's diagonal is zero) and
/// B = -R_NB dt.
struct ErrorTransition {
  double dt_s = 0.0;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  double phi = 1.0;
};

/// F as a dense 19 x 19 matrix (the reference the structured product is tested against).
[[nodiscard]] ErrorCovariance DenseTransition(const ErrorTransition& f);

/// P = F P F^T in place for a symmetric P, from F's blocks: only the columns and rows F changes,
/// their 3 x 3 blocks at and below the diagonal, the rest mirrored (exactly symmetric).
void PropagateErrorCovariance(const ErrorTransition& f, ErrorCovariance* P);

}  // namespace arclmi::estimation
