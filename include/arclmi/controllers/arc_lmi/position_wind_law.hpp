#pragma once
/// @file
/// The position channels' wind law (docs/autopilot.md "Wind in the model"): the drag on the
/// air-relative velocity, N'' = ... - c2 g(Ndot - w), g(x) = x |x|, with theta = [w] the wind
/// along the axis and c2_hat = k_s,nominal c1_hat tied to the mass estimate. Pure arithmetic,
/// one axis at a time, so the equations can be checked on their own.

namespace arclmi::controllers::arc_lmi {

/// One axis (N or E) of the position law at one step.
struct PositionWindLawInput {
  double v_mps = 0.0;                   ///< [m/s] measured ground velocity along the axis
  double v_d_mps = 0.0;                 ///< [m/s] reference velocity along the axis
  double w_hat_mps = 0.0;               ///< [m/s] wind estimate along the axis (theta_hat)
  double c2_hat_per_m = 0.0;            ///< [1/m] drag coefficient estimate k_s,nominal c1_hat
  double delta_mps2 = 0.0;              ///< [m/s^2] the declared |Delta_N| bound (unmodelled rest)
  double drag_coefficient_cover = 0.0;  ///< [-] |c2 - c2_hat| <= cover c2_hat
  double wind_error_cover_mps = 0.0;    ///< [m/s] |w - w_hat| the robust term covers
  double wind_sensitivity_floor_mps = 0.0;  ///< [m/s] floor on |v - w_hat| in the regressor
};

/// The channel-law inputs the wind model gives one axis.
struct PositionWindLawTerms {
  /// [m/s^2] f_known = -c2_hat g(v_d - w_hat): the drag compensated at the reference velocity,
  /// so the rest -c2 (g(v - w) - g(v_d - w)), the air's damping of the error, stays in the loop.
  double f_known_mps2 = 0.0;
  /// [1/s] phi_w = 2 c2_hat max(|v - w_hat|, floor): the sensitivity d(-c2 g(v - w))/dw at
  /// w = w_hat, floored so that zero air speed is no rest point of the adaptation.
  double phi_w_per_s = 0.0;
  /// [m/s^2] the Delta bound: delta + c2_hat (drag_cover (v - w_hat)^2 + (1 + drag_cover)
  /// cover_w^2 + 2 drag_cover |v - w_hat| cover_w) + c2_hat (|v - w_hat| + |v_d - w_hat|)
  /// |v - v_d|: the c2 error, the linearisation remainder, the two errors' cross term, and the
  /// air's damping bounded by |g(a) - g(b)| <= (|a| + |b|) |a - b|.
  double delta_mps2 = 0.0;
};

[[nodiscard]] PositionWindLawTerms PositionWindLaw(const PositionWindLawInput& in);

}  // namespace arclmi::controllers::arc_lmi
