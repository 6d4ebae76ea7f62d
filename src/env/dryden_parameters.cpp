#include "arclmi/env/dryden_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "arclmi/env/units.hpp"

namespace arclmi::env {

namespace {

constexpr double kPi = std::numbers::pi;

// MIL-F-8785C Fig. 7: sigma_high [ft/s] by probability of exceedance (rows) and altitude [ft].
constexpr std::array<double, 12> kPoeAltitudesFt = {500,   1750,  3750,  7500,  15000, 25000,
                                                    35000, 45000, 55000, 65000, 75000, 80000};
constexpr double kPoeTable[7][12] = {
    {3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2}};

void RequireFinite(double v, const char* name, const char* unit) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument(std::string(name) + " must be finite [" + unit + "]");
  }
}

}  // namespace

DrydenScales LowAltitudeScales(double h_m, double w20_mps, DrydenSpec spec) {
  RequireFinite(h_m, "Dryden altitude h_m", "m");
  RequireFinite(w20_mps, "Dryden w20_mps", "m/s");
  if (w20_mps < 0.0) {
    throw std::invalid_argument("Dryden w20_mps = " + std::to_string(w20_mps) +
                                ": allowed value >= 0 [m/s]");
  }
  const double h_ft = MetersToFeet(h_m);
  const double h_l = std::clamp(h_ft, 10.0, kLowAltitudeCeilingFt);  // lengths: 10 ft .. 1000 ft
  const double h_s = std::clamp(h_ft, 0.0, kLowAltitudeCeilingFt);   // intensities: 0 .. 1000 ft
  const double l_w_ft = h_l;
  const double l_u_ft = h_l / std::pow(0.177 + 0.000823 * h_l, 1.2);
  const double sigma_w_fps = 0.1 * MetersToFeet(w20_mps);
  const double sigma_u_fps = sigma_w_fps / std::pow(0.177 + 0.000823 * h_s, 0.4);
  DrydenScales s;
  s.spec = spec;
  // 8785C: Lu = Lv, Lw = h. 1797: Lu = 2 Lv, 2 Lw = h (the same spectra, §1.9).
  const double transverse_factor = spec == DrydenSpec::kMilHdbk1797 ? 0.5 : 1.0;
  s.l_u_m = FeetToMeters(l_u_ft);
  s.l_v_m = FeetToMeters(l_u_ft) * transverse_factor;
  s.l_w_m = FeetToMeters(l_w_ft) * transverse_factor;
  s.sigma_u_mps = FeetToMeters(sigma_u_fps);
  s.sigma_v_mps = s.sigma_u_mps;
  s.sigma_w_mps = FeetToMeters(sigma_w_fps);
  return s;
}

double HighAltitudeSigmaFps(double h_ft, ExceedanceProbability poe) {
  RequireFinite(h_ft, "Dryden altitude h_ft", "ft");
  const auto& row = kPoeTable[static_cast<int>(poe)];
  if (h_ft <= kPoeAltitudesFt.front()) return row[0];
  if (h_ft >= kPoeAltitudesFt.back()) return row[kPoeAltitudesFt.size() - 1];
  std::size_t i = 1;
  while (kPoeAltitudesFt[i] < h_ft) ++i;
  const double h0 = kPoeAltitudesFt[i - 1];
  const double h1 = kPoeAltitudesFt[i];
  const double f = (h_ft - h0) / (h1 - h0);
  return row[i - 1] + f * (row[i] - row[i - 1]);
}

DrydenScales HighAltitudeScales(double h_m, ExceedanceProbability poe, double l_high_m,
                                DrydenSpec spec) {
  RequireFinite(h_m, "Dryden altitude h_m", "m");
  if (!(l_high_m > 0.0) || !std::isfinite(l_high_m)) {
    throw std::invalid_argument("Dryden l_high_m = " + std::to_string(l_high_m) +
                                ": allowed value > 0 [m]");
  }
  const double sigma = FeetToMeters(HighAltitudeSigmaFps(MetersToFeet(h_m), poe));
  const double transverse_factor = spec == DrydenSpec::kMilHdbk1797 ? 0.5 : 1.0;
  DrydenScales s;
  s.spec = spec;
  s.l_u_m = l_high_m;
  s.l_v_m = l_high_m * transverse_factor;
  s.l_w_m = l_high_m * transverse_factor;
  s.sigma_u_mps = s.sigma_v_mps = s.sigma_w_mps = sigma;
  return s;
}

double TransverseLength8785(DrydenSpec spec, double l_m) {
  return spec == DrydenSpec::kMilHdbk1797 ? 2.0 * l_m : l_m;
}

double SigmaP(const DrydenScales& scales, double wingspan_m) {
  if (!(wingspan_m > 0.0)) {
    throw std::invalid_argument("Dryden wingspan_m = " + std::to_string(wingspan_m) +
                                ": allowed value > 0 [m]");
  }
  const double l_w = TransverseLength8785(scales.spec, scales.l_w_m);
  return scales.sigma_w_mps * std::sqrt(0.4 * kPi) * std::pow(kPi / (4.0 * wingspan_m), 2.0 / 3.0) /
         std::cbrt(l_w);
}

double DrydenSpectrum(const DrydenScales& s, DrydenComponent c, double omega, double V, double b) {
  if (!(V > 0.0)) throw std::invalid_argument("DrydenSpectrum: airspeed must be > 0 [m/s]");
  const auto sq = [](double x) { return x * x; };
  if (s.spec == DrydenSpec::kMilF8785C) {
    switch (c) {
      case DrydenComponent::kU:
        return 2.0 * sq(s.sigma_u_mps) * s.l_u_m / (kPi * V) / (1.0 + sq(s.l_u_m * omega / V));
      case DrydenComponent::kV: {
        const double x = sq(s.l_v_m * omega / V);
        return sq(s.sigma_v_mps) * s.l_v_m / (kPi * V) * (1.0 + 3.0 * x) / sq(1.0 + x);
      }
      case DrydenComponent::kW: {
        const double x = sq(s.l_w_m * omega / V);
        return sq(s.sigma_w_mps) * s.l_w_m / (kPi * V) * (1.0 + 3.0 * x) / sq(1.0 + x);
      }
      case DrydenComponent::kP:
        return sq(s.sigma_w_mps) / (V * s.l_w_m) * 0.8 * std::cbrt(kPi * s.l_w_m / (4.0 * b)) /
               (1.0 + sq(4.0 * b * omega / (kPi * V)));
    }
  }
  // MIL-HDBK-1797 as printed: 2L inside each transverse formula.
  switch (c) {
    case DrydenComponent::kU:
      return 2.0 * sq(s.sigma_u_mps) * s.l_u_m / (kPi * V) / (1.0 + sq(s.l_u_m * omega / V));
    case DrydenComponent::kV: {
      const double x = sq(s.l_v_m * omega / V);
      return 2.0 * sq(s.sigma_v_mps) * s.l_v_m / (kPi * V) * (1.0 + 12.0 * x) / sq(1.0 + 4.0 * x);
    }
    case DrydenComponent::kW: {
      const double x = sq(s.l_w_m * omega / V);
      return 2.0 * sq(s.sigma_w_mps) * s.l_w_m / (kPi * V) * (1.0 + 12.0 * x) / sq(1.0 + 4.0 * x);
    }
    case DrydenComponent::kP:
      return sq(s.sigma_w_mps) / (2.0 * V * s.l_w_m) * 0.8 *
             std::cbrt(2.0 * kPi * s.l_w_m / (4.0 * b)) / (1.0 + sq(4.0 * b * omega / (kPi * V)));
  }
  return 0.0;
}

std::string_view ToString(DrydenSpec spec) {
  return spec == DrydenSpec::kMilHdbk1797 ? "mil-hdbk-1797" : "mil-f-8785c";
}

}  // namespace arclmi::env
