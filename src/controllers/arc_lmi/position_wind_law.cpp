// The position channels' wind law; derivation in docs/autopilot.md "Wind in the model".

#include "arclmi/controllers/arc_lmi/position_wind_law.hpp"

#include <algorithm>
#include <cmath>

namespace arclmi::controllers::arc_lmi {

PositionWindLawTerms PositionWindLaw(const PositionWindLawInput& in) {
  const double c2_hat = in.c2_hat_per_m;
  const double v_air = in.v_mps - in.w_hat_mps;
  const double abs_v_air = std::abs(v_air);
  const double v_ref_air = in.v_d_mps - in.w_hat_mps;
  const double cover = in.wind_error_cover_mps;
  const double dc = in.drag_coefficient_cover;
  PositionWindLawTerms t;
  t.f_known_mps2 = -c2_hat * v_ref_air * std::abs(v_ref_air);
  t.phi_w_per_s = 2.0 * c2_hat * std::max(abs_v_air, in.wind_sensitivity_floor_mps);
  // The c2 error on the drag, the linearisation remainder c2 w_tilde^2 (c2 <= (1 + dc) c2_hat),
  // and the cross term 2 (c2 - c2_hat) |v - w_hat| w_tilde of both errors at once.
  t.delta_mps2 = in.delta_mps2 + c2_hat * (dc * v_air * v_air + (1.0 + dc) * cover * cover +
                                           2.0 * dc * abs_v_air * cover);
  // The air's damping of z2 = v - v_d, left in the loop by the compensation at v_d.
  const double z2 = in.v_mps - in.v_d_mps;
  t.delta_mps2 += c2_hat * (abs_v_air + std::abs(v_ref_air)) * std::abs(z2);
  return t;
}

}  // namespace arclmi::controllers::arc_lmi
