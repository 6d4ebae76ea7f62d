#include "arclmi/env/dryden.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace arclmi::env {

namespace {

constexpr double kPi = std::numbers::pi;
const double kSqrt3 = std::sqrt(3.0);
const double kSqrt2 = std::sqrt(2.0);

enum Channel { kChU = 0, kChV1, kChV2, kChW1, kChW2, kChP, kChQ, kChR };

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Dryden option " + what);
}

// (1 - e^-r) / sqrt(r) and its companions: finite as r -> 0 (the held-noise gains scale as
// sqrt(r)).
double OverSqrt(double value, double r) { return r > 0.0 ? value / std::sqrt(r) : 0.0; }

// Augmented-state row for the q or r filter: z = [x1, x2, xq], xq' = (y - xq) / tau_q with y the
// unit-sigma transverse output. Matrices per step (A dt), so V = 0 gives A dt = 0: no division by
// V.
struct AugmentedRow {
  Eigen::RowVector3d phi;   // row 3 of the state transition
  Eigen::RowVector3d chol;  // exact mode: row 3 of the Cholesky factor (on eta1, eta2, eta3)
  double gamma = 0.0;       // zoh mode: row 3 of the held-noise input
};

// Exact mode: z = [p1, p2, xq], y = (sqrt3 p1 + (1 - sqrt3) p2) / sqrt2, unit-PSD noise on p1.
AugmentedRow ExactAugmentedRow(double r, double rq, const TransverseExactStep& c) {
  Eigen::Matrix3d a_dt;
  a_dt << -r, 0.0, 0.0, r, -r, 0.0, rq * kSqrt3 / kSqrt2, rq * (1.0 - kSqrt3) / kSqrt2, -rq;
  Eigen::Matrix3d bb_dt = Eigen::Matrix3d::Zero();
  bb_dt(0, 0) = 2.0 * r;
  // Van Loan: exp([[-A, BB^T], [0, A^T]] dt) = [[., G], [0, F]], Phi = F^T, Q = Phi G.
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.topLeftCorner<3, 3>() = -a_dt;
  m.topRightCorner<3, 3>() = bb_dt;
  m.bottomRightCorner<3, 3>() = a_dt.transpose();
  const Eigen::Matrix<double, 6, 6> e = m.exp();
  const Eigen::Matrix3d phi = e.bottomRightCorner<3, 3>().transpose();
  const Eigen::Matrix3d q = phi * e.topRightCorner<3, 3>();
  AugmentedRow row;
  row.phi = phi.row(2);
  // Rows 1-2 of the Cholesky factor are the closed-form ones, so the velocity realisation does not
  // depend on whether rates are computed.
  const double l11 = c.chol(0, 0);
  const double l21 = c.chol(1, 0);
  const double l22 = c.chol(1, 1);
  const double l31 = l11 > 0.0 ? q(2, 0) / l11 : 0.0;
  const double l32 = l22 > 0.0 ? (q(2, 1) - l31 * l21) / l22 : 0.0;
  const double l33 = std::sqrt(std::max(0.0, q(2, 2) - l31 * l31 - l32 * l32));
  row.chol << l31, l32, l33;
  return row;
}

// Held-noise mode: z = [x1, x2, xq] in the block's coordinates, y = x2, input = the held noise.
AugmentedRow ZohAugmentedRow(double r, double rq, double dt_s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = -r;
  m(1, 0) = (1.0 - kSqrt3) * r;
  m(1, 1) = -r;
  m(2, 1) = rq;
  m(2, 2) = -rq;
  const double g_r = std::sqrt(dt_s / kPi) * std::sqrt(r);  // g dt / tau with g = sqrt(tau / pi)
  m(0, 3) = g_r;
  m(1, 3) = kSqrt3 * g_r;
  const Eigen::Matrix4d e = m.exp();
  AugmentedRow row;
  row.phi = e.block<1, 3>(2, 0);
  row.gamma = e(2, 3);
  return row;
}

// Stationary covariance of the exact-mode augmented system, from A P + P A^T + B B^T = 0 written
// per metre flown (so it holds for any V): A/V = [[-1/L, 0, 0], [1/L, -1/L, 0], [k c1, k c2, -k]].
Eigen::Matrix3d StationaryAugmentedCovariance(double l_m, double k_per_m) {
  Eigen::Matrix3d a;
  a << -1.0 / l_m, 0.0, 0.0, 1.0 / l_m, -1.0 / l_m, 0.0, k_per_m * kSqrt3 / kSqrt2,
      k_per_m * (1.0 - kSqrt3) / kSqrt2, -k_per_m;
  Eigen::Matrix3d bb = Eigen::Matrix3d::Zero();
  bb(0, 0) = 2.0 / l_m;
  Eigen::Matrix<double, 9, 9> kron = Eigen::Matrix<double, 9, 9>::Zero();
  const Eigen::Matrix3d id = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      kron.block<3, 3>(3 * i, 3 * j) += id(i, j) * a + a(i, j) * id;  // I (x) A + A (x) I
    }
  }
  const Eigen::Matrix<double, 9, 1> vec_p =
      kron.partialPivLu().solve(-Eigen::Map<const Eigen::Matrix<double, 9, 1>>(bb.data()));
  Eigen::Matrix3d p = Eigen::Map<const Eigen::Matrix3d>(vec_p.data());
  return 0.5 * (p + p.transpose());
}

double SignQ(RateSignVariant v) { return v == RateSignVariant::kMinusQPlusR ? -1.0 : 1.0; }
double SignR(RateSignVariant v) { return v == RateSignVariant::kPlusQMinusR ? -1.0 : 1.0; }

}  // namespace

std::array<double, 3> RegularizedGammaP123(double x) {
  if (!(x >= 0.0)) throw std::invalid_argument("RegularizedGammaP: needs x >= 0");
  const double e = std::exp(-x);
  const double x2_2 = 0.5 * x * x;
  if (x < 1.0) {
    // e^-x sum_{k >= n} x^k / k!: positive terms only, no cancellation for small x.
    double term = x2_2 * x / 3.0;
    double sum3 = 0.0;
    for (int k = 3; k < 63 && term > 1e-18 * sum3; ++k) {
      sum3 += term;
      term *= x / (k + 1);
    }
    return {e * (sum3 + x2_2 + x), e * (sum3 + x2_2), e * sum3};
  }
  return {1.0 - e, 1.0 - e * (1.0 + x), 1.0 - e * (1.0 + x + x2_2)};
}

double RegularizedGammaP(int n, double x) {
  if (n < 1 || n > 3) throw std::invalid_argument("RegularizedGammaP: needs n in {1, 2, 3}");
  return RegularizedGammaP123(x)[static_cast<std::size_t>(n - 1)];
}

TransverseExactStep TransverseExactCoefficients(double r) {
  TransverseExactStep c;
  const double e = std::exp(-r);
  c.phi << e, 0.0, r * e, e;
  const std::array<double, 3> p = RegularizedGammaP123(2.0 * r);
  c.q(0, 0) = p[0];
  c.q(0, 1) = c.q(1, 0) = 0.5 * p[1];
  c.q(1, 1) = 0.5 * p[2];
  c.chol.setZero();
  if (c.q(0, 0) > 0.0) {
    c.chol(0, 0) = std::sqrt(c.q(0, 0));
    c.chol(1, 0) = c.q(0, 1) / c.chol(0, 0);
    c.chol(1, 1) = std::sqrt(std::max(0.0, c.q(1, 1) - c.chol(1, 0) * c.chol(1, 0)));
  }
  return c;
}

DrydenTurbulence::DrydenTurbulence(const DrydenOptions& o) : options_(o) {
  const double psi = o.from_deg * kPi / 180.0;
  rot_turbulence_to_N_ << std::cos(psi), -std::sin(psi), 0.0, std::sin(psi), std::cos(psi), 0.0,
      0.0, 0.0, 1.0;
  Require(std::isfinite(o.w20_mps) && o.w20_mps >= 0.0,
          "w20_mps = " + std::to_string(o.w20_mps) + ": allowed value >= 0 [m/s]");
  Require(std::isfinite(o.from_deg), "from_deg must be finite [deg]");
  Require(std::isfinite(o.l_high_m) && o.l_high_m > 0.0,
          "l_high_m = " + std::to_string(o.l_high_m) + ": allowed value > 0 [m]");
  Require(std::isfinite(o.wingspan_m) && o.wingspan_m > 0.0,
          "wingspan_m = " + std::to_string(o.wingspan_m) + ": allowed value > 0 [m]");
  Require(std::isfinite(o.airspeed_floor_mps) && o.airspeed_floor_mps >= 0.0,
          "airspeed_floor_mps = " + std::to_string(o.airspeed_floor_mps) +
              ": allowed value >= 0 [m/s]");
  if (o.mode == DrydenMode::kZoh) {
    Require(std::isfinite(o.noise_sample_time_s) && o.noise_sample_time_s > 0.0,
            "noise_sample_time_s = " + std::to_string(o.noise_sample_time_s) +
                ": allowed value > 0 [s]");
    Require(!o.stationary_start,
            "stationary_start is available only in the exact mode (the block starts at zero)");
    for (int i = 0; i < 4; ++i) zoh_rng_[i] = SimulinkNormalRng(static_cast<double>(o.seed + i));
    DrawHeldNoise();
  } else {
    for (int i = 0; i < 8; ++i) streams_[i] = NormalStream(o.seed, static_cast<std::uint64_t>(i));
  }
}

double DrydenTurbulence::Normal(int channel) { return streams_[channel].Next(); }

void DrydenTurbulence::DrawHeldNoise() {
  const double scale = std::sqrt(kPi / options_.noise_sample_time_s);  // N(0, pi/Ts), §1.6
  for (int i = 0; i < 4; ++i) held_noise_(i) = zoh_rng_[i].NextNormal() * scale;
}

DrydenScales DrydenTurbulence::LowScales(double h_m) const {
  return LowAltitudeScales(h_m, options_.w20_mps, options_.spec);
}

DrydenScales DrydenTurbulence::HighScales(double h_m) const {
  return HighAltitudeScales(h_m, options_.poe, options_.l_high_m, options_.spec);
}

void DrydenTurbulence::Initialise(double h_m) {
  initialised_ = true;
  if (!options_.stationary_start) return;  // the block starts from zero states
  // Normalised states: u, p ~ N(0,1); [p1 p2] ~ N(0, [[1, 1/2], [1/2, 1/2]]). Both banks share the
  // noise, so they share the initial draw as well.
  const double u = Normal(kChU);
  const double v1 = Normal(kChV1), v2 = Normal(kChV2);
  const double w1 = Normal(kChW1), w2 = Normal(kChW2);
  const double p = Normal(kChP);
  const double eq = Normal(kChQ), er = Normal(kChR);
  for (Bank* bank : {&low_, &high_}) {
    const DrydenScales s = bank == &low_ ? LowScales(h_m) : HighScales(h_m);
    bank->u = u;
    bank->p = p;
    if (options_.rates) {
      const double b = options_.wingspan_m;
      const Eigen::Matrix3d pw =
          StationaryAugmentedCovariance(TransverseLength8785(s.spec, s.l_w_m), kPi / (4.0 * b));
      const Eigen::Matrix3d pv =
          StationaryAugmentedCovariance(TransverseLength8785(s.spec, s.l_v_m), kPi / (3.0 * b));
      const Eigen::Vector3d zw = pw.llt().matrixL() * Eigen::Vector3d(w1, w2, eq);
      const Eigen::Vector3d zv = pv.llt().matrixL() * Eigen::Vector3d(v1, v2, er);
      bank->w = zw.head<2>();
      bank->q = zw(2);
      bank->v = zv.head<2>();
      bank->r = zv(2);
    } else {
      bank->v = Eigen::Vector2d(v1, 0.5 * v1 + 0.5 * v2);
      bank->w = Eigen::Vector2d(w1, 0.5 * w1 + 0.5 * w2);
    }
  }
}

DrydenOutput DrydenTurbulence::Step(double t_s, double dt_s, double h_m, double airspeed_mps) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("Dryden Step: dt_s = " + std::to_string(dt_s) +
                                ": allowed value > 0 [s]");
  }
  if (!std::isfinite(h_m))
    h_m = 0.0;  // the flight path does not throw; a NaN state is caught
                // by the plant's own checks
  if (!initialised_) Initialise(h_m);
  const BankScales scales = ScalesInUse(h_m);
  BringBanksIntoUse(scales);
  const DrydenOutput out = OutputOf(scales);
  const double v = std::max(std::isfinite(airspeed_mps) ? std::max(airspeed_mps, 0.0) : 0.0,
                            options_.airspeed_floor_mps);
  if (options_.mode == DrydenMode::kExact) {
    AdvanceExact(dt_s, scales, v);
  } else {
    AdvanceZoh(t_s, dt_s, scales, v);
  }
  return out;
}

double DrydenTurbulence::HighBankWeight(double h_m) {
  // Thresholds compared in metres (304.8 m, 609.6 m exactly), not after a rounding ft conversion.
  const double h_low_m = FeetToMeters(kLowAltitudeCeilingFt);
  const double h_high_m = FeetToMeters(kHighAltitudeFloorFt);
  if (h_m >= h_high_m) return 1.0;
  if (h_m > h_low_m) return (h_m - h_low_m) / (h_high_m - h_low_m);
  return 0.0;
}

DrydenTurbulence::BankScales DrydenTurbulence::ScalesInUse(double h_m) const {
  BankScales s;
  s.high_weight = HighBankWeight(h_m);
  if (s.high_weight < 1.0) s.low = LowScales(h_m);
  if (s.high_weight > 0.0) s.high = HighScales(h_m);
  return s;
}

void DrydenTurbulence::BringBanksIntoUse(const BankScales& s) {
  // A returning bank takes the running bank's normalised state (the header says why).
  if (s.low && !low_in_use_) low_ = high_;
  if (s.high && !high_in_use_) high_ = low_;
  low_in_use_ = s.low.has_value();
  high_in_use_ = s.high.has_value();
}

void DrydenTurbulence::AdvanceExact(double dt_s, const BankScales& s, double v_mps) {
  Noise n{};
  n.u = Normal(kChU);
  n.v1 = Normal(kChV1);
  n.v2 = Normal(kChV2);
  n.w1 = Normal(kChW1);
  n.w2 = Normal(kChW2);
  n.p = options_.rates ? Normal(kChP) : 0.0;
  n.q = options_.rates ? Normal(kChQ) : 0.0;
  n.r = options_.rates ? Normal(kChR) : 0.0;
  if (s.low) AdvanceBankExact(low_, *s.low, n, dt_s, v_mps);
  if (s.high) AdvanceBankExact(high_, *s.high, n, dt_s, v_mps);
}

void DrydenTurbulence::AdvanceBankExact(Bank& bank, const DrydenScales& s, const Noise& n,
                                        double dt_s, double v_mps) const {
  const double dist = v_mps * dt_s;  // [m] flown through the air this step
  // u: Ornstein-Uhlenbeck, x+ = a x + sqrt(1 - a^2) eta (§5.2).
  const double r_u = dist / s.l_u_m;
  bank.u = std::exp(-r_u) * bank.u + std::sqrt(-std::expm1(-2.0 * r_u)) * n.u;
  const double r_v = dist / TransverseLength8785(s.spec, s.l_v_m);
  const double r_w = dist / TransverseLength8785(s.spec, s.l_w_m);
  const TransverseExactStep cv = TransverseExactCoefficients(r_v);
  const TransverseExactStep cw = TransverseExactCoefficients(r_w);
  if (options_.rates) {
    const double b = options_.wingspan_m;
    const AugmentedRow rq = ExactAugmentedRow(r_w, dist * kPi / (4.0 * b), cw);
    const AugmentedRow rr = ExactAugmentedRow(r_v, dist * kPi / (3.0 * b), cv);
    bank.q = rq.phi.dot(Eigen::Vector3d(bank.w(0), bank.w(1), bank.q)) +
             rq.chol.dot(Eigen::Vector3d(n.w1, n.w2, n.q));
    bank.r = rr.phi.dot(Eigen::Vector3d(bank.v(0), bank.v(1), bank.r)) +
             rr.chol.dot(Eigen::Vector3d(n.v1, n.v2, n.r));
    const double r_p = dist * kPi / (4.0 * b);
    bank.p = std::exp(-r_p) * bank.p + std::sqrt(-std::expm1(-2.0 * r_p)) * n.p;
  }
  bank.v = cv.phi * bank.v + cv.chol * Eigen::Vector2d(n.v1, n.v2);
  bank.w = cw.phi * bank.w + cw.chol * Eigen::Vector2d(n.w1, n.w2);
}

void DrydenTurbulence::AdvanceZoh(double t_s, double dt_s, const BankScales& s, double v_mps) {
  const double ts = options_.noise_sample_time_s;
  const double eps = 1e-9 * ts;  // a hit this close to the step end belongs to the next step
  const double t_end = t_s + dt_s;
  double t_cur = t_s;
  // A step that crosses sample hits is split at them, so any dt works (exact for the held noise).
  while (static_cast<double>(next_hit_) * ts < t_end - eps) {
    const double t_hit = static_cast<double>(next_hit_) * ts;
    if (t_hit > t_cur) {
      AdvanceZohSegment(t_hit - t_cur, s, v_mps);
      t_cur = t_hit;
    }
    DrawHeldNoise();
    ++next_hit_;
  }
  if (t_end > t_cur) AdvanceZohSegment(t_end - t_cur, s, v_mps);
}

void DrydenTurbulence::AdvanceZohSegment(double dt_s, const BankScales& s, double v_mps) {
  if (s.low) AdvanceBankZoh(low_, *s.low, dt_s, v_mps);
  if (s.high) AdvanceBankZoh(high_, *s.high, dt_s, v_mps);
}

void DrydenTurbulence::AdvanceBankZoh(Bank& bank, const DrydenScales& s, double dt_s,
                                      double v_mps) const {
  // Exact ZOH of the block's filters for the held noise n ~ N(0, pi/Ts) (§5.3).
  const double dist = v_mps * dt_s;
  const double sqrt_dt_pi = std::sqrt(dt_s / kPi);
  const double r_u = dist / s.l_u_m;
  // sqrt(2 tau / pi) E1 = sqrt(2) sqrt(dt/pi) E1 / sqrt(r)
  bank.u = std::exp(-r_u) * bank.u +
           kSqrt2 * sqrt_dt_pi * OverSqrt(-std::expm1(-r_u), r_u) * held_noise_(0);
  const auto transverse = [&](Eigen::Vector2d& x, double r, double noise) {
    const double e = std::exp(-r);
    const std::array<double, 3> gamma_p = RegularizedGammaP123(r);
    const double e1 = gamma_p[0];
    const double e2 = gamma_p[1];
    const Eigen::Vector2d next(
        e * x(0) + sqrt_dt_pi * OverSqrt(e1, r) * noise,
        e * (x(1) + (1.0 - kSqrt3) * r * x(0)) +
            sqrt_dt_pi * OverSqrt(kSqrt3 * e1 + (1.0 - kSqrt3) * e2, r) * noise);
    return next;
  };
  const double r_v = dist / TransverseLength8785(s.spec, s.l_v_m);
  const double r_w = dist / TransverseLength8785(s.spec, s.l_w_m);
  const Eigen::Vector2d v_next = transverse(bank.v, r_v, held_noise_(1));
  const Eigen::Vector2d w_next = transverse(bank.w, r_w, held_noise_(2));
  if (options_.rates) {
    const double b = options_.wingspan_m;
    const AugmentedRow rq = ZohAugmentedRow(r_w, dist * kPi / (4.0 * b), dt_s);
    const AugmentedRow rr = ZohAugmentedRow(r_v, dist * kPi / (3.0 * b), dt_s);
    bank.q = rq.phi.dot(Eigen::Vector3d(bank.w(0), bank.w(1), bank.q)) + rq.gamma * held_noise_(2);
    bank.r = rr.phi.dot(Eigen::Vector3d(bank.v(0), bank.v(1), bank.r)) + rr.gamma * held_noise_(1);
    // p: x+ = e^-rp x + g_p (1 - e^-rp) n, g_p = sqrt(0.8/V) (pi/(4b))^(1/6) Lw^(-1/3).
    const double r_p = dist * kPi / (4.0 * b);
    const double l_w = TransverseLength8785(s.spec, s.l_w_m);
    const double gain = v_mps > 0.0
                            ? std::sqrt(0.8 / v_mps) * std::pow(kPi / (4.0 * b), 1.0 / 6.0) /
                                  std::cbrt(l_w) * -std::expm1(-r_p)
                            : 0.0;
    bank.p = std::exp(-r_p) * bank.p + gain * held_noise_(3);
  }
  bank.v = v_next;
  bank.w = w_next;
}

Eigen::Matrix<double, 6, 1> DrydenTurbulence::BankOutput(const Bank& bank,
                                                         const DrydenScales& s) const {
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  const bool exact = options_.mode == DrydenMode::kExact;
  // Unit-sigma transverse outputs: (sqrt3 p1 + (1 - sqrt3) p2) / sqrt2 (exact) or x2 (block).
  const double v_unit =
      exact ? (kSqrt3 * bank.v(0) + (1.0 - kSqrt3) * bank.v(1)) / kSqrt2 : bank.v(1);
  const double w_unit =
      exact ? (kSqrt3 * bank.w(0) + (1.0 - kSqrt3) * bank.w(1)) / kSqrt2 : bank.w(1);
  out(0) = s.sigma_u_mps * bank.u;
  out(1) = s.sigma_v_mps * v_unit;
  out(2) = s.sigma_w_mps * w_unit;
  if (options_.rates) {
    const double b = options_.wingspan_m;
    out(3) = exact ? SigmaP(s, b) * bank.p : s.sigma_w_mps * bank.p;
    // q = s_q x_q' of the block, x_q' = (w/V - x_q) pi V / (4b): V cancels in these states.
    out(4) = SignQ(options_.variant) * s.sigma_w_mps * kPi / (4.0 * b) * (w_unit - bank.q);
    out(5) = SignR(options_.variant) * s.sigma_v_mps * kPi / (3.0 * b) * (v_unit - bank.r);
  }
  return out;
}

DrydenOutput DrydenTurbulence::Output(double h_m) const { return OutputOf(ScalesInUse(h_m)); }

DrydenOutput DrydenTurbulence::OutputOf(const BankScales& s) const {
  // A bank not in use shows the state it would take when it comes back (BringBanksIntoUse).
  const Bank& low = low_in_use_ ? low_ : high_;
  const Bank& high = high_in_use_ ? high_ : low_;
  Eigen::Matrix<double, 6, 1> lo = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> hi = Eigen::Matrix<double, 6, 1>::Zero();
  if (s.low) lo = BankOutput(low, *s.low);
  if (s.high) hi = BankOutput(high, *s.high);
  // The block blends the two banks' outputs, not their parameters (§1.5).
  Eigen::Matrix<double, 6, 1> mix = lo;
  if (!s.low) {
    mix = hi;
  } else if (s.high) {
    mix = lo + (hi - lo) * s.high_weight;
  }
  DrydenOutput out;
  out.high_weight = s.high_weight;
  out.uvw_low_mps = lo.head<3>();
  out.uvw_high_mps = hi.head<3>();
  out.uvw_mps = mix.head<3>();
  out.pqr_rps = mix.tail<3>();
  out.v_N = rot_turbulence_to_N_ * out.uvw_mps;
  out.w_N = rot_turbulence_to_N_ * out.pqr_rps;
  return out;
}

}  // namespace arclmi::env
