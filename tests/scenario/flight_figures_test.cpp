// The flight figures draw the log thinned to their pixels (FlightFigureScripts): each curve's
// data block keeps the log's first and last samples and its lowest and highest, so no extreme the
// full-rate log has is missing from a figure.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "arclmi/runner/mission_runs.hpp"
#include "arclmi/scenario/missions.hpp"

namespace arclmi::scenario {
namespace {

// The script prints 9 significant digits ("%.9g"): a value read back is within half a unit of
// the ninth digit of the logged one.
constexpr double kPrintedRelTol = 5e-9;

using Rows = std::vector<std::vector<double>>;

// Every data block of the scripts: `$name << EOD` ... `EOD`, rows of comma-separated numbers.
std::map<std::string, Rows> DataBlocks(const std::vector<std::string>& scripts) {
  std::map<std::string, Rows> blocks;
  for (const std::string& script : scripts) {
    std::istringstream lines(script);
    std::string line;
    Rows* block = nullptr;
    while (std::getline(lines, line)) {
      if (block == nullptr) {
        const std::size_t at = line.find(" << EOD");
        if (!line.empty() && line[0] == '$' && at != std::string::npos)
          block = &blocks[line.substr(1, at - 1)];
        continue;
      }
      if (line == "EOD") {
        block = nullptr;
        continue;
      }
      std::vector<double> row;
      std::istringstream cells(line);
      std::string cell;
      while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
      block->push_back(row);
    }
  }
  return blocks;
}

bool Near(double printed, double logged) {
  return std::abs(printed - logged) <= kPrintedRelTol * std::max(1.0, std::abs(logged));
}

TEST(FlightFigures, EveryCurveKeepsTheLogsFirstLastLowestAndHighestSample) {
  const FlightResult f = FlyMission(PackageDeliveryConfig());
  constexpr std::size_t kKept = 2 * 1000 + 2;  // two per pixel column of 1000, first and last
  ASSERT_GT(f.log.rows(), 2 * kKept) << "a log with more samples than a figure keeps";
  const std::vector<std::string> scripts = FlightFigureScripts(f);
  EXPECT_EQ(scripts.size(), 7u);
  const std::map<std::string, Rows> blocks = DataBlocks(scripts);
  const std::vector<double> t = f.log.Column("t_s");
  int curves = 0;
  for (const auto& [name, rows] : blocks) {
    const auto& columns = f.log.columns();
    if (std::find(columns.begin(), columns.end(), name) == columns.end()) continue;  // a path
    ++curves;
    const std::vector<double> y = f.log.Column(name);
    ASSERT_GE(rows.size(), 2u) << name;
    EXPECT_LE(rows.size(), kKept) << name << ": two samples per pixel column";
    EXPECT_TRUE(Near(rows.front()[0], t.front()) && Near(rows.front()[1], y.front())) << name;
    EXPECT_TRUE(Near(rows.back()[0], t.back()) && Near(rows.back()[1], y.back())) << name;
    double lo = rows.front()[1], hi = lo;
    for (const auto& row : rows) {
      ASSERT_EQ(row.size(), 2u) << name;
      lo = std::min(lo, row[1]), hi = std::max(hi, row[1]);
      // Each kept sample is the log's at its time (the row of that time).
      const auto at = std::lower_bound(t.begin(), t.end(), row[0] - 1e-9);
      ASSERT_NE(at, t.end()) << name << " t = " << row[0];
      EXPECT_TRUE(Near(row[1], y[static_cast<std::size_t>(at - t.begin())])) << name;
    }
    const auto [log_lo, log_hi] = std::minmax_element(y.begin(), y.end());
    EXPECT_TRUE(Near(lo, *log_lo)) << name << ": lowest " << lo << " in the figure, " << *log_lo
                                   << " in the log";
    EXPECT_TRUE(Near(hi, *log_hi)) << name << ": highest " << hi << " in the figure, " << *log_hi
                                   << " in the log";
  }
  // h, h_d, both errors, 3 x (angle, command), 3 wind, 4 rotors, 2 masses.
  EXPECT_EQ(curves, 2 + 2 + 6 + 3 + 4 + 2);
  // The 3-D paths keep their first and last samples too.
  const std::vector<double> e = f.log.Column("e_m"), n = f.log.Column("n_m");
  const Rows& flown = blocks.at("flown");
  EXPECT_TRUE(Near(flown.front()[0], e.front()) && Near(flown.front()[1], n.front()));
  EXPECT_TRUE(Near(flown.back()[0], e.back()) && Near(flown.back()[1], n.back()));
}

}  // namespace
}  // namespace arclmi::scenario
