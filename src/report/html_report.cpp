// The run report (include/arclmi/report/html_report.hpp): the page assembled from the log's
// classified columns (report_columns), the scene (report_scene), the figures (report_figures) and
// the tables (report_tables).
#include "arclmi/report/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

#include "arclmi/report/output_directory.hpp"
#include "html_page.hpp"
#include "report_columns.hpp"
#include "report_figures.hpp"
#include "report_scene.hpp"
#include "report_tables.hpp"

namespace arclmi::report {

namespace {

namespace fs = std::filesystem;
using namespace internal;

// The rotor limit from the summary on the rotor-speed panel, and the thesis's claimed bound on the
// position error on the error panel in metres, where the summary gives them.
void SetLimits(Sections& sections, const json& summary) {
  if (auto lim = RotorLimit(summary); lim && sections.count(Kind::kRotors) != 0) {
    for (auto& p : sections[Kind::kRotors]) {
      if (p.key == "radps") p.limit = *lim;
    }
  }
  if (auto bound = Number(
          FindDeep(summary, {"thesis_max_position_error_m", "claimed_max_position_error_m"}));
      bound && sections.count(Kind::kErrors) != 0) {
    for (auto& p : sections[Kind::kErrors]) {
      if (p.key == "m") {
        p.limit = *bound;
        p.limit_label = "thesis bound";
      }
    }
  }
}

// The scene as the figures draw it: the path's markers and the releases as time marks.
struct SceneMarks {
  bool has_path = false;
  PathScene path;
  std::vector<VerticalMark> marks;
  std::string building_note;
};

SceneMarks MarkScene(const json& scene, const json& summary, const ClassifiedLog& c) {
  SceneMarks s;
  s.path.waypoints = Waypoints(scene);
  s.path.building = Building(scene, s.building_note);
  const auto& pos = c.pos_actual;
  s.has_path = pos.count('n') != 0 && pos.count('e') != 0 && HeightSeries(pos);
  const std::size_t rows = c.t.size();
  // Where the flight was at a release the files give only the time of.
  auto position_at = [&](double ts) -> std::optional<Point3> {
    if (!s.has_path || rows == 0) return std::nullopt;
    const auto it = std::lower_bound(c.t.begin(), c.t.end(), ts);
    const std::size_t i = it == c.t.end() ? rows - 1 : static_cast<std::size_t>(it - c.t.begin());
    const auto h = *HeightSeries(pos);
    return Point3{pos.at('n')[i], pos.at('e')[i], h[i]};
  };
  for (auto& r : Releases(scene)) {
    if (r.t_s) s.marks.push_back({*r.t_s, r.label});
    if (!r.p && r.t_s) r.p = position_at(*r.t_s);
    if (r.p)
      s.path.releases.push_back(
          {*r.p, r.label + (r.t_s ? " at t = " + FormatNumber(*r.t_s) + " s" : "")});
  }
  if (const json* st = Find(summary, {"status"}); st != nullptr && st->is_string())
    s.path.status = st->get<std::string>();
  return s;
}

// The figures, and the page's sections that hold them.
struct FigureSections {
  std::vector<Figure> figures;
  std::string path_html;                                 // the flight path's plot and note
  std::string body;                                      // the time-series sections
  std::vector<std::pair<std::string, std::string>> nav;  // id, title
};

std::string PlotDiv(const Figure& f) {
  return "<div class=\"plot\" id=\"" + f.id + "\" style=\"height:" + FormatNumber(f.height_px) +
         "px\"></div>";
}

FigureSections BuildFigures(const ClassifiedLog& c, const SceneMarks& s, std::size_t max_points) {
  FigureSections out;
  if (s.has_path) {
    out.figures.push_back(PathFigure(c.pos_actual, c.pos_desired, s.path, max_points));
    out.path_html = PlotDiv(out.figures.back());
    if (!s.building_note.empty())
      out.path_html += "<p class=\"note\">" + HtmlEscape(s.building_note) + "</p>";
  }
  std::ostringstream body;
  for (Kind k : kSectionOrder) {
    auto it = c.sections.find(k);
    if (it == c.sections.end() || it->second.empty()) continue;
    const SectionInfo info = Info(k);
    out.figures.push_back(
        TimeFigure(std::string("fig-") + info.id, it->second, c.t, c.t_title, s.marks, max_points));
    std::string title = info.title;
    if (k == Kind::kOther) title += " (not recognised by name; grouped by unit)";
    out.nav.emplace_back(info.id, info.title);
    body << "<section id=\"" << info.id << "\"><h2>" << HtmlEscape(title) << "</h2>"
         << PlotDiv(out.figures.back()) << "</section>\n";
  }
  out.body = body.str();
  return out;
}

// The line under the title: what the log holds (or that the page is an index of runs).
std::string MetaLine(const TimeSeriesLog& log, const ClassifiedLog& c, const json& scene,
                     std::size_t max_points) {
  std::ostringstream o;
  o << "<p class=\"meta\">";
  const std::size_t rows = log.rows();
  const json* index_of = rows == 0 ? Find(scene, {"sub_runs"}) : nullptr;
  if (index_of != nullptr && index_of->is_array() && log.columns().size() <= 1) {
    o << "An index of " << index_of->size()
      << " runs (linked below); this directory has no log of its own.</p>\n";
    return o.str();
  }
  o << rows << " samples";
  if (c.has_time && rows > 0) {
    o << " over " << HtmlEscape(c.columns[c.time_column].name) << " = " << FormatNumber(c.t.front())
      << " … " << FormatNumber(c.t.back()) << " s";
  }
  o << ", " << c.columns.size() << " columns. Traces longer than " << max_points
    << " samples are thinned keeping each interval's minimum and maximum; the column table below "
       "uses every sample.</p>\n";
  return o.str();
}

// The run's status (and why, and when a run that did not end well stopped), or nothing.
std::string StatusBanner(const json& summary, const std::string& status) {
  if (status.empty()) return "";
  std::string why;
  if (const json* r = Find(summary, {"reason", "status_reason", "message", "crash_reason"});
      r != nullptr) {
    why = r->is_string() ? r->get<std::string>() : r->dump();
  }
  if (auto ts = Number(Find(summary, {"crash_time_s", "stop_time_s", "end_time_s", "time_s"}));
      ts && !IsGoodStatus(status)) {
    why += (why.empty() ? "" : ", ") + std::string("at t = ") + FormatNumber(*ts) + " s";
  }
  return "<div class=\"banner " + std::string(IsGoodStatus(status) ? "ok" : "bad") +
         "\">status: " + HtmlEscape(status) + (why.empty() ? "" : " (" + HtmlEscape(why) + ")") +
         "</div>\n";
}

std::string Nav(const json& scene, bool has_path, const FigureSections& figs) {
  std::string o = "<nav><a href=\"#summary\">summary</a>";
  if (Find(scene, {"comparison"}) != nullptr) o += "<a href=\"#comparison\">comparison</a>";
  if (has_path) o += "<a href=\"#path\">flight path</a>";
  for (const auto& [id, name] : figs.nav)
    o += "<a href=\"#" + id + "\">" + HtmlEscape(name) + "</a>";
  return o + "<a href=\"#columns\">columns</a></nav>\n";
}

// The summary table beside the flight path.
std::string TopSections(const json& summary, bool has_path, const std::string& path_html) {
  std::ostringstream o;
  o << "<div class=\"top" << (has_path ? "" : " single")
    << "\">\n<section id=\"summary\"><h2>Summary</h2><div class=\"card\">";
  if (summary.is_object() && !summary.empty()) {
    o << JsonTable(summary, 0);
  } else {
    o << "<p class=\"note\">no summary.json in the run directory</p>";
  }
  o << "</div></section>\n";
  if (has_path) {
    o << "<section id=\"path\"><h2>Flight path (x = E, y = N, z = h; drag to rotate)</h2>"
      << path_html << "</section>\n";
  }
  o << "</div>\n";
  return o.str();
}

// The comparison table and the links to the runs in sub-directories, where there are any.
std::string SubRunSections(const json& scene) {
  std::ostringstream o;
  const json* subs = Find(scene, {"sub_runs"});
  if (const json* table = Find(scene, {"comparison"}); table != nullptr)
    o << ComparisonHtml(*table, subs != nullptr ? *subs : json());
  if (subs != nullptr && subs->is_array() && !subs->empty()) {
    o << "<section id=\"runs\"><h2>Runs in this directory</h2><p>";
    for (const auto& sr : *subs) {
      const std::string name = sr.is_string() ? sr.get<std::string>() : sr.dump();
      o << "<a href=\"" << HtmlEscape(name) << "/report.html\">" << HtmlEscape(name) << "</a> ";
    }
    o << "</p></section>\n";
  }
  return o.str();
}

// The sub-directories holding a log.csv (one per controller in a comparison, or per seed).
std::vector<std::string> SubRuns(const fs::path& run_dir) {
  std::error_code ec;
  std::vector<std::string> subs;
  for (const auto& entry : fs::directory_iterator(run_dir, ec)) {
    if (entry.is_directory(ec) && fs::is_regular_file(entry.path() / "log.csv", ec)) {
      subs.push_back(entry.path().filename().string());
    }
  }
  std::sort(subs.begin(), subs.end());
  return subs;
}

// run_dir/log.csv; an empty log if there is none but there are sub-runs (an index page).
TimeSeriesLog ReadRunLog(const fs::path& run_dir, bool has_sub_runs,
                         const HtmlReportOptions& options) {
  const fs::path log_path = run_dir / "log.csv";
  std::error_code ec;
  TimeSeriesLog log({"t_s"});
  if (fs::is_regular_file(log_path, ec)) {
    try {
      log = TimeSeriesLog::ReadCsv(log_path);
    } catch (const std::exception& e) {
      throw ReportInputError(e.what());
    }
    if (log.rows() == 0 && options.empty_log_is_error) {
      throw ReportInputError(log_path.string() +
                             ": a header and no rows; there is nothing to report");
    }
  } else if (!has_sub_runs) {
    throw ReportIoError("no log.csv in " + run_dir.string() + " (looked for " + log_path.string() +
                        ") and no sub-directory with one");
  }
  return log;
}

}  // namespace

std::vector<std::size_t> MinMaxDecimate(std::span<const double> y, std::size_t max_points) {
  if (max_points < 4) {
    throw std::invalid_argument("MinMaxDecimate: max_points = " + std::to_string(max_points) +
                                ", must be at least 4 (first, last and one bucket's min and max)");
  }
  const std::size_t n = y.size();
  std::vector<std::size_t> out;
  if (n <= max_points) {
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = i;
    return out;
  }
  const std::size_t buckets = (max_points - 2) / 2;
  const std::size_t interior = n - 2;  // samples 1 .. n-2
  out.reserve(2 * buckets + 2);
  out.push_back(0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = 1 + b * interior / buckets;
    const std::size_t hi = 1 + (b + 1) * interior / buckets;  // exclusive
    if (lo >= hi) continue;
    std::size_t imin = lo, imax = lo;
    bool any = false;
    for (std::size_t i = lo; i < hi; ++i) {
      if (!std::isfinite(y[i])) continue;
      if (!any) {
        imin = imax = i;
        any = true;
      } else {
        if (y[i] < y[imin]) imin = i;
        if (y[i] > y[imax]) imax = i;
      }
    }
    if (!any) {
      out.push_back(lo);  // a run of non-finite samples stays visible as a gap
      continue;
    }
    out.push_back(std::min(imin, imax));
    if (imax != imin) out.push_back(std::max(imin, imax));
  }
  out.push_back(n - 1);
  return out;
}

std::string RenderHtmlReport(const TimeSeriesLog& log, const json& summary, const json& scene,
                             const HtmlReportOptions& options) {
  const std::size_t max_points = options.max_points_per_trace;
  if (max_points < 4) {
    throw std::invalid_argument("HtmlReportOptions::max_points_per_trace = " +
                                std::to_string(max_points) + ", must be at least 4");
  }
  ClassifiedLog c = ClassifyColumns(log);
  SetLimits(c.sections, summary);
  const SceneMarks marks = MarkScene(scene, summary, c);
  const FigureSections figs = BuildFigures(c, marks, max_points);
  const std::string title = options.title.empty() ? TitleFor(summary, "run") : options.title;
  std::ostringstream o;
  o << PageHead("arclmi report: " + title, PlotlyGl3dJs());
  o << "<h1>" << HtmlEscape(title) << "</h1>\n";
  o << MetaLine(log, c, scene, max_points) << StatusBanner(summary, marks.path.status);
  o << Nav(scene, marks.has_path, figs) << TopSections(summary, marks.has_path, figs.path_html);
  o << SubRunSections(scene) << figs.body;
  o << "<section id=\"columns\"><h2>Columns</h2><details open><summary class=\"note\">every column "
       "of log.csv</summary>"
    << ColumnStatsTable(log, c) << "</details></section>\n";
  o << FiguresScript(figs.figures, c.t) << "</body></html>\n";
  return o.str();
}

fs::path WriteHtmlReport(const fs::path& run_dir, const HtmlReportOptions& options) {
  const std::vector<std::string> subs = SubRuns(run_dir);
  std::optional<TimeSeriesLog> read;
  const TimeSeriesLog& log = options.log != nullptr
                                 ? *options.log
                                 : read.emplace(ReadRunLog(run_dir, !subs.empty(), options));
  const json summary = ReadJsonFile(run_dir / "summary.json");
  if (!summary.is_null() && !summary.is_object()) {
    throw ReportInputError((run_dir / "summary.json").string() +
                           ": expected a JSON object of the run's results, found " +
                           std::string(summary.type_name()));
  }
  const json scene = LoadScene(run_dir, summary, subs);
  HtmlReportOptions opts = options;
  if (opts.title.empty()) {
    // A staged run directory is ".<name>.partial-...": title it by <name>.
    opts.title = TitleFor(summary, ResultName(run_dir));
  }
  const std::string html = RenderHtmlReport(log, summary, scene, opts);
  const fs::path out = run_dir / "report.html";
  try {
    WriteTextFile(out, html);
    AddToManifest(run_dir, "report.html");  // a committed run directory stays replaceable
  } catch (const std::exception& e) {
    throw ReportIoError(e.what());
  }
  return out;
}

}  // namespace arclmi::report
