#pragma once
/// @file
/// What each simulated sensor is: rates, noise densities, bias processes, quantisation, ranges and
/// latencies of named real parts, and the profiles (`ideal`, `rtk`, `gps`) a mission selects.
/// Every number's source is given next to it and in docs/sensors.md; where a datasheet is silent
/// the value is marked as an assumption. Values only: the models are in sensor_models.hpp.
///
/// Noise-density convention: a datasheet's noise density ND [unit/sqrt(Hz)] is taken as one-sided
/// (the MPU-6000 datasheet's "total RMS noise 0.05 deg/s at 100 Hz" is 0.005 sqrt(100)), so white
/// noise sampled at f_s has a per-sample standard deviation ND sqrt(f_s / 2), a two-sided power
/// spectral density ND^2 / 2, and an Allan deviation ND / sqrt(2 tau).
///
/// Frames: N = local NED, B = FRD body (docs/conventions.md). The IMU and the GPS antenna sit at
/// the centre of mass (no lever arms), the IMU axes are the body axes (no misalignment, no
/// scale-factor error), and no vibration model is declared, so the IMU sees none.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace arclmi::sensors {

/// The stochastic errors of one axis triad (gyroscope or accelerometer):
///   y = clamp(quantise(x + b_on + b_gm(t) + b_rw(t) + n(t)), -range, range)
/// with b_on ~ N(0, turn_on_bias_sigma) drawn once, b_gm a first-order Gauss-Markov process
/// (bias instability: standard deviation bias_instability_sigma, correlation time
/// bias_correlation_time_s), b_rw a random walk of density bias_random_walk and n white noise of
/// one-sided density noise_density. Units: [rad/s] for a gyroscope, [m/s^2] for an accelerometer.
struct TriadSpec {
  double range = 0.0;                   ///< [unit] full scale: outputs saturate at +-range
  double resolution = 0.0;              ///< [unit] one LSB; 0 = no quantisation
  double noise_density = 0.0;           ///< [unit/sqrt(Hz)] one-sided white-noise density ND
  double bias_random_walk = 0.0;        ///< [unit/s/sqrt(Hz)] rate (or acceleration) random walk K
  double bias_instability_sigma = 0.0;  ///< [unit] standard deviation of the Gauss-Markov bias
  double bias_correlation_time_s = 100.0;                        ///< [s] its correlation time, > 0
  Eigen::Vector3d turn_on_bias_sigma = Eigen::Vector3d::Zero();  ///< [unit] per axis, at power-on
};

/// A 3-axis gyroscope and accelerometer sampled together.
struct ImuSpec {
  std::string part;         ///< the real part the numbers come from
  double rate_hz = 1000.0;  ///< [Hz] output data rate
  double latency_s = 0.0;   ///< [s] from the sample instant to the autopilot
  /// [s] period at which the bias processes are advanced (held in between); a multiple of the
  /// sample period. Their spectra lie far below it, so the Allan deviation is unchanged for
  /// tau >= this period (checked by the sensor tests).
  double bias_update_period_s = 0.01;
  TriadSpec gyro;   ///< [rad/s] body rates
  TriadSpec accel;  ///< [m/s^2] specific force
};

/// A static-pressure sensor: p = p_ISA(h) + b_on + b_rw(t) + n, quantised, clamped to its range.
struct BaroSpec {
  std::string part;
  double rate_hz = 50.0;
  double latency_s = 0.0;
  double noise_pa = 0.0;                 ///< [Pa] standard deviation of the white noise per sample
  double resolution_pa = 0.0;            ///< [Pa] one output LSB; 0 = none
  double range_min_pa = 1000.0;          ///< [Pa] lowest pressure the part reports
  double range_max_pa = 120000.0;        ///< [Pa] highest
  double turn_on_offset_sigma_pa = 0.0;  ///< [Pa] absolute accuracy (offset drawn at power-on)
  double offset_random_walk_pa_per_sqrt_s = 0.0;  ///< [Pa/sqrt(s)] drift of the offset
  double home_altitude_msl_m = 0.0;  ///< [m] altitude of the local origin above sea level (ISA)
};

/// A 3-axis magnetometer: m_B = R_NB^T m_N + b_hard + n, quantised, clamped.
struct MagSpec {
  std::string part;
  double rate_hz = 75.0;
  double latency_s = 0.0;
  double noise_gauss = 0.0;            ///< [G] standard deviation of the white noise per axis
  double resolution_gauss = 0.0;       ///< [G] one LSB
  double range_gauss = 0.0;            ///< [G] outputs saturate at +-range
  double hard_iron_sigma_gauss = 0.0;  ///< [G] residual hard-iron offset per axis after calibration
  Eigen::Vector3d field_N_gauss = Eigen::Vector3d::Zero();  ///< [G] Earth's field in N
};

/// A GNSS receiver's position and velocity solution:
///   p = p_true + e_gm(t) + n_p,  v = v_true + n_v,  delivered latency_s after its epoch.
/// e_gm is a first-order Gauss-Markov error per axis (the slowly wandering error of a standalone
/// fix), n_p, n_v white. Outputs quantised like the receiver's messages (lat/lon in 1e-7 deg,
/// height in mm, velocity in cm/s for u-blox 6).
struct GpsSpec {
  std::string part;
  double rate_hz = 5.0;                  ///< [Hz] navigation update rate
  double latency_s = 0.11;               ///< [s] from the epoch to the autopilot
  double horizontal_white_m = 0.0;       ///< [m] white position noise per horizontal axis
  double vertical_white_m = 0.0;         ///< [m] white position noise, down
  double horizontal_gm_sigma_m = 0.0;    ///< [m] Gauss-Markov position error per horizontal axis
  double vertical_gm_sigma_m = 0.0;      ///< [m] Gauss-Markov position error, down
  double gm_correlation_time_s = 300.0;  ///< [s] correlation time of both, > 0
  double horizontal_velocity_sigma_mps = 0.0;  ///< [m/s] white velocity noise per horizontal axis
  double vertical_velocity_sigma_mps = 0.0;    ///< [m/s] white velocity noise, down
  double north_resolution_m = 0.0;       ///< [m] LSB of the north position (1e-7 deg of latitude)
  double east_resolution_m = 0.0;        ///< [m] LSB of the east position (1e-7 deg of longitude)
  double down_resolution_m = 0.0;        ///< [m] LSB of the height
  double velocity_resolution_mps = 0.0;  ///< [m/s] LSB of each velocity component
  /// [s] intervals [start, end) without any GPS solution (e.g. a 10 s dropout).
  std::vector<std::pair<double, double>> outages_s;
};

/// Which sensors a flight uses, or none (`ideal`: the controller reads the true state).
struct SensorSuiteSpec {
  std::string profile = "ideal";  ///< "ideal", "rtk" or "gps"
  ImuSpec imu;
  BaroSpec baro;
  MagSpec mag;
  GpsSpec gps;
  /// [-] seeds all sensor noise (streams per sensor and axis are derived from it)
  unsigned long long seed = 1;

  /// True for the `ideal` profile: no sensors, the true state is measured.
  [[nodiscard]] bool Ideal() const { return profile == "ideal"; }
  /// Throws std::invalid_argument naming the key (as in a mission file, e.g. sensors.gps.rate_hz),
  /// value, allowed range and unit: every number inside its SpecLimit (BoundedValues), the IMU's
  /// bias_update_period_s a whole number of its periods, baro.range_max_pa > range_min_pa with the
  /// home altitude's ISA pressure between them, the magnetometer's range above every component of
  /// the field and the field's horizontal part >= 0.001 G, each GPS outage ending after it starts.
  void Validate() const;
};

/// The allowed range [min, max] (closed) of one number of a sensor spec, in `unit`: physically
/// sensible values (docs/sensors.md "Allowed values" gives the reason for each).
struct SpecLimit {
  double min = 0.0;
  double max = 0.0;
  const char* unit = "";
  [[nodiscard]] bool Contains(double v) const { return v >= min && v <= max; }  // false for NaN
};

/// One number of a SensorSuiteSpec by its mission-file key under `sensors.` ("gps.rate_hz",
/// "imu.gyro.noise_density_radps_per_rthz"; a vector component as "mag.field_ned_gauss[2]").
struct SpecValue {
  std::string key;
  double value = 0.0;
  SpecLimit limit;
};

/// Throws std::invalid_argument "sensors.<key> = <value>: allowed <allowed> [<unit>]".
[[noreturn]] void ThrowNotAllowed(const std::string& key, double value, const std::string& allowed,
                                  const std::string& unit);
/// ThrowNotAllowed ("allowed [min, max]") unless v.limit contains v.value.
void RequireWithinLimit(const SpecValue& v);

/// Every bounded number of `spec` (not the ideal profile's: it has none), in the order of the docs.
[[nodiscard]] std::vector<SpecValue> BoundedValues(const SensorSuiteSpec& spec);
/// The allowed range of a mission-file key under `sensors.` (without a vector index, e.g.
/// "imu.accel.turn_on_bias_mps2"). Throws std::out_of_range for a key without one.
[[nodiscard]] SpecLimit LimitOf(std::string_view key);
/// The mission-file keys under `sensors.` that have a SpecLimit, in the order of the docs.
[[nodiscard]] std::vector<std::string> BoundedKeys();

/// InvenSense MPU-6000 at +-2000 deg/s and +-16 g, 1 kHz (the Pixhawk 1's primary IMU).
[[nodiscard]] ImuSpec Mpu6000();
/// TE (MEAS) MS5611-01BA03 at OSR 4096 (the Pixhawk 1's barometer).
[[nodiscard]] BaroSpec Ms5611();
/// Honeywell HMC5883L at gain 1090 LSB/G, 75 Hz (the compass of the 3DR u-blox GPS module).
[[nodiscard]] MagSpec Hmc5883l();
/// u-blox LEA-6H standalone GPS at 5 Hz (the 3DR u-blox GPS module the IRIS carries).
[[nodiscard]] GpsSpec UbloxLea6h();
/// u-blox ZED-F9P in RTK-fixed mode at 5 Hz, 1 km baseline.
[[nodiscard]] GpsSpec UbloxZedF9pRtk();

/// The profile of that name: "ideal" (no sensors), "gps" (MPU-6000, MS5611, HMC5883L, LEA-6H) or
/// "rtk" (the same with the ZED-F9P). Throws std::invalid_argument for another name.
[[nodiscard]] SensorSuiteSpec SensorProfile(const std::string& name);
/// The profile names, in the order of the docs.
[[nodiscard]] std::vector<std::string> SensorProfileNames();

}  // namespace arclmi::sensors
