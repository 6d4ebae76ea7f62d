#include "arclmi/env/random.hpp"

#include <cmath>

namespace arclmi::env {

std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream) {
  return SplitMix64(seed ^ SplitMix64(stream + 1U));
}

void PolarNormalPair(std::mt19937_64& g, double* x, double* y) {
  double u = 0.0, v = 0.0, s = 0.0;
  do {
    u = 2.0 * (static_cast<double>(g() >> 11U) * 0x1.0p-53) - 1.0;
    v = 2.0 * (static_cast<double>(g() >> 11U) * 0x1.0p-53) - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  *x = u * f;
  *y = v * f;
}

}  // namespace arclmi::env
