// Sensors and the navigation filter in the loop (thesis Figure 3.4): the `sensors:` section of a
// mission file, the ideal profile as the default, the thesis claims held with RTK against the
// truth, every shipped mission and every registered controller flown with rtk and gps, a 10 s
// GPS dropout in the middle of the package delivery.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../src/report/report_columns.hpp"
#include "../support/mission_text.hpp"
#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/runner/mission_runs.hpp"
#include "arclmi/sensors/sensor_specs.hpp"

namespace arclmi::scenario {
namespace {

FlightConfig WithSensors(FlightConfig c, const std::string& profile, unsigned long long seed = 1) {
  c.navigation.sensors = sensors::SensorProfile(profile);
  c.navigation.sensors.seed = seed;
  return c;
}

const auto& ErrorOf = arclmi::testing::MissionTextError;

config::MissionFile Read(const std::string& text) {
  return config::ReadMissionFile(config::YamlView::LoadString(text, "m.yaml"));
}

constexpr const char* kMinimal = "waypoints:\n  - {n_m: 1, e_m: 0, h_m: 10}\n";

TEST(SensorsSection, IdealIsTheDefaultAndMeasuresTheTruth) {
  const config::MissionFile m = Read(kMinimal);
  EXPECT_TRUE(m.flights[0].navigation.Ideal());
  EXPECT_TRUE(Read(std::string(kMinimal) + "sensors: {profile: ideal}\n").flights[0]
                  .navigation.Ideal());
  // The ideal flight hands the controller the plant's state: the log has no estimate columns
  // and summary.json no estimation errors.
  FlightConfig c = PackageDeliveryConfig();
  c.duration_s = 1.0;
  const FlightResult f = FlyMission(c);
  EXPECT_EQ(f.log.columns(), FlightLogColumns());
  const nlohmann::json j = SummaryJson(f);
  EXPECT_EQ(j.at("sensors"), "ideal");
  EXPECT_FALSE(j.contains("max_position_estimate_error_m"));
}

TEST(SensorsSection, ProfileAndOverridesAreRead) {
  const config::MissionFile m = Read(std::string(kMinimal) +
                                     "sensors:\n"
                                     "  profile: gps\n"
                                     "  seed: 7\n"
                                     "  gps: {latency_s: 0.2, outages_s: [[20, 30]]}\n"
                                     "  imu: {gyro: {turn_on_bias_radps: 0.01}}\n"
                                     "  estimator: {gps_delay_s: 0.2, mag_gate_sd: 4}\n");
  const estimation::NavigationSpec& n = m.flights[0].navigation;
  EXPECT_EQ(n.sensors.profile, "gps");
  EXPECT_EQ(n.sensors.seed, 7u);
  EXPECT_EQ(n.sensors.gps.latency_s, 0.2);
  ASSERT_EQ(n.sensors.gps.outages_s.size(), 1u);
  EXPECT_EQ(n.sensors.gps.outages_s[0].first, 20.0);
  EXPECT_EQ(n.sensors.gps.outages_s[0].second, 30.0);
  EXPECT_EQ(n.sensors.imu.gyro.turn_on_bias_sigma, Eigen::Vector3d::Constant(0.01));
  ASSERT_TRUE(n.estimator.gps_delay_s.has_value());
  EXPECT_EQ(*n.estimator.gps_delay_s, 0.2);
  EXPECT_EQ(n.estimator.mag_gate, 4.0);
  // The rest is the profile's (the u-blox LEA-6H's position noise).
  EXPECT_EQ(n.sensors.gps.horizontal_white_m, sensors::UbloxLea6h().horizontal_white_m);
}

TEST(SensorsSection, BadValuesAreLocatedAndPrecise) {
  struct Case {
    std::string text, expect_a, expect_b;
  };
  const std::string base = kMinimal;
  const Case cases[] = {
      {base + "sensors: {profile: rkt}\n", "m.yaml:3:", "rtk"},
      {base + "sensors: {profile: rtk, gsp: {}}\n", "sensors", "gps"},
      {base + "sensors: {profile: ideal, seed: 3}\n", "sensors.seed", "profile ideal"},
      {base + "sensors: {profile: gps, gps: {latency_s: 2}}\n", "sensors.gps.latency_s", "[s]"},
      {base + "sensors: {profile: gps, gps: {rate_hz: -5}}\n", "sensors.gps.rate_hz", "[Hz]"},
      {base + "sensors: {profile: gps, gps: {outages_s: [[30, 20]]}}\n", "sensors.gps.outages_s",
       "end after"},
      {base + "sensors: {profile: rtk, imu: {gyro: {noise_density: 1}}}\n", "sensors.imu.gyro",
       "noise_density_radps_per_rthz"},
      {base + "sensors: {profile: rtk, estimator: {mag_gate_sd: 0.5}}\n",
       "sensors.estimator.mag_gate_sd", "[SD]"},
      // A combination only the filter's validation sees, located at the section.
      {base + "sensors: {profile: rtk, estimator: {alignment_s: 0.5, coarse_alignment_s: 1}}\n",
       "m.yaml:3:", "alignment_s"},
      // The IMU faster than the plant.
      {base + "simulation: {plant_dt_s: 0.002, controller_rate_hz: 500}\n"
              "sensors: {profile: rtk, imu: {rate_hz: 1000}}\n",
       "sensors.imu.rate_hz", "[Hz]"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(c.text);
    EXPECT_NE(e.find(c.expect_a), std::string::npos) << c.text << "\n -> " << e;
    EXPECT_NE(e.find(c.expect_b), std::string::npos) << c.text << "\n -> " << e;
  }
}

// With RTK the thesis's claims hold against the truth (delivery <= 0.1 m, inspection <= 0.2 m),
// and summary.json carries the estimation errors (centimetres with RTK).
TEST(SensorsInTheLoop, RtkKeepsThePackageDeliveryClaim) {
  for (const unsigned long long seed : {1ULL, 2ULL, 3ULL}) {
    const FlightResult f = FlyMission(WithSensors(PackageDeliveryConfig(), "rtk", seed));
    ASSERT_TRUE(f.metrics.completed) << seed << ": " << f.metrics.reason;
    EXPECT_LE(f.metrics.max_position_error_m, 0.1) << seed;
    ASSERT_TRUE(f.metrics.estimation_errors.has_value());
    EXPECT_GT(f.metrics.estimation_errors->max_position_error_m, 0.0);
    EXPECT_LT(f.metrics.estimation_errors->max_position_error_m, 0.05) << seed;
    EXPECT_LT(f.metrics.estimation_errors->max_attitude_error_deg, 3.0) << seed;
    const nlohmann::json j = SummaryJson(f);
    EXPECT_EQ(j.at("sensors"), "rtk");
    EXPECT_EQ(j.at("max_position_estimate_error_m"),
              f.metrics.estimation_errors->max_position_error_m);
    for (const char* key : {"rms_position_estimate_error_m", "max_attitude_estimate_error_deg",
                            "rms_attitude_estimate_error_deg", "gps_rejected"}) {
      EXPECT_TRUE(j.contains(key)) << key;
    }
    // The log shows the estimate beside the truth.
    const auto& err = f.log.Column("position_estimate_error_m");
    EXPECT_GT(*std::max_element(err.begin(), err.end()), 0.0);
    EXPECT_FALSE(f.log.Column("n_3sigma_m").empty());
  }
}

// The log holds the true attitude (phi_rad, theta_rad, psi_rad, as without sensors) and beside it
// the estimate the controller flew on (phi_est_rad, ...): the rotation between the two is the
// logged attitude estimate error, row for row, and the report draws the estimate in the truth's
// attitude panels.
TEST(SensorsInTheLoop, TheLogShowsTheTrueAttitudeBesideTheEstimate) {
  FlightConfig c = WithSensors(PackageDeliveryConfig(), "gps", 3);
  c.duration_s = 25.0;  // through the release at 20 s
  const FlightResult f = FlyMission(c);
  const auto rotation = [](double phi, double theta, double psi) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()));
  };
  const auto phi = f.log.Column("phi_rad"), theta = f.log.Column("theta_rad"),
             psi = f.log.Column("psi_rad");
  const auto phi_est = f.log.Column("phi_est_rad"), theta_est = f.log.Column("theta_est_rad"),
             psi_est = f.log.Column("psi_est_rad");
  const auto error_deg = f.log.Column("attitude_estimate_error_deg");
  ASSERT_GT(phi.size(), 2000u);
  double largest_deg = 0.0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    const Eigen::Matrix3d r_true = rotation(phi[i], theta[i], psi[i]);
    const Eigen::Matrix3d r_est = rotation(phi_est[i], theta_est[i], psi_est[i]);
    const double angle_deg = Eigen::AngleAxisd(r_true * r_est.transpose()).angle() * 180.0 / std::numbers::pi;
    ASSERT_NEAR(angle_deg, error_deg[i], 1e-5) << "row " << i;
    largest_deg = std::max(largest_deg, angle_deg);
  }
  EXPECT_GT(largest_deg, 0.1);  // the two differ: the estimate is not the truth
  // The truth matches the true-state measurement's convention: an ideal flight logs the same
  // attitude columns, and no estimate.
  FlightConfig ideal = PackageDeliveryConfig();
  ideal.duration_s = 1.0;
  const FlightResult fi = FlyMission(ideal);
  EXPECT_EQ(fi.log.columns(), FlightLogColumns());
  // The report's attitude panels hold truth, command and estimate together.
  const report::internal::ClassifiedLog classified = report::internal::ClassifyColumns(f.log);
  const auto& panels = classified.sections.at(report::internal::Kind::kAttitude);
  for (const std::string axis : {"phi", "theta", "psi"}) {
    bool together = false;
    for (const report::internal::Panel& p : panels) {
      std::vector<std::string> labels;
      for (const report::internal::Trace& t : p.traces) labels.push_back(t.label);
      const auto has = [&](const std::string& l) {
        return std::find(labels.begin(), labels.end(), l) != labels.end();
      };
      together = together ||
                 (has(axis + "_rad") && has(axis + "_est_rad") && has(axis + "_cmd_rad"));
    }
    EXPECT_TRUE(together) << axis;
  }
}

TEST(SensorsInTheLoop, RtkKeepsTheBuildingInspectionClaim) {
  for (const std::uint64_t dryden_seed : {7ULL, 42ULL}) {
    const FlightResult f =
        FlyMission(WithSensors(BuildingInspectionConfig(dryden_seed), "rtk", dryden_seed));
    ASSERT_TRUE(f.metrics.completed) << dryden_seed << ": " << f.metrics.reason;
    EXPECT_LE(f.metrics.max_position_error_m, 0.2) << dryden_seed;
  }
}

// Every shipped mission with every registered controller flies with both sensor profiles
// without a crash (measured: every flight runs to its end; se3-i, the worst, tilts to 60.5 deg
// on the delivery with rtk since the desaturating allocation, 52 deg before it; 13 deg with the
// truth: the sensors' one plant step of latency tips its post-release attitude oscillation,
// docs/estimation.md "se3-i's tilt with sensors").
TEST(SensorsInTheLoop, EveryMissionAndControllerFliesWithRtkAndGps) {
  for (const controllers::ControllerEntry& e : controllers::Registry()) {
    std::vector<FlightConfig> missions = {PackageDeliveryConfig(), BuildingInspectionConfig(),
                                          ControllerComparisonConfig(e.name)};
    for (FlightConfig& c : missions) {
      c.controller = e.name;
      for (const char* profile : {"rtk", "gps"}) {
        const FlightResult f = FlyMission(WithSensors(c, profile));
        EXPECT_EQ(f.metrics.status, FlightStatus::kOk)
            << e.name << " " << c.name << " " << profile << ": " << f.metrics.reason;
        EXPECT_LT(f.metrics.max_tilt_deg, 70.0) << e.name << " " << c.name << " " << profile;
      }
    }
  }
}

// A 10 s GPS dropout in the middle of the package delivery (its release at 20 s in the middle):
// the position estimate drifts as the IMU allows, no controller crashes, and when the fixes
// return the filter takes them without a jump that flips the vehicle.
TEST(SensorsInTheLoop, TenSecondGpsDropoutMidDeliveryCrashesNoController) {
  for (const controllers::ControllerEntry& e : controllers::Registry()) {
    FlightConfig c = WithSensors(PackageDeliveryConfig(), "gps");
    c.controller = e.name;
    c.navigation.sensors.gps.outages_s = {{15.0, 25.0}};
    const FlightResult f = FlyMission(c);
    EXPECT_EQ(f.metrics.status, FlightStatus::kOk) << e.name << ": " << f.metrics.reason;
    // The ARC-LMI cascade and its two switches also complete the delivery (se3 measured: no
    // crash, but no waypoint reached with gps).
    if (e.name == "arc-lmi" || e.name == "direct-adaptive" || e.name == "drc") {
      EXPECT_TRUE(f.metrics.completed) << e.name << ": " << f.metrics.reason;
      EXPECT_LT(f.metrics.max_tilt_deg, 30.0) << e.name;
    }
    EXPECT_LT(f.metrics.max_tilt_deg, 70.0) << e.name;  // se3-i measured 61.5 deg
    // The estimate drifts in the dropout and comes back after it.
    const auto& t = f.log.Column("t_s");
    const auto& err = f.log.Column("position_estimate_error_m");
    double before = 0.0, during = 0.0, late = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] >= 10.0 && t[k] < 15.0) before = std::max(before, err[k]);
      if (t[k] >= 15.0 && t[k] < 25.5) during = std::max(during, err[k]);
      if (t[k] >= 45.0) late = std::max(late, err[k]);
    }
    EXPECT_GT(during, before) << e.name;
    EXPECT_LT(late, during + 1.0) << e.name;
  }
}

}  // namespace
}  // namespace arclmi::scenario
