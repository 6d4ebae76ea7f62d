// Mission files (scenarios/*.yaml, config/mission_file.hpp): each shipped file flies exactly as its
// built-in mission, and broken files get a located, precise message.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../fuzz/mission_file_oracle.hpp"
#include "../support/mission_text.hpp"
#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/runner/mission_runs.hpp"

namespace arclmi::scenario {
namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;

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
    EXPECT_EQ(m.flights[i].controller, types[i]);
    ExpectSameFlight(m.flights[i], ControllerComparisonConfig(types[i]));
  }
}

const auto& ErrorOf = arclmi::testing::MissionTextError;

constexpr const char* kMinimal = "waypoints:\n  - {n_m: 1, e_m: 0, h_m: 10}\n";

TEST(MissionFile, MinimalFileUsesTheDefaults) {
  const config::MissionFile m =
      config::ReadMissionFile(config::YamlView::LoadString(kMinimal, "m.yaml"));
  ASSERT_EQ(m.flights.size(), 1u);
  EXPECT_EQ(m.flights[0].controller, "arc-lmi");
  EXPECT_TRUE(m.flights[0].design_values.empty());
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
      // Found by libFuzzer (scripts/fuzz.sh; inputs in fuzz/regressions/mission_file/):
      // control characters from the file are escaped, so the message stays one line
      {"\r", "m.yaml:1:1: expected a mapping", "found '\\r'"},
      {"-c\0\nway0ointJs: !!seq\n  - {n_}: 0x10}\n"s, "m.yaml:2:1: malformed YAML",
       "unknown escape character: \\n"},
      {std::string(kMinimal) + "wind: {turbulence: {model: \"dryden\\tx\"}}\n",
       "wind.turbulence.model", "unknown value 'dryden\\tx'"},
      // a scalar too long for a message is cut
      {"x" + std::string(5000, 'y'), "m.yaml:1:1", "...' (5001 characters)"},
      // timing the loop cannot represent: N = 1/(rate dt) past an int (UB in LoopTiming), more
      // plant steps than an int64, a flight of zero steps, a rate that is not 1/(N dt)
      {std::string(kMinimal) + "simulation: {controller_rate_hz: 1e-9}\n",
       "m.yaml:3:34: simulation.controller_rate_hz", "value >= 1 [Hz]"},
      {std::string(kMinimal) + "simulation: {plant_dt_s: 1e-300}\n", "simulation.plant_dt_s",
       "1e-06 <= value <= 0.01 [s]"},
      {std::string(kMinimal) + "simulation: {duration_s: 1e-9}\n", "simulation.duration_s",
       "shorter than one plant step"},
      {std::string(kMinimal) + "simulation: {plant_dt_s: 0.0003}\n", "simulation.plant_dt_s",
       "controller_rate_hz = 1000 Hz is not 1/(N plant_dt_s)"},
      {std::string(kMinimal) + "simulation: {plant_dt_s: 0.001, controller_rate_hz: 300}\n",
       "simulation.controller_rate_hz", "1/plant_dt_s = 1000 Hz"},
      // a log the runner cannot reserve: 1e-300 s overflowed size_t, 1e6 s at 0.01 s is 28 GB
      {std::string(kMinimal) + "simulation: {log_period_s: 1e-300}\n", "simulation.log_period_s",
       "plant_dt_s (0.001) <= log_period_s"},
      {std::string(kMinimal) + "simulation: {duration_s: 1e6}\n", "simulation.duration_s",
       "duration_s / log_period_s <= 1e+06 rows"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(c.text);
    ASSERT_FALSE(e.empty()) << "accepted:\n" << c.text;
    EXPECT_NE(e.find(c.expect_a), std::string::npos) << e << "\n--- for:\n" << c.text;
    EXPECT_NE(e.find(c.expect_b), std::string::npos) << e << "\n--- for:\n" << c.text;
    EXPECT_EQ(e.find_first_of("\n\r"), std::string::npos) << "not one line: " << e;
  }
}

// A bounded, seeded mutation fuzz of the parser in every build (libFuzzer: scripts/fuzz.sh): every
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

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// The libFuzzer findings (fuzz/regressions/mission_file/, scripts/fuzz.sh) and its seed corpus,
// replayed through the fuzzer's own oracle (fuzz/mission_file_oracle.hpp) in the normal build.
TEST(MissionFile, FuzzRegressionsAndSeedsPassTheFuzzOracle) {
  std::size_t regressions = 0;
  for (const char* dir : {"fuzz/regressions/mission_file", "fuzz/corpus/mission_file"}) {
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(ARCLMI_SOURCE_DIR) / dir)) {
      const auto finding = fuzz::CheckMissionText(ReadBytes(e.path()));
      EXPECT_FALSE(finding.has_value()) << e.path() << ": " << finding.value_or("");
      regressions += std::string(dir).find("regressions") != std::string::npos;
    }
  }
  EXPECT_GT(regressions, 0u);  // the findings are there to be replayed
  // The seeds not named broken-* are valid missions, so the fuzzer starts deep in the parser.
  std::size_t valid = 0;
  for (const fs::directory_entry& e :
       fs::directory_iterator(fs::path(ARCLMI_SOURCE_DIR) / "fuzz/corpus/mission_file")) {
    if (e.path().filename().string().rfind("broken-", 0) == 0) continue;
    EXPECT_NO_THROW((void)config::ReadMissionFile(
        config::YamlView::LoadString(ReadBytes(e.path()), e.path().string())))
        << e.path();
    ++valid;
  }
  EXPECT_GE(valid, 3u);
}

// The oracle itself: it accepts located errors and valid files, flags an unlocated message.
TEST(MissionFile, FuzzOracleTellsLocatedFromUnlocatedErrors) {
  using fuzz::oracle_detail::StartsWithLocation;
  EXPECT_TRUE(StartsWithLocation("fuzz.yaml:3:1: waypoints: missing"));
  EXPECT_TRUE(StartsWithLocation("fuzz.yaml: the file is empty"));
  EXPECT_FALSE(StartsWithLocation("fuzz.yaml: malformed YAML: end of map not found"));
  EXPECT_FALSE(StartsWithLocation("fuzz.yaml:0:1: x"));
  EXPECT_FALSE(StartsWithLocation("fuzz.yaml:3: x"));
  EXPECT_FALSE(StartsWithLocation("other.yaml:3:1: x"));
  EXPECT_EQ(fuzz::CheckMissionText(kMinimal), std::nullopt);
  EXPECT_EQ(fuzz::CheckMissionText("waypoints: []\n"), std::nullopt);  // a located ConfigError
}

}  // namespace
}  // namespace arclmi::scenario
