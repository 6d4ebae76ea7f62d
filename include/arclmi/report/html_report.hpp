#pragma once
/// @file
/// The run report: one self-contained `report.html` per run directory (Plotly inlined, so it opens
/// offline), built from the run's `log.csv` and `summary.json`.
///
/// Plots are chosen from the column names. A name is `<base>_<unit>` when its last `_` token is a
/// known unit (s, m, mps, mps2, rad, radps, radps2, deg, degps, Nm, newton, kg, rpm, Hz, pct);
/// otherwise the column is dimensionless and its axis says `[-]`. The base is split into lower-case
/// tokens at `_`. Columns are claimed by the first section whose pattern matches, in this order:
///
/// | section | pattern (tokens of the base) |
/// |---|---|
/// | time axis | `t_s`, `time_s` (else the first column with unit s, else the row number) |
/// | flight path (3-D) and position | unit m; after dropping `p`/`pos`/`position` and a desired marker (`d`, `des`, `desired`, `ref`, `cmd`, `sp`, `setpoint`, `target`), exactly one axis token: `n`/`north`/`x`, `e`/`east`/`y`, `h`/`alt`/`altitude`/`height`, `d`/`down`/`z` (h = -d). Needs N, E and h or d. |
/// | errors and bounds | a token `err`, `error`, `norm`, `tilde`, `bound`; or first token `z<k>`/`e<k>`, or `e` followed by more tokens |
/// | velocity | first token `v`, `vel`, `velocity` |
/// | attitude | unit rad or deg and a token `phi`, `theta`, `psi`, `roll`, `pitch`, `yaw`, `heading`; commanded if it also has a desired marker |
/// | angular rates | first token `w`, or a token `rate` |
/// | rotor speeds | a token `omega`, `rotor`, `motor` (or `omega<k>`, `rotor<k>`); a token `ratio` goes to the ratio panel (limit 1), `max`/`limit` is drawn as the limit |
/// | wind | a token `wind`, `gust`, `turb`, `turbulence` |
/// | mass | a token `mass` (estimate if it has `hat`, `est`, `estimate`) |
/// | parameter estimates | a token `hat`, `est`, `estimate` |
/// | control | first token `u`, `tau`, `torque`, `thrust`, `force`, `f` |
/// | disturbance | first token `d`, `dist`, `disturbance`, `delta` (unit not m) |
/// | states | first token `x<k>`, `x`, `q<k>`, `q` |
/// | other columns | everything else, one figure per unit |
///
/// Within a section, traces are grouped into panels by unit (attitude: by angle; position: by
/// axis). Desired, commanded and reference traces are dashed; limits and bounds are red dashes.
/// From summary.json (and `mission.json` / `events.json` in the run directory, when present) the
/// report takes `waypoints`, payload release (`payload_release` / `release` objects or `events`
/// entries whose type mentions release), `building`, `status`, and shows every key in a table.

#include <cstddef>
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
};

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

/// Reads `run_dir/log.csv` and, when present, `run_dir/summary.json` (+ mission.json, events.json),
/// and writes `run_dir/report.html` (via a temporary file and a rename). Returns its path.
/// Throws ReportIoError (no log.csv, cannot write) or ReportInputError (malformed file), both
/// naming the path.
std::filesystem::path WriteHtmlReport(const std::filesystem::path& run_dir,
                                      const HtmlReportOptions& options = {});

}  // namespace arclmi::report
