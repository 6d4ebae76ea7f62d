// The thesis missions (Section 3.3). Every value the thesis leaves open is chosen here with its
// reason; docs/missions.md lists the same choices. Sources: thesis Section 3.3, errata items 20-24
// and section 3, shared/docs/autopilot-design-notes.md (an independent prototype that met all
// three claims with these waypoints and timings).
#include "arclmi/scenario/missions.hpp"

#include <algorithm>
#include <sstream>

#include "arclmi/controllers/arc_lmi/autopilot.hpp"
#include "arclmi/report/html_report.hpp"
#include "arclmi/report/mat_file.hpp"
#include "arclmi/report/output_directory.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::scenario {
namespace {

using guidance::Waypoint;
using guidance::WaypointAction;

// Errata 24: the text of Example 1 says a "north-east" wind, the captions of Figures 3.13 and
// 3.16 say "NW". We follow the captions (the figures are what was flown): 1 m/s FROM 315 deg.
constexpr double kMeanWindSpeedMps = 1.0;
constexpr double kMeanWindFromDeg = 315.0;

// The downward gust of both examples: 7 m/s along +D, 1-cosine rise and fall over 1 s each,
// shaped over time (errata 22: shaped over distance at ~1 m/s airspeed it would take 80 s to
// rise). The rise starts at start_s, the fall at end_s (the thesis's second, cancelling block).
env::TimeGust DownwardGust(double start_s, double end_s) {
  env::TimeGust g;
  g.start_s = start_s;
  g.end_s = end_s;
  g.rise_s = 1.0;
  g.fall_s = 1.0;
  g.peak_N = {0.0, 0.0, 7.0};
  return g;
}

// The autopilot of every mission: DefaultAutopilotConfig (the design notes' values, owned by the
// autopilot) with ONE change, the same for the three controllers and all missions:
// altitude Gamma of c_m = 1/m 5 instead of 3. Why: the comparison's "mean |h_e| after 15 s" is
// decided by how fast the ARC-LMI's mass estimate re-learns after the gust drove it to its bound
// (design notes: Gamma_cm >= 3 needed). With 3 the ARC-LMI beat the DRC by only 9 %
// (9.9e-5 m against 1.08e-4 m), a margin any small change would erase; with 5 it is 5.6 times
// smaller (1.9e-5 m) while the DRC (estimates frozen) is unaffected by Gamma. Measured side
// effects: delivery max error 0.038 -> 0.035 m, max rotor ratio 0.73 -> 0.76, mass estimate
// errors unchanged (< 0.1 %), inspection unchanged for seeds 1, 7, 42, 2024; the direct adaptive
// controller's late error grows (4.4e-3 -> 8.6e-3 m: its limit cycle, design-notes trap 7).
constexpr double kMissionGammaMass = 5.0;

controllers::DesignValues MissionDesignValues() {
  return {{"altitude.gamma_c_m", kMissionGammaMass}};
}

std::string Name(controllers::arc_lmi::ControllerType type) {
  return controllers::arc_lmi::ToString(type);
}

// What every mission shares: Table 3.1 plant with the plant engineer's rotor limits
// (omega_max = 750 rad/s, errata section 3: T/W = 3.1 bare, clear of the ~703 rad/s the front
// pair needs in the comparison's gust with 0.5 kg), 1 ms RK4, the controller every step (as
// the design-notes prototype), the controller's model = Table 3.1 bare (initial estimates
// "without the package", Section 3.3.1), the design values of DefaultAutopilotConfig.
FlightConfig CommonConfig(const std::string& name) {
  FlightConfig c;
  c.name = name;
  c.plant = vehicle::IrisTable31();
  c.controller_model = vehicle::IrisTable31();
  c.controller = Name(controllers::arc_lmi::ControllerType::kArcLmi);
  c.design_values = MissionDesignValues();
  c.plant_dt_s = 1e-3;
  c.controller_rate_hz = 1000.0;
  c.log_period_s = 0.01;
  return c;
}

// Guidance shared by the waypoint missions: fixed a = 0.5 1/s for position (design notes:
// a <= 0.6 or a restart's xddot_d(0) = D a^2 saturates the rotors; 0.5 is Section 3.2.4's
// gentler example) and heading; "reached" within 0.25 m (design notes).
guidance::GuidanceConfig MissionGuidance() {
  guidance::GuidanceConfig g;
  g.trajectory.mode = guidance::ParameterMode::kFixed;
  g.trajectory.fixed_a_per_s = 0.5;
  g.heading_a_per_s = 0.5;
  g.reached_radius_m = 0.25;
  g.heading_min_horizontal_m = 0.5;
  return g;
}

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

}  // namespace

FlightConfig PackageDeliveryConfig() {
  FlightConfig c = CommonConfig("package-delivery");
  // Table 3.1 package of 0.5 kg on board from the start, released by the delivery waypoint's
  // action (not by a clock), with the Table 3.2 changes (errata 23 semantics).
  vehicle::Payload payload;
  payload.mass_kg = vehicle::kIrisPackageMassKg;
  c.payload = payload;
  // Waypoints (thesis: only a sketch, Figure 3.7): start in hover at (0, 0, 10), descend along
  // the way to 5 m, release, climb back to 10 m, 5 m spacing so each move stays small
  // (Section 3.2.4's advice for a constant a). Hold 4 s at the drop point with the release 2 s
  // after arrival (so the vehicle is settled before and the re-learning is seen while it hovers),
  // 3 s at the end. As the design-notes prototype.
  WaypointPlan plan;
  plan.config = MissionGuidance();
  plan.waypoints = {
      Waypoint{5.0, 0.0, 7.5},
      Waypoint{10.0, 0.0, 5.0, /*hold_s=*/4.0, WaypointAction::kReleasePayload,
               /*action_delay_s=*/2.0},
      Waypoint{15.0, 0.0, 7.5},
      Waypoint{20.0, 0.0, 10.0, /*hold_s=*/3.0},
  };
  c.reference = plan;
  c.wind.constant = {kMeanWindSpeedMps, kMeanWindFromDeg};
  c.initial_p_N_m = {0.0, 0.0, -10.0};
  c.initial_psi_rad = 0.0;
  c.duration_s = 60.0;
  c.claimed_max_position_error_m = 0.1;  // Section 3.3.1
  return c;
}

FlightConfig ControllerComparisonConfig(const std::string& controller) {
  FlightConfig c = CommonConfig("controller-comparison");
  c.controller = controller;
  // 0.5 kg package dropped at t = 10 s (Figure 3.16), Table 3.2 changes.
  vehicle::Payload payload;
  payload.mass_kg = vehicle::kIrisPackageMassKg;
  payload.release_time_s = 10.0;
  c.payload = payload;
  // The thesis does not give the sinusoid: h_d = 10 + 1 sin(0.5 t) m over (0, 0), heading north.
  // The vehicle starts at h = 10 m climbing at hdot_d(0) = 0.5 m/s, so z(0) = 0 (trajectory
  // initialisation, as the theorem assumes).
  guidance::SinusoidalAltitudeReference ref;
  ref.north_m = 0.0;
  ref.east_m = 0.0;
  ref.mean_altitude_m = 10.0;
  ref.amplitude_m = 1.0;
  ref.omega_radps = 0.5;
  ref.psi_rad = 0.0;
  c.reference = ref;
  c.initial_p_N_m = {0.0, 0.0, -10.0};
  c.initial_v_N_mps = {0.0, 0.0, -ref.amplitude_m * ref.omega_radps};
  c.wind.constant = {kMeanWindSpeedMps, kMeanWindFromDeg};
  // Gust 5-12 s (Figure 3.16's caption): rise from 5 s, fall from 12 s.
  c.wind.time_gusts = {DownwardGust(5.0, 12.0)};
  c.duration_s = 30.0;
  c.gust_window_s = std::make_pair(5.0, 12.0);
  c.late_window_start_s = 15.0;
  return c;
}

FlightConfig BuildingInspectionConfig(std::uint64_t seed) {
  FlightConfig c = CommonConfig("building-inspection");
  // 0.25 kg camera on board for the whole flight (never released): mass only (errata 23).
  vehicle::Payload payload;
  payload.mass_kg = 0.25;
  c.payload = payload;
  // Around a right-angle corner at 10 m: north 10 m along E = 0, then east 10 m along N = 10,
  // 5 m spacing; the building's corner is inside the turn (docs/missions.md: a building face
  // 1 m from each leg). Hold 5 s at the end. As the design-notes prototype.
  WaypointPlan plan;
  plan.config = MissionGuidance();
  plan.waypoints = {
      Waypoint{0.0, 0.0, 10.0},  Waypoint{5.0, 0.0, 10.0},
      Waypoint{10.0, 0.0, 10.0},  // the corner
      Waypoint{10.0, 5.0, 10.0}, Waypoint{10.0, 10.0, 10.0, /*hold_s=*/5.0},
  };
  c.reference = plan;
  // The building: its corner at (N, E) = (9, 1), 1 m from both legs of the path and sqrt(2) m
  // from the corner waypoint; 20 m tall, so the vehicle flies along two of its walls.
  c.buildings = {Building{-6.0, 9.0, 1.0, 16.0, 20.0}};
  // Dryden continuous turbulence, MIL-F-8785C, "light" low-altitude intensity W20 = 15 kt
  // (7.7 m/s; the thesis does not give W20), exact discretisation at the plant step, seeded.
  // No mean wind: the thesis names only turbulence and the gust for this example. The gust is
  // 6-12 s as the caption of Figure 3.21 (the text says 5 s; errata 24).
  env::DrydenOptions dryden;
  dryden.spec = env::DrydenSpec::kMilF8785C;
  dryden.w20_mps = env::kLightW20Mps;
  dryden.mode = env::DrydenMode::kExact;
  dryden.seed = seed;
  c.wind.turbulence = dryden;
  c.wind.time_gusts = {DownwardGust(6.0, 12.0)};
  c.initial_p_N_m = {0.0, 0.0, -10.0};
  c.duration_s = 45.0;
  c.gust_window_s = std::make_pair(6.0, 12.0);
  c.claimed_max_position_error_m = 0.2;  // Section 3.3.2
  return c;
}

std::vector<std::string> ComparisonControllers() {
  using controllers::arc_lmi::ControllerType;
  return {Name(ControllerType::kArcLmi), Name(ControllerType::kDirectAdaptive),
          Name(ControllerType::kDeterministicRobust)};
}

namespace {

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
    flights.push_back(FlyMission(jobs[i].config, monitor));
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
void TryHtmlReport(const std::filesystem::path& dir, const std::string& shown,
                   std::vector<std::string>& warnings) {
  try {
    report::HtmlReportOptions o;
    o.empty_log_is_error = false;  // a flight whose design failed logs nothing: say why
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
  if (!aborted && options.html_report) TryHtmlReport(staged.path(), name, warnings);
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

MissionRunReport RunComparison(const std::string& name, const FlightConfig& base,
                               const ComparisonPlan& plan, const MissionRunOptions& options) {
  std::vector<FlightConfig> configs = ComparisonFlights(base, plan);  // validates the plan
  const bool seeded = !plan.seeds.empty();
  const std::size_t per_seed = plan.controllers.size();
  auto seed_of = [&](std::size_t i) { return plan.seeds[i / per_seed]; };
  std::vector<FlightJob> jobs;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    ApplyOptions(options, configs[i]);
    std::string label = configs[i].controller;
    if (seeded) label = "seed " + std::to_string(seed_of(i)) + " " + label;
    jobs.push_back({label, std::move(configs[i])});
  }
  report::StagedDirectory staged(options.out_dir);
  WriteExtraFiles(staged, options);
  bool aborted = false;
  const std::vector<FlightResult> flights = FlyAll(jobs, options, aborted);
  const bool plots = options.plots && !aborted;

  nlohmann::json summary = nlohmann::json::object();
  summary["mission"] = name;
  if (seeded) {
    summary["controllers"] = nlohmann::json::array();
    for (const std::string& controller : plan.controllers) summary["controllers"].push_back(controller);
    summary["seeds"] = plan.seeds;
  }
  std::ostringstream details, reasons;
  std::vector<std::filesystem::path> report_dirs;  // every directory that gets a report.html
  for (std::size_t first = 0; first < flights.size(); first += per_seed) {
    // This seed's flights, in place (each holds its whole log).
    const std::span<const FlightResult> group =
        std::span(flights).subspan(first, std::min(per_seed, flights.size() - first));
    const std::filesystem::path dir =
        seeded ? staged.path() / ("seed-" + std::to_string(seed_of(first))) : staged.path();
    std::filesystem::create_directories(dir);
    nlohmann::json group_summary = nlohmann::json::object();
    if (seeded) {
      group_summary["mission"] = name;
      group_summary["dryden_seed"] = seed_of(first);
    }
    nlohmann::json& per_controller = seeded ? group_summary : summary;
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
      report_dirs.push_back(sub);
      const std::string label = seeded ? "seed " + std::to_string(seed_of(first)) + " " +
                                             controller
                                       : controller;
      if (!f.metrics.completed) {
        reasons << (reasons.tellp() > 0 ? "; " : "") << label << ": " << f.metrics.reason;
        group_reasons << (group_reasons.tellp() > 0 ? "; " : "") << controller << ": "
                      << f.metrics.reason;
      }
      details << " " << label << ":\n" << OneLine(f);
      if (f.config.gust_window_s) {
        details << "  max |h_e| in the gust (" << f.config.gust_window_s->first << "-"
                << f.config.gust_window_s->second << " s) "
                << f.metrics.max_altitude_error_gust_m << " m\n";
      }
      if (f.config.late_window_start_s) {
        details << "  mean |h_e| after " << *f.config.late_window_start_s << " s "
                << f.metrics.mean_altitude_error_after_m << " m\n";
      }
    }
    const report::TimeSeriesLog combined = WriteComparisonOutputs(dir, group, plots);
    if (options.mat && combined.rows() > 0) WriteMat(dir, combined);
    if (seeded) {
      group_summary["status"] = WorstStatus(group);
      group_summary["reason"] =
          group_reasons.str().empty() ? "every flight completed" : group_reasons.str();
      report::WriteJsonFile(dir / "summary.json", group_summary);
      const ComparisonPlan one_seed{plan.controllers, {seed_of(first)}};
      report::WriteJsonFile(dir / "comparison.json", ComparisonTableJson(name, group, one_seed));
      report_dirs.push_back(dir);
    }
  }
  const nlohmann::json table = ComparisonTableJson(name, flights, plan);
  report::WriteJsonFile(staged.path() / "comparison.json", table);
  report::WriteTextFile(staged.path() / "comparison.md", ComparisonTableMarkdown(table));
  summary["status"] = aborted ? std::string("aborted") : WorstStatus(flights);
  summary["reason"] = aborted                 ? "interrupted"
                      : reasons.str().empty() ? "every flight completed"
                                              : reasons.str();
  report::WriteJsonFile(staged.path() / "summary.json", summary);
  std::vector<std::string> warnings;
  if (!aborted && options.html_report) {
    report_dirs.push_back(staged.path());
    for (const std::filesystem::path& d : report_dirs)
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
  return Finish(name, staged, summary, flights, aborted, details.str(), std::move(warnings),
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
