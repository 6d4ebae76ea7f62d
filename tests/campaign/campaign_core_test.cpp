// The campaign's pure core: seeds and draws, key paths, the campaign file, the plan (numbering,
// pairing, validation located in the file), the row, the statistics.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "arclmi/campaign/builtin_missions.hpp"
#include "arclmi/campaign/campaign_file.hpp"
#include "arclmi/campaign/key_path.hpp"
#include "arclmi/campaign/plan.hpp"
#include "arclmi/campaign/random.hpp"
#include "arclmi/campaign/run_row.hpp"
#include "arclmi/campaign/statistics.hpp"
#include "arclmi/campaign/summary.hpp"
#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/config/vehicle_file.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/runner/mission_runs.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::campaign {
namespace {

using config::ConfigError;
using config::YamlView;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

BaseMission Delivery() {
  return {"package-delivery.yaml", "package-delivery",
          ReadFile(std::string(ARCLMI_SOURCE_DIR) + "/scenarios/package-delivery.yaml")};
}

CampaignPlan Plan(const std::string& campaign, const BaseMission& mission = Delivery()) {
  return CampaignPlan::Build(ReadCampaignSpec(YamlView::LoadString(campaign, "c.yaml"), "c"),
                             mission);
}

// The ConfigError a campaign raises ("" if none).
std::string ErrorOf(const std::string& campaign) {
  try {
    (void)Plan(campaign);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// ------------------------------------------------------------------------------ random

TEST(CampaignRandom, WordsAreSplitMix64) {
  // The reference outputs of SplitMix64 (Steele, Lea, Flood 2014; Vigna's splitmix64.c) for the
  // state 1234567: DrawStream's k-th word is Mix64(key + k golden), the same sequence.
  constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL,
                                    9817491932198370423ULL, 4593380528125082431ULL,
                                    16408922859458223821ULL};
  for (std::uint64_t k = 0; k < 5; ++k)
    EXPECT_EQ(Mix64(1234567ULL + kGolden * (k + 1)), expected[k]) << k;
}

TEST(CampaignRandom, SeedsDependOnlyOnMasterAndSample) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t s = 0; s < 10000; ++s) seen.insert(SampleSeed(7, s));
  EXPECT_EQ(seen.size(), 10000u);                 // no collision among a campaign's samples
  EXPECT_NE(SampleSeed(7, 0), SampleSeed(8, 0));  // another master seed, another campaign
  EXPECT_EQ(SampleSeed(7, 123), SampleSeed(7, 123));
  DrawStream a(SampleSeed(7, 3), 0), b(SampleSeed(7, 3), 1), a2(SampleSeed(7, 3), 0);
  EXPECT_NE(a.NextWord(), b.NextWord());  // items draw from their own streams
  a2.NextWord();
  EXPECT_EQ(a.NextWord(), a2.NextWord());
}

TEST(CampaignRandom, OpenUnitIsUniformOnTheOpenInterval) {
  // 1e5 values: mean 1/2 and variance 1/12 within 5 standard errors, never 0 or 1.
  DrawStream s(42, 0);
  constexpr int kN = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double u = s.NextOpenUnit();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / kN, var = sum2 / kN - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / kN));
  EXPECT_NEAR(var, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / kN));
}

TEST(CampaignRandom, NormalQuantileInvertsTheCdf) {
  for (double x : {-5.0, -1.5, 0.0, 0.3, 2.0, 4.5}) {
    EXPECT_NEAR(StandardNormalQuantile(StandardNormalCdf(x)), x, 1e-9 * (1.0 + std::abs(x)));
  }
  EXPECT_NEAR(StandardNormalQuantile(0.975), kZ95, 1e-15);
}

// ------------------------------------------------------------------------------ key paths

TEST(CampaignKeyPath, ParsesKeysAndIndices) {
  const KeyPath p = KeyPath::Parse("waypoints[1].hold_s");
  ASSERT_EQ(p.steps().size(), 3u);
  EXPECT_EQ(p.steps()[0].key, "waypoints");
  EXPECT_EQ(*p.steps()[1].index, 1u);
  EXPECT_EQ(p.steps()[2].key, "hold_s");
  for (const char* bad : {"", ".a", "a.", "a..b", "[0]", "a[", "a[x]", "a[1]b", "a b", "a/b"}) {
    EXPECT_THROW((void)KeyPath::Parse(bad), std::invalid_argument) << bad;
  }
}

TEST(CampaignKeyPath, SetsCreatesAndRefuses) {
  YAML::Node root =
      YAML::Load("wind: {constant: {speed_mps: 1}}\nwaypoints: [{n_m: 1}, {n_m: 2}]\n");
  SetAtPath(root, KeyPath::Parse("wind.constant.speed_mps"), YAML::Node("3"));
  SetAtPath(root, KeyPath::Parse("wind.turbulence.seed"), YAML::Node("9"));
  SetAtPath(root, KeyPath::Parse("waypoints[1].n_m"), YAML::Node("7"));
  EXPECT_EQ(root["wind"]["constant"]["speed_mps"].Scalar(), "3");
  EXPECT_EQ(root["wind"]["turbulence"]["seed"].Scalar(), "9");
  EXPECT_EQ(root["waypoints"][1]["n_m"].Scalar(), "7");
  EXPECT_EQ(root["waypoints"][0]["n_m"].Scalar(), "1");
  try {
    SetAtPath(root, KeyPath::Parse("waypoints[5].n_m"), YAML::Node("1"));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoints has 2 elements"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(SetAtPath(root, KeyPath::Parse("wind.constant.speed_mps.x"), YAML::Node("1")),
               std::invalid_argument);
  EXPECT_TRUE(PathsOverlap("wind.constnt", "wind.constnt.speed_mps"));
  EXPECT_TRUE(PathsOverlap("waypoints[1].hold_s", "waypoints[1]"));
  EXPECT_FALSE(PathsOverlap("wind.constant", "wind.constant_x"));
  EXPECT_FALSE(PathsOverlap("", "wind"));
}

TEST(CampaignKeyPath, ShortestNumberReadsBackExactly) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -0.0, 1.282, 0.30000000000000004}) {
    const std::string s = config::ShortestNumber(v);
    EXPECT_EQ(std::stod(s), v) << s;
  }
  EXPECT_EQ(config::ShortestNumber(0.1), "0.1");
}

TEST(CampaignKeyPath, VehicleYamlReadsBackBitForBit) {
  vehicle::QuadrotorParams p = vehicle::IrisTable31();
  p.mass_kg = 1.0 / 3.0;
  p.ixz_kgm2 = 1.2345678901234567e-4;
  p.drag_frame = vehicle::DragFrame::kBody;
  const config::VehicleFile back =
      config::ReadVehicle(YamlView::FromNode(config::VehicleYaml("mine", p), "v"));
  EXPECT_EQ(back.name, "mine");
  EXPECT_EQ(back.params.mass_kg, p.mass_kg);
  EXPECT_EQ(back.params.ixz_kgm2, p.ixz_kgm2);
  EXPECT_EQ(back.params.k_t_ns2, p.k_t_ns2);
  EXPECT_EQ(back.params.omega_max_radps, p.omega_max_radps);
  EXPECT_EQ(back.params.drag_frame, p.drag_frame);
  EXPECT_EQ(back.params.rotor_reaction_torque, p.rotor_reaction_torque);
}

// ------------------------------------------------------------------------------ the plan

constexpr const char* kGridCampaign = R"(campaign:
  mission: package-delivery
  controllers: [arc-lmi, drc]
  seed: 7
  runs: 3
  grid:
    wind.constant.speed_mps: [0, 2, 4]
    wind.constant.from_deg: [0, 90]
  vary:
    payload.mass_kg: {uniform: [0.1, 0.5]}
    vehicle.mass_kg: {normal: [1.282, 0.05], min: 1.2, max: 1.35}
    wind.turbulence.model: {choice: [none, dryden]}
    wind.turbulence.seed: seed
)";

TEST(CampaignPlan, NumbersCellsSamplesAndControllers) {
  const CampaignPlan plan = Plan(kGridCampaign);
  EXPECT_EQ(plan.cell_count(), 6u);
  EXPECT_EQ(plan.sample_count(), 18u);
  EXPECT_EQ(plan.run_count(), 36u);
  EXPECT_EQ(plan.controllers(), (std::vector<std::string>{"arc-lmi", "drc"}));
  // run = (cell * runs + replicate) * controllers + controller; the last axis fastest.
  const RunCoordinates c = plan.Locate(29);
  EXPECT_EQ(c.controller, 1u);
  EXPECT_EQ(c.sample, 14u);
  EXPECT_EQ(c.cell, 4u);
  EXPECT_EQ(c.replicate, 2u);
  EXPECT_EQ(plan.CellIndices(4), (std::vector<std::size_t>{2, 0}));
  EXPECT_THROW((void)plan.Locate(36), std::out_of_range);
}

TEST(CampaignPlan, ControllersShareTheirDrawsAndDrawsStayInTheirSupport) {
  const CampaignPlan plan = Plan(kGridCampaign);
  std::set<std::string> models;
  for (std::uint64_t run = 0; run < plan.run_count(); run += 2) {
    const RunValues a = plan.Values(run), b = plan.Values(run + 1);
    ASSERT_EQ(a.drawn.size(), 4u);
    for (std::size_t i = 0; i < a.drawn.size(); ++i)
      EXPECT_EQ(NodeText(a.drawn[i]), NodeText(b.drawn[i]));
    EXPECT_EQ(a.sample_seed, SampleSeed(7, run / 2));
    const double payload = std::stod(a.drawn[0].Scalar()), mass = std::stod(a.drawn[1].Scalar());
    EXPECT_GE(payload, 0.1);
    EXPECT_LE(payload, 0.5);
    EXPECT_GE(mass, 1.2);
    EXPECT_LE(mass, 1.35);
    models.insert(a.drawn[2].Scalar());
    EXPECT_LE(std::stoull(a.drawn[3].Scalar()), kMaxDrawnSeed);
  }
  EXPECT_EQ(models, (std::set<std::string>{"none", "dryden"}));
  // The same run, asked again (another job, another shard), draws the same values.
  EXPECT_EQ(NodeText(plan.MissionTree(plan.Values(17))),
            NodeText(plan.MissionTree(plan.Values(17))));
}

TEST(CampaignPlan, TruncatedNormalMatchesItsDistribution) {
  // normal(0, 1) truncated to [0, inf): the half-normal, mean sqrt(2/pi), median Phi^-1(0.75).
  const CampaignPlan plan = Plan(R"(campaign:
  mission: package-delivery
  seed: 1
  runs: 4000
  vary:
    wind.constant.speed_mps: {normal: [0, 1], min: 0}
)");
  std::vector<double> v;
  for (std::uint64_t r = 0; r < plan.run_count(); ++r)
    v.push_back(std::stod(plan.Values(r).drawn[0].Scalar()));
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  const OrderSummary s = Summarise(v);
  EXPECT_GE(s.min, 0.0);
  const double sd_mean = std::sqrt((1.0 - 2.0 / M_PI) / 4000.0);
  EXPECT_NEAR(mean, std::sqrt(2.0 / M_PI), 5.0 * sd_mean);
  EXPECT_NEAR(s.median, StandardNormalQuantile(0.75), 0.05);
}

TEST(CampaignPlan, MissionTreeReadsBackAsTheSameFlight) {
  // The run's mission tree written as a file and read again flies exactly as the run's flight:
  // every drawn double survives the text (shortest exact form).
  const CampaignPlan plan = Plan(kGridCampaign);
  const RunValues v = plan.Values(23);
  YAML::Emitter out;
  out << plan.MissionTree(v);
  const config::MissionFile file =
      config::ReadMissionFile(YamlView::LoadString(out.c_str(), "mission.yaml"));
  ASSERT_EQ(file.flights.size(), 1u);
  const scenario::FlightConfig a = file.flights[0], b = plan.Flight(v);
  EXPECT_EQ(a.plant.mass_kg, std::stod(v.drawn[1].Scalar()));
  EXPECT_EQ(a.payload->mass_kg, std::stod(v.drawn[0].Scalar()));
  EXPECT_EQ(a.controller, "drc");
  EXPECT_EQ(a.wind.constant.speed_mps, 2.0);  // cell 3 = (speed index 1, direction index 1)
  EXPECT_EQ(a.wind.constant.from_deg, 90.0);
  nlohmann::json ja = scenario::SummaryJson(scenario::FlyMission(a)),
                 jb = scenario::SummaryJson(scenario::FlyMission(b));
  for (auto* j : {&ja, &jb}) {
    j->erase("wall_time_s");
    j->erase("cpu_time_s");
  }
  EXPECT_EQ(ja, jb);
}

// The turbulence's sample period is a key path like any other mission-file key, validated by the
// mission-file parser.
TEST(CampaignPlan, TheTurbulenceSamplePeriodIsAKeyPath) {
  const std::string head = "campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 1\n"
                           "  grid:\n    wind.turbulence.model: [dryden]\n";
  const CampaignPlan plan = Plan(head + "    wind.turbulence.sample_period_s: [0, 0.02]\n");
  ASSERT_EQ(plan.run_count(), 2u);
  EXPECT_EQ(plan.Flight(plan.Values(0)).wind.turbulence_sample_period_s, 0.0);
  EXPECT_EQ(plan.Flight(plan.Values(1)).wind.turbulence_sample_period_s, 0.02);
  const std::string e = ErrorOf(head + "    wind.turbulence.sample_period_s: [0.5]\n");
  EXPECT_NE(e.find("wind.turbulence.sample_period_s"), std::string::npos) << e;
  EXPECT_NE(e.find("[s]"), std::string::npos) << e;
}

// controller.model.* key paths (the controller's own model, docs/missions.md): without a model
// they give keys over the flown vehicle; a named model is expanded first; each is validated
// by the mission-file parser and located in the campaign file.
TEST(CampaignPlan, ControllerModelKeyPathsSetTheModelNotTheVehicle) {
  const std::string head = "campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 1\n";
  const CampaignPlan plan = Plan(head +
                                 "  grid:\n    controller.model.mass_kg: [1.0, 1.6]\n"
                                 "    controller.model.drag_factor: [0.7, 1.3]\n");
  ASSERT_EQ(plan.run_count(), 4u);
  const scenario::FlightConfig f = plan.Flight(plan.Values(3));
  EXPECT_EQ(f.controller_model.mass_kg, 1.6);
  EXPECT_EQ(f.controller_model.k_s_kg_per_m, 0.25 * 1.3);
  EXPECT_EQ(f.plant.mass_kg, vehicle::IrisTable31().mass_kg);  // the flown vehicle unchanged
  EXPECT_EQ(f.plant.k_s_kg_per_m, 0.25);
  EXPECT_EQ(f.controller_model.ixx_kgm2, f.plant.ixx_kgm2);

  // A named model (controller.model: iris) is expanded before a key is written under it.
  const BaseMission named{"m.yaml", "m",
                          "vehicle: {name: v, mass_kg: 1.0, g_mps2: 9.81, ixx_kgm2: 4.856e-3, "
                          "iyy_kgm2: 4.856e-3, izz_kgm2: 8.801e-3, ixz_kgm2: 2.428e-4, "
                          "i_r_kgm2: 8.801e-5, k_t_ns2: 1.733e-5, b_nms2: 1.140e-7, "
                          "l_phi_f_m: 0.222, l_phi_b_m: 0.206, l_theta_f_m: 0.130, "
                          "l_theta_b_m: 0.136, k_s_kg_per_m: 0.2, k_u_kg_per_m: 0.25, "
                          "k_m_per_s: 20, omega_min_radps: 0, omega_max_radps: 750}\n"
                          "controller: {model: iris}\n"
                          "waypoints:\n  - {n_m: 1, e_m: 0, h_m: 10}\n"};
  const CampaignPlan p2 = Plan(head + "  grid:\n    controller.model.inertia_factor: [1.3]\n", named);
  const scenario::FlightConfig g = p2.Flight(p2.Values(0));
  EXPECT_EQ(g.controller_model.mass_kg, vehicle::IrisTable31().mass_kg);  // iris's, not v's
  EXPECT_EQ(g.controller_model.k_s_kg_per_m, 0.25);
  EXPECT_EQ(g.controller_model.ixx_kgm2, vehicle::IrisTable31().ixx_kgm2 * 1.3);
  EXPECT_EQ(g.plant.mass_kg, 1.0);

  // Validated like every key path: located at the value, with the parser's words.
  std::string e = ErrorOf(head + "  grid:\n    controller.model.mas_kg: [1.0]\n");
  EXPECT_NE(e.find("c.yaml:6:31"), std::string::npos) << e;
  EXPECT_NE(e.find("mass_kg"), std::string::npos) << e;
  e = ErrorOf(head + "  vary:\n    controller.model.mass_factor: {uniform: [0.5, 11]}\n");
  EXPECT_NE(e.find("controller.model.mass_factor"), std::string::npos) << e;
  EXPECT_NE(e.find("0 < value <= 10"), std::string::npos) << e;
}

TEST(CampaignPlan, BuiltInMissionsHaveTheirFiles) {
  for (const scenario::BuiltInMission& m : scenario::BuiltInMissions()) {
    const auto text = BuiltInMissionText(m.name);
    ASSERT_TRUE(text.has_value()) << m.name;
    EXPECT_EQ(*text, ReadFile(std::string(ARCLMI_SOURCE_DIR) + "/scenarios/" + m.name + ".yaml"));
  }
  EXPECT_FALSE(BuiltInMissionText("manipulator").has_value());
}

TEST(CampaignPlan, BrokenCampaignsAreRefusedAndLocated) {
  struct Case {
    std::string text, expect_a, expect_b;
  };
  const std::string head = "campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 2\n";
  const Case cases[] = {
      // an unknown key path, located at its value, with the parser's suggestion
      {head + "  grid:\n    wind.constnt.speed_mps: [1, 2]\n", "c.yaml:6:30: campaign.grid",
       "did you mean 'constant'"},
      {head + "  vary:\n    payload.mas_kg: {uniform: [0.1, 0.2]}\n", "c.yaml:6:21", "mass_kg"},
      // a distribution with min > max, a uniform's low end above its high end
      {head + "  vary:\n    payload.mass_kg: {normal: [0.3, 0.1], min: 0.5, max: 0.2}\n",
       "campaign.vary.payload.mass_kg.min", "min 0.5 > max 0.2"},
      {head + "  vary:\n    payload.mass_kg: {uniform: [0.5, 0.1]}\n",
       "campaign.vary.payload.mass_kg.uniform", "low end 0.5 > high end 0.1"},
      // a grid value that is not a number where one is needed, located at that value
      {head + "  grid:\n    wind.constant.speed_mps: [1, fast]\n", "c.yaml:6:34",
       "expected a number"},
      // a value out of the key's range, drawn at an extreme
      {head + "  vary:\n    payload.mass_kg: {uniform: [-0.2, 0.5]}\n", "drawn value",
       "allowed: value >= 0 [kg]"},
      // zero runs, no mission, an unknown controller, an unknown distribution
      {"campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 0\n", "campaign.runs",
       "1 <= value"},
      {"campaign:\n  seed: 1\n  runs: 1\n", "campaign.mission", "missing"},
      {head + "  controllers: [arc-lmi, pid]\n", "c.yaml:5:26", "arc-lmi"},
      {head + "  vary:\n    payload.mass_kg: {beta: [1, 2]}\n", "payload.mass_kg",
       "uniform, normal or choice"},
      {head + "  vary:\n    payload.mass_kg: random\n", "payload.mass_kg", "seed"},
      {head + "  grid:\n    payload.mass_kg: []\n", "payload.mass_kg", "at least one"},
      {head + "  grid:\n    wind..x: [1]\n", "campaign.grid", "key path"},
      {head + "  grid:\n    payload.mass_kg: [0.1]\n  vary:\n    payload.mass_kg: seed\n",
       "payload.mass_kg", "gridded or drawn"},
      {head + "  grid:\n    waypoints[9].hold_s: [1]\n", "waypoints[9]", "4 elements"},
      {head + "  cells: 3\n", "campaign", "unknown key 'cells'"},
      {head + "  grid:\n    a.b: [1]\n    a.b: [2]\n", "c.yaml:7:5", "duplicate key 'a.b'"},
      {head + "  grid:\n    wind.constant.speed_mps: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n"
              "    wind.constant.from_deg: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n"
              "    payload.mass_kg: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]\n"
              "    start.h_m: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19,"
              " 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39,"
              " 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59,"
              " 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79,"
              " 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99,"
              " 100]\n"
              "    start.n_m: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n"
              "    start.e_m: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n",
       "campaign.runs", "more than 10000000 runs"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(c.text);
    ASSERT_FALSE(e.empty()) << "accepted:\n" << c.text;
    EXPECT_NE(e.find(c.expect_a), std::string::npos) << e << "\n--- for:\n" << c.text;
    EXPECT_NE(e.find(c.expect_b), std::string::npos) << e << "\n--- for:\n" << c.text;
  }
}

TEST(CampaignPlan, ArcLmiControllersFlyAndUnknownOnesAreRefusedWithTheRegistrysNames) {
  // An unknown name is refused with the registry's list of names.
  const std::string head = "campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 1\n";
  // The ARC-LMI cascade's three fly the shipped delivery; the baselines do not yet: its
  // controller section holds the cascade's design values, which a campaign keeps.
  const std::vector<std::string> kArcLmiNames = {"arc-lmi", "direct-adaptive", "drc"};
  std::string all;
  for (const std::string& name : kArcLmiNames)
    all += (all.empty() ? "" : ", ") + name;
  const CampaignPlan plan = Plan(head + "  controllers: [" + all + "]\n");
  EXPECT_EQ(plan.controllers(), kArcLmiNames);
  for (std::uint64_t r = 0; r < plan.run_count(); ++r)
    EXPECT_EQ(plan.Flight(plan.Values(r)).controller, kArcLmiNames[r]);
  const std::string e = ErrorOf(head + "  controllers: [" + all + ", not-registered]\n");
  EXPECT_NE(e.find("not-registered"), std::string::npos) << e;
  EXPECT_NE(e.find("(allowed: " + controllers::ControllerNameList() + ")"), std::string::npos) << e;
}

TEST(CampaignPlan, DefaultControllersAreTheMissions) {
  const std::string comparison =
      ReadFile(std::string(ARCLMI_SOURCE_DIR) + "/scenarios/controller-comparison.yaml");
  const CampaignPlan plan =
      Plan("campaign:\n  mission: x\n  seed: 1\n  runs: 1\n", {"x.yaml", "x", comparison});
  EXPECT_EQ(plan.controllers(), (std::vector<std::string>{"arc-lmi", "direct-adaptive", "drc"}));
  EXPECT_EQ(plan.mission_name(), "controller-comparison");
}

// ------------------------------------------------------------------------------ rows

TEST(CampaignRow, CsvQuotingRoundTrips) {
  const std::vector<std::string> fields = {"a", "b,c", "say \"hi\"", "", " lead", "x"};
  std::vector<std::string> quoted;
  for (const auto& f : fields) quoted.push_back(CsvField(f));
  EXPECT_EQ(SplitCsvLine(CsvLine(quoted)), fields);
}

TEST(CampaignRow, AnInvalidDrawIsARowNamingKeyAndValue) {
  // A normal without bounds on a mass draws negative values: those runs are `invalid` rows.
  const CampaignPlan plan = Plan(R"(campaign:
  mission: package-delivery
  seed: 3
  runs: 40
  vary:
    payload.mass_kg: {normal: [0.0, 0.3]}
  grid:
    simulation.duration_s: [0.01]
)");
  int invalid = 0;
  for (std::uint64_t r = 0; r < plan.run_count(); ++r) {
    const double m = std::stod(plan.Values(r).drawn[0].Scalar());
    if (m >= 0.0) continue;
    const FlownRun row = FlyRun(plan, r);
    EXPECT_EQ(row.status, "invalid");
    EXPECT_NE(row.row.find("payload.mass_kg = " + plan.Values(r).drawn[0].Scalar()),
              std::string::npos)
        << row.row;
    ++invalid;
    if (invalid == 3) break;
  }
  EXPECT_EQ(invalid, 3);
}

TEST(CampaignRow, EveryOutcomeIsItsOwnStatusWithItsReasonAndFraction) {
  // Issue 10 item 6 in a campaign: 3 s of the delivery does not reach waypoint 1 (unfinished),
  // 3 kg cannot hover (infeasible), a 0.5 deg attitude limit crashes at the first manoeuvre, and
  // the whole delivery completes.
  const CampaignPlan plan = Plan(R"(campaign:
  mission: package-delivery
  seed: 3
  runs: 1
  grid:
    simulation.duration_s: [3, 60]
    payload.mass_kg: [0.5, 3]
    simulation.max_tilt_deg: [90, 0.5]
)");
  ASSERT_EQ(plan.run_count(), 8u);
  const std::vector<std::string> cols = RowColumns(plan);
  auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  RunTable t(plan);
  std::map<std::string, int> seen;
  for (std::uint64_t r = 0; r < plan.run_count(); ++r) {
    const RunValues v = plan.Values(r);
    const double duration = std::stod(v.grid[0].Scalar()), payload = std::stod(v.grid[1].Scalar()),
                 tilt = std::stod(v.grid[2].Scalar());
    const FlownRun row = FlyRun(plan, r);
    const std::vector<std::string> f = SplitCsvLine(row.row);
    ASSERT_EQ(f.size(), cols.size());
    EXPECT_EQ(f[column("status")], row.status);
    EXPECT_EQ(f[column("completed")], row.status == "completed" ? "true" : "false") << row.row;
    const std::string& reason = f[column("reason")];
    if (payload == 3.0) {
      EXPECT_EQ(row.status, "infeasible") << row.row;
      EXPECT_NE(reason.find("hover trim"), std::string::npos) << reason;
      EXPECT_EQ(f[column("max_position_error_m")], "");  // nothing flown: no metric
    } else if (tilt == 0.5) {
      EXPECT_EQ(row.status, "crashed") << row.row;
      EXPECT_NE(f[column("time_s")], "");
      EXPECT_NE(reason.find("tilt"), std::string::npos) << reason;
    } else if (duration == 3.0) {
      EXPECT_EQ(row.status, "unfinished") << row.row;
      EXPECT_EQ(reason.rfind("waypoint 1 of 4 not reached; closest ", 0), 0u) << reason;
    } else {
      EXPECT_EQ(row.status, "completed") << row.row;
    }
    ++seen[row.status];
    t.Add(f);
  }
  EXPECT_EQ(seen, (std::map<std::string, int>{
                      {"completed", 1}, {"unfinished", 1}, {"crashed", 2}, {"infeasible", 4}}));
  const nlohmann::json g = CampaignSummaryJson(plan, t, {})["overall"]["arc-lmi"];
  for (const auto& [status, n] : seen) {
    const nlohmann::json& o = g["outcomes"][status];
    EXPECT_EQ(o["count"], n) << status;
    EXPECT_DOUBLE_EQ(o["fraction"].get<double>(), n / 8.0) << status;
    const Interval w = WilsonInterval(n, 8);
    EXPECT_EQ(o["wilson95"][0].get<double>(), w.lo) << status;
    EXPECT_EQ(o["wilson95"][1].get<double>(), w.hi) << status;
  }
}

// Issue 12: a campaign whose controllers are the baselines flies a mission written with
// ARC-LMI design values. Every shipped mission file x every registered controller, a short run
// each: the plan builds, no run is invalid, and each run's mission holds the design values its
// controller accepts (the ARC-LMI's kept for the ARC-LMI family, left out for the others).
TEST(CampaignPlan, EveryShippedMissionFliesWithEveryRegisteredController) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const char* dir : {"scenarios", "examples"}) {
    for (const auto& e : fs::directory_iterator(fs::path(ARCLMI_SOURCE_DIR) / dir)) {
      const std::string text = ReadFile(e.path().string());
      if (e.path().extension() == ".yaml" && text.find("\nwaypoints:") != std::string::npos)
        files.push_back(e.path());
      else if (e.path().extension() == ".yaml" && text.find("\nreference:") != std::string::npos)
        files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 4u);  // the three scenarios and the survey example
  std::string list;
  for (const std::string& name : controllers::ControllerNames()) list += (list.empty() ? "" : ", ") + name;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string campaign = "campaign:\n  mission: " + file.string() + "\n  controllers: [" +
                                 list + "]\n  seed: 1\n  runs: 1\n  grid:\n" +
                                 "    simulation.duration_s: [0.05]\n";
    const BaseMission mission{file.string(), file.stem().string(), ReadFile(file.string())};
    const CampaignPlan plan = Plan(campaign, mission);
    ASSERT_EQ(plan.run_count(), controllers::ControllerNames().size());
    const YAML::Node base = YAML::Load(mission.text);
    for (std::uint64_t r = 0; r < plan.run_count(); ++r) {
      const RunValues v = plan.Values(r);
      const std::string controller = plan.controllers()[v.at.controller];
      SCOPED_TRACE(controller);
      const YAML::Node section = plan.MissionTree(v)["controller"];
      EXPECT_EQ(section["type"].Scalar(), controller);
      const controllers::ControllerEntry& entry = controllers::RequireController(controller);
      std::size_t kept = 0, dropped = 0;
      if (base["controller"].IsMap()) {
        for (const auto& s : base["controller"]) {
          if (s.first.Scalar() == "type" || !s.second.IsMap()) continue;
          for (const auto& k : s.second) {
            const bool accepted = controllers::Accepts(entry, s.first.Scalar(), k.first.Scalar());
            const YAML::Node part = section[s.first.Scalar()];
            const bool defined = part.IsDefined() && part[k.first.Scalar()].IsDefined();
            EXPECT_EQ(defined, accepted) << s.first.Scalar() << "." << k.first.Scalar();
            if (accepted && defined) {
              EXPECT_EQ(part[k.first.Scalar()].Scalar(), k.second.Scalar());
            }
            ++(accepted ? kept : dropped);
          }
        }
      }
      const scenario::FlightConfig flight = plan.Flight(v);
      EXPECT_EQ(flight.controller, controller);
      EXPECT_EQ(flight.design_values.size(), kept);
      const FlownRun row = FlyRun(plan, r);
      EXPECT_TRUE(row.status == "completed" || row.status == "unfinished") << row.row;
    }
  }
  // Another controller's design values are left out; a key no controller has is kept, so that
  // the mission reader still refuses a misspelling.
  const YAML::Node written = config::ControllerSectionFor(
      YAML::Load("{type: arc-lmi, altitude: {gamma_c_m: 5, gama_c_m: 1}}"), "px4");
  EXPECT_EQ(written["type"].Scalar(), "px4");
  EXPECT_FALSE(written["altitude"]["gamma_c_m"].IsDefined());
  EXPECT_EQ(written["altitude"]["gama_c_m"].Scalar(), "1");
  const YAML::Node same = config::ControllerSectionFor(
      YAML::Load("{type: px4, altitude: {gamma_c_m: 5}}"), "arc-lmi");
  EXPECT_EQ(same["altitude"]["gamma_c_m"].Scalar(), "5");
  EXPECT_NE(ErrorOf("campaign:\n  mission: package-delivery\n  controllers: [px4]\n  seed: 1\n"
                    "  runs: 1\n  grid:\n    controller.altitude.gama_c_m: [1]\n"),
            "");
}

// ------------------------------------------------------------------------------ statistics

TEST(CampaignStatistics, WilsonIntervalMatchesItsFormula) {
  // k = 0 of 10: [0, z^2 / (n + z^2)] exactly; k = n: its mirror.
  const double z2 = kZ95 * kZ95;
  Interval w = WilsonInterval(0, 10);
  EXPECT_EQ(w.lo, 0.0);
  EXPECT_NEAR(w.hi, z2 / (10.0 + z2), 1e-15);
  w = WilsonInterval(10, 10);
  EXPECT_EQ(w.hi, 1.0);
  EXPECT_NEAR(w.lo, 10.0 / (10.0 + z2), 1e-15);
  // k = 5 of 10: symmetric about 1/2, half-width z sqrt(n/4 + z^2/4) / (n + z^2).
  w = WilsonInterval(5, 10);
  EXPECT_NEAR(w.lo + w.hi, 1.0, 1e-15);
  EXPECT_NEAR(w.hi - 0.5, kZ95 * std::sqrt(10.0 / 4.0 + z2 / 4.0) / (10.0 + z2), 1e-15);
  // The textbook example (Newcombe 1998, case 1): 81 of 263 -> 0.2553 .. 0.3662.
  w = WilsonInterval(81, 263);
  EXPECT_NEAR(w.lo, 0.2553, 5e-5);
  EXPECT_NEAR(w.hi, 0.3662, 5e-5);
  EXPECT_EQ(WilsonInterval(0, 0).hi, 1.0);
  EXPECT_THROW((void)WilsonInterval(3, 2), std::invalid_argument);
}

TEST(CampaignStatistics, QuantilesInterpolateOrderStatistics) {
  std::vector<double> v = {5, 1, 4, 2, 3, std::nan("")};
  const OrderSummary s = Summarise(v);
  EXPECT_EQ(s.count, 5u);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 5.0);
  EXPECT_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);  // h = 4 * 0.95 = 3.8: 4 + 0.8 (5 - 4)
  const std::vector<double> two = {0.0, 10.0};
  EXPECT_DOUBLE_EQ(SortedQuantile(two, 0.25), 2.5);
  EXPECT_THROW((void)SortedQuantile(std::vector<double>{}, 0.5), std::invalid_argument);
}

TEST(CampaignStatistics, KeptRunsAreTheFirstFailuresAndTheWorst) {
  const CampaignPlan plan = Plan("campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 6\n");
  RunTable t(plan);
  const std::vector<std::string> cols = RowColumns(plan);
  const std::size_t status = std::find(cols.begin(), cols.end(), "status") - cols.begin();
  const std::size_t completed = std::find(cols.begin(), cols.end(), "completed") - cols.begin();
  const std::size_t err =
      std::find(cols.begin(), cols.end(), "max_position_error_m") - cols.begin();
  const char* statuses[] = {"completed", "crashed",   "completed",
                            "crashed",   "completed", "completed"};
  const char* errors[] = {"0.1", "9", "0.3", "8", "0.2", "0.3"};
  for (int r = 5; r >= 0; --r) {
    std::vector<std::string> f(cols.size());
    f[0] = std::to_string(r);
    f[1] = f[3] = std::to_string(r);
    f[2] = "0";
    f[4] = "arc-lmi";
    f[status] = statuses[r];
    f[completed] = std::string(statuses[r]) == "completed" ? "true" : "false";
    f[err] = errors[r];
    t.Add(f);
  }
  const std::vector<KeptRun> kept = ChooseKeptRuns(t, 1, 2, "max_position_error_m");
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept[0].run, 1u);  // the first failure; run 3 is past --keep-failures 1
  EXPECT_EQ(kept[0].why, "crashed");
  EXPECT_EQ(kept[1].run, 2u);  // 0.3 twice: the lower run id first, both kept
  EXPECT_EQ(kept[2].run, 5u);
  const nlohmann::json j = CampaignSummaryJson(plan, t, kept);
  const nlohmann::json& g = j["overall"]["arc-lmi"];
  EXPECT_EQ(g["runs"], 6);
  EXPECT_EQ(g["outcomes"]["crashed"]["count"], 2);
  EXPECT_NEAR(g["outcomes"]["crashed"]["fraction"].get<double>(), 1.0 / 3.0, 1e-15);
  const Interval w = WilsonInterval(2, 6);
  EXPECT_EQ(g["outcomes"]["crashed"]["wilson95"][0].get<double>(), w.lo);
  // The metric statistics leave the crashed runs out: 0.1, 0.2, 0.3, 0.3.
  EXPECT_EQ(g["metrics"]["max_position_error_m"]["count"], 4);
  EXPECT_EQ(g["metrics"]["max_position_error_m"]["max"], 0.3);
  EXPECT_DOUBLE_EQ(g["metrics"]["max_position_error_m"]["median"].get<double>(), 0.25);
  EXPECT_THROW((void)ChooseKeptRuns(t, 1, 1, "speed"), std::invalid_argument);
}

TEST(CampaignStatistics, CertifiedBoundViolationsAreCountedPerControllerAndChannel) {
  // Row fields from summary.json's flight_checks, then the counts of campaign.json.
  const nlohmann::json outside = nlohmann::json::parse(R"({"flight_checks": {"certified_bound":
      {"channels_outside": 2, "roll": {"inside": false, "max_error_to_bound": 1.5,
       "first_outside_s": 3.2}, "pitch": {"inside": true, "max_error_to_bound": 0.4,
       "first_outside_s": null}, "yaw": {"inside": true, "max_error_to_bound": 1.0,
       "first_outside_s": null}, "altitude": {"inside": false, "max_error_to_bound": 7,
       "first_outside_s": 0.5}}}, "status": "crashed", "completed": false})");
  const nlohmann::json inside = nlohmann::json::parse(R"({"flight_checks": {"certified_bound":
      {"channels_outside": 0, "roll": {"inside": true, "max_error_to_bound": 0.25,
       "first_outside_s": null}}}, "status": "completed", "completed": true})");
  const nlohmann::json unchecked = nlohmann::json::parse(R"({"status": "completed",
      "completed": true})");
  const CampaignPlan plan = Plan("campaign:\n  mission: package-delivery\n  seed: 1\n  runs: 5\n");
  const nlohmann::json* summaries[] = {&outside, &inside, &unchecked, &outside, &inside};
  RunTable t(plan);
  for (std::uint64_t r = 0; r < 5; ++r)
    t.Add(SplitCsvLine(FormatRow(plan, plan.Values(r), *summaries[r])));
  const std::vector<std::string> cols = RowColumns(plan);
  const std::string row0 = FormatRow(plan, plan.Values(0), outside);
  const std::vector<std::string> f0 = SplitCsvLine(row0);
  auto field = [&](const std::vector<std::string>& f, const char* name) {
    return f.at(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  EXPECT_EQ(field(f0, "channels_outside_bound"), "2");
  EXPECT_EQ(field(f0, "roll_error_to_bound"), "1.5");
  EXPECT_EQ(field(f0, "altitude_error_to_bound"), "7");
  const std::vector<std::string> f2 = SplitCsvLine(FormatRow(plan, plan.Values(2), unchecked));
  EXPECT_EQ(field(f2, "channels_outside_bound"), "");  // no check: an empty field
  EXPECT_EQ(field(f2, "roll_error_to_bound"), "");
  const std::vector<std::string> f1 = SplitCsvLine(FormatRow(plan, plan.Values(1), inside));
  EXPECT_EQ(field(f1, "pitch_error_to_bound"), "");  // a channel the run did not check

  const nlohmann::json j = CampaignSummaryJson(plan, t, {});
  const nlohmann::json& b = j["overall"]["arc-lmi"]["certified_bound"];
  EXPECT_EQ(b["runs_checked"], 4);  // the crashed runs count: their check ran to the crash
  EXPECT_EQ(b["runs_outside"], 2);
  EXPECT_EQ(b["fraction"], 0.5);
  const Interval w = WilsonInterval(2, 4);
  EXPECT_EQ(b["wilson95"][0].get<double>(), w.lo);
  EXPECT_EQ(b["wilson95"][1].get<double>(), w.hi);
  // Per channel: above 1 only (yaw at exactly 1 is on the bound, inside).
  EXPECT_EQ(b["channels_outside"],
            nlohmann::json({{"roll", 2}, {"pitch", 0}, {"yaw", 0}, {"altitude", 2}}));
  EXPECT_EQ(j["cells"][0]["controllers"]["arc-lmi"]["certified_bound"], b);
  // No run checked: no entry.
  RunTable none(plan);
  for (std::uint64_t r = 0; r < 5; ++r)
    none.Add(SplitCsvLine(FormatRow(plan, plan.Values(r), unchecked)));
  EXPECT_FALSE(
      CampaignSummaryJson(plan, none, {})["overall"]["arc-lmi"].contains("certified_bound"));
}

}  // namespace
}  // namespace arclmi::campaign
