#pragma once
/// @file
/// Seeded, platform-independent normal random numbers: std::mt19937_64 engines seeded through
/// SplitMix64 from (seed, stream index), and the Marsaglia polar method on 53-bit uniforms
/// (std::normal_distribution is implementation-defined, so it is never used). The exact-mode Dryden
/// turbulence draws from NormalStream; the sensor models (sensors/) from FastNormalStream.

#include <cstdint>
#include <random>

#include <boost/random/normal_distribution.hpp>

namespace arclmi::env {

/// The SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix used to derive
/// independent engine seeds from one user seed.
[[nodiscard]] std::uint64_t SplitMix64(std::uint64_t x);

/// Seed of stream `stream` of a family seeded with `seed`: SplitMix64(seed ^ SplitMix64(stream +
/// 1)).
[[nodiscard]] std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream);

/// One accepted pair (x, y) of the polar method: two independent N(0, 1) values.
/// Uniforms are (g() >> 11) 2^-53, so the numbers are the same on every platform.
void PolarNormalPair(std::mt19937_64& engine, double* x, double* y);

/// N(0, 1) numbers, one per accepted polar pair (the second value is discarded): the draw of the
/// exact-mode Dryden turbulence, kept for its bits.
class NormalStream {
 public:
  NormalStream() : engine_(StreamSeed(0, 0)) {}
  NormalStream(std::uint64_t seed, std::uint64_t stream) : engine_(StreamSeed(seed, stream)) {}
  /// The next N(0, 1) value.
  double Next() {
    double x = 0.0, y = 0.0;
    PolarNormalPair(engine_, &x, &y);
    return x;
  }

 private:
  std::mt19937_64 engine_;
};

/// N(0, 1) numbers by Boost.Random's ziggurat normal_distribution on the same seeded engine: about
/// three times faster than the polar method, for the sensor noise, which draws several numbers at
/// every 1 kHz IMU sample. Deterministic for a given Boost version.
class FastNormalStream {
 public:
  FastNormalStream() : engine_(StreamSeed(0, 0)) {}
  FastNormalStream(std::uint64_t seed, std::uint64_t stream) : engine_(StreamSeed(seed, stream)) {}
  /// The next N(0, 1) value.
  double Next() { return normal_(engine_); }

 private:
  std::mt19937_64 engine_;
  boost::random::normal_distribution<double> normal_;
};

}  // namespace arclmi::env
