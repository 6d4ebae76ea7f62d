// MIL-F-8785C / MIL-HDBK-1797 scale lengths, intensities and spectra (wind-models.md §1.2, §1.5,
// §1.9).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "arclmi/env/dryden_parameters.hpp"
#include "arclmi/env/units.hpp"

namespace arclmi::env {
namespace {

constexpr double kRelTol = 1e-9;  // the brief's tolerance for formulas evaluated two ways
constexpr double kPi = std::numbers::pi;

// Independent evaluation in feet with the spec's literal constants.
double LuFt(double h_ft) {
  const double h = std::min(std::max(h_ft, 10.0), 1000.0);
  return h / std::pow(0.177 + 0.000823 * h, 1.2);
}
double SigmaRatio(double h_ft) {
  const double h = std::min(std::max(h_ft, 0.0), 1000.0);
  return 1.0 / std::pow(0.177 + 0.000823 * h, 0.4);
}

void ExpectRel(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

TEST(DrydenParameters, UnitConversionsRoundTrip) {
  EXPECT_DOUBLE_EQ(kFeetPerMeter * kMetersPerFoot, 1.0);
  for (double h : {0.3, 1.0, 6.096, 304.8, 12345.6}) {
    ExpectRel(FeetToMeters(MetersToFeet(h)), h, 1e-15);
  }
  EXPECT_DOUBLE_EQ(MetersToFeet(304.8), 1000.0);
  EXPECT_NEAR(kLightW20Mps, 7.716667, 5e-7);  // 15 kt
}

// The table of §1.5 (W20 = 15 kt), printed to 3-6 digits: check to half the last printed digit,
// and check the same quantities against an independent evaluation to 1e-9.
TEST(DrydenParameters, LowAltitudeTableOfTheSpecification) {
  struct Row {
    double h_m, l_u_m, l_w_m, ratio, sigma_u_mps;
  };
  const Row rows[] = {
      {1.0, 23.055, 3.048, 1.986921, 1.533241},      {3.0, 23.055, 3.048, 1.963528, 1.515189},
      {5.0, 36.567, 5.000, 1.941071, 1.497860},      {10.0, 67.366, 10.000, 1.888630, 1.457393},
      {20.0, 116.062, 20.000, 1.797021, 1.386701},   {50.0, 202.290, 50.000, 1.593436, 1.229601},
      {100.0, 262.794, 100.000, 1.379977, 1.064882}, {304.8, 304.800, 304.800, 1.000000, 0.771667}};
  for (const Row& r : rows) {
    SCOPED_TRACE("h = " + std::to_string(r.h_m) + " m");
    const DrydenScales s = LowAltitudeScales(r.h_m, kLightW20Mps, DrydenSpec::kMilF8785C);
    EXPECT_NEAR(s.l_u_m, r.l_u_m, 5e-4);
    EXPECT_NEAR(s.l_v_m, r.l_u_m, 5e-4);
    EXPECT_NEAR(s.l_w_m, r.l_w_m, 5e-4);
    EXPECT_NEAR(s.sigma_u_mps / s.sigma_w_mps, r.ratio, 5e-7);
    EXPECT_NEAR(s.sigma_u_mps, r.sigma_u_mps, 5e-7);
    EXPECT_NEAR(s.sigma_w_mps, 0.771667, 5e-7);
    const double h_ft = r.h_m / 0.3048;
    ExpectRel(s.l_u_m, LuFt(h_ft) * 0.3048, kRelTol);
    ExpectRel(s.l_w_m, std::min(std::max(h_ft, 10.0), 1000.0) * 0.3048, kRelTol);
    ExpectRel(s.sigma_u_mps, 0.1 * (15.0 * 1852.0 / 3600.0) * SigmaRatio(h_ft), kRelTol);
    ExpectRel(s.sigma_v_mps, s.sigma_u_mps, 1e-15);
  }
}

TEST(DrydenParameters, ClampsContinuityAndThe1797Lengths) {
  // Lengths use h >= 10 ft; intensities use h >= 0 (not 10 ft).
  const DrydenScales at0 = LowAltitudeScales(0.0, 10.0, DrydenSpec::kMilF8785C);
  const DrydenScales at10ft = LowAltitudeScales(FeetToMeters(10.0), 10.0, DrydenSpec::kMilF8785C);
  EXPECT_DOUBLE_EQ(at0.l_u_m, at10ft.l_u_m);
  EXPECT_DOUBLE_EQ(at0.l_w_m, FeetToMeters(10.0));
  ExpectRel(at0.sigma_u_mps, 1.0 / std::pow(0.177, 0.4), kRelTol);  // sigma_w = 1 m/s for W20 = 10
  EXPECT_GT(at0.sigma_u_mps, at10ft.sigma_u_mps);
  // Below ground the intensity clamps at h = 0.
  EXPECT_DOUBLE_EQ(LowAltitudeScales(-5.0, 10.0, DrydenSpec::kMilF8785C).sigma_u_mps,
                   at0.sigma_u_mps);
  // At 1000 ft: L = 1000 ft for all axes and sigma_u = sigma_w; above it the low bank is frozen.
  const DrydenScales top = LowAltitudeScales(304.8, 10.0, DrydenSpec::kMilF8785C);
  ExpectRel(top.l_u_m, 304.8, kRelTol);
  ExpectRel(top.l_w_m, 304.8, kRelTol);
  ExpectRel(top.sigma_u_mps, top.sigma_w_mps, kRelTol);
  const DrydenScales above = LowAltitudeScales(500.0, 10.0, DrydenSpec::kMilF8785C);
  EXPECT_DOUBLE_EQ(above.l_u_m, top.l_u_m);
  EXPECT_DOUBLE_EQ(above.sigma_u_mps, top.sigma_u_mps);
  // MIL-HDBK-1797: 2 Lw = h, Lu = 2 Lv; same intensities.
  for (double h : {2.0, 30.0, 250.0}) {
    const DrydenScales a = LowAltitudeScales(h, 7.0, DrydenSpec::kMilF8785C);
    const DrydenScales b = LowAltitudeScales(h, 7.0, DrydenSpec::kMilHdbk1797);
    EXPECT_DOUBLE_EQ(b.l_u_m, a.l_u_m);
    EXPECT_DOUBLE_EQ(2.0 * b.l_v_m, a.l_v_m);
    EXPECT_DOUBLE_EQ(2.0 * b.l_w_m, a.l_w_m);
    EXPECT_DOUBLE_EQ(TransverseLength8785(DrydenSpec::kMilHdbk1797, b.l_w_m), a.l_w_m);
    EXPECT_DOUBLE_EQ(b.sigma_w_mps, a.sigma_w_mps);
    EXPECT_DOUBLE_EQ(b.sigma_u_mps, a.sigma_u_mps);
  }
  const DrydenScales hi = HighAltitudeScales(1000.0, ExceedanceProbability::k1e3Moderate, 533.4,
                                             DrydenSpec::kMilHdbk1797);
  EXPECT_DOUBLE_EQ(hi.l_u_m, 533.4);
  EXPECT_DOUBLE_EQ(hi.l_v_m, 266.7);
  EXPECT_DOUBLE_EQ(hi.l_w_m, 266.7);
  EXPECT_THROW((void)LowAltitudeScales(10.0, -1.0, DrydenSpec::kMilF8785C), std::invalid_argument);
  EXPECT_THROW((void)LowAltitudeScales(NAN, 1.0, DrydenSpec::kMilF8785C), std::invalid_argument);
}

TEST(DrydenParameters, HighAltitudeIntensityTable) {
  using P = ExceedanceProbability;
  // §1.5 interpolated table [ft/s]; values with 5-6 digits are checked to their last digit.
  struct Row {
    P poe;
    double v[8];
  };
  const double hs[8] = {500, 1000, 1500, 2000, 3000, 5000, 10000, 20000};
  const Row rows[] = {{P::k1e2Light, {6.6, 6.72, 6.84, 6.9625, 7.2125, 7.16667, 6.0, 3.65}},
                      {P::k1e3Moderate, {8.6, 9.0, 9.4, 9.725, 10.225, 10.43333, 9.4, 7.3}},
                      {P::k1e5Severe, {15.6, 16.4, 17.2, 18.275, 20.975, 23.2, 23.1, 21.05}}};
  for (const Row& r : rows) {
    for (int i = 0; i < 8; ++i) {
      SCOPED_TRACE("h = " + std::to_string(hs[i]) + " ft");
      EXPECT_NEAR(HighAltitudeSigmaFps(hs[i], r.poe), r.v[i], 5e-6);
    }
  }
  // Exact interpolation: 5000 ft lies 1250/3750 of the way from 3750 to 7500 ft.
  ExpectRel(HighAltitudeSigmaFps(5000.0, P::k1e2Light), 7.4 + (6.7 - 7.4) / 3.0, kRelTol);
  // Clipped at the table ends, and the last column of the 1e-6 row.
  EXPECT_DOUBLE_EQ(HighAltitudeSigmaFps(0.0, P::k1e6), 18.7);
  EXPECT_DOUBLE_EQ(HighAltitudeSigmaFps(1e6, P::k1e6), 7.2);
  EXPECT_DOUBLE_EQ(HighAltitudeSigmaFps(80000.0, P::k1e4), 2.1);
  EXPECT_DOUBLE_EQ(HighAltitudeSigmaFps(1750.0, P::k2e1), 2.2);
  EXPECT_DOUBLE_EQ(HighAltitudeSigmaFps(7500.0, P::k1e1), 1.6);
  // SI wrapper: sigma in m/s, isotropic, L_high.
  const DrydenScales s = HighAltitudeScales(FeetToMeters(3000.0), P::k1e3Moderate,
                                            FeetToMeters(1750.0), DrydenSpec::kMilF8785C);
  ExpectRel(s.sigma_u_mps, 10.225 * 0.3048, kRelTol);
  EXPECT_DOUBLE_EQ(s.sigma_v_mps, s.sigma_u_mps);
  EXPECT_DOUBLE_EQ(s.sigma_w_mps, s.sigma_u_mps);
  ExpectRel(s.l_w_m, 533.4, kRelTol);
}

TEST(DrydenParameters, SigmaPClosedForm) {
  // sigma_p = 0.954256 sigma_w / (Lw b^2)^(1/3) (§1.9), with Lw in 8785C notation for both specs.
  const double c = std::sqrt(0.4 * kPi) * std::pow(kPi / 4.0, 2.0 / 3.0);
  EXPECT_NEAR(c, 0.954256, 5e-7);
  for (DrydenSpec spec : {DrydenSpec::kMilF8785C, DrydenSpec::kMilHdbk1797}) {
    const DrydenScales s = LowAltitudeScales(10.0, kLightW20Mps, spec);
    const double b = 0.55;
    ExpectRel(SigmaP(s, b), c * 0.771667 / std::cbrt(10.0 * b * b),
              1e-6);  // sigma_w printed to 1e-6
  }
  // §1.10: b = 0.5 m, h = 10 m, W20 = 15 kt gives about 0.54 rad/s.
  EXPECT_NEAR(SigmaP(LowAltitudeScales(10.0, kLightW20Mps, DrydenSpec::kMilF8785C), 0.5), 0.54,
              0.005);
}

// Simpson's rule over omega = V/L * tan(theta), theta in [0, pi/2): the integral of a one-sided
// spectrum over [0, inf).
template <class F>
double IntegrateSpectrum(F phi, double scale) {
  const int n = 20000;
  const double h = (kPi / 2.0) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double th = std::min(i * h, kPi / 2.0 - 1e-12);
    const double w = scale * std::tan(th);
    const double jac = scale / (std::cos(th) * std::cos(th));
    const double f = phi(w) * jac;
    sum += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}

TEST(DrydenParameters, BothSpecsGiveTheSameSpectraAndTheirIntegralIsSigmaSquared) {
  constexpr double kQuadTol = 1e-6;  // Simpson on 20000 panels of a smooth integrand
  const double b = 0.55;
  for (double h : {3.0, 40.0, 800.0}) {
    for (double v : {0.5, 5.0, 40.0}) {
      const DrydenScales a = h < 500 ? LowAltitudeScales(h, 9.0, DrydenSpec::kMilF8785C)
                                     : HighAltitudeScales(h, ExceedanceProbability::k1e3Moderate,
                                                          533.4, DrydenSpec::kMilF8785C);
      const DrydenScales c = h < 500 ? LowAltitudeScales(h, 9.0, DrydenSpec::kMilHdbk1797)
                                     : HighAltitudeScales(h, ExceedanceProbability::k1e3Moderate,
                                                          533.4, DrydenSpec::kMilHdbk1797);
      for (DrydenComponent comp :
           {DrydenComponent::kU, DrydenComponent::kV, DrydenComponent::kW, DrydenComponent::kP}) {
        for (double w : {0.0, 1e-3, 0.1, 1.0, 7.0, 100.0}) {
          const double pa = DrydenSpectrum(a, comp, w, v, b);
          const double pc = DrydenSpectrum(c, comp, w, v, b);
          EXPECT_NEAR(pc, pa, 1e-12 * pa) << "component " << static_cast<int>(comp) << " w " << w;
        }
      }
      const auto integral = [&](DrydenComponent comp, double len) {
        return IntegrateSpectrum([&](double w) { return DrydenSpectrum(c, comp, w, v, b); },
                                 v / len);
      };
      ExpectRel(integral(DrydenComponent::kU, c.l_u_m), c.sigma_u_mps * c.sigma_u_mps, kQuadTol);
      ExpectRel(integral(DrydenComponent::kV, c.l_v_m), c.sigma_v_mps * c.sigma_v_mps, kQuadTol);
      ExpectRel(integral(DrydenComponent::kW, c.l_w_m), c.sigma_w_mps * c.sigma_w_mps, kQuadTol);
      const double sp = SigmaP(c, b);
      ExpectRel(integral(DrydenComponent::kP, 4.0 * b / kPi), sp * sp, kQuadTol);
    }
  }
}

}  // namespace
}  // namespace arclmi::env
