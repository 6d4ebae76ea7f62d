#include "arclmi/campaign/summary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "arclmi/campaign/run_row.hpp"
#include "arclmi/campaign/statistics.hpp"

namespace arclmi::campaign {
namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxCdfPoints = 400;
constexpr std::size_t kMaxScatterRuns = 4000;

// A number from a CSV field; NaN for an empty or non-numeric one.
double Number(std::string_view s) {
  if (s.empty()) return kNaN;
  double v = kNaN;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() ? v : kNaN;
}

std::uint64_t Index(const std::string& s, const char* what) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw std::invalid_argument(std::string("runs.csv: ") + what + " '" + s + "' is not an index");
  return v;
}

json NumberOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// Seven significant digits: what a plot shows, and a smaller page.
json Shown(double v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 7);
  double out = v;
  std::from_chars(buf, r.ptr, out);
  return out;
}

// A grid or drawn value in JSON: a number when it is one, else its text.
json ValueJson(const YAML::Node& node) {
  const std::string text = NodeText(node);
  const double v = node.IsScalar() ? Number(text) : kNaN;
  return std::isfinite(v) ? json(v) : json(text);
}

json OrderJson(std::vector<double>& values) {
  const OrderSummary s = Summarise(values);
  return {{"count", s.count}, {"min", s.min}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}};
}

std::size_t MetricIndex(const std::string& metric);

// The certified bound (2.40) over `rows`: of the runs that checked it (a controller with the
// check; a crashed run counts too, its check ran to the crash), how many left it in some channel
// (runs_outside, its fraction and Wilson interval), and per channel how many left it. Null when
// no run checked it.
json BoundJson(const RunTable& t, const std::vector<std::size_t>& rows) {
  constexpr std::string_view kSuffix = "_error_to_bound";
  const std::size_t outside_m = MetricIndex("channels_outside_bound");
  std::vector<std::pair<std::string, std::size_t>> ratio_m;  // channel, metric index
  for (std::size_t m = 0; m < RowMetrics().size(); ++m) {
    const std::string& name = RowMetrics()[m];
    if (name.ends_with(kSuffix))
      ratio_m.emplace_back(name.substr(0, name.size() - kSuffix.size()), m);
  }
  std::uint64_t checked = 0, outside = 0;
  std::vector<std::uint64_t> per(ratio_m.size(), 0);
  for (std::size_t i : rows) {
    const double n = t.metric(outside_m, i);
    if (!std::isfinite(n)) continue;
    ++checked;
    outside += n > 0.0 ? 1 : 0;
    for (std::size_t c = 0; c < ratio_m.size(); ++c)
      per[c] += t.metric(ratio_m[c].second, i) > 1.0 ? 1 : 0;
  }
  if (checked == 0) return nullptr;
  json channels = json::object();
  for (std::size_t c = 0; c < ratio_m.size(); ++c) channels[ratio_m[c].first] = per[c];
  const Interval w = WilsonInterval(outside, checked);
  return {{"runs_checked", checked},
          {"runs_outside", outside},
          {"fraction", static_cast<double>(outside) / checked},
          {"wilson95", {w.lo, w.hi}},
          {"channels_outside", channels}};
}

// The statistics of the runs in `rows` (indices into the table).
json GroupJson(const RunTable& t, const std::vector<std::size_t>& rows) {
  json g;
  g["runs"] = rows.size();
  std::array<std::uint64_t, kOutcomeCount> counts{};
  for (std::size_t i : rows) ++counts[static_cast<int>(t.outcome(i))];
  json outcomes = json::object();
  for (int o = 0; o < kOutcomeCount; ++o) {
    const Interval w = WilsonInterval(counts[o], rows.size());
    outcomes[ToString(static_cast<Outcome>(o))] = {
        {"count", counts[o]},
        {"fraction", rows.empty() ? 0.0 : static_cast<double>(counts[o]) / rows.size()},
        {"wilson95", {w.lo, w.hi}}};
  }
  g["outcomes"] = outcomes;
  json metrics = json::object();
  std::vector<double> values;
  for (std::size_t m = 0; m < RowMetrics().size(); ++m) {
    values.clear();
    for (std::size_t i : rows) {
      if (RanToEnd(t.outcome(i))) values.push_back(t.metric(m, i));
    }
    json s = OrderJson(values);
    if (s["count"].get<std::uint64_t>() > 0) metrics[RowMetrics()[m]] = std::move(s);
  }
  g["metrics"] = metrics;
  if (json bound = BoundJson(t, rows); !bound.is_null()) g["certified_bound"] = std::move(bound);
  return g;
}

std::size_t MetricIndex(const std::string& metric) {
  const auto& m = RowMetrics();
  const auto it = std::find(m.begin(), m.end(), metric);
  if (it == m.end()) {
    std::string list;
    for (const auto& k : m) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument("metric '" + metric + "' is not a column of runs.csv (" + list +
                                ")");
  }
  return static_cast<std::size_t>(it - m.begin());
}

// Every row by controller, then by (cell, controller), in table order.
struct Groups {
  std::vector<std::vector<std::size_t>> by_controller;
  std::vector<std::vector<std::size_t>> by_cell_controller;  // cell * K + controller
};

Groups GroupRows(const CampaignPlan& plan, const RunTable& t) {
  const std::size_t k = plan.controllers().size();
  Groups g;
  g.by_controller.resize(k);
  g.by_cell_controller.resize(plan.cell_count() * k);
  for (std::size_t i = 0; i < t.size(); ++i) {
    g.by_controller[t.controller(i)].push_back(i);
    g.by_cell_controller[t.cell(i) * k + t.controller(i)].push_back(i);
  }
  return g;
}

// A heat map over grid axes x (and y, or none) for every controller, pooled over the others.
json Heatmap(const CampaignPlan& plan, const RunTable& t, std::size_t ax,
             std::optional<std::size_t> ay) {
  const auto& grid = plan.spec().grid;
  const std::size_t nx = grid[ax].values.size(), ny = ay ? grid[*ay].values.size() : 1;
  json h;
  h["x_key"] = grid[ax].path.text();
  h["y_key"] = ay ? json(grid[*ay].path.text()) : json(nullptr);
  for (const auto& v : grid[ax].values) h["x_values"].push_back(ValueJson(v.node()));
  h["y_values"] = json::array();
  if (ay) {
    for (const auto& v : grid[*ay].values) h["y_values"].push_back(ValueJson(v.node()));
  }
  // The bucket of each row.
  std::vector<std::size_t> bucket(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::vector<std::size_t> idx = plan.CellIndices(t.cell(i));
    bucket[i] = (ay ? idx[*ay] : 0) * nx + idx[ax];
  }
  const std::size_t k = plan.controllers().size();
  for (std::size_t c = 0; c < k; ++c) {
    std::vector<std::vector<std::size_t>> rows(nx * ny);
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t.controller(i) == c) rows[bucket[i]].push_back(i);
    }
    auto grid_of = [&](auto value) {
      json z = json::array();
      for (std::size_t y = 0; y < ny; ++y) {
        json line = json::array();
        for (std::size_t x = 0; x < nx; ++x) line.push_back(value(rows[y * nx + x]));
        z.push_back(std::move(line));
      }
      return z;
    };
    auto fraction = [&](std::initializer_list<Outcome> which) {
      return grid_of([&](const std::vector<std::size_t>& r) -> json {
        if (r.empty()) return nullptr;
        std::size_t n = 0;
        for (std::size_t i : r) {
          for (Outcome o : which) n += t.outcome(i) == o ? 1 : 0;
        }
        return Shown(static_cast<double>(n) / r.size());
      });
    };
    json ch;
    ch["runs"] = grid_of([](const std::vector<std::size_t>& r) { return json(r.size()); });
    ch["completed"] = fraction({Outcome::kCompleted});
    ch["unfinished"] = fraction({Outcome::kUnfinished});
    ch["crashed"] = fraction({Outcome::kCrashed});
    ch["failed"] = fraction({Outcome::kCrashed, Outcome::kInfeasible, Outcome::kAborted,
                             Outcome::kInvalid, Outcome::kError});
    json medians = json::object();
    std::vector<double> values;
    for (std::size_t m = 0; m < RowMetrics().size(); ++m) {
      bool any = false;
      json z = grid_of([&](const std::vector<std::size_t>& r) -> json {
        values.clear();
        for (std::size_t i : r) {
          if (RanToEnd(t.outcome(i))) values.push_back(t.metric(m, i));
        }
        const OrderSummary s = Summarise(values);
        if (s.count == 0) return nullptr;
        any = true;
        return Shown(s.median);
      });
      if (any) medians[RowMetrics()[m]] = std::move(z);
    }
    ch["median"] = std::move(medians);
    h["controllers"][plan.controllers()[c]] = std::move(ch);
  }
  return h;
}

}  // namespace

const char* ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kUnfinished:
      return "unfinished";
    case Outcome::kCrashed:
      return "crashed";
    case Outcome::kInfeasible:
      return "infeasible";
    case Outcome::kAborted:
      return "aborted";
    case Outcome::kInvalid:
      return "invalid";
    case Outcome::kError:
      return "error";
  }
  return "unknown";
}

Outcome ClassifyOutcome(std::string_view status) {
  for (int o = 0; o < kOutcomeCount; ++o) {
    if (status == ToString(static_cast<Outcome>(o))) return static_cast<Outcome>(o);
  }
  return Outcome::kError;
}

bool RanToEnd(Outcome outcome) {
  return outcome == Outcome::kCompleted || outcome == Outcome::kUnfinished;
}

RunTable::RunTable(const CampaignPlan& plan) : plan_(&plan) {
  const std::vector<std::string> cols = RowColumns(plan);
  columns_ = cols.size();
  auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  first_drawn_ = 5 + plan.spec().grid.size();
  status_ = at("status");
  first_metric_ = at(RowMetrics().front());
  metrics_.resize(RowMetrics().size());
  drawn_.resize(plan.spec().vary.size());
}

void RunTable::Add(const std::vector<std::string>& f) {
  if (f.size() != columns_) {
    throw std::invalid_argument("runs.csv: a row of " + std::to_string(f.size()) +
                                " fields; the campaign's rows have " + std::to_string(columns_));
  }
  const std::uint64_t run = Index(f[0], "run");
  if (run >= plan_->run_count()) {
    throw std::invalid_argument("runs.csv: run " + f[0] + " is not in the campaign (runs 0 to " +
                                std::to_string(plan_->run_count() - 1) + ")");
  }
  const RunCoordinates c = plan_->Locate(run);
  if (Index(f[2], "cell") != c.cell || f[4] != plan_->controllers()[c.controller]) {
    throw std::invalid_argument("runs.csv: run " + f[0] +
                                " does not sit where the campaign puts it (cell, controller)");
  }
  run_.push_back(run);
  cell_.push_back(c.cell);
  controller_.push_back(static_cast<std::uint16_t>(c.controller));
  outcome_.push_back(ClassifyOutcome(f[status_]));
  for (std::size_t m = 0; m < metrics_.size(); ++m)
    metrics_[m].push_back(Number(f[first_metric_ + m]));
  for (std::size_t v = 0; v < drawn_.size(); ++v) drawn_[v].push_back(Number(f[first_drawn_ + v]));
}

std::vector<KeptRun> ChooseKeptRuns(const RunTable& t, std::size_t failures, std::size_t worst,
                                    const std::string& metric) {
  const std::size_t m = MetricIndex(metric);
  std::vector<std::size_t> order(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return t.run(a) < t.run(b); });
  std::map<std::uint64_t, std::string> kept;
  std::size_t n_failed = 0;
  std::vector<std::size_t> ran;
  for (std::size_t i : order) {
    if (!RanToEnd(t.outcome(i))) {
      if (n_failed++ < failures) kept[t.run(i)] = ToString(t.outcome(i));
    } else if (std::isfinite(t.metric(m, i))) {
      ran.push_back(i);
    }
  }
  std::stable_sort(ran.begin(), ran.end(),
                   [&](std::size_t a, std::size_t b) { return t.metric(m, a) > t.metric(m, b); });
  for (std::size_t j = 0; j < std::min(worst, ran.size()); ++j)
    kept[t.run(ran[j])] = "worst " + metric;
  std::vector<KeptRun> out;
  for (auto& [run, why] : kept) out.push_back({run, why});
  return out;
}

json CampaignSummaryJson(const CampaignPlan& plan, const RunTable& t,
                         const std::vector<KeptRun>& kept) {
  if (t.size() != plan.run_count()) {
    throw std::invalid_argument("campaign summary: " + std::to_string(t.size()) + " rows for " +
                                std::to_string(plan.run_count()) + " runs");
  }
  std::vector<bool> seen(plan.run_count(), false);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (seen[t.run(i)])
      throw std::invalid_argument("campaign summary: run " + std::to_string(t.run(i)) + " twice");
    seen[t.run(i)] = true;
  }
  const CampaignSpec& s = plan.spec();
  json j;
  j["campaign"] = s.name;
  j["description"] = s.description;
  j["mission"] = plan.mission_name();
  j["seed"] = s.seed;
  j["runs_per_cell"] = s.runs;
  j["runs"] = plan.run_count();
  j["controllers"] = plan.controllers();
  j["grid"] = json::array();
  for (const GridAxis& a : s.grid) {
    json values = json::array();
    for (const auto& v : a.values) values.push_back(ValueJson(v.node()));
    j["grid"].push_back({{"key", a.path.text()}, {"values", values}});
  }
  j["vary"] = json::array();
  for (const VaryItem& v : s.vary) {
    j["vary"].push_back({{"key", v.path.text()}, {"distribution", NodeText(v.at.node())}});
  }
  j["metrics"] = RowMetrics();
  j["outcomes"] = json::array();
  for (int o = 0; o < kOutcomeCount; ++o)
    j["outcomes"].push_back(ToString(static_cast<Outcome>(o)));

  const Groups g = GroupRows(plan, t);
  const std::size_t k = plan.controllers().size();
  for (std::size_t c = 0; c < k; ++c)
    j["overall"][plan.controllers()[c]] = GroupJson(t, g.by_controller[c]);
  j["cells"] = json::array();
  for (std::uint64_t cell = 0; cell < plan.cell_count(); ++cell) {
    json e;
    e["cell"] = cell;
    e["values"] = json::object();
    const std::vector<std::size_t> idx = plan.CellIndices(cell);
    for (std::size_t a = 0; a < s.grid.size(); ++a)
      e["values"][s.grid[a].path.text()] = ValueJson(s.grid[a].values[idx[a]].node());
    for (std::size_t c = 0; c < k; ++c)
      e["controllers"][plan.controllers()[c]] = GroupJson(t, g.by_cell_controller[cell * k + c]);
    j["cells"].push_back(std::move(e));
  }
  j["kept_runs"] = json::array();
  for (const KeptRun& r : kept) {
    j["kept_runs"].push_back(
        {{"run", r.run}, {"why", r.why}, {"dir", "runs/" + KeptRunDirName(r.run)}});
  }
  return j;
}

json CampaignReportData(const CampaignPlan& plan, const RunTable& t,
                        const std::vector<KeptRun>& kept) {
  const CampaignSpec& s = plan.spec();
  json d;
  // Heat maps over the keys that take more than one value (a one-value key is a constant).
  std::vector<std::size_t> axes;
  for (std::size_t a = 0; a < s.grid.size(); ++a) {
    if (s.grid[a].values.size() > 1) axes.push_back(a);
  }
  d["heatmaps"] = json::array();
  if (axes.size() == 1) d["heatmaps"].push_back(Heatmap(plan, t, axes[0], std::nullopt));
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (std::size_t j = i + 1; j < axes.size(); ++j)
      d["heatmaps"].push_back(Heatmap(plan, t, axes[i], axes[j]));
  }

  const Groups g = GroupRows(plan, t);
  const std::size_t k = plan.controllers().size();
  d["cdfs"] = json::object();
  std::vector<double> values;
  for (std::size_t c = 0; c < k; ++c) {
    json per = json::object();
    for (std::size_t m = 0; m < RowMetrics().size(); ++m) {
      values.clear();
      for (std::size_t i : g.by_controller[c]) {
        if (RanToEnd(t.outcome(i)) && std::isfinite(t.metric(m, i)))
          values.push_back(t.metric(m, i));
      }
      if (values.empty()) continue;
      std::sort(values.begin(), values.end());
      const std::size_t n = values.size(), points = std::min(n, kMaxCdfPoints);
      json x = json::array(), y = json::array();
      for (std::size_t p = 0; p < points; ++p) {
        const std::size_t i = points == 1 ? n - 1 : (p * (n - 1) + (points - 1) / 2) / (points - 1);
        x.push_back(Shown(values[i]));
        y.push_back(Shown(static_cast<double>(i + 1) / n));
      }
      per[RowMetrics()[m]] = {{"x", x}, {"y", y}, {"runs", n}};
    }
    d["cdfs"][plan.controllers()[c]] = std::move(per);
  }

  // Scatter: evenly spaced runs of each controller, their x values (grid and drawn) and metrics.
  d["x_keys"] = json::array();
  for (const GridAxis& a : s.grid) d["x_keys"].push_back(a.path.text());
  for (const VaryItem& v : s.vary) d["x_keys"].push_back(v.path.text());
  d["scatter"] = json::object();
  for (std::size_t c = 0; c < k; ++c) {
    const auto& rows = g.by_controller[c];
    const std::size_t stride =
        std::max<std::size_t>(1, (rows.size() + kMaxScatterRuns - 1) / kMaxScatterRuns);
    json sc;
    sc["run"] = json::array();
    sc["outcome"] = json::array();
    for (std::size_t r = 0; r < rows.size(); r += stride) {
      const std::size_t i = rows[r];
      sc["run"].push_back(t.run(i));
      sc["outcome"].push_back(ToString(t.outcome(i)));
      const std::vector<std::size_t> idx = plan.CellIndices(t.cell(i));
      for (std::size_t a = 0; a < s.grid.size(); ++a) {
        const json v = ValueJson(s.grid[a].values[idx[a]].node());
        sc["x"][s.grid[a].path.text()].push_back(v.is_number() ? Shown(v.get<double>())
                                                               : json(nullptr));
      }
      for (std::size_t v = 0; v < s.vary.size(); ++v)
        sc["x"][s.vary[v].path.text()].push_back(Shown(t.drawn(v, i)));
      for (std::size_t m = 0; m < RowMetrics().size(); ++m)
        sc["metrics"][RowMetrics()[m]].push_back(Shown(t.metric(m, i)));
    }
    d["scatter"][plan.controllers()[c]] = std::move(sc);
  }

  d["kept"] = json::array();
  std::map<std::uint64_t, std::size_t> row_of;
  for (std::size_t i = 0; i < t.size(); ++i) row_of[t.run(i)] = i;
  for (const KeptRun& r : kept) {
    const auto it = row_of.find(r.run);
    if (it == row_of.end()) continue;
    const std::size_t i = it->second;
    json metrics = json::object();
    for (std::size_t m = 0; m < RowMetrics().size(); ++m)
      metrics[RowMetrics()[m]] = NumberOrNull(t.metric(m, i));
    d["kept"].push_back({{"run", r.run},
                         {"why", r.why},
                         {"dir", "runs/" + KeptRunDirName(r.run)},
                         {"controller", plan.controllers()[t.controller(i)]},
                         {"outcome", ToString(t.outcome(i))},
                         {"metrics", metrics}});
  }
  return d;
}

std::string KeptRunDirName(std::uint64_t run) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run-%06llu", static_cast<unsigned long long>(run));
  return buf;
}

}  // namespace arclmi::campaign
