// The step coefficients of the Dryden filters (wind-models.md §5.2-5.3), against independent
// computations: residual of the stationarity equation, Van Loan's matrix exponential, and a
// fine RK4 integration of the block's own differential equations (§1.7) with the held noise.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "arclmi/env/dryden.hpp"
#include "arclmi/env/simulink_random.hpp"

namespace arclmi::env {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DrydenDiscretisation, IncompleteGammaSeriesAndClosedFormAgree) {
  for (int n = 1; n <= 3; ++n) {
    // Across the switch at x = 1 the two branches differ by the slope x^(n-1) e^-x / (n-1)!.
    const double below = RegularizedGammaP(n, 1.0 - 1e-9);
    const double above = RegularizedGammaP(n, 1.0 + 1e-9);
    const double slope = std::exp(-1.0) / (n == 3 ? 2.0 : 1.0);
    EXPECT_NEAR(above - below, 2e-9 * slope, 1e-15);
  }
  // Closed forms where they do not cancel.
  EXPECT_NEAR(RegularizedGammaP(3, 0.5), 1.0 - std::exp(-0.5) * (1.0 + 0.5 + 0.125), 1e-15);
  EXPECT_NEAR(RegularizedGammaP(2, 2.0), 1.0 - std::exp(-2.0) * 3.0, 1e-15);
  // Leading term x^n / n! for tiny x.
  EXPECT_NEAR(RegularizedGammaP(3, 1e-5) / (1e-15 / 6.0), 1.0, 1e-5);
  EXPECT_EQ(RegularizedGammaP(2, 0.0), 0.0);
}

TEST(DrydenDiscretisation, TransverseStepKeepsTheStationaryCovariance) {
  const Eigen::Matrix2d p = (Eigen::Matrix2d() << 1.0, 0.5, 0.5, 0.5).finished();
  for (double r : {0.0, 1e-6, 1e-3, 0.05, 0.4999, 0.5001, 1.0, 3.0, 30.0}) {
    SCOPED_TRACE("r = " + std::to_string(r));
    const TransverseExactStep c = TransverseExactCoefficients(r);
    // P = Phi P Phi^T + Q (the definition of Q) and Q = L L^T.
    EXPECT_NEAR((c.phi * p * c.phi.transpose() + c.q - p).norm(), 0.0, 1e-15);
    EXPECT_NEAR((c.chol * c.chol.transpose() - c.q).norm(), 0.0, 1e-15);
    EXPECT_EQ(c.chol(0, 1), 0.0);
  }
  // Small-r leading terms (§5.2): Q11 = 2r - 2r^2, Q12 = r^2 - 4/3 r^3, Q22 = 2/3 r^3 - r^4.
  const double r = 1e-4;
  const TransverseExactStep c = TransverseExactCoefficients(r);
  EXPECT_NEAR(c.q(0, 0) / (2 * r - 2 * r * r), 1.0, 1e-7);
  EXPECT_NEAR(c.q(0, 1) / (r * r - 4.0 / 3.0 * r * r * r), 1.0, 1e-7);
  EXPECT_NEAR(c.q(1, 1) / (2.0 / 3.0 * r * r * r - r * r * r * r), 1.0, 1e-7);
  // r = 0 freezes the field.
  const TransverseExactStep z = TransverseExactCoefficients(0.0);
  EXPECT_EQ(z.phi, Eigen::Matrix2d::Identity());
  EXPECT_EQ(z.chol.norm(), 0.0);
}

TEST(DrydenDiscretisation, TransverseStepMatchesVanLoan) {
  // p1' = (-p1 + sqrt(2 tau) w)/tau, p2' = (p1 - p2)/tau with unit-PSD w, over dt = r tau.
  for (double r : {0.01, 0.2, 1.0, 2.5}) {
    Eigen::Matrix2d a;
    a << -1.0, 0.0, 1.0, -1.0;
    a *= r;  // A dt
    Eigen::Matrix2d bb = Eigen::Matrix2d::Zero();
    bb(0, 0) = 2.0 * r;  // B B^T dt
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m.topLeftCorner<2, 2>() = -a;
    m.topRightCorner<2, 2>() = bb;
    m.bottomRightCorner<2, 2>() = a.transpose();
    const Eigen::Matrix4d e = m.exp();
    const Eigen::Matrix2d phi = e.bottomRightCorner<2, 2>().transpose();
    const Eigen::Matrix2d q = phi * e.topRightCorner<2, 2>();
    const TransverseExactStep c = TransverseExactCoefficients(r);
    EXPECT_NEAR((c.phi - phi).norm(), 0.0, 1e-14) << "r = " << r;
    EXPECT_NEAR((c.q - q).norm(), 0.0, 1e-13) << "r = " << r;
  }
}

// The block's equations (§1.7) for one bank at constant V and h, integrated by RK4 with the held
// noise drawn here from the Simulink generator: an independent implementation of the ZOH mode.
struct BlockOde {
  double tau_u, tau_v, tau_w, v, b, lw8785;
  Eigen::Vector4d n;  // held noise on u, v, w, p
  // x = [xu, xv1, xv2, xw1, xw2, xp, xq, xr] with the block's xq' = (w_g/V - xq) pi V / (4b) on a
  // unit-sigma w_g (sigma only scales the output).
  Eigen::Matrix<double, 8, 1> F(const Eigen::Matrix<double, 8, 1>& x) const {
    Eigen::Matrix<double, 8, 1> d;
    const double s3 = std::sqrt(3.0);
    d(0) = (std::sqrt(2.0 * tau_u / kPi) * n(0) - x(0)) / tau_u;
    d(1) = (std::sqrt(tau_v / kPi) * n(1) - x(1)) / tau_v;
    d(2) = (s3 * tau_v * d(1) + x(1) - x(2)) / tau_v;
    d(3) = (std::sqrt(tau_w / kPi) * n(2) - x(3)) / tau_w;
    d(4) = (s3 * tau_w * d(3) + x(3) - x(4)) / tau_w;
    d(5) = (std::sqrt(0.8 / v) * std::pow(kPi / (4 * b), 1.0 / 6.0) / std::cbrt(lw8785) * n(3) -
            x(5)) *
           (kPi * v / (4 * b));
    d(6) = (x(4) / v - x(6)) * (kPi * v / (4 * b));
    d(7) = (x(2) / v - x(7)) * (kPi * v / (3 * b));
    return d;
  }
};

TEST(DrydenDiscretisation, HeldNoiseModeMatchesRk4OfTheBlockEquations) {
  DrydenOptions o;
  o.mode = DrydenMode::kZoh;
  o.seed = 23341;
  o.noise_sample_time_s = 0.1;
  o.rates = true;
  o.wingspan_m = 2.0;
  o.airspeed_floor_mps = 0.0;
  o.variant = RateSignVariant::kPlusQPlusR;  // q_g = +x_q', r_g = +x_r'
  const double h = 30.0, v = 8.0;
  DrydenTurbulence turb(o);
  const DrydenScales s = turb.LowScales(h);
  BlockOde ode{s.l_u_m / v, s.l_v_m / v, s.l_w_m / v, v, o.wingspan_m, s.l_w_m, {}};
  SimulinkNormalRng rng[4] = {SimulinkNormalRng(23341), SimulinkNormalRng(23342),
                              SimulinkNormalRng(23343), SimulinkNormalRng(23344)};
  const double scale = std::sqrt(kPi / 0.1);
  Eigen::Matrix<double, 8, 1> x = Eigen::Matrix<double, 8, 1>::Zero();
  // A step that does not divide Ts, so the library splits steps at the sample hits.
  const double dt = 0.037;
  const int substeps = 200;
  double t = 0.0;
  long next_hit = 0;
  constexpr double kRk4Tol = 1e-9;  // RK4 at h = 1.85e-4 s against tau >= 0.2 s: error << 1e-9
  for (int k = 0; k < 60; ++k) {
    const DrydenOutput out = turb.Step(t, dt, h, v);
    const double qg = (x(4) / v - x(6)) * (kPi * v / (4 * o.wingspan_m));
    const double rg = (x(2) / v - x(7)) * (kPi * v / (3 * o.wingspan_m));
    EXPECT_NEAR(out.uvw_mps(0), s.sigma_u_mps * x(0), kRk4Tol) << "t = " << t;
    EXPECT_NEAR(out.uvw_mps(1), s.sigma_v_mps * x(2), kRk4Tol) << "t = " << t;
    EXPECT_NEAR(out.uvw_mps(2), s.sigma_w_mps * x(4), kRk4Tol) << "t = " << t;
    EXPECT_NEAR(out.pqr_rps(0), s.sigma_w_mps * x(5), kRk4Tol) << "t = " << t;
    EXPECT_NEAR(out.pqr_rps(1), s.sigma_w_mps * qg, kRk4Tol) << "t = " << t;
    EXPECT_NEAR(out.pqr_rps(2), s.sigma_v_mps * rg, kRk4Tol) << "t = " << t;
    // Reference: RK4 over [t, t + dt] with the noise switched at multiples of Ts.
    const double t_end = t + dt;
    double tc = t;
    while (tc < t_end - 1e-12) {
      if (static_cast<double>(next_hit) * 0.1 <= tc + 1e-12) {
        for (int i = 0; i < 4; ++i) ode.n(i) = rng[i].NextNormal() * scale;
        ++next_hit;
      }
      const double seg_end = std::min(t_end, static_cast<double>(next_hit) * 0.1);
      const double hstep = (seg_end - tc) / substeps;
      for (int j = 0; j < substeps; ++j) {
        const auto k1 = ode.F(x);
        const auto k2 = ode.F(x + 0.5 * hstep * k1);
        const auto k3 = ode.F(x + 0.5 * hstep * k2);
        const auto k4 = ode.F(x + hstep * k3);
        x += hstep / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      tc = seg_end;
    }
    t = t_end;
  }
  EXPECT_GT(std::abs(x(0)), 1e-3);  // the run did excite the filters
}

}  // namespace
}  // namespace arclmi::env
