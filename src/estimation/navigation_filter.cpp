#include "arclmi/estimation/navigation_filter.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "arclmi/estimation/covariance_prediction.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::estimation {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
namespace ei = error_index;

[[noreturn]] void Fail(const std::string& field, double value, const std::string& allowed,
                       const std::string& unit) {
  std::ostringstream msg;
  msg << "estimator." << field << " = " << value << ": allowed " << allowed << " [" << unit << "]";
  throw std::invalid_argument(msg.str());
}

void RequireRange(const std::string& field, double v, double lo, double hi,
                  const std::string& unit) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream range;
    range << "[" << lo << ", " << hi << "]";
    Fail(field, v, range.str(), unit);
  }
}

Matrix3d Skew(const Vector3d& v) {
  Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// The unit quaternion of rotation vector theta [rad].
Quaterniond ExpRotation(const Vector3d& theta) {
  const double a = theta.norm();
  if (a < 1e-8)
    return Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z()).normalized();
  const double s = std::sin(0.5 * a) / a;
  return Quaterniond(std::cos(0.5 * a), s * theta.x(), s * theta.y(), s * theta.z());
}

// The rotation vector of unit quaternion q (the shorter way round).
Vector3d LogRotation(Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vector3d u = q.vec();
  const double s = u.norm();
  if (s < 1e-12) return 2.0 * u;
  return 2.0 * std::atan2(s, q.w()) / s * u;
}

// [m/Pa] d(ISA altitude)/d(pressure) at pressure p_pa.
double AltitudePerPascal(double p_pa) {
  const double dp = 1.0;
  return (sensors::IsaAltitudeM(p_pa + dp) - sensors::IsaAltitudeM(p_pa - dp)) / (2.0 * dp);
}

// The strict upper triangle of square block m from its lower triangle.
template <class Block>
void CopyLowerToUpper(Block&& m) {
  for (int j = 1; j < m.cols(); ++j) {
    for (int i = 0; i < j; ++i) m(i, j) = m(j, i);
  }
}

}  // namespace

const char* ToString(Aid aid) {
  switch (aid) {
    case Aid::kGpsPosition:
      return "gps_position";
    case Aid::kGpsVelocity:
      return "gps_velocity";
    case Aid::kBaro:
      return "baro";
    case Aid::kMag:
      return "mag";
    case Aid::kZeroVelocity:
      return "zero_velocity";
    case Aid::kStartPosition:
      return "start_position";
  }
  return "unknown";
}

void FilterConfig::Validate() const {
  RequireRange("g_mps2", g_mps2, 0.1, 100.0, "m/s^2");
  RequireRange("predict_period_s", predict_period_s, 1e-3, 0.05, "s");
  RequireRange("gps_delay_s", gps_delay_s, 0.0, 1.0, "s");
  RequireRange("baro_delay_s", baro_delay_s, 0.0, 1.0, "s");
  RequireRange("mag_delay_s", mag_delay_s, 0.0, 1.0, "s");
  const double max_delay = std::max({gps_delay_s, baro_delay_s, mag_delay_s});
  RequireRange("delay_horizon_s", delay_horizon_s, max_delay, 2.0, "s (>= every delay)");
  for (const auto& [name, v] : {std::pair<const char*, double>{"gyro_noise_psd", gyro_noise_psd},
                                {"accel_noise_psd", accel_noise_psd},
                                {"gyro_bias_psd", gyro_bias_psd},
                                {"accel_bias_psd", accel_bias_psd},
                                {"baro_bias_psd", baro_bias_psd}}) {
    RequireRange(name, v, 0.0, 1e6, "PSD unit");
  }
  for (int i = 0; i < 3; ++i) {
    RequireRange("gps_bias_sigma_m", gps_bias_sigma_m(i), 1e-3, 1e3, "m");
    RequireRange("gps_position_sigma_m", gps_position_sigma_m(i), 1e-5, 1e3, "m");
    RequireRange("gps_velocity_sigma_mps", gps_velocity_sigma_mps(i), 1e-5, 1e2, "m/s");
    RequireRange("accel_bias_sigma_mps2", accel_bias_sigma_mps2(i), 1e-6, 10.0, "m/s^2");
  }
  RequireRange("gps_bias_correlation_time_s", gps_bias_correlation_time_s, 1.0, 1e7, "s");
  RequireRange("baro_pressure_sigma_pa", baro_pressure_sigma_pa, 1e-3, 1e4, "Pa");
  RequireRange("baro_home_altitude_msl_m", baro_home_altitude_msl_m, -500.0, 10000.0, "m");
  RequireRange("mag_sigma_gauss", mag_sigma_gauss, 1e-6, 1.0, "G");
  if (!mag_field_N_gauss.allFinite() || mag_field_N_gauss.head<2>().norm() < 1e-3)
    throw std::invalid_argument(
        "estimator.mag_field_N_gauss: needs a finite field with a horizontal component >= 0.001 G");
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"gps_position_gate", gps_position_gate},
        {"gps_velocity_gate", gps_velocity_gate},
        {"baro_gate", baro_gate},
        {"mag_gate", mag_gate}}) {
    RequireRange(name, v, 1.0, 1e6, "SD");
  }
  RequireRange("baro_fusion_rate_hz", baro_fusion_rate_hz, 0.1, 1000.0, "Hz");
  RequireRange("mag_fusion_rate_hz", mag_fusion_rate_hz, 0.1, 1000.0, "Hz");
  RequireRange("output_velocity_tau_s", output_velocity_tau_s, predict_period_s, 10.0, "s");
  RequireRange("output_position_tau_s", output_position_tau_s, predict_period_s, 10.0, "s");
  RequireRange("coarse_alignment_s", coarse_alignment_s, 0.05, 600.0, "s");
  RequireRange("alignment_s", alignment_s, coarse_alignment_s, 3600.0, "s (>= coarse_alignment_s)");
  if (!start_p_N_m.allFinite() || !start_v_N_mps.allFinite())
    throw std::invalid_argument("estimator.start_p_N_m, start_v_N_mps: must be finite [m, m/s]");
  RequireRange("zero_velocity_sigma_mps", zero_velocity_sigma_mps, 1e-5, 10.0, "m/s");
  RequireRange("zero_position_sigma_m", zero_position_sigma_m, 1e-5, 10.0, "m");
  RequireRange("start_position_sigma_m", start_position_sigma_m, 1e-5, 100.0, "m");
  RequireRange("gyro_bias_limit_radps", gyro_bias_limit_radps, 1e-3, 10.0, "rad/s");
  RequireRange("accel_bias_limit_mps2", accel_bias_limit_mps2, 1e-3, 50.0, "m/s^2");
}

namespace {

// The IMU's white-noise and bias PSDs and the accelerometer bias's sigma.
void SetImuNoise(const sensors::ImuSpec& imu, FilterConfig& c) {
  auto white_psd = [&](const sensors::TriadSpec& t) {
    // ND one-sided -> two-sided PSD ND^2 / 2, plus quantisation as white noise of LSB^2 / 12.
    return 0.5 * t.noise_density * t.noise_density +
           t.resolution * t.resolution / 12.0 / imu.rate_hz;
  };
  auto bias_psd = [](const sensors::TriadSpec& t) {
    // The Gauss-Markov bias's short-term growth 2 sigma^2 / T, plus the random walk.
    return t.bias_random_walk * t.bias_random_walk +
           2.0 * t.bias_instability_sigma * t.bias_instability_sigma / t.bias_correlation_time_s;
  };
  c.gyro_noise_psd = white_psd(imu.gyro);
  c.accel_noise_psd = white_psd(imu.accel);
  c.gyro_bias_psd = bias_psd(imu.gyro);
  c.accel_bias_psd = bias_psd(imu.accel);
  for (int i = 0; i < 3; ++i) {
    c.accel_bias_sigma_mps2(i) =
        std::hypot(imu.accel.turn_on_bias_sigma(i), imu.accel.bias_instability_sigma);
  }
}

// The barometer's pressure sigma and its offset's drift as an altitude PSD; the magnetometer's
// field and sigma.
void SetBaroMagNoise(const sensors::BaroSpec& b, const sensors::MagSpec& m, FilterConfig& c) {
  c.baro_home_altitude_msl_m = b.home_altitude_msl_m;
  c.baro_pressure_sigma_pa =
      std::sqrt(b.noise_pa * b.noise_pa + b.resolution_pa * b.resolution_pa / 12.0);
  const double m_per_pa = AltitudePerPascal(sensors::IsaPressurePa(b.home_altitude_msl_m));
  c.baro_bias_psd = std::pow(b.offset_random_walk_pa_per_sqrt_s * m_per_pa, 2);

  c.mag_field_N_gauss = m.field_N_gauss;
  c.mag_sigma_gauss =
      std::sqrt(m.noise_gauss * m.noise_gauss + m.resolution_gauss * m.resolution_gauss / 12.0 +
                m.hard_iron_sigma_gauss * m.hard_iron_sigma_gauss);
}

// The GNSS position and velocity sigmas (white plus quantisation) and its Gauss-Markov bias.
void SetGpsNoise(const sensors::GpsSpec& g, FilterConfig& c) {
  const Vector3d res(g.north_resolution_m, g.east_resolution_m, g.down_resolution_m);
  const Vector3d white(g.horizontal_white_m, g.horizontal_white_m, g.vertical_white_m);
  const Vector3d vel(g.horizontal_velocity_sigma_mps, g.horizontal_velocity_sigma_mps,
                     g.vertical_velocity_sigma_mps);
  for (int i = 0; i < 3; ++i) {
    c.gps_position_sigma_m(i) =
        std::max(std::sqrt(white(i) * white(i) + res(i) * res(i) / 12.0), 1e-5);
    c.gps_velocity_sigma_mps(i) = std::max(
        std::sqrt(vel(i) * vel(i) + g.velocity_resolution_mps * g.velocity_resolution_mps / 12.0),
        1e-5);
  }
  c.gps_bias_sigma_m =
      Vector3d(g.horizontal_gm_sigma_m, g.horizontal_gm_sigma_m, g.vertical_gm_sigma_m)
          .cwiseMax(1e-3);
  c.gps_bias_correlation_time_s = g.gm_correlation_time_s;
}

}  // namespace

FilterConfig FilterConfigForSensors(const sensors::SensorSuiteSpec& spec, double g_mps2,
                                    const Vector3d& start_p_N_m) {
  spec.Validate();
  if (spec.Ideal())
    throw std::invalid_argument("FilterConfigForSensors: the ideal profile has no sensors");
  FilterConfig c;
  c.g_mps2 = g_mps2;
  c.start_p_N_m = start_p_N_m;
  c.gps_delay_s = spec.gps.latency_s;
  c.baro_delay_s = spec.baro.latency_s;
  c.mag_delay_s = spec.mag.latency_s;
  // The horizon lags the newest frame by at least the largest delay plus half a frame.
  c.delay_horizon_s =
      std::max({c.gps_delay_s, c.baro_delay_s, c.mag_delay_s}) + 0.5 * c.predict_period_s;
  SetImuNoise(spec.imu, c);
  SetBaroMagNoise(spec.baro, spec.mag, c);
  SetGpsNoise(spec.gps, c);
  c.Validate();
  return c;
}

Vector3d AttitudeErrorNed(const Quaterniond& q_true, const Quaterniond& q_hat) {
  return LogRotation((q_true.normalized() * q_hat.normalized().inverse()).normalized());
}

double AttitudeErrorAngle(const Quaterniond& q_true, const Quaterniond& q_hat) {
  const Quaterniond d = q_true * q_hat.conjugate();
  // atan of the ratio: half the instructions of atan2 (|w| = 0 gives atan(inf) = pi / 2).
  return 2.0 * std::atan(d.vec().norm() / std::abs(d.w()));
}

Quaterniond AttitudeFromGravityAndField(const Vector3d& f_B, const Vector3d& m_B,
                                        const Vector3d& m_N) {
  // At rest f_B = -g R_NB^T e3: roll and pitch from the direction of gravity in B.
  vehicle::EulerAngles e;
  e.phi_rad = std::atan2(-f_B.y(), -f_B.z());
  e.theta_rad = std::atan2(f_B.x(), std::hypot(f_B.y(), f_B.z()));
  // Levelled field R_y(theta) R_x(phi) m_B = R_z(psi)^T m_N: psi is the difference of the
  // horizontal directions of m_N and of the levelled field.
  const Matrix3d R_tilt = vehicle::RotationNedFromBody({e.phi_rad, e.theta_rad, 0.0});
  const Vector3d m_level = R_tilt * m_B;
  e.psi_rad = std::atan2(m_N.y(), m_N.x()) - std::atan2(m_level.y(), m_level.x());
  e.psi_rad = std::atan2(std::sin(e.psi_rad), std::cos(e.psi_rad));
  return vehicle::QuaternionFromEuler(e);
}

namespace {

// The derivatives of the coarse alignment's attitude error Log(A(f, m) q^-1) with respect to the
// mean specific force f and the mean field m (central differences), at the attitude q = A(f, m).
void AlignmentJacobians(const Vector3d& f, const Vector3d& m, const Vector3d& m_N,
                        const Quaterniond& q, Matrix3d* J_f, Matrix3d* J_m) {
  for (int i = 0; i < 3; ++i) {
    const double hf = 1e-5 * std::max(f.norm(), 1.0);
    const double hm = 1e-6 * std::max(m.norm(), 1e-3);
    Vector3d df = Vector3d::Zero(), dm = Vector3d::Zero();
    df(i) = hf;
    dm(i) = hm;
    J_f->col(i) = (AttitudeErrorNed(AttitudeFromGravityAndField(f + df, m, m_N), q) -
                   AttitudeErrorNed(AttitudeFromGravityAndField(f - df, m, m_N), q)) /
                  (2.0 * hf);
    J_m->col(i) = (AttitudeErrorNed(AttitudeFromGravityAndField(f, m + dm, m_N), q) -
                   AttitudeErrorNed(AttitudeFromGravityAndField(f, m - dm, m_N), q)) /
                  (2.0 * hm);
  }
}

}  // namespace

NavigationFilter::NavigationFilter(const FilterConfig& config) : config_(config) {
  config_.Validate();
  frame_lag_ =
      static_cast<int>(std::ceil(config_.delay_horizon_s / config_.predict_period_s - 1e-9));
  frame_lag_ = std::max(frame_lag_, 1);
  const std::size_t n = static_cast<std::size_t>(frame_lag_) + 1;
  frames_ = Ring<Frame>(n);
  outputs_ = Ring<OutputState>(n);
  // Observations wait at most the horizon lag: a few of each kind are ever pending.
  const std::size_t obs = static_cast<std::size_t>(std::ceil(config_.delay_horizon_s * 100.0) +
                                                   8.0);  // up to 100 Hz per kind
  gps_obs_ = Ring<Observation>(obs);
  baro_obs_ = Ring<Observation>(obs);
  mag_obs_ = Ring<Observation>(obs);
}

void NavigationFilter::Add(const sensors::SensorReadings& r) {
  if (r.baro) AddBaro(*r.baro);
  if (r.mag) AddMag(*r.mag);
  if (r.gps) AddGps(*r.gps);
  if (r.imu) AddImu(*r.imu);
}

void NavigationFilter::AddBaro(const sensors::BaroSample& s) {
  if (!std::isfinite(s.pressure_pa) || !std::isfinite(s.t_s) || s.pressure_pa <= 0.0) {
    ++non_finite_;
    return;
  }
  const double h = sensors::IsaAltitudeM(s.pressure_pa) - config_.baro_home_altitude_msl_m;
  if (phase_ == Phase::kCoarse) {
    sum_baro_height_m_ += h;
    ++n_baro_;
    return;
  }
  Average(&baro_acc_, s.t_s, Vector3d(h - baro_datum_m_, 0.0, 0.0), config_.baro_fusion_rate_hz,
          config_.baro_delay_s, &baro_obs_);
}

void NavigationFilter::Average(Averaging* acc, double t_s, const Vector3d& value, double rate_hz,
                               double delay_s, Ring<Observation>* out) {
  if (acc->n == 0) acc->t0_s = t_s;
  acc->sum_t_s += t_s;
  acc->sum += value;
  ++acc->n;
  if (t_s - acc->t0_s < 1.0 / rate_hz - 0.5 * imu_dt_s_ && acc->n < 64) return;
  // One observation: the mean, valid at the mean time less the delay, with n samples' weight.
  Observation o;
  o.weight = static_cast<double>(acc->n);
  o.t_s = acc->sum_t_s / o.weight - delay_s;
  o.a = acc->sum / o.weight;
  out->push_back(o);
  *acc = Averaging{};
}

void NavigationFilter::AddMag(const sensors::MagSample& s) {
  if (!s.m_B_gauss.allFinite() || !std::isfinite(s.t_s)) {
    ++non_finite_;
    return;
  }
  if (phase_ == Phase::kCoarse) {
    sum_mag_ += s.m_B_gauss;
    ++n_mag_;
    return;
  }
  Average(&mag_acc_, s.t_s, s.m_B_gauss, config_.mag_fusion_rate_hz, config_.mag_delay_s,
          &mag_obs_);
}

void NavigationFilter::AddGps(const sensors::GpsSample& s) {
  if (!s.p_N_m.allFinite() || !s.v_N_mps.allFinite() || !std::isfinite(s.t_s)) {
    ++non_finite_;
    return;
  }
  if (phase_ == Phase::kCoarse) return;  // the filter is not running yet
  Observation o;
  o.t_s = s.t_s - config_.gps_delay_s;
  o.a = s.p_N_m;
  o.b = s.v_N_mps;
  gps_obs_.push_back(o);
}

void NavigationFilter::AddImu(const sensors::ImuSample& s) {
  if (!s.gyro_B_radps.allFinite() || !s.accel_B_mps2.allFinite() || !std::isfinite(s.t_s) ||
      !(s.dt_s > 0.0)) {
    ++non_finite_;
    return;
  }
  if (!started_) {
    started_ = true;
    t_first_s_ = s.t_s - s.dt_s;
  }
  imu_dt_s_ = s.dt_s;
  if (phase_ == Phase::kCoarse) {
    CoarseAlign(s);
    last_imu_ = s;
    return;
  }
  PredictOutput(s);
  Downsample(s);
  last_imu_ = s;
}

void NavigationFilter::CoarseAlign(const sensors::ImuSample& s) {
  sum_accel_ += s.accel_B_mps2;
  sum_gyro_ += s.gyro_B_radps;
  ++n_imu_;
  output_.t_s = s.t_s;
  if (s.t_s - t_first_s_ + 1e-9 >= config_.coarse_alignment_s && n_mag_ > 0 && n_baro_ > 0) {
    InitialiseFromCoarse();
    t_horizon_s_ = s.t_s;
  }
}

void NavigationFilter::InitialiseFromCoarse() {
  const double n = static_cast<double>(n_imu_);
  const Vector3d f = sum_accel_ / n;
  const Vector3d w = sum_gyro_ / n;
  const Vector3d m = sum_mag_ / static_cast<double>(n_mag_);

  q_ = AttitudeFromGravityAndField(f, m, config_.mag_field_N_gauss);
  v_ = config_.start_v_N_mps;
  p_ = config_.start_p_N_m + v_ * (output_.t_s - (t_first_s_ + config_.alignment_s));
  bg_ = w.cwiseMax(-config_.gyro_bias_limit_radps).cwiseMin(config_.gyro_bias_limit_radps);
  ba_.setZero();
  bh_ = 0.0;
  bgps_.setZero();
  // The barometer's datum: its mean height at the known start height reads as b_h = 0.
  baro_datum_m_ = sum_baro_height_m_ / static_cast<double>(n_baro_) - (-config_.start_p_N_m.z());
  InitialiseCovariance(f, m, n * imu_dt_s_);

  output_.valid = true;
  output_.p_N_m = p_;
  output_.v_N_mps = v_;
  output_.q_NB = q_;
  accumulating_ = Frame{};
  phase_ = Phase::kFine;
}

void NavigationFilter::InitialiseCovariance(const Vector3d& f, const Vector3d& m,
                                            double window_s) {
  // The linearised error of the coarse alignment. With f = f_true + e_f (e_f the accelerometer
  // bias plus the mean noise) and m = m_true + e_m, the attitude error is
  // dtheta = Log(A(f_true, m_true) A(f, m)^-1) ~ -J_f e_f - J_m e_m.
  Matrix3d J_f, J_m;
  AlignmentJacobians(f, m, config_.mag_field_N_gauss, q_, &J_f, &J_m);
  const Matrix3d sigma_ba = config_.accel_bias_sigma_mps2.array().square().matrix().asDiagonal();
  const Matrix3d sigma_ef = sigma_ba + Matrix3d::Identity() * (config_.accel_noise_psd / window_s);
  const Matrix3d sigma_em =
      Matrix3d::Identity() *
      (config_.mag_sigma_gauss * config_.mag_sigma_gauss / static_cast<double>(n_mag_));
  P_.setZero();
  P_.block<3, 3>(ei::kPosition, ei::kPosition) =
      Matrix3d::Identity() * std::pow(config_.start_position_sigma_m, 2);
  P_.block<3, 3>(ei::kVelocity, ei::kVelocity) =
      Matrix3d::Identity() * std::pow(config_.zero_velocity_sigma_mps, 2);
  P_.block<3, 3>(ei::kAttitude, ei::kAttitude) =
      J_f * sigma_ef * J_f.transpose() + J_m * sigma_em * J_m.transpose();
  P_.block<3, 3>(ei::kAttitude, ei::kAccelBias) = -J_f * sigma_ba;
  P_.block<3, 3>(ei::kAccelBias, ei::kAttitude) = -sigma_ba * J_f.transpose();
  P_.block<3, 3>(ei::kAccelBias, ei::kAccelBias) = sigma_ba;
  P_.block<3, 3>(ei::kGyroBias, ei::kGyroBias) =
      Matrix3d::Identity() * (config_.gyro_noise_psd / window_s);
  const double p_datum = sensors::IsaPressurePa(config_.baro_home_altitude_msl_m +
                                                sum_baro_height_m_ / static_cast<double>(n_baro_));
  const double sigma_h = config_.baro_pressure_sigma_pa * std::abs(AltitudePerPascal(p_datum));
  P_(ei::kBaroBias, ei::kBaroBias) = sigma_h * sigma_h / static_cast<double>(n_baro_);
  P_.block<3, 3>(ei::kGpsBias, ei::kGpsBias) =
      config_.gps_bias_sigma_m.array().square().matrix().asDiagonal();
  CopyLowerToUpper(P_);  // J Sigma J^T rounds differently above and below its diagonal
}

void NavigationFilter::PredictOutput(const sensors::ImuSample& s) {
  const double dt = s.dt_s;
  // Samples are instants: the interval (t - dt, t] is integrated with the mean of its two ends.
  const Vector3d w = 0.5 * (s.gyro_B_radps + last_imu_.gyro_B_radps) - bg_;
  const Vector3d f = 0.5 * (s.accel_B_mps2 + last_imu_.accel_B_mps2) - ba_;
  // Rotation over the sample (second-order small-angle quaternion; |theta| < 0.05 rad per sample
  // at rates below 50 rad/s and 1 kHz) plus the correction towards the EKF's attitude. The norm
  // drifts by |theta|^4 / 128 per sample at most: renormalised once per frame (Downsample).
  const Vector3d th = w * dt + delta_angle_correction_;
  const double a2 = th.squaredNorm();
  const Quaterniond dq(1.0 - a2 / 8.0, 0.5 * th.x(), 0.5 * th.y(), 0.5 * th.z());
  NavigationOutput& o = output_;
  o.q_NB = o.q_NB * dq;
  const Vector3d v_new = o.v_N_mps + (o.q_NB * f + Vector3d(0.0, 0.0, config_.g_mps2)) * dt;
  o.p_N_m += 0.5 * (o.v_N_mps + v_new) * dt;
  o.v_N_mps = v_new;
  o.t_s = s.t_s;
  o.w_B_radps = s.gyro_B_radps - bg_;
  o.f_B_mps2 = s.accel_B_mps2 - ba_;
}

void NavigationFilter::Downsample(const sensors::ImuSample& s) {
  Frame& fr = accumulating_;
  if (fr.dt_s == 0.0) {
    fr.gyro_bias_used = bg_;
    fr.accel_bias_used = ba_;
  }
  const Vector3d dth =
      (0.5 * (s.gyro_B_radps + last_imu_.gyro_B_radps) - fr.gyro_bias_used) * s.dt_s;
  const Vector3d dv =
      (0.5 * (s.accel_B_mps2 + last_imu_.accel_B_mps2) - fr.accel_bias_used) * s.dt_s;
  // Velocity increment rotated into the frame's start axes at the sample's mid-point, and the
  // angle increment with its coning term (first order in the accumulated angle).
  fr.delta_velocity += dv + (fr.delta_angle + 0.5 * dth).cross(dv);
  fr.delta_angle += dth + 0.5 * fr.delta_angle.cross(dth);
  fr.dt_s += s.dt_s;
  fr.t_end_s = s.t_s;
  if (fr.dt_s < config_.predict_period_s - 0.5 * s.dt_s) return;

  output_.q_NB.normalize();
  frames_.push_back(fr);
  outputs_.push_back({output_.q_NB, output_.v_N_mps, output_.p_N_m});
  accumulating_ = Frame{};
  if (frames_.size() <= static_cast<std::size_t>(frame_lag_)) return;
  const Frame oldest = frames_.front();
  frames_.pop_front();
  Predict(oldest);
  t_horizon_s_ = oldest.t_end_s;
  FuseDue();
  CorrectOutput();
}

void NavigationFilter::Predict(const Frame& fr) {
  const double dt = fr.dt_s;
  const Vector3d dth = fr.delta_angle - (bg_ - fr.gyro_bias_used) * dt;
  const Vector3d dv = fr.delta_velocity - (ba_ - fr.accel_bias_used) * dt;
  const Matrix3d R0 = q_.toRotationMatrix();
  const Vector3d dv_N = R0 * dv;
  rate_B_ = dth / dt;
  accel_N_ = dv_N / dt + Vector3d(0.0, 0.0, config_.g_mps2);

  // Nominal state.
  q_ = (q_ * ExpRotation(dth)).normalized();
  const Vector3d v_new = v_ + dv_N + Vector3d(0.0, 0.0, config_.g_mps2 * dt);
  p_ += 0.5 * (v_ + v_new) * dt;
  v_ = v_new;
  const double phi = std::exp(-dt / config_.gps_bias_correlation_time_s);
  bgps_ *= phi;

  PropagateCovariance(dt, -Skew(dv_N), -R0 * dt, phi);
  AddProcessNoise(dt, phi);
}

void NavigationFilter::PropagateCovariance(double dt, const Matrix3d& A, const Matrix3d& B,
                                           double phi) {
  PropagateErrorCovariance(ErrorTransition{dt, A, B, phi}, &P_);
}

void NavigationFilter::AddProcessNoise(double dt, double phi) {
  // The white noises are isotropic, so R Q R^T = Q; symmetric by construction.
  const double qa = config_.accel_noise_psd;
  for (int i = 0; i < 3; ++i) {
    P_(ei::kPosition + i, ei::kPosition + i) += qa * dt * dt * dt / 3.0;
    P_(ei::kPosition + i, ei::kVelocity + i) += qa * dt * dt / 2.0;
    P_(ei::kVelocity + i, ei::kPosition + i) += qa * dt * dt / 2.0;
    P_(ei::kVelocity + i, ei::kVelocity + i) += qa * dt;
    P_(ei::kAttitude + i, ei::kAttitude + i) += config_.gyro_noise_psd * dt;
    P_(ei::kGyroBias + i, ei::kGyroBias + i) += config_.gyro_bias_psd * dt;
    P_(ei::kAccelBias + i, ei::kAccelBias + i) += config_.accel_bias_psd * dt;
    const double s = config_.gps_bias_sigma_m(i);
    P_(ei::kGpsBias + i, ei::kGpsBias + i) += s * s * (1.0 - phi * phi);
  }
  P_(ei::kBaroBias, ei::kBaroBias) += config_.baro_bias_psd * dt;
}

template <int M>
bool NavigationFilter::Fuse(Aid aid, const Eigen::Matrix<double, kErrorStateSize, M>& PHt,
                            Eigen::Matrix<double, M, M> S,
                            const Eigen::Matrix<double, M, 1>& innovation,
                            const Eigen::Matrix<double, M, 1>& r_var, double gate) {
  S.diagonal() += r_var;
  AidStatistics& st = stats_[static_cast<std::size_t>(aid)];
  Innovation& rec = st.last;
  rec.t_s = t_horizon_s_;
  rec.size = M;
  rec.value.setZero();
  rec.sigma.setZero();
  double ratio = 0.0;
  for (int i = 0; i < M; ++i) {
    rec.value(i) = innovation(i);
    rec.sigma(i) = std::sqrt(std::max(S(i, i), 0.0));
    ratio = std::max(ratio, innovation(i) * innovation(i) / (gate * gate * S(i, i)));
  }
  rec.test_ratio = ratio;
  // With S = L L^T and W = P H^T L^-T: K = P H^T S^-1 = W L^-1, dx = K y = W (L^-1 y), and
  // P -= K H P is P -= W W^T, whose (i, j) and (j, i) are the same products summed in the same
  // order: P stays exactly symmetric. Column by column (contiguous: vectorised).
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  // NaN fails too; an S that is not positive definite (P no longer is) is not fused either.
  rec.accepted = ratio <= 1.0 && llt.info() == Eigen::Success;
  if (!rec.accepted) {
    ++st.rejected;
    return false;
  }
  ++st.accepted;
  // L^-1 in closed form (M <= 3): a triangular solve with a 19-column right-hand side would
  // take Eigen's blocked path.
  const Eigen::Matrix<double, M, M> L_inv = Eigen::Matrix<double, M, M>(llt.matrixL()).inverse();
  const Eigen::Matrix<double, kErrorStateSize, M> W = PHt * L_inv.transpose();
  const ErrorVector dx = W * (L_inv * innovation);
  for (int j = 0; j < kErrorStateSize; ++j) {
    for (int k = 0; k < M; ++k) P_.col(j) -= W(j, k) * W.col(k);
  }
  for (int i = 0; i < kErrorStateSize; ++i) P_(i, i) = std::max(P_(i, i), 1e-18);
  Inject(dx);
  return true;
}

void NavigationFilter::Inject(const ErrorVector& dx) {
  p_ += dx.segment<3>(ei::kPosition);
  v_ += dx.segment<3>(ei::kVelocity);
  q_ = (ExpRotation(dx.segment<3>(ei::kAttitude)) * q_).normalized();
  bg_ = (bg_ + dx.segment<3>(ei::kGyroBias))
            .cwiseMax(-config_.gyro_bias_limit_radps)
            .cwiseMin(config_.gyro_bias_limit_radps);
  ba_ = (ba_ + dx.segment<3>(ei::kAccelBias))
            .cwiseMax(-config_.accel_bias_limit_mps2)
            .cwiseMin(config_.accel_bias_limit_mps2);
  bh_ += dx(ei::kBaroBias);
  bgps_ += dx.segment<3>(ei::kGpsBias);
}

void NavigationFilter::FuseAlignment() {
  // H = [0 I 0 ...] (velocity), then [I 0 ...] (position): P H^T and H P H^T are blocks of P.
  using M3 = Eigen::Matrix<double, kErrorStateSize, 3>;
  const double rv = config_.zero_velocity_sigma_mps * config_.zero_velocity_sigma_mps;
  const M3 PHt_v = P_.middleCols<3>(ei::kVelocity);
  Fuse<3>(Aid::kZeroVelocity, PHt_v, PHt_v.middleRows<3>(ei::kVelocity),
          Vector3d(config_.start_v_N_mps - v_), Vector3d::Constant(rv), 1e6);
  const double rp = config_.zero_position_sigma_m * config_.zero_position_sigma_m;
  const M3 PHt_p = P_.middleCols<3>(ei::kPosition);
  const Vector3d p_known =
      config_.start_p_N_m +
      config_.start_v_N_mps * (t_horizon_s_ - (t_first_s_ + config_.alignment_s));
  Fuse<3>(Aid::kStartPosition, PHt_p, PHt_p.middleRows<3>(ei::kPosition), Vector3d(p_known - p_),
          Vector3d::Constant(rp), 1e6);
}

void NavigationFilter::FuseGps(const Observation& o) {
  using M3 = Eigen::Matrix<double, kErrorStateSize, 3>;
  // Position: h = p + b_gps, H = [I at p, I at b_gps].
  const M3 PHt_p = P_.middleCols<3>(ei::kPosition) + P_.middleCols<3>(ei::kGpsBias);
  const Eigen::Matrix3d S_p =
      PHt_p.middleRows<3>(ei::kPosition) + PHt_p.middleRows<3>(ei::kGpsBias);
  // The observation is up to half a frame from the horizon: predicted to its own time.
  const double dt = o.t_s - t_horizon_s_;
  Fuse<3>(Aid::kGpsPosition, PHt_p, S_p, Vector3d(o.a - (p_ + v_ * dt + bgps_)),
          config_.gps_position_sigma_m.array().square().matrix(), config_.gps_position_gate);
  // Velocity: h = v.
  const M3 PHt_v = P_.middleCols<3>(ei::kVelocity);
  Fuse<3>(Aid::kGpsVelocity, PHt_v, PHt_v.middleRows<3>(ei::kVelocity),
          Vector3d(o.b - (v_ + accel_N_ * dt)),
          config_.gps_velocity_sigma_mps.array().square().matrix(), config_.gps_velocity_gate);
}

void NavigationFilter::FuseBaro(const Observation& o) {
  // h = -p_D + b_h: H = [-1 at p_D, 1 at b_h].
  const Eigen::Matrix<double, kErrorStateSize, 1> PHt =
      P_.col(ei::kBaroBias) - P_.col(ei::kPosition + 2);
  const double S = PHt(ei::kBaroBias) - PHt(ei::kPosition + 2);
  const double h_hat = -(p_.z() + v_.z() * (o.t_s - t_horizon_s_)) + bh_;
  const double p_pa =
      sensors::IsaPressurePa(config_.baro_home_altitude_msl_m + baro_datum_m_ + o.a.x());
  const double sigma_h = config_.baro_pressure_sigma_pa * std::abs(AltitudePerPascal(p_pa));
  Fuse<1>(Aid::kBaro, PHt, Eigen::Matrix<double, 1, 1>(S),
          Eigen::Matrix<double, 1, 1>(o.a.x() - h_hat),
          Eigen::Matrix<double, 1, 1>(sigma_h * sigma_h / o.weight), config_.baro_gate);
}

void NavigationFilter::FuseMag(const Observation& o) {
  const Matrix3d Rt = q_.toRotationMatrix().transpose();
  const Vector3d& m_N = config_.mag_field_N_gauss;
  // R(t_obs)^T m_N = (I - [w dt]x) R^T m_N to first order in the offset from the horizon.
  const Vector3d m_B = Rt * m_N;
  const Vector3d m_B_obs = m_B - (rate_B_ * (o.t_s - t_horizon_s_)).cross(m_B);
  // h = R^T m_N; with R_true = (I + [dtheta]x) R_hat, dh = R_hat^T [m_N]x dtheta: H has one
  // 3 x 3 block at the attitude.
  const Matrix3d H = Rt * Skew(m_N);
  const Eigen::Matrix<double, kErrorStateSize, 3> PHt =
      P_.middleCols<3>(ei::kAttitude).lazyProduct(H.transpose());
  const Matrix3d S = H.lazyProduct(PHt.middleRows<3>(ei::kAttitude));
  const double r = config_.mag_sigma_gauss * config_.mag_sigma_gauss / o.weight;
  Fuse<3>(Aid::kMag, PHt, S, Vector3d(o.a - m_B_obs), Vector3d::Constant(r), config_.mag_gate);
}

void NavigationFilter::FuseDue() {
  const double t_align_end = t_first_s_ + config_.alignment_s;
  if (phase_ == Phase::kFine) FuseAlignment();
  // Each observation is fused at the horizon frame nearest its validity time.
  const double t_due = t_horizon_s_ + 0.5 * config_.predict_period_s;
  while (!gps_obs_.empty() && gps_obs_.front().t_s <= t_due) {
    FuseGps(gps_obs_.front());
    gps_obs_.pop_front();
  }
  while (!baro_obs_.empty() && baro_obs_.front().t_s <= t_due) {
    FuseBaro(baro_obs_.front());
    baro_obs_.pop_front();
  }
  while (!mag_obs_.empty() && mag_obs_.front().t_s <= t_due) {
    FuseMag(mag_obs_.front());
    mag_obs_.pop_front();
  }
  if (phase_ == Phase::kFine && t_horizon_s_ + 1e-9 >= t_align_end) phase_ = Phase::kNavigating;
}

void NavigationFilter::CorrectOutput() {
  const OutputState old = outputs_.front();
  outputs_.pop_front();
  // Attitude: a rate correction that closes the body-frame error between the output and the EKF
  // at the horizon over about twice the horizon delay.
  Quaterniond q_err = (old.q_NB.inverse() * q_).normalized();
  const Vector3d dth_B = LogRotation(q_err);
  const double delay = std::max(output_.t_s - t_horizon_s_, imu_dt_s_);
  delta_angle_correction_ = dth_B * (0.5 * imu_dt_s_ / delay);
  // Velocity and position: proportional-integral corrections added to the whole stored output
  // history and to the current output, which keeps the history comparable with later horizons.
  const double dt = config_.predict_period_s;
  const double kv = std::min(dt / config_.output_velocity_tau_s, 1.0);
  const double kp = std::min(dt / config_.output_position_tau_s, 1.0);
  const Vector3d e_v = v_ - old.v_N;
  const Vector3d e_p = p_ - old.p_N;
  vel_err_integral_ += e_v;
  pos_err_integral_ += e_p;
  const Vector3d dv = e_v * kv + vel_err_integral_ * (kv * kv * 0.1);
  const Vector3d dp = e_p * kp + pos_err_integral_ * (kp * kp * 0.1);
  for (OutputState& stored : outputs_) {
    stored.v_N += dv;
    stored.p_N += dp;
  }
  output_.v_N_mps += dv;
  output_.p_N_m += dp;
}

DelayedState NavigationFilter::Delayed() const {
  DelayedState d;
  d.t_s = t_horizon_s_;
  d.p_N_m = p_;
  d.v_N_mps = v_;
  d.q_NB = q_;
  d.gyro_bias_radps = bg_;
  d.accel_bias_mps2 = ba_;
  d.baro_bias_m = bh_;
  d.gps_bias_m = bgps_;
  d.baro_datum_m = baro_datum_m_;
  d.covariance = P_;
  return d;
}

}  // namespace arclmi::estimation
