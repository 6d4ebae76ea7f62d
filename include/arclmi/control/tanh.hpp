#pragma once
/// @file
/// The hyperbolic tangent of the smoothed robust term (2.32), inline: the Cephes library's
/// (tanh.c) two-piece form,
///   |x| <  0.625: x + x z P(z) / Q(z), z = x^2 (a [7/6] rational, accurate to ~2e-17),
///   |x| >= 0.625: 1 - 2 / (exp(2|x|) + 1)   (tanh >= 0.55: no cancellation),
/// with the sign restored. libm's tanh calls expm1 on every argument, out of line; this one
/// is a handful of multiply-adds below 0.625 and one exp above, and inlines into the channel
/// law so that independent channels' robust terms overlap.
///
/// Error: |Tanh(x) - tanh(x)| <= 2 ulp of tanh(x) (4.1e-16 relative) on a 1e-6 grid of
/// [-25, 25]; tests/control/test_tanh.cpp pins 1e-15 relative against std::tanh there, on a
/// geometric grid down to 1e-300 and at the special values. What the robust term needs of it
/// holds exactly: Tanh is odd, |Tanh(x)| <= 1 (so |u_r| <= rho, which the closed form of rho
/// uses), x Tanh(x) >= 0 (2.33 i), and max_y y (1 - Tanh(y)) <= kKappa (2.33 ii): an error
/// e moves that maximum by at most y e with y < 19.1 (beyond, tanh is 1 in double), i.e. by
/// 2e-14, against the margin kKappa - 0.2784645 = 3.5e-5 (the test checks the maximum).
/// Tanh(NaN) = NaN, Tanh(+-inf) = +-1, Tanh(+-0) = +-0.

#include <cmath>

namespace arclmi::control {

/// tanh(x) within 1e-15 relative, inline (see the file comment for the form and its bound).
[[nodiscard]] inline double Tanh(double x) {
  // Cephes tanh.c coefficients of P(z) and Q(z) (leading coefficient of Q is 1).
  constexpr double kP0 = -9.64399179425052238628e-1;
  constexpr double kP1 = -9.92877231001918586564e1;
  constexpr double kP2 = -1.61468768441708447952e3;
  constexpr double kQ0 = 1.12811678491632931402e2;
  constexpr double kQ1 = 2.23548839060100448583e3;
  constexpr double kQ2 = 4.84406305325125486048e3;
  constexpr double kRationalBelow = 0.625;
  const double a = std::abs(x);
  double t;
  if (a < kRationalBelow) {
    const double z = a * a;
    const double p = (kP0 * z + kP1) * z + kP2;
    const double q = ((z + kQ0) * z + kQ1) * z + kQ2;
    t = a + a * z * (p / q);
  } else {
    // exp(2a) = inf for a > 354.9: 2 / inf = 0, so 1; a NaN stays NaN through every step.
    t = 1.0 - 2.0 / (std::exp(2.0 * a) + 1.0);
  }
  return std::copysign(t, x);  // odd by construction, Tanh(-0) = -0
}

}  // namespace arclmi::control
