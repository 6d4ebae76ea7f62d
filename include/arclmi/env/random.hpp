#pragma once
/// @file
/// Seeded, platform-independent normal random numbers: engines seeded through SplitMix64 from
/// (seed, stream index); the Marsaglia polar method on 53-bit uniforms of std::mt19937_64
/// (NormalStream) or Boost's ziggurat on the SplitMix64 generator (FastNormalStream);
/// std::normal_distribution is implementation-defined, so it is never used. The exact-mode Dryden
/// turbulence draws from NormalStream; the sensor models (sensors/) from FastNormalStream.

#include <cstdint>
#include <random>

#include <boost/random/normal_distribution.hpp>

namespace arclmi::env {

/// The SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix used to derive
/// independent engine seeds from one user seed, and the output function of SplitMix64Engine.
[[nodiscard]] inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

/// The SplitMix64 generator (Steele, Lea, Flood 2014; Vigna's splitmix64.c) as a C++ uniform
/// random bit generator: the k-th word (k = 1, 2, ...) of state s is SplitMix64(s + (k - 1)
/// golden), i.e. the finaliser of a Weyl sequence of step golden = 0x9E3779B97F4A7C15. Period
/// 2^64, passes BigCrush; 8 bytes of state and a handful of instructions per word, where
/// std::mt19937_64 keeps 2.5 KB and refills it every 312 words. Boost 1.74 has no xoshiro or
/// SplitMix engine, hence this one.
class SplitMix64Engine {
 public:
  using result_type = std::uint64_t;
  explicit SplitMix64Engine(std::uint64_t state = 0) : state_(state) {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() {
    const std::uint64_t word = SplitMix64(state_);
    state_ += 0x9E3779B97F4A7C15ULL;
    return word;
  }

 private:
  std::uint64_t state_;
};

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

/// N(0, 1) numbers by Boost.Random's ziggurat normal_distribution on a SplitMix64Engine started at
/// the stream's seed, for the sensor noise, which draws several numbers at every 1 kHz IMU sample.
/// The ziggurat takes one 64-bit word per number but for the ~1 % of draws that fall outside the
/// rectangles. Callgrind, the package delivery's sensors: ~75 instructions a number, from ~115 on
/// std::mt19937_64 (its refill included). Deterministic for a given Boost version.
class FastNormalStream {
 public:
  FastNormalStream() : engine_(StreamSeed(0, 0)) {}
  FastNormalStream(std::uint64_t seed, std::uint64_t stream) : engine_(StreamSeed(seed, stream)) {}
  /// The next N(0, 1) value.
  double Next() { return normal_(engine_); }

 private:
  SplitMix64Engine engine_;
  boost::random::normal_distribution<double> normal_;
};

}  // namespace arclmi::env
