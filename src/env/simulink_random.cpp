#include "arclmi/env/simulink_random.hpp"

#include <cmath>

namespace arclmi::env {

std::uint32_t SimulinkSeedToState(double seed) {
  // Simulink's RandomNumber initialisation, in unsigned 32-bit arithmetic (wind-models.md §1.6).
  double tmp = std::fmod(std::floor(seed), 4294967296.0);
  if (tmp < 0.0) tmp += 4294967296.0;
  const auto tseed = static_cast<std::uint32_t>(tmp);
  const std::uint32_t r = tseed >> 16U;
  const std::uint32_t t = tseed & 32768U;
  std::uint32_t state = ((((tseed - (r << 16U)) + t) << 16U) + t) + r;
  if (state < 1U) state = 1144108930U;
  if (state > 2147483646U) state = 2147483646U;
  return state;
}

double SimulinkNormalRng::NextUniform() {
  // Park-Miller minimal standard, x <- 16807 x mod (2^31 - 1), by Schrage's decomposition.
  const std::uint32_t lo = state_ % 127773U * 16807U;
  const std::uint32_t hi = state_ / 127773U * 2836U;
  state_ = lo < hi ? 2147483647U - (hi - lo) : lo - hi;
  return static_cast<double>(state_) * 4.6566128752457969E-10;
}

double SimulinkNormalRng::NextNormal() {
  double sr = 0.0;
  double si = 0.0;
  do {
    sr = 2.0 * NextUniform() - 1.0;
    si = 2.0 * NextUniform() - 1.0;
    si = sr * sr + si * si;
  } while (si > 1.0);
  return std::sqrt(-2.0 * std::log(si) / si) * sr;
}

}  // namespace arclmi::env
