// The Simulink Random Number block's generator (wind-models.md §1.6, §6.7).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "arclmi/env/dryden.hpp"
#include "arclmi/env/simulink_random.hpp"

namespace arclmi::env {
namespace {

constexpr double kGoldenTol = 1e-14;  // golden values printed with 15 decimals

TEST(SimulinkRandom, SeedsGiveTheGeneratedRandSeedStates) {
  EXPECT_EQ(SimulinkSeedToState(23341), 1529675776U);
  EXPECT_EQ(SimulinkSeedToState(23342), 1529741312U);
  EXPECT_EQ(SimulinkSeedToState(23343), 1529806848U);
  EXPECT_EQ(SimulinkSeedToState(23344), 1529872384U);
  EXPECT_EQ(SimulinkSeedToState(0), 1144108930U);  // state < 1 is replaced
}

TEST(SimulinkRandom, GoldenNormalValues) {
  const double golden[4][5] = {{0.356518581481412, 2.386661147172100, -0.857429305989829,
                                1.285325213658357, 0.196195613487109},
                               {-1.575251147147243, 0.753928778643971, 0.566990059412054,
                                -1.303735865855730, 0.912715474795061},
                               {-1.297754188382830, -0.987626774795399, -0.018662342300647,
                                -0.135471320627862, 0.717879795810324},
                               {-2.104199599502109, 0.707232739632694, 1.518851018348159,
                                -0.439680631763058, 1.569655801170326}};
  for (int s = 0; s < 4; ++s) {
    SimulinkNormalRng rng(23341 + s);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(rng.NextNormal(), golden[s][k], kGoldenTol);
  }
}

TEST(SimulinkRandom, FirstHeldNoiseOfTheBlock) {
  DrydenOptions o;
  o.mode = DrydenMode::kZoh;
  o.seed = 23341;
  o.noise_sample_time_s = 0.1;
  const DrydenTurbulence t(o);
  EXPECT_NEAR(t.HeldNoise()(0), 0.356518581481412 * std::sqrt(std::numbers::pi / 0.1), 1e-13);
  EXPECT_NEAR(t.HeldNoise()(3), -2.104199599502109 * std::sqrt(std::numbers::pi / 0.1), 1e-13);
  // The generated constant sqrt(pi/0.1) of dryden_code_gen_data.c.
  EXPECT_NEAR(std::sqrt(std::numbers::pi / 0.1), 5.6049912163979281, 1e-15);
}

}  // namespace
}  // namespace arclmi::env
