#pragma once
/// @file
/// The normal random numbers of Simulink's "Random Number" block (wind-models.md §1.6): the seed ->
/// state mapping, the Park-Miller minimal-standard uniform generator and the Marsaglia polar method
/// (one value per accepted pair, nothing cached). Used by the MathWorks-compatible held-noise mode.

#include <cstdint>

namespace arclmi::env {

/// The generator state Simulink derives from a block seed (§1.6). Seed 23341 -> 1529675776.
[[nodiscard]] std::uint32_t SimulinkSeedToState(double seed);

/// N(0, 1) numbers bit-identical to Simulink's Random Number block for the same seed.
class SimulinkNormalRng {
 public:
  explicit SimulinkNormalRng(double seed) : state_(SimulinkSeedToState(seed)) {}
  /// Uniform in (0, 1): Park-Miller, multiplier 16807, modulus 2^31 - 1 (Schrage's method).
  double NextUniform();
  /// Standard normal by the polar method.
  double NextNormal();
  [[nodiscard]] std::uint32_t state() const { return state_; }

 private:
  std::uint32_t state_;
};

}  // namespace arclmi::env
