// The flight-envelope sweeps of docs/autopilot.md "Flight envelope": each campaign file's runs
// flown one after the other (one core; no files written) and summarised per group of grid
// values as one Markdown table row: runs, crashes, unfinished flights, the max 3-D position
// error (median, p95, worst over the runs that ran to the end; how many above 0.10 and 0.20 m),
// the worst logged error after the first `--after-s` seconds (the missions start level with the
// full steady wind blowing: a step no outer loop beats while the attitude lags), the runs that
// reached a rotor limit, the largest tilt, and each crash with its time.
//
//   envelope_sweep CAMPAIGN_FILE [--by KEY_PATH]... [--after-s 10]
//
// --by groups the runs by the values of those grid keys (the controller is always a group key
// when the campaign flies several); without it every run is one group. The rows are the same
// for the same campaign file (the flights are deterministic). scripts/envelope-sweeps.sh runs
// the sweeps of the docs.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "arclmi/campaign/campaign_run.hpp"
#include "arclmi/campaign/key_path.hpp"
#include "arclmi/campaign/statistics.hpp"
#include "arclmi/scenario/flight.hpp"

namespace {

using arclmi::campaign::CampaignPlan;

struct Group {
  int runs = 0, crashed = 0, unfinished = 0, clamped = 0;
  std::vector<double> max_error_m, max_error_late_m;
  double max_tilt_deg = 0.0;
  std::vector<std::string> crashes;
};

std::string Fixed(double x, int digits) {
  if (!std::isfinite(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

/// The largest logged position error at t >= after_s (NaN when the flight ended before).
double MaxErrorAfter(const arclmi::scenario::FlightResult& f, double after_s) {
  const std::vector<double> t = f.log.Column("t_s");
  const std::vector<double> e = f.log.Column("position_error_m");
  double worst = std::nan("");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= after_s) worst = std::isnan(worst) ? e[i] : std::max(worst, e[i]);
  }
  return worst;
}

int Usage(const char* why) {
  std::cerr << "envelope_sweep: " << why
            << "\nusage: envelope_sweep CAMPAIGN_FILE [--by KEY_PATH]... [--after-s SECONDS]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return Usage("a campaign file is needed");
  std::vector<std::string> by;
  double after_s = 10.0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--by" && i + 1 < argc) {
      by.emplace_back(argv[++i]);
    } else if (a == "--after-s" && i + 1 < argc) {
      char* end = nullptr;
      after_s = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(after_s >= 0.0)) return Usage("--after-s takes seconds >= 0");
    } else {
      return Usage(("unknown argument '" + a + "'").c_str());
    }
  }
  try {
    const arclmi::campaign::CampaignSource source =
        arclmi::campaign::ReadCampaignSource(argv[1]);
    const CampaignPlan plan = arclmi::campaign::PlanOf(source);
    std::vector<std::size_t> axes;
    for (const std::string& key : by) {
      std::size_t found = plan.spec().grid.size();
      for (std::size_t k = 0; k < plan.spec().grid.size(); ++k) {
        if (plan.spec().grid[k].path.text() == key) found = k;
      }
      if (found == plan.spec().grid.size()) {
        return Usage(("--by " + key + ": not a grid key of the campaign").c_str());
      }
      axes.push_back(found);
    }
    std::map<std::string, Group> groups;
    std::vector<std::string> order;
    const std::uint64_t n = plan.run_count();
    for (std::uint64_t run = 0; run < n; ++run) {
      const arclmi::campaign::RunValues v = plan.Values(run);
      std::string key;
      if (plan.controllers().size() > 1) key = plan.controllers()[v.at.controller];
      for (std::size_t k : axes) {
        key += (key.empty() ? "" : ", ") + plan.spec().grid[k].path.text() + " " +
               arclmi::campaign::NodeText(v.grid[k]);
      }
      if (key.empty()) key = "all";
      if (!groups.count(key)) order.push_back(key);
      Group& g = groups[key];
      const arclmi::scenario::FlightResult f = arclmi::scenario::FlyMission(plan.Flight(v));
      const arclmi::scenario::FlightMetrics& m = f.metrics;
      ++g.runs;
      g.max_tilt_deg = std::max(g.max_tilt_deg, m.max_tilt_deg);
      if (m.rotor_saturation_fraction > 0.0) ++g.clamped;
      if (m.status == arclmi::scenario::FlightStatus::kOk) {
        if (!m.completed) ++g.unfinished;
        g.max_error_m.push_back(m.max_position_error_m);
        g.max_error_late_m.push_back(MaxErrorAfter(f, after_s));
      } else {
        ++g.crashed;
        std::string what = "run " + std::to_string(run);
        for (std::size_t k = 0; k < v.grid.size(); ++k) {
          what += " " + plan.spec().grid[k].path.text() + "=" +
                  arclmi::campaign::NodeText(v.grid[k]);
        }
        g.crashes.push_back(what + ": " + m.reason);
      }
      if ((run + 1) % 20 == 0 || run + 1 == n) {
        std::cerr << "\r" << plan.spec().name << ": " << run + 1 << " / " << n << std::flush;
      }
    }
    std::cerr << "\n";
    std::cout << "| " << plan.spec().name << " | runs | crashed | unfinished | max error median"
              << " / p95 / worst [m] | > 0.10 / > 0.20 m | after " << Fixed(after_s, 0)
              << " s median / worst [m] | rotor limit reached | max tilt [deg] |\n"
              << "|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& key : order) {
      Group& g = groups[key];
      const auto e = arclmi::campaign::Summarise(g.max_error_m);
      const auto l = arclmi::campaign::Summarise(g.max_error_late_m);
      const bool any = e.count > 0, any_late = l.count > 0;
      int above_10 = 0, above_20 = 0;
      for (double x : g.max_error_m) {
        above_10 += x > 0.10 ? 1 : 0;
        above_20 += x > 0.20 ? 1 : 0;
      }
      std::cout << "| " << key << " | " << g.runs << " | " << g.crashed << " | " << g.unfinished
                << " | " << (any ? Fixed(e.median, 3) + " / " + Fixed(e.p95, 3) + " / " +
                                       Fixed(e.max, 3)
                                 : "-")
                << " | " << above_10 << " / " << above_20 << " | "
                << (any_late ? Fixed(l.median, 3) + " / " + Fixed(l.max, 3) : "-") << " | "
                << g.clamped << " | " << Fixed(g.max_tilt_deg, 1) << " |\n";
    }
    for (const std::string& key : order) {
      for (const std::string& c : groups[key].crashes) std::cout << "- crashed: " << c << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "envelope_sweep: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
