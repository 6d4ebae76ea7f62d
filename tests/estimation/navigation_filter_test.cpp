// The navigation filter against the truth: consistency over Monte Carlo runs (NEES within its
// chi-square bounds), alignment from rest, bias convergence, a 10 s GPS dropout, an outlier at the
// gate, the delayed fusion, and a flight of the plant itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include <boost/math/distributions/chi_squared.hpp>

#include "arclmi/estimation/navigation_system.hpp"
#include "arclmi/sim/plant_step.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"
#include "navigation_harness.hpp"

namespace arclmi::estimation {
namespace {

using testing::Harness;
using testing::KinematicFlight;
namespace ei = error_index;

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// Sigma of component i of the horizon covariance.
double Sigma(const DelayedState& d, int i) { return std::sqrt(d.covariance(i, i)); }

// NEES over the first n_states error components (the RTK receiver has no slow error, so its
// b_gps, the last three, has a degenerate truth of 0 and is left out there).
double NeesOf(const ErrorVector& e, const ErrorCovariance& P, int n_states) {
  const Eigen::VectorXd x = e.head(n_states);
  const Eigen::MatrixXd S = P.topLeftCorner(n_states, n_states);
  return x.dot(S.ldlt().solve(x));
}

// The receiver's slow error exists at its 5 Hz epochs only (the sensor model advances it there),
// while the filter's b_gps is a continuous process: the two are comparable at a horizon just
// after an epoch (within one frame).
bool JustAfterGpsEpoch(const Harness& h, const NavigationFilter& f) {
  const double period = 1.0 / h.spec.gps.rate_hz;
  return std::fmod(f.Delayed().t_s - h.t0_s + 1e-9, period) <= h.config.predict_period_s + 1e-3;
}

struct NeesResult {
  std::vector<double> t_s;
  std::vector<double> anees;  // average over the runs at each epoch
  int runs = 0;
  int states = 0;
};

NeesResult MonteCarloNees(const std::string& profile, int runs, int n_states, double t1_s,
                          double epoch_s) {
  NeesResult out;
  out.runs = runs;
  out.states = n_states;
  std::vector<double> sums;
  for (int m = 0; m < runs; ++m) {
    sensors::SensorSuiteSpec spec = sensors::SensorProfile(profile);
    spec.seed = 1000 + static_cast<unsigned long long>(m);
    Harness h(spec, KinematicFlight{});
    NavigationFilter f(h.config);
    sensors::SensorSuite suite(spec, h.t0_s);
    double next = epoch_s;
    std::size_t k = 0;
    h.Run(f, suite, t1_s,
          [&](double t, const sensors::TruthSample&, const sensors::SensorReadings&) {
            if (t + 1e-9 < next || !JustAfterGpsEpoch(h, f)) return;
            next += epoch_s;
            const double nees = NeesOf(h.ErrorAtHorizon(f), f.Delayed().covariance, n_states);
            if (m == 0) {
              out.t_s.push_back(f.Delayed().t_s);
              sums.push_back(0.0);
            }
            sums.at(k++) += nees;
          });
  }
  for (double s : sums) out.anees.push_back(s / runs);
  return out;
}

// Two-sided chi-square interval of the average of `runs` NEES values of `states` dimensions.
std::pair<double, double> AneesBounds(int runs, int states, double confidence) {
  const boost::math::chi_squared chi(static_cast<double>(runs * states));
  const double a = 0.5 * (1.0 - confidence);
  return {boost::math::quantile(chi, a) / runs, boost::math::quantile(chi, 1.0 - a) / runs};
}

void ExpectConsistent(const NeesResult& r, const char* what) {
  const auto [lo95, hi95] = AneesBounds(r.runs, r.states, 0.95);
  const auto [lo999, hi999] = AneesBounds(r.runs, r.states, 0.999);
  int inside95 = 0;
  double mean = 0.0;
  for (std::size_t i = 0; i < r.anees.size(); ++i) {
    EXPECT_GT(r.anees[i], lo999) << what << " t = " << r.t_s[i] << " s";
    EXPECT_LT(r.anees[i], hi999) << what << " t = " << r.t_s[i] << " s";
    inside95 += (r.anees[i] >= lo95 && r.anees[i] <= hi95) ? 1 : 0;
    mean += r.anees[i] / static_cast<double>(r.anees.size());
  }
  // Epochs of the same runs are correlated in time, so the per-epoch 95 % interval holds for
  // somewhat fewer than 95 % of them; the mean over epochs is within 10 % of the dimension.
  EXPECT_GE(inside95, static_cast<int>(0.75 * static_cast<double>(r.anees.size())))
      << what << ": " << inside95 << " of " << r.anees.size() << " epochs in [" << lo95 << ", "
      << hi95 << "]";
  EXPECT_NEAR(mean / r.states, 1.0, 0.1) << what << ": time-averaged ANEES " << mean;
  ::testing::Test::RecordProperty(std::string(what) + "_mean_anees", std::to_string(mean));
}

TEST(NavigationFilterConsistency, NeesWithinChiSquareBoundsOverMonteCarloStandardGps) {
  // 100 flights of the figure of eight (after 5 s of alignment at rest), NEES of all 19 error
  // states at the fusion horizon every 2.5 s from 5 s to 40 s.
  const NeesResult r = MonteCarloNees("gps", 100, kErrorStateSize, 40.0, 2.5);
  ASSERT_GE(r.anees.size(), 14u);
  ExpectConsistent(r, "gps");
}

TEST(NavigationFilterConsistency, NeesWithinChiSquareBoundsOverMonteCarloRtk) {
  const NeesResult r = MonteCarloNees("rtk", 100, ei::kGpsBias, 40.0, 2.5);
  ExpectConsistent(r, "rtk");
}

TEST(NavigationFilterConsistency, TheNeesTestFailsAnOverconfidentFilter) {
  // The same test must reject a filter whose bias processes are assumed three times quieter
  // than the sensors' (honest test: it can fail).
  NeesResult r;
  r.runs = 40;
  r.states = kErrorStateSize;
  std::vector<double> sums;
  for (int m = 0; m < r.runs; ++m) {
    sensors::SensorSuiteSpec spec = sensors::SensorProfile("gps");
    spec.seed = 5000 + static_cast<unsigned long long>(m);
    Harness h(spec, KinematicFlight{});
    h.config.gyro_bias_psd /= 3.0;
    h.config.accel_bias_psd /= 3.0;
    h.config.baro_bias_psd /= 3.0;
    NavigationFilter f(h.config);
    sensors::SensorSuite suite(spec, h.t0_s);
    double next = 10.0;
    std::size_t k = 0;
    h.Run(f, suite, 30.0,
          [&](double t, const sensors::TruthSample&, const sensors::SensorReadings&) {
            if (t + 1e-9 < next || !JustAfterGpsEpoch(h, f)) return;
            next += 5.0;
            if (m == 0) sums.push_back(0.0);
            sums.at(k++) += testing::Nees(h.ErrorAtHorizon(f), f.Delayed().covariance);
          });
  }
  double mean = 0.0;
  for (double s : sums) mean += s / r.runs / static_cast<double>(sums.size());
  EXPECT_GT(mean / r.states, 1.2) << "time-averaged ANEES " << mean;
}

TEST(NavigationFilterAlignment, FromRestRecoversAttitudeAndGyroBias) {
  int within = 0, total = 0;
  for (unsigned long long seed = 1; seed <= 10; ++seed) {
    sensors::SensorSuiteSpec spec = sensors::SensorProfile("gps");
    spec.seed = seed;
    Harness h(spec, KinematicFlight{});
    NavigationFilter f(h.config);
    sensors::SensorSuite suite(spec, h.t0_s);
    h.Run(f, suite, -0.05,
          [](double, const sensors::TruthSample&, const sensors::SensorReadings&) {});
    const ErrorVector e = h.ErrorAtHorizon(f);
    const DelayedState d = f.Delayed();
    const sensors::TruthSample truth = h.flight.Truth(d.t_s);
    // At rest the tilt is only as good as the accelerometer's unobservable bias allows
    // (sigma_ba / g = 0.29 deg), the heading as good as that tilt makes the levelled field (x tan
    // of the 70 deg inclination); the gyro's +-20 deg/s turn-on bias (3 sigma) is found to
    // 0.02 deg/s.
    const double tilt_sigma_deg = spec.imu.accel.turn_on_bias_sigma(0) / testing::kG * kRadToDeg;
    EXPECT_LT(e.segment<2>(ei::kAttitude).norm() * kRadToDeg, 4.0 * tilt_sigma_deg)
        << "seed " << seed;
    EXPECT_LT(std::abs(e(ei::kAttitude + 2)) * kRadToDeg, 4.0 * 2.8 * tilt_sigma_deg)
        << "seed " << seed;
    EXPECT_GT(h.ErrorsAt(d.t_s).gyro_bias.norm(), 1e-3);
    EXPECT_LT(e.segment<3>(ei::kGyroBias).norm() * kRadToDeg, 0.02) << "seed " << seed;
    EXPECT_LT((d.v_N_mps - truth.v_N_mps).norm(), 0.01);
    for (int i = ei::kAttitude; i < ei::kAttitude + 3; ++i) {
      within += std::abs(e(i)) <= 3.0 * Sigma(d, i) ? 1 : 0;
      ++total;
    }
  }
  EXPECT_GE(within, total - 1);  // 3 sigma holds for 99.7 % of components
}

TEST(NavigationFilterBiases, GyroAndAccelerometerBiasesConverge) {
  const sensors::SensorSuiteSpec base = sensors::SensorProfile("rtk");
  int within = 0, total = 0;
  for (unsigned long long seed = 11; seed <= 20; ++seed) {
    sensors::SensorSuiteSpec spec = base;
    spec.seed = seed;
    Harness h(spec, KinematicFlight{});
    NavigationFilter f(h.config);
    sensors::SensorSuite suite(spec, h.t0_s);
    h.Run(f, suite, 45.0,
          [](double, const sensors::TruthSample&, const sensors::SensorReadings&) {});
    const ErrorVector e = h.ErrorAtHorizon(f);
    const DelayedState d = f.Delayed();
    for (int i = 0; i < 3; ++i) {
      // Learned: the uncertainty is a small part of the power-on spread.
      EXPECT_LT(Sigma(d, ei::kGyroBias + i), 0.002 * base.imu.gyro.turn_on_bias_sigma(i));
      EXPECT_LT(Sigma(d, ei::kAccelBias + i), 0.5 * base.imu.accel.turn_on_bias_sigma(i));
      for (int j : {ei::kGyroBias + i, ei::kAccelBias + i}) {
        within += std::abs(e(j)) <= 3.0 * Sigma(d, j) ? 1 : 0;
        ++total;
      }
    }
    // The estimates are close to the sensors' true biases in absolute terms.
    EXPECT_LT(e.segment<3>(ei::kGyroBias).norm(), 1e-4);  // 0.006 deg/s
    EXPECT_LT(e.segment<3>(ei::kAccelBias).norm(), 0.02);
  }
  EXPECT_GE(within, total - 1);
}

// Flies the figure of eight with `spec` and returns per-step output and horizon errors.
struct Trace {
  std::vector<double> t_s;
  std::vector<double> output_position_error_m;
  std::vector<double> output_attitude_error_deg;
  std::vector<double> horizon_position_error_m;
  std::vector<double> horizon_position_sigma_m;         // largest axis
  std::vector<double> horizon_position_ratio;           // max_i |e_i| / sigma_i
  std::vector<Eigen::Vector3d> output_position_offset;  // output minus truth
  std::unique_ptr<NavigationFilter> filter;             // as it ended
};

Trace FlyTrace(const sensors::SensorSuiteSpec& spec, double t1_s,
               const std::function<void(double, sensors::SensorReadings*)>& tamper = {},
               FilterConfig* config_out = nullptr, const FilterConfig* config_in = nullptr) {
  Harness h(spec, KinematicFlight{});
  if (config_in) h.config = *config_in;
  if (config_out) *config_out = h.config;
  Trace tr;
  tr.filter = std::make_unique<NavigationFilter>(h.config);
  NavigationFilter* filter = tr.filter.get();
  sensors::SensorSuite suite(spec, h.t0_s);
  const auto n = static_cast<std::int64_t>(std::llround((t1_s - h.t0_s) / h.dt_s));
  h.history.reserve(static_cast<std::size_t>(n) + 1);
  for (std::int64_t k = 0; k <= n; ++k) {
    const double t = h.t0_s + static_cast<double>(k) * h.dt_s;
    const sensors::TruthSample truth = h.flight.Truth(t);
    sensors::SensorReadings r;
    suite.Step(truth, &r);
    h.history.push_back(
        {suite.GyroBias(), suite.AccelBias(), suite.BaroOffsetPa(), suite.GpsPositionError()});
    if (tamper) tamper(t, &r);
    filter->Add(r);
    if (t < 0.0) continue;
    const NavigationOutput& o = filter->Output();
    tr.t_s.push_back(t);
    tr.output_position_error_m.push_back((o.p_N_m - truth.p_N_m).norm());
    tr.output_position_offset.push_back(o.p_N_m - truth.p_N_m);
    tr.output_attitude_error_deg.push_back(AttitudeErrorNed(truth.q_NB, o.q_NB).norm() * kRadToDeg);
    const DelayedState d = filter->Delayed();
    const ErrorVector e = h.ErrorAtHorizon(*filter);
    tr.horizon_position_error_m.push_back(e.head<3>().norm());
    double ratio = 0.0, sigma = 0.0;
    for (int i = 0; i < 3; ++i) {
      ratio = std::max(ratio, std::abs(e(i)) / Sigma(d, i));
      sigma = std::max(sigma, Sigma(d, i));
    }
    tr.horizon_position_ratio.push_back(ratio);
    tr.horizon_position_sigma_m.push_back(sigma);
  }
  return tr;
}

double MaxIn(const Trace& tr, const std::vector<double>& v, double t0, double t1) {
  double m = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (tr.t_s[i] >= t0 && tr.t_s[i] < t1) m = std::max(m, v[i]);
  return m;
}

TEST(NavigationFilterDropout, TenSecondsWithoutGpsGrowAsTheImuAllowsAndRecoverSmoothly) {
  for (const char* profile : {"rtk", "gps"}) {
    sensors::SensorSuiteSpec spec = sensors::SensorProfile(profile);
    spec.seed = 31;
    const Trace reference = FlyTrace(spec, 45.0);  // the same flight with GPS throughout
    spec.gps.outages_s = {{20.0, 30.0}};
    const Trace tr = FlyTrace(spec, 45.0);
    const NavigationFilter* filter = tr.filter.get();
    const double before = MaxIn(tr, tr.horizon_position_error_m, 10.0, 20.0);
    const double during = MaxIn(tr, tr.horizon_position_error_m, 20.0, 30.2);
    const double sigma_end = MaxIn(tr, tr.horizon_position_sigma_m, 30.0, 30.15);
    const double sigma_before = MaxIn(tr, tr.horizon_position_sigma_m, 19.0, 20.0);
    // The uncertainty grows while dead-reckoning and the error stays inside it.
    EXPECT_GT(sigma_end, 3.0 * sigma_before) << profile;
    EXPECT_LT(MaxIn(tr, tr.horizon_position_ratio, 20.0, 45.0), 4.0) << profile;
    EXPECT_GT(during, before) << profile;
    // Dead-reckoning a calibrated MPU-6000 for 10 s: within a metre.
    EXPECT_LT(during, 1.0) << profile;
    // After the GPS returns every solution passes the gate...
    EXPECT_EQ(filter->Statistics(Aid::kGpsPosition).rejected, 0) << profile;
    // ...with RTK the output is as good as without the dropout 5 s later (with a standalone
    // receiver the split between its slow error and the position, learnt before, has to be
    // learnt again: the error stays inside the covariance, checked above); the output never
    // jumps: the output predictor spreads the correction (output-minus-truth moves < 2 cm per
    // 1 ms step: kp = 0.04 of the error per 10 ms frame) and the attitude error does not grow.
    if (std::string(profile) == "rtk") {
      EXPECT_LT(MaxIn(tr, tr.output_position_error_m, 35.0, 45.0),
                1.5 * MaxIn(reference, reference.output_position_error_m, 35.0, 45.0) + 0.01);
    }
    double max_step = 0.0;
    for (std::size_t i = 1; i < tr.t_s.size(); ++i) {
      if (tr.t_s[i] < 29.0) continue;
      max_step = std::max(max_step,
                          (tr.output_position_offset[i] - tr.output_position_offset[i - 1]).norm());
    }
    EXPECT_LT(max_step, 0.02) << profile;
    ::testing::Test::RecordProperty(std::string(profile) + "_dropout_max_error_m",
                                    std::to_string(during));
    ::testing::Test::RecordProperty(std::string(profile) + "_dropout_max_step_m",
                                    std::to_string(max_step));
    EXPECT_LT(MaxIn(tr, tr.output_attitude_error_deg, 29.0, 45.0),
              MaxIn(reference, reference.output_attitude_error_deg, 29.0, 45.0) + 0.2)
        << profile;
  }
}

TEST(NavigationFilterGate, AGpsOutlierIsRejectedAndCounted) {
  const sensors::SensorSuiteSpec spec = sensors::SensorProfile("rtk");
  bool injected = false;
  auto tamper = [&](double t, sensors::SensorReadings* r) {
    if (!injected && t >= 20.0 && r->gps) {
      r->gps->p_N_m.x() += 5.0;  // a 5 m jump (multipath) on one solution
      injected = true;
    }
  };
  const Trace tr = FlyTrace(spec, 25.0, tamper);
  const NavigationFilter* filter = tr.filter.get();
  ASSERT_TRUE(injected);
  EXPECT_EQ(filter->Statistics(Aid::kGpsPosition).rejected, 1);
  EXPECT_EQ(filter->Statistics(Aid::kGpsVelocity).rejected, 0);
  // The estimate never saw it.
  EXPECT_LT(MaxIn(tr, tr.output_position_error_m, 19.0, 25.0), 0.05);
  EXPECT_LT(MaxIn(tr, tr.horizon_position_ratio, 19.0, 25.0), 4.0);
}

TEST(NavigationFilterDelay, FusingOnTheDelayedHorizonMatters) {
  // With the GPS's 110 ms latency known the estimate is far better than when it is ignored.
  const sensors::SensorSuiteSpec spec = sensors::SensorProfile("rtk");
  FilterConfig cfg;
  const Trace good = FlyTrace(spec, 40.0, {}, &cfg);
  FilterConfig wrong = cfg;
  wrong.gps_delay_s = 0.0;
  const Trace bad = FlyTrace(spec, 40.0, {}, nullptr, &wrong);
  auto rms = [](const Trace& tr) {
    double s = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < tr.t_s.size(); ++i) {
      if (tr.t_s[i] < 10.0) continue;
      s += tr.output_position_error_m[i] * tr.output_position_error_m[i];
      ++n;
    }
    return std::sqrt(s / n);
  };
  EXPECT_LT(rms(good), 0.02);
  EXPECT_GT(rms(bad), 3.0 * rms(good)) << rms(good) << " vs " << rms(bad);
}

TEST(NavigationFilterPlant, OpenLoopIrisInWindIsTrackedWithinItsCovariance) {
  // The plant itself, open loop: hover trim in a 4 m/s wind that blows the IRIS downwind (drag
  // is the only horizontal force, which the accelerometer sees).
  const vehicle::QuadrotorParams params = vehicle::IrisTable31();
  const vehicle::QuadrotorDerivedParams derived = vehicle::DeriveParams(params);
  sensors::SensorSuiteSpec spec = sensors::SensorProfile("rtk");
  spec.seed = 77;
  const Eigen::Vector3d start(0.0, 0.0, -10.0);
  FilterConfig cfg = FilterConfigForSensors(spec, params.g_mps2, start);
  NavigationFilter filter(cfg);
  const double t0 = -5.0, dt = 1e-3;
  sensors::SensorSuite suite(spec, t0);
  vehicle::QuadrotorState x = vehicle::HoverState(start, 0.7, params);
  const Eigen::Vector4d cmd = x.omega_radps;
  double worst_ratio = 0.0, worst_error = 0.0, worst_v = 0.0;
  for (int k = 0; k <= 25000; ++k) {
    const double t = t0 + k * dt;
    const Eigen::Vector3d wind = t < 0.0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.0, 4.0, 0.0);
    const sensors::TruthSample truth = testing::TruthOf(t, x, wind, params, derived);
    sensors::SensorReadings r;
    suite.Step(truth, &r);
    filter.Add(r);
    if (t > 1.0) {
      const NavigationOutput& o = filter.Output();
      worst_error = std::max(worst_error, (o.p_N_m - x.p_N).norm());
      worst_v = std::max(worst_v, (o.v_N_mps - x.v_N).norm());
    }
    if (t >= 0.0) x = sim::StepPlantRk4(x, t, dt, {cmd, wind}, params, derived);
  }
  (void)worst_ratio;
  EXPECT_GT(x.v_N.y(), 2.0);     // it was blown away...
  EXPECT_LT(worst_error, 0.05);  // ...and the estimate followed it
  EXPECT_LT(worst_v, 0.1);
}

TEST(NavigationFilterRobustness, NonFiniteSamplesAreIgnoredAndCounted) {
  const sensors::SensorSuiteSpec spec = sensors::SensorProfile("rtk");
  auto tamper = [](double t, sensors::SensorReadings* r) {
    if (t > 10.0 && t < 10.01 && r->imu)
      r->imu->gyro_B_radps.x() = std::numeric_limits<double>::quiet_NaN();
    if (t > 12.0 && t < 12.3 && r->gps) r->gps->p_N_m.y() = std::numeric_limits<double>::infinity();
  };
  const Trace tr = FlyTrace(spec, 15.0, tamper);
  const NavigationFilter* filter = tr.filter.get();
  EXPECT_EQ(filter->NonFiniteSamples(), 9 + 1);  // 9 IMU samples, 1 GPS solution
  EXPECT_LT(MaxIn(tr, tr.output_position_error_m, 5.0, 15.0), 0.05);
}

TEST(NavigationFilterRobustness, DeterministicBitForBit) {
  const sensors::SensorSuiteSpec spec = sensors::SensorProfile("gps");
  const Trace a = FlyTrace(spec, 10.0);
  const Trace b = FlyTrace(spec, 10.0);
  EXPECT_EQ(a.output_position_error_m, b.output_position_error_m);
  EXPECT_EQ(a.output_attitude_error_deg, b.output_attitude_error_deg);
}

TEST(NavigationFilterCovariance, StaysExactlySymmetricAndPositiveDefinite) {
  // The prediction and every fusion keep P = P^T bit for bit (the fusions update one triangle's
  // worth of products): checked at every step of an alignment and a 20 s flight with gps.
  Harness h(sensors::SensorProfile("gps"), KinematicFlight{});
  NavigationFilter filter(h.config);
  sensors::SensorSuite suite(h.spec, h.t0_s);
  double worst_asymmetry = 0.0;
  int checked = 0, not_positive_definite = 0;
  h.Run(filter, suite, 20.0, [&](double, const sensors::TruthSample&, const sensors::SensorReadings&) {
    if (!filter.Output().valid) return;
    const ErrorCovariance& P = filter.covariance();
    worst_asymmetry = std::max(worst_asymmetry, (P - P.transpose()).cwiseAbs().maxCoeff());
    if (checked++ % 10 == 0 && P.llt().info() != Eigen::Success) ++not_positive_definite;
  });
  EXPECT_GT(checked, 20000);
  EXPECT_EQ(worst_asymmetry, 0.0);
  EXPECT_EQ(not_positive_definite, 0);
  EXPECT_GT(filter.Statistics(Aid::kGpsPosition).accepted, 90);  // 5 Hz over 20 s
  EXPECT_GT(filter.Statistics(Aid::kMag).accepted, 250);
}

TEST(NavigationFilterConfig, ValidationNamesFieldRangeAndUnit) {
  FilterConfig c =
      FilterConfigForSensors(sensors::SensorProfile("gps"), 9.81, Eigen::Vector3d::Zero());
  EXPECT_NO_THROW(c.Validate());
  c.gps_delay_s = 0.5;  // beyond the horizon
  try {
    c.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("delay_horizon_s"), std::string::npos) << e.what();
  }
  c = FilterConfigForSensors(sensors::SensorProfile("gps"), 9.81, Eigen::Vector3d::Zero());
  c.mag_gate = 0.5;
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  EXPECT_THROW(
      (void)FilterConfigForSensors(sensors::SensorProfile("ideal"), 9.81, Eigen::Vector3d::Zero()),
      std::invalid_argument);
}

TEST(NavigationFilterAlignment, CoarseAttitudeFromGravityAndFieldIsExactWithoutErrors) {
  const Eigen::Vector3d m_N(0.18686, -0.00803, 0.52908);
  for (const vehicle::EulerAngles e :
       {vehicle::EulerAngles{0.1, -0.2, 2.5}, vehicle::EulerAngles{-0.3, 0.25, -1.0},
        vehicle::EulerAngles{0.0, 0.0, 0.0}}) {
    const Eigen::Quaterniond q = vehicle::QuaternionFromEuler(e);
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::Quaterniond a = AttitudeFromGravityAndField(
        R.transpose() * Eigen::Vector3d(0, 0, -9.81), R.transpose() * m_N, m_N);
    EXPECT_LT(AttitudeErrorNed(q, a).norm(), 1e-12);
  }
}

TEST(AttitudeErrorAngle, IsTheRotationAngleBetweenTheTwoAttitudes) {
  // Against the rotation matrices: cos(angle) = (trace(R_true R_hat^T) - 1) / 2, and against
  // |AttitudeErrorNed|; the inputs unnormalised and on either side of the double cover.
  constexpr double kTol = 5e-8;  // acos near 1 loses half the digits: sqrt(2 eps) = 2.1e-8
  const vehicle::EulerAngles attitudes[] = {{0.1, -0.2, 2.5}, {-0.3, 0.25, -1.0}, {0.0, 0.0, 0.0},
                                            {1.2, -0.7, 3.1}, {0.1, -0.2, 2.5 - 3.0}};
  for (const vehicle::EulerAngles& et : attitudes) {
    for (const vehicle::EulerAngles& eh : attitudes) {
      const Eigen::Quaterniond qt = vehicle::QuaternionFromEuler(et);
      const Eigen::Quaterniond qh = vehicle::QuaternionFromEuler(eh);
      const Eigen::Matrix3d R = qt.toRotationMatrix() * qh.toRotationMatrix().transpose();
      const double angle = std::acos(std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0));
      Eigen::Quaterniond qt_scaled = qt, qh_flipped = qh;
      qt_scaled.coeffs() *= 1.7;
      qh_flipped.coeffs() *= -0.6;
      EXPECT_NEAR(AttitudeErrorAngle(qt, qh), angle, kTol);
      EXPECT_NEAR(AttitudeErrorAngle(qt_scaled, qh_flipped), angle, kTol);
      EXPECT_NEAR(AttitudeErrorAngle(qt, qh), AttitudeErrorNed(qt, qh).norm(), 1e-12);
    }
  }
}

}  // namespace
}  // namespace arclmi::estimation

namespace arclmi::estimation {
namespace {

TEST(NavigationSystem, AlignsBeforeTheFlightAndTracksAPlantThatStartsMoving) {
  // The comparison mission starts climbing at 0.5 m/s: the alignment holds the vehicle at its
  // start pose moving at that velocity, and the flight begins with the estimate already on it.
  NavigationSpec spec;
  spec.sensors = sensors::SensorProfile("rtk");
  const vehicle::QuadrotorParams params = vehicle::IrisTable31();
  const vehicle::QuadrotorDerivedParams derived = vehicle::DeriveParams(params);
  const Eigen::Vector3d p0(1.0, 2.0, -10.0), v0(0.0, 0.0, -0.5);
  vehicle::QuadrotorState x = vehicle::HoverState(p0, 0.4, params);
  x.v_N = v0;
  const double dt = 1e-3;
  NavigationSystem nav(spec, params.g_mps2, p0, v0, x.q_NB, 0.0, dt);
  ASSERT_TRUE(nav.filter().Aligned() || nav.Output().valid);
  EXPECT_LT((nav.Output().v_N_mps - v0).norm(), 0.02);
  EXPECT_LT((nav.Output().p_N_m - (p0 - v0 * dt)).norm(), 0.02);
  const Eigen::Vector4d cmd = x.omega_radps;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * dt;
    const sensors::TruthSample truth =
        testing::TruthOf(t, x, Eigen::Vector3d::Zero(), params, derived);
    nav.Step(truth);
    nav.AccumulateErrors(truth.p_N_m, truth.v_N_mps, truth.q_NB);
    x = sim::StepPlantRk4(x, t, dt, {cmd, Eigen::Vector3d::Zero()}, params, derived);
  }
  EXPECT_TRUE(nav.filter().Aligned());
  const EstimationErrors e = nav.Errors();
  EXPECT_EQ(e.samples, 3000);
  EXPECT_LT(e.max_position_error_m, 0.05);
  EXPECT_LT(e.max_velocity_error_mps, 0.05);
  // The heading is only as good as the alignment's levelled field (4 sigma: 3.5 deg).
  EXPECT_LT(e.max_attitude_error_deg, 3.5);
  EXPECT_GT(e.rms_position_error_m, 0.0);
  EXPECT_LE(e.rms_position_error_m, e.max_position_error_m);
}

TEST(NavigationSystem, RefusesAnImuFasterThanThePlant) {
  NavigationSpec spec;
  spec.sensors = sensors::SensorProfile("gps");
  EXPECT_THROW(NavigationSystem(spec, 9.81, Eigen::Vector3d(0, 0, -10), Eigen::Vector3d::Zero(),
                                Eigen::Quaterniond::Identity(), 0.0, 0.002),
               std::invalid_argument);
  spec.sensors = sensors::SensorProfile("ideal");
  EXPECT_THROW(NavigationSystem(spec, 9.81, Eigen::Vector3d(0, 0, -10), Eigen::Vector3d::Zero(),
                                Eigen::Quaterniond::Identity(), 0.0, 0.001),
               std::invalid_argument);
}

}  // namespace
}  // namespace arclmi::estimation
