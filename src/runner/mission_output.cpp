// Outputs of a mission run: CSV logs, summary.json and the figures (the I/O edge).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include "arclmi/config/vehicle_file.hpp"
#include "arclmi/report/gnuplot.hpp"
#include "arclmi/report/html_report.hpp"
#include "arclmi/report/output_directory.hpp"
#include "arclmi/runner/mission_runs.hpp"

namespace arclmi::scenario {
namespace {

namespace fs = std::filesystem;

nlohmann::json NumberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// The controller's model as summary.json states it: the keys of a vehicle file (without the
// name), numbers as numbers. Its rotor limits are the plant's (MakeController).
nlohmann::json ModelJson(const vehicle::QuadrotorParams& model) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& kv : config::VehicleYaml("model", model)) {
    const std::string key = kv.first.Scalar(), text = kv.second.Scalar();
    if (key == "name") continue;
    if (key == "drag_frame") {
      out[key] = text;
    } else if (key == "rotor_reaction_torque") {
      out[key] = text == "true";
    } else {
      out[key] = std::stod(text);
    }
  }
  return out;
}

std::string LateKey(double start_s) {
  std::ostringstream s;
  s << "mean_altitude_error_after_" << std::lround(start_s) << "s_m";
  return s.str();
}

void WriteWaypointsCsv(const fs::path& dir, const FlightResult& f) {
  std::ostringstream s;
  s << "index,n_m,e_m,h_m,hold_s,release_payload\n";
  if (const auto* plan = std::get_if<WaypointPlan>(&f.config.reference)) {
    for (std::size_t i = 0; i < plan->waypoints.size(); ++i) {
      const guidance::Waypoint& w = plan->waypoints[i];
      s << i << "," << w.north_m << "," << w.east_m << "," << w.altitude_m << "," << w.hold_s << ","
        << (w.action == guidance::WaypointAction::kReleasePayload ? 1 : 0) << "\n";
    }
  }
  report::WriteTextFile(dir / "waypoints.csv", s.str());
}

void WriteEventsCsv(const fs::path& dir, const FlightResult& f) {
  std::ostringstream s;
  s.precision(10);
  s << "t_s,event,waypoint,error_before_restart_m\n";
  for (const guidance::GuidanceEvent& e : f.events) {
    s << e.t_s << "," << guidance::GuidanceEventName(e.kind) << "," << e.waypoint << ",";
    if (std::isfinite(e.error_before_restart_m)) s << e.error_before_restart_m;
    s << "\n";
  }
  if (f.metrics.release_time_s) s << *f.metrics.release_time_s << ",payload-released,,\n";
  report::WriteTextFile(dir / "events.csv", s.str());
}

// Position at the release, for the red dashed line of Figure 3.9.
void WriteReleaseCsv(const fs::path& dir, const FlightResult& f) {
  std::ostringstream s;
  s << "n_m,e_m,h_m\n";
  if (f.metrics.release_time_s && f.log.rows() > 0) {
    const auto t = f.log.Column("t_s");
    const std::size_t in = f.log.ColumnIndex("n_m"), ie = f.log.ColumnIndex("e_m"),
                      ih = f.log.ColumnIndex("h_m");
    for (std::size_t r = 0; r < f.log.rows(); ++r) {
      if (t[r] >= *f.metrics.release_time_s) {
        const auto row = f.log.Row(r);
        s << row[in] << "," << row[ie] << "," << row[ih] << "\n";
        s << row[in] << "," << row[ie] << "," << 0.0 << "\n";
        break;
      }
    }
  }
  report::WriteTextFile(dir / "release.csv", s.str());
}

std::string Title(const FlightResult& f, const std::string& what) {
  return "set title '" + f.config.name + " (" + f.config.controller + "): " + what +
         "' noenhanced\n";
}

// The figures draw the log thinned to what their pixels can show, from data blocks in the script
// (gnuplot then neither re-parses log.csv for every curve nor draws hidden segments; drawing is
// what costs). A time series keeps, per pixel column of the figure's width, its lowest and highest
// sample, and its first and last (report::MinMaxDecimate on the uniform log): every extremum
// stays. A 3-D path keeps a sample once it is a pixel's worth of the plotted box from the last
// kept one, and its last sample.
void AppendNumber(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  out += buf;
}

void AppendBlock(std::ostringstream& gp, const std::string& name,
                 const std::vector<const std::vector<double>*>& columns,
                 const std::vector<std::size_t>& rows) {
  std::string s = "$" + name + " << EOD\n";
  for (std::size_t r : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) s += ',';  // the preamble's datafile separator
      AppendNumber(s, (*columns[c])[r]);
    }
    s += '\n';
  }
  gp << s << "EOD\n";
}

// $name holds (t, y): y thinned for a figure width_px wide.
void AppendSeriesBlock(std::ostringstream& gp, const std::string& name,
                       const report::TimeSeriesLog& log, const std::vector<double>& t,
                       const std::string& column, int width_px) {
  const std::vector<double> y = log.Column(column);
  AppendBlock(gp, name, {&t, &y},
              report::MinMaxDecimate(y, 2 * static_cast<std::size_t>(width_px)));
}

// $name holds (e, n, h) of the path, thinned to tol_m [m].
void AppendPathBlock(std::ostringstream& gp, const std::string& name, const std::vector<double>& e,
                     const std::vector<double>& n, const std::vector<double>& h, double tol_m) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < e.size(); ++r) {
    if (!rows.empty() && r + 1 < e.size()) {
      const std::size_t k = rows.back();
      const double d2 = (e[r] - e[k]) * (e[r] - e[k]) + (n[r] - n[k]) * (n[r] - n[k]) +
                        (h[r] - h[k]) * (h[r] - h[k]);
      if (d2 < tol_m * tol_m) continue;  // also false for a non-finite sample: kept as a gap
    }
    rows.push_back(r);
  }
  AppendBlock(gp, name, {&e, &n, &h}, rows);
}

constexpr int kWidthPx = 1000;  // GnuplotPngPreamble's default

// A time figure's curve: its data block (named after the column) appended to gp, and the plot
// clause that draws it.
std::string Curve(std::ostringstream& gp, const FlightResult& f, const std::vector<double>& t,
                  const std::string& column, const std::string& style) {
  AppendSeriesBlock(gp, column, f.log, t, column, kWidthPx);
  return "$" + column + " using 1:2 " + style;
}

// The finite extremes of v (the first sample where none is finite).
std::pair<double, double> FiniteRange(const std::vector<double>& v) {
  double lo = v.front(), hi = v.front();
  for (double x : v) {
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  }
  return std::make_pair(lo, hi);
}

// The 3-D path's box: equal scales on N and E, and a span of at least 6 m, so a straight leg
// looks straight.
struct PathBox {
  double span_m, n_mid_m, e_mid_m, h_top_m;
};

PathBox PathBoxOf(const std::vector<double>& n, const std::vector<double>& e,
                  const std::vector<double>& h) {
  const auto [n_lo, n_hi] = FiniteRange(n);
  const auto [e_lo, e_hi] = FiniteRange(e);
  const double h_hi = FiniteRange(h).second;
  return {std::max({n_hi - n_lo, e_hi - e_lo, 6.0}) + 2.0, 0.5 * (n_lo + n_hi),
          0.5 * (e_lo + e_hi), std::ceil(h_hi + 1.0)};
}

// Buildings: the walls' outlines at the ground, at flight height and at the top of the plot.
void AppendBuildingOutlines(std::ostringstream& gp, const FlightResult& f, const PathBox& box) {
  const double span = box.span_m, n_mid = box.n_mid_m, e_mid = box.e_mid_m;
  int obj = 1;
  for (const Building& b : f.config.buildings) {
    const double top = std::min(b.height_m, box.h_top_m);
    const double x0 = std::max(b.east_min_m, e_mid - span / 2),
                 x1 = std::min(b.east_max_m, e_mid + span / 2);
    const double y0 = std::max(b.north_min_m, n_mid - span / 2),
                 y1 = std::min(b.north_max_m, n_mid + span / 2);
    for (double z : {0.0, top}) {
      gp << "set arrow " << obj++ << " from " << x0 << "," << y1 << "," << z << " to " << x1 << ","
         << y1 << "," << z << " nohead lc rgb '#8c564b' lw 2\n";
      gp << "set arrow " << obj++ << " from " << x0 << "," << y0 << "," << z << " to " << x0 << ","
         << y1 << "," << z << " nohead lc rgb '#8c564b' lw 2\n";
    }
    gp << "set arrow " << obj++ << " from " << x0 << "," << y1 << ",0 to " << x0 << "," << y1 << ","
       << top << " nohead lc rgb '#8c564b' lw 2\n";
    gp << "set label " << obj++ << " 'building corner' at " << x0 + 0.3 << "," << y1 - 0.3 << ","
       << top << " tc rgb '#8c564b'\n";
  }
}

// Figure 3.9 / 3.18: three-dimensional path with waypoints, release line and start.
std::string PathFigure(const FlightResult& f) {
  std::ostringstream gp;
  const auto n = f.log.Column("n_m"), e = f.log.Column("e_m"), h = f.log.Column("h_m");
  const PathBox box = PathBoxOf(n, e, h);
  const double span = box.span_m;
  const int path_width_px = 1000;
  gp << report::GnuplotPngPreamble("path_3d.png", path_width_px, 800) << Title(f, "3-D trajectory")
     << "set xlabel 'East [m]'\nset ylabel 'North [m]'\nset zlabel 'h [m]' rotate parallel\n"
     << "set view 55, 135\nset ticslevel 0\nset key outside right top\nset view equal xy\n"
     << "set xrange [" << box.e_mid_m - span / 2 << ":" << box.e_mid_m + span / 2 << "]\n"
     << "set yrange [" << box.n_mid_m - span / 2 << ":" << box.n_mid_m + span / 2 << "]\n"
     << "set zrange [0:" << box.h_top_m << "]\n";
  AppendBuildingOutlines(gp, f, box);
  const double tol_m = span / path_width_px;
  AppendPathBlock(gp, "flown", e, n, h, tol_m);
  AppendPathBlock(gp, "desired", f.log.Column("e_d_m"), f.log.Column("n_d_m"),
                  f.log.Column("h_d_m"), tol_m);
  gp << "splot $flown using 1:2:3 with lines lw 2 lc rgb '#1f4e9c' title 'flown', "
     << "$desired using 1:2:3 with lines dt 2 lc rgb 'black' title 'desired', "
     << "$flown using 1:2:(0) with lines lc rgb '#bbbbbb' title 'ground track'";
  if (std::holds_alternative<WaypointPlan>(f.config.reference)) {
    gp << ", 'waypoints.csv' using 'e_m':'n_m':'h_m' with impulses dt 3 lc rgb '#2ca02c' notitle"
       << ", 'waypoints.csv' using 'e_m':'n_m':'h_m' with points pt 7 ps 2.5 lc rgb '#2ca02c' "
          "title 'waypoints'";
  }
  if (f.metrics.release_time_s) {
    gp << ", 'release.csv' using 'e_m':'n_m':'h_m' with lines dt 2 lw 2 lc rgb 'red' "
          "title 'package drop'";
  }
  gp << ", $flown every ::0::0 using 1:2:3 with points pt 3 ps 3 lc rgb 'black' title 'start'\n";
  return gp.str();
}

// Figure 3.10: altitude and reference.
std::string AltitudeFigure(const FlightResult& f, const std::vector<double>& t) {
  std::ostringstream gp;
  gp << report::GnuplotPngPreamble("altitude.png") << Title(f, "altitude")
     << "set xlabel 't [s]'\nset ylabel 'h [m]'\n";
  const std::string h_curve = Curve(gp, f, t, "h_m", "with lines lw 2 lc rgb '#1f4e9c' title 'h'");
  const std::string h_d_curve =
      Curve(gp, f, t, "h_d_m", "with lines dt 2 lc rgb 'black' title 'h_d'");
  gp << "plot " << h_curve << ", " << h_d_curve << "\n";
  return gp.str();
}

// Figure 3.11 / 3.19: error norm and altitude error, with the thesis's claim.
std::string ErrorsFigure(const FlightResult& f, const std::vector<double>& t) {
  std::ostringstream gp;
  const double top =
      1.25 * std::max(f.config.claimed_max_position_error_m, f.metrics.max_position_error_m);
  gp << report::GnuplotPngPreamble("errors.png") << Title(f, "tracking errors")
     << "set xlabel 't [s]'\nset ylabel 'error [m]'\nset yrange [0:" << top << "]\n";
  const std::string e_curve = Curve(gp, f, t, "position_error_m",
                                    "with lines lw 2 lc rgb '#1f4e9c' title '||{/Symbol x}_e||'");
  const std::string h_curve =
      Curve(gp, f, t, "altitude_error_m", "with lines lc rgb '#d62728' title '|h_e|'");
  gp << "plot " << e_curve << ", " << h_curve;
  if (f.config.claimed_max_position_error_m > 0) {
    gp << ", " << f.config.claimed_max_position_error_m
       << " with lines dt 3 lc rgb 'black' title 'thesis bound'";
  }
  gp << "\n";
  return gp.str();
}

// Figure 3.12 / 3.20: roll, pitch, yaw (the truth) and their commands; with sensors also the
// navigation filter's estimate the controller flew on.
std::string AnglesFigure(const FlightResult& f, const std::vector<double>& t) {
  std::ostringstream gp;
  const auto& columns = f.log.columns();
  const bool estimated = std::find(columns.begin(), columns.end(), "phi_est_rad") != columns.end();
  gp << report::GnuplotPngPreamble("angles.png", 1000, 900) << "set multiplot layout 3,1 title '"
     << f.config.name
     << ": attitude (solid), command (dashed)"
     << (estimated ? ", estimate (orange)" : "")
     << "' noenhanced\nset key inside right top\nd = 180/pi\n";
  const char* names[3][4] = {{"phi_rad", "phi_cmd_rad", "phi_est_rad", "{/Symbol f} [deg]"},
                             {"theta_rad", "theta_cmd_rad", "theta_est_rad", "{/Symbol q} [deg]"},
                             {"psi_rad", "psi_cmd_rad", "psi_est_rad", "{/Symbol y} [deg]"}};
  for (int a = 0; a < 3; ++a) {
    const char* const* col = names[a];
    AppendSeriesBlock(gp, col[0], f.log, t, col[0], kWidthPx);
    AppendSeriesBlock(gp, col[1], f.log, t, col[1], kWidthPx);
    if (estimated) AppendSeriesBlock(gp, col[2], f.log, t, col[2], kWidthPx);
    gp << "set ylabel '" << col[3] << "'\n"
       << (a == 2 ? "set xlabel 't [s]'\n" : "unset xlabel\n") << "plot $" << col[0]
       << " using 1:($2*d) with lines lw 2 lc rgb '#1f4e9c' title 'flown', $" << col[1]
       << " using 1:($2*d) with lines dt 2 lc rgb 'black' title 'command'";
    if (estimated)
      gp << ", $" << col[2] << " using 1:($2*d) with lines lc rgb '#ff7f0e' title 'estimate'";
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

// Figure 3.13 / 3.21: the air velocity in N.
std::string WindFigure(const FlightResult& f, const std::vector<double>& t) {
  std::ostringstream gp;
  gp << report::GnuplotPngPreamble("wind.png") << Title(f, "air velocity in N")
     << "set xlabel 't [s]'\nset ylabel 'wind [m/s]'\n";
  const std::string n_curve = Curve(gp, f, t, "wind_n_mps", "with lines title 'north'");
  const std::string e_curve = Curve(gp, f, t, "wind_e_mps", "with lines title 'east'");
  const std::string d_curve = Curve(gp, f, t, "wind_d_mps", "with lines title 'down'");
  gp << "plot " << n_curve << ", " << e_curve << ", " << d_curve << "\n";
  return gp.str();
}

// Figure 3.14 / 3.22: rotor speeds normalised by the limit.
std::string RotorsFigure(const FlightResult& f, const std::vector<double>& t) {
  std::ostringstream gp;
  gp << report::GnuplotPngPreamble("rotors.png") << Title(f, "rotor speeds / limit")
     << "set xlabel 't [s]'\nset ylabel '{/Symbol W}_i / {/Symbol W}_{max}'\nset yrange [0:1.05]\n";
  std::string rotors;
  for (int i = 1; i <= 4; ++i) {
    const std::string rotor = std::to_string(i);
    const std::string style = "with lines title 'rotor " + rotor + "'";
    rotors += ", " + Curve(gp, f, t, "omega" + rotor + "_ratio", style);
  }
  gp << "plot 1 with lines dt 3 lc rgb 'black' title 'limit'" << rotors << "\n";
  return gp.str();
}

// Figure 3.15 / 3.23: mass estimate and true total mass.
std::string MassFigure(const FlightResult& f, const std::vector<double>& t) {
  std::ostringstream gp;
  gp << report::GnuplotPngPreamble("mass.png") << Title(f, "total mass")
     << "set xlabel 't [s]'\nset ylabel 'mass [kg]'\n";
  const std::string estimate =
      Curve(gp, f, t, "mass_estimate_kg", "with lines lw 2 lc rgb '#1f4e9c' title 'estimate'");
  const std::string truth =
      Curve(gp, f, t, "mass_true_kg", "with lines dt 2 lw 2 lc rgb '#d62728' title 'true'");
  gp << "plot " << estimate << ", " << truth << "\n";
  return gp.str();
}

}  // namespace

std::vector<std::string> FlightFigureScripts(const FlightResult& f) {
  const std::vector<double> t = f.log.Column("t_s");
  return {PathFigure(f),      AltitudeFigure(f, t), ErrorsFigure(f, t), AnglesFigure(f, t),
          WindFigure(f, t),   RotorsFigure(f, t),   MassFigure(f, t)};
}

namespace {

// Writes a metric into the summary as a finite number or null, and a null's reason into
// "null_metrics": a non-finite value is never summarised as a number.
class MetricWriter {
 public:
  MetricWriter(const FlightMetrics& m, nlohmann::json& j) : m_(m), j_(j), status_(RunStatus(m)) {
    std::ostringstream ended;
    ended << "the flight ended (" << status_ << ") at t = " << m.stop_time_s << " s";
    ended_ = ended.str();
  }

  // window_start_s: the start of the metric's time window, if it has one [s].
  void operator()(const std::string& key, double v, std::optional<double> window_start_s = {}) {
    j_[key] = NumberOrNull(v);
    if (!std::isfinite(v)) null_metrics_[key] = WhyNull(key, v, window_start_s);
  }

  [[nodiscard]] const nlohmann::json& null_metrics() const { return null_metrics_; }

 private:
  std::string WhyNull(const std::string& key, double v, std::optional<double> window_start_s) {
    if (!Flown(m_.status)) return "nothing flown (" + status_ + "): " + m_.reason;
    if (window_start_s && m_.stop_time_s < *window_start_s) {
      std::ostringstream why;
      why << ended_ << ", before this metric's window (from " << *window_start_s << " s)";
      return why.str();
    }
    if (!m_.non_finite_error_reason.empty() &&
        (key.find("_error_") != std::string::npos ||
         key.find("path_deviation") != std::string::npos ||
         key.rfind("mean_altitude_error", 0) == 0)) {
      return m_.non_finite_error_reason;
    }
    return std::isnan(v) ? "not a number (no value)" : "infinite";
  }

  const FlightMetrics& m_;
  nlohmann::json& j_;
  nlohmann::json null_metrics_ = nlohmann::json::object();
  std::string status_;
  std::string ended_;
};

// The tracking errors, the path metrics and the rotors' and tilt's extremes.
void AddTrackingMetrics(const FlightMetrics& m, nlohmann::json& j, MetricWriter& metric) {
  metric("max_position_error_m", m.max_position_error_m);
  metric("rms_position_error_m", m.rms_position_error_m);
  metric("max_altitude_error_m", m.max_altitude_error_m);
  metric("max_pre_restart_error_m", m.max_pre_restart_error_m);
  metric("max_path_deviation_m", m.max_path_deviation_m);
  metric("rms_path_deviation_m", m.rms_path_deviation_m);
  j["completion_time_s"] = NumberOrNull(m.completion_time_s);  // null: not completed
  metric("max_rotor_speed_ratio", m.max_rotor_speed_ratio);
  metric("rotor_saturation_fraction", m.rotor_saturation_fraction);
  metric("max_roll_pitch_torque_shortfall_nm", m.max_roll_pitch_torque_shortfall_nm);
  metric("max_tilt_deg", m.max_tilt_deg);
}

// The clearance, and for the report's 3-D scene each box as [N, E, h] corners.
void AddBuildings(const FlightResult& f, nlohmann::json& j, MetricWriter& metric) {
  if (f.config.buildings.empty()) return;
  metric("min_building_clearance_m", f.metrics.min_building_clearance_m);
  auto box = [](const Building& b) {
    return nlohmann::json{{"min_m", {b.north_min_m, b.east_min_m, 0.0}},
                          {"max_m", {b.north_max_m, b.east_max_m, b.height_m}}};
  };
  if (f.config.buildings.size() == 1) {
    j["building"] = box(f.config.buildings.front());
  } else {
    for (const Building& b : f.config.buildings) j["buildings"].push_back(box(b));
  }
}

// The payload, the mass estimate against the truth, the release and the estimate's errors.
void AddMass(const FlightResult& f, nlohmann::json& j, MetricWriter& metric) {
  const FlightMetrics& m = f.metrics;
  if (f.config.payload) j["payload_mass_kg"] = f.config.payload->mass_kg;
  metric("mass_estimate_final_kg", m.mass_estimate_final_kg);
  metric("true_mass_final_kg", m.true_mass_final_kg);
  j["release_time_s"] =
      m.release_time_s ? nlohmann::json(*m.release_time_s) : nlohmann::json(nullptr);
  j["mass_estimate_error_before_release"] = NumberOrNull(m.mass_error_before_release);
  if (m.release_time_s) {
    metric("mass_estimate_error_5s_after_release", m.mass_error_5s_after_release,
           *m.release_time_s + 5.0);
  } else {
    j["mass_estimate_error_5s_after_release"] = nullptr;  // no release: no window
  }
}

// One outcome: completed | unfinished | crashed (+ time_s) | infeasible (+ channel for a
// design) | aborted (+ time_s); `completed` is true exactly for "completed"; `stop` is the
// flight's own finer reason (ok, ground-contact, attitude-limit, hover-beyond-rotor-limit, ...).
void AddOutcome(const FlightMetrics& m, nlohmann::json& j) {
  j["completed"] = m.completed;
  j["status"] = RunStatus(m);
  j["stop"] = ToString(m.status);
  j["reason"] = m.reason;
  if (m.status == FlightStatus::kNonFiniteState || m.status == FlightStatus::kGroundContact ||
      m.status == FlightStatus::kAttitudeLimit || m.status == FlightStatus::kAborted) {
    j["time_s"] = m.stop_time_s;
  }
  if (m.status == FlightStatus::kDesignFailed) j["channel"] = m.failed_channel;
  j["start_hover_rotor_speed_ratio"] = NumberOrNull(m.start_hover_rotor_speed_ratio);
  if (!m.completed && Flown(m.status) && m.waypoints_total > 0) {
    j["active_waypoint"] = m.active_waypoint;
    j["closest_to_active_waypoint_m"] = NumberOrNull(m.closest_to_active_waypoint_m);
  }
  // When the controller was first held at its tilt authority (null: never, or a controller
  // that does not say) and the horizontal wind at the vehicle then.
  j["beyond_tilt_authority_t_s"] = NumberOrNull(m.beyond_tilt_authority_t_s);
  j["beyond_tilt_authority_wind_mps"] = NumberOrNull(m.beyond_tilt_authority_wind_mps);
  j["waypoints_reached"] = m.waypoints_reached;
  j["waypoints_total"] = m.waypoints_total;
}

// The run's times and rates, the thesis's claim, and the window metrics of the mission.
void AddRunAndWindows(const FlightResult& f, nlohmann::json& j, MetricWriter& metric) {
  const FlightMetrics& m = f.metrics;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = m.wall_time_s;
  j["cpu_time_s"] = m.cpu_time_s;
  j["plant_dt_s"] = f.config.plant_dt_s;
  j["controller_rate_hz"] = f.config.controller_rate_hz;
  j["rotor_speed_limit_radps"] = f.config.plant.omega_max_radps;
  if (f.config.claimed_max_position_error_m > 0)
    j["thesis_max_position_error_m"] = f.config.claimed_max_position_error_m;
  if (f.config.gust_window_s) {
    metric("max_altitude_error_gust_m", m.max_altitude_error_gust_m,
           f.config.gust_window_s->first);
    j["gust_window_s"] = {f.config.gust_window_s->first, f.config.gust_window_s->second};
  }
  if (f.config.late_window_start_s) {
    metric(LateKey(*f.config.late_window_start_s), m.mean_altitude_error_after_m,
           *f.config.late_window_start_s);
  }
}

// What the flight measured with; with sensors, the estimate's errors against the truth (the
// tracking errors are the truth's, whatever the controller was told).
void AddSensors(const FlightResult& f, nlohmann::json& j) {
  const FlightMetrics& m = f.metrics;
  j["sensors"] = f.config.navigation.sensors.profile;
  const auto& e = m.estimation_errors;
  if (!e) return;
  j["sensors_seed"] = f.config.navigation.sensors.seed;
  j["max_position_estimate_error_m"] = e->max_position_error_m;
  j["rms_position_estimate_error_m"] = e->rms_position_error_m;
  j["max_velocity_estimate_error_mps"] = e->max_velocity_error_mps;
  j["rms_velocity_estimate_error_mps"] = e->rms_velocity_error_mps;
  j["max_attitude_estimate_error_deg"] = e->max_attitude_error_deg;
  j["rms_attitude_estimate_error_deg"] = e->rms_attitude_error_deg;
  j["gps_rejected"] = m.gps_rejected;
  j["baro_rejected"] = m.baro_rejected;
  j["mag_rejected"] = m.mag_rejected;
}

}  // namespace

nlohmann::json SummaryJson(const FlightResult& f) {
  nlohmann::json j;
  MetricWriter metric(f.metrics, j);
  j["mission"] = f.config.name;
  j["controller"] = f.config.controller;
  // What the controller was designed for (controller.model; by default the flown vehicle
  // without the payload), with the plant's rotor limits as the controller is given them.
  j["controller_model"] = ModelJson(ControllerModel(f.config));
  AddTrackingMetrics(f.metrics, j, metric);
  AddBuildings(f, j, metric);
  AddMass(f, j, metric);
  AddOutcome(f.metrics, j);
  AddRunAndWindows(f, j, metric);
  AddSensors(f, j);
  // The controller's design summary (e.g. the ARC-LMI's gains and certified radii).
  nlohmann::json design = f.design.details;
  design["ok"] = f.design.ok;
  if (!f.design.ok) design["reason"] = f.design.reason;
  j["design"] = design;
  if (!metric.null_metrics().empty()) j["null_metrics"] = metric.null_metrics();
  // What the controller checked over the flight (the ARC-LMI: each channel against (2.40)).
  if (!f.checks.empty()) j["flight_checks"] = f.checks;
  return j;
}

void WriteFlightOutputs(const fs::path& dir, const FlightResult& f, bool plots,
                        const nlohmann::json* summary) {
  f.log.WriteCsv(dir / "log.csv");
  WriteWaypointsCsv(dir, f);
  WriteEventsCsv(dir, f);
  WriteReleaseCsv(dir, f);
  if (summary != nullptr) report::WriteJsonFile(dir / "summary.json", *summary);
  if (plots && f.log.rows() > 1) report::RunGnuplot(FlightFigureScripts(f), dir);
}

namespace {

// The controllers' names and the column keys made of them ('-' is '_' in a column name).
struct OverlayNames {
  std::vector<std::string> names, keys;
};

OverlayNames OverlayNamesOf(std::span<const FlightResult> flights) {
  OverlayNames o;
  for (const FlightResult& f : flights) {
    o.names.push_back(f.config.controller);
    std::string key = o.names.back();
    for (char& ch : key)
      if (ch == '-') ch = '_';
    o.keys.push_back(key);
  }
  return o;
}

// The flights' altitude, errors and mass estimates side by side on the time grid of the longest
// flight (all share it; a crashed one stops early: NaN after its end).
report::TimeSeriesLog ComparisonLog(std::span<const FlightResult> flights,
                                    const OverlayNames& o) {
  std::vector<std::string> cols{"t_s", "h_d_m"};
  for (const std::string& key : o.keys) {
    cols.push_back("h_" + key + "_m");
    cols.push_back("altitude_error_" + key + "_m");
    cols.push_back("position_error_" + key + "_m");
    cols.push_back("mass_estimate_" + key + "_kg");
  }
  cols.push_back("mass_true_kg");
  report::TimeSeriesLog log(cols);
  const FlightResult& longest = *std::max_element(
      flights.begin(), flights.end(),
      [](const FlightResult& a, const FlightResult& b) { return a.log.rows() < b.log.rows(); });
  const std::size_t rows = longest.log.rows();
  const auto t = longest.log.Column("t_s");
  const auto hd = longest.log.Column("h_d_m");
  const auto mt = longest.log.Column("mass_true_kg");
  std::vector<std::vector<double>> h, he, pe, mh;
  for (const FlightResult& f : flights) {
    h.push_back(f.log.Column("h_m"));
    he.push_back(f.log.Column("altitude_error_m"));
    pe.push_back(f.log.Column("position_error_m"));
    mh.push_back(f.log.Column("mass_estimate_kg"));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> row(cols.size());
  for (std::size_t r = 0; r < rows; ++r) {
    std::size_t c = 0;
    row[c++] = t[r];
    row[c++] = hd[r];
    for (std::size_t k = 0; k < flights.size(); ++k) {
      const bool have = r < h[k].size();
      row[c++] = have ? h[k][r] : nan;
      row[c++] = have ? he[k][r] : nan;
      row[c++] = have ? pe[k][r] : nan;
      row[c++] = have ? mh[k][r] : nan;
    }
    row[c++] = mt[r];
    log.Append(row);
  }
  return log;
}

// Context drawn on every overlay: the gust window shaded, the release as a red dashed line
// (of the first flight that released; by a clock they coincide), the mission's name.
struct OverlayContext {
  std::string context;  // gnuplot commands
  std::string note;     // " (gust shaded, release dashed)", or empty
  std::string title;
  std::string csv = "'log.csv'";
};

OverlayContext OverlayContextOf(std::span<const FlightResult> flights) {
  const FlightConfig& base = flights.front().config;
  std::ostringstream context;
  if (base.gust_window_s) {
    context << "set object 1 rect from " << base.gust_window_s->first << ", graph 0 to "
            << base.gust_window_s->second << ", graph 1 fc rgb '#eeeeee' behind\n";
  }
  for (const FlightResult& f : flights) {
    if (!f.metrics.release_time_s) continue;
    context << "set arrow 1 from " << *f.metrics.release_time_s << ", graph 0 to "
            << *f.metrics.release_time_s << ", graph 1 nohead dt 2 lc rgb 'red'\n";
    break;
  }
  std::string marks;
  if (base.gust_window_s) marks += "gust shaded";
  if (context.str().find("arrow") != std::string::npos)
    marks += std::string(marks.empty() ? "" : ", ") + "release dashed";
  OverlayContext c;
  c.context = context.str();
  c.note = marks.empty() ? "" : " (" + marks + ")";
  c.title = base.name.empty() ? "comparison" : base.name;
  return c;
}

// Altitude tracking (the thesis's Figure 3.16 for the controller comparison).
std::string AltitudeOverlay(const OverlayContext& c, const OverlayNames& o) {
  std::ostringstream gp;
  gp << report::GnuplotPngPreamble("comparison_altitude.png") << "set title '" << c.title
     << ": altitude" << c.note << "' noenhanced\nset xlabel 't [s]'\nset ylabel 'h [m]'\n"
     << c.context << "plot " << c.csv
     << " using 't_s':'h_d_m' with lines dt 2 lw 2 lc rgb 'black' title 'h_d'";
  for (std::size_t i = 0; i < o.keys.size(); ++i) {
    gp << ", " << c.csv << " using 't_s':'h_" << o.keys[i] << "_m' with lines title '"
       << o.names[i] << "' noenhanced";
  }
  gp << "\n";
  return gp.str();
}

// An error overlaid, linear above and logarithmic below (Figure 3.17 for |h_e|).
std::string ErrorOverlay(const OverlayContext& c, const OverlayNames& o, const std::string& png,
                         const std::string& column, const std::string& symbol, double bound_m) {
  std::ostringstream gp;
  gp << report::GnuplotPngPreamble(png, 1000, 900) << "max(a,b) = (a > b ? a : b)\n"
     << "set multiplot layout 2,1 title '" << c.title << ": " << symbol << c.note
     << "' noenhanced\n"
     << c.context << "set ylabel '" << symbol << " [m]' noenhanced\nunset xlabel\n";
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      gp << "set logscale y\nset ylabel '" << symbol
         << " [m] (log)' noenhanced\nset xlabel 't [s]'\n";
    }
    gp << "plot ";
    for (std::size_t i = 0; i < o.keys.size(); ++i) {
      gp << (i ? ", " : "") << c.csv << " using 't_s':(max(column('" << column << o.keys[i]
         << "_m'),1e-7)) with lines title '" << o.names[i] << "' noenhanced";
    }
    if (bound_m > 0.0) {
      gp << ", " << bound_m << " with lines dt 2 lw 2 lc rgb 'red' title 'thesis bound "
         << bound_m << " m'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

// Mass estimates.
std::string MassOverlay(const OverlayContext& c, const OverlayNames& o) {
  std::ostringstream gp;
  gp << report::GnuplotPngPreamble("comparison_mass.png") << "set title '" << c.title
     << ": total mass estimate' noenhanced\nset xlabel 't [s]'\nset ylabel 'mass [kg]'\n"
     << c.context << "plot " << c.csv
     << " using 't_s':'mass_true_kg' with lines dt 2 lw 2 lc rgb 'black' title 'true'";
  for (std::size_t i = 0; i < o.keys.size(); ++i) {
    gp << ", " << c.csv << " using 't_s':'mass_estimate_" << o.keys[i]
       << "_kg' with lines title '" << o.names[i] << "' noenhanced";
  }
  gp << "\n";
  return gp.str();
}

// The horizontal paths of a waypoint mission, from each controller's own log.csv (written by
// the runner into <controller>/ beside this directory's log) and the buildings.
std::string PathOverlay(const fs::path& dir, const FlightConfig& base, const OverlayContext& c,
                        const OverlayNames& o) {
  std::ostringstream gp;
  gp << report::GnuplotPngPreamble("comparison_path.png", 900, 800) << "set title '" << c.title
     << ": horizontal path' noenhanced\nset xlabel 'E [m]'\nset ylabel 'N [m]'\n"
     << "set size ratio -1\nset key outside right\n";
  // gnuplot's autoscale ignores objects: frame the waypoints and the buildings, 1 m margin.
  const auto& wps = std::get<WaypointPlan>(base.reference).waypoints;
  double n_lo = base.initial_p_N_m.x(), n_hi = n_lo, e_lo = base.initial_p_N_m.y(), e_hi = e_lo;
  auto extend = [&](double n, double e) {
    n_lo = std::min(n_lo, n), n_hi = std::max(n_hi, n);
    e_lo = std::min(e_lo, e), e_hi = std::max(e_hi, e);
  };
  for (const guidance::Waypoint& w : wps) extend(w.north_m, w.east_m);
  for (const Building& b : base.buildings) {
    extend(b.north_min_m, b.east_min_m);
    extend(b.north_max_m, b.east_max_m);
  }
  gp << "set xrange [" << e_lo - 1.0 << ":" << e_hi + 1.0 << "]\nset yrange [" << n_lo - 1.0
     << ":" << n_hi + 1.0 << "]\n";
  int object = 10;
  for (const Building& b : base.buildings) {
    gp << "set object " << object++ << " rect from " << b.east_min_m << ", " << b.north_min_m
       << " to " << b.east_max_m << ", " << b.north_max_m
       << " fc rgb '#cccccc' fs solid 0.5 border lc rgb '#888888' behind\n";
  }
  gp << "plot 'waypoints.csv' using 'e_m':'n_m' with points pt 7 ps 1.5 lc rgb 'black' "
        "title 'waypoints'";
  for (const std::string& name : o.names) {
    if (!fs::exists(dir / name / "log.csv")) continue;
    gp << ", '" << name << "/log.csv' using 'e_m':'n_m' with lines title '" << name
       << "' noenhanced";
  }
  gp << "\n";
  return gp.str();
}

}  // namespace

report::TimeSeriesLog WriteComparisonOutputs(const fs::path& dir,
                                             std::span<const FlightResult> flights, bool plots) {
  if (flights.empty()) return report::TimeSeriesLog({"t_s"});
  const OverlayNames o = OverlayNamesOf(flights);
  report::TimeSeriesLog log = ComparisonLog(flights, o);
  log.WriteCsv(dir / "log.csv");
  if (!plots || log.rows() < 2) return log;

  const FlightConfig& base = flights.front().config;
  const OverlayContext c = OverlayContextOf(flights);
  std::vector<std::string> scripts;  // drawn by one gnuplot process at the end
  scripts.push_back(AltitudeOverlay(c, o));
  scripts.push_back(ErrorOverlay(c, o, "comparison_altitude_error.png", "altitude_error_",
                                 "|h_e| = |h - h_d|", 0.0));
  scripts.push_back(ErrorOverlay(c, o, "comparison_position_error.png", "position_error_",
                                 "||xi_d - xi||", base.claimed_max_position_error_m));
  scripts.push_back(MassOverlay(c, o));
  if (std::holds_alternative<WaypointPlan>(base.reference)) {
    scripts.push_back(PathOverlay(dir, base, c, o));
    WriteWaypointsCsv(dir, flights.front());
  }
  report::RunGnuplot(scripts, dir);
  return log;
}

}  // namespace arclmi::scenario
