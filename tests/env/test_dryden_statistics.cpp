// Dryden output statistics against the MIL values (wind-models.md §6.2-6.4, §6.6), determinism,
// axes and the zero-airspeed limit. Tolerances are 4 standard errors computed from the theoretical
// autocorrelation rho of each component, never hand-picked:
//   variance (mean square about the true mean 0) of N samples at spacing dt, Gaussian process:
//     s^2 = (2/N) sum_k (1 - |k|/N) rho(k dt)^2           (-> 2 tau/T for u, 5 tau/(4T) for v, w)
//   autocorrelation at any lag (Bartlett, bounded by Cauchy-Schwarz): the same s;
//   cross-correlation of independent components: s_ab^2 = (1/N) sum_k rho_a(k dt) rho_b(k dt).
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "arclmi/env/dryden.hpp"
#include "arclmi/env/wind_field.hpp"

namespace arclmi::env {
namespace {

constexpr double kSigmas = 4.0;  // tolerance in standard errors
constexpr double kPi = std::numbers::pi;

using Rho = std::function<double(double)>;  // correlation coefficient against lag [s]

Rho LongitudinalRho(double tau) {
  return [tau](double lag) { return std::exp(-std::abs(lag) / tau); };
}
Rho TransverseRho(double tau) {
  return [tau](double lag) {
    const double x = std::abs(lag) / tau;
    return std::exp(-x) * (1.0 - 0.5 * x);
  };
}

double StandardErrorOfVariance(const Rho& rho, double dt, std::size_t n) {
  double sum = 1.0;  // k = 0
  for (std::size_t k = 1; k < n; ++k) {
    const double r = rho(k * dt);
    const double term = 2.0 * (1.0 - static_cast<double>(k) / n) * r * r;
    sum += term;
    if (std::abs(r) < 1e-12) break;
  }
  return std::sqrt(2.0 * sum / n);
}

double StandardErrorOfCross(const Rho& a, const Rho& b, double dt, std::size_t n) {
  double sum = 1.0;
  for (std::size_t k = 1; k < n; ++k) {
    const double r = a(k * dt) * b(k * dt);
    sum += 2.0 * std::abs(r);
    if (std::abs(r) < 1e-12) break;
  }
  return std::sqrt(sum / n);
}

struct Record {
  std::vector<double> c[6];  // u, v, w, p, q, r
};

Record Simulate(const DrydenOptions& o, double h_m, double v_mps, double dt, std::size_t n) {
  DrydenTurbulence turb(o);
  Record rec;
  for (auto& c : rec.c) c.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const DrydenOutput out = turb.Step(k * dt, dt, h_m, v_mps);
    for (int i = 0; i < 3; ++i) rec.c[i].push_back(out.uvw_mps(i));
    for (int i = 0; i < 3; ++i) rec.c[3 + i].push_back(out.pqr_rps(i));
  }
  return rec;
}

double MeanProduct(const std::vector<double>& a, const std::vector<double>& b, std::size_t lag) {
  double s = 0.0;
  for (std::size_t i = 0; i + lag < a.size(); ++i) s += a[i] * b[i + lag];
  return s / static_cast<double>(a.size() - lag);
}

// Checks variance and autocorrelation of u, v, w and their cross-correlations.
void CheckVelocityStatistics(const DrydenOptions& o, double h_m, double v_mps, double dt,
                             std::size_t n, const DrydenScales& s) {
  const Record rec = Simulate(o, h_m, v_mps, dt, n);
  const double sig[3] = {s.sigma_u_mps, s.sigma_v_mps, s.sigma_w_mps};
  const double tau[3] = {s.l_u_m / v_mps, TransverseLength8785(s.spec, s.l_v_m) / v_mps,
                         TransverseLength8785(s.spec, s.l_w_m) / v_mps};
  const Rho rho[3] = {LongitudinalRho(tau[0]), TransverseRho(tau[1]), TransverseRho(tau[2])};
  const char* names[3] = {"u", "v", "w"};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(std::string("component ") + names[i]);
    const double se = StandardErrorOfVariance(rho[i], dt, n);
    const double ratio = MeanProduct(rec.c[i], rec.c[i], 0) / (sig[i] * sig[i]);
    EXPECT_NEAR(ratio, 1.0, kSigmas * se) << "s = " << se;
    // Lags at xi / L = 0.05, 0.25, 0.5, 1, 2 (§6.4), rounded to whole steps.
    for (double xi_over_l : {0.05, 0.25, 0.5, 1.0, 2.0}) {
      const auto lag = static_cast<std::size_t>(std::lround(xi_over_l * tau[i] / dt));
      if (lag == 0) continue;
      const double r_hat = MeanProduct(rec.c[i], rec.c[i], lag) / (sig[i] * sig[i]);
      EXPECT_NEAR(r_hat, rho[i](lag * dt), kSigmas * se * std::sqrt(double(n) / (n - lag)))
          << "lag " << lag * dt << " s";
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      const double se = StandardErrorOfCross(rho[i], rho[j], dt, n);
      EXPECT_NEAR(MeanProduct(rec.c[i], rec.c[j], 0) / (sig[i] * sig[j]), 0.0, kSigmas * se)
          << names[i] << "-" << names[j];
    }
  }
}

// [(rad/s)^2] the variance of a turbulence rate from its spectrum (§1.2), by Simpson on
// omega = tan(theta) pi V/(k b): the spectral value the state-space q or r filter must reproduce.
//   q (k = 4): Phi_q = (w/V)^2/(1 + (4bw/(pi V))^2) Phi_w
//   r (k = 3): Phi_r = (w/V)^2/(1 + (3bw/(pi V))^2) Phi_v
// The lag factors 4 and 3 are written here from the spec, independently of dryden.cpp.
double RateVariance(const DrydenScales& s, double v, double b, DrydenComponent of, double k) {
  const auto phi = [&](double w) {
    return (w / v) * (w / v) / (1.0 + std::pow(k * b * w / (kPi * v), 2)) *
           DrydenSpectrum(s, of, w, v, b);
  };
  const int m = 20000;
  const double scale = kPi * v / (k * b);
  double var = 0.0;
  for (int i = 0; i <= m; ++i) {
    const double th = std::min(i * (kPi / 2) / m, kPi / 2 - 1e-12);
    const double f = phi(scale * std::tan(th)) * scale / std::pow(std::cos(th), 2);
    var += f * (i == 0 || i == m ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return var * (kPi / 2) / m / 3.0;
}
double PitchRateVariance(const DrydenScales& s, double v, double b) {
  return RateVariance(s, v, b, DrydenComponent::kW, 4.0);
}
double YawRateVariance(const DrydenScales& s, double v, double b) {
  return RateVariance(s, v, b, DrydenComponent::kV, 3.0);
}

// Relative standard error of the mean square of x by batch means (batches much longer than the
// correlation time): for a component whose autocorrelation has no closed form here (r).
double BatchStandardErrorOfMeanSquare(const std::vector<double>& x, std::size_t batches) {
  const std::size_t len = x.size() / batches;
  std::vector<double> means(batches, 0.0);
  double total = 0.0;
  for (std::size_t b = 0; b < batches; ++b) {
    for (std::size_t i = b * len; i < (b + 1) * len; ++i) means[b] += x[i] * x[i];
    means[b] /= static_cast<double>(len);
    total += means[b];
  }
  const double mean = total / static_cast<double>(batches);
  double ss = 0.0;
  for (double m : means) ss += (m - mean) * (m - mean);
  return std::sqrt(ss / static_cast<double>(batches - 1) / static_cast<double>(batches)) / mean;
}

DrydenOptions Exact(DrydenSpec spec, double w20, std::uint64_t seed) {
  DrydenOptions o;
  o.spec = spec;
  o.w20_mps = w20;
  o.seed = seed;
  o.stationary_start = true;  // no start-up transient in the record
  o.airspeed_floor_mps = 0.0;
  return o;
}

// Records are T = N dt >> tau (T/tau_u ~ 1e4): standard errors of 1-1.5 %.
TEST(DrydenStatistics, LowAltitude50mLightAirspeed10) {
  const DrydenOptions o = Exact(DrydenSpec::kMilF8785C, kLightW20Mps, 1);
  CheckVelocityStatistics(o, 50.0, 10.0, 0.5, 400000,
                          LowAltitudeScales(50.0, kLightW20Mps, o.spec));
}

TEST(DrydenStatistics, LowAltitude5mHoverAirspeed1Hdbk1797) {
  const DrydenOptions o = Exact(DrydenSpec::kMilHdbk1797, 15.0, 2);
  CheckVelocityStatistics(o, 5.0, 1.0, 0.5, 400000, LowAltitudeScales(5.0, 15.0, o.spec));
}

TEST(DrydenStatistics, LowAltitude200mAirspeed25) {
  const DrydenOptions o = Exact(DrydenSpec::kMilF8785C, 10.0, 3);
  CheckVelocityStatistics(o, 200.0, 25.0, 0.4, 300000, LowAltitudeScales(200.0, 10.0, o.spec));
}

TEST(DrydenStatistics, HighAltitude3000mModerateHdbk1797) {
  DrydenOptions o = Exact(DrydenSpec::kMilHdbk1797, 10.0, 4);
  o.poe = ExceedanceProbability::k1e3Moderate;
  // h >= 2000 ft: every axis has sigma_high^2 (§6.6).
  const DrydenScales s = HighAltitudeScales(3000.0, o.poe, o.l_high_m, o.spec);
  EXPECT_NEAR(s.sigma_u_mps, 0.3048 * (10.1 + (8.0 - 10.1) * (9842.519685 - 7500) / 7500), 1e-6);
  CheckVelocityStatistics(o, 3000.0, 30.0, 1.0, 300000, s);
}

TEST(DrydenStatistics, BothSpecsGiveBitIdenticalVelocities) {
  // The 1797 lengths are half the 8785C ones and its formulas carry 2L: the same filters.
  for (double h : {4.0, 120.0, 450.0, 900.0}) {
    const Record a = Simulate(Exact(DrydenSpec::kMilF8785C, 9.0, 7), h, 3.0, 0.05, 2000);
    const Record b = Simulate(Exact(DrydenSpec::kMilHdbk1797, 9.0, 7), h, 3.0, 0.05, 2000);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(a.c[i], b.c[i]) << "h = " << h;
  }
}

TEST(DrydenStatistics, HeldNoiseModeVarianceWithTheHoldDeficit) {
  DrydenOptions o;
  o.mode = DrydenMode::kZoh;
  o.seed = 23341;
  o.airspeed_floor_mps = 0.0;
  const double h = 50.0, v = 50.0;
  const DrydenScales s = LowAltitudeScales(h, o.w20_mps, o.spec);
  const double tau_w = s.l_w_m / v;       // 1 s; tau_u = 4 s
  o.noise_sample_time_s = tau_w / 100.0;  // Ts <= tau/100 (§6.2)
  const double dt = o.noise_sample_time_s;
  const std::size_t n = 1500000;
  // Skip the zero-state transient (the block starts at 0): 60 tau_u.
  DrydenTurbulence turb(o);
  const std::size_t skip = 24000;
  Record rec;
  for (std::size_t k = 0; k < n + skip; ++k) {
    const DrydenOutput out = turb.Step(k * dt, dt, h, v);
    if (k >= skip) {
      for (int i = 0; i < 3; ++i) rec.c[i].push_back(out.uvw_mps(i));
    }
  }
  const double sig[3] = {s.sigma_u_mps, s.sigma_v_mps, s.sigma_w_mps};
  const double tau[3] = {s.l_u_m / v, s.l_v_m / v, tau_w};
  for (int i = 0; i < 3; ++i) {
    const Rho rho = i == 0 ? LongitudinalRho(tau[i]) : TransverseRho(tau[i]);
    const double se = StandardErrorOfVariance(rho, dt, n);
    const double deficit = o.noise_sample_time_s / (3.0 * tau[i]);  // §6.2, at most 0.33 %
    EXPECT_NEAR(MeanProduct(rec.c[i], rec.c[i], 0) / (sig[i] * sig[i]), 1.0, kSigmas * se + deficit)
        << "component " << i;
  }
}

TEST(DrydenStatistics, RollRateSigmaAndPitchRateVariance) {
  // sigma_p (§6.3) and the q variance from the spectrum Phi_q = (w/V)^2/(1 + (4bw/(pi V))^2) Phi_w.
  DrydenOptions o = Exact(DrydenSpec::kMilF8785C, kLightW20Mps, 11);
  o.rates = true;
  o.wingspan_m = 0.55;
  const double h = 10.0, v = 2.0, dt = 0.05;
  const std::size_t n = 80000;  // T = 4000 s; tau_p = 0.35 s
  const Record rec = Simulate(o, h, v, dt, n);
  const DrydenScales s = LowAltitudeScales(h, o.w20_mps, o.spec);
  const double sigma_p = 0.954256 * s.sigma_w_mps / std::cbrt(s.l_w_m * 0.55 * 0.55);
  const double tau_p = 4.0 * 0.55 / (kPi * v);
  const double se_p = StandardErrorOfVariance(LongitudinalRho(tau_p), dt, n);
  EXPECT_NEAR(MeanProduct(rec.c[3], rec.c[3], 0) / (sigma_p * sigma_p), 1.0,
              kSigmas * se_p + 2e-6);  // + the 6-digit constant
  // p is independent of w (separate noise): cross-correlation ~ 0.
  const double tau_w = s.l_w_m / v;
  EXPECT_NEAR(MeanProduct(rec.c[3], rec.c[2], 0) / (sigma_p * s.sigma_w_mps), 0.0,
              kSigmas * StandardErrorOfCross(LongitudinalRho(tau_p), TransverseRho(tau_w), dt, n));
  // q: the variance is the integral of Phi_q.
  const double b = 0.55;
  const double var_q = PitchRateVariance(s, v, b);
  // q is a high-passed w followed by a low pass of time constant tau_q: its correlation time is at
  // most tau_w; bound its standard error with the w autocorrelation (conservative).
  const double se_q = StandardErrorOfVariance(TransverseRho(tau_w), dt, n);
  EXPECT_NEAR(MeanProduct(rec.c[4], rec.c[4], 0) / var_q, 1.0, kSigmas * se_q);
  // The sign variant (+q -r) flips r only.
  DrydenOptions flipped = o;
  flipped.variant = RateSignVariant::kPlusQPlusR;
  const Record rec2 = Simulate(flipped, h, v, dt, 200);
  for (std::size_t k = 0; k < 200; ++k) {
    EXPECT_EQ(rec2.c[4][k], rec.c[4][k]);
    EXPECT_EQ(rec2.c[5][k], -rec.c[5][k]);
  }
}

// r in the exact mode (the held-noise mode is checked against RK4 in
// test_dryden_discretisation.cpp): its variance is the integral of Phi_r, and the lag of its
// filter is 3b/(pi V), not the 4b/(pi V) of q. With the 4b of q in the r filter the variance is
// off by tens of standard errors.
TEST(DrydenStatistics, YawRateVarianceIsTheIntegralOfItsSpectrum) {
  for (const double v : {2.0, 10.0}) {
    SCOPED_TRACE("V = " + std::to_string(v) + " m/s");
    DrydenOptions o = Exact(DrydenSpec::kMilF8785C, kLightW20Mps, 12);
    o.rates = true;
    o.wingspan_m = 0.55;
    const double h = 5.0, dt = 0.02;
    const std::size_t n = 200000;  // T = 4000 s, 40 batches of 100 s >> tau_v = 18 s, 3.7 s
    const Record rec = Simulate(o, h, v, dt, n);
    const DrydenScales s = LowAltitudeScales(h, o.w20_mps, o.spec);
    const double var_r = YawRateVariance(s, v, o.wingspan_m);
    const double se = BatchStandardErrorOfMeanSquare(rec.c[5], 40);
    EXPECT_LT(se, 0.03);  // the record is long enough for the check to mean something
    EXPECT_NEAR(MeanProduct(rec.c[5], rec.c[5], 0) / var_r, 1.0, kSigmas * se) << "se = " << se;
    // The spectrum with the q filter's lag instead: the check above must tell them apart.
    const double var_r_with_4b = RateVariance(s, v, o.wingspan_m, DrydenComponent::kV, 4.0);
    EXPECT_GT(std::abs(var_r_with_4b / var_r - 1.0), 3.0 * kSigmas * se);
  }
}

TEST(DrydenStatistics, StationaryStartHasTheStationaryVarianceAtTimeZero) {
  // Ensemble over seeds of the first sample: var / sigma^2 = 1 within 4 sqrt(2/M) (independent
  // draws).
  const int m = 4000;
  DrydenOptions o = Exact(DrydenSpec::kMilF8785C, kLightW20Mps, 0);
  o.rates = true;
  const double h = 10.0, v = 2.0;
  const DrydenScales s = LowAltitudeScales(h, o.w20_mps, o.spec);
  double sum[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < m; ++k) {
    o.seed = 1000 + k;
    DrydenTurbulence turb(o);
    const DrydenOutput out = turb.Step(0.0, 0.01, h, v);
    sum[0] += out.uvw_mps(0) * out.uvw_mps(0);
    sum[1] += out.uvw_mps(1) * out.uvw_mps(1);
    sum[2] += out.uvw_mps(2) * out.uvw_mps(2);
    sum[3] += out.pqr_rps(0) * out.pqr_rps(0);
    sum[4] += out.pqr_rps(1) * out.pqr_rps(1);
    sum[5] += out.pqr_rps(2) * out.pqr_rps(2);
  }
  const double tol = kSigmas * std::sqrt(2.0 / m);
  EXPECT_NEAR(sum[0] / m / (s.sigma_u_mps * s.sigma_u_mps), 1.0, tol);
  EXPECT_NEAR(sum[1] / m / (s.sigma_v_mps * s.sigma_v_mps), 1.0, tol);
  EXPECT_NEAR(sum[2] / m / (s.sigma_w_mps * s.sigma_w_mps), 1.0, tol);
  const double sp = SigmaP(s, o.wingspan_m);
  EXPECT_NEAR(sum[3] / m / (sp * sp), 1.0, tol);
  EXPECT_NEAR(sum[4] / m / PitchRateVariance(s, v, o.wingspan_m), 1.0, tol);
  EXPECT_NEAR(sum[5] / m / YawRateVariance(s, v, o.wingspan_m), 1.0, tol);
  // Without it the block starts at zero.
  o.stationary_start = false;
  DrydenTurbulence zero(o);
  EXPECT_EQ(zero.Step(0.0, 0.01, h, v).uvw_mps.norm(), 0.0);
}

TEST(DrydenStatistics, RatesDoNotChangeTheVelocityRealisation) {
  DrydenOptions a = Exact(DrydenSpec::kMilF8785C, 8.0, 5);
  a.stationary_start = false;
  DrydenOptions b = a;
  b.rates = true;
  const Record ra = Simulate(a, 20.0, 4.0, 0.02, 3000);
  const Record rb = Simulate(b, 20.0, 4.0, 0.02, 3000);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ra.c[i], rb.c[i]);
}

TEST(DrydenStatistics, DeterministicForEqualSeedsDifferentOtherwise) {
  for (DrydenMode mode : {DrydenMode::kExact, DrydenMode::kZoh}) {
    DrydenOptions o;
    o.mode = mode;
    o.rates = true;
    o.seed = 1234;
    const Record a = Simulate(o, 12.0, 1.5, 0.01, 3000);
    const Record b = Simulate(o, 12.0, 1.5, 0.01, 3000);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(a.c[i], b.c[i]);
    o.seed = 1235;
    const Record c = Simulate(o, 12.0, 1.5, 0.01, 3000);
    for (int i = 0; i < 6; ++i) EXPECT_NE(a.c[i], c.c[i]);
  }
}

TEST(DrydenStatistics, AxesFollowTheWindDirectionAndBanksBlend) {
  DrydenOptions o = Exact(DrydenSpec::kMilF8785C, 8.0, 9);
  o.from_deg = 90.0;
  DrydenTurbulence turb(o);
  const double h100ft = 30.48;
  for (int k = 0; k < 500; ++k) {
    const DrydenOutput out = turb.Step(k * 0.1, 0.1, h100ft, 5.0);
    // psi = 90 deg: R(psi) [u v w] = [-v, u, w]: N carries the lateral, E the longitudinal axis.
    EXPECT_NEAR(out.v_N(0), -out.uvw_mps(1), 1e-15);
    EXPECT_NEAR(out.v_N(1), out.uvw_mps(0), 1e-15);
    EXPECT_EQ(out.v_N(2), out.uvw_mps(2));
    EXPECT_EQ(out.uvw_mps, out.uvw_low_mps);  // below 1000 ft: the low bank alone
    EXPECT_EQ(out.high_weight, 0.0);
  }
  // 1500 ft: exactly half of each bank; the banks share the noise (§6.6).
  DrydenTurbulence mid(Exact(DrydenSpec::kMilF8785C, 8.0, 9));
  const double h1500 = 1500.0 * 0.3048;
  for (int k = 0; k < 500; ++k) {
    const DrydenOutput out = mid.Step(k * 0.1, 0.1, h1500, 20.0);
    EXPECT_DOUBLE_EQ(out.high_weight, 0.5);
    EXPECT_NEAR((out.uvw_mps - 0.5 * (out.uvw_low_mps + out.uvw_high_mps)).norm(), 0.0, 1e-15);
    EXPECT_NE(out.uvw_low_mps, out.uvw_high_mps);
  }
  // At exactly 1000 ft the low bank, at exactly 2000 ft the high bank.
  EXPECT_EQ(mid.Output(304.8).uvw_mps, mid.Output(304.8).uvw_low_mps);
  EXPECT_EQ(mid.Output(609.6).uvw_mps, mid.Output(609.6).uvw_high_mps);
}

// Only the banks in use are advanced (dryden.hpp). Below 1000 ft the output is the one of the
// previous version, which advanced both banks every step: its values after a 20 s climb from 10 m
// to 300 m at 1 ms (w20 9 m/s, seed 2026), printed with %a. The tolerance only allows for libm
// last-bit differences between platforms.
TEST(DrydenStatistics, LowAltitudeOutputIsTheOneOfAdvancingBothBanks) {
  constexpr double kLibmTol = 1e-12;  // [m/s], [rad/s]
  const double expected[4][6] = {
      {0x1.9af75970f088p-1, 0x1.12b89b2f40149p+1, 0x1.2115dadb0df9dp-2, 0.0, 0.0, 0.0},
      {0x1.9af75970f088p-1, 0x1.12b89b2f40149p+1, 0x1.2115dadb0df9dp-2, -0x1.401c5a432755fp-3,
       0x1.09d1511949debp-5, 0x1.796e6fb56f49dp-4},
      {0x1.dea64915b8388p-5, -0x1.98cb32bdbe76cp+0, -0x1.60e39393759dp+0, 0.0, 0.0, 0.0},
      {0x1.dea64915b8388p-5, -0x1.98cb32bdbe76cp+0, -0x1.60e39393759dp+0, -0x1.175a091710fd3p-2,
       0x1.0e7d0486307b4p-7, -0x1.06fc7bc6adb9dp-4}};
  for (int mode = 0; mode < 2; ++mode) {
    for (int rates = 0; rates < 2; ++rates) {
      DrydenOptions o;
      o.w20_mps = 9.0;
      o.seed = 2026;
      o.rates = rates == 1;
      o.stationary_start = mode == 0;
      o.mode = mode == 0 ? DrydenMode::kExact : DrydenMode::kZoh;
      DrydenTurbulence turb(o);
      DrydenOutput out;
      for (int k = 0; k < 20000; ++k) {
        out = turb.Step(k * 1e-3, 1e-3, 10.0 + 290.0 * k / 20000.0, 2.0 + 1e-3 * k);
      }
      EXPECT_EQ(out.uvw_high_mps, Eigen::Vector3d::Zero());  // the high bank is not in use
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(out.uvw_mps(i), expected[2 * mode + rates][i], kLibmTol) << mode << rates;
        EXPECT_NEAR(out.pqr_rps(i), expected[2 * mode + rates][3 + i], kLibmTol) << mode << rates;
      }
    }
  }
}

// A bank that comes back into use takes the running bank's normalised state: the same
// normalised u at the first step of the blend, and the stationary variance sigma^2 whichever bank
// ran before (4 standard errors over independent seeds, s = sqrt(2 / N) for a Gaussian variance).
TEST(DrydenStatistics, ReturningBankTakesTheRunningBanksState) {
  const double h_low_m = 100.0, h_blend_m = 400.0, h_high_m = 3000.0;
  const DrydenOptions o = Exact(DrydenSpec::kMilF8785C, 12.0, 5);
  DrydenTurbulence turb(o);
  for (int k = 0; k < 2000; ++k) (void)turb.Step(k * 0.01, 0.01, h_low_m, 6.0);
  const DrydenOutput blend = turb.Step(20.0, 0.01, h_blend_m, 6.0);
  ASSERT_GT(blend.high_weight, 0.0);
  const double low_u = blend.uvw_low_mps(0) / turb.LowScales(h_blend_m).sigma_u_mps;
  const double high_u = blend.uvw_high_mps(0) / turb.HighScales(h_blend_m).sigma_u_mps;
  EXPECT_NEAR(low_u, high_u, 1e-12);

  constexpr int kSeeds = 4000;
  for (const auto& [from_m, to_m] : {std::pair{h_low_m, h_high_m}, std::pair{h_high_m, h_low_m}}) {
    double sum_sq[3] = {0.0, 0.0, 0.0};
    for (int seed = 0; seed < kSeeds; ++seed) {
      DrydenTurbulence t(Exact(DrydenSpec::kMilF8785C, 12.0, 100 + seed));
      for (int k = 0; k < 50; ++k) (void)t.Step(k * 0.01, 0.01, from_m, 6.0);
      const DrydenOutput out = t.Step(0.5, 0.01, to_m, 6.0);
      for (int i = 0; i < 3; ++i) sum_sq[i] += out.uvw_mps(i) * out.uvw_mps(i);
    }
    const DrydenScales s = to_m > from_m ? turb.HighScales(to_m) : turb.LowScales(to_m);
    const double sigma[3] = {s.sigma_u_mps, s.sigma_v_mps, s.sigma_w_mps};
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(sum_sq[i] / kSeeds / (sigma[i] * sigma[i]), 1.0,
                  kSigmas * std::sqrt(2.0 / kSeeds))
          << "from " << from_m << " m to " << to_m << " m, axis " << i;
    }
  }
}

TEST(DrydenStatistics, ZeroAirspeedFreezesWithoutNaNAndTheFloorKeepsItAlive) {
  for (DrydenMode mode : {DrydenMode::kExact, DrydenMode::kZoh}) {
    DrydenOptions o;
    o.mode = mode;
    o.rates = true;
    o.airspeed_floor_mps = 0.0;
    DrydenTurbulence turb(o);
    // Excite, then stop: V = 0 must freeze the field (r -> 0: Phi = I, Q = 0), no NaN.
    for (int k = 0; k < 200; ++k) (void)turb.Step(k * 0.01, 0.01, 10.0, 3.0);
    const DrydenOutput before = turb.Output(10.0);
    for (int k = 200; k < 400; ++k) {
      const DrydenOutput out = turb.Step(k * 0.01, 0.01, 10.0, 0.0);
      EXPECT_TRUE(out.v_N.allFinite());
      EXPECT_TRUE(out.w_N.allFinite());
    }
    EXPECT_EQ(turb.Output(10.0).uvw_mps, before.uvw_mps);
    EXPECT_EQ(turb.Output(10.0).pqr_rps, before.pqr_rps);
  }
  // Through WindField: a vehicle hovering in the mean wind (airspeed 0) gets floored turbulence.
  WindFieldOptions w;
  w.constant = {1.0, 315.0};
  w.turbulence = DrydenOptions{};
  WindField field(w);
  const Eigen::Vector3d v_hover = ConstantWindN(w.constant);  // drifting with the air
  double max_turb = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const WindSample s = field.Step(k * 0.01, Eigen::Vector3d(0, 0, -10), v_hover, 0.01);
    ASSERT_TRUE(s.v_wind_N.allFinite());
    EXPECT_DOUBLE_EQ(s.airspeed_mps, 1.0);
    max_turb = std::max(max_turb, s.v_turbulence_N.norm());
  }
  EXPECT_GT(max_turb, 0.01);
}

}  // namespace
}  // namespace arclmi::env
