// `arclmi campaign run|merge|replay` (issue 12): the same runs.csv (apart from its timing
// columns) and the same campaign.json and report.html with --jobs 1, --jobs 2, 4 shards merged, and
// after a SIGKILL and a resume; replay of several rows (a crashed one among them) to the last
// digit; broken campaign files refused before anything flies; directories that are not this
// campaign's refused.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace {

using arclmi::testing::Q;
using arclmi::testing::ReadText;
using arclmi::testing::RunCli;
using nlohmann::json;


// runs.csv without its two timing columns (the last two fields, numbers without commas).
std::string WithoutTiming(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    const std::size_t b = line.rfind(',');
    const std::size_t a = line.rfind(',', b - 1);
    out += line.substr(0, a) + "\n";
  }
  return out;
}

// A small campaign of short deliveries that completes, ends unfinished and crashes: the tilt
// limit of 0.5 deg stops a flight at its first manoeuvre (status crashed, attitude-limit).
constexpr const char* kCampaign = R"(campaign:
  name: cli-test
  mission: package-delivery
  controllers: [arc-lmi, drc]
  seed: 11
  runs: 2
  grid:
    simulation.duration_s: [12]
    wind.constant.speed_mps: [0, 4]
    simulation.max_tilt_deg: [90, 0.5]
  vary:
    payload.mass_kg: {uniform: [0.2, 0.5]}
    wind.constant.from_deg: {uniform: [0, 360]}
)";

class CampaignCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = arclmi::testing::FreshDir(
        "arclmi_campaign_cli", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root_);
    file_ = root_ / "c.yaml";
    std::ofstream(file_) << kCampaign;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  // `campaign run` of the test's file into root/NAME with extra flags.
  arclmi::testing::CliResult Run(const std::string& name, const std::string& flags = "") {
    return RunCli("campaign run " + Q(file_) + " --out " + Q(root_ / name) + " " + flags);
  }
  fs::path root_, file_;
};

std::map<std::string, std::string> RowOf(const fs::path& runs_csv, int run);

TEST_F(CampaignCli, JobsAndShardsGiveTheSameRunsAndSummary) {
  const auto one = Run("one", "--jobs 1");
  ASSERT_EQ(one.exit_code, 0) << one.out;
  EXPECT_NE(one.out.find("campaign: 16 runs"), std::string::npos) << one.out;
  const auto two = Run("two", "--jobs 2");
  ASSERT_EQ(two.exit_code, 0) << two.out;
  std::string shards;
  for (int k = 1; k <= 4; ++k) {
    const std::string name = "shard-" + std::to_string(k);
    const auto s = Run(name, "--jobs 1 --shard " + std::to_string(k) + "/4");
    ASSERT_EQ(s.exit_code, 0) << s.out;
    EXPECT_FALSE(fs::exists(root_ / name / "campaign.json"));  // a shard: rows only
    shards += ' ';
    shards += Q(root_ / name);  // appended piecewise: GCC 12 warns falsely on " " + s (-Wrestrict)
  }
  const auto merged = RunCli("campaign merge" + shards + " --out " + Q(root_ / "merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.out;

  const std::string reference = ReadText(root_ / "one" / "runs.csv");
  EXPECT_EQ(std::count(reference.begin(), reference.end(), '\n'), 17);
  EXPECT_NE(reference, ReadText(root_ / "two" / "runs.csv"));  // the timing columns differ
  for (const char* d : {"two", "merged"}) {
    EXPECT_EQ(WithoutTiming(ReadText(root_ / d / "runs.csv")), WithoutTiming(reference)) << d;
    EXPECT_EQ(ReadText(root_ / d / "campaign.json"), ReadText(root_ / "one" / "campaign.json"))
        << d;
    EXPECT_EQ(ReadText(root_ / d / "report.html"), ReadText(root_ / "one" / "report.html")) << d;
  }
  const json c = json::parse(ReadText(root_ / "one" / "campaign.json"));
  EXPECT_EQ(c["runs"], 16);
  EXPECT_EQ(c["cells"].size(), 4u);
  // Each cell's runs per controller: 2; the tilt-limited cells crash every run.
  for (const json& cell : c["cells"]) {
    const bool tilt_limited = cell["values"]["simulation.max_tilt_deg"] == 0.5;
    for (const char* ctl : {"arc-lmi", "drc"}) {
      EXPECT_EQ(cell["controllers"][ctl]["runs"], 2);
      EXPECT_EQ(cell["controllers"][ctl]["outcomes"]["crashed"]["count"], tilt_limited ? 2 : 0);
    }
  }
  // The certified bound (2.40): every run of both controllers checked it (the crashed ones up to
  // the crash); campaign.json counts the rows that left it, and the command says so.
  for (const char* ctl : {"arc-lmi", "drc"}) {
    std::size_t outside = 0;
    for (int run = 0; run < 16; ++run) {
      const auto row = RowOf(root_ / "one" / "runs.csv", run);
      if (row.at("controller") != ctl) continue;
      ASSERT_FALSE(row.at("channels_outside_bound").empty()) << run;
      outside += std::stoi(row.at("channels_outside_bound")) > 0 ? 1 : 0;
    }
    const json& b = c["overall"][ctl]["certified_bound"];
    EXPECT_EQ(b["runs_checked"], 8) << ctl;
    EXPECT_EQ(b["runs_outside"], outside) << ctl;
    EXPECT_NE(one.out.find(std::string(ctl) + " " + std::to_string(outside) + " of 8 runs outside"),
              std::string::npos)
        << one.out;
  }
  EXPECT_NE(one.out.find("certified bound (2.40): "), std::string::npos) << one.out;
  // The failures and the worst are kept with their full outputs.
  ASSERT_FALSE(c["kept_runs"].empty());
  for (const json& k : c["kept_runs"]) {
    const fs::path d = root_ / "one" / k["dir"].get<std::string>();
    EXPECT_TRUE(fs::exists(d / "log.csv")) << d;
    EXPECT_TRUE(fs::exists(d / "report.html")) << d;
    EXPECT_TRUE(fs::exists(d / "mission.yaml")) << d;
  }
}

// Starts `arclmi ARGS...` without waiting; its output goes to `log`.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<std::string> all = {ARCLMI_CLI_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ARCLMI_CLI_PATH, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// Complete rows in DIR's journals.
std::size_t JournalRows(const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::is_directory(dir / "journal")) return 0;
  for (const auto& e : fs::directory_iterator(dir / "journal")) {
    const std::string t = ReadText(e.path());
    const std::size_t lines = std::count(t.begin(), t.end(), '\n');
    n += lines > 0 ? lines - 1 : 0;
  }
  return n;
}

TEST_F(CampaignCli, KilledAndResumedGivesTheSameRuns) {
  const auto ref = Run("ref", "--jobs 2");
  ASSERT_EQ(ref.exit_code, 0) << ref.out;
  // SIGKILL while the workers fly (a few rows in), then the same command again.
  const fs::path dir = root_ / "killed";
  const pid_t pid = Spawn({"campaign", "run", file_.string(), "--out", dir.string(), "--jobs", "2"},
                          root_ / "killed.log");
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (JournalRows(dir) < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status))
      << "the campaign ended before it was killed: " << ReadText(root_ / "killed.log");
  const std::size_t before = JournalRows(dir);
  ASSERT_LT(before, 16u);
  EXPECT_FALSE(fs::exists(dir / "runs.csv"));
  // The workers died with the parent: the resume gets the directory's lock.
  const auto resumed = Run("killed", "--jobs 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("already in"), std::string::npos) << resumed.out;
  EXPECT_EQ(WithoutTiming(ReadText(dir / "runs.csv")),
            WithoutTiming(ReadText(root_ / "ref" / "runs.csv")));
  EXPECT_EQ(ReadText(dir / "campaign.json"), ReadText(root_ / "ref" / "campaign.json"));
  EXPECT_EQ(ReadText(dir / "report.html"), ReadText(root_ / "ref" / "report.html"));
  // Started once more, nothing is left to fly.
  const auto again = Run("killed", "--jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("(16 already in"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find(", 0 now)"), std::string::npos) << again.out;
}

// The fields of runs.csv's row `run` by column name.
std::map<std::string, std::string> RowOf(const fs::path& runs_csv, int run) {
  std::istringstream in(ReadText(runs_csv));
  std::string header, line;
  std::getline(in, header);
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::string cur;
    bool q = false;
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (q && l[i] == '"' && i + 1 < l.size() && l[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (l[i] == '"') {
        q = !q;
      } else if (l[i] == ',' && !q) {
        f.push_back(cur);
        cur.clear();
      } else {
        cur += l[i];
      }
    }
    f.push_back(cur);
    return f;
  };
  const auto cols = split(header);
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (std::stoi(f[0]) != run) continue;
    std::map<std::string, std::string> m;
    for (std::size_t i = 0; i < cols.size(); ++i) m[cols[i]] = f[i];
    return m;
  }
  return {};
}

TEST_F(CampaignCli, ReplayReproducesRowsToTheLastDigit) {
  const auto r = Run("c", "--jobs 2 --keep-worst 0 --keep-failures 0");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // Runs 0 (arc-lmi, no wind), 5 (drc, tilt-limited: crashed), 9 and 14 (4 m/s, drawn direction).
  for (int run : {0, 5, 9, 14}) {
    const fs::path out = root_ / ("replay-" + std::to_string(run));
    const auto rep = RunCli("campaign replay " + Q(root_ / "c") + " --run " + std::to_string(run) +
                            " --out " + Q(out) + " --no-plots");
    EXPECT_EQ(rep.exit_code, 0) << rep.out;
    EXPECT_NE(rep.out.find("reproduced"), std::string::npos) << rep.out;
    // summary.json against the row, number for number.
    const auto row = RowOf(root_ / "c" / "runs.csv", run);
    ASSERT_FALSE(row.empty());
    const json s = json::parse(ReadText(out / "summary.json"));
    EXPECT_EQ(s["status"].get<std::string>(), row.at("status")) << run;
    for (const char* k :
         {"max_position_error_m", "rms_position_error_m", "max_altitude_error_m",
          "max_rotor_speed_ratio", "max_tilt_deg", "mass_estimate_final_kg", "sim_time_s"}) {
      EXPECT_EQ(s[k].get<double>(), std::stod(row.at(k))) << run << " " << k;
    }
    if (run == 5) {
      EXPECT_EQ(row.at("status"), "crashed");
      EXPECT_EQ(s["stop"], "attitude-limit");
      EXPECT_EQ(s["time_s"].get<double>(), std::stod(row.at("time_s")));
    }
    // mission.yaml alone flies the same flight (`arclmi run` of it).
    const auto alone = RunCli("run " + Q(out / "mission.yaml") + " --out " + Q(out / "again") +
                              " --no-plots --no-report");
    const json a = json::parse(ReadText(out / "again" / "summary.json"));
    EXPECT_EQ(a["max_position_error_m"], s["max_position_error_m"]) << alone.out;
    EXPECT_EQ(a["status"], s["status"]);
  }
  EXPECT_EQ(
      RunCli("campaign replay " + Q(root_ / "c") + " --run 16 --out " + Q(root_ / "x")).exit_code,
      2);
}

// A model 10 times lighter than the vehicle is built and flown (the projection bounds follow the
// model, issue 10 item 5; a fixed 1.2 .. 2.0 kg mass box made it an `error` row, "the flight
// threw"): its row has a flown status and the reason, and the replay reproduces it.
TEST_F(CampaignCli, AModelTenTimesLighterThanTheVehicleIsFlownAndReplayed) {
  std::ofstream(file_) << R"(campaign:
  name: cli-model
  mission: package-delivery
  seed: 5
  runs: 1
  grid:
    controller.model.mass_factor: [1.0, 0.1]
)";
  const auto r = Run("c", "--jobs 1 --keep-worst 0");
  ASSERT_TRUE(fs::exists(root_ / "c" / "campaign.json")) << r.out;
  ASSERT_TRUE(fs::exists(root_ / "c" / "report.html")) << r.out;
  const auto flown = RowOf(root_ / "c" / "runs.csv", 0);
  const auto light = RowOf(root_ / "c" / "runs.csv", 1);
  ASSERT_FALSE(light.empty());
  EXPECT_EQ(flown.at("status"), "completed") << r.out;
  const std::string status = light.at("status");
  EXPECT_TRUE(status == "completed" || status == "unfinished" || status == "crashed") << status;
  EXPECT_FALSE(light.at("reason").empty());
  const auto rep = RunCli("campaign replay " + Q(root_ / "c") + " --run 1 --out " +
                          Q(root_ / "replay") + " --no-plots");
  EXPECT_NE(rep.out.find("reproduced"), std::string::npos) << rep.out;
  EXPECT_TRUE(fs::exists(root_ / "replay" / "mission.yaml")) << rep.out;
}

TEST_F(CampaignCli, BrokenCampaignFilesAreRefusedBeforeAnythingFlies) {
  const std::string head = "campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 1\n";
  const std::pair<std::string, std::string> cases[] = {
      {head + "  grid:\n    wind.constant.sped_mps: [1]\n", "c.yaml:6:30"},
      {head + "  vary:\n    payload.mass_kg: {normal: [0.3, 0.1], min: 0.4, max: 0.2}\n",
       "min 0.4 > max 0.2"},
      {head + "  grid:\n    payload.mass_kg: [heavy]\n", "expected a number"},
      {"campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 0\n", "campaign.runs"},
      {"campaign:\n  mission: no-such.yaml\n  seed: 1\n  runs: 1\n", "no such mission file"},
  };
  for (const auto& [text, expect] : cases) {
    std::ofstream(file_) << text;
    const auto r = Run("out");
    EXPECT_EQ(r.exit_code, 3) << r.out;
    EXPECT_NE(r.out.find(expect), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(root_ / "out")) << "written before the file was checked";
    const auto check = RunCli("campaign check " + Q(file_));
    EXPECT_EQ(check.exit_code, 3) << check.out;
    EXPECT_NE(check.out.find(expect), std::string::npos) << check.out;
  }
  std::ofstream(file_) << kCampaign;
  const auto check = RunCli("campaign check " + Q(file_));
  EXPECT_EQ(check.exit_code, 0) << check.out;
  EXPECT_NE(check.out.find("16 runs = 4 grid cells x 2 draws x 2 controllers (arc-lmi, drc)"),
            std::string::npos)
      << check.out;
}

TEST_F(CampaignCli, ADirectoryThatIsNotThisCampaignsIsRefused) {
  // Someone else's files: refused, untouched.
  fs::create_directories(root_ / "mine");
  std::ofstream(root_ / "mine" / "notes.txt") << "keep me";
  auto r = Run("mine");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("not empty"), std::string::npos) << r.out;
  EXPECT_EQ(ReadText(root_ / "mine" / "notes.txt"), "keep me");
  EXPECT_EQ(std::distance(fs::directory_iterator(root_ / "mine"), fs::directory_iterator()), 1);

  // A changed campaign file: refused unless --restart, which flies it from the start.
  ASSERT_EQ(Run("c", "--jobs 2 --keep-worst 0").exit_code, 0);
  const std::string before = ReadText(root_ / "c" / "runs.csv");
  std::string text = kCampaign;
  text.replace(text.find("seed: 11"), 8, "seed: 12");
  std::ofstream(file_) << text;
  r = Run("c", "--jobs 2");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--restart"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("seed: 11"), std::string::npos) << r.out;  // the difference is shown
  EXPECT_EQ(ReadText(root_ / "c" / "runs.csv"), before);
  r = Run("c", "--jobs 2 --restart --keep-worst 0");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("(0 already in"), std::string::npos) << r.out;
  EXPECT_NE(WithoutTiming(ReadText(root_ / "c" / "runs.csv")), WithoutTiming(before));

  // Another shard into a shard's directory, and shards that do not make a campaign.
  ASSERT_EQ(Run("s1", "--shard 1/2 --jobs 1").exit_code, 0);
  EXPECT_EQ(Run("s1", "--shard 2/2 --jobs 1").exit_code, 2);
  r = RunCli("campaign merge " + Q(root_ / "s1") + " --out " + Q(root_ / "m"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("shard 2/2 is missing"), std::string::npos) << r.out;
  r = RunCli("campaign merge " + Q(root_ / "s1") + " " + Q(root_ / "s1") + " --out " +
             Q(root_ / "m"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("both shard 1/2"), std::string::npos) << r.out;
}

// The output contract (README "Output directories") for campaigns: a campaign directory is never
// `/`, the home directory, the campaign file's directory or an ancestor of these; `replay --out`
// is a run directory like `arclmi run --out`: a user's directory is refused and left
// byte-identical, the campaign directory too, and a replay into its own earlier results
// replaces them (mission.yaml is committed with the results and listed in the manifest).
TEST_F(CampaignCli, TheOutputContractHoldsForCampaignsAndReplays) {
  auto r = Run("..");  // root_/..: the campaign file's directory's parent
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("input file"), std::string::npos) << r.out;
  r = RunCli("campaign run " + Q(file_) + " --out " + Q(root_));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = RunCli("campaign run " + Q(file_) + " --out /");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("root directory"), std::string::npos) << r.out;
  {
    const fs::path home = root_ / "home";
    fs::create_directories(home);  // empty: only the home rule refuses it
    const char* old = std::getenv("HOME");
    const std::string saved = old ? old : "";
    ::setenv("HOME", home.c_str(), 1);
    r = RunCli("campaign run " + Q(file_) + " --out " + Q(home));
    if (old)
      ::setenv("HOME", saved.c_str(), 1);
    else
      ::unsetenv("HOME");
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find("home directory"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_empty(home));
  }

  std::string text = kCampaign;
  text.replace(text.find("runs: 2"), 7, "runs: 1");
  text.replace(text.find("[12]"), 4, "[1]");
  std::ofstream(file_) << text;
  ASSERT_EQ(Run("c", "--jobs 1 --keep-worst 0 --keep-failures 0").exit_code, 0);
  const fs::path user = root_ / "user";
  fs::create_directories(user);
  std::ofstream(user / "mission.yaml") << "mine\n";
  r = RunCli("campaign replay " + Q(root_ / "c") + " --run 0 --no-plots --out " + Q(user));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(ReadText(user / "mission.yaml"), "mine\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(user), fs::directory_iterator()), 1);
  const std::string runs_before = ReadText(root_ / "c" / "runs.csv");
  r = RunCli("campaign replay " + Q(root_ / "c") + " --run 0 --no-plots --out " + Q(root_));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(ReadText(root_ / "c" / "runs.csv"), runs_before);
  const fs::path again = root_ / "replay";
  for (int i = 0; i < 2; ++i) {
    r = RunCli("campaign replay " + Q(root_ / "c") + " --run 0 --no-plots --no-report --out " +
               Q(again));
    EXPECT_EQ(r.exit_code, 0) << i << ": " << r.out;
  }
  const json manifest = json::parse(ReadText(again / "arclmi-manifest.json"));
  bool listed = false;
  for (const auto& f : manifest["files"]) listed = listed || f["path"] == "mission.yaml";
  EXPECT_TRUE(listed) << manifest.dump();
}

TEST_F(CampaignCli, SlurmArrayVariablesChooseTheShard) {
  ::setenv("SLURM_ARRAY_TASK_ID", "7", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "5", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  const auto s = Run("task", "--jobs 1");
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ASSERT_EQ(s.exit_code, 0) << s.out;
  EXPECT_NE(s.out.find("shard 3/4"), std::string::npos) << s.out;
  const json m = json::parse(ReadText(root_ / "task" / "campaign-manifest.json"));
  EXPECT_EQ(m["shard"], json::array({3, 4}));
  // Its rows are runs 2, 6, 10, 14.
  std::istringstream in(ReadText(root_ / "task" / "runs.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<int> runs;
  while (std::getline(in, line)) runs.push_back(std::stoi(line.substr(0, line.find(','))));
  EXPECT_EQ(runs, (std::vector<int>{2, 6, 10, 14}));
}

TEST(ShippedCampaigns, EveryFileChecksAndHasItsDocumentedSize) {
  // campaigns/*.yaml as docs/campaigns.md describes them (checked as `campaign run` checks them).
  const std::pair<const char*, const char*> expected[] = {
      {"delivery-wind-envelope", "432 runs = 144 grid cells x 3 draws x 1 controllers"},
      {"inspection-200-seeds", "200 runs = 200 grid cells x 1 draws x 1 controllers"},
      {"controllers-over-seeds", "150 runs = 1 grid cells x 50 draws x 3 controllers"},
      {"comparison-gust-9", "6 runs = 2 grid cells x 1 draws x 3 controllers"},
      {"delivery-payloads", "5 runs = 5 grid cells x 1 draws x 1 controllers"},
      {"inspection-100hz", "100 runs = 100 grid cells x 1 draws x 1 controllers"},
      {"sensors-delivery", "120 runs = 40 grid cells x 1 draws x 3 controllers"},
      {"sensors-delivery-ideal", "3 runs = 1 grid cells x 1 draws x 3 controllers"},
      {"sensors-inspection", "120 runs = 40 grid cells x 1 draws x 3 controllers"},
      {"sensors-inspection-ideal", "60 runs = 20 grid cells x 1 draws x 3 controllers"},
      {"survey-100-seeds", "100 runs = 100 grid cells x 1 draws x 1 controllers"},
      {"model-mismatch-delivery", "162 runs = 54 grid cells x 3 draws x 1 controllers"},
  };
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(ARCLMI_SOURCE_DIR) / "campaigns"))
    files += e.path().extension() == ".yaml" ? 1 : 0;
  EXPECT_EQ(files, std::size(expected));
  for (const auto& [name, size] : expected) {
    const fs::path file = fs::path(ARCLMI_SOURCE_DIR) / "campaigns" / (std::string(name) + ".yaml");
    const auto r = RunCli("campaign check " + Q(file));
    EXPECT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find(size), std::string::npos) << r.out;
  }
}

}  // namespace
