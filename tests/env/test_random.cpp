// The shared seeded normal streams: the Dryden turbulence's draw kept bit for bit, the sensors'
// faster stream with the moments of N(0, 1), streams of one seed independent of each other.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arclmi/env/random.hpp"

namespace arclmi::env {
namespace {

TEST(NormalStream, IsTheDrydenDrawOfItsSeedAndStream) {
  // The exact-mode turbulence seeded engine i with SplitMix64(seed ^ SplitMix64(i + 1)) and kept
  // the first value of each accepted polar pair.
  for (std::uint64_t stream : {0U, 3U, 7U}) {
    std::mt19937_64 g(SplitMix64(42U ^ SplitMix64(stream + 1U)));
    NormalStream s(42U, stream);
    for (int k = 0; k < 1000; ++k) {
      double x = 0.0, r = 0.0;
      do {
        x = 2.0 * (static_cast<double>(g() >> 11U) * 0x1.0p-53) - 1.0;
        const double y = 2.0 * (static_cast<double>(g() >> 11U) * 0x1.0p-53) - 1.0;
        r = x * x + y * y;
      } while (r >= 1.0 || r == 0.0);
      ASSERT_EQ(s.Next(), x * std::sqrt(-2.0 * std::log(r) / r));
    }
  }
}

TEST(SplitMix64Engine, IsTheReferenceSplitMix64Generator) {
  // Vigna's splitmix64.c started at state 1234567: its first five outputs.
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL,
                                    9817491932198370423ULL, 4593380528125082431ULL,
                                    16408922859458223821ULL};
  SplitMix64Engine e(1234567ULL);
  for (std::uint64_t word : expected) EXPECT_EQ(e(), word);
}

TEST(FastNormalStream, MomentsOfAStandardNormalAndIndependentStreams) {
  FastNormalStream a(7U, 1U), b(7U, 2U), a2(7U, 1U);
  const int n = 400000;
  double m1 = 0.0, m2 = 0.0, m4 = 0.0, cross = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = a.Next(), y = b.Next();
    ASSERT_EQ(x, a2.Next());  // deterministic
    m1 += x;
    m2 += x * x;
    m4 += x * x * x * x;
    cross += x * y;
  }
  // Standard errors: 1/sqrt(n) for the mean and the correlation, sqrt(2/n) for the variance.
  EXPECT_NEAR(m1 / n, 0.0, 5.0 / std::sqrt(n * 1.0));
  EXPECT_NEAR(m2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4 / n, 3.0, 0.05);  // Gaussian kurtosis
  EXPECT_NEAR(cross / n, 0.0, 5.0 / std::sqrt(n * 1.0));
}

}  // namespace
}  // namespace arclmi::env
