#pragma once
/// @file
/// Dryden scale lengths and intensities against altitude (MIL-F-8785C / MIL-HDBK-1797,
/// wind-models.md §1.5, §1.9) and the spectra they define (§1.2). The MIL formulas work in feet and
/// ft/s; these functions take and return SI and convert inside.

#include <array>
#include <string_view>

namespace arclmi::env {

/// Which document's notation the scale lengths follow. The spectra are identical; MIL-HDBK-1797's
/// transverse lengths Lv, Lw are half of MIL-F-8785C's and its formulas carry 2L (§1.9).
enum class DrydenSpec { kMilF8785C, kMilHdbk1797 };

/// Probability of exceedance of the high-altitude intensity (rows of the MIL-F-8785C Fig. 7 table).
enum class ExceedanceProbability { k2e1, k1e1, k1e2Light, k1e3Moderate, k1e4, k1e5Severe, k1e6 };

/// Scale lengths and intensities, lengths in the notation of `spec`.
struct DrydenScales {
  DrydenSpec spec = DrydenSpec::kMilF8785C;
  double l_u_m = 0.0;        ///< [m] longitudinal scale length Lu
  double l_v_m = 0.0;        ///< [m] lateral scale length Lv (spec notation)
  double l_w_m = 0.0;        ///< [m] vertical scale length Lw (spec notation)
  double sigma_u_mps = 0.0;  ///< [m/s] intensity of u
  double sigma_v_mps = 0.0;  ///< [m/s] intensity of v
  double sigma_w_mps = 0.0;  ///< [m/s] intensity of w
};

inline constexpr double kLowAltitudeCeilingFt = 1000.0;  ///< [ft] h <= this: low-altitude model
inline constexpr double kHighAltitudeFloorFt = 2000.0;   ///< [ft] h >= this: medium/high altitude
inline constexpr double kDefaultHighScaleLengthFt = 1750.0;  ///< [ft] MIL L at medium/high altitude
/// [m/s] 15 kt, the "light" W20 and the MathWorks block default.
inline constexpr double kLightW20Mps = 15.0 * 1852.0 / 3600.0;

/// Low-altitude scales from h and W20 (MIL-F-8785C Figs. 10-11, as the block does it, §1.5):
/// lengths use h clamped to [10, 1000] ft, intensities h clamped to [0, 1000] ft.
/// h_m: [m] height above ground; w20_mps: [m/s] wind speed at 20 ft (>= 0).
/// Throws std::invalid_argument on non-finite input or negative W20.
[[nodiscard]] DrydenScales LowAltitudeScales(double h_m, double w20_mps, DrydenSpec spec);

/// [ft/s] sigma_high(h, POE): the MIL-F-8785C Fig. 7 table, linear in h, clipped at its ends.
[[nodiscard]] double HighAltitudeSigmaFps(double h_ft, ExceedanceProbability poe);

/// Medium/high-altitude scales: isotropic sigma_high(h), Lu = l_high_m, transverse lengths
/// l_high_m (8785C) or l_high_m / 2 (1797). l_high_m: [m] the longitudinal scale length (> 0).
[[nodiscard]] DrydenScales HighAltitudeScales(double h_m, ExceedanceProbability poe,
                                              double l_high_m, DrydenSpec spec);

/// [m] the transverse length in MIL-F-8785C notation (the filter time constant is this / V):
/// L for 8785C, 2L for 1797.
[[nodiscard]] double TransverseLength8785(DrydenSpec spec, double l_m);

/// [rad/s] standard deviation of the roll-rate turbulence p (§1.9):
/// sigma_p = sigma_w sqrt(0.4 pi) (pi/(4b))^(2/3) Lw^(-1/3), Lw in 8785C notation.
[[nodiscard]] double SigmaP(const DrydenScales& scales, double wingspan_m);

/// Which turbulence component a spectrum is asked for.
enum class DrydenComponent { kU, kV, kW, kP };

/// [(m/s)^2/(rad/s)] or [(rad/s)^2/(rad/s)] one-sided spectrum Phi(omega), written in the form of
/// scales.spec exactly as §1.2 prints it (so the 8785C and 1797 formulas are two implementations).
/// omega_rps: [rad/s] >= 0; airspeed_mps: [m/s] > 0; wingspan_m only for kP.
[[nodiscard]] double DrydenSpectrum(const DrydenScales& scales, DrydenComponent component,
                                    double omega_rps, double airspeed_mps, double wingspan_m);

/// Text names for messages and files: "mil-f-8785c", "mil-hdbk-1797".
[[nodiscard]] std::string_view ToString(DrydenSpec spec);

}  // namespace arclmi::env
