// The run report's figures as Plotly JSON (report_figures.hpp).
#include "report_figures.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "arclmi/report/html_report.hpp"
#include "html_page.hpp"
#include "plot_data.hpp"

namespace arclmi::report::internal {
namespace {

// 7 significant digits: enough for any plot, and keeps the page small.
double Round7(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 7);
  double out = v;
  std::from_chars(buf, r.ptr, out);
  return out;
}

const char* kLimitColor = "#d62728";

json Line(Style s) {
  json line = {{"width", 1.6}};
  if (s == Style::kDashed) {  // desired / commanded: black dashes, as in the thesis's figures
    line["dash"] = "dash";
    line["color"] = "#222222";
  }
  if (s == Style::kLimit) {
    line["dash"] = "dash";
    line["color"] = kLimitColor;
  }
  return line;
}

// Panel `i` of `k`: its y axis (a band of the height) and its x axis (ticks on the last only).
void PanelAxes(Figure& f, std::size_t i, std::size_t k, const std::string& y_title,
               const std::string& t_title) {
  const double gap = k > 1 ? 0.06 : 0.0;
  const double h = (1.0 - gap * static_cast<double>(k - 1)) / static_cast<double>(k);
  const std::string sfx = i == 0 ? "" : std::to_string(i + 1);
  const double top = 1.0 - static_cast<double>(i) * (h + gap);
  json yaxis = {{"domain", {std::max(0.0, top - h), top}},
                {"title", {{"text", y_title}}},
                {"zeroline", false},
                {"anchor", "x" + sfx}};
  json xaxis = {{"anchor", "y" + sfx}, {"showticklabels", i + 1 == k}};
  if (i > 0) xaxis["matches"] = "x";
  if (i + 1 == k) xaxis["title"] = {{"text", t_title}};
  f.layout["yaxis" + sfx] = yaxis;
  f.layout["xaxis" + sfx] = xaxis;
}

void PanelTraces(Figure& f, const Panel& panel, const std::string& sfx,
                 const std::vector<double>& t, std::size_t max_points) {
  for (const auto& tr : panel.traces) {
    const auto idx = MinMaxDecimate(tr.y, max_points);
    json trace = {{"type", "scatter"},          {"mode", "lines"},    {"name", tr.label},
                  {"y", TypedArray(tr.y, idx)}, {"xaxis", "x" + sfx}, {"yaxis", "y" + sfx},
                  {"line", Line(tr.style)}};
    // x: the shared time column at the kept rows (every row if the trace keeps them all).
    if (idx.size() != t.size()) trace["x_row_steps"] = RowSteps(idx);
    f.data.push_back(std::move(trace));
  }
}

// The panel's limit as a red dotted line across it, labelled at its right end.
void LimitShape(const Panel& panel, const std::string& sfx, json& shapes, json& annotations) {
  if (!panel.limit) return;
  shapes.push_back({{"type", "line"},
                    {"xref", "x" + sfx + " domain"},
                    {"x0", 0},
                    {"x1", 1},
                    {"yref", "y" + sfx},
                    {"y0", *panel.limit},
                    {"y1", *panel.limit},
                    {"line", {{"color", kLimitColor}, {"dash", "dot"}, {"width", 1.5}}}});
  annotations.push_back({{"xref", "x" + sfx + " domain"},
                         {"x", 1},
                         {"xanchor", "right"},
                         {"yref", "y" + sfx},
                         {"y", *panel.limit},
                         {"yanchor", "bottom"},
                         {"text", panel.limit_label + " " + FormatNumber(*panel.limit)},
                         {"showarrow", false},
                         {"font", {{"color", kLimitColor}, {"size", 11}}}});
}

// The marks as vertical grey dotted lines on the panel, labelled above the first panel.
void MarkShapes(const std::vector<VerticalMark>& marks, std::size_t i, const std::string& sfx,
                json& shapes, json& annotations) {
  for (const auto& m : marks) {
    shapes.push_back({{"type", "line"},
                      {"xref", "x" + sfx},
                      {"x0", m.t_s},
                      {"x1", m.t_s},
                      {"yref", "y" + sfx + " domain"},
                      {"y0", 0},
                      {"y1", 1},
                      {"line", {{"color", "#7f7f7f"}, {"dash", "dot"}, {"width", 1}}}});
    if (i != 0) continue;
    annotations.push_back({{"xref", "x"},
                           {"x", m.t_s},
                           {"yref", "y domain"},
                           {"y", 1},
                           {"yanchor", "bottom"},
                           {"text", m.label},
                           {"showarrow", false},
                           {"font", {{"color", "#555"}, {"size", 11}}}});
  }
}

}  // namespace

Figure TimeFigure(const std::string& id, const std::vector<Panel>& panels,
                  const std::vector<double>& t, const std::string& t_title,
                  const std::vector<VerticalMark>& marks, std::size_t max_points) {
  Figure f;
  f.id = id;
  const std::size_t k = panels.size();
  constexpr double kPanelPx = 210.0;
  constexpr double kMarginPx = 90.0;
  f.height_px = kMarginPx + kPanelPx * static_cast<double>(k);
  json shapes = json::array();
  json annotations = json::array();
  for (std::size_t i = 0; i < k; ++i) {
    const std::string sfx = i == 0 ? "" : std::to_string(i + 1);
    PanelAxes(f, i, k, panels[i].y_title, t_title);
    PanelTraces(f, panels[i], sfx, t, max_points);
    LimitShape(panels[i], sfx, shapes, annotations);
    MarkShapes(marks, i, sfx, shapes, annotations);
  }
  f.layout["shapes"] = shapes;
  f.layout["annotations"] = annotations;
  f.layout["height"] = f.height_px;
  f.layout["margin"] = {{"l", 80}, {"r", 20}, {"t", 30}, {"b", 50}};
  f.layout["legend"] = {{"orientation", "v"}, {"x", 1.01}, {"y", 1}};
  f.layout["hovermode"] = "x unified";
  return f;
}

namespace {

json Box3d(const Box& b) {
  // x = E, y = N, z = h (a map seen from the south-west)
  const double xs[8] = {b.e0, b.e1, b.e1, b.e0, b.e0, b.e1, b.e1, b.e0};
  const double ys[8] = {b.n0, b.n0, b.n1, b.n1, b.n0, b.n0, b.n1, b.n1};
  const double zs[8] = {b.h0, b.h0, b.h0, b.h0, b.h1, b.h1, b.h1, b.h1};
  return {{"type", "mesh3d"},
          {"name", "building"},
          {"x", std::vector<double>(xs, xs + 8)},
          {"y", std::vector<double>(ys, ys + 8)},
          {"z", std::vector<double>(zs, zs + 8)},
          {"i", {7, 0, 0, 0, 4, 4, 6, 6, 4, 0, 3, 2}},
          {"j", {3, 4, 1, 2, 5, 6, 5, 2, 0, 1, 6, 3}},
          {"k", {0, 7, 2, 3, 6, 7, 1, 1, 5, 5, 7, 6}},
          {"color", "#8c8c8c"},
          {"opacity", 0.35},
          {"flatshading", true},
          {"showlegend", true},
          {"hoverinfo", "name"}};
}

json Markers3d(const std::vector<Marker>& m, const std::string& name, const std::string& symbol,
               const std::string& color, int size, bool text) {
  json x = json::array(), y = json::array(), z = json::array(), labels = json::array();
  for (const auto& p : m) {
    x.push_back(Round7(p.p.e));
    y.push_back(Round7(p.p.n));
    z.push_back(Round7(p.p.h));
    labels.push_back(p.label);
  }
  json tr = {
      {"type", "scatter3d"},
      {"mode", text ? "markers+text" : "markers"},
      {"name", name},
      {"x", x},
      {"y", y},
      {"z", z},
      {"text", labels},
      {"marker", {{"symbol", symbol}, {"size", size}, {"color", color}}},
      {"hovertemplate", "%{text}<br>N %{y:.2f} m<br>E %{x:.2f} m<br>h %{z:.2f} m<extra></extra>"}};
  if (text) tr["textposition"] = "top center";
  return tr;
}

// The samples the path keeps: the union of each coordinate's min-max thinning to a third of the
// budget.
std::vector<std::size_t> PathIndices(const std::vector<double>& a, const std::vector<double>& b,
                                     const std::vector<double>& c, std::size_t max_points) {
  std::set<std::size_t> s;
  const std::size_t each = std::max<std::size_t>(4, max_points / 3);
  for (const auto* v : {&a, &b, &c}) {
    for (std::size_t i : MinMaxDecimate(*v, each)) s.insert(i);
  }
  return std::vector<std::size_t>(s.begin(), s.end());
}

// The smallest box holding every point the scene draws (x = E, y = N, z = h).
struct Bounds {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  void Add(double x, double y, double z) {
    const double p[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(p[a])) continue;
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
};

json PathLine(const char* name, const std::vector<double>& n, const std::vector<double>& e,
              const std::vector<double>& h, std::size_t max_points, json line, Bounds& bounds) {
  const auto idx = PathIndices(n, e, h, max_points);
  for (std::size_t i : idx) bounds.Add(e[i], n[i], h[i]);
  return {{"type", "scatter3d"},     {"mode", "lines"},         {"name", name},
          {"x", TypedArray(e, idx)}, {"y", TypedArray(n, idx)}, {"z", TypedArray(h, idx)},
          {"line", std::move(line)}};
}

// The start, and the end (the last finite sample: a diverged run may end in NaN) marked with the
// status if the run did not end well.
void EndMarkers(Figure& f, const std::vector<double>& n, const std::vector<double>& e,
                const std::vector<double>& h, const std::string& status) {
  const std::size_t rows = n.size();
  if (rows == 0) return;
  std::vector<Marker> ends = {{{n.front(), e.front(), h.front()}, "start"}};
  f.data.push_back(Markers3d(ends, "start", "circle", "#2ca02c", 5, false));
  const bool crashed = !status.empty() && !IsGoodStatus(status);
  std::size_t last = rows - 1;
  while (last > 0 && !(std::isfinite(n[last]) && std::isfinite(e[last]) && std::isfinite(h[last])))
    --last;
  std::vector<Marker> fin = {{{n[last], e[last], h[last]}, crashed ? status : "end"}};
  f.data.push_back(Markers3d(fin, crashed ? status : "end", crashed ? "x" : "square",
                             crashed ? kLimitColor : "#444", 5, crashed));
}

// The release points and the package's fall line to the ground (as Figure 3.9).
void ReleaseTraces(Figure& f, const std::vector<Marker>& releases) {
  if (releases.empty()) return;
  f.data.push_back(Markers3d(releases, "payload release", "diamond", "#d62728", 7, false));
  json x = json::array(), y = json::array(), z = json::array();
  for (const auto& m : releases) {
    x.insert(x.end(), {Round7(m.p.e), Round7(m.p.e), nullptr});
    y.insert(y.end(), {Round7(m.p.n), Round7(m.p.n), nullptr});
    z.insert(z.end(), {Round7(m.p.h), 0.0, nullptr});
  }
  f.data.push_back({{"type", "scatter3d"},
                    {"mode", "lines"},
                    {"name", "package drop"},
                    {"x", x},
                    {"y", y},
                    {"z", z},
                    {"hoverinfo", "skip"},
                    {"line", {{"color", "#d62728"}, {"dash", "dash"}, {"width", 3}}}});
}

// Equal scale on every axis, except that an axis the path barely uses (a climb straight up, a
// flight along one line) still gets a third of the widest span, so the scene never collapses.
void SceneLayout(Figure& f, Bounds bounds) {
  // The scene's markers and shapes are plain JSON arrays.
  for (const auto& tr : f.data) {
    if (!tr["x"].is_array()) continue;
    for (std::size_t k = 0; k < tr["x"].size(); ++k) {
      const auto at = [&](const char* axis) {
        const json& v = tr[axis][k];
        return v.is_number() ? v.get<double>() : std::nan("");
      };
      bounds.Add(at("x"), at("y"), at("z"));
    }
  }
  double* lo = bounds.lo;
  double* hi = bounds.hi;
  const char* names[3] = {"x", "y", "z"};
  double span[3], widest = 0;
  for (int a = 0; a < 3; ++a) {
    if (lo[a] > hi[a]) lo[a] = hi[a] = 0;
    span[a] = hi[a] - lo[a];
    widest = std::max(widest, span[a]);
  }
  if (widest <= 0) widest = 1;
  json ranges = json::array(), ratio = json::object();
  double padded[3], widest_padded = 0;
  for (int a = 0; a < 3; ++a) {
    padded[a] = 1.08 * std::max(span[a], widest / 3.0);
    widest_padded = std::max(widest_padded, padded[a]);
  }
  for (int a = 0; a < 3; ++a) {
    const double mid = 0.5 * (lo[a] + hi[a]);
    ranges.push_back({Round7(mid - padded[a] / 2), Round7(mid + padded[a] / 2)});
    ratio[names[a]] = Round7(padded[a] / widest_padded);
  }
  f.height_px = 620;
  f.layout = {
      {"height", f.height_px},
      {"margin", {{"l", 0}, {"r", 0}, {"t", 10}, {"b", 0}}},
      {"legend", {{"x", 0}, {"y", 1}}},
      {"scene",
       {{"aspectmode", "manual"},
        {"aspectratio", ratio},
        {"xaxis", {{"title", {{"text", "E [m]"}}}, {"zeroline", false}, {"range", ranges[0]}}},
        {"yaxis", {{"title", {{"text", "N [m]"}}}, {"zeroline", false}, {"range", ranges[1]}}},
        {"zaxis", {{"title", {{"text", "h [m]"}}}, {"zeroline", false}, {"range", ranges[2]}}},
        {"camera", {{"eye", {{"x", -1.0}, {"y", -1.2}, {"z", 0.65}}}}}}}};
}

// Decodes the time column and puts it under every time-series trace (at the rows given by the
// steps between them, or every row) before Plotly draws; Plotly decodes the other typed arrays.
constexpr const char* kRenderJs = R"js(
(function () {
  var root = document.documentElement;
  var figures = JSON.parse(document.getElementById('arclmi-figures').textContent);
  var types = {u1: Uint8Array, u2: Uint16Array, u4: Uint32Array, f4: Float32Array,
               f8: Float64Array};
  function decode(spec) {
    var text = atob(spec.bdata), bytes = new Uint8Array(text.length);
    for (var i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return new types[spec.dtype](bytes.buffer);
  }
  var t = decode(JSON.parse(document.getElementById('arclmi-time').textContent));
  figures.forEach(function (f) {
    f.data.forEach(function (trace) {
      if (trace.type !== 'scatter') return;
      if (trace.x_row_steps) {
        var steps = decode(trace.x_row_steps), x = new t.constructor(steps.length), row = 0;
        for (var k = 0; k < steps.length; ++k) { row += steps[k]; x[k] = t[row]; }
        trace.x = x;
        delete trace.x_row_steps;
      } else {
        trace.x = t;
      }
    });
  });
  var config = {responsive: true, displaylogo: false,
                toImageButtonOptions: {format: 'png', scale: 2}};
  Promise.all(figures.map(function (f) {
    return Plotly.newPlot(f.id, f.data, f.layout, config);
  })).then(function () {
    root.setAttribute('data-plots-rendered', String(figures.length));
  }, function (err) {
    root.setAttribute('data-plot-error', String(err));
    console.error('arclmi report: a plot failed: ' + err);
  });
})();
)js";

}  // namespace

Figure PathFigure(const PositionSeries& actual, const PositionSeries& desired,
                  const PathScene& scene, std::size_t max_points) {
  Figure f;
  f.id = "fig-path";
  const auto h = *HeightSeries(actual);
  const auto& n = actual.at('n');
  const auto& e = actual.at('e');
  Bounds bounds;
  f.data.push_back(
      PathLine("actual", n, e, h, max_points, {{"width", 5}, {"color", "#1f77b4"}}, bounds));
  if (desired.count('n') != 0 && desired.count('e') != 0 && HeightSeries(desired)) {
    f.data.push_back(PathLine("desired", desired.at('n'), desired.at('e'), *HeightSeries(desired),
                              max_points, {{"width", 3}, {"color", "#222222"}, {"dash", "dash"}},
                              bounds));
  }
  EndMarkers(f, n, e, h, scene.status);
  if (!scene.waypoints.empty())
    f.data.push_back(Markers3d(scene.waypoints, "waypoints", "diamond-open", "#9467bd", 6, true));
  ReleaseTraces(f, scene.releases);
  if (scene.building) f.data.push_back(Box3d(*scene.building));
  SceneLayout(f, bounds);
  return f;
}

std::string FiguresScript(const std::vector<Figure>& figures, const std::vector<double>& t) {
  json figs = json::array();
  for (const auto& f : figures)
    figs.push_back({{"id", f.id}, {"data", f.data}, {"layout", f.layout}});
  return "<script type=\"application/json\" id=\"arclmi-time\">" + TypedArray(t).dump() +
         "</script>\n<script type=\"application/json\" id=\"arclmi-figures\">" +
         ScriptSafe(figs.dump()) + "</script>\n<script>" + kRenderJs + "</script>\n";
}

}  // namespace arclmi::report::internal
