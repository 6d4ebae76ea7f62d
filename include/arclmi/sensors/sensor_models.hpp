#pragma once
/// @file
/// The sensor models: an IMU (gyroscope and accelerometer), a barometer, a magnetometer and a GNSS
/// receiver, each sampled at its own rate from the true state, with the errors of its spec
/// (sensor_specs.hpp) and its latency. Seeded and deterministic: the same spec, seed and truth give
/// the same samples, bit for bit. Pure: no I/O, no clocks; the caller supplies the truth at every
/// plant step (SensorSuite::Step) and receives the samples that reach the autopilot at that step.
///
/// The accelerometer measures specific force f_B = R_NB^T (a_N - g e3): the caller computes it from
/// the plant's actual forces (vehicle::SpecificForceBody: thrust and drag), or R_NB^T (-g e3) for a
/// vehicle at rest.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <boost/circular_buffer.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/env/random.hpp"
#include "arclmi/sensors/sensor_specs.hpp"

namespace arclmi::sensors {

/// The true state a sensor sees at one instant.
struct TruthSample {
  double t_s = 0.0;                                          ///< [s]
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();           ///< [m] position in N
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();         ///< [m/s] velocity in N
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();  ///< attitude (B to N)
  Eigen::Vector3d w_B_radps = Eigen::Vector3d::Zero();       ///< [rad/s] body rates
  Eigen::Vector3d f_B_mps2 = Eigen::Vector3d::Zero();        ///< [m/s^2] specific force in B
};

/// [m/s^2] the specific force of a vehicle at rest with attitude q_NB: R_NB^T (0, 0, -g).
[[nodiscard]] Eigen::Vector3d SpecificForceAtRest(const Eigen::Quaterniond& q_NB, double g_mps2);

/// One IMU sample, as the autopilot receives it.
struct ImuSample {
  double t_s = 0.0;   ///< [s] arrival time (= sample time + latency)
  double dt_s = 0.0;  ///< [s] sample period
  Eigen::Vector3d gyro_B_radps = Eigen::Vector3d::Zero();  ///< [rad/s]
  Eigen::Vector3d accel_B_mps2 = Eigen::Vector3d::Zero();  ///< [m/s^2] specific force
};

struct BaroSample {
  double t_s = 0.0;          ///< [s] arrival time
  double pressure_pa = 0.0;  ///< [Pa] static pressure
};

struct MagSample {
  double t_s = 0.0;                                     ///< [s] arrival time
  Eigen::Vector3d m_B_gauss = Eigen::Vector3d::Zero();  ///< [G] field in B
};

struct GpsSample {
  double t_s = 0.0;        ///< [s] arrival time at the autopilot
  double t_epoch_s = 0.0;  ///< [s] the instant the solution is valid for (truth; for tests only)
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();    ///< [m] position in N
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();  ///< [m/s] velocity in N
};

/// [Pa] static pressure of the International Standard Atmosphere (troposphere) at h_msl_m [m].
[[nodiscard]] double IsaPressurePa(double h_msl_m);
/// [m] the ISA altitude of pressure p_pa [Pa] (inverse of IsaPressurePa).
[[nodiscard]] double IsaAltitudeM(double p_pa);

/// The stochastic errors of a triad (TriadSpec): turn-on bias, Gauss-Markov bias, random-walk
/// bias, white noise, quantisation, saturation.
class TriadErrorModel {
 public:
  TriadErrorModel() = default;
  /// `sample_rate_hz` sets the white-noise variance ND^2 f_s / 2; `turn_on` draws the power-on
  /// bias.
  TriadErrorModel(const TriadSpec& spec, double sample_rate_hz, std::uint64_t seed,
                  std::uint64_t stream, env::FastNormalStream& turn_on);
  /// The measurement of the true value x: x + bias + noise, quantised, clamped to +-range.
  [[nodiscard]] Eigen::Vector3d Measure(const Eigen::Vector3d& x);
  /// Advances the Gauss-Markov and random-walk biases over dt_s [s] (exact discretisation).
  void AdvanceBias(double dt_s);
  /// The current total bias (turn-on + Gauss-Markov + random walk), for tests.
  [[nodiscard]] Eigen::Vector3d Bias() const { return turn_on_ + gm_ + rw_; }

 private:
  TriadSpec spec_;
  double white_sigma_ = 0.0;
  // AdvanceBias's coefficients for the last dt_s (the suite advances at one fixed period).
  double bias_dt_s_ = -1.0;
  double gm_phi_ = 0.0, gm_step_sigma_ = 0.0, rw_step_sigma_ = 0.0;
  Eigen::Vector3d turn_on_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rw_ = Eigen::Vector3d::Zero();
  env::FastNormalStream white_;
  env::FastNormalStream bias_;
};

/// Holds samples until their arrival time (sample time + latency): a FIFO on a
/// boost::circular_buffer that grows to the number of samples in flight (latency x rate + 1) and
/// then allocates no more.
template <class Sample>
class LatencyQueue {
 public:
  void Push(const Sample& s) {
    if (ring_.full()) ring_.set_capacity(std::max<std::size_t>(4, 2 * ring_.capacity()));
    ring_.push_back(s);
  }
  /// The oldest sample whose arrival time t_s is <= t_s + tol into `out`, removed from the queue;
  /// else `out` empty.
  void Pop(double t_s, double tol_s, std::optional<Sample>* out) {
    if (ring_.empty() || ring_.front().t_s > t_s + tol_s) {
      out->reset();
      return;
    }
    *out = ring_.front();
    ring_.pop_front();
  }
  [[nodiscard]] bool Empty() const { return ring_.empty(); }

 private:
  boost::circular_buffer<Sample> ring_;
};

/// Decides when a sensor of rate f samples: at the first step with t >= t0 + k / f (k = 0, 1, ...),
/// so a sensor slower than the plant samples on the plant step at or just after its nominal time.
class SampleClock {
 public:
  SampleClock() = default;
  SampleClock(double rate_hz, double t0_s)
      : period_s_(1.0 / rate_hz), tol_s_(1e-6 * period_s_), t0_s_(t0_s), next_s_(t0_s) {}
  /// True if a sample is due at t_s; then advances to the next one.
  bool Due(double t_s) {
    const double t_late_s = t_s + tol_s_;
    if (t_late_s < next_s_) return false;
    // Skip the nominal instants already passed (a step longer than the period samples once).
    while (next_s_ <= t_late_s) next_s_ = t0_s_ + static_cast<double>(++k_) * period_s_;
    return true;
  }
  [[nodiscard]] double PeriodS() const { return period_s_; }

 private:
  double period_s_ = 1.0;
  double tol_s_ = 1e-6;
  double t0_s_ = 0.0;
  double next_s_ = 0.0;  // t0 + k period, the next nominal instant
  std::int64_t k_ = 0;
};

/// What reached the autopilot at one plant step (at most one of each kind when every rate is at
/// most the plant rate).
struct SensorReadings {
  std::optional<ImuSample> imu;
  std::optional<BaroSample> baro;
  std::optional<MagSample> mag;
  std::optional<GpsSample> gps;
};

/// All four sensors of a profile. A value type: copy it to branch a simulation.
class SensorSuite {
 public:
  /// `spec` must not be the ideal profile; t0_s is the time of the first samples. Throws
  /// std::invalid_argument for an invalid spec (SensorSuiteSpec::Validate).
  SensorSuite(const SensorSuiteSpec& spec, double t0_s);

  /// Samples the sensors that are due at truth.t_s and returns what arrives at that time.
  void Step(const TruthSample& truth, SensorReadings* readings);

  [[nodiscard]] const SensorSuiteSpec& spec() const { return spec_; }
  /// The current gyroscope and accelerometer biases [rad/s], [m/s^2] (truth, for tests and logs).
  [[nodiscard]] Eigen::Vector3d GyroBias() const { return gyro_.Bias(); }
  [[nodiscard]] Eigen::Vector3d AccelBias() const { return accel_.Bias(); }
  /// [Pa] the barometer's current offset; [m] the GPS's current Gauss-Markov position error.
  [[nodiscard]] double BaroOffsetPa() const { return baro_offset_pa_; }
  [[nodiscard]] Eigen::Vector3d GpsPositionError() const { return gps_gm_m_; }

 private:
  [[nodiscard]] bool InGpsOutage(double t_s) const;
  // One sample of each sensor, pushed onto its latency queue.
  void SampleImu(const TruthSample& truth);
  void SampleBaro(const TruthSample& truth);
  void SampleMag(const TruthSample& truth);
  void SampleGps(const TruthSample& truth);
  /// The oldest sample of `queue` that has arrived by t_s, stamped t_s, into `out` (else empty).
  template <class Sample>
  static void Release(double t_s, LatencyQueue<Sample>* queue, std::optional<Sample>* out);

  SensorSuiteSpec spec_;
  env::FastNormalStream turn_on_;
  TriadErrorModel gyro_;
  TriadErrorModel accel_;
  int imu_bias_every_ = 1;
  int imu_count_ = 0;
  double baro_offset_pa_ = 0.0;
  double last_baro_t_s_ = 0.0;
  bool baro_started_ = false;
  Eigen::Vector3d mag_hard_iron_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gps_gm_m_ = Eigen::Vector3d::Zero();
  double last_gps_t_s_ = 0.0;
  bool gps_started_ = false;
  env::FastNormalStream baro_noise_;
  env::FastNormalStream mag_noise_;
  env::FastNormalStream gps_white_;
  env::FastNormalStream gps_gm_;
  SampleClock imu_clock_, baro_clock_, mag_clock_, gps_clock_;
  LatencyQueue<ImuSample> imu_queue_;
  LatencyQueue<BaroSample> baro_queue_;
  LatencyQueue<MagSample> mag_queue_;
  LatencyQueue<GpsSample> gps_queue_;
};

/// Overlapping Allan deviation of a rate signal y (samples dt_s apart) at cluster sizes m
/// (tau = m dt_s): sqrt( sum_k (theta_{k+2m} - 2 theta_{k+m} + theta_k)^2 / (2 tau^2 (N - 2m)) ),
/// theta the integral of y (IEEE Std 952-1997, Annex C). Entries with 2m >= N are NaN.
[[nodiscard]] std::vector<double> AllanDeviation(const std::vector<double>& y, double dt_s,
                                                 const std::vector<int>& m);

/// The Allan deviation the TriadSpec declares at tau [s] for samples at rate_hz (white noise,
/// quantisation as white noise of variance LSB^2 / 12 per sample, Gauss-Markov and random-walk
/// bias; the constant turn-on bias does not appear).
[[nodiscard]] double DeclaredAllanDeviation(const TriadSpec& spec, double rate_hz, double tau_s);

}  // namespace arclmi::sensors
