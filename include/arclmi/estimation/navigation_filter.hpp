#pragma once
/// @file
/// An error-state extended Kalman filter for the quadrotor's navigation (the "INS" of thesis
/// Figure 3.4): it predicts with the IMU and fuses GPS position and velocity, barometric height and
/// the 3-axis magnetometer, on a delayed fusion time horizon so that each measurement is fused at
/// the time it is valid for (the GPS's ~110 ms latency), and an output predictor carries the
/// estimate forward to the current time at the IMU rate. The design follows the ideas of PX4's EKF2
/// (delayed horizon, IMU down-sampling, output complementary filter, innovation gates); the
/// equations and code are our own (docs/estimation.md).
///
/// Nominal state: p_N, v_N, q_NB, gyro bias b_g, accelerometer bias b_a, barometer height offset
/// b_h, GPS position error b_gps (a Gauss-Markov process). Error state (19): dp, dv, the attitude
/// error dtheta in N (R_true = (I + [dtheta]x) R_hat), db_g, db_a, db_h, db_gps; with
/// x_true = x_hat + dx for all but the attitude.
///
/// Alignment from rest: the vehicle is held still at its known start position (or moved at a
/// known constant velocity through it: start_v_N_mps, for a flight that starts moving). Over the
/// first coarse_alignment_s the filter averages the accelerometer (tilt), the magnetometer
/// (heading), the gyroscope (its bias) and the barometer (its datum); it then starts with a
/// covariance that is the linearised error of that coarse alignment, and until alignment_s it fuses
/// zero velocity and the start position as measurements (fine alignment) along with the sensors.
/// The start position is the local origin the mission's coordinates refer to (as PX4 places its
/// local origin at the first fix), so the GPS's error at alignment becomes part of b_gps.
///
/// Pure and deterministic; no allocation after construction; never throws after construction
/// (non-finite inputs are ignored and counted).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <boost/circular_buffer.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/sensors/sensor_models.hpp"
#include "arclmi/sensors/sensor_specs.hpp"

namespace arclmi::estimation {

inline constexpr int kErrorStateSize = 19;
using ErrorVector = Eigen::Matrix<double, kErrorStateSize, 1>;
using ErrorCovariance = Eigen::Matrix<double, kErrorStateSize, kErrorStateSize>;

/// Offsets into the error state.
namespace error_index {
inline constexpr int kPosition = 0;
inline constexpr int kVelocity = 3;
inline constexpr int kAttitude = 6;
inline constexpr int kGyroBias = 9;
inline constexpr int kAccelBias = 12;
inline constexpr int kBaroBias = 15;
inline constexpr int kGpsBias = 16;
}  // namespace error_index

/// Everything the filter assumes. FilterConfigForSensors() matches it to a sensor suite.
struct FilterConfig {
  double g_mps2 = 9.81;            ///< [m/s^2] gravity along +D
  double predict_period_s = 0.01;  ///< [s] EKF prediction period (IMU down-sampled to it)
  double delay_horizon_s = 0.12;   ///< [s] lag of the fusion horizon, >= every delay below
  double gps_delay_s = 0.11;       ///< [s] assumed GPS latency
  double baro_delay_s = 0.0;       ///< [s]
  double mag_delay_s = 0.0;        ///< [s]

  // Process noise (two-sided power spectral densities).
  double gyro_noise_psd = 0.0;   ///< [rad^2/s] angle random walk (incl. quantisation)
  double accel_noise_psd = 0.0;  ///< [(m/s)^2/s] velocity random walk (incl. quantisation)
  double gyro_bias_psd = 0.0;    ///< [rad^2/s^3] random walk of b_g
  double accel_bias_psd = 0.0;   ///< [m^2/s^5] random walk of b_a
  double baro_bias_psd = 0.0;    ///< [m^2/s] random walk of b_h
  Eigen::Vector3d gps_bias_sigma_m = Eigen::Vector3d::Constant(1e-3);  ///< [m] of b_gps, >= 1 mm
  double gps_bias_correlation_time_s = 300.0;                          ///< [s] of b_gps

  // Measurement noise (per sample, standard deviations).
  Eigen::Vector3d gps_position_sigma_m = Eigen::Vector3d::Constant(0.5);
  Eigen::Vector3d gps_velocity_sigma_mps = Eigen::Vector3d::Constant(0.3);
  double baro_pressure_sigma_pa = 1.2;    ///< [Pa] incl. quantisation
  double baro_home_altitude_msl_m = 0.0;  ///< [m] of the local origin (ISA conversion)
  double mag_sigma_gauss = 0.002;         ///< [G] per axis, incl. quantisation
  Eigen::Vector3d mag_field_N_gauss = Eigen::Vector3d(0.18686, -0.00803, 0.52908);  ///< [G]

  // Innovation gates [standard deviations] (PX4 defaults: 5, 5, 5, 3).
  double gps_position_gate = 5.0;
  double gps_velocity_gate = 5.0;
  double baro_gate = 5.0;
  double mag_gate = 3.0;

  /// [Hz] the barometer and magnetometer are averaged and fused at most this often (PX4's
  /// EKF2_BARO_RATE and EKF2_MAG_RATE defaults).
  double baro_fusion_rate_hz = 20.0;
  double mag_fusion_rate_hz = 15.0;

  /// [s] time constants of the output predictor's velocity and position tracking (EKF2_TAU_VEL,
  /// EKF2_TAU_POS).
  double output_velocity_tau_s = 0.25;
  double output_position_tau_s = 0.25;

  // Alignment from rest.
  double coarse_alignment_s = 1.0;  ///< [s] averaging window, > 0
  double alignment_s = 5.0;         ///< [s] total (coarse + fine), >= coarse_alignment_s
  /// [m] known position at the end of the alignment (the start of the flight)
  Eigen::Vector3d start_p_N_m = Eigen::Vector3d::Zero();
  /// [m/s] known constant velocity during the alignment (0: at rest)
  Eigen::Vector3d start_v_N_mps = Eigen::Vector3d::Zero();
  double zero_velocity_sigma_mps = 0.003;  ///< [m/s] the fine alignment's zero-velocity fusion
  double zero_position_sigma_m = 0.003;    ///< [m] and its start-position fusion
  double start_position_sigma_m = 0.001;   ///< [m] initial uncertainty of the start position
  Eigen::Vector3d accel_bias_sigma_mps2 = Eigen::Vector3d::Constant(0.2);  ///< [m/s^2] at power-on
  double gyro_bias_limit_radps = 1.0;  ///< [rad/s] bias estimates are clamped to +-this
  double accel_bias_limit_mps2 = 2.0;  ///< [m/s^2]

  /// Throws std::invalid_argument naming field, value, allowed range and unit.
  void Validate() const;
};

/// The filter configuration matched to a (non-ideal) sensor suite: every noise density, bias
/// process, latency and field from the spec; g and the start position from the flight.
[[nodiscard]] FilterConfig FilterConfigForSensors(const sensors::SensorSuiteSpec& spec,
                                                  double g_mps2,
                                                  const Eigen::Vector3d& start_p_N_m);

/// The estimate at the current time (output predictor), what the controllers consume.
struct NavigationOutput {
  double t_s = 0.0;    ///< [s] time of the latest IMU sample
  bool valid = false;  ///< false until the coarse alignment is done
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_B_radps = Eigen::Vector3d::Zero();  ///< [rad/s] latest gyro less b_g estimate
  Eigen::Vector3d f_B_mps2 = Eigen::Vector3d::Zero();   ///< [m/s^2] latest accel less b_a estimate
};

/// The EKF's state and covariance at the fusion horizon.
struct DelayedState {
  double t_s = 0.0;  ///< [s] the horizon
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  double baro_bias_m = 0.0;  ///< [m] barometric height minus true height
  Eigen::Vector3d gps_bias_m = Eigen::Vector3d::Zero();  ///< [m] GPS position minus true position
  /// [m] the barometer's datum: the filter's barometric height is ISA altitude - home - datum
  double baro_datum_m = 0.0;
  ErrorCovariance covariance = ErrorCovariance::Zero();
};

/// The measurement kinds the filter fuses.
enum class Aid { kGpsPosition = 0, kGpsVelocity, kBaro, kMag, kZeroVelocity, kStartPosition };
inline constexpr int kAidCount = 6;
/// "gps_position", "gps_velocity", "baro", "mag", "zero_velocity", "start_position".
[[nodiscard]] const char* ToString(Aid aid);

/// One fusion attempt of one measurement kind.
struct Innovation {
  double t_s = -1.0;  ///< [s] validity time (the horizon it was fused at); < 0: none yet
  int size = 0;       ///< 1 or 3 components
  Eigen::Vector3d value = Eigen::Vector3d::Zero();  ///< measured minus predicted [unit]
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();  ///< sqrt of the innovation variances
  double test_ratio = 0.0;  ///< max_i innovation_i^2 / (gate^2 S_ii): > 1 is rejected
  bool accepted = false;
};

/// Counts per measurement kind.
struct AidStatistics {
  std::int64_t accepted = 0;
  std::int64_t rejected = 0;  ///< failed the innovation gate (or S was not positive definite)
  Innovation last;            ///< the latest attempt
};

/// The filter.
class NavigationFilter {
 public:
  /// Throws std::invalid_argument for an invalid config.
  explicit NavigationFilter(const FilterConfig& config);

  /// One IMU sample (in arrival order). Drives the filter: alignment, output prediction, and the
  /// EKF's prediction and fusion whenever a down-sampled IMU frame reaches the horizon.
  void AddImu(const sensors::ImuSample& sample);
  void AddBaro(const sensors::BaroSample& sample);
  void AddMag(const sensors::MagSample& sample);
  void AddGps(const sensors::GpsSample& sample);
  /// Convenience: the readings of one plant step, IMU last (as the estimator runs on it).
  void Add(const sensors::SensorReadings& readings);

  [[nodiscard]] const NavigationOutput& Output() const { return output_; }
  [[nodiscard]] DelayedState Delayed() const;
  /// The error covariance at the fusion horizon (Delayed().covariance without the copy).
  [[nodiscard]] const ErrorCovariance& covariance() const { return P_; }
  [[nodiscard]] const AidStatistics& Statistics(Aid aid) const {
    return stats_[static_cast<std::size_t>(aid)];
  }
  /// True once the fusion horizon has passed the end of the alignment.
  [[nodiscard]] bool Aligned() const { return phase_ == Phase::kNavigating; }
  [[nodiscard]] const FilterConfig& config() const { return config_; }
  /// Samples ignored because they held a non-finite value.
  [[nodiscard]] std::int64_t NonFiniteSamples() const { return non_finite_; }

 private:
  enum class Phase { kCoarse, kFine, kNavigating };
  struct Frame {  // a down-sampled IMU interval, bias-corrected with bias_used
    double t_end_s = 0.0;
    double dt_s = 0.0;
    Eigen::Vector3d delta_angle = Eigen::Vector3d::Zero();     // [rad] in the start-of-frame axes
    Eigen::Vector3d delta_velocity = Eigen::Vector3d::Zero();  // [m/s] in the start-of-frame axes
    Eigen::Vector3d gyro_bias_used = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_bias_used = Eigen::Vector3d::Zero();
  };
  struct OutputState {
    Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
    Eigen::Vector3d v_N = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_N = Eigen::Vector3d::Zero();
  };
  struct Observation {
    double t_s = 0.0;                             // validity time
    Eigen::Vector3d a = Eigen::Vector3d::Zero();  // position / field / (height, 0, 0)
    Eigen::Vector3d b = Eigen::Vector3d::Zero();  // velocity (GPS)
    double weight = 1.0;                          // number of samples averaged
  };
  struct Averaging {  // samples being averaged into one observation
    double t0_s = 0.0, sum_t_s = 0.0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
  };
  /// A fixed-capacity FIFO that drops its oldest element when full (no allocation after
  /// construction).
  template <class T>
  using Ring = boost::circular_buffer<T>;

  /// Adds a sample to `acc`; after 1 / rate_hz pushes their mean as one observation onto `out`.
  void Average(Averaging* acc, double t_s, const Eigen::Vector3d& value, double rate_hz,
               double delay_s, Ring<Observation>* out);
  void CoarseAlign(const sensors::ImuSample& sample);
  void InitialiseFromCoarse();
  /// The covariance after the coarse alignment from its mean specific force f [m/s^2] and field
  /// m [G] over window_s [s].
  void InitialiseCovariance(const Eigen::Vector3d& f, const Eigen::Vector3d& m, double window_s);
  void PredictOutput(const sensors::ImuSample& sample);
  void Downsample(const sensors::ImuSample& sample);
  void Predict(const Frame& frame);
  void FuseDue();
  void CorrectOutput();
  /// Fuses an M-vector measurement given P H^T and H P H^T (computed by the caller from the
  /// sparse blocks of H), the innovation and the measurement variances; gated at `gate` SD.
  template <int M>
  bool Fuse(Aid aid, const Eigen::Matrix<double, kErrorStateSize, M>& PHt,
            Eigen::Matrix<double, M, M> S, const Eigen::Matrix<double, M, 1>& innovation,
            const Eigen::Matrix<double, M, 1>& r_var, double gate);
  /// P = F P F^T over dt [s], F given by A = -[a_N]x dt, B = -R dt and the GPS bias's decay phi.
  void PropagateCovariance(double dt, const Eigen::Matrix3d& A, const Eigen::Matrix3d& B,
                           double phi);
  void AddProcessNoise(double dt, double phi);
  void Inject(const ErrorVector& dx);
  void FuseGps(const Observation& obs);
  void FuseBaro(const Observation& obs);
  void FuseMag(const Observation& obs);
  void FuseAlignment();

  FilterConfig config_;
  Phase phase_ = Phase::kCoarse;
  double t_first_s_ = 0.0;
  bool started_ = false;
  std::int64_t non_finite_ = 0;

  // Coarse-alignment sums.
  Eigen::Vector3d sum_accel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_gyro_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_mag_ = Eigen::Vector3d::Zero();
  double sum_baro_height_m_ = 0.0;
  int n_imu_ = 0, n_mag_ = 0, n_baro_ = 0;
  double imu_dt_s_ = 0.001;
  sensors::ImuSample last_imu_;  // the previous sample (trapezoidal integration)

  // EKF at the horizon.
  double t_horizon_s_ = 0.0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bg_ = Eigen::Vector3d::Zero(), ba_ = Eigen::Vector3d::Zero();
  double bh_ = 0.0;
  Eigen::Vector3d bgps_ = Eigen::Vector3d::Zero();
  ErrorCovariance P_ = ErrorCovariance::Zero();
  Eigen::Vector3d rate_B_ = Eigen::Vector3d::Zero();   // [rad/s] over the last predicted frame
  Eigen::Vector3d accel_N_ = Eigen::Vector3d::Zero();  // [m/s^2] over the last predicted frame
  double baro_datum_m_ = 0.0;  // ISA altitude of the origin's pressure at alignment, less h_start

  // IMU down-sampling and buffers.
  Frame accumulating_;
  int frame_lag_ = 12;  // frames between the newest IMU frame and the horizon
  Ring<Frame> frames_;
  Ring<OutputState> outputs_;
  Ring<Observation> gps_obs_, baro_obs_, mag_obs_;
  Averaging baro_acc_, mag_acc_;

  // Output predictor (its state is output_'s p, v, q).
  Eigen::Vector3d delta_angle_correction_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_err_integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_err_integral_ = Eigen::Vector3d::Zero();
  NavigationOutput output_;

  std::array<AidStatistics, kAidCount> stats_{};
};

/// [rad] the attitude error as a rotation vector in N: Log(q_true q_hat^-1), so that
/// R_true = exp([e]x) R_hat (the filter's dtheta convention).
[[nodiscard]] Eigen::Vector3d AttitudeErrorNed(const Eigen::Quaterniond& q_true,
                                               const Eigen::Quaterniond& q_hat);
/// [rad] the angle of that error, |AttitudeErrorNed(q_true, q_hat)| in [0, pi]: 2 atan2(|vec|,
/// |w|) of q_true q_hat^*, which needs neither quaternion normalised (their norms scale vec and w
/// alike). The estimation errors' bookkeeping runs it at every controller step.
[[nodiscard]] double AttitudeErrorAngle(const Eigen::Quaterniond& q_true,
                                        const Eigen::Quaterniond& q_hat);

/// The attitude a vehicle at rest reads from its mean specific force f_B [m/s^2] (tilt) and mean
/// magnetic field m_B [G] (heading, with the declination of the known field m_N [G]): the coarse
/// alignment.
[[nodiscard]] Eigen::Quaterniond AttitudeFromGravityAndField(const Eigen::Vector3d& f_B,
                                                             const Eigen::Vector3d& m_B,
                                                             const Eigen::Vector3d& m_N);

}  // namespace arclmi::estimation
