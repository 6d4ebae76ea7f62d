// Tanh (control/tanh.hpp), the robust term's hyperbolic tangent, against std::tanh: its error
// bound and the properties (2.32)-(2.33) the channel law's guarantee rests on.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "arclmi/control/arc_channel.hpp"
#include "arclmi/control/tanh.hpp"

namespace arclmi::control {
namespace {

/// The bound the header promises, relative to |tanh(x)|.
constexpr double kRelTol = 1e-15;

double RelativeError(double x) {
  const double want = std::tanh(x);
  const double err = std::abs(Tanh(x) - want);
  return want == 0.0 ? err : err / std::abs(want);
}

TEST(Tanh, WithinItsBoundOfStdTanhOnADenseGrid) {
  double worst = 0.0, worst_x = 0.0;
  // 1e-5 steps through both branches and the switch at 0.625, out to where tanh is 1.
  for (double x = -25.0; x <= 25.0; x += 1e-5) {
    const double e = RelativeError(x);
    if (e > worst) worst = e, worst_x = x;
  }
  EXPECT_LE(worst, kRelTol) << "at x = " << worst_x;
  EXPECT_GT(worst, 0.0);  // it is an approximation: a zero here would mean std::tanh is called
}

TEST(Tanh, WithinItsBoundAtEveryScaleAndAcrossTheBranchPoint) {
  for (double x = 1e-300; x < 400.0; x *= 1.01) {
    EXPECT_LE(RelativeError(x), kRelTol) << x;
    EXPECT_LE(RelativeError(-x), kRelTol) << -x;
  }
  double x = 0.625;
  for (int k = 0; k < 64; ++k) {  // the ulps on either side of the branch point
    EXPECT_LE(RelativeError(x), kRelTol) << x;
    x = std::nextafter(x, 0.0);
  }
}

TEST(Tanh, SpecialValuesAndSymmetry) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(Tanh(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(Tanh(kInf), 1.0);
  EXPECT_EQ(Tanh(-kInf), -1.0);
  EXPECT_EQ(Tanh(0.0), 0.0);
  EXPECT_TRUE(std::signbit(Tanh(-0.0)));
  EXPECT_EQ(Tanh(1e3), 1.0);
  for (double x = 1e-8; x < 50.0; x *= 1.37) {
    EXPECT_EQ(Tanh(-x), -Tanh(x)) << x;      // odd, exactly
    EXPECT_LE(std::abs(Tanh(x)), 1.0) << x;  // |u_r| <= rho
    EXPECT_GT(Tanh(x), 0.0) << x;            // (2.33 i): eta u_r <= 0
  }
}

TEST(Tanh, KeepsTheKappaOfPropertyTwo) {
  // (2.33 ii) with the law's tanh: max_y y (1 - Tanh(y)) <= kKappa, on a grid fine enough to
  // see the peak at y = 0.6392 to 1e-12 (the function is flat there) and out to saturation.
  double best = 0.0;
  for (double y = 0.0; y < 25.0; y += 1e-6) best = std::max(best, y * (1.0 - Tanh(y)));
  EXPECT_LE(best, kKappa);
  EXPECT_GT(best, 0.2784);  // the same peak as std::tanh's
}

}  // namespace
}  // namespace arclmi::control
