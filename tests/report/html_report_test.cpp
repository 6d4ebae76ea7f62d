// The run report: decimation, what the page contains, and that it renders cleanly in headless
// Chromium (tests/report/render_check.mjs drives the browser through the DevTools protocol).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <boost/archive/iterators/binary_from_base64.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <nlohmann/json.hpp>

#include "../support/render_check.hpp"
#include "arclmi/report/html_report.hpp"
#include "arclmi/report/output_directory.hpp"
#include "arclmi/report/time_series_log.hpp"

namespace fs = std::filesystem;
using arclmi::report::MinMaxDecimate;
using arclmi::report::TimeSeriesLog;
using arclmi::testing::RenderInChromium;
using nlohmann::json;

namespace {

constexpr std::size_t kMaxPoints = 5000;      // the report's default budget per trace
constexpr double kSpikeOmega_radps = 1234.5;  // exactly representable in 7 significant digits
constexpr double kReleaseTime_s = 20.0;

// Under a directory of this process: test runs of other builds on the same machine, at the same
// time, must not share a log or an error file.
fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("arclmi_html_report_test_" + std::to_string(::getpid())) /
                       ("arclmi_html_report_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path ArtefactDir() {
  const fs::path dir = ARCLMI_REPORT_ARTEFACT_DIR;
  fs::create_directories(dir);
  return dir;
}

// A quadrotor-like run: a climbing circle at 200 Hz for 60 s (12000 rows, more than the budget),
// with a rotor-speed spike at one sample that decimation must keep.
TimeSeriesLog QuadrotorLog(std::size_t* spike_row = nullptr) {
  TimeSeriesLog log({"t_s",
                     "n_m",
                     "e_m",
                     "h_m",
                     "n_d_m",
                     "e_d_m",
                     "h_d_m",
                     "phi_rad",
                     "theta_rad",
                     "psi_rad",
                     "phi_cmd_rad",
                     "theta_cmd_rad",
                     "psi_cmd_rad",
                     "omega_1_radps",
                     "omega_2_radps",
                     "omega_3_radps",
                     "omega_4_radps",
                     "omega_ratio_1",
                     "omega_ratio_2",
                     "omega_ratio_3",
                     "omega_ratio_4",
                     "wind_n_mps",
                     "wind_e_mps",
                     "wind_d_mps",
                     "mass_kg",
                     "mass_hat_kg",
                     "position_error_norm_m",
                     "battery_soc",
                     "strain_gauge_Hz"});
  constexpr double kDt_s = 0.005;
  constexpr std::size_t kRows = 12000;
  const std::size_t spike = 7777;
  if (spike_row != nullptr) *spike_row = spike;
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (std::size_t i = 0; i < kRows; ++i) {
    const double t = kDt_s * static_cast<double>(i);
    const double a = 2 * std::numbers::pi * t / 30.0;
    const double nd = 10 * std::cos(a), ed = 10 * std::sin(a), hd = 2 + 0.1 * t;
    const double n = nd + noise(rng), e = ed + noise(rng), h = hd + noise(rng);
    const double m = t < kReleaseTime_s ? 2.0 : 1.5;
    const double m_hat = m + 0.3 * std::exp(-(t - (t < kReleaseTime_s ? 0 : kReleaseTime_s)));
    double om = 600 + 30 * std::sin(0.5 * t);
    if (i == spike) om = kSpikeOmega_radps;
    const double ratio = om / 1300.0;
    log.Append({t,
                n,
                e,
                h,
                nd,
                ed,
                hd,
                0.05 * std::sin(a),
                -0.05 * std::cos(a),
                a,
                0.05 * std::sin(a),
                -0.05 * std::cos(a),
                a,
                om,
                om - 5,
                om + 5,
                om - 10,
                ratio,
                ratio,
                ratio,
                ratio,
                3 + 0.5 * std::sin(t),
                1.0,
                0.0,
                m,
                m_hat,
                std::hypot(n - nd, e - ed, h - hd),
                100 - t,
                50 + std::sin(t)});
  }
  return log;
}

json QuadrotorSummary() {
  return {{"mission", "synthetic package delivery"},
          {"status", "completed"},
          {"max_position_error_m", 0.08},
          {"rms_position_error_m", 0.03},
          {"max_rotor_speed_ratio", kSpikeOmega_radps / 1300.0},
          {"rotor_speed_limit_radps", 1300.0},
          {"waypoints", {{10, 0, 2}, {0, 10, 4.5}, {-10, 0, 6}}},
          {"payload_release", {{"t_s", kReleaseTime_s}}},
          {"building", {{"center_m", {0, 0, 0}}, {"size_m", {4, 6, 5}}}},
          {"controllers", {{"arc-lmi", {{"rms_m", 0.03}}}, {"drc", {{"rms_m", 0.05}}}}}};
}

// A manipulator-like run (thesis Section 2.3).
TimeSeriesLog ManipulatorLog() {
  TimeSeriesLog log({"t_s", "x1_rad", "x_d_rad", "x2_radps", "z1_rad", "z2_radps", "norm_z",
                     "bound", "u_Nm", "u_m_Nm", "u_s_Nm", "u_r_Nm", "theta_hat_1", "theta_hat_2",
                     "d_Nm"});
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.005 * i;
    const double xd = std::sin(t);
    const double z1 = 0.2 * std::exp(-2 * t) * std::cos(5 * t);
    const double z = std::abs(z1) * 1.5;
    log.Append({t, xd + z1, xd, std::cos(t), z1, -0.4 * std::exp(-2 * t), z,
                0.3 * std::exp(-t) + 0.01, 2 * std::sin(t), 1.5 * std::sin(t), -0.3 * z1,
                0.1 * std::cos(3 * t), 1 - std::exp(-t), 0.5 * std::exp(-t),
                0.2 * std::sin(2 * t)});
  }
  return log;
}

// The JSON of the page's data element `id`; null if the page has none.
json ScriptJson(const std::string& html, const std::string& id) {
  const std::string open = "<script type=\"application/json\" id=\"" + id + "\">";
  const auto a = html.find(open);
  if (a == std::string::npos) return nullptr;
  const auto b = html.find("</script>", a);
  return json::parse(html.substr(a + open.size(), b - a - open.size()));
}

// A Plotly typed array {dtype, bdata} decoded here, independently of the report's encoder (base64
// by Boost, the bytes little-endian); NaN as null. Throws on a dtype the report does not write.
std::vector<double> DecodeTypedArray(const json& spec) {
  namespace it = boost::archive::iterators;
  using Decoder = it::transform_width<it::binary_from_base64<std::string::const_iterator>, 8, 6>;
  std::string text = spec.at("bdata").get<std::string>();
  const std::size_t pad = text.size() - text.find_last_not_of('=') - 1;
  text.resize(text.size() - pad);
  std::string bytes(Decoder(text.begin()), Decoder(text.end()));
  const std::string dtype = spec.at("dtype");
  const std::size_t width = dtype == "f8"                    ? 8
                            : dtype == "f4" || dtype == "u4" ? 4
                            : dtype == "u2"                  ? 2
                            : dtype == "u1"                  ? 1
                                                             : 0;
  if (width == 0) throw std::runtime_error("unexpected dtype " + dtype);
  EXPECT_EQ(bytes.size() % width, 0u) << dtype;
  std::vector<double> out(bytes.size() / width);
  for (std::size_t k = 0; k < out.size(); ++k) {
    std::uint64_t u = 0;
    for (std::size_t b = 0; b < width; ++b)
      u |= std::uint64_t{static_cast<unsigned char>(bytes[k * width + b])} << (8 * b);
    if (dtype == "f8") out[k] = std::bit_cast<double>(u);
    if (dtype == "f4") out[k] = std::bit_cast<float>(static_cast<std::uint32_t>(u));
    if (dtype[0] == 'u') out[k] = static_cast<double>(u);
  }
  return out;
}

json AsJsonArray(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isnan(x) ? json(nullptr) : json(x));
  return a;
}

// The page's figures with every typed array decoded into a plain JSON array, and each time-series
// trace's x looked up in the shared time column (at the rows its steps give, or every row), as the
// page's script does before Plotly draws. Each trace also gets "rows": the log.csv rows it shows.
json FiguresOf(const std::string& html) {
  json figs = ScriptJson(html, "arclmi-figures");
  EXPECT_FALSE(figs.is_null());
  if (figs.is_null()) return json::array();
  const json time = ScriptJson(html, "arclmi-time");
  const std::vector<double> t = time.is_null() ? std::vector<double>{} : DecodeTypedArray(time);
  for (auto& f : figs) {
    for (auto& tr : f["data"]) {
      for (const char* axis : {"x", "y", "z"}) {
        if (tr.contains(axis) && tr[axis].is_object())
          tr[axis] = AsJsonArray(DecodeTypedArray(tr[axis]));
      }
      if (tr["type"] != "scatter" || tr.contains("x")) continue;
      std::vector<std::size_t> rows(t.size());
      for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
      if (tr.contains("x_row_steps")) {
        rows.clear();
        std::size_t row = 0;
        for (double step : DecodeTypedArray(tr["x_row_steps"]))
          rows.push_back(row += static_cast<std::size_t>(step));
        tr.erase("x_row_steps");
      }
      tr["x"] = json::array();
      for (std::size_t r : rows) tr["x"].push_back(t.at(r));
      tr["rows"] = rows;
    }
  }
  return figs;
}

const json* FigureById(const json& figs, const std::string& id) {
  for (const auto& f : figs) {
    if (f["id"] == id) return &f;
  }
  return nullptr;
}

const json* TraceByName(const json& figs, const std::string& name, std::string* fig_id = nullptr) {
  for (const auto& f : figs) {
    for (const auto& t : f["data"]) {
      if (t.value("name", "") == name) {
        if (fig_id != nullptr) *fig_id = f["id"];
        return &t;
      }
    }
  }
  return nullptr;
}

double MaxOf(const json& arr) {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& v : arr) {
    if (v.is_number()) m = std::max(m, v.get<double>());
  }
  return m;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path WriteRun(const std::string& name, const TimeSeriesLog& log, const json& summary) {
  const fs::path dir = FreshDir(name);
  log.WriteCsv(dir / "log.csv");
  if (!summary.is_null()) arclmi::report::WriteJsonFile(dir / "summary.json", summary);
  return dir;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Decimation

TEST(MinMaxDecimate, ShortSeriesAreKeptWhole) {
  const std::vector<double> y = {3, 1, 4, 1, 5};
  const auto idx = MinMaxDecimate(y, 5);
  EXPECT_EQ(idx, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_THROW((void)MinMaxDecimate(y, 3), std::invalid_argument);
}

TEST(MinMaxDecimate, KeepsEverySpikeTheBudgetAllows) {
  // 200000 samples of noise with 40 isolated spikes up and 40 down, spaced far wider than a bucket:
  // each is its bucket's extreme, so each must survive. A plain stride would drop almost all.
  constexpr std::size_t kN = 200000;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  std::vector<double> y(kN);
  for (auto& v : y) v = noise(rng);
  std::vector<std::size_t> ups, downs;
  for (std::size_t k = 0; k < 40; ++k) {
    ups.push_back(1000 + k * 4900);
    downs.push_back(3400 + k * 4900);
    y[ups.back()] = 10.0 + static_cast<double>(k);
    y[downs.back()] = -10.0 - static_cast<double>(k);
  }
  const auto idx = MinMaxDecimate(y, kMaxPoints);
  EXPECT_LE(idx.size(), kMaxPoints);
  EXPECT_GE(idx.size(), kMaxPoints - 2);  // the budget is used, not wasted
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
  EXPECT_EQ(std::adjacent_find(idx.begin(), idx.end()), idx.end()) << "duplicate index";
  EXPECT_EQ(idx.front(), 0u);
  EXPECT_EQ(idx.back(), kN - 1);
  for (std::size_t i : ups)
    EXPECT_TRUE(std::binary_search(idx.begin(), idx.end(), i)) << "lost spike at " << i;
  for (std::size_t i : downs)
    EXPECT_TRUE(std::binary_search(idx.begin(), idx.end(), i)) << "lost dip at " << i;
  // The envelope survives: the kept samples span the same range as all samples.
  double lo = 1e300, hi = -1e300;
  for (std::size_t i : idx) {
    lo = std::min(lo, y[i]);
    hi = std::max(hi, y[i]);
  }
  EXPECT_EQ(hi, *std::max_element(y.begin(), y.end()));
  EXPECT_EQ(lo, *std::min_element(y.begin(), y.end()));
}

// The documented buckets: (max_points - 2) / 2 equal ones between the first and last sample; each
// keeps a sample equal to its lowest and one equal to its highest value.
TEST(MinMaxDecimate, KeepsEachBucketsLowestAndHighestAndTheEnds) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (const std::size_t n : {2003u, 6000u, 60001u}) {  // more than max_points
    std::vector<double> y(n);
    double walk = 0.0;
    for (double& v : y) v = walk += noise(rng);
    const std::size_t max_points = 2002;
    const auto idx = MinMaxDecimate(y, max_points);
    ASSERT_LE(idx.size(), max_points);
    EXPECT_EQ(idx.front(), 0u);
    EXPECT_EQ(idx.back(), n - 1);
    const std::size_t buckets = (max_points - 2) / 2, interior = n - 2;
    for (std::size_t b = 0; b < buckets; ++b) {
      const std::size_t lo = 1 + b * interior / buckets, hi = 1 + (b + 1) * interior / buckets;
      const auto [bmin, bmax] = std::minmax_element(y.begin() + lo, y.begin() + hi);
      const auto first = std::lower_bound(idx.begin(), idx.end(), lo);
      const auto last = std::lower_bound(idx.begin(), idx.end(), hi);
      bool has_min = false, has_max = false;
      for (auto it = first; it != last; ++it) has_min |= y[*it] == *bmin, has_max |= y[*it] == *bmax;
      EXPECT_TRUE(has_min && has_max) << "n = " << n << ", bucket " << b << " [" << lo << ", " << hi
                                      << ")";
    }
  }
}

TEST(MinMaxDecimate, IgnoresNonFiniteValuesButKeepsGaps) {
  std::vector<double> y(10000, 0.0);
  y[5000] = 2.0;
  for (std::size_t i = 8000; i < 9000; ++i) y[i] = std::numeric_limits<double>::quiet_NaN();
  y[4000] = std::numeric_limits<double>::infinity();
  const auto idx = MinMaxDecimate(y, 100);
  EXPECT_LE(idx.size(), 100u);
  EXPECT_TRUE(std::binary_search(idx.begin(), idx.end(), std::size_t{5000}));
  EXPECT_FALSE(std::binary_search(idx.begin(), idx.end(), std::size_t{4000}))
      << "inf picked as a maximum";
  const bool gap_kept =
      std::any_of(idx.begin(), idx.end(), [&](std::size_t i) { return std::isnan(y[i]); });
  EXPECT_TRUE(gap_kept) << "an all-NaN stretch must leave a gap in the line";
}

// ---------------------------------------------------------------------------------------------
// Page content

TEST(HtmlReport, QuadrotorPageCarriesTheDataTheSceneAndUnits) {
  std::size_t spike_row = 0;
  const TimeSeriesLog log = QuadrotorLog(&spike_row);
  const json summary = QuadrotorSummary();
  const std::string html = arclmi::report::RenderHtmlReport(log, summary, summary);
  const json figs = FiguresOf(html);

  // Plotly is inlined and nothing is loaded from elsewhere.
  EXPECT_NE(html.find("plotly.js (gl3d - minified) v"), std::string::npos)
      << "the partial bundle with scatter, scatter3d and mesh3d";
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);

  // The rotor-speed spike survives decimation, and traces respect the budget.
  std::string fig_id;
  const json* om = TraceByName(figs, "omega_1_radps", &fig_id);
  ASSERT_NE(om, nullptr);
  EXPECT_EQ(fig_id, "fig-rotors");
  EXPECT_LE((*om)["y"].size(), kMaxPoints);
  EXPECT_LT((*om)["y"].size(), log.rows());
  EXPECT_EQ(MaxOf((*om)["y"]), kSpikeOmega_radps);
  constexpr double kRound7Tol = 1e-5;  // the page stores 7 significant digits
  EXPECT_NEAR(MaxOf((*om)["x"]), log.Row(log.rows() - 1)[0], kRound7Tol)
      << "the last sample is kept";
  // ...and appears in the column table computed from every sample, with the time of the maximum.
  ASSERT_EQ(spike_row, 7777u);  // at t = 7777 * 5 ms = 38.885 s
  EXPECT_NE(
      html.find("<td>omega_1_radps</td><td>rad/s</td><td>570</td><td>1234.5</td><td>38.885</td>"),
      std::string::npos);

  // Sections chosen by name.
  for (const char* id : {"fig-path", "fig-position", "fig-errors", "fig-attitude", "fig-rotors",
                         "fig-wind", "fig-mass", "fig-other"}) {
    EXPECT_NE(FigureById(figs, id), nullptr) << id;
  }
  EXPECT_EQ(FigureById(figs, "fig-estimates"), nullptr);
  TraceByName(figs, "phi_cmd_rad", &fig_id);
  EXPECT_EQ(fig_id, "fig-attitude");
  EXPECT_EQ(TraceByName(figs, "phi_cmd_rad")->at("line").value("dash", ""), "dash")
      << "commanded is dashed";
  TraceByName(figs, "mass_hat_kg", &fig_id);
  EXPECT_EQ(fig_id, "fig-mass");
  TraceByName(figs, "position_error_norm_m", &fig_id);
  EXPECT_EQ(fig_id, "fig-errors");
  TraceByName(figs, "battery_soc", &fig_id);
  EXPECT_EQ(fig_id, "fig-other") << "an unknown column falls back";
  TraceByName(figs, "strain_gauge_Hz", &fig_id);
  EXPECT_EQ(fig_id, "fig-other");

  // Units on every axis.
  for (const auto& f : figs) {
    for (const auto& [key, axis] : f["layout"].items()) {
      if (key.rfind("yaxis", 0) == 0) {
        const std::string t = axis["title"]["text"];
        EXPECT_EQ(t.back(), ']') << f["id"] << " " << key << ": " << t;
      }
      if (key.rfind("xaxis", 0) == 0 && axis.contains("title")) {
        EXPECT_EQ(axis["title"]["text"], "t_s [s]") << f["id"];
      }
    }
  }
  const json& scene = FigureById(figs, "fig-path")->at("layout").at("scene");
  EXPECT_EQ(scene["xaxis"]["title"]["text"], "E [m]");
  EXPECT_EQ(scene["yaxis"]["title"]["text"], "N [m]");
  EXPECT_EQ(scene["zaxis"]["title"]["text"], "h [m]");

  // The ratio panel has the limit 1, the speed panel the limit from the summary.
  const json& rl = FigureById(figs, "fig-rotors")->at("layout");
  std::vector<double> limits;
  for (const auto& s : rl["shapes"]) {
    if (s["y0"] == s["y1"]) limits.push_back(s["y0"].get<double>());
  }
  std::sort(limits.begin(), limits.end());
  EXPECT_EQ(limits, (std::vector<double>{1.0, 1300.0}));

  // 3-D scene: path (x = E, y = N, z = h), waypoints, release point at t = 20 s, building.
  const json* wp = TraceByName(figs, "waypoints");
  ASSERT_NE(wp, nullptr);
  EXPECT_EQ((*wp)["y"], json({10, 0, -10}));
  EXPECT_EQ((*wp)["x"], json({0, 10, 0}));
  EXPECT_EQ((*wp)["z"], json({2, 4.5, 6}));
  const json* rel = TraceByName(figs, "payload release");
  ASSERT_NE(rel, nullptr);
  const std::size_t i_rel = static_cast<std::size_t>(std::llround(kReleaseTime_s / 0.005));
  ASSERT_DOUBLE_EQ(log.Row(i_rel)[0], kReleaseTime_s);
  EXPECT_NEAR((*rel)["y"][0].get<double>(), log.Row(i_rel)[1], kRound7Tol);
  EXPECT_NEAR((*rel)["x"][0].get<double>(), log.Row(i_rel)[2], kRound7Tol);
  EXPECT_NEAR((*rel)["z"][0].get<double>(), log.Row(i_rel)[3], kRound7Tol);
  const json* bld = TraceByName(figs, "building");
  ASSERT_NE(bld, nullptr);
  EXPECT_EQ(MaxOf((*bld)["x"]), 3.0);  // E half-width
  EXPECT_EQ(MaxOf((*bld)["y"]), 2.0);  // N half-length
  EXPECT_EQ(MaxOf((*bld)["z"]), 5.0);  // height
  const json* desired = TraceByName(figs, "desired");
  ASSERT_NE(desired, nullptr);
  EXPECT_EQ(desired->at("type"), "scatter3d");
  // The release time marks every time-series figure.
  bool marked = false;
  for (const auto& s : FigureById(figs, "fig-wind")->at("layout")["shapes"]) {
    marked = marked || (s["x0"] == kReleaseTime_s && s["x1"] == kReleaseTime_s);
  }
  EXPECT_TRUE(marked);

  // Summary table, with one column per controller.
  EXPECT_NE(html.find("<td class=\"k\">max_position_error_m</td><td>0.08</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>arc-lmi</th><th>drc</th>"), std::string::npos);
  EXPECT_NE(html.find("banner ok"), std::string::npos);
}

TEST(HtmlReport, ManipulatorPageShowsErrorsBoundEstimatesControlAndDisturbance) {
  const TimeSeriesLog log = ManipulatorLog();
  const json summary = {{"scenario", "manipulator"}, {"status", "completed"}};
  const json figs = FiguresOf(arclmi::report::RenderHtmlReport(log, summary, summary));
  EXPECT_EQ(FigureById(figs, "fig-path"), nullptr) << "no position columns, no flight path";
  const std::pair<const char*, const char*> expected[] = {
      {"z1_rad", "fig-errors"}, {"z2_radps", "fig-errors"},       {"norm_z", "fig-errors"},
      {"bound", "fig-errors"},  {"theta_hat_1", "fig-estimates"}, {"theta_hat_2", "fig-estimates"},
      {"u_Nm", "fig-control"},  {"u_r_Nm", "fig-control"},        {"d_Nm", "fig-disturbance"},
      {"x1_rad", "fig-states"}, {"x_d_rad", "fig-states"}};
  for (const auto& [name, fig] : expected) {
    std::string id;
    ASSERT_NE(TraceByName(figs, name, &id), nullptr) << name;
    EXPECT_EQ(id, fig) << name;
  }
  // ||z|| and the bound share a panel; the bound is drawn as a red dashed limit.
  EXPECT_EQ(TraceByName(figs, "norm_z")->at("yaxis"), TraceByName(figs, "bound")->at("yaxis"));
  EXPECT_EQ(TraceByName(figs, "bound")->at("line").value("color", ""), "#d62728");
  EXPECT_EQ(TraceByName(figs, "x_d_rad")->at("line").value("dash", ""), "dash");
  // z1 [rad] and z2 [rad/s] are on different panels.
  EXPECT_NE(TraceByName(figs, "z1_rad")->at("yaxis"), TraceByName(figs, "z2_radps")->at("yaxis"));
}

TEST(HtmlReport, UnknownColumnsStillGetAFallbackSection) {
  TimeSeriesLog log({"tick", "alpha", "beta_Hz", "gamma_Hz"});
  for (int i = 0; i < 50; ++i) log.Append({double(i), std::sin(i), 2.0 * i, 7.0});
  const std::string html = arclmi::report::RenderHtmlReport(log, nullptr, nullptr);
  const json figs = FiguresOf(html);
  ASSERT_EQ(figs.size(), 1u);
  EXPECT_EQ(figs[0]["id"], "fig-other");
  std::string id;
  for (const char* c : {"tick", "alpha", "beta_Hz", "gamma_Hz"}) {
    EXPECT_NE(TraceByName(figs, c, &id), nullptr)
        << c << ": with no time column every column is plotted";
  }
  EXPECT_EQ(TraceByName(figs, "beta_Hz")->at("yaxis"), TraceByName(figs, "gamma_Hz")->at("yaxis"));
  EXPECT_NE(TraceByName(figs, "alpha")->at("yaxis"), TraceByName(figs, "beta_Hz")->at("yaxis"));
  EXPECT_EQ(figs[0]["layout"]["xaxis2"]["title"]["text"], "sample [-]");
  EXPECT_EQ(MaxOf(TraceByName(figs, "beta_Hz")->at("y")), 98.0);
  EXPECT_NE(html.find("no summary.json"), std::string::npos);
}

TEST(HtmlReport, CrashedRunShowsItsStatusAndStillRenders) {
  TimeSeriesLog log({"t_s", "n_m", "e_m", "h_m"});
  for (int i = 0; i < 100; ++i) log.Append({0.1 * i, 0.0, 0.1 * i, 5.0 - 0.06 * i});
  log.Append({10.0, std::nan(""), std::nan(""), std::nan("")});
  const json summary = {{"status", "crashed"}, {"reason", "ground contact"}, {"crash_time_s", 9.9}};
  const std::string html = arclmi::report::RenderHtmlReport(log, summary, summary);
  EXPECT_NE(html.find("status: crashed (ground contact, at t = 9.9 s)"), std::string::npos);
  const json figs = FiguresOf(html);
  const json* end = TraceByName(figs, "crashed");
  ASSERT_NE(end, nullptr) << "the last finite position is marked with the status";
  EXPECT_NEAR((*end)["x"][0].get<double>(), 9.9, 1e-9);
  const json* actual = TraceByName(figs, "actual");
  ASSERT_NE(actual, nullptr);
  EXPECT_TRUE(actual->at("x").back().is_null())
      << "NaN is written as null (a gap), not as invalid JSON";
}

TEST(HtmlReport, TracesAreTypedArraysOfTheLoggedValuesAtTheirRows) {
  const TimeSeriesLog log = QuadrotorLog();
  const std::string html = arclmi::report::RenderHtmlReport(log, nullptr, nullptr);
  const json raw = ScriptJson(html, "arclmi-figures");
  const json figs = FiguresOf(html);
  std::size_t checked = 0;
  for (const char* name : {"omega_1_radps", "n_m", "mass_hat_kg", "phi_cmd_rad", "battery_soc"}) {
    const json* tr = TraceByName(raw, name);
    ASSERT_NE(tr, nullptr) << name;
    EXPECT_EQ(tr->at("y").value("dtype", ""), "f4") << name << ": float32 keeps these columns";
    EXPECT_FALSE(tr->contains("x")) << "x is the shared time column";
    const json* decoded = TraceByName(figs, name);
    const std::vector<double> y = log.Column(name);
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    const double tolerance = arclmi::report::kF4RangeTolerance * (*hi - *lo);
    ASSERT_EQ(decoded->at("rows").size(), decoded->at("y").size()) << name;
    ASSERT_EQ(decoded->at("x").size(), decoded->at("y").size()) << name;
    for (std::size_t k = 0; k < decoded->at("y").size(); ++k) {
      const std::size_t row = decoded->at("rows")[k];
      EXPECT_NEAR(decoded->at("y")[k].get<double>(), y[row], tolerance) << name << " row " << row;
      EXPECT_NEAR(decoded->at("x")[k].get<double>(), log.Row(row)[0], 60.0 * 1e-6) << name;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 5u);
  // A decimated trace gives its rows as steps; a short one shares every row of the time column.
  EXPECT_TRUE(TraceByName(raw, "omega_1_radps")->contains("x_row_steps"));
  const json manip = ScriptJson(
      arclmi::report::RenderHtmlReport(ManipulatorLog(), nullptr, nullptr), "arclmi-figures");
  EXPECT_FALSE(TraceByName(manip, "z1_rad")->contains("x_row_steps")) << "2001 rows, all drawn";
}

TEST(HtmlReport, AColumnFloat32WouldBlurIsStoredAsFloat64) {
  // 1e6 Hz + 1 mHz wiggles: float32's step at 1e6 is 0.0625, more than the whole range.
  TimeSeriesLog log({"t_s", "carrier_Hz", "level_m"});
  for (int i = 0; i < 300; ++i) {
    log.Append({0.01 * i, 1e6 + 1e-3 * std::sin(0.1 * i), std::cos(0.1 * i)});
  }
  const std::string html = arclmi::report::RenderHtmlReport(log, nullptr, nullptr);
  const json raw = ScriptJson(html, "arclmi-figures");
  EXPECT_EQ(TraceByName(raw, "carrier_Hz")->at("y").value("dtype", ""), "f8");
  EXPECT_EQ(TraceByName(raw, "level_m")->at("y").value("dtype", ""), "f4");
  const json figs = FiguresOf(html);
  const json* carrier = TraceByName(figs, "carrier_Hz");
  const std::vector<double> want = log.Column("carrier_Hz");
  ASSERT_EQ(carrier->at("y").size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_EQ(carrier->at("y")[i].get<double>(), want[i]) << "f8 is exact, row " << i;
}

TEST(HtmlReport, ReadsTheMissionRunnersWaypointAndEventFiles) {
  // As `arclmi run package-delivery` writes them: waypoints.csv, events.csv (with strings), and the
  // release time also in summary.json (it must give one marker, not two).
  const TimeSeriesLog log = QuadrotorLog();
  const fs::path dir =
      WriteRun("side_files", log,
               {{"mission", "side"}, {"status", "ok"}, {"release_time_s", kReleaseTime_s}});
  std::ofstream(dir / "waypoints.csv")
      << "index,n_m,e_m,h_m,hold_s,release_payload\n0,5,0,7.5,0,0\n1,10,0,5,4,1\n";
  std::ofstream(dir / "events.csv")
      << "t_s,event,waypoint,error_before_restart_m\n9.8,reached,0,0.017\n"
      << kReleaseTime_s << ",payload-released,,\n";
  const json figs = FiguresOf(ReadFile(arclmi::report::WriteHtmlReport(dir)));
  const json* wp = TraceByName(figs, "waypoints");
  ASSERT_NE(wp, nullptr);
  EXPECT_EQ((*wp)["text"], json({"WP0", "WP1 (release)"}));
  EXPECT_EQ((*wp)["y"], json({5, 10}));
  EXPECT_EQ((*wp)["z"], json({7.5, 5}));
  const json* rel = TraceByName(figs, "payload release");
  ASSERT_NE(rel, nullptr);
  EXPECT_EQ((*rel)["x"].size(), 1u) << "one release, however many files mention it";
  const json* drop = TraceByName(figs, "package drop");
  ASSERT_NE(drop, nullptr);
  EXPECT_EQ((*drop)["z"][1], 0.0) << "the fall line reaches the ground";
  EXPECT_NE(ReadFile(dir / "report.html").find("banner ok"), std::string::npos)
      << "status ok is a success";
}

TEST(HtmlReport, ThesisManipulatorAndComparisonColumnsAreRecognised) {
  // Columns as the manipulator scenario and the controller comparison write them.
  TimeSeriesLog manip({"t_s", "xdot_d_radps", "zPz", "zPz_bound", "rho_Nm", "theta_hat_1_per_s2"});
  TimeSeriesLog comp({"t_s", "h_d_m", "h_arc_lmi_m", "h_drc_m", "altitude_error_arc_lmi_m",
                      "mass_estimate_drc_kg"});
  for (int i = 0; i < 20; ++i) {
    manip.Append({0.1 * i, 1.0, 0.5, 1.0, 2.0, 3.0});
    comp.Append({0.1 * i, 1.0, 1.1, 0.9, 0.1, 1.5});
  }
  const json m = FiguresOf(arclmi::report::RenderHtmlReport(manip, nullptr, nullptr));
  std::string id;
  TraceByName(m, "xdot_d_radps", &id);
  EXPECT_EQ(id, "fig-states");
  TraceByName(m, "zPz", &id);
  EXPECT_EQ(id, "fig-errors");
  EXPECT_EQ(TraceByName(m, "zPz")->at("yaxis"), TraceByName(m, "zPz_bound")->at("yaxis"));
  EXPECT_EQ(TraceByName(m, "zPz_bound")->at("line").value("color", ""), "#d62728");
  TraceByName(m, "rho_Nm", &id);
  EXPECT_EQ(id, "fig-control");
  TraceByName(m, "theta_hat_1_per_s2", &id);
  ASSERT_EQ(id, "fig-estimates");
  EXPECT_EQ(FigureById(m, "fig-estimates")->at("layout")["yaxis"]["title"]["text"],
            "theta_hat_1 [1/s²]");

  const json c = FiguresOf(arclmi::report::RenderHtmlReport(comp, nullptr, nullptr));
  for (const char* h : {"h_d_m", "h_arc_lmi_m", "h_drc_m"}) {
    TraceByName(c, h, &id);
    EXPECT_EQ(id, "fig-position") << h;
  }
  EXPECT_EQ(TraceByName(c, "h_arc_lmi_m")->at("yaxis"), TraceByName(c, "h_d_m")->at("yaxis"));
  TraceByName(c, "altitude_error_arc_lmi_m", &id);
  EXPECT_EQ(id, "fig-errors");
  TraceByName(c, "mass_estimate_drc_kg", &id);
  EXPECT_EQ(id, "fig-mass");
  EXPECT_EQ(FigureById(c, "fig-path"), nullptr) << "altitude alone is no flight path";
}

TEST(HtmlReport, WriteReportNamesTheMissingOrBrokenFile) {
  const fs::path empty = FreshDir("empty");
  try {
    arclmi::report::WriteHtmlReport(empty);
    FAIL() << "no log.csv must throw";
  } catch (const arclmi::report::ReportIoError& e) {
    EXPECT_NE(std::string(e.what()).find((empty / "log.csv").string()), std::string::npos)
        << e.what();
  }
  const fs::path bad = WriteRun("bad_summary", ManipulatorLog(), nullptr);
  { std::ofstream(bad / "summary.json") << "{\"status\": "; }
  EXPECT_THROW(arclmi::report::WriteHtmlReport(bad), arclmi::report::ReportInputError);
  const fs::path ok = WriteRun("ok", ManipulatorLog(), {{"status", "completed"}});
  const fs::path out = arclmi::report::WriteHtmlReport(ok);
  EXPECT_EQ(out, ok / "report.html");
  EXPECT_NE(ReadFile(out).find("<title>arclmi report: arclmi_html_report_test_ok</title>"),
            std::string::npos);
}

TEST(ReportCommand, RegeneratesTheReportAndUsesTheDocumentedExitCodes) {
  const fs::path dir = WriteRun("cli", ManipulatorLog(), {{"status", "completed"}});
  const std::string cli = ARCLMI_CLI_PATH;
  const fs::path err = dir.parent_path() / "arclmi_html_report_test_cli.err";
  auto run = [&](const std::string& args) {
    const int status =
        std::system((cli + " report " + args + " >/dev/null 2>" + err.string()).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run(dir.string()), 0);
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  const fs::path empty = FreshDir("cli_empty");
  EXPECT_EQ(run(empty.string()), 4);
  const std::string msg = ReadFile(err);
  EXPECT_NE(msg.find((empty / "log.csv").string()), std::string::npos) << msg;
  EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 1) << "one line: " << msg;
  { std::ofstream(empty / "log.csv") << "t_s,x_m\n0,abc\n"; }
  EXPECT_EQ(run(empty.string()), 3) << ReadFile(err);
  EXPECT_EQ(run(""), 2) << "DIR is required";
}

// Finding 14: a log with a header and no rows gave exit 0 and an empty report; a summary.json
// that is not an object was silently ignored. Both are malformed input (exit 3).
TEST(ReportCommand, AnEmptyLogOrASummaryThatIsNotAnObjectIsExitThree) {
  const std::string cli = ARCLMI_CLI_PATH;
  const fs::path dir = FreshDir("cli_header_only");
  const fs::path err = dir.parent_path() / "arclmi_html_report_test_header_only.err";
  auto run = [&](const fs::path& d) {
    const int status =
        std::system((cli + " report '" + d.string() + "' >/dev/null 2>" + err.string()).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  { std::ofstream(dir / "log.csv") << "t_s,x_m\n"; }
  EXPECT_EQ(run(dir), 3);
  EXPECT_NE(ReadFile(err).find("no rows"), std::string::npos) << ReadFile(err);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  { std::ofstream(dir / "log.csv") << "t_s,x_m\n0,1\n0.1,2\n"; }
  for (const char* summary : {"[1, 2]", "\"completed\"", "3"}) {
    { std::ofstream(dir / "summary.json") << summary; }
    EXPECT_EQ(run(dir), 3) << summary;
    EXPECT_NE(ReadFile(err).find("expected a JSON object"), std::string::npos) << ReadFile(err);
  }
  { std::ofstream(dir / "summary.json") << "{\"status\": \"completed\"}"; }
  EXPECT_EQ(run(dir), 0) << ReadFile(err);
}

// Finding 8: `arclmi report` on a 10-million-row log used 6.1 GB. A log is read up to
// kMaxLogRows rows (what a run writes at most); one more is exit 3 at its line.
TEST(ReportCommand, ALogBeyondTheRowLimitIsExitThreeAtItsLine) {
  const std::string cli = ARCLMI_CLI_PATH;
  const fs::path dir = FreshDir("cli_rows");
  {
    std::ofstream log(dir / "log.csv");
    log << "t_s,x_m\n";
    for (std::size_t i = 0; i <= arclmi::report::kMaxLogRows; ++i) log << i << ",0\n";
  }
  const fs::path err = dir.parent_path() / "arclmi_html_report_test_rows.err";
  const int status =
      std::system((cli + " report '" + dir.string() + "' >/dev/null 2>" + err.string()).c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 3);
  EXPECT_NE(ReadFile(err).find("log.csv:1000002: more than 1000000 rows"), std::string::npos)
      << ReadFile(err);
  arclmi::report::LogLimits small;
  small.max_rows = 10;
  EXPECT_THROW((void)TimeSeriesLog::ReadCsv(dir / "log.csv", small), arclmi::report::LogLimitError);
  small.max_columns = 1;
  try {
    (void)TimeSeriesLog::ReadCsv(dir / "log.csv", small);
    FAIL() << "two columns passed a limit of one";
  } catch (const arclmi::report::LogLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("log.csv:1: 2 columns"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

namespace {

// A comparison directory as `arclmi compare --seeds 1,7` writes it: no log.csv of its own,
// comparison.json (scenario/comparison.hpp's format) and one directory per seed with a log.
json ComparisonTable() {
  json metric = {{"key", "max_position_error_m"},
                 {"label", "max |xi_e|"},
                 {"unit", "m"},
                 {"lower_is_better", true},
                 {"ranked", true}};
  auto row = [](const char* c, int seed, double v, bool best, bool completed) {
    return json{{"controller", c},
                {"seed", seed},
                {"status", completed ? "completed" : "crashed"},
                {"reason", completed ? "ran 45 s" : "ground contact at 3 s"},
                {"completed", completed},
                {"ran_to_end", completed},
                {"values", {{"max_position_error_m", v}}},
                {"best", best ? json::array({"max_position_error_m"}) : json::array()}};
  };
  return {{"mission", "inspection"},
          {"controllers", {"arc-lmi", "drc"}},
          {"seeds", {1, 7}},
          {"metrics", {metric}},
          {"rows",
           {row("arc-lmi", 1, 0.11, true, true), row("drc", 1, 0.25, false, true),
            row("arc-lmi", 7, 0.0778, true, true), row("drc", 7, 9.5, false, false)}},
          {"aggregate",
           {{{"controller", "arc-lmi"},
             {"flights", 2},
             {"ran_to_end", 2},
             {"completed", 2},
             {"mean", {{"max_position_error_m", 0.0939}}},
             {"worst", {{"max_position_error_m", 0.11}}}},
            {{"controller", "drc"},
             {"flights", 2},
             {"ran_to_end", 1},
             {"completed", 1},
             {"mean", {{"max_position_error_m", 0.25}}},
             {"worst", {{"max_position_error_m", 0.25}}}}}}};
}

fs::path WriteComparisonDir(const std::string& name) {
  const fs::path dir = FreshDir(name);
  arclmi::report::WriteJsonFile(dir / "comparison.json", ComparisonTable());
  arclmi::report::WriteJsonFile(dir / "summary.json",
                                {{"mission", "inspection"},
                                 {"status", "crashed"},
                                 {"reason", "seed 7 drc: ground contact at 3 s"}});
  for (const char* seed : {"seed-1", "seed-7"}) {
    fs::create_directories(dir / seed);
    TimeSeriesLog log({"t_s", "h_d_m", "h_arc_lmi_m", "position_error_arc_lmi_m"});
    for (int i = 0; i < 50; ++i) log.Append({0.1 * i, 10.0, 10.0 + 0.01 * i, 0.001 * i});
    log.WriteCsv(dir / seed / "log.csv");
  }
  return dir;
}

}  // namespace

TEST(HtmlReport, ComparisonIndexLinksEveryFlightAndBoldsTheBest) {
  const fs::path dir = WriteComparisonDir("comparison_index");
  ASSERT_FALSE(fs::exists(dir / "log.csv"));
  const std::string html = ReadFile(arclmi::report::WriteHtmlReport(dir));
  EXPECT_NE(html.find("An index of 2 runs"), std::string::npos);
  EXPECT_NE(html.find("id=\"comparison\""), std::string::npos);
  // Rows link to seed-<N>/<controller>/report.html (the seed directories are the sub-runs).
  EXPECT_NE(html.find("href=\"seed-7/drc/report.html\""), std::string::npos);
  EXPECT_NE(html.find("href=\"seed-1/arc-lmi/report.html\""), std::string::npos);
  EXPECT_NE(html.find("<b>0.11</b>"), std::string::npos);  // best of seed 1
  EXPECT_EQ(html.find("<b>0.25</b>"), std::string::npos);  // not best
  EXPECT_NE(html.find("class=\"bad\" title=\"ground contact at 3 s\">crashed"), std::string::npos);
  EXPECT_NE(html.find("0.0939 (0.11)"), std::string::npos);  // mean (worst) over the seeds
  EXPECT_NE(html.find("max |xi_e| [m]"), std::string::npos);
  EXPECT_EQ(FiguresOf(html).size(), 0u);  // an index draws no plot of its own

  // The seed directory's own report has its log's plots.
  const std::string seed = ReadFile(arclmi::report::WriteHtmlReport(dir / "seed-1"));
  EXPECT_GT(FiguresOf(seed).size(), 0u);
  EXPECT_EQ(seed.find("An index of"), std::string::npos);

  // Neither a log nor a sub-run: nothing to report.
  const fs::path empty = FreshDir("comparison_empty");
  arclmi::report::WriteJsonFile(empty / "comparison.json", ComparisonTable());
  EXPECT_THROW((void)arclmi::report::WriteHtmlReport(empty), arclmi::report::ReportIoError);
}

// ---------------------------------------------------------------------------------------------
// In the browser

namespace {

// Within float32 of `want` (the report stores most traces as f4: kF4RangeTolerance of the range).
void ExpectLogged(const json& got, double want, double range, const std::string& what) {
  ASSERT_TRUE(got.is_number()) << what << ": " << got;
  EXPECT_NEAR(got.get<double>(), want, 1e-6 * range + 1e-12) << what;
}

// What Plotly drew in the browser is the log: for every trace named after a column, its first,
// last and largest samples and their times (the typed arrays and the time steps as the browser
// decoded them, so a wrong dtype, byte order or step would show).
void ExpectBrowserDrewTheLog(const json& r, const TimeSeriesLog& log) {
  const std::vector<double> t = log.Column(log.columns().front());
  std::size_t checked = 0;
  for (const auto& p : r["plots"]) {
    for (const auto& tr : p["samples"]) {
      const std::string name = tr.value("name", "");
      const auto& cols = log.columns();
      if (tr["type"] != "scatter" || std::find(cols.begin(), cols.end(), name) == cols.end())
        continue;
      const std::vector<double> y = log.Column(name);
      const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
      const double range = std::max(*hi - *lo, std::abs(*hi));
      const double t_range = t.back() - t.front();
      EXPECT_TRUE(tr["typed"].get<bool>()) << name << ": y reached Plotly as a typed array";
      ExpectLogged(tr["x0"], t.front(), t_range, name + " first t");
      ExpectLogged(tr["xLast"], t.back(), t_range, name + " last t");
      ExpectLogged(tr["y0"], y.front(), range, name + " first value");
      ExpectLogged(tr["yLast"], y.back(), range, name + " last value");
      ExpectLogged(tr["yMax"], *hi, range, name + " largest value");
      // The log at the time the browser has for its largest value holds that value (a periodic
      // column has several maxima, equal in float32).
      ASSERT_TRUE(tr["xAtMax"].is_number()) << name;
      const auto at =
          std::lower_bound(t.begin(), t.end(), tr["xAtMax"].get<double>() - 1e-6 * t_range);
      ASSERT_NE(at, t.end()) << name;
      ExpectLogged(tr["xAtMax"], *at, t_range, name + " time of the largest value");
      ExpectLogged(tr["yMax"], y[static_cast<std::size_t>(at - t.begin())], range,
                   name + " the log at the time of the largest value");
      ++checked;
    }
  }
  EXPECT_GE(checked, 10u) << "traces compared with the log";
}

void ExpectCleanRender(const fs::path& run_dir, const std::string& name, bool expect_3d,
                       const TimeSeriesLog* log = nullptr) {
  const fs::path html = arclmi::report::WriteHtmlReport(run_dir);
  const std::size_t figures = FiguresOf(ReadFile(html)).size();
  const fs::path png = ArtefactDir() / (name + ".png");
  fs::remove(png);
  int code = -1;
  const json r = RenderInChromium(html, png, &code);
  if (r.is_null()) return;
  EXPECT_EQ(code, 0) << r.dump(1);
  EXPECT_EQ(r["consoleErrors"], json::array()) << r.dump(1);
  EXPECT_EQ(r["exceptions"], json::array()) << r.dump(1);
  EXPECT_EQ(r["requests"], json::array()) << "the page must not touch the network";
  EXPECT_EQ(r["failedLoads"], json::array());
  EXPECT_TRUE(r["plotError"].is_null()) << r["plotError"];
  EXPECT_EQ(r["rendered"], figures) << "every Plotly.newPlot promise resolved";
  ASSERT_EQ(r["plots"].size(), figures);
  bool saw_3d = false;
  for (const auto& p : r["plots"]) {
    EXPECT_TRUE(p["plotly"].get<bool>()) << p;
    EXPECT_GE(p["traces"].get<int>(), 1) << p;
    EXPECT_GE(p["svgs"].get<int>(), 1) << p;
    EXPECT_FALSE(p["noWebgl"].get<bool>()) << p;
    EXPECT_GT(p["heightPx"].get<double>(), 100.0) << p;
    if (p["id"] == "fig-path") {
      saw_3d = true;
      EXPECT_TRUE(p["scene"].get<bool>()) << "the WebGL scene was created: " << p;
      EXPECT_GE(p["canvases"].get<int>(), 1) << p;
    } else {
      EXPECT_GE(p["lines"].get<int>(), 1) << "line paths drawn: " << p;
    }
  }
  EXPECT_EQ(saw_3d, expect_3d);
  if (log != nullptr) ExpectBrowserDrewTheLog(r, *log);
  EXPECT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 20000u) << "a blank screenshot is tiny";
  std::cout << "screenshot: " << png.string() << "\n";
}

}  // namespace

TEST(HtmlReportInChromium, QuadrotorReportRendersWithoutConsoleErrors) {
  const TimeSeriesLog log = QuadrotorLog();
  ExpectCleanRender(WriteRun("browser_quad", log, QuadrotorSummary()), "report_quadrotor", true,
                    &log);
}

TEST(HtmlReportInChromium, ManipulatorReportRendersWithoutConsoleErrors) {
  const TimeSeriesLog log = ManipulatorLog();
  ExpectCleanRender(
      WriteRun("browser_manip", log, {{"scenario", "manipulator"}, {"status", "completed"}}),
      "report_manipulator", false, &log);
}

TEST(HtmlReportInChromium, ComparisonIndexRendersWithoutConsoleErrors) {
  ExpectCleanRender(WriteComparisonDir("browser_comparison"), "report_comparison_index", false);
}

TEST(HtmlReportInChromium, TheCheckerSeesAConsoleError) {
  // The checker itself must be able to fail: a page that logs an error is reported as unclean.
  const fs::path dir = FreshDir("browser_bad");
  {
    std::ofstream(dir / "bad.html")
        << "<!DOCTYPE html><html><body><div class=\"plot\"></div><script>"
           "console.error('deliberate');"
           "document.documentElement.setAttribute('data-plots-rendered','0');"
           "</script></body></html>";
  }
  int code = -1;
  const json r = RenderInChromium(dir / "bad.html", ArtefactDir() / "checker_self_test.png", &code);
  if (r.is_null()) return;
  EXPECT_EQ(code, 1);
  ASSERT_EQ(r["consoleErrors"].size(), 1u) << r.dump(1);
  EXPECT_EQ(r["consoleErrors"][0], "deliberate");
}
