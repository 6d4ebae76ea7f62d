// The README's mission example is the shipped file examples/mission-survey-drop.yaml, verbatim, and
// it flies: a user who copies it gets what the README shows.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/scenario/flight.hpp"

namespace {

std::string ReadText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::filesystem::path kExample =
    std::filesystem::path(ARCLMI_SOURCE_DIR) / "examples" / "mission-survey-drop.yaml";

TEST(ExampleMission, TheReadmeShowsTheShippedFileVerbatim) {
  std::string file = ReadText(kExample);
  ASSERT_FALSE(file.empty());
  while (!file.empty() && file.back() == '\n') file.pop_back();
  const std::string readme = ReadText(std::filesystem::path(ARCLMI_SOURCE_DIR) / "README.md");
  EXPECT_NE(readme.find("```yaml\n" + file + "\n```"), std::string::npos)
      << "README.md's mission example differs from " << kExample;
}

TEST(ExampleMission, FliesAndDropsItsPayload) {
  const arclmi::config::MissionFile m = arclmi::config::LoadMissionFile(kExample);
  ASSERT_EQ(m.flights.size(), 1u);
  const arclmi::scenario::FlightResult r = arclmi::scenario::FlyMission(m.flights.front());
  EXPECT_TRUE(r.metrics.completed) << r.metrics.reason;
  EXPECT_EQ(r.metrics.waypoints_reached, 5u);
  ASSERT_TRUE(r.metrics.release_time_s.has_value());
  EXPECT_DOUBLE_EQ(r.metrics.true_mass_final_kg, 1.282);  // Table 3.1 bare IRIS after the drop
  // The thesis's inspection bound (0.2 m) is not this mission's claim; it is met all the same.
  EXPECT_LT(r.metrics.max_position_error_m, 0.2);
}

}  // namespace
