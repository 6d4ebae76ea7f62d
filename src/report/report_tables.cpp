// The run report's tables (report_tables.hpp).
#include "report_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "html_page.hpp"
#include "report_scene.hpp"

namespace arclmi::report::internal {
namespace {

bool IsScalar(const json& j) { return !j.is_object() && !j.is_array(); }

std::string ScalarText(const json& j) {
  if (j.is_string()) return HtmlEscape(j.get<std::string>());
  if (j.is_number_float()) return FormatNumber(j.get<double>());
  if (j.is_null()) return "null";
  return HtmlEscape(j.dump());
}

std::string ValueHtml(const json& v, int depth) {
  if (IsScalar(v)) return ScalarText(v);
  if (v.is_array()) {
    if (v.size() <= 12 && std::all_of(v.begin(), v.end(), IsScalar)) {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + ScalarText(v[i]);
      return s + "]";
    }
    return "<details><summary>" + std::to_string(v.size()) + " items</summary><pre>" +
           HtmlEscape(v.dump(1)) + "</pre></details>";
  }
  return JsonTable(v, depth + 1);
}

// An object whose members are all objects of scalars with shared keys (e.g. one per controller)
// reads best as a matrix: a row per metric, a column per member.
bool IsMatrix(const json& j) {
  if (!j.is_object() || j.size() < 2) return false;
  std::map<std::string, std::size_t> count;
  std::size_t keys = 0;
  for (const auto& [k, v] : j.items()) {
    if (!v.is_object() || v.empty()) return false;
    for (const auto& [k2, v2] : v.items()) {
      ++count[k2];
      ++keys;
    }
  }
  // Mostly the same keys in every member.
  std::size_t shared = 0;
  for (const auto& [k, n] : count) {
    if (n == j.size()) shared += n;
  }
  return 2 * shared >= keys;
}

std::string Collapsed(const json& v, int depth) {
  return "<details><summary>" + std::to_string(v.size()) + " keys</summary>" +
         JsonTable(v, depth + 1) + "</details>";
}

std::string MatrixTable(const json& j, int depth) {
  std::vector<std::string> rows;
  std::set<std::string> seen;
  for (const auto& [k, v] : j.items()) {
    for (const auto& [k2, v2] : v.items()) {
      if (seen.insert(k2).second) rows.push_back(k2);
    }
  }
  std::ostringstream o;
  o << "<table class=\"kv matrix\"><tr><th></th>";
  for (const auto& [k, v] : j.items()) o << "<th>" << HtmlEscape(k) << "</th>";
  o << "</tr>";
  for (const auto& r : rows) {
    o << "<tr><td class=\"k\">" << HtmlEscape(r) << "</td>";
    for (const auto& [k, v] : j.items()) {
      auto it = v.find(r);
      std::string cell;
      if (it != v.end() && it->is_object()) {
        cell = Collapsed(*it, depth);
      } else if (it != v.end()) {
        cell = ValueHtml(*it, depth + 1);
      }
      o << "<td>" << cell << "</td>";
    }
    o << "</tr>";
  }
  o << "</table>";
  return o.str();
}

// Scalars first (the metrics a reader looks for), then lists and nested objects, collapsed.
std::string KeyValueTable(const json& j, int depth) {
  std::ostringstream o;
  o << "<table class=\"kv\">";
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [k, v] : j.items()) {
      const bool simple = IsScalar(v) || (v.is_array() && v.size() <= 12 &&
                                          std::all_of(v.begin(), v.end(), IsScalar));
      if (simple != (pass == 0)) continue;
      std::string cls = "";
      if (k == "status" && v.is_string())
        cls = IsGoodStatus(v.get<std::string>()) ? " class=\"ok\"" : " class=\"bad\"";
      const std::string cell =
          v.is_object() && !IsMatrix(v) ? Collapsed(v, depth) : ValueHtml(v, depth);
      o << "<tr><td class=\"k\">" << HtmlEscape(k) << "</td><td" << cls << ">" << cell
        << "</td></tr>";
    }
  }
  o << "</table>";
  return o.str();
}

std::string Cell(const json& v) {
  return v.is_number() ? FormatNumber(v.get<double>(), 4) : std::string("–");
}

std::string Heading(const json& m) {
  return HtmlEscape(m.value("label", m.value("key", "")) + " [" + m.value("unit", "-") + "]");
}

// One flight of the comparison: its controller (linked to its report), seed, status, values.
std::string ComparisonRow(const json& row, const json& metrics, const json& sub_runs, bool seeded) {
  auto has_sub = [&](const std::string& n) {
    return sub_runs.is_array() &&
           std::find(sub_runs.begin(), sub_runs.end(), json(n)) != sub_runs.end();
  };
  const std::string controller = row.value("controller", "");
  std::string link;
  if (has_sub(controller)) {
    link = controller;
  } else if (seeded && row.contains("seed")) {
    const std::string group = "seed-" + row["seed"].dump();
    if (has_sub(group)) link = group + "/" + controller;
  }
  std::ostringstream o;
  o << "<tr><td>"
    << (link.empty()
            ? HtmlEscape(controller)
            : "<a href=\"" + HtmlEscape(link) + "/report.html\">" + HtmlEscape(controller) + "</a>")
    << "</td>";
  if (seeded) o << "<td>" << (row.contains("seed") ? row["seed"].dump() : "") << "</td>";
  std::string status = row.value("status", "");
  if (row.value("ran_to_end", false) && !row.value("completed", true)) status = "unfinished";
  o << "<td class=\"" << (row.value("completed", false) ? "ok" : "bad") << "\" title=\""
    << HtmlEscape(row.value("reason", "")) << "\">" << HtmlEscape(status) << "</td>";
  const json best = row.value("best", json::array());
  for (const json& m : metrics) {
    const std::string key = m.value("key", "");
    const json v = row.contains("values") ? row["values"].value(key, json(nullptr)) : json();
    const bool bold = std::find(best.begin(), best.end(), json(key)) != best.end();
    o << "<td>" << (bold ? "<b>" + Cell(v) + "</b>" : Cell(v)) << "</td>";
  }
  o << "</tr>";
  return o.str();
}

// Over the seeds: each controller's flights run to the end and completed, and the mean (worst).
std::string AggregateTable(const json& aggregate, const json& metrics) {
  std::ostringstream o;
  o << "<table class=\"stats\"><tr><th>over the seeds: mean (worst)</th><th>ran to the end</th>"
    << "<th>completed</th>";
  for (const json& m : metrics) o << "<th>" << Heading(m) << "</th>";
  o << "</tr>";
  for (const json& a : aggregate) {
    const std::string of = "/" + a.value("flights", json(0)).dump();
    o << "<tr><td>" << HtmlEscape(a.value("controller", "")) << "</td><td>"
      << a.value("ran_to_end", json(0)).dump() << of << "</td><td>"
      << a.value("completed", json(0)).dump() << of << "</td>";
    for (const json& m : metrics) {
      const std::string key = m.value("key", "");
      o << "<td>" << Cell(a.value("mean", json::object()).value(key, json(nullptr))) << " ("
        << Cell(a.value("worst", json::object()).value(key, json(nullptr))) << ")</td>";
    }
    o << "</tr>";
  }
  o << "</table>";
  return o.str();
}

}  // namespace

std::string JsonTable(const json& j, int depth) {
  if (!j.is_object()) return ValueHtml(j, depth);
  return IsMatrix(j) ? MatrixTable(j, depth) : KeyValueTable(j, depth);
}

std::string ComparisonHtml(const json& table, const json& sub_runs) {
  if (!table.is_object() || !table.contains("rows") || !table.contains("metrics")) return "";
  const json& metrics = table["metrics"];
  if (!metrics.is_array() || !table["rows"].is_array()) return "";
  const bool seeded = table.contains("seeds");
  std::ostringstream o;
  o << "<section id=\"comparison\"><h2>Comparison</h2><div class=\"card\"><table class=\"stats\">"
    << "<tr><th>controller</th>" << (seeded ? "<th>seed</th>" : "") << "<th>status</th>";
  for (const json& m : metrics) o << "<th>" << Heading(m) << "</th>";
  o << "</tr>";
  for (const json& row : table["rows"]) o << ComparisonRow(row, metrics, sub_runs, seeded);
  o << "</table><p class=\"note\">bold: the best" << (seeded ? " of its seed" : "")
    << " among the flights that ran to the end; hover a status for its reason.</p>";
  if (seeded && table.contains("aggregate") && table["aggregate"].is_array())
    o << AggregateTable(table["aggregate"], metrics);
  o << "</div></section>\n";
  return o.str();
}

std::string ColumnStatsTable(const TimeSeriesLog& log, const ClassifiedLog& c) {
  const auto& cols = c.columns;
  const std::size_t rows = log.rows();
  std::ostringstream stats;
  stats << "<table class=\"stats\"><tr><th>column</th><th>unit</th><th>min</th><th>max</th><th>"
        << (c.has_time ? "at " + HtmlEscape(cols[c.time_column].name) : std::string("at row"))
        << " of max</th><th>final</th>"
        << "<th>non-finite</th></tr>";
  for (std::size_t j = 0; j < cols.size(); ++j) {
    double lo = 0, hi = 0, t_hi = 0;
    bool any = false;
    std::size_t bad = 0;
    for (std::size_t i = 0; i < rows; ++i) {
      const double v = log.Row(i)[j];
      if (!std::isfinite(v)) {
        ++bad;
        continue;
      }
      if (!any || v < lo) lo = v;
      if (!any || v > hi) {
        hi = v;
        t_hi = c.t[i];
      }
      any = true;
    }
    stats << "<tr><td>" << HtmlEscape(cols[j].name) << "</td><td>"
          << HtmlEscape(UnitLabel(cols[j].unit)) << "</td><td>" << (any ? FormatNumber(lo) : "")
          << "</td><td>" << (any ? FormatNumber(hi) : "") << "</td><td>"
          << (any ? FormatNumber(t_hi) : "") << "</td><td>"
          << (rows ? FormatNumber(log.Row(rows - 1)[j]) : "") << "</td><td>" << bad << "</td></tr>";
  }
  stats << "</table>";
  return stats.str();
}

}  // namespace arclmi::report::internal
