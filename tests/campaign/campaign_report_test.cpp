// A campaign's report.html: its content (tables, kept-run links, heat map data, escaping) and its
// rendering in headless Chromium (every figure drawn, no console error, no network).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"
#include "../support/render_check.hpp"
#include "arclmi/report/campaign_report.hpp"

namespace fs = std::filesystem;

namespace {

using arclmi::testing::Q;
using arclmi::testing::ReadText;
using arclmi::testing::RunCli;
using nlohmann::json;


// A campaign over two grid keys and a drawn one, with crashes (a 0.5 deg tilt limit), flown once
// for the tests of this file.
const fs::path& CampaignDir() {
  static const fs::path dir = [] {
    const fs::path root = arclmi::testing::FreshDir("arclmi_campaign_report", "c");
    fs::create_directories(root.parent_path());
    const fs::path file = root.parent_path() / "report-test.yaml";
    std::ofstream(file) << R"(campaign:
  name: "wind </script><b>envelope</b> & more"
  mission: package-delivery
  controllers: [arc-lmi, drc]
  seed: 5
  runs: 2
  grid:
    simulation.duration_s: [10]
    wind.constant.speed_mps: [0, 3]
    simulation.max_tilt_deg: [90, 0.5]
  vary:
    wind.constant.from_deg: {uniform: [0, 360]}
)";
    const auto r = RunCli("campaign run " + Q(file) + " --out " + Q(root) + " --jobs 2");
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return root;
  }();
  return dir;
}

TEST(CampaignReport, HoldsTheTablesTheLinksAndTheData) {
  const std::string html = ReadText(CampaignDir() / "report.html");
  ASSERT_FALSE(html.empty());
  // The name is escaped in the title and the heading; the data script cannot be closed early.
  EXPECT_NE(
      html.find("<h1>campaign: wind &lt;/script&gt;&lt;b&gt;envelope&lt;/b&gt; &amp; more</h1>"),
      std::string::npos);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  const json summary = json::parse(ReadText(CampaignDir() / "campaign.json"));
  // Every kept run is linked to its own report, which exists.
  ASSERT_FALSE(summary["kept_runs"].empty());
  for (const json& k : summary["kept_runs"]) {
    const std::string dir = k["dir"].get<std::string>();
    EXPECT_NE(html.find("href=\"" + dir + "/report.html\""), std::string::npos) << dir;
    EXPECT_TRUE(fs::exists(CampaignDir() / dir / "report.html")) << dir;
  }
  // The outcome table: 8 runs per controller, 4 crashed (the tilt-limited cells) with the
  // Wilson interval of 4 of 8.
  EXPECT_NE(html.find("4 · 50.0 % [21.5, 78.5]"), std::string::npos);
  // The three selectors' figures and the embedded data.
  for (const char* id : {"fig-heatmap", "fig-cdf", "fig-scatter", "id=\"arclmi-campaign-data\""})
    EXPECT_NE(html.find(id), std::string::npos) << id;
  // The same inputs give the same bytes.
  const json data = json::parse(R"({"heatmaps": [], "cdfs": {}, "x_keys": [], "scatter": {},
                                    "kept": []})");
  EXPECT_EQ(arclmi::report::RenderCampaignReport(summary, data),
            arclmi::report::RenderCampaignReport(summary, data));
  // Without a grid or drawn keys there is no envelope and no scatter section.
  const std::string bare = arclmi::report::RenderCampaignReport(summary, data);
  EXPECT_EQ(bare.find("id=\"fig-heatmap\""), std::string::npos);
  EXPECT_EQ(bare.find("id=\"fig-scatter\""), std::string::npos);
}

TEST(CampaignReportInChromium, RendersEveryFigureWithoutConsoleErrors) {
  const fs::path html = CampaignDir() / "report.html";
  const fs::path png = fs::path(ARCLMI_CAMPAIGN_ARTEFACT_DIR) / "campaign_report.png";
  fs::create_directories(png.parent_path());
  fs::remove(png);
  int code = -1;
  const json r = arclmi::testing::RenderInChromium(html, png, &code);
  if (r.is_null()) return;
  EXPECT_EQ(code, 0) << r.dump(1);
  EXPECT_EQ(r["consoleErrors"], json::array()) << r.dump(1);
  EXPECT_EQ(r["exceptions"], json::array()) << r.dump(1);
  EXPECT_EQ(r["requests"], json::array()) << "the page must not touch the network";
  EXPECT_TRUE(r["plotError"].is_null()) << r["plotError"];
  EXPECT_EQ(r["rendered"], 3) << r.dump(1);
  ASSERT_EQ(r["plots"].size(), 3u) << r.dump(1);
  for (const json& p : r["plots"]) {
    EXPECT_TRUE(p["plotly"].get<bool>()) << p;
    EXPECT_GE(p["traces"].get<int>(), 1) << p;
    EXPECT_GE(p["svgs"].get<int>(), 1) << p;
    EXPECT_GT(p["heightPx"].get<double>(), 300.0) << p;
    if (p["id"] == "fig-cdf") {
      EXPECT_GE(p["lines"].get<int>(), 2) << "a line per controller: " << p;
    }
  }
  EXPECT_GT(fs::file_size(png), 20000u) << "a blank screenshot is tiny";
}

}  // namespace
