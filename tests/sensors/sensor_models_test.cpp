// Each sensor's statistics against the densities its spec declares: Allan deviation of the IMU,
// noise, quantisation, ranges, rates and latency of every sensor; the accelerometer against the
// plant's own forces.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "arclmi/sensors/sensor_models.hpp"
#include "arclmi/sensors/sensor_specs.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::sensors {
namespace {

constexpr double kG = 9.81;

// Relative standard error of an Allan deviation estimate from K = T / tau independent clusters,
// sqrt(1 / (2 (K - 1))) (IEEE Std 952 Annex C); the overlapping estimator does better, so a
// band of 4 of these is a conservative test that still fails for a missing or doubled term.
double AllanBand(double duration_s, double tau_s) {
  const double k = duration_s / tau_s;
  return 4.0 * std::sqrt(1.0 / (2.0 * (k - 1.0))) + 0.02;
}

TruthSample AtRest(double t_s, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  TruthSample s;
  s.t_s = t_s;
  s.p_N_m = Eigen::Vector3d(0.0, 0.0, -10.0);
  s.q_NB = q;
  s.f_B_mps2 = SpecificForceAtRest(q, kG);
  return s;
}

// Gyro and accelerometer axes recorded at rest, with the turn-on bias removed.
struct ImuRecord {
  std::vector<std::vector<double>> gyro = std::vector<std::vector<double>>(3);
  std::vector<std::vector<double>> accel = std::vector<std::vector<double>>(3);
};

ImuRecord RecordAtRest(const SensorSuiteSpec& spec, double duration_s) {
  SensorSuite suite(spec, 0.0);
  ImuRecord rec;
  const double dt = 1.0 / spec.imu.rate_hz;
  const auto n = static_cast<std::size_t>(std::llround(duration_s / dt));
  for (int i = 0; i < 3; ++i) {
    rec.gyro[i].reserve(n);
    rec.accel[i].reserve(n);
  }
  const Eigen::Vector3d f_true = SpecificForceAtRest(Eigen::Quaterniond::Identity(), kG);
  for (std::size_t k = 0; k < n; ++k) {
    SensorReadings r;
    suite.Step(AtRest(static_cast<double>(k) * dt), &r);
    EXPECT_TRUE(r.imu.has_value());
    for (int i = 0; i < 3; ++i) {
      rec.gyro[i].push_back(r.imu->gyro_B_radps(i));
      rec.accel[i].push_back(r.imu->accel_B_mps2(i) - f_true(i));
    }
  }
  return rec;
}

void ExpectAllanMatches(const std::vector<double>& y, const TriadSpec& spec, double rate_hz,
                        const std::vector<double>& taus, const char* what) {
  std::vector<int> m;
  for (double tau : taus) m.push_back(static_cast<int>(std::lround(tau * rate_hz)));
  const std::vector<double> adev = AllanDeviation(y, 1.0 / rate_hz, m);
  const double duration = static_cast<double>(y.size()) / rate_hz;
  for (std::size_t i = 0; i < taus.size(); ++i) {
    const double declared = DeclaredAllanDeviation(spec, rate_hz, taus[i]);
    EXPECT_NEAR(adev[i] / declared, 1.0, AllanBand(duration, taus[i]))
        << what << " tau = " << taus[i] << " s: measured " << adev[i] << ", declared " << declared;
  }
}

TEST(SensorSpecs, ProfilesValidateAndNameTheirParts) {
  for (const std::string& name : SensorProfileNames()) {
    const SensorSuiteSpec s = SensorProfile(name);
    EXPECT_NO_THROW(s.Validate()) << name;
    EXPECT_EQ(s.profile, name);
  }
  EXPECT_TRUE(SensorProfile("ideal").Ideal());
  EXPECT_EQ(SensorProfile("gps").imu.part, "InvenSense MPU-6000");
  EXPECT_EQ(SensorProfile("gps").gps.part, "u-blox LEA-6H");
  EXPECT_NE(SensorProfile("rtk").gps.part.find("ZED-F9P"), std::string::npos);
  EXPECT_THROW((void)SensorProfile("galileo"), std::invalid_argument);
}

TEST(SensorSpecs, BadValuesNameFieldRangeAndUnit) {
  SensorSuiteSpec s = SensorProfile("gps");
  s.gps.rate_hz = -5.0;
  try {
    s.Validate();
    FAIL() << "accepted a negative rate";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensors.gps.rate_hz = -5"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("[Hz]"), std::string::npos) << e.what();
  }
  s = SensorProfile("rtk");
  s.imu.bias_update_period_s = 0.0105;  // not a whole number of 1 ms IMU periods
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s = SensorProfile("rtk");
  s.gps.outages_s = {{20.0, 10.0}};
  EXPECT_THROW(s.Validate(), std::invalid_argument);
}

TEST(SensorSpecs, DatasheetNumbersAsDeclared) {
  // The conversions of docs/sensors.md, one by one.
  const ImuSpec imu = Mpu6000();
  const double deg = std::numbers::pi / 180.0;
  EXPECT_NEAR(imu.gyro.resolution, deg / 16.4, 1e-15);
  EXPECT_NEAR(imu.gyro.noise_density, 0.005 * deg, 1e-15);
  EXPECT_NEAR(imu.accel.noise_density, 400e-6 * 9.80665, 1e-15);
  EXPECT_NEAR(imu.accel.range, 16.0 * 9.80665, 1e-12);
  const GpsSpec lea = UbloxLea6h();
  // 2.5 m CEP: total horizontal error per axis sqrt(white^2 + gm^2) = 2.5 / 1.1774.
  EXPECT_NEAR(std::hypot(lea.horizontal_white_m, lea.horizontal_gm_sigma_m), 2.5 / 1.17741, 1e-4);
  EXPECT_NEAR(lea.north_resolution_m, 0.0111, 1e-4);  // 1e-7 deg of latitude
  const BaroSpec baro = Ms5611();
  EXPECT_DOUBLE_EQ(baro.noise_pa, 1.2);  // 0.012 mbar
}

TEST(SensorModels, GyroAndAccelerometerAllanDeviationsMatchTheDeclaredModel) {
  // Short taus at the MPU-6000's 1 kHz: white noise and quantisation.
  SensorSuiteSpec spec = SensorProfile("gps");
  const ImuRecord fast = RecordAtRest(spec, 400.0);
  const std::vector<double> short_taus = {0.01, 0.1, 1.0, 10.0};
  for (int i = 0; i < 3; ++i) {
    ExpectAllanMatches(fast.gyro[i], spec.imu.gyro, 1000.0, short_taus, "gyro");
    ExpectAllanMatches(fast.accel[i], spec.imu.accel, 1000.0, short_taus, "accel");
  }
  // Long taus (bias instability and random walk): the same part sampled at 100 Hz for 6 h.
  spec.imu.rate_hz = 100.0;
  const ImuRecord slow = RecordAtRest(spec, 21600.0);
  const std::vector<double> long_taus = {30.0, 100.0, 300.0};
  for (int i = 0; i < 3; ++i) {
    ExpectAllanMatches(slow.gyro[i], spec.imu.gyro, 100.0, long_taus, "gyro (long)");
    ExpectAllanMatches(slow.accel[i], spec.imu.accel, 100.0, long_taus, "accel (long)");
  }
}

TEST(SensorModels, AllanTestDetectsAMissingBiasProcess) {
  // The same record judged against a model without bias instability and random walk must fail at
  // long tau: the Allan test is sensitive to the terms it claims to check.
  SensorSuiteSpec spec = SensorProfile("gps");
  spec.imu.rate_hz = 100.0;
  const ImuRecord slow = RecordAtRest(spec, 21600.0);
  TriadSpec white_only = spec.imu.gyro;
  white_only.bias_instability_sigma = 0.0;
  white_only.bias_random_walk = 0.0;
  const std::vector<double> adev = AllanDeviation(slow.gyro[0], 0.01, {30000});
  EXPECT_GT(adev[0] / DeclaredAllanDeviation(white_only, 100.0, 300.0),
            1.0 + AllanBand(21600.0, 300.0));
}

TEST(SensorModels, PerSampleNoiseAndQuantisation) {
  const SensorSuiteSpec spec = SensorProfile("rtk");
  SensorSuite suite(spec, 0.0);
  const double lsb = spec.imu.gyro.resolution;
  double sum = 0.0, sum_sq = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    SensorReadings r;
    suite.Step(AtRest(k * 1e-3), &r);
    const double g = r.imu->gyro_B_radps.x();
    // Every output is a whole number of LSBs.
    EXPECT_NEAR(g / lsb, std::nearbyint(g / lsb), 1e-6);
    sum += g;
    sum_sq += g * g;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum_sq / n - mean * mean);
  // ND sqrt(f_s / 2) with the LSB^2 / 12 of quantisation (bias drift is negligible over 20 s).
  const double expected =
      std::sqrt(std::pow(spec.imu.gyro.noise_density, 2) * 500.0 + lsb * lsb / 12.0);
  EXPECT_NEAR(sd / expected, 1.0, 0.03);
  // The mean is the turn-on plus drifting bias the model reports.
  EXPECT_NEAR(mean, suite.GyroBias().x(),
              4.0 * expected / std::sqrt(static_cast<double>(n)) + 1e-5);
}

TEST(SensorModels, OutputsSaturateAtTheRange) {
  const SensorSuiteSpec spec = SensorProfile("gps");
  SensorSuite suite(spec, 0.0);
  TruthSample s = AtRest(0.0);
  s.w_B_radps = Eigen::Vector3d(100.0, -100.0, 0.0);  // beyond +-2000 deg/s
  s.f_B_mps2 = Eigen::Vector3d(0.0, 0.0, -300.0);     // beyond 16 g
  SensorReadings r;
  suite.Step(s, &r);
  EXPECT_DOUBLE_EQ(r.imu->gyro_B_radps.x(), spec.imu.gyro.range);
  EXPECT_DOUBLE_EQ(r.imu->gyro_B_radps.y(), -spec.imu.gyro.range);
  EXPECT_DOUBLE_EQ(r.imu->accel_B_mps2.z(), -spec.imu.accel.range);
}

TEST(SensorModels, AccelerometerMeasuresThePlantsSpecificForceWithDragAndThrust) {
  // A hovering IRIS in a 6 m/s north wind: thrust balances gravity, drag pushes it south.
  const vehicle::QuadrotorParams params = vehicle::IrisTable31();
  const vehicle::QuadrotorDerivedParams derived = vehicle::DeriveParams(params);
  vehicle::QuadrotorState x = vehicle::HoverState(Eigen::Vector3d(0, 0, -10), 0.4, params);
  x.v_N = Eigen::Vector3d(0.5, -0.2, 0.1);
  const Eigen::Vector3d wind(6.0, 0.0, 0.0);
  const Eigen::Vector3d f_B = vehicle::SpecificForceBody(x, wind, params, derived);
  // Residual of the definition: f_B = R^T (a_N - g e3) with a_N from the plant derivative.
  const vehicle::QuadrotorStateVector dx = vehicle::QuadrotorDerivative(
      0.0, vehicle::PackState(x), x.omega_radps, wind, params, derived);
  const Eigen::Matrix3d R = x.q_NB.toRotationMatrix();
  const Eigen::Vector3d a_N = dx.segment<3>(vehicle::state_index::kVelocity);
  EXPECT_LT((f_B - R.transpose() * (a_N - Eigen::Vector3d(0, 0, params.g_mps2))).norm(), 1e-12);
  // Drag k_s (v - w)|v - w| / m along N, thrust T / m along -z_B.
  const Eigen::Vector3d v_rel = x.v_N - wind;
  const Eigen::Vector3d drag_N(-params.k_s_kg_per_m * v_rel.x() * std::abs(v_rel.x()),
                               -params.k_s_kg_per_m * v_rel.y() * std::abs(v_rel.y()),
                               -params.k_u_kg_per_m * v_rel.z() * std::abs(v_rel.z()));
  const double thrust = vehicle::RotorWrenchFromSpeeds(x.omega_radps, params).thrust_newton;
  EXPECT_LT(
      (f_B - (R.transpose() * drag_N + Eigen::Vector3d(0, 0, -thrust)) / params.mass_kg).norm(),
      1e-12);
  EXPECT_GT(f_B.head<2>().norm(), 2.0);  // ~ 0.25 * 5.5^2 / 1.282: the drag is not small

  // The accelerometer's mean, less its bias, is that specific force.
  SensorSuite suite(SensorProfile("gps"), 0.0);
  TruthSample s = AtRest(0.0, x.q_NB);
  s.f_B_mps2 = f_B;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    s.t_s = k * 1e-3;
    SensorReadings r;
    suite.Step(s, &r);
    sum += r.imu->accel_B_mps2 - suite.AccelBias();
  }
  const double sd = suite.spec().imu.accel.noise_density * std::sqrt(500.0);
  EXPECT_LT((sum / n - f_B).cwiseAbs().maxCoeff(), 5.0 * sd / std::sqrt(n * 1.0));
}

TEST(SensorModels, BarometerNoiseOffsetAndResolution) {
  const SensorSuiteSpec spec = SensorProfile("gps");
  SensorSuite suite(spec, 0.0);
  const double p_true = IsaPressurePa(spec.baro.home_altitude_msl_m + 10.0);
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (int k = 0; k < 200000; ++k) {  // 200 s
    SensorReadings r;
    suite.Step(AtRest(k * 1e-3), &r);
    if (!r.baro) continue;
    EXPECT_DOUBLE_EQ(r.baro->pressure_pa, std::nearbyint(r.baro->pressure_pa));  // 1 Pa LSB
    const double e = r.baro->pressure_pa - p_true - suite.BaroOffsetPa();
    sum += e;
    sum_sq += e * e;
    ++n;
  }
  EXPECT_EQ(n, 10000);  // 50 Hz
  const double sd = std::sqrt(sum_sq / n - std::pow(sum / n, 2));
  EXPECT_NEAR(sd / std::sqrt(1.2 * 1.2 + 1.0 / 12.0), 1.0, 0.04);
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  // The ISA conversion round-trips and has the textbook slope (~8.3 cm/Pa at sea level).
  EXPECT_NEAR(IsaAltitudeM(IsaPressurePa(123.4)), 123.4, 1e-9);
  EXPECT_NEAR(IsaAltitudeM(101324.0) - IsaAltitudeM(101325.0), 0.0832, 5e-4);
}

TEST(SensorModels, MagnetometerMeasuresTheRotatedFieldWithItsNoise) {
  const SensorSuiteSpec spec = SensorProfile("gps");
  SensorSuite suite(spec, 0.0);
  const Eigen::Quaterniond q = vehicle::QuaternionFromEuler({0.1, -0.2, 2.0});
  const Eigen::Vector3d expected = q.toRotationMatrix().transpose() * spec.mag.field_N_gauss;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  int n = 0;
  for (int k = 0; k < 100000; ++k) {
    SensorReadings r;
    suite.Step(AtRest(k * 1e-3, q), &r);
    if (!r.mag) continue;
    const Eigen::Vector3d e = r.mag->m_B_gauss - expected;
    sum += e;
    sum_sq += e.cwiseProduct(e);
    ++n;
  }
  EXPECT_NEAR(n, 7500, 1);  // 75 Hz for 100 s
  const double lsb = spec.mag.resolution_gauss;
  const double sigma = std::sqrt(2e-3 * 2e-3 + lsb * lsb / 12.0);
  for (int i = 0; i < 3; ++i) {
    const double mean = sum(i) / n;
    EXPECT_NEAR(mean, 0.0, 4.0 * sigma / std::sqrt(n * 1.0));
    EXPECT_NEAR(std::sqrt(sum_sq(i) / n - mean * mean) / sigma, 1.0, 0.04);
  }
}

TEST(SensorModels, GpsRateLatencyOutagesAndErrorStatistics) {
  SensorSuiteSpec spec = SensorProfile("gps");
  spec.gps.outages_s = {{100.0, 110.0}};
  SensorSuite suite(spec, 0.0);
  const GpsSpec& g = spec.gps;
  std::vector<Eigen::Vector3d> white, gm;
  std::vector<Eigen::Vector3d> vel;
  int n = 0, in_outage = 0;
  const double dt = 1e-3;
  const auto steps = static_cast<std::int64_t>(4000.0 / dt);
  TruthSample s = AtRest(0.0);
  s.v_N_mps = Eigen::Vector3d(1.0, -2.0, 0.5);
  for (std::int64_t k = 0; k < steps; ++k) {
    s.t_s = static_cast<double>(k) * dt;
    s.p_N_m = Eigen::Vector3d(0.0, 0.0, -10.0) + s.v_N_mps * s.t_s;
    SensorReadings r;
    suite.Step(s, &r);
    if (!r.gps) continue;
    ++n;
    // Delivered latency_s after its epoch, on a plant step.
    EXPECT_NEAR(r.gps->t_s - r.gps->t_epoch_s, g.latency_s, 1e-9);
    if (r.gps->t_epoch_s >= 100.0 && r.gps->t_epoch_s < 110.0) ++in_outage;
    const Eigen::Vector3d p_epoch = Eigen::Vector3d(0.0, 0.0, -10.0) + s.v_N_mps * r.gps->t_epoch_s;
    // The slow error of this epoch is still the suite's (5 Hz: no new epoch within 110 ms).
    const Eigen::Vector3d e = r.gps->p_N_m - p_epoch;
    gm.push_back(suite.GpsPositionError());
    white.push_back(e - suite.GpsPositionError());
    vel.push_back(r.gps->v_N_mps - s.v_N_mps);
  }
  EXPECT_EQ(in_outage, 0);
  EXPECT_EQ(n, 5 * 4000 - 5 * 10);  // 5 Hz, minus the 10 s outage
  auto sd = [](const std::vector<Eigen::Vector3d>& x, int i) {
    double s1 = 0.0, s2 = 0.0;
    for (const auto& v : x) {
      s1 += v(i);
      s2 += v(i) * v(i);
    }
    const double m = s1 / x.size();
    return std::sqrt(s2 / x.size() - m * m);
  };
  const double nres = g.north_resolution_m;
  EXPECT_NEAR(sd(white, 0) / std::sqrt(std::pow(g.horizontal_white_m, 2) + nres * nres / 12), 1.0,
              0.03);
  EXPECT_NEAR(sd(white, 2) / g.vertical_white_m, 1.0, 0.03);
  const double vres = g.velocity_resolution_mps;
  EXPECT_NEAR(
      sd(vel, 1) / std::sqrt(std::pow(g.horizontal_velocity_sigma_mps, 2) + vres * vres / 12), 1.0,
      0.03);
  // The Gauss-Markov error: its spread (4000 s = 13 correlation times: ~20 % sampling error) and
  // its one-epoch autocorrelation exp(-0.2 s / T).
  EXPECT_NEAR(sd(gm, 0) / g.horizontal_gm_sigma_m, 1.0, 0.5);
  double c0 = 0.0, c1 = 0.0;
  for (std::size_t k = 1; k < gm.size(); ++k) {
    c0 += gm[k].x() * gm[k].x();
    c1 += gm[k].x() * gm[k - 1].x();
  }
  EXPECT_NEAR(c1 / c0, std::exp(-0.2 / g.gm_correlation_time_s), 2e-3);
}

TEST(SensorModels, EachSensorAtItsOwnRate) {
  const SensorSuiteSpec spec = SensorProfile("rtk");
  SensorSuite suite(spec, 0.0);
  int imu = 0, baro = 0, mag = 0, gps = 0;
  for (int k = 0; k < 10000; ++k) {
    SensorReadings r;
    suite.Step(AtRest(k * 1e-3), &r);
    imu += r.imu ? 1 : 0;
    baro += r.baro ? 1 : 0;
    mag += r.mag ? 1 : 0;
    gps += r.gps ? 1 : 0;
  }
  EXPECT_EQ(imu, 10000);
  EXPECT_EQ(baro, 500);
  EXPECT_EQ(mag, 750);
  EXPECT_EQ(gps, 50);  // the last epoch (9.8 s) arrives at 9.91 s
}

TEST(SensorModels, SeededAndDeterministic) {
  auto run = [](unsigned long long seed) {
    SensorSuiteSpec spec = SensorProfile("gps");
    spec.seed = seed;
    SensorSuite suite(spec, 0.0);
    std::vector<double> out;
    for (int k = 0; k < 500; ++k) {
      SensorReadings r;
      suite.Step(AtRest(k * 1e-3), &r);
      out.push_back(r.imu->gyro_B_radps.x());
      out.push_back(r.imu->accel_B_mps2.z());
      if (r.gps) out.push_back(r.gps->p_N_m.x());
    }
    return out;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(AllanDeviation, WhiteNoiseOfKnownVariance) {
  // Residual check of the estimator itself on a sequence with a closed-form answer: alternating
  // +-1 has theta increments that cancel over any even cluster: ADEV(m even) = 0, ADEV(1) = 1.
  std::vector<double> y(1000);
  for (std::size_t k = 0; k < y.size(); ++k) y[k] = (k % 2 == 0) ? 1.0 : -1.0;
  const std::vector<double> a = AllanDeviation(y, 1.0, {1, 2, 4});
  EXPECT_NEAR(a[0], std::sqrt(2.0), 1e-12);  // (theta_{k+2} - 2 theta_{k+1} + theta_k) = +-2
  EXPECT_NEAR(a[1], 0.0, 1e-12);
  EXPECT_NEAR(a[2], 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(AllanDeviation(y, 1.0, {600})[0]));
}

}  // namespace
}  // namespace arclmi::sensors
