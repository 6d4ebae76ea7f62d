// The flight-envelope sweeps of docs/autopilot.md "Flight envelope": each campaign file's runs
// flown one after the other (one core; no files written) and summarised per group of grid
// values as one Markdown table row: runs, crashes, unfinished flights, the max 3-D position
// error (median, p95, worst over the runs that ran to the end; how many above 0.10 and 0.20 m),
// the worst logged error after the first `--after-s` seconds (the missions start level with the
// full steady wind blowing: a step no outer loop beats while the attitude lags), the runs that
// reached a rotor limit, the largest tilt, and each crash with its time. With --estimation (for
// flights with sensors) four more columns: the largest position and attitude estimation errors
// of each run against the truth (median / worst over the runs that ran to the end), the largest
// tilt on the estimate the controller flew (the estimate's Euler angles in the log), and the GPS
// fixes the filter's gate rejected (summed over the runs).
//
// --controllers all (or NAME,NAME,...) flies every sample of the campaign with each of those
// registered controllers instead of the campaign's: a campaign file flies only controllers that
// accept the mission's design values (the shipped missions' are the ARC-LMI family's), while
// here a controller that refuses them flies with its own defaults, as
// tests/scenario/sensors_in_loop_test.cpp flies them.
//
//   envelope_sweep CAMPAIGN_FILE [--by KEY_PATH]... [--after-s 10] [--estimation]
//                  [--controllers all|NAME,...]
//
// --by groups the runs by the values of those grid keys (the controller is always a group key
// when the campaign flies several); without it every run is one group. The rows are the same
// for the same campaign file (the flights are deterministic). scripts/envelope-sweeps.sh runs
// the sweeps of the docs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "arclmi/campaign/campaign_run.hpp"
#include "arclmi/campaign/key_path.hpp"
#include "arclmi/campaign/statistics.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/scenario/flight.hpp"

namespace {

using arclmi::campaign::CampaignPlan;

struct Group {
  int runs = 0, crashed = 0, unfinished = 0, clamped = 0;
  std::vector<double> max_error_m, max_error_late_m;
  double max_tilt_deg = 0.0;
  std::vector<std::string> crashes;
  // --estimation
  std::vector<double> max_position_estimate_error_m, max_attitude_estimate_error_deg;
  double max_estimated_tilt_deg = std::nan("");  // NaN until a flight with sensors
  std::int64_t gps_rejected = 0;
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

/// [deg] the largest tilt of the logged estimate (its roll and pitch columns; NaN without them).
double MaxEstimatedTiltDeg(const arclmi::scenario::FlightResult& f) {
  const std::vector<std::string>& columns = f.log.columns();
  if (std::find(columns.begin(), columns.end(), "phi_est_rad") == columns.end()) {
    return std::nan("");
  }
  const std::vector<double> phi = f.log.Column("phi_est_rad");
  const std::vector<double> theta = f.log.Column("theta_est_rad");
  double worst_cos = 1.0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    worst_cos = std::min(worst_cos, std::cos(phi[i]) * std::cos(theta[i]));
  }
  return std::acos(worst_cos) * 180.0 / std::numbers::pi;
}

std::string MedianWorst(std::vector<double>& values, int digits) {
  const auto s = arclmi::campaign::Summarise(values);
  return s.count > 0 ? Fixed(s.median, digits) + " / " + Fixed(s.max, digits) : "-";
}

int Usage(const char* why) {
  std::cerr << "envelope_sweep: " << why
            << "\nusage: envelope_sweep CAMPAIGN_FILE [--by KEY_PATH]... [--after-s SECONDS]"
               " [--estimation] [--controllers all|NAME,...]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return Usage("a campaign file is needed");
  std::vector<std::string> by;
  double after_s = 10.0;
  bool estimation = false;
  std::vector<std::string> override_controllers;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--by" && i + 1 < argc) {
      by.emplace_back(argv[++i]);
    } else if (a == "--after-s" && i + 1 < argc) {
      char* end = nullptr;
      after_s = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(after_s >= 0.0)) return Usage("--after-s takes seconds >= 0");
    } else if (a == "--estimation") {
      estimation = true;
    } else if (a == "--controllers" && i + 1 < argc) {
      const std::string list = argv[++i];
      if (list == "all") {
        override_controllers = arclmi::controllers::ControllerNames();
      } else {
        std::size_t from = 0;
        while (from <= list.size()) {
          const std::size_t comma = std::min(list.find(',', from), list.size());
          override_controllers.push_back(list.substr(from, comma - from));
          from = comma + 1;
        }
      }
      for (const std::string& name : override_controllers) {
        if (!arclmi::controllers::FindController(name)) {
          return Usage(("--controllers: '" + name + "' is not a registered controller").c_str());
        }
      }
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
    const std::size_t flights_per_run =
        override_controllers.empty() ? 1 : override_controllers.size();
    std::uint64_t flown = 0;
    const std::uint64_t total = override_controllers.empty()
                                    ? n
                                    : n / plan.controllers().size() * flights_per_run;
    for (std::uint64_t flight = 0; flight < n * flights_per_run; ++flight) {
      const std::uint64_t run = flight / flights_per_run;
      const arclmi::campaign::RunValues v = plan.Values(run);
      // With --controllers: each sample once (its first controller's run), by each controller.
      if (!override_controllers.empty() && v.at.controller != 0) continue;
      arclmi::scenario::FlightConfig config = plan.Flight(v);
      std::string key;
      if (!override_controllers.empty()) {
        config.controller = override_controllers[flight % flights_per_run];
        try {
          arclmi::controllers::RequireController(config.controller).check(config.design_values);
        } catch (const std::invalid_argument&) {
          config.design_values = {};  // the controller's own defaults
        }
        key = config.controller;
      } else if (plan.controllers().size() > 1) {
        key = plan.controllers()[v.at.controller];
      }
      for (std::size_t k : axes) {
        key += (key.empty() ? "" : ", ") + plan.spec().grid[k].path.text() + " " +
               arclmi::campaign::NodeText(v.grid[k]);
      }
      if (key.empty()) key = "all";
      if (!groups.count(key)) order.push_back(key);
      Group& g = groups[key];
      const arclmi::scenario::FlightResult f = arclmi::scenario::FlyMission(config);
      const arclmi::scenario::FlightMetrics& m = f.metrics;
      ++g.runs;
      g.max_tilt_deg = std::max(g.max_tilt_deg, m.max_tilt_deg);
      if (m.rotor_saturation_fraction > 0.0) ++g.clamped;
      if (estimation) {
        const double tilt = MaxEstimatedTiltDeg(f);
        if (!(tilt <= g.max_estimated_tilt_deg)) {  // the larger, NaN if neither is a number
          g.max_estimated_tilt_deg = std::isnan(tilt) ? g.max_estimated_tilt_deg : tilt;
        }
        g.gps_rejected += m.gps_rejected;
      }
      if (m.status == arclmi::scenario::FlightStatus::kOk) {
        if (!m.completed) ++g.unfinished;
        g.max_error_m.push_back(m.max_position_error_m);
        g.max_error_late_m.push_back(MaxErrorAfter(f, after_s));
        if (m.estimation_errors) {
          g.max_position_estimate_error_m.push_back(m.estimation_errors->max_position_error_m);
          g.max_attitude_estimate_error_deg.push_back(m.estimation_errors->max_attitude_error_deg);
        }
      } else {
        ++g.crashed;
        std::string what = "run " + std::to_string(run);
        if (!override_controllers.empty()) what += " " + config.controller;
        for (std::size_t k = 0; k < v.grid.size(); ++k) {
          what += " " + plan.spec().grid[k].path.text() + "=" +
                  arclmi::campaign::NodeText(v.grid[k]);
        }
        g.crashes.push_back(what + ": " + m.reason);
      }
      ++flown;
      if (flown % 20 == 0 || flown == total) {
        std::cerr << "\r" << plan.spec().name << ": " << flown << " / " << total << std::flush;
      }
    }
    std::cerr << "\n";
    std::cout << "| " << plan.spec().name << " | runs | crashed | unfinished | max error median"
              << " / p95 / worst [m] | > 0.10 / > 0.20 m | after " << Fixed(after_s, 0)
              << " s median / worst [m] | rotor limit reached | max tilt [deg] |"
              << (estimation ? " max position estimate error median / worst [m] | max attitude"
                               " estimate error median / worst [deg] | max tilt on the estimate"
                               " [deg] | GPS fixes rejected |"
                             : "")
              << "\n|---|---|---|---|---|---|---|---|---|" << (estimation ? "---|---|---|---|" : "")
              << "\n";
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
                << g.clamped << " | " << Fixed(g.max_tilt_deg, 1) << " |";
      if (estimation) {
        std::cout << " " << MedianWorst(g.max_position_estimate_error_m, 3) << " | "
                  << MedianWorst(g.max_attitude_estimate_error_deg, 2) << " | "
                  << Fixed(g.max_estimated_tilt_deg, 1) << " | " << g.gps_rejected << " |";
      }
      std::cout << "\n";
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
