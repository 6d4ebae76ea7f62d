// Mission files (scenarios/*.yaml, config/mission_file.hpp): each shipped file flies exactly as its
// built-in mission, and broken files get a located, precise message.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "arclmi/config/mission_file.hpp"
#include "arclmi/scenario/missions.hpp"

namespace arclmi::scenario {
namespace {

namespace fs = std::filesystem;

fs::path Shipped(const std::string& name) {
  return fs::path(ARCLMI_SOURCE_DIR) / "scenarios" / (name + ".yaml");
}

// summary.json of a flight without the machine-dependent timings.
nlohmann::json Comparable(const FlightResult& f) {
  nlohmann::json j = SummaryJson(f);
  j.erase("wall_time_s");
  j.erase("cpu_time_s");
  return j;
}

// Same config => same deterministic flight => identical summaries (every metric, the design).
void ExpectSameFlight(const FlightConfig& from_file, const FlightConfig& built_in) {
  const FlightResult a = FlyMission(from_file);
  const FlightResult b = FlyMission(built_in);
  EXPECT_EQ(Comparable(a), Comparable(b));
  ASSERT_EQ(a.log.rows(), b.log.rows());
  EXPECT_EQ(a.log.Column("position_error_m"), b.log.Column("position_error_m"));
}

TEST(MissionFile, PackageDeliveryFileFliesAsTheBuiltIn) {
  const config::MissionFile m = config::LoadMissionFile(Shipped("package-delivery"));
  EXPECT_EQ(m.name, "package-delivery");
  ASSERT_EQ(m.flights.size(), 1u);
  ExpectSameFlight(m.flights[0], PackageDeliveryConfig());
}

TEST(MissionFile, BuildingInspectionFileFliesAsTheBuiltIn) {
  const config::MissionFile m = config::LoadMissionFile(Shipped("building-inspection"));
  ASSERT_EQ(m.flights.size(), 1u);
  ASSERT_EQ(m.flights[0].buildings.size(), 1u);
  ExpectSameFlight(m.flights[0], BuildingInspectionConfig(kDefaultInspectionSeed));
}

TEST(MissionFile, ComparisonFileFliesEachControllerAsTheBuiltIn) {
  const config::MissionFile m = config::LoadMissionFile(Shipped("controller-comparison"));
  const auto types = ComparisonControllers();
  ASSERT_EQ(m.flights.size(), types.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    EXPECT_EQ(m.flights[i].autopilot.type, types[i]);
    ExpectSameFlight(m.flights[i], ControllerComparisonConfig(types[i]));
  }
}

// The message of the ConfigError a text raises ("" if none).
std::string ErrorOf(const std::string& text) {
  try {
    (void)config::ReadMissionFile(config::YamlView::LoadString(text, "m.yaml"));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kMinimal = "waypoints:\n  - {n_m: 1, e_m: 0, h_m: 10}\n";

TEST(MissionFile, MinimalFileUsesTheDefaults) {
  const config::MissionFile m =
      config::ReadMissionFile(config::YamlView::LoadString(kMinimal, "m.yaml"));
  ASSERT_EQ(m.flights.size(), 1u);
  EXPECT_EQ(m.flights[0].autopilot.type, autopilot::ControllerType::kArcLmi);
  EXPECT_FALSE(m.flights[0].payload.has_value());
}

TEST(MissionFile, BrokenFilesAreLocatedAndPrecise) {
  struct Case {
    std::string text, expect_a, expect_b;
  };
  const Case cases[] = {
      // unknown key -> nearest suggestion, with its line
      {std::string(kMinimal) + "waypionts: []\n", "m.yaml:3:", "waypoints"},
      {std::string(kMinimal) + "payload: {mass_kg: 0.5, relase_time_s: 3}\n", "payload",
       "release_time_s"},
      // out of range, with the unit
      {std::string(kMinimal) + "payload: {mass_kg: -1}\n", "payload.mass_kg", "[kg]"},
      {std::string(kMinimal) + "simulation: {plant_dt_s: 0.1}\n", "simulation.plant_dt_s", "[s]"},
      // wrong type
      {std::string(kMinimal) + "simulation: {duration_s: long}\n", "simulation.duration_s", "long"},
      {"waypoints:\n  - {n_m: 1, e_m: 0}\n", "waypoints", "h_m"},  // missing key
      {"waypoints: []\n", "waypoints", "at least one"},
      {"name: x\n", "m.yaml", "waypoints"},  // neither waypoints nor reference
      {std::string(kMinimal) + "reference: {type: sinusoidal-altitude}\n", "m.yaml", "not both"},
      {std::string(kMinimal) + "controller: {type: pid}\n", "controller.type", "arc-lmi"},
      {std::string(kMinimal) + "controller: {type: [drc, drc]}\n", "controller.type",
       "listed twice"},
      {"waypoints:\n  - {n_m: 1, e_m: 0, h_m: 10, hold_s: 1, action_delay_s: 2}\n",
       "action_delay_s", "[s]"},
      {std::string(kMinimal) + "wind: {constant: {speed_mps: 1, from_dgr: 3}}\n", "wind.constant",
       "from_deg"},
      {std::string(kMinimal) + "buildings: [{min_m: [0, 0, 1], max_m: [1, 1, 5]}]\n", "min_m",
       "ground"},
      {"waypoints: [\n", "m.yaml", ""},                                      // malformed YAML
      {"", "m.yaml", ""},                                                    // empty file
      {std::string(kMinimal) + "start: {h_m: -1}\n", "m.yaml", "altitude"},  // inconsistent
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(c.text);
    ASSERT_FALSE(e.empty()) << "accepted:\n" << c.text;
    EXPECT_NE(e.find(c.expect_a), std::string::npos) << e << "\n--- for:\n" << c.text;
    EXPECT_NE(e.find(c.expect_b), std::string::npos) << e << "\n--- for:\n" << c.text;
  }
}

// A bounded, seeded mutation fuzz of the parser (the libFuzzer run is not set up): every
// mutant of the shipped files either parses or raises ConfigError with a location; never another
// exception or a crash. Mutations: delete, duplicate or replace one byte, or swap in a token
// that YAML or our ranges find hard.
TEST(MissionFile, MutatedFilesRaiseOnlyConfigErrors) {
  std::mt19937 rng(20261213);
  const char* tokens[] = {"-1", "1e308",  ".nan", "[",  "]",        "{",   ":",
                          "\"", "~",      "[]",   "{}", "x",        "\n",  "  ",
                          "- ", "1e-320", "&a",   "*a", "!!binary", "0x10"};
  int parsed = 0, rejected = 0;
  for (const char* name : {"package-delivery", "controller-comparison", "building-inspection"}) {
    std::ifstream in(Shipped(name));
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    for (int i = 0; i < 300; ++i) {
      std::string m = text;
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng);
      switch (i % 4) {
        case 0:
          m.erase(at, 1);
          break;
        case 1:
          m.insert(at, 1, m[at]);
          break;
        case 2:
          m[at] = static_cast<char>(std::uniform_int_distribution<int>(32, 126)(rng));
          break;
        default:
          m.insert(at, tokens[i % (sizeof tokens / sizeof *tokens)]);
          break;
      }
      try {
        (void)config::ReadMissionFile(config::YamlView::LoadString(m, "fuzz.yaml"));
        ++parsed;
      } catch (const config::ConfigError& e) {
        ++rejected;
        EXPECT_EQ(std::string(e.what()).rfind("fuzz.yaml", 0), 0u) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not a ConfigError: " << e.what() << "\n--- for:\n" << m;
      }
    }
  }
  EXPECT_GT(rejected, 0);  // the mutations do break files
  EXPECT_GT(parsed, 0);    // and some survive (comments, values in range)
}

}  // namespace
}  // namespace arclmi::scenario
