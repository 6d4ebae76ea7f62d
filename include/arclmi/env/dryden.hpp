#pragma once
/// @file
/// Dryden continuous turbulence (MIL-F-8785C / MIL-HDBK-1797), a fixed-step, seeded
/// re-implementation of the Simulink "Dryden Wind Turbulence Model (Continuous)" block
/// (wind-models.md §1, §5).
///
/// Two filter banks run side by side on the same noise, as in the block (§1.6-1.7): the
/// low-altitude bank (scales from W20, h clamped to 1000 ft) and the medium/high-altitude bank
/// (L_high, sigma_high(h, POE)); the output is the low bank below 1000 ft, the high bank above 2000
/// ft and the linear blend of the two outputs in between. The filter states are normalised and
/// sigma multiplies them at the output, so altitude and airspeed may change every step without
/// transients.
///
/// Only the banks the output uses are advanced: the low bank below 1000 ft, the high bank above
/// 2000 ft, both in between. A bank that comes back into use takes the normalised state of the
/// bank that was running. Both normalised states have the same stationary law (u ~ N(0, 1),
/// [p1 p2] ~ N(0, [[1, 1/2], [1/2, 1/2]]), independent of L), and the blend weight of the
/// returning bank is 0 at the boundary, so the output stays continuous; the only difference from
/// advancing both banks all along is that the two banks start the blend fully correlated instead
/// of sharing the noise's history (correlation 2 sqrt(L1 L2) / (L1 + L2) for u, 0.96 for 1000 ft
/// against 1750 ft). Below 1000 ft the output is the one of advancing both banks, bit for bit.
///
/// Frames: the block's low-altitude axes are u along the horizontal direction of the 6 m wind, v
/// horizontal to its right, w down (Earth axes), turned into body axes by the DCM. Our plant takes
/// the air velocity in N, so we output v_N = R(psi) [u v w] without a DCM. The high-altitude bank,
/// which the block expresses in body axes, is put in the same R(psi) axes (a hovering quadrotor's
/// body x axis is not its flight direction, and this keeps the statistics independent of yaw);
/// docs/wind.md.

#include <array>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "arclmi/env/dryden_parameters.hpp"
#include "arclmi/env/random.hpp"
#include "arclmi/env/simulink_random.hpp"
#include "arclmi/env/units.hpp"

namespace arclmi::env {

/// How the shaping filters are advanced over a step.
enum class DrydenMode {
  kExact,  ///< exact sampling of the continuous process driven by white noise (§5.2), any step
  kZoh,    ///< MathWorks-compatible: noise N(0, pi/Ts) from the Simulink RNG held over Ts, filters
           ///< advanced exactly for the held input (§5.3)
};

/// Signs of the turbulence pitch and yaw rates: the three Simulink library variants (§1.4).
enum class RateSignVariant { kPlusQMinusR, kPlusQPlusR, kMinusQPlusR };

/// Settings of the turbulence; defaults documented in docs/wind.md.
struct DrydenOptions {
  DrydenSpec spec = DrydenSpec::kMilF8785C;
  double w20_mps = kLightW20Mps;  ///< [m/s] wind speed at 20 ft: the low-altitude intensity, >= 0
  double from_deg = 0.0;  ///< [deg] 6 m wind direction (from, clockwise from north): low axes
  ExceedanceProbability poe = ExceedanceProbability::k1e2Light;  ///< high-altitude intensity row
  double l_high_m = FeetToMeters(kDefaultHighScaleLengthFt);     ///< [m] Lu at medium/high altitude
  double wingspan_m = 0.55;  ///< [m] b of the rate filters (IRIS motor-to-motor diagonal)
  DrydenMode mode = DrydenMode::kExact;
  double noise_sample_time_s = 0.1;  ///< [s] Ts of the held noise (kZoh only), > 0
  std::uint64_t seed = 42;          ///< kExact: seeds the streams; kZoh: block seeds seed .. seed+3
  double airspeed_floor_mps = 1.0;  ///< [m/s] the filters see max(V, floor), >= 0 (§1.10)
  bool stationary_start = false;    ///< kExact only: start from the stationary distribution, not 0
  bool rates = false;               ///< also compute the turbulence angular rates p, q, r
  RateSignVariant variant = RateSignVariant::kPlusQMinusR;
};

/// One sample of the turbulence.
struct DrydenOutput {
  Eigen::Vector3d v_N = Eigen::Vector3d::Zero();  ///< [m/s] turbulence velocity in N
  Eigen::Vector3d w_N = Eigen::Vector3d::Zero();  ///< [rad/s] turbulence rates [p q r] in R(psi)
                                                  ///< axes expressed in N; zero if rates are off
  Eigen::Vector3d uvw_mps = Eigen::Vector3d::Zero();  ///< [m/s] blended [u v w] in turbulence axes
  Eigen::Vector3d pqr_rps =
      Eigen::Vector3d::Zero();  ///< [rad/s] blended [p q r] in turbulence axes
  /// [m/s] the low bank alone; zero at or above 2000 ft, where it is not used
  Eigen::Vector3d uvw_low_mps = Eigen::Vector3d::Zero();
  /// [m/s] the high bank alone; zero at or below 1000 ft, where it is not used
  Eigen::Vector3d uvw_high_mps = Eigen::Vector3d::Zero();
  double high_weight = 0.0;  ///< weight of the high bank in the blend, 0 .. 1
};

/// The filter coefficients of one transverse (v or w) channel over one step (exact mode, §5.2):
/// x_{k+1} = phi x_k + chol [eta1 eta2]^T for the normalised states [p1 p2].
struct TransverseExactStep {
  Eigen::Matrix2d phi;
  Eigen::Matrix2d chol;  ///< lower-triangular Cholesky factor of the step covariance Q
  Eigen::Matrix2d q;     ///< Q = P - phi P phi^T, P = [[1, 1/2], [1/2, 1/2]]
};
/// Coefficients for r = V dt / L (L in 8785C notation), with series for small r; r = 0 freezes.
[[nodiscard]] TransverseExactStep TransverseExactCoefficients(double r);

/// Regularised lower incomplete gamma P(n, x) for n = 1, 2, 3 and x >= 0, accurate for small x.
[[nodiscard]] double RegularizedGammaP(int n, double x);
/// P(1, x), P(2, x), P(3, x) together, with one exponential (x >= 0).
[[nodiscard]] std::array<double, 3> RegularizedGammaP123(double x);

/// The continuous-time turbulence of §1 advanced step by step. A value type: copy it to branch.
class DrydenTurbulence {
 public:
  /// Throws std::invalid_argument naming the field if an option is out of range.
  explicit DrydenTurbulence(const DrydenOptions& options);

  /// The output at the current state for height h_m [m] above ground (sigma and the blend use h).
  [[nodiscard]] DrydenOutput Output(double h_m) const;
  /// Weight of the high bank in the output at h_m [m]: 0 at or below 1000 ft, 1 at or above
  /// 2000 ft, linear in between (§1.5).
  [[nodiscard]] static double HighBankWeight(double h_m);

  /// Returns the output at the start of the step [t_s, t_s + dt_s), then advances the state over
  /// it with h_m and the airspeed (floored) held. airspeed_mps: [m/s] speed relative to the mean
  /// air; a NaN or negative value is treated as 0 (then the floor applies). dt_s > 0 or throws.
  DrydenOutput Step(double t_s, double dt_s, double h_m, double airspeed_mps);

  [[nodiscard]] const DrydenOptions& options() const { return options_; }
  /// The scales of both banks at h_m (what the filters use at that height).
  [[nodiscard]] DrydenScales LowScales(double h_m) const;
  [[nodiscard]] DrydenScales HighScales(double h_m) const;
  /// [m/s] noise currently held on u, v, w, p (kZoh), for tests against the Simulink block.
  [[nodiscard]] Eigen::Vector4d HeldNoise() const { return held_noise_; }

 private:
  /// Normalised states of one bank; see dryden.cpp for their definitions per mode.
  struct Bank {
    double u = 0.0;
    Eigen::Vector2d v = Eigen::Vector2d::Zero();
    Eigen::Vector2d w = Eigen::Vector2d::Zero();
    double p = 0.0;
    double q = 0.0;  ///< low-passed unit-sigma w (augmented state for q)
    double r = 0.0;  ///< low-passed unit-sigma v (augmented state for r)
  };
  /// Independent N(0,1) draws for the exact mode, one stream per channel.
  struct Noise {
    double u, v1, v2, w1, w2, p, q, r;
  };

  /// The scales of the banks in use at one height; a bank not in use has no scales.
  struct BankScales {
    double high_weight = 0.0;
    std::optional<DrydenScales> low;
    std::optional<DrydenScales> high;
  };
  [[nodiscard]] BankScales ScalesInUse(double h_m) const;
  [[nodiscard]] DrydenOutput OutputOf(const BankScales& s) const;
  void Initialise(double h_m);
  void BringBanksIntoUse(const BankScales& s);
  void AdvanceExact(double dt_s, const BankScales& s, double v_mps);
  void AdvanceZoh(double t_s, double dt_s, const BankScales& s, double v_mps);
  void AdvanceZohSegment(double dt_s, const BankScales& s, double v_mps);
  void AdvanceBankExact(Bank& bank, const DrydenScales& s, const Noise& n, double dt_s,
                        double v_mps) const;
  void AdvanceBankZoh(Bank& bank, const DrydenScales& s, double dt_s, double v_mps) const;
  [[nodiscard]] Eigen::Matrix<double, 6, 1> BankOutput(const Bank& bank,
                                                       const DrydenScales& s) const;
  void DrawHeldNoise();
  double Normal(int channel);

  DrydenOptions options_;
  Bank low_;
  Bank high_;
  bool low_in_use_ = true;   ///< the low bank was advanced over the last step
  bool high_in_use_ = true;  ///< the high bank was advanced over the last step
  Eigen::Matrix3d rot_turbulence_to_N_ = Eigen::Matrix3d::Identity();  ///< R(psi) of from_deg
  bool initialised_ = false;
  NormalStream streams_[8];  ///< kExact: u, v1, v2, w1, w2, p, q, r (env/random.hpp)
  SimulinkNormalRng zoh_rng_[4] = {SimulinkNormalRng(0), SimulinkNormalRng(0), SimulinkNormalRng(0),
                                   SimulinkNormalRng(0)};
  Eigen::Vector4d held_noise_ = Eigen::Vector4d::Zero();
  long next_hit_ = 1;  ///< kZoh: the next sample hit is at next_hit_ * Ts
};

}  // namespace arclmi::env
