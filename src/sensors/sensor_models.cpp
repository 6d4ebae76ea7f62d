#include "arclmi/sensors/sensor_models.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace arclmi::sensors {
namespace {

// ISA troposphere: p = p0 (1 - (L / T0) h)^(g M / (R L)).
constexpr double kIsaSeaLevelPressurePa = 101325.0;
constexpr double kIsaLapseOverTemperaturePerM = 0.0065 / 288.15;
constexpr double kIsaExponent = 5.25588;  // g M / (R L) = 9.80665 * 0.0289644 / (8.31447 * 0.0065)

// Noise streams of the sensors start far from the Dryden streams (0..7) of the same seed, so a
// mission that uses one number for both seeds does not correlate its wind with its sensors.
constexpr std::uint64_t kStreamBase = 0x5E750000ULL;
enum Stream : std::uint64_t {
  kTurnOn = 0,
  kGyro = 1,   // and 2
  kAccel = 3,  // and 4
  kBaro = 5,
  kMag = 6,
  kGpsWhite = 7,
  kGpsGm = 8,
};

// x / lsb rounded to the nearest integer, ties to even (= std::nearbyint in the default rounding
// mode, without its call): adding and subtracting 1.5 * 2^52 leaves no fraction bits for
// |q| < 2^51. Larger (and non-finite) quotients go to std::nearbyint.
double Quantise(double x, double lsb) {
  if (!(lsb > 0.0)) return x;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52
  const double q = x / lsb;
  if (!(std::abs(q) < 2251799813685248.0)) return lsb * std::nearbyint(q);  // 2^51
  return lsb * ((q + kRound) - kRound);  // IEEE arithmetic (no -ffast-math): not folded
}

// A sample is released on the first step whose time reaches its arrival time up to this slack.
constexpr double kReleaseTolS = 1e-7;

}  // namespace

Eigen::Vector3d SpecificForceAtRest(const Eigen::Quaterniond& q_NB, double g_mps2) {
  return q_NB.normalized().toRotationMatrix().transpose() * Eigen::Vector3d(0.0, 0.0, -g_mps2);
}

double IsaPressurePa(double h_msl_m) {
  return kIsaSeaLevelPressurePa *
         std::pow(1.0 - kIsaLapseOverTemperaturePerM * h_msl_m, kIsaExponent);
}

double IsaAltitudeM(double p_pa) {
  return (1.0 - std::pow(p_pa / kIsaSeaLevelPressurePa, 1.0 / kIsaExponent)) /
         kIsaLapseOverTemperaturePerM;
}

TriadErrorModel::TriadErrorModel(const TriadSpec& spec, double sample_rate_hz, std::uint64_t seed,
                                 std::uint64_t stream, env::FastNormalStream& turn_on)
    : spec_(spec),
      white_sigma_(spec.noise_density * std::sqrt(0.5 * sample_rate_hz)),
      white_(seed, stream),
      bias_(seed, stream + 1U) {
  for (int i = 0; i < 3; ++i) turn_on_(i) = spec.turn_on_bias_sigma(i) * turn_on.Next();
  // The Gauss-Markov bias starts from its stationary distribution; the random walk from zero.
  if (spec.bias_instability_sigma > 0.0) {
    for (int i = 0; i < 3; ++i) gm_(i) = spec.bias_instability_sigma * bias_.Next();
  }
}

// Flattened, as AdvanceBias: Boost's ziggurat inlined into the loop (its call, register saves
// and constants cost about as much as its fast path). The same numbers.
[[gnu::flatten]] Eigen::Vector3d TriadErrorModel::Measure(const Eigen::Vector3d& x) {
  Eigen::Vector3d y;
  for (int i = 0; i < 3; ++i) {
    const double v = x(i) + turn_on_(i) + gm_(i) + rw_(i) + white_sigma_ * white_.Next();
    y(i) = std::clamp(Quantise(v, spec_.resolution), -spec_.range, spec_.range);
  }
  return y;
}

[[gnu::flatten]] void TriadErrorModel::AdvanceBias(double dt_s) {
  if (dt_s != bias_dt_s_) {
    bias_dt_s_ = dt_s;
    gm_phi_ = std::exp(-dt_s / spec_.bias_correlation_time_s);
    gm_step_sigma_ = spec_.bias_instability_sigma * std::sqrt(1.0 - gm_phi_ * gm_phi_);
    rw_step_sigma_ = spec_.bias_random_walk * std::sqrt(dt_s);
  }
  if (spec_.bias_instability_sigma > 0.0) {
    for (int i = 0; i < 3; ++i) gm_(i) = gm_phi_ * gm_(i) + gm_step_sigma_ * bias_.Next();
  }
  if (spec_.bias_random_walk > 0.0) {
    for (int i = 0; i < 3; ++i) rw_(i) += rw_step_sigma_ * bias_.Next();
  }
}

SensorSuite::SensorSuite(const SensorSuiteSpec& spec, double t0_s) : spec_(spec) {
  spec_.Validate();
  if (spec_.Ideal())
    throw std::invalid_argument("SensorSuite: the ideal profile has no sensors to simulate");
  const std::uint64_t seed = spec_.seed;
  turn_on_ = env::FastNormalStream(seed, kStreamBase + kTurnOn);
  gyro_ = TriadErrorModel(spec_.imu.gyro, spec_.imu.rate_hz, seed, kStreamBase + kGyro, turn_on_);
  accel_ =
      TriadErrorModel(spec_.imu.accel, spec_.imu.rate_hz, seed, kStreamBase + kAccel, turn_on_);
  imu_bias_every_ = std::max(
      1, static_cast<int>(std::lround(spec_.imu.bias_update_period_s * spec_.imu.rate_hz)));
  baro_offset_pa_ = spec_.baro.turn_on_offset_sigma_pa * turn_on_.Next();
  for (int i = 0; i < 3; ++i) mag_hard_iron_(i) = spec_.mag.hard_iron_sigma_gauss * turn_on_.Next();
  baro_noise_ = env::FastNormalStream(seed, kStreamBase + kBaro);
  mag_noise_ = env::FastNormalStream(seed, kStreamBase + kMag);
  gps_white_ = env::FastNormalStream(seed, kStreamBase + kGpsWhite);
  gps_gm_ = env::FastNormalStream(seed, kStreamBase + kGpsGm);
  const GpsSpec& g = spec_.gps;
  gps_gm_m_ = Eigen::Vector3d(g.horizontal_gm_sigma_m * gps_gm_.Next(),
                              g.horizontal_gm_sigma_m * gps_gm_.Next(),
                              g.vertical_gm_sigma_m * gps_gm_.Next());
  imu_clock_ = SampleClock(spec_.imu.rate_hz, t0_s);
  baro_clock_ = SampleClock(spec_.baro.rate_hz, t0_s);
  mag_clock_ = SampleClock(spec_.mag.rate_hz, t0_s);
  gps_clock_ = SampleClock(spec_.gps.rate_hz, t0_s);
}

bool SensorSuite::InGpsOutage(double t_s) const {
  return std::any_of(spec_.gps.outages_s.begin(), spec_.gps.outages_s.end(),
                     [t_s](const auto& o) { return t_s >= o.first && t_s < o.second; });
}

void SensorSuite::Step(const TruthSample& truth, SensorReadings* out) {
  const double t = truth.t_s;
  if (imu_clock_.Due(t)) SampleImu(truth);
  if (baro_clock_.Due(t)) SampleBaro(truth);
  if (mag_clock_.Due(t)) SampleMag(truth);
  if (gps_clock_.Due(t)) SampleGps(truth);
  // The autopilot stamps a sample when it arrives.
  Release(t, &imu_queue_, &out->imu);
  Release(t, &baro_queue_, &out->baro);
  Release(t, &mag_queue_, &out->mag);
  Release(t, &gps_queue_, &out->gps);
}

template <class Sample>
void SensorSuite::Release(double t_s, LatencyQueue<Sample>* queue, std::optional<Sample>* out) {
  queue->Pop(t_s, kReleaseTolS, out);
  if (*out) (*out)->t_s = t_s;
}

void SensorSuite::SampleImu(const TruthSample& truth) {
  if (imu_count_ > 0 && imu_count_ % imu_bias_every_ == 0) {
    gyro_.AdvanceBias(spec_.imu.bias_update_period_s);
    accel_.AdvanceBias(spec_.imu.bias_update_period_s);
  }
  ++imu_count_;
  ImuSample s;
  s.t_s = truth.t_s + spec_.imu.latency_s;
  s.dt_s = imu_clock_.PeriodS();
  s.gyro_B_radps = gyro_.Measure(truth.w_B_radps);
  s.accel_B_mps2 = accel_.Measure(truth.f_B_mps2);
  imu_queue_.Push(s);
}

void SensorSuite::SampleBaro(const TruthSample& truth) {
  const BaroSpec& b = spec_.baro;
  const double t = truth.t_s;
  if (baro_started_ && b.offset_random_walk_pa_per_sqrt_s > 0.0) {
    baro_offset_pa_ +=
        b.offset_random_walk_pa_per_sqrt_s * std::sqrt(t - last_baro_t_s_) * baro_noise_.Next();
  }
  baro_started_ = true;
  last_baro_t_s_ = t;
  const double p = IsaPressurePa(b.home_altitude_msl_m - truth.p_N_m.z()) + baro_offset_pa_ +
                   b.noise_pa * baro_noise_.Next();
  baro_queue_.Push(
      {t + b.latency_s, std::clamp(Quantise(p, b.resolution_pa), b.range_min_pa, b.range_max_pa)});
}

void SensorSuite::SampleMag(const TruthSample& truth) {
  const MagSpec& m = spec_.mag;
  const Eigen::Vector3d field_B =
      truth.q_NB.normalized().toRotationMatrix().transpose() * m.field_N_gauss + mag_hard_iron_;
  MagSample s;
  s.t_s = truth.t_s + m.latency_s;
  for (int i = 0; i < 3; ++i) {
    const double v = field_B(i) + m.noise_gauss * mag_noise_.Next();
    s.m_B_gauss(i) = std::clamp(Quantise(v, m.resolution_gauss), -m.range_gauss, m.range_gauss);
  }
  mag_queue_.Push(s);
}

void SensorSuite::SampleGps(const TruthSample& truth) {
  const GpsSpec& g = spec_.gps;
  const double t = truth.t_s;
  // The slow error runs on through an outage: it is the sky's, not the receiver's.
  if (gps_started_) {
    const double phi = std::exp(-(t - last_gps_t_s_) / g.gm_correlation_time_s);
    const double w = std::sqrt(1.0 - phi * phi);
    gps_gm_m_.x() = phi * gps_gm_m_.x() + g.horizontal_gm_sigma_m * w * gps_gm_.Next();
    gps_gm_m_.y() = phi * gps_gm_m_.y() + g.horizontal_gm_sigma_m * w * gps_gm_.Next();
    gps_gm_m_.z() = phi * gps_gm_m_.z() + g.vertical_gm_sigma_m * w * gps_gm_.Next();
  }
  gps_started_ = true;
  last_gps_t_s_ = t;
  if (InGpsOutage(t)) return;
  GpsSample s;
  s.t_s = t + g.latency_s;
  s.t_epoch_s = t;
  const Eigen::Vector3d white_p(g.horizontal_white_m * gps_white_.Next(),
                                g.horizontal_white_m * gps_white_.Next(),
                                g.vertical_white_m * gps_white_.Next());
  const Eigen::Vector3d white_v(g.horizontal_velocity_sigma_mps * gps_white_.Next(),
                                g.horizontal_velocity_sigma_mps * gps_white_.Next(),
                                g.vertical_velocity_sigma_mps * gps_white_.Next());
  const Eigen::Vector3d p = truth.p_N_m + gps_gm_m_ + white_p;
  const Eigen::Vector3d v = truth.v_N_mps + white_v;
  s.p_N_m = Eigen::Vector3d(Quantise(p.x(), g.north_resolution_m),
                            Quantise(p.y(), g.east_resolution_m),
                            Quantise(p.z(), g.down_resolution_m));
  for (int i = 0; i < 3; ++i) s.v_N_mps(i) = Quantise(v(i), g.velocity_resolution_mps);
  gps_queue_.Push(s);
}

std::vector<double> AllanDeviation(const std::vector<double>& y, double dt_s,
                                   const std::vector<int>& m_list) {
  const std::size_t n = y.size();
  double mean = 0.0;
  for (double v : y) mean += v;
  mean = n > 0 ? mean / static_cast<double>(n) : 0.0;
  // theta_k = dt sum_{j<k} (y_j - mean): the mean removes a linear trend that the second
  // differences cancel anyway, and keeps theta small.
  std::vector<double> theta(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) theta[k + 1] = theta[k] + (y[k] - mean) * dt_s;
  std::vector<double> out;
  out.reserve(m_list.size());
  for (int m_int : m_list) {
    const std::size_t m = static_cast<std::size_t>(std::max(m_int, 1));
    if (2 * m >= n + 1) {
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const std::size_t count = n + 1 - 2 * m;
    double sum = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
      sum += d * d;
    }
    const double tau = static_cast<double>(m) * dt_s;
    out.push_back(std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(count))));
  }
  return out;
}

double DeclaredAllanDeviation(const TriadSpec& s, double rate_hz, double tau_s) {
  double avar = s.noise_density * s.noise_density / (2.0 * tau_s);
  avar += s.resolution * s.resolution / 12.0 / (rate_hz * tau_s);
  if (s.bias_instability_sigma > 0.0) {
    const double T = s.bias_correlation_time_s;
    const double x = tau_s / T;
    avar += s.bias_instability_sigma * s.bias_instability_sigma / (x * x) *
            (2.0 * x - 3.0 + 4.0 * std::exp(-x) - std::exp(-2.0 * x));
  }
  avar += s.bias_random_walk * s.bias_random_walk * tau_s / 3.0;
  return std::sqrt(avar);
}

}  // namespace arclmi::sensors
