// The allowed values of the `sensors:` section (docs/sensors.md and docs/estimation.md "Allowed
// values"): every bounded key refused below its minimum, above its maximum and as a non-number,
// with the key, the value, the range and the unit, located file:line:column; the cross-key rules
// (a rate faster than the plant, a prediction frame without an IMU sample, a coarse alignment
// shorter than a barometer or magnetometer period, a barometer range that excludes the home
// pressure, a magnetometer range below the field) refused the same way; and the same bounds
// enforced on a spec built in code (SensorSuiteSpec::Validate, FilterConfigForFlight).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../fuzz/mission_file_oracle.hpp"
#include "../support/mission_text.hpp"
#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/estimation/navigation_system.hpp"
#include "arclmi/sensors/sensor_specs.hpp"

namespace arclmi::scenario {
namespace {

const auto& ErrorOf = arclmi::testing::MissionTextError;

constexpr const char* kMinimal = "waypoints:\n  - {n_m: 1, e_m: 0, h_m: 10}\n";

// `sensors: {profile: gps, a: {b: {c: value}}}` for the key "a.b.c" (value as YAML text).
std::string WithKey(const std::string& key, const std::string& value) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  std::string inner = value;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) inner = "{" + *it + ": " + inner + "}";
  // The outer braces of the section are the profile's.
  return std::string(kMinimal) + "sensors: {profile: gps, " + inner.substr(1) + "\n";
}

// A key's value as YAML: vectors and intervals take it in every component.
std::string AsYaml(const std::string& key, const std::string& v) {
  if (key == "mag.field_ned_gauss") return "[" + v + ", " + v + ", " + v + "]";
  if (key == "gps.outages_s") return "[[" + v + ", 1e8]]";
  return v;
}

// As YAML text (every digit) and as the messages print a range (6 significant digits).
std::string Number(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}
std::string Printed(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

struct BoundedKey {
  std::string key;
  sensors::SpecLimit limit;
};

std::vector<BoundedKey> AllBoundedKeys() {
  std::vector<BoundedKey> out;
  for (const std::string& k : sensors::BoundedKeys()) out.push_back({k, sensors::LimitOf(k)});
  for (const sensors::SpecValue& v : estimation::BoundedValues(estimation::EstimatorOptions{}))
    out.push_back({v.key, v.limit});
  out.push_back({"estimator.gps_delay_s", estimation::EstimatorLimitOf("estimator.gps_delay_s")});
  return out;
}

void ExpectLocatedRangeError(const std::string& text, const std::string& key,
                             const sensors::SpecLimit& l) {
  const std::string e = ErrorOf(text);
  SCOPED_TRACE(text + " -> " + e);
  // file:line:column, the key, the range and the unit.
  EXPECT_EQ(e.rfind("m.yaml:3:", 0), 0u);
  EXPECT_NE(e.find("sensors." + key), std::string::npos);
  EXPECT_NE(e.find(Printed(l.min) + " <= value <= " + Printed(l.max)), std::string::npos);
  EXPECT_NE(e.find("[" + std::string(l.unit) + "]"), std::string::npos);
}

TEST(SensorsBounds, EveryKeyHasAPhysicalRangeAndThePartsLieInside) {
  const std::vector<BoundedKey> keys = AllBoundedKeys();
  EXPECT_EQ(keys.size(), sensors::BoundedKeys().size() + 10u);
  for (const BoundedKey& k : keys) {
    EXPECT_TRUE(std::isfinite(k.limit.min) && std::isfinite(k.limit.max)) << k.key;
    EXPECT_LT(k.limit.min, k.limit.max) << k.key;
    EXPECT_FALSE(std::string(k.limit.unit).empty()) << k.key;
  }
  // The profiles' own parts are inside every range, and their Validate accepts them.
  for (const char* profile : {"rtk", "gps"}) {
    const sensors::SensorSuiteSpec s = sensors::SensorProfile(profile);
    for (const sensors::SpecValue& v : sensors::BoundedValues(s))
      EXPECT_TRUE(v.limit.Contains(v.value)) << profile << " " << v.key << " = " << v.value;
    EXPECT_NO_THROW(s.Validate()) << profile;
  }
}

TEST(SensorsBounds, EveryKeyRefusesBelowAboveAndNonNumbersWithItsRangeAndUnit) {
  for (const BoundedKey& k : AllBoundedKeys()) {
    const double below = k.limit.min - std::max(0.5 * std::abs(k.limit.min), 1e-3);
    const double above = k.limit.max + std::max(0.5 * std::abs(k.limit.max), 1e-3);
    for (const double bad : {below, above}) {
      // The outages' end is far above the range: check the start only below it.
      if (k.key == "gps.outages_s" && bad == above) continue;
      ExpectLocatedRangeError(WithKey(k.key, AsYaml(k.key, Number(bad))), k.key, k.limit);
    }
    const std::string e = ErrorOf(WithKey(k.key, AsYaml(k.key, ".nan")));
    EXPECT_EQ(e.rfind("m.yaml:3:", 0), 0u) << k.key << " -> " << e;
    EXPECT_NE(e.find("expected a number"), std::string::npos) << k.key << " -> " << e;
  }
}

TEST(SensorsBounds, TheIssuesGpsRateIsRefused) {
  const std::string e = ErrorOf(WithKey("gps.rate_hz", "1e-9"));
  EXPECT_NE(e.find("m.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("sensors.gps.rate_hz: value 1e-9 is out of range; allowed: 1 <= value <= 50 "
                   "[Hz]"),
            std::string::npos)
      << e;
  EXPECT_EQ(ErrorOf(WithKey("gps.rate_hz", "1")), "");
  EXPECT_EQ(ErrorOf(WithKey("gps.rate_hz", "50")), "");
}

TEST(SensorsBounds, CrossKeyRulesAreRefusedWithBothValues) {
  struct Case {
    std::string text, expect_a, expect_b;
  };
  const std::string base = kMinimal;
  const Case cases[] = {
      // Faster than the plant (1 kHz by default): each sensor, located at its rate.
      {base + "simulation: {plant_dt_s: 0.01, controller_rate_hz: 100}\n"
              "sensors: {profile: rtk, imu: {rate_hz: 100}, baro: {rate_hz: 150}}\n",
       "m.yaml:4:62: sensors.baro.rate_hz: value 150: allowed <= 1 / plant_dt_s = 100 [Hz]",
       "(one sample per plant step at most)"},
      {base + "simulation: {plant_dt_s: 0.01, controller_rate_hz: 100}\n"
              "sensors: {profile: rtk, imu: {rate_hz: 100}, mag: {rate_hz: 150}}\n",
       "sensors.mag.rate_hz", "[Hz]"},
      // The profile's 1 kHz IMU under a 100 Hz plant, located at the section.
      {base + "simulation: {plant_dt_s: 0.01, controller_rate_hz: 100}\nsensors: {profile: rtk}\n",
       "m.yaml:4:10: sensors: imu.rate_hz = 1000: allowed", "<= 1 / plant_dt_s"},
      // A prediction frame shorter than the IMU period.
      {base + "sensors: {profile: rtk, imu: {rate_hz: 200, bias_update_period_s: 0.01}, "
              "estimator: {predict_period_s: 0.002}}\n",
       "sensors.estimator.predict_period_s: value 0.002: allowed", ">= one IMU period"},
      // A coarse alignment shorter than the barometer's period.
      {base + "sensors: {profile: rtk, baro: {rate_hz: 2}, estimator: {coarse_alignment_s: 0.2}}\n",
       "sensors.estimator.coarse_alignment_s: value 0.2: allowed", "magnetometer's periods"},
      {base + "sensors: {profile: rtk, estimator: {alignment_s: 0.5, coarse_alignment_s: 1}}\n",
       "m.yaml:3:", "alignment_s"},
      // The barometer's range excludes the home pressure (ISA at 5000 m: 54 kPa).
      {base + "sensors: {profile: rtk, baro: {home_altitude_msl_m: 5000, range_min_pa: 60000}}\n",
       "sensors.baro.home_altitude_msl_m: value 5000: allowed",
       "within [range_min_pa, range_max_pa]"},
      {base + "sensors: {profile: rtk, baro: {range_min_pa: 90000, range_max_pa: 80000}}\n",
       "sensors.baro.range_max_pa: value 80000: allowed", "> range_min_pa"},
      // The magnetometer saturates on the field itself.
      {base + "sensors: {profile: rtk, mag: {range_gauss: 0.5, field_ned_gauss: [0.2, 0, 0.6]}}\n",
       "sensors.mag.range_gauss: value 0.5: allowed", "> every component of field_ned_gauss"},
      {base + "sensors: {profile: rtk, imu: {bias_update_period_s: 0.0015}}\n",
       "sensors.imu.bias_update_period_s: value 0.0015: allowed", "whole number of IMU periods"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(c.text);
    EXPECT_NE(e.find(c.expect_a), std::string::npos) << c.text << "\n -> " << e;
    EXPECT_NE(e.find(c.expect_b), std::string::npos) << c.text << "\n -> " << e;
    // The key is named once: at its location, or after the section's.
    const std::size_t first = e.find("sensors");
    EXPECT_EQ(e.find("sensors", first + 1), std::string::npos) << e;
  }
}

TEST(SensorsBounds, ASpecBuiltInCodeIsHeldToTheSameRanges) {
  sensors::SensorSuiteSpec s = sensors::SensorProfile("gps");
  s.gps.rate_hz = 1e-9;
  try {
    s.Validate();
    ADD_FAILURE() << "accepted gps.rate_hz = 1e-9";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensors.gps.rate_hz = 1e-09: allowed [1, 50] [Hz]"),
              std::string::npos)
        << e.what();
  }
  s = sensors::SensorProfile("gps");
  s.imu.accel.turn_on_bias_sigma(2) = 3.0;
  EXPECT_THROW(s.Validate(), std::invalid_argument);
  s = sensors::SensorProfile("gps");
  s.gps.outages_s = {{10.0, std::numeric_limits<double>::infinity()}};
  EXPECT_THROW(s.Validate(), std::invalid_argument);

  estimation::NavigationSpec n;
  n.sensors = sensors::SensorProfile("rtk");
  n.estimator.alignment_s = 3600.0;
  try {
    (void)estimation::FilterConfigForFlight(n, 9.81, Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero());
    ADD_FAILURE() << "accepted estimator.alignment_s = 3600";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensors.estimator.alignment_s = 3600: allowed [0.5, 60]"),
              std::string::npos)
        << e.what();
  }
}

// Every bounded key is documented with its range: a row of docs/sensors.md or docs/estimation.md
// "Allowed values" names it and reads "min - max".
TEST(SensorsBounds, EveryRangeIsDocumented) {
  const auto read = [](const char* doc) {
    std::ifstream in(std::string(ARCLMI_SOURCE_DIR) + "/docs/" + doc);
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("| `", 0) == 0) rows.push_back(line);
    }
    return rows;
  };
  const std::vector<std::string> sensors_rows = read("sensors.md");
  const std::vector<std::string> estimator_rows = read("estimation.md");
  const auto doc_number = [](double v) {
    std::ostringstream o;
    if (v == std::floor(v)) {
      o << std::fixed;
      o.precision(0);
    }
    o << v;
    return o.str();
  };
  for (const BoundedKey& k : AllBoundedKeys()) {
    const bool estimator = k.key.rfind("estimator.", 0) == 0;
    const std::string leaf = estimator ? k.key.substr(10) : k.key;
    const std::string range = doc_number(k.limit.min) + " - " + doc_number(k.limit.max);
    bool found = false;
    for (const std::string& row : estimator ? estimator_rows : sensors_rows) {
      if (row.find("`" + k.key + "`") == std::string::npos &&
          row.find("`" + leaf + "`") == std::string::npos)
        continue;
      found = true;
      EXPECT_NE(row.find("| " + range + " | " + k.limit.unit + " |"), std::string::npos)
          << k.key << ": expected " << range << " " << k.limit.unit << " in\n"
          << row;
    }
    EXPECT_TRUE(found) << k.key << " is not in the docs' Allowed values";
  }
}

// The fuzz oracle flags an accepted flight whose sensors leave their ranges (as a parser that
// forgot a bound would produce), and passes the profiles and a file with a full sensors section.
TEST(SensorsBounds, TheFuzzOracleBoundsTheSensorsKeys) {
  FlightConfig c;
  c.navigation.sensors = sensors::SensorProfile("gps");
  EXPECT_EQ(fuzz::SensorsOutOfBounds(c), std::nullopt);
  c.navigation.sensors.gps.rate_hz = 1e-9;
  const auto bad_rate = fuzz::SensorsOutOfBounds(c);
  ASSERT_TRUE(bad_rate.has_value());
  EXPECT_NE(bad_rate->find("sensors.gps.rate_hz"), std::string::npos) << *bad_rate;
  c.navigation.sensors = sensors::SensorProfile("rtk");
  c.navigation.estimator.alignment_s = 3600.0;
  const auto bad_alignment = fuzz::SensorsOutOfBounds(c);
  ASSERT_TRUE(bad_alignment.has_value());
  EXPECT_NE(bad_alignment->find("estimator.alignment_s"), std::string::npos) << *bad_alignment;
  c.navigation.estimator.alignment_s = 5.0;
  c.plant_dt_s = 0.002;  // the 1 kHz IMU faster than the plant
  const auto bad_plant = fuzz::SensorsOutOfBounds(c);
  ASSERT_TRUE(bad_plant.has_value());
  EXPECT_NE(bad_plant->find("above the plant rate"), std::string::npos) << *bad_plant;
  c.plant_dt_s = 0.001;
  c.navigation.sensors.mag.rate_hz = 1.0;  // its period longer than the coarse alignment
  c.navigation.estimator.coarse_alignment_s = 0.5;
  const auto bad_filter = fuzz::SensorsOutOfBounds(c);
  ASSERT_TRUE(bad_filter.has_value());
  EXPECT_NE(bad_filter->find("coarse_alignment_s"), std::string::npos) << *bad_filter;

  const std::string path =
      std::string(ARCLMI_SOURCE_DIR) + "/fuzz/corpus/mission_file/sensors-gps.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty()) << path;
  const config::MissionFile m =
      config::ReadMissionFile(config::YamlView::LoadString(text.str(), "sensors-gps.yaml"));
  EXPECT_EQ(m.flights[0].navigation.sensors.profile, "gps");
  EXPECT_EQ(fuzz::CheckMissionText(text.str()), std::nullopt);
}

}  // namespace
}  // namespace arclmi::scenario
