#pragma once
/// @file
/// The run report: one self-contained `report.html` per run directory (Plotly inlined, so it opens
/// offline), built from the run's `log.csv` and `summary.json`.
///
/// Plots are chosen from the column names. A name is `<base>_<unit>` when its last `_` token is a
/// known unit (s, m, mps, mps2, rad, radps, radps2, deg, degps, Nm, newton, kg, rpm, Hz, pct) or
/// it ends in `_per_<s|s2|rad|m|kg>` (shown as 1/s, 1/s², ...); otherwise the column is
/// dimensionless and its axis says `[-]`. The base is split into lower-case tokens at `_`.
/// Columns are claimed by the first section whose pattern matches, in this order:
///
/// - time axis: `t_s`, `time_s` (else the first column with unit s, else the row number).
/// - flight path (3-D) and position: unit m; after dropping `p`/`pos`/`position` and a desired
///   marker (`d`, `des`, `desired`, `ref`, `cmd`, `sp`, `setpoint`, `target`), exactly one axis
///   token: `n`/`north`/`x`, `e`/`east`/`y`, `h`/`alt`/`altitude`/`height`, `d`/`down`/`z`
///   (plotted as h = -d). The 3-D path needs N, E and h (or d). A qualified altitude (first token
///   `h`/`alt`/`altitude`/`height`, unit m, e.g. `h_arc_lmi_m`) joins the h panel.
/// - errors and bounds: a token `err`, `error`, `norm`, `tilde`, `bound`; first token `z<k>` or
///   `e<k>`, or `e` followed by more tokens; `zPz`/`lyapunov` get their own panel. `bound`
///   columns are drawn as red dashed limits.
/// - velocity: first token `v`, `vel`, `velocity`, or a token `dot` with unit mps.
/// - attitude: unit rad or deg and a token `phi`, `theta`, `psi`, `roll`, `pitch`, `yaw`,
///   `heading`; one panel per angle, commanded if it also has a desired marker.
/// - angular rates: first token `w`, a token `rate`, or an angle token with unit radps/degps.
/// - rotor speeds: a token `omega`, `rotor`, `motor` (or `omega<k>`, `rotor<k>`, `motor<k>`);
///   with a token `ratio` on the ratio panel (limit 1); `max`/`limit` columns are limits.
/// - wind: a token `wind`, `gust`, `turb`, `turbulence`.
/// - mass: a token `mass` (an estimate if it has `hat`, `est`, `estimate`; the true mass dashed).
/// - parameter estimates: a token `hat`, `est`, `estimate`, `estimated` (one panel each).
/// - control: first token `u`, `tau`, `torque`, `thrust`, `force`, `f`, `rho`.
/// - disturbance: first token `d`, `dist`, `disturbance`, `delta` (unit not m).
/// - states: first token `x<k>`, `x`, `q<k>`, `q`, `xdot`.
/// - other columns: everything else, one panel per unit, so a new mission still gets a report.
///
/// Within a section, traces are grouped into panels by unit (attitude: by angle; position: by
/// axis). Desired, commanded and reference traces are dashed; limits and bounds are red dashes.
/// From summary.json (and, in the run directory, `mission.json`, `events.json`, and the mission
/// runner's `waypoints.csv` and `events.csv`) the report takes the waypoints, the payload release
/// (`payload_release`/`release` objects, `release_time_s`, or events whose type mentions
/// release or drop), the `building` (`{"min_m": [N, E, h], "max_m": [N, E, h]}` or
/// `{"center_m": [N, E, h0], "size_m": [dN, dE, height]}`), `status` (+ `reason`), the rotor
/// limit (`rotor_speed_limit_radps`, `omega_max_radps`), the thesis's error bound
/// (`thesis_max_position_error_m`), and shows every key in a table. Sub-directories holding a
/// log.csv (one per controller in a comparison) are linked as `<name>/report.html`. A
/// `comparison.json` (`arclmi compare`, scenario/comparison.hpp) becomes a comparison table whose
/// rows link to the flights' reports. A directory without log.csv but with such sub-directories
/// gets an index page (summary, comparison, links).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "arclmi/report/time_series_log.hpp"

namespace arclmi::report {

/// A run directory's files are missing or unreadable, or the report cannot be written (exit 4).
class ReportIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// log.csv or summary.json is malformed (exit 3).
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HtmlReportOptions {
  /// Most samples drawn per trace; longer columns are decimated keeping each bucket's min and max.
  std::size_t max_points_per_trace = 5000;
  /// Page heading; empty: taken from summary.json (`mission`, `scenario`, `name`) or the directory.
  std::string title;
  /// A log.csv with a header and no rows is an error (ReportInputError). A run writing its own
  /// report sets false: a flight whose design failed logs nothing, and its report shows why.
  bool empty_log_is_error = true;
  /// The run's log already in memory, as its run_dir/log.csv holds it (the run that just wrote
  /// it: the CSV's numbers read back to the same doubles): used instead of reading the file back.
  /// Null: log.csv is read.
  const TimeSeriesLog* log = nullptr;
};

/// The page stores a trace's samples as float32 (Plotly typed arrays, base64) when every finite
/// one is then within this fraction of the trace's range (max - min; max |v| for a constant trace)
/// of its logged value, else as float64. 1e-6 of the range is a thousandth of a pixel of a panel
/// 1000 pixels high; a float32 is also within 2^-24 (6e-8) of the value itself, closer than the 7
/// significant digits of the page's earlier JSON numbers.
inline constexpr double kF4RangeTolerance = 1e-6;

/// Largest summary.json, comparison.json, mission.json or events.json the report reads [bytes].
inline constexpr std::uintmax_t kMaxReportJsonBytes = std::uintmax_t{64} << 20;

/// Indices (ascending, unique) of the samples of `y` to draw so that at most `max_points` remain:
/// the first and last samples and, in each of (max_points - 2) / 2 equal buckets between them, the
/// smallest and largest finite value. Returns every index when y has at most max_points samples.
/// Throws std::invalid_argument if max_points < 4.
[[nodiscard]] std::vector<std::size_t> MinMaxDecimate(std::span<const double> y,
                                                      std::size_t max_points);

/// The report page as text (pure: no file access). `scene` is summary.json merged with any
/// mission/event file (an object; null if there is none).
[[nodiscard]] std::string RenderHtmlReport(const TimeSeriesLog& log, const nlohmann::json& summary,
                                           const nlohmann::json& scene,
                                           const HtmlReportOptions& options = {});

/// Reads `run_dir/log.csv` and, when present, `run_dir/summary.json` (+ comparison.json,
/// mission.json, events.json), and writes `run_dir/report.html` (via a temporary file and a
/// rename; added to the directory's manifest if it has one). Returns its path. Throws
/// ReportIoError (neither log.csv nor a sub-directory with one, unreadable, cannot write) or
/// ReportInputError (malformed file, a log beyond LogLimits, an empty log, a summary.json that is
/// not an object), both naming the path.
std::filesystem::path WriteHtmlReport(const std::filesystem::path& run_dir,
                                      const HtmlReportOptions& options = {});

}  // namespace arclmi::report
