#include "arclmi/sensors/sensor_specs.hpp"

#include "arclmi/sensors/sensor_models.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace arclmi::sensors {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStandardGravityMps2 = 9.80665;  // 1 g of the datasheets [m/s^2]
// CEP (50 % of a circular 2-D Gaussian) = sqrt(2 ln 2) sigma per axis.
const double kCepPerSigma = std::sqrt(2.0 * std::log(2.0));
// R50 of a 1-D Gaussian (50 % within +-R50) = 0.6745 sigma.
constexpr double kR50PerSigma = 0.6744897501960817;
// [m] one degree of latitude (WGS-84 meridian at 40.4 deg N, the thesis's West Lafayette) and the
// cosine of that latitude for one degree of longitude.
constexpr double kMetresPerDegreeLatitude = 111034.0;
const double kCosLatitude = std::cos(40.4 * kDeg);

// One bounded key: its limit and how to read it (component i of a vector, 0 for a number).
struct LimitEntry {
  const char* key;
  SpecLimit limit;
  int components;
  double (*get)(const SensorSuiteSpec&, int);
};

// The allowed values (docs/sensors.md "Allowed values"). Rates: an IMU of 100 Hz to 10 kHz (the
// filter predicts every 10 ms, MEMS gyros sample up to 8-32 kHz), a barometer and a magnetometer
// of 1-200 Hz, a GNSS receiver of 1-50 Hz; latencies up to a few of their periods; densities,
// sigmas and resolutions from zero to about 100 times the profiles' parts; ranges covering the
// consumer and tactical parts (gyros 115-4000 deg/s, accelerometers 2-200 g).
using S = const SensorSuiteSpec&;

// The IMU's keys: rate, latency, then the gyro's and the accelerometer's triads.
std::vector<LimitEntry> ImuLimits() {
  return {
      {"imu.rate_hz", {100.0, 10000.0, "Hz"}, 1, [](S s, int) { return s.imu.rate_hz; }},
      {"imu.latency_s", {0.0, 0.05, "s"}, 1, [](S s, int) { return s.imu.latency_s; }},
      {"imu.bias_update_period_s", {1e-4, 1.0, "s"}, 1,
       [](S s, int) { return s.imu.bias_update_period_s; }},
      {"imu.gyro.range_radps", {2.0, 70.0, "rad/s"}, 1, [](S s, int) { return s.imu.gyro.range; }},
      {"imu.gyro.resolution_radps", {0.0, 0.01, "rad/s"}, 1,
       [](S s, int) { return s.imu.gyro.resolution; }},
      {"imu.gyro.noise_density_radps_per_rthz", {0.0, 0.01, "rad/s/sqrt(Hz)"}, 1,
       [](S s, int) { return s.imu.gyro.noise_density; }},
      {"imu.gyro.bias_random_walk_radps2_per_rthz", {0.0, 1e-3, "rad/s^2/sqrt(Hz)"}, 1,
       [](S s, int) { return s.imu.gyro.bias_random_walk; }},
      {"imu.gyro.bias_instability_radps", {0.0, 0.05, "rad/s"}, 1,
       [](S s, int) { return s.imu.gyro.bias_instability_sigma; }},
      {"imu.gyro.bias_correlation_time_s", {1.0, 1e5, "s"}, 1,
       [](S s, int) { return s.imu.gyro.bias_correlation_time_s; }},
      {"imu.gyro.turn_on_bias_radps", {0.0, 0.5, "rad/s"}, 3,
       [](S s, int i) { return s.imu.gyro.turn_on_bias_sigma(i); }},
      {"imu.accel.range_mps2", {19.6, 2000.0, "m/s^2"}, 1,
       [](S s, int) { return s.imu.accel.range; }},
      {"imu.accel.resolution_mps2", {0.0, 0.1, "m/s^2"}, 1,
       [](S s, int) { return s.imu.accel.resolution; }},
      {"imu.accel.noise_density_mps2_per_rthz", {0.0, 0.05, "m/s^2/sqrt(Hz)"}, 1,
       [](S s, int) { return s.imu.accel.noise_density; }},
      {"imu.accel.bias_random_walk_mps3_per_rthz", {0.0, 0.01, "m/s^3/sqrt(Hz)"}, 1,
       [](S s, int) { return s.imu.accel.bias_random_walk; }},
      {"imu.accel.bias_instability_mps2", {0.0, 0.5, "m/s^2"}, 1,
       [](S s, int) { return s.imu.accel.bias_instability_sigma; }},
      {"imu.accel.bias_correlation_time_s", {1.0, 1e5, "s"}, 1,
       [](S s, int) { return s.imu.accel.bias_correlation_time_s; }},
      {"imu.accel.turn_on_bias_mps2", {0.0, 1.0, "m/s^2"}, 3,
       [](S s, int i) { return s.imu.accel.turn_on_bias_sigma(i); }},
  };
}

// The barometer's and the magnetometer's keys.
std::vector<LimitEntry> BaroMagLimits() {
  return {
      {"baro.rate_hz", {1.0, 200.0, "Hz"}, 1, [](S s, int) { return s.baro.rate_hz; }},
      {"baro.latency_s", {0.0, 0.3, "s"}, 1, [](S s, int) { return s.baro.latency_s; }},
      {"baro.noise_pa", {0.0, 100.0, "Pa"}, 1, [](S s, int) { return s.baro.noise_pa; }},
      {"baro.resolution_pa", {0.0, 100.0, "Pa"}, 1, [](S s, int) { return s.baro.resolution_pa; }},
      {"baro.range_min_pa", {100.0, 100000.0, "Pa"}, 1,
       [](S s, int) { return s.baro.range_min_pa; }},
      {"baro.range_max_pa", {50000.0, 200000.0, "Pa"}, 1,
       [](S s, int) { return s.baro.range_max_pa; }},
      {"baro.turn_on_offset_sigma_pa", {0.0, 1000.0, "Pa"}, 1,
       [](S s, int) { return s.baro.turn_on_offset_sigma_pa; }},
      {"baro.offset_random_walk_pa_per_sqrt_s", {0.0, 50.0, "Pa/sqrt(s)"}, 1,
       [](S s, int) { return s.baro.offset_random_walk_pa_per_sqrt_s; }},
      {"baro.home_altitude_msl_m", {-500.0, 10000.0, "m"}, 1,
       [](S s, int) { return s.baro.home_altitude_msl_m; }},
      {"mag.rate_hz", {1.0, 200.0, "Hz"}, 1, [](S s, int) { return s.mag.rate_hz; }},
      {"mag.latency_s", {0.0, 0.3, "s"}, 1, [](S s, int) { return s.mag.latency_s; }},
      {"mag.noise_gauss", {0.0, 0.1, "G"}, 1, [](S s, int) { return s.mag.noise_gauss; }},
      {"mag.resolution_gauss", {0.0, 0.01, "G"}, 1,
       [](S s, int) { return s.mag.resolution_gauss; }},
      {"mag.range_gauss", {0.5, 50.0, "G"}, 1, [](S s, int) { return s.mag.range_gauss; }},
      {"mag.hard_iron_sigma_gauss", {0.0, 1.0, "G"}, 1,
       [](S s, int) { return s.mag.hard_iron_sigma_gauss; }},
      {"mag.field_ned_gauss", {-1.0, 1.0, "G"}, 3,
       [](S s, int i) { return s.mag.field_N_gauss(i); }},
  };
}

// The GNSS receiver's keys.
std::vector<LimitEntry> GpsLimits() {
  return {
      {"gps.rate_hz", {1.0, 50.0, "Hz"}, 1, [](S s, int) { return s.gps.rate_hz; }},
      {"gps.latency_s", {0.0, 0.5, "s"}, 1, [](S s, int) { return s.gps.latency_s; }},
      {"gps.horizontal_white_m", {0.0, 100.0, "m"}, 1,
       [](S s, int) { return s.gps.horizontal_white_m; }},
      {"gps.vertical_white_m", {0.0, 100.0, "m"}, 1,
       [](S s, int) { return s.gps.vertical_white_m; }},
      {"gps.horizontal_gm_sigma_m", {0.0, 100.0, "m"}, 1,
       [](S s, int) { return s.gps.horizontal_gm_sigma_m; }},
      {"gps.vertical_gm_sigma_m", {0.0, 100.0, "m"}, 1,
       [](S s, int) { return s.gps.vertical_gm_sigma_m; }},
      {"gps.gm_correlation_time_s", {1.0, 1e5, "s"}, 1,
       [](S s, int) { return s.gps.gm_correlation_time_s; }},
      {"gps.horizontal_velocity_sigma_mps", {0.0, 10.0, "m/s"}, 1,
       [](S s, int) { return s.gps.horizontal_velocity_sigma_mps; }},
      {"gps.vertical_velocity_sigma_mps", {0.0, 10.0, "m/s"}, 1,
       [](S s, int) { return s.gps.vertical_velocity_sigma_mps; }},
      {"gps.north_resolution_m", {0.0, 1.0, "m"}, 1,
       [](S s, int) { return s.gps.north_resolution_m; }},
      {"gps.east_resolution_m", {0.0, 1.0, "m"}, 1,
       [](S s, int) { return s.gps.east_resolution_m; }},
      {"gps.down_resolution_m", {0.0, 1.0, "m"}, 1,
       [](S s, int) { return s.gps.down_resolution_m; }},
      {"gps.velocity_resolution_mps", {0.0, 1.0, "m/s"}, 1,
       [](S s, int) { return s.gps.velocity_resolution_mps; }},
      {"gps.outages_s", {0.0, 1e7, "s"}, 0, nullptr},  // both ends of each interval
  };
}

// In this order: BoundedKeys() and BoundedValues() list them so.
const std::vector<LimitEntry>& Limits() {
  static const std::vector<LimitEntry> kLimits = [] {
    std::vector<LimitEntry> all = ImuLimits();
    for (const auto& part : {BaroMagLimits(), GpsLimits()})
      all.insert(all.end(), part.begin(), part.end());
    return all;
  }();
  return kLimits;
}

}  // namespace

void ThrowNotAllowed(const std::string& key, double value, const std::string& allowed,
                     const std::string& unit) {
  std::ostringstream msg;
  msg << "sensors." << key << " = " << value << ": allowed " << allowed << " [" << unit << "]";
  throw std::invalid_argument(msg.str());
}

void RequireWithinLimit(const SpecValue& v) {
  if (v.limit.Contains(v.value)) return;
  std::ostringstream range;
  range << "[" << v.limit.min << ", " << v.limit.max << "]";
  ThrowNotAllowed(v.key, v.value, range.str(), v.limit.unit);
}

std::vector<SpecValue> BoundedValues(const SensorSuiteSpec& spec) {
  std::vector<SpecValue> out;
  if (spec.Ideal()) return out;
  for (const LimitEntry& e : Limits()) {
    if (e.get == nullptr) continue;
    if (e.components == 1) {
      out.push_back({e.key, e.get(spec, 0), e.limit});
      continue;
    }
    for (int i = 0; i < e.components; ++i)
      out.push_back({std::string(e.key) + "[" + std::to_string(i) + "]", e.get(spec, i), e.limit});
  }
  const SpecLimit outage = LimitOf("gps.outages_s");
  for (std::size_t i = 0; i < spec.gps.outages_s.size(); ++i) {
    const std::string k = "gps.outages_s[" + std::to_string(i) + "]";
    out.push_back({k + "[0]", spec.gps.outages_s[i].first, outage});
    out.push_back({k + "[1]", spec.gps.outages_s[i].second, outage});
  }
  return out;
}

SpecLimit LimitOf(std::string_view key) {
  for (const LimitEntry& e : Limits()) {
    if (key == e.key) return e.limit;
  }
  throw std::out_of_range("sensors." + std::string(key) + ": no such bounded key");
}

std::vector<std::string> BoundedKeys() {
  std::vector<std::string> out;
  for (const LimitEntry& e : Limits()) out.emplace_back(e.key);
  return out;
}

void SensorSuiteSpec::Validate() const {
  if (profile != "ideal" && profile != "rtk" && profile != "gps")
    throw std::invalid_argument("sensors.profile = '" + profile + "': allowed ideal, rtk, gps");
  if (Ideal()) return;
  for (const SpecValue& v : BoundedValues(*this)) RequireWithinLimit(v);
  const double n = imu.bias_update_period_s * imu.rate_hz;
  if (n < 1.0 - 1e-9 || std::abs(n - std::round(n)) > 1e-6)
    ThrowNotAllowed("imu.bias_update_period_s", imu.bias_update_period_s,
         "a whole number of IMU periods (1 / rate_hz)", "s");
  if (!(baro.range_max_pa > baro.range_min_pa))
    ThrowNotAllowed("baro.range_max_pa", baro.range_max_pa, "> range_min_pa", "Pa");
  const double p_home_pa = IsaPressurePa(baro.home_altitude_msl_m);
  if (p_home_pa < baro.range_min_pa || p_home_pa > baro.range_max_pa)
    ThrowNotAllowed("baro.home_altitude_msl_m", baro.home_altitude_msl_m,
         "an altitude whose ISA pressure (" + std::to_string(p_home_pa) +
             " Pa) lies within [range_min_pa, range_max_pa]",
         "m");
  if (mag.field_N_gauss.cwiseAbs().maxCoeff() >= mag.range_gauss)
    ThrowNotAllowed("mag.range_gauss", mag.range_gauss,
         "> every component of field_ned_gauss (" +
             std::to_string(mag.field_N_gauss.cwiseAbs().maxCoeff()) + " G)",
         "G");
  if (mag.field_N_gauss.head<2>().norm() < 1e-3)
    throw std::invalid_argument(
        "sensors.mag.field_ned_gauss: needs a horizontal component >= 0.001 G (the heading is "
        "taken from it)");
  for (std::size_t i = 0; i < gps.outages_s.size(); ++i) {
    const auto& [a, b] = gps.outages_s[i];
    if (!(b > a))
      ThrowNotAllowed("gps.outages_s[" + std::to_string(i) + "][1]", b, "> its start", "s");
  }
}

ImuSpec Mpu6000() {
  // InvenSense PS-MPU-6000A-00 rev. 3.4 (2013), Tables 6.1 and 6.2, at FS_SEL = 3, AFS_SEL = 3
  // (the ranges PX4 configures). The datasheet gives no bias instability or random walk.
  ImuSpec s;
  s.part = "InvenSense MPU-6000";
  s.rate_hz = 1000.0;  // accelerometer output data rate up to 1 kHz (Table 6.2)
  s.latency_s = 0.0;   // assumption: the digital low-pass filter's delay is not modelled
  s.bias_update_period_s = 0.01;
  TriadSpec& g = s.gyro;
  g.range = 2000.0 * kDeg;         // +-2000 deg/s
  g.resolution = kDeg / 16.4;      // 16.4 LSB/(deg/s)
  g.noise_density = 0.005 * kDeg;  // rate noise spectral density 0.005 deg/s/sqrt(Hz)
  g.turn_on_bias_sigma.setConstant(20.0 / 3.0 *
                                   kDeg);    // initial ZRO tolerance +-20 deg/s as 3 sigma
  g.bias_instability_sigma = 0.0012 * kDeg;  // assumption: Allan floor reported for an MPU-6050
  g.bias_correlation_time_s = 100.0;         // assumption
  g.bias_random_walk =
      2.5e-6;  // assumption: ~30 deg/h/sqrt(h), consumer-MEMS order [rad/s^2/sqrt(Hz)]
  TriadSpec& a = s.accel;
  a.range = 16.0 * kStandardGravityMps2;            // +-16 g
  a.resolution = kStandardGravityMps2 / 2048.0;     // 2048 LSB/g
  a.noise_density = 400e-6 * kStandardGravityMps2;  // 400 ug/sqrt(Hz)
  // The factory zero-g tolerance (+-50 mg x, y; +-80 mg z) is removed by the accelerometer
  // calibration PX4 requires; what remains is the zero-g change between calibration and flight:
  // assumption 10 degC at the datasheet's +-35 mg over 0..70 degC (0.5 mg/degC), 5 mg per axis.
  a.turn_on_bias_sigma = Eigen::Vector3d::Constant(5e-3 * kStandardGravityMps2);
  // Assumption: zero-g change +-35 mg over 0..70 degC is 0.5 mg/degC; a 1 degC change in flight.
  a.bias_instability_sigma = 0.5e-3 * kStandardGravityMps2;
  a.bias_correlation_time_s = 100.0;  // assumption
  a.bias_random_walk = 1e-4;          // assumption [m/s^3/sqrt(Hz)]
  return s;
}

BaroSpec Ms5611() {
  // TE Connectivity (MEAS) MS5611-01BA03 datasheet, OSR 4096.
  BaroSpec s;
  s.part = "TE MS5611-01BA03";
  s.rate_hz = 50.0;         // a pressure and a temperature conversion of <= 9.04 ms each: <= 55 Hz
  s.latency_s = 0.0;        // PX4's default EKF2_BARO_DELAY (0 ms)
  s.noise_pa = 1.2;         // resolution (RMS) 0.012 mbar at OSR 4096
  s.resolution_pa = 1.0;    // pressure output in 0.01 mbar
  s.range_min_pa = 1000.0;  // 10 mbar
  s.range_max_pa = 120000.0;                // 1200 mbar
  s.turn_on_offset_sigma_pa = 150.0 / 3.0;  // accuracy +-1.5 mbar at 25 degC as 3 sigma
  // Assumption: the error band +-2.5 mbar over -20..85 degC is ~2.4 Pa/degC; a board warming by
  // ~0.6 degC per minute drifts ~1.5 Pa (12 cm) a minute.
  s.offset_random_walk_pa_per_sqrt_s = 0.2;
  s.home_altitude_msl_m = 0.0;  // assumption: the origin at sea level in the ISA
  return s;
}

MagSpec Hmc5883l() {
  // Honeywell HMC5883L datasheet (Form #900405 rev. E), gain setting GN = 1 (the default).
  MagSpec s;
  s.part = "Honeywell HMC5883L";
  s.rate_hz = 75.0;                   // highest continuous-mode output rate
  s.latency_s = 0.0;                  // PX4's default EKF2_MAG_DELAY (0 ms)
  s.noise_gauss = 2e-3;               // noise floor 2 mG (standard deviation of 100 samples)
  s.resolution_gauss = 1.0 / 1090.0;  // 1090 LSB/G, 0.92 mG/LSB
  s.range_gauss = 2047.0 / 1090.0;    // output register 0x07FF at that gain (+-1.3 G recommended)
  s.hard_iron_sigma_gauss = 0.0;      // assumption: calibrated, no residual offset
  // Chicago, sea level, 1999 (UCLA Physics lecture-demonstration manual E.3.1, from the standard
  // field model): X 18686 nT, Y -803 nT, Z 52908 nT; 1 G = 1e5 nT.
  s.field_N_gauss = Eigen::Vector3d(0.18686, -0.00803, 0.52908);
  return s;
}

GpsSpec UbloxLea6h() {
  // u-blox LEA-6 data sheet GPS.G6-HW-09004: 2.5 m CEP (autonomous), velocity 0.1 m/s (50 % at
  // 30 m/s), up to 5 Hz; UBX-NAV-POSLLH (1e-7 deg, mm) and NAV-VELNED (cm/s).
  GpsSpec s;
  s.part = "u-blox LEA-6H";
  s.rate_hz = 5.0;
  s.latency_s = 0.11;                         // PX4's default EKF2_GPS_DELAY (110 ms)
  const double sigma_h = 2.5 / kCepPerSigma;  // 2.12 m per axis
  s.horizontal_white_m = 0.3;                 // assumption: the fast part of the error
  s.horizontal_gm_sigma_m = std::sqrt(sigma_h * sigma_h - 0.3 * 0.3);
  s.vertical_white_m = 0.5;         // assumption: vertical ~1.7 x horizontal (no datasheet value)
  s.vertical_gm_sigma_m = 3.6;      // assumption, as above
  s.gm_correlation_time_s = 300.0;  // assumption: a standalone fix wanders over minutes
  s.horizontal_velocity_sigma_mps = 0.1 / kCepPerSigma;
  s.vertical_velocity_sigma_mps = 0.17;  // assumption: 2 x horizontal
  s.north_resolution_m = 1e-7 * kMetresPerDegreeLatitude;
  s.east_resolution_m = 1e-7 * kMetresPerDegreeLatitude * kCosLatitude;
  s.down_resolution_m = 1e-3;
  s.velocity_resolution_mps = 0.01;
  return s;
}

GpsSpec UbloxZedF9pRtk() {
  // u-blox ZED-F9P data sheet UBX-17051259: RTK 0.01 m + 1 ppm CEP horizontal, 0.01 m + 1 ppm R50
  // vertical, velocity 0.05 m/s; UBX-NAV-HPPOSLLH (1e-9 deg, 0.1 mm), NAV-PVT (mm/s).
  GpsSpec s;
  s.part = "u-blox ZED-F9P (RTK fixed, 1 km baseline)";
  s.rate_hz = 5.0;     // the thesis's 5 Hz (the part reaches 20 Hz in RTK)
  s.latency_s = 0.11;  // assumption: PX4's default EKF2_GPS_DELAY, as for the LEA-6H
  const double baseline_error_m = 0.01 + 1e-6 * 1000.0;
  s.horizontal_white_m = baseline_error_m / kCepPerSigma;  // 9.3 mm per axis
  s.vertical_white_m = baseline_error_m / kR50PerSigma;    // 16 mm
  s.horizontal_gm_sigma_m = 0.0;  // assumption: RTK-fixed errors treated as white
  s.vertical_gm_sigma_m = 0.0;
  s.gm_correlation_time_s = 300.0;
  s.horizontal_velocity_sigma_mps = 0.05 / kCepPerSigma;
  s.vertical_velocity_sigma_mps = 0.05;  // assumption
  s.north_resolution_m = 1e-9 * kMetresPerDegreeLatitude;
  s.east_resolution_m = 1e-9 * kMetresPerDegreeLatitude * kCosLatitude;
  s.down_resolution_m = 1e-4;
  s.velocity_resolution_mps = 1e-3;
  return s;
}

SensorSuiteSpec SensorProfile(const std::string& name) {
  SensorSuiteSpec s;
  s.profile = name;
  if (name == "ideal") return s;
  if (name != "rtk" && name != "gps")
    throw std::invalid_argument("sensors.profile = '" + name + "': allowed ideal, rtk, gps");
  s.imu = Mpu6000();
  s.baro = Ms5611();
  s.mag = Hmc5883l();
  s.gps = name == "rtk" ? UbloxZedF9pRtk() : UbloxLea6h();
  return s;
}

std::vector<std::string> SensorProfileNames() { return {"ideal", "rtk", "gps"}; }

}  // namespace arclmi::sensors
