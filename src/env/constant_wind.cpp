#include "arclmi/env/constant_wind.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace arclmi::env {

Eigen::Vector3d ConstantWindN(const ConstantWind& wind) {
  if (!std::isfinite(wind.speed_mps) || wind.speed_mps < 0.0) {
    throw std::invalid_argument("constant wind speed_mps = " + std::to_string(wind.speed_mps) +
                                ": allowed value >= 0 [m/s]");
  }
  if (!std::isfinite(wind.from_deg)) {
    throw std::invalid_argument("constant wind from_deg must be finite [deg]");
  }
  const double psi = wind.from_deg * std::numbers::pi / 180.0;
  // The air moves away from where it comes from (wind-models.md §3.1).
  return {-wind.speed_mps * std::cos(psi), -wind.speed_mps * std::sin(psi), 0.0};
}

}  // namespace arclmi::env
