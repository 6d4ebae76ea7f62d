// Finding 10 and 13: every number flag rejects NaN, infinity, trailing text and values out of
// its range with exit 2 and a short message naming the flag, the text and what is allowed;
// seeds are integers 0 to 2^64 - 1, never clamped.
#include <string>

#include <gtest/gtest.h>

#include "../support/cli_runner.hpp"

namespace {

using arclmi::testing::FreshDir;
using arclmi::testing::RunCli;

struct Case {
  const char* args;  // after "--out DIR"
  const char* flag;  // named in the message
};

TEST(CliNumbers, NanInfinityAndOutOfRangeAreUsageErrors) {
  const std::string out = FreshDir("cli_numbers", "out").string();
  const std::string wind = std::string("'") + ARCLMI_SOURCE_DIR + "/examples/wind-example1.yaml'";
  const Case cases[] = {
      {"run manipulator --dt-s nan", "--dt-s"},
      {"run manipulator --dt-s inf", "--dt-s"},
      {"run manipulator --alpha -inf", "--alpha"},
      {"run manipulator --epsilon 1e-3x", "--epsilon"},
      {"run manipulator --duration-s 1e400", "--duration-s"},
      {"run manipulator --log-every 2.5", "--log-every"},
      {"run package-delivery --payload-kg nan", "--payload-kg"},
      {"run package-delivery --payload-kg 1001", "--payload-kg"},
      {"run building-inspection --seed -1", "--seed"},
      {"run building-inspection --seed 18446744073709551616", "--seed"},
      {"run building-inspection --seed 1e23", "--seed"},
      {"run building-inspection --seed 4.5", "--seed"},
      {"compare package-delivery --seeds 1,-1", "--seeds"},
      {"report . --max-points nan", "--max-points"},
  };
  for (const Case& c : cases) {
    const auto r = RunCli(std::string(c.args) + " --out '" + out + "'");
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.flag), std::string::npos) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find("allowed"), std::string::npos) << c.args << ": " << r.out;
    EXPECT_LT(r.out.size(), 400u) << "short (no 309-digit DBL_MAX): " << r.out;
  }
  for (const char* flag : {"--dt-s nan", "--duration-s nan", "--altitude-m nan", "--dt-s -0"}) {
    const auto r = RunCli("wind " + wind + " --no-plots --out '" + out + "' " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.out;
  }
}

// The wind command's sample limit, said in exact integers ("2e+07 samples exceed the limit
// 2e+07" before).
TEST(CliNumbers, TheWindSampleLimitIsStatedInIntegers) {
  const std::string out = FreshDir("cli_numbers", "wind").string();
  const std::string wind = std::string("'") + ARCLMI_SOURCE_DIR + "/examples/wind-example1.yaml'";
  const auto r =
      RunCli("wind " + wind + " --no-plots --duration-s 200000 --dt-s 0.01 --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("20000001 samples; the limit is 10000000"), std::string::npos) << r.out;
}

// A seed at the top of its range is that seed, not a clamped neighbour.
TEST(CliNumbers, TheLargestSeedIsTakenAsGiven) {
  const auto dir = FreshDir("cli_numbers", "seed");
  const auto r = RunCli(
      "run building-inspection --no-plots --no-report --seed 18446744073709551615"
      " --out '" +
      dir.string() + "'");
  EXPECT_LE(r.exit_code, 1) << r.out;
  std::ifstream in(dir / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"dryden_seed\": 18446744073709551615"), std::string::npos) << text;
}

}  // namespace
