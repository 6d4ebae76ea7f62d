// The runners of the built-in missions and of mission files: fly (timed), stage the result
// directory, write the outputs (mission_output.cpp) and report.
#include "arclmi/runner/mission_runs.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <sstream>

#include "arclmi/report/html_report.hpp"
#include "arclmi/report/mat_file.hpp"
#include "arclmi/report/output_directory.hpp"
#include "arclmi/runner/timed_flight.hpp"

namespace arclmi::scenario {
namespace {

std::string OneLine(const FlightResult& f) {
  std::ostringstream s;
  const FlightMetrics& m = f.metrics;
  s << "  status " << RunStatus(m)
    << (RanToEnd(m.status) ? std::string() : std::string(": ") + ToString(m.status)) << " ("
    << m.reason << ")\n"
    << "  max position error " << m.max_position_error_m << " m, rms " << m.rms_position_error_m
    << " m, max altitude error " << m.max_altitude_error_m << " m\n"
    << "  max rotor speed ratio " << m.max_rotor_speed_ratio << ", saturated "
    << 100.0 * m.rotor_saturation_fraction << " % of the time\n"
    << "  mass estimate " << m.mass_estimate_final_kg << " kg (true " << m.true_mass_final_kg
    << " kg); simulated " << m.sim_time_s << " s in " << m.wall_time_s << " s\n";
  return s.str();
}

// One flight of a run, with the label its progress is shown under.
struct FlightJob {
  std::string label;
  FlightConfig config;
};

void ApplyOptions(const MissionRunOptions& options, FlightConfig& c) {
  if (!options.payload_mass_kg) return;
  vehicle::Payload p = c.payload.value_or(vehicle::Payload{});
  p.mass_kg = *options.payload_mass_kg;
  p.Validate();  // the CLI checked the range; a library caller gets the message too
  c.payload = p;
}

// Flies the jobs in order with the progress callback as the flight monitor. Stops after an
// aborted flight (the later ones are not flown); a crash does not stop the others.
std::vector<FlightResult> FlyAll(const std::vector<FlightJob>& jobs,
                                 const MissionRunOptions& options, bool& aborted) {
  std::vector<FlightResult> flights;
  aborted = false;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    FlightMonitor monitor;
    if (options.progress) {
      monitor = [&, i](double t_s) {
        return options.progress(
            RunProgress{jobs[i].label, i, jobs.size(), t_s, jobs[i].config.duration_s});
      };
    }
    flights.push_back(FlyMissionTimed(jobs[i].config, monitor));
    if (flights.back().metrics.status == FlightStatus::kAborted) {
      aborted = true;
      break;
    }
  }
  return flights;
}

// Worst status over the flights: aborted > infeasible > crashed > unfinished > completed.
std::string WorstStatus(std::span<const FlightResult> flights) {
  int worst = 0;
  const char* names[] = {"completed", "unfinished", "crashed", "infeasible", "aborted"};
  for (const FlightResult& f : flights) {
    const std::string s = RunStatus(f.metrics);
    for (int k = 0; k < 5; ++k)
      if (s == names[k]) worst = std::max(worst, k);
  }
  return names[worst];
}

void WriteMat(const std::filesystem::path& dir, const report::TimeSeriesLog& log) {
  report::WriteMatFile(dir / "log.mat", log);
}

// report.html in `dir`; a failure to render is a warning (the run's results and exit code
// stand), a failure to write is the run's failure.
// `log`: the log.csv just written there, if the caller has it (not read back).
void TryHtmlReport(const std::filesystem::path& dir, const std::string& shown,
                   std::vector<std::string>& warnings,
                   const report::TimeSeriesLog* log = nullptr) {
  try {
    report::HtmlReportOptions o;
    o.empty_log_is_error = false;  // a flight whose design failed logs nothing: say why
    o.log = log;
    report::WriteHtmlReport(dir, o);
  } catch (const report::ReportIoError&) {
    throw;  // a file of the run could not be written (a full disk): the run is not committed
  } catch (const std::exception& e) {
    warnings.push_back("report.html not written for " + shown + ": " + e.what());
  }
}

// The caller's files (MissionRunOptions::extra_files) into the staging directory.
void WriteExtraFiles(const report::StagedDirectory& staged, const MissionRunOptions& options) {
  for (const auto& [name, text] : options.extra_files) {
    const std::filesystem::path path = staged.path() / name;
    std::filesystem::create_directories(path.parent_path());
    report::WriteTextFile(path, text);
  }
}

// Asks the progress callback once more at the end; false: the user interrupted meanwhile.
bool StillWanted(const MissionRunOptions& options, const std::vector<FlightJob>& jobs) {
  if (!options.progress || jobs.empty()) return true;
  const FlightJob& last = jobs.back();
  return options.progress(RunProgress{last.label, jobs.size() - 1, jobs.size(),
                                      last.config.duration_s, last.config.duration_s});
}

// What makes a run a success (exit 0): a mission run, that its flight completed the mission
// (every waypoint and hold); a comparison, that every flight ran to the end: a controller that
// is too slow to finish its waypoints in time is a result of the comparison, a crash is not.
enum class Success { kMissionCompleted, kEveryFlightRanToTheEnd };

MissionRunReport Finish(const std::string& name, report::StagedDirectory& staged,
                        nlohmann::json summary, const std::vector<FlightResult>& flights,
                        bool aborted, const std::string& details,
                        std::vector<std::string> warnings, Success success) {
  MissionRunReport r;
  r.status = aborted ? "aborted" : WorstStatus(flights);
  r.ok = !aborted && !flights.empty();
  for (const FlightResult& f : flights) {
    r.ok = r.ok && (success == Success::kMissionCompleted ? f.metrics.completed
                                                          : RanToEnd(f.metrics.status));
  }
  r.summary = std::move(summary);
  r.warnings = std::move(warnings);
  std::ostringstream msg;
  if (aborted) {
    r.out_dir = staged.path();
    r.committed = false;
    msg << name << ": interrupted; partial results (not committed) in " << r.out_dir.string()
        << "\n"
        << details;
  } else {
    r.out_dir = staged.Commit();
    r.committed = true;
    // The outcome in words: a comparison whose flights all ran to the end is a result even if
    // one of them is unfinished (its table says so).
    std::string head = r.ok ? "completed" : "FAILED (" + r.status + ")";
    if (r.ok && r.status != "completed") head = "every flight ran to the end (" + r.status + ")";
    if (!r.ok && flights.size() == 1) head += ": " + flights.front().metrics.reason;
    msg << name << ": " << head << "\n"
        << details << "results in " << r.out_dir.string() << "\n";
  }
  r.message = msg.str();
  return r;
}

MissionRunReport RunSingleFlight(const std::string& name, FlightConfig config,
                                 const MissionRunOptions& options,
                                 const nlohmann::json& extra_summary) {
  ApplyOptions(options, config);
  report::StagedDirectory staged(options.out_dir);
  WriteExtraFiles(staged, options);
  const std::vector<FlightJob> jobs = {{name, std::move(config)}};
  bool aborted = false;
  const std::vector<FlightResult> flights = FlyAll(jobs, options, aborted);
  const FlightResult& f = flights.front();
  nlohmann::json summary = SummaryJson(f);
  summary.update(extra_summary);
  WriteFlightOutputs(staged.path(), f, options.plots && !aborted, &summary);
  if (options.mat) WriteMat(staged.path(), f.log);
  std::vector<std::string> warnings;
  if (!aborted && options.html_report) TryHtmlReport(staged.path(), name, warnings, &f.log);
  // Last chance for an interruption during the writing (gnuplot, report) before the commit.
  if (!aborted && !StillWanted(options, jobs)) {
    aborted = true;
    summary["status"] = "aborted";
    summary["reason"] = "interrupted after the flight, while writing the results";
    report::WriteJsonFile(staged.path() / "summary.json", summary);
  }
  return Finish(name, staged, summary, flights, aborted, OneLine(f), std::move(warnings),
                Success::kMissionCompleted);
}

}  // namespace

double RunProgress::Fraction() const {
  if (flight_count == 0) return 0.0;
  const double within = duration_s > 0.0 ? std::clamp(t_s / duration_s, 0.0, 1.0) : 1.0;
  return std::clamp(
      (static_cast<double>(flight_index) + within) / static_cast<double>(flight_count), 0.0, 1.0);
}

MissionRunReport RunPackageDelivery(const MissionRunOptions& options) {
  return RunSingleFlight("package-delivery", PackageDeliveryConfig(), options,
                         nlohmann::json::object());
}

MissionRunReport RunBuildingInspection(const MissionRunOptions& options) {
  return RunSingleFlight("building-inspection", BuildingInspectionConfig(options.seed), options,
                         {{"dryden_seed", options.seed}});
}

MissionRunReport RunControllerComparison(const MissionRunOptions& options) {
  std::vector<FlightConfig> configs;
  for (const std::string& controller : ComparisonControllers())
    configs.push_back(ControllerComparisonConfig(controller));
  return RunFlights("controller-comparison", std::move(configs), options);
}

MissionRunReport RunFlights(const std::string& name, std::vector<FlightConfig> configs,
                            const MissionRunOptions& options) {
  if (configs.empty()) throw std::invalid_argument("RunFlights: no flight");
  if (configs.size() == 1) {
    nlohmann::json extra = nlohmann::json::object();
    if (configs.front().wind.turbulence)
      extra["dryden_seed"] = configs.front().wind.turbulence->seed;
    return RunSingleFlight(name, std::move(configs.front()), options, extra);
  }
  ComparisonPlan plan;
  for (const FlightConfig& c : configs) plan.controllers.push_back(c.controller);
  return RunComparison(name, configs.front(), plan, options);
}

namespace {

// One job per flight of the plan, labelled by its controller (and seed).
std::vector<FlightJob> ComparisonJobs(std::vector<FlightConfig> configs, const ComparisonPlan& plan,
                                      const MissionRunOptions& options) {
  const std::size_t per_seed = plan.controllers.size();
  std::vector<FlightJob> jobs;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    ApplyOptions(options, configs[i]);
    std::string label = configs[i].controller;
    if (!plan.seeds.empty())
      label = "seed " + std::to_string(plan.seeds[i / per_seed]) + " " + label;
    jobs.push_back({label, std::move(configs[i])});
  }
  return jobs;
}

// What writing the flights gathers for the run's summary and message.
struct ComparisonNotes {
  std::ostringstream details;  // the message's lines per flight
  std::ostringstream reasons;  // why each flight that did not complete did not
  std::vector<std::filesystem::path> report_dirs;  // every directory that gets a report.html
};

// A flight's lines in the run's message: its outcome and its window metrics.
std::string FlightDetails(const FlightResult& f, const std::string& label) {
  std::ostringstream details;
  details << " " << label << ":\n" << OneLine(f);
  if (f.config.gust_window_s) {
    details << "  max |h_e| in the gust (" << f.config.gust_window_s->first << "-"
            << f.config.gust_window_s->second << " s) " << f.metrics.max_altitude_error_gust_m
            << " m\n";
  }
  if (f.config.late_window_start_s) {
    details << "  mean |h_e| after " << *f.config.late_window_start_s << " s "
            << f.metrics.mean_altitude_error_after_m << " m\n";
  }
  return details.str();
}

// One seed's flights (all of them without seeds) into dir: each controller's directory, the
// overlay log and figures, and with seeds the seed's own summary and comparison table.
void WriteSeedGroup(const std::string& name, std::span<const FlightResult> group,
                    const std::filesystem::path& dir, std::optional<std::uint64_t> seed,
                    const ComparisonPlan& plan, const MissionRunOptions& options, bool plots,
                    nlohmann::json& summary, ComparisonNotes& notes) {
  std::filesystem::create_directories(dir);
  nlohmann::json group_summary = nlohmann::json::object();
  if (seed) {
    group_summary["mission"] = name;
    group_summary["dryden_seed"] = *seed;
  }
  nlohmann::json& per_controller = seed ? group_summary : summary;
  std::ostringstream group_reasons;
  for (const FlightResult& f : group) {
    const std::string& controller = f.config.controller;
    nlohmann::json s = SummaryJson(f);
    if (f.config.wind.turbulence) s["dryden_seed"] = f.config.wind.turbulence->seed;
    per_controller[controller] = s;
    const std::filesystem::path sub = dir / controller;
    std::filesystem::create_directories(sub);
    WriteFlightOutputs(sub, f, plots, &s);
    if (options.mat) WriteMat(sub, f.log);
    notes.report_dirs.push_back(sub);
    const std::string label =
        seed ? "seed " + std::to_string(*seed) + " " + controller : controller;
    if (!f.metrics.completed) {
      notes.reasons << (notes.reasons.tellp() > 0 ? "; " : "") << label << ": "
                    << f.metrics.reason;
      group_reasons << (group_reasons.tellp() > 0 ? "; " : "") << controller << ": "
                    << f.metrics.reason;
    }
    notes.details << FlightDetails(f, label);
  }
  const report::TimeSeriesLog combined = WriteComparisonOutputs(dir, group, plots);
  if (options.mat && combined.rows() > 0) WriteMat(dir, combined);
  if (!seed) return;
  group_summary["status"] = WorstStatus(group);
  group_summary["reason"] =
      group_reasons.str().empty() ? "every flight completed" : group_reasons.str();
  report::WriteJsonFile(dir / "summary.json", group_summary);
  const ComparisonPlan one_seed{plan.controllers, {*seed}};
  report::WriteJsonFile(dir / "comparison.json", ComparisonTableJson(name, group, one_seed));
  notes.report_dirs.push_back(dir);
}

// The run's top summary before the flights' outcomes: the mission and, with seeds, the plan.
nlohmann::json ComparisonSummaryHead(const std::string& name, const ComparisonPlan& plan) {
  nlohmann::json summary = nlohmann::json::object();
  summary["mission"] = name;
  if (plan.seeds.empty()) return summary;
  summary["controllers"] = nlohmann::json::array();
  for (const std::string& controller : plan.controllers)
    summary["controllers"].push_back(controller);
  summary["seeds"] = plan.seeds;
  return summary;
}

// The table over every flight (comparison.json, comparison.md) and the run's summary.json.
void WriteComparisonTables(const std::string& name, std::span<const FlightResult> flights,
                           const ComparisonPlan& plan, const std::filesystem::path& out,
                           bool aborted, const ComparisonNotes& notes, nlohmann::json& summary) {
  const nlohmann::json table = ComparisonTableJson(name, flights, plan);
  report::WriteJsonFile(out / "comparison.json", table);
  report::WriteTextFile(out / "comparison.md", ComparisonTableMarkdown(table));
  summary["status"] = aborted ? std::string("aborted") : WorstStatus(flights);
  summary["reason"] = aborted                       ? "interrupted"
                      : notes.reasons.str().empty() ? "every flight completed"
                                                    : notes.reasons.str();
  report::WriteJsonFile(out / "summary.json", summary);
}

}  // namespace

MissionRunReport RunComparison(const std::string& name, const FlightConfig& base,
                               const ComparisonPlan& plan, const MissionRunOptions& options) {
  // ComparisonFlights validates the plan.
  const std::vector<FlightJob> jobs = ComparisonJobs(ComparisonFlights(base, plan), plan, options);
  const std::size_t per_seed = plan.controllers.size();
  report::StagedDirectory staged(options.out_dir);
  WriteExtraFiles(staged, options);
  bool aborted = false;
  const std::vector<FlightResult> flights = FlyAll(jobs, options, aborted);
  const bool plots = options.plots && !aborted;

  nlohmann::json summary = ComparisonSummaryHead(name, plan);
  ComparisonNotes notes;
  for (std::size_t first = 0; first < flights.size(); first += per_seed) {
    // This seed's flights, in place (each holds its whole log).
    const std::span<const FlightResult> group =
        std::span(flights).subspan(first, std::min(per_seed, flights.size() - first));
    std::optional<std::uint64_t> seed;
    if (!plan.seeds.empty()) seed = plan.seeds[first / per_seed];
    const std::filesystem::path dir =
        seed ? staged.path() / ("seed-" + std::to_string(*seed)) : staged.path();
    WriteSeedGroup(name, group, dir, seed, plan, options, plots, summary, notes);
  }
  WriteComparisonTables(name, flights, plan, staged.path(), aborted, notes, summary);
  std::vector<std::string> warnings;
  if (!aborted && options.html_report) {
    notes.report_dirs.push_back(staged.path());
    for (const std::filesystem::path& d : notes.report_dirs)
      TryHtmlReport(d, d == staged.path() ? name : d.lexically_relative(staged.path()).string(),
                    warnings);
  }
  // Last chance for an interruption during the writing (gnuplot, reports) before the commit.
  if (!aborted && !StillWanted(options, jobs)) {
    aborted = true;
    summary["status"] = "aborted";
    summary["reason"] = "interrupted after the flights, while writing the results";
    report::WriteJsonFile(staged.path() / "summary.json", summary);
  }
  return Finish(name, staged, summary, flights, aborted, notes.details.str(), std::move(warnings),
                Success::kEveryFlightRanToTheEnd);
}

const std::vector<BuiltInMission>& BuiltInMissions() {
  static const std::vector<BuiltInMission> kMissions = {
      {"package-delivery",
       "Section 3.3.1: 10 m -> 5 m, release 0.5 kg, back to 10 m in a 1 m/s wind",
       RunPackageDelivery, PackageDeliveryConfig},
      {"controller-comparison",
       "Figures 3.16-3.17: sinusoidal altitude, 7 m/s gust, drop at 10 s; arc-lmi, "
       "direct-adaptive, drc",
       RunControllerComparison,
       [] { return ControllerComparisonConfig(ComparisonControllers().front()); }},
      {"building-inspection",
       "Section 3.3.2: 0.25 kg around a building corner in Dryden turbulence and a 7 m/s gust",
       RunBuildingInspection, [] { return BuildingInspectionConfig(); }},
  };
  return kMissions;
}

}  // namespace arclmi::scenario
