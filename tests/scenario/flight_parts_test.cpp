// The loop flies the parts it is given (plant, wind, reference, controller, loop config), not a
// mission config: FlyMission(parts) against FlyMission(config), and each part changing the flight.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "arclmi/scenario/flight.hpp"
#include "arclmi/scenario/missions.hpp"

namespace arclmi::scenario {
namespace {

// A short delivery: 6 s of the shipped mission (the first leg, in its 1 m/s wind).
FlightConfig ShortDelivery() {
  FlightConfig c = PackageDeliveryConfig();
  c.duration_s = 6.0;
  return c;
}

FlightRecord FlyParts(const FlightConfig& c, const env::WindFieldOptions& wind,
                      const ReferenceSource& reference) {
  const std::unique_ptr<controllers::FlightController> controller = MakeController(c);
  return FlyMission(PlantOf(c), env::WindField(wind), reference, *controller, LoopConfigOf(c));
}

// Same bits in every log cell.
bool SameLog(const report::TimeSeriesLog& a, const report::TimeSeriesLog& b) {
  if (a.columns() != b.columns() || a.rows() != b.rows()) return false;
  for (std::size_t i = 0; i < a.rows(); ++i) {
    const auto ra = a.Row(i), rb = b.Row(i);
    for (std::size_t j = 0; j < ra.size(); ++j) {
      if (!(ra[j] == rb[j]) && !(std::isnan(ra[j]) && std::isnan(rb[j]))) return false;
    }
  }
  return true;
}

TEST(FlightParts, TheConfigsPartsFlyTheConfigsFlight) {
  const FlightConfig c = ShortDelivery();
  const FlightResult from_config = FlyMission(c);
  const FlightRecord from_parts = FlyParts(c, c.wind, c.reference);
  EXPECT_EQ(from_parts.metrics.status, FlightStatus::kOk);
  EXPECT_GT(from_parts.log.rows(), 500u);
  EXPECT_TRUE(SameLog(from_config.log, from_parts.log));
  EXPECT_EQ(from_config.metrics.max_position_error_m, from_parts.metrics.max_position_error_m);
  EXPECT_EQ(from_config.metrics.rms_path_deviation_m, from_parts.metrics.rms_path_deviation_m);
  EXPECT_EQ(from_config.events.size(), from_parts.events.size());
  EXPECT_EQ(from_config.config.name, c.name);  // the convenience keeps the config
}

TEST(FlightParts, TheLoopFliesTheWindItIsGiven) {
  FlightConfig c = ShortDelivery();
  const FlightRecord calm_config_gusty_air = [&] {
    env::WindFieldOptions gusty = c.wind;
    gusty.constant.speed_mps = 6.0;
    FlightConfig windy = c;
    windy.wind = gusty;
    const FlightResult expected = FlyMission(windy);
    FlightRecord r = FlyParts(c, gusty, c.reference);  // c.wind is the 1 m/s one
    EXPECT_TRUE(SameLog(expected.log, r.log));
    return r;
  }();
  const FlightRecord as_configured = FlyParts(c, c.wind, c.reference);
  EXPECT_FALSE(SameLog(calm_config_gusty_air.log, as_configured.log));
  EXPECT_NE(calm_config_gusty_air.metrics.max_position_error_m,
            as_configured.metrics.max_position_error_m);
}

TEST(FlightParts, TheLoopFollowsTheReferenceItIsGiven) {
  const FlightConfig c = ShortDelivery();
  guidance::SinusoidalAltitudeReference sine;
  sine.north_m = c.initial_p_N_m.x();
  sine.east_m = c.initial_p_N_m.y();
  sine.mean_altitude_m = -c.initial_p_N_m.z();
  sine.amplitude_m = 1.0;
  const FlightRecord r = FlyParts(c, c.wind, sine);
  ASSERT_EQ(r.metrics.status, FlightStatus::kOk);
  EXPECT_EQ(r.metrics.waypoints_total, 0u);  // the config's waypoints were not read
  EXPECT_TRUE(r.events.empty());
  const std::vector<double> t = r.log.Column("t_s"), h_d = r.log.Column("h_d_m");
  for (std::size_t i = 0; i < t.size(); i += 97) {
    EXPECT_DOUBLE_EQ(h_d[i], -sine.Evaluate(t[i]).p_d_N_m.z()) << "t = " << t[i];
  }
}

TEST(FlightParts, InvalidPartsThrowNamingTheField) {
  const FlightConfig c = ShortDelivery();
  const std::unique_ptr<controllers::FlightController> controller = MakeController(c);
  FlightLoopConfig loop = LoopConfigOf(c);
  loop.duration_s = -1.0;
  try {
    (void)FlyMission(PlantOf(c), env::WindField(c.wind), c.reference, *controller, loop);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("flight.duration_s = -1"), std::string::npos) << e.what();
  }
  FlightPlant plant = PlantOf(c);
  plant.initial_p_N_m.z() = 1.0;  // below the ground
  EXPECT_THROW((void)FlyMission(plant, env::WindField(c.wind), c.reference, *controller,
                                LoopConfigOf(c)),
               std::invalid_argument);
}

}  // namespace
}  // namespace arclmi::scenario
