// `arclmi design` end to end: exit codes, the JSON object, and one-line errors naming
// file:line:column and the key.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class DesignCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("arclmi_design_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun Design(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = std::string("'") + ARCLMI_CLI_PATH + "' design " + args + " > '" +
                            out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = Slurp(out);
    r.err = Slurp(err);
    return r;
  }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  static std::string Example(const std::string& name) {
    return std::string("'") + ARCLMI_SOURCE_DIR + "/examples/" + name + "'";
  }

  fs::path dir_;
};

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

TEST_F(DesignCli, ManipulatorJson) {
  const CliRun r = Design(Example("manipulator-design.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "optimal");
  EXPECT_EQ(j.at("verified"), true);
  EXPECT_DOUBLE_EQ(j.at("alpha").get<double>(), 10.0);
  // Reference values of thesis-errata.md item 1.
  EXPECT_NEAR(j.at("K")[0][0].get<double>(), -152.95, 152.95 * 1e-3);
  EXPECT_NEAR(j.at("K")[0][1].get<double>(), -20.167, 20.167 * 1e-3);
  EXPECT_NEAR(j.at("P")[1][1].get<double>(), 0.0065492, 0.0065492 * 1e-3);
  EXPECT_NEAR(j.at("beta").get<double>(), 69393.24, 69393.24 * 1e-5);
  EXPECT_NEAR(j.at("lambda_min_P").get<double>(), 0.002199, 0.002199 * 5e-3);
  EXPECT_EQ(j.at("reason"), "");
  const auto& v = j.at("verification");
  EXPECT_EQ(v.at("passed"), true);
  EXPECT_GE(v.at("certified_decay_rate").get<double>(), 10.0 * (1.0 - 1e-6));
  EXPECT_LE(v.at("max_closed_loop_real_part").get<double>(), -10.0);
  for (const char* key : {"max_vertex_lmi_eigenvalue", "min_s_minus_identity_eigenvalue",
                          "min_schur_block_eigenvalue", "max_lyapunov_decay_eigenvalue",
                          "k_s_kt_over_beta", "tolerance"}) {
    EXPECT_TRUE(v.contains(key)) << key;
  }
}

TEST_F(DesignCli, ManipulatorTextHasTheNumbersAndUnits) {
  const CliRun r = Design(Example("manipulator-design.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* needle : {"optimal (verified)", "-152.95", "-20.167", "69393.2", "0.00219918",
                             "1/s", "ms", "passed", "certified decay rate"}) {
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle << " missing in\n" << r.out;
  }
}

TEST_F(DesignCli, FourStateTwoInputExampleIsVerified) {
  const CliRun r = Design(Example("two-cart-design.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "optimal");
  EXPECT_EQ(j.at("n"), 4);
  EXPECT_EQ(j.at("m"), 2);
  EXPECT_EQ(j.at("vertices"), 8);
  EXPECT_EQ(j.at("K").size(), 2U);
  EXPECT_EQ(j.at("K")[0].size(), 4U);
  EXPECT_EQ(j.at("verified"), true);
}

TEST_F(DesignCli, InfeasibleExampleExitsOneWithAReason) {
  const CliRun r = Design(Example("infeasible-design.yaml") + " --json");
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "infeasible");
  EXPECT_EQ(j.at("verified"), false);
  EXPECT_TRUE(j.at("K").is_null());
  EXPECT_NE(j.at("reason").get<std::string>().find("no S, L satisfy"), std::string::npos);
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("infeasible"), std::string::npos) << r.err;
  const CliRun text = Design(Example("infeasible-design.yaml"));
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_NE(text.out.find("status      infeasible"), std::string::npos) << text.out;
}

TEST_F(DesignCli, BadFileExitsThreeWithFileLineColumnAndKey) {
  const fs::path p = Write("bad.yaml", R"(alpha: 10
A0: [[0, 1], [0, 0]]
B0: [[0], [1]]
uncertain:
  - dA: [[0, 0], [1, 0]]
    dB: [[0, 1], [0, 0]]
    min: -1
    max: 1
)");
  const CliRun r = Design("'" + p.string() + "' --json");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(p.string() + ":6:9: uncertain[0].dB:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected 2 x 1"), std::string::npos) << r.err;

  const fs::path typo = Write("typo.yaml", "alpha: 10\nA0: [[0]]\nB0: [[1]]\nalfa_margin: 0\n");
  const CliRun t = Design("'" + typo.string() + "'");
  EXPECT_EQ(t.exit_code, 3);
  EXPECT_NE(t.err.find(typo.string() + ":4:1: alfa_margin:"), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("did you mean 'alpha_margin'?"), std::string::npos) << t.err;

  const fs::path yaml = Write("broken.yaml", "alpha: [1\n");
  EXPECT_EQ(Design("'" + yaml.string() + "'").exit_code, 3);
  const fs::path empty = Write("empty.yaml", "");
  EXPECT_EQ(Design("'" + empty.string() + "'").exit_code, 3);
}

TEST_F(DesignCli, UnreadableFileExitsFour) {
  const CliRun r = Design("'" + (dir_ / "missing.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("missing.yaml"), std::string::npos) << r.err;
  EXPECT_EQ(Design("'" + dir_.string() + "'").exit_code, 4);
}

TEST_F(DesignCli, MissingArgumentIsAUsageError) { EXPECT_EQ(Design("").exit_code, 2); }

// Finding 11: an open-loop-stable system at alpha = 1e-300 was "optimal (verified)" with
// beta = -1.1e-9 (beta bounds lambda_max(K S K^T) >= 0). Now a design is verified only with
// beta >= 0; here the optimum is K = 0, beta = 0, and that is what is reported.
TEST_F(DesignCli, AVerifiedDesignNeverHasANegativeBeta) {
  for (const char* alpha : {"1e-300", "1e-10", "0.5"}) {
    const fs::path f = Write("stable.yaml", std::string("alpha: ") + alpha +
                                                "\nA0: [[-1, 0], [0, -2]]\nB0: [[1], [1]]\n");
    const CliRun r = Design("--json '" + f.string() + "'");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(r.exit_code, 0) << alpha << ": " << r.out << r.err;
    EXPECT_EQ(j["status"], "optimal");
    EXPECT_GE(j["beta"].get<double>(), 0.0) << alpha;
    EXPECT_EQ(j["beta"].get<double>(), 0.0) << alpha << ": K = 0 is optimal";
    EXPECT_EQ(j["K"], nlohmann::json::parse("[[0.0, 0.0]]")) << alpha;
  }
}

// Finding 8 and 13: sizes are checked when the file is read, at the offending key, exit 3; the
// 17th uncertain parameter was reported at 1:1.
TEST_F(DesignCli, SizeLimitsAreReportedAtTheirKey) {
  auto matrix = [](int rows, int cols) {
    std::string m = "[";
    for (int i = 0; i < rows; ++i) {
      m += i ? ", [" : "[";
      for (int j = 0; j < cols; ++j) m += j ? ", 0" : "0";
      m += "]";
    }
    return m + "]";
  };
  const fs::path states =
      Write("states.yaml", "alpha: 1\nA0: " + matrix(41, 41) + "\nB0: " + matrix(41, 1) + "\n");
  CliRun r = Design("'" + states.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("states.yaml:2:5: A0: has 41 states; the limit is 40"), std::string::npos)
      << r.err;
  const fs::path inputs = Write("inputs.yaml", "alpha: 1\nA0: [[0]]\nB0: " + matrix(1, 41) + "\n");
  r = Design("'" + inputs.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("inputs.yaml:3:5: B0: has 41 inputs"), std::string::npos) << r.err;
  std::string many = "alpha: 1\nA0: [[0, 1], [0, 0]]\nB0: [[0], [1]]\nuncertain:\n";
  for (int k = 0; k < 17; ++k) many += "  - {dA: [[0, 0], [1, 0]], min: -0.1, max: 0.1}\n";
  const fs::path l17 = Write("l17.yaml", many);
  r = Design("'" + l17.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("l17.yaml:5:3: uncertain: has 17 uncertain parameters; the limit is 16"),
            std::string::npos)
      << r.err;
  // 2^15 vertices x 6^2 variables: beyond the SDP size limit, at the same key.
  many = "alpha: 1\nA0: [[0, 1], [0, 0]]\nB0: [[0], [1]]\nuncertain:\n";
  for (int k = 0; k < 15; ++k) many += "  - {dA: [[0, 0], [1, 0]], min: -0.1, max: 0.1}\n";
  const fs::path l15 = Write("l15.yaml", many);
  r = Design("'" + l15.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("l15.yaml:5:3: uncertain:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2^15 vertices x 6^2"), std::string::npos) << r.err;
  // Exact integers (2^15 x 36 = 1179648 and 10^6), not "1.18e+06" or "1e+06".
  EXPECT_NE(r.err.find("= 1179648, beyond the limit 1000000"), std::string::npos) << r.err;
}

TEST_F(DesignCli, AFileBeyondTheSizeLimitIsExitThree) {
  const fs::path big = Write("big.yaml", "alpha: 1\n# " + std::string(5u << 20, 'x') + "\n");
  const CliRun r = Design("'" + big.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("the limit is 4 MiB"), std::string::npos) << r.err;
}

}  // namespace
