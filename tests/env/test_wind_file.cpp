// The `wind:` section of scenario files (src/config/wind_file.cpp).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "arclmi/config/wind_file.hpp"

namespace arclmi::config {
namespace {

env::WindFieldOptions Parse(const std::string& text) {
  const YamlView root = YamlView::LoadString(text, "test.yaml");
  return ParseWindSection(root.Child("wind"));
}

// The message of the ConfigError thrown by parsing `text`, or "" if none.
std::string ErrorOf(const std::string& text) {
  try {
    (void)Parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(WindFile, TheIssueExampleParses) {
  const env::WindFieldOptions o = Parse(R"(
wind:
  constant: {speed_mps: 1.0, from_deg: 315}            # 1 m/s from the north-west
  turbulence: {model: dryden, spec: mil-f-8785c, w20_mps: 7.7, seed: 42}
  gusts:
    - {start_s: 6.0, end_s: 12.0, peak_ned_mps: [0, 0, 7], rise_s: 1.0, fall_s: 1.0}
)");
  EXPECT_EQ(o.constant.speed_mps, 1.0);
  EXPECT_EQ(o.constant.from_deg, 315.0);
  ASSERT_TRUE(o.turbulence.has_value());
  EXPECT_EQ(o.turbulence->spec, env::DrydenSpec::kMilF8785C);
  EXPECT_EQ(o.turbulence->w20_mps, 7.7);
  EXPECT_EQ(o.turbulence->seed, 42U);
  EXPECT_EQ(o.turbulence->mode, env::DrydenMode::kExact);
  EXPECT_EQ(o.turbulence_sample_period_s, env::kTurbulenceSamplePeriodS);  // the default
  EXPECT_EQ(o.turbulence->from_deg, 315.0);  // the low-altitude axes follow the wind direction
  ASSERT_EQ(o.time_gusts.size(), 1U);
  EXPECT_EQ(o.time_gusts[0].start_s, 6.0);
  EXPECT_EQ(o.time_gusts[0].end_s, 12.0);
  EXPECT_EQ(o.time_gusts[0].peak_N, Eigen::Vector3d(0, 0, 7));
  EXPECT_TRUE(o.distance_gusts.empty());
}

TEST(WindFile, ExtendedKeys) {
  const env::WindFieldOptions o = Parse(R"(
wind:
  turbulence:
    model: dryden
    spec: mil-hdbk-1797
    mode: zoh
    noise_sample_time_s: 0.05
    poe: severe
    wingspan_m: 0.6
    rates: true
    rate_variant: "-q+r"
    from_deg: 20
  gusts:
    - {start_s: 5, peak_ned_mps: [0, 0, 7], length_m: 80}
    - {start_s: 5, end_s: 9, peak_ned_mps: [1, 0, 0], length_m: [10, 20, 30]}
  airspeed_floor_mps: 0.5
)");
  ASSERT_TRUE(o.turbulence.has_value());
  EXPECT_EQ(o.turbulence->spec, env::DrydenSpec::kMilHdbk1797);
  EXPECT_EQ(o.turbulence->mode, env::DrydenMode::kZoh);
  EXPECT_EQ(o.turbulence->seed, 23341U);  // the block default in zoh mode
  EXPECT_EQ(o.turbulence_sample_period_s, 0.0);  // the block's output at every step in zoh mode
  EXPECT_EQ(o.turbulence->noise_sample_time_s, 0.05);
  EXPECT_EQ(o.turbulence->poe, env::ExceedanceProbability::k1e5Severe);
  EXPECT_EQ(o.turbulence->variant, env::RateSignVariant::kMinusQPlusR);
  EXPECT_TRUE(o.turbulence->rates);
  EXPECT_EQ(o.turbulence->from_deg, 20.0);
  ASSERT_EQ(o.distance_gusts.size(), 2U);
  EXPECT_EQ(o.distance_gusts[0].length_m, Eigen::Vector3d::Constant(80.0));
  EXPECT_EQ(o.distance_gusts[0].end_s, env::kNever);
  EXPECT_EQ(o.distance_gusts[1].length_m, Eigen::Vector3d(10, 20, 30));
  EXPECT_EQ(o.distance_gusts[1].end_s, 9.0);
  EXPECT_EQ(o.airspeed_floor_mps, 0.5);
  EXPECT_EQ(Parse("wind:\n  turbulence: {model: dryden, sample_period_s: 0.02}\n")
                .turbulence_sample_period_s,
            0.02);
  EXPECT_EQ(Parse("wind:\n  turbulence: {model: dryden, sample_period_s: 0}\n")
                .turbulence_sample_period_s,
            0.0);
  EXPECT_FALSE(Parse("wind:\n  turbulence: {model: none}\n").turbulence.has_value());
}

TEST(WindFile, ErrorsNameTheFieldTheRangeAndThePlace) {
  const std::string unknown = ErrorOf("wind:\n  turbulence: {model: dryden, w20_mp: 7}\n");
  EXPECT_NE(unknown.find("test.yaml:2:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'w20_mps'"), std::string::npos) << unknown;
  const std::string range = ErrorOf("wind:\n  constant: {speed_mps: -1}\n");
  EXPECT_NE(range.find("wind.constant.speed_mps"), std::string::npos) << range;
  EXPECT_NE(range.find("[m/s]"), std::string::npos) << range;
  const std::string order = ErrorOf(
      "wind:\n  gusts:\n    - {start_s: 6, end_s: 5, peak_ned_mps: [0, 0, 7], rise_s: 1}\n");
  EXPECT_NE(order.find("end_s"), std::string::npos) << order;
  EXPECT_NE(order.find("test.yaml:3:"), std::string::npos) << order;
  EXPECT_NE(
      ErrorOf("wind:\n  gusts:\n    - {start_s: 6, peak_ned_mps: [0, 0, 7]}\n").find("rise_s"),
      std::string::npos);
  EXPECT_NE(ErrorOf("wind:\n  gusts:\n    - {start_s: 6, peak_ned_mps: [0, 0, 7], rise_s: 1, "
                    "length_m: 3}\n")
                .find("not both"),
            std::string::npos);
  EXPECT_NE(ErrorOf("wind:\n  gusts:\n    - {start_s: 6, peak_ned_mps: [0, 7], rise_s: 1}\n")
                .find("3 numbers"),
            std::string::npos);
  EXPECT_NE(ErrorOf("wind:\n  turbulence: {model: dryden, mode: zoh, stationary_start: true}\n")
                .find("stationary_start"),
            std::string::npos);
  EXPECT_NE(ErrorOf("wind:\n  turbulence: {model: dryden, noise_sample_time_s: 0.1}\n").find("zoh"),
            std::string::npos);
  for (const char* bad : {"0.2", "-0.01"}) {
    const std::string period = ErrorOf(
        std::string("wind:\n  turbulence: {model: dryden, sample_period_s: ") + bad + "}\n");
    EXPECT_NE(period.find("wind.turbulence.sample_period_s"), std::string::npos) << period;
    EXPECT_NE(period.find(bad), std::string::npos) << period;
    EXPECT_NE(period.find("0.1"), std::string::npos) << period;
    EXPECT_NE(period.find("[s]"), std::string::npos) << period;
  }
  EXPECT_NE(ErrorOf("wind:\n  turbulence: {model: dryden, spec: mil-f-8785}\n")
                .find("did you mean 'mil-f-8785c'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("wind:\n  gusts:\n    - {start_s: 1, peak_ned_mps: [0, 0, 7], length_m: 0}\n")
                .find("length_m"),
            std::string::npos);
  EXPECT_NE(ErrorOf("wind:\n  constnat: {speed_mps: 1}\n").find("did you mean 'constant'"),
            std::string::npos);
}

TEST(WindFile, ScenarioFileOrBareSection) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("arclmi_wind_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "scenario.yaml") << "vehicle: iris\nmission: {anything: 1}\nwind:\n  "
                                            "constant: {speed_mps: 2, from_deg: 90}\n";
    std::ofstream(dir / "bare.yaml") << "constant: {speed_mps: 3, from_deg: 0}\n";
  }
  EXPECT_EQ(LoadWindFile(dir / "scenario.yaml").constant.speed_mps, 2.0);
  EXPECT_EQ(LoadWindFile(dir / "bare.yaml").constant.speed_mps, 3.0);
  std::filesystem::remove_all(dir);
}

TEST(WindFile, ShippedExamplesLoad) {
  for (const char* name : {"wind-example1.yaml", "wind-example2.yaml", "wind-simulink.yaml"}) {
    const auto path = std::filesystem::path(ARCLMI_SOURCE_DIR) / "examples" / name;
    EXPECT_NO_THROW((void)env::WindField(LoadWindFile(path))) << name;
  }
}

}  // namespace
}  // namespace arclmi::config
