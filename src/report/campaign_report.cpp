// A campaign's report.html (include/arclmi/report/campaign_report.hpp).
#include "arclmi/report/campaign_report.hpp"

#include <cmath>
#include <sstream>

#include "html_page.hpp"

namespace arclmi::report {
namespace {

using internal::HtmlEscape;
using internal::ScriptSafe;
using nlohmann::json;

// Rows of the cell table at most (the heat maps show every cell).
constexpr std::size_t kMaxCellRows = 300;

// The metrics the tables show (the selectors offer every metric).
constexpr const char* kTableMetrics[] = {"max_position_error_m", "rms_position_error_m",
                                         "max_altitude_error_m", "max_rotor_speed_ratio",
                                         "max_tilt_deg"};

std::string Num(const json& v, int digits = 4) {
  return v.is_number() ? internal::FormatNumber(v.get<double>(), digits) : "–";
}

std::string Percent(const json& fraction) {
  if (!fraction.is_number()) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * fraction.get<double>());
  return buf;
}

// "12.5 % [8.1, 18.6]": a fraction with its Wilson interval.
std::string WithInterval(const json& outcome) {
  const json& w = outcome.at("wilson95");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f %% [%.1f, %.1f]",
                100.0 * outcome.at("fraction").get<double>(), 100.0 * w.at(0).get<double>(),
                100.0 * w.at(1).get<double>());
  return buf;
}

std::string OutcomeTable(const json& s) {
  std::ostringstream o;
  o << "<table class=\"stats\"><tr><th>controller</th><th>runs</th>";
  for (const json& name : s.at("outcomes"))
    o << "<th>" << HtmlEscape(name.get<std::string>()) << "</th>";
  o << "<th>outside bound (2.40)</th></tr>";
  for (const auto& [controller, g] : s.at("overall").items()) {
    o << "<tr><td>" << HtmlEscape(controller) << "</td><td>" << g.at("runs").get<std::uint64_t>()
      << "</td>";
    for (const json& name : s.at("outcomes")) {
      const json& out = g.at("outcomes").at(name.get<std::string>());
      o << "<td>" << out.at("count").get<std::uint64_t>() << " · " << WithInterval(out) << "</td>";
    }
    if (const auto b = g.find("certified_bound"); b != g.end()) {
      o << "<td>" << b->at("runs_outside").get<std::uint64_t>() << " of "
        << b->at("runs_checked").get<std::uint64_t>() << " · " << WithInterval(*b) << "</td>";
    } else {
      o << "<td>–</td>";
    }
    o << "</tr>";
  }
  o << "</table><p class=\"note\">count · fraction [Wilson 95 % interval]; outside bound (2.40): "
       "runs whose tracking error ||z|| left the certified bound in some ARC-LMI channel (roll, "
       "pitch, yaw, altitude), – for a controller that certifies none</p>";
  return o.str();
}

std::string MetricTable(const json& s) {
  std::ostringstream o;
  o << "<table class=\"stats\"><tr><th>controller</th><th>metric</th><th>runs</th><th>min</th>"
       "<th>median</th><th>p95</th><th>max</th></tr>";
  for (const auto& [controller, g] : s.at("overall").items()) {
    for (const char* m : kTableMetrics) {
      if (!g.at("metrics").contains(m)) continue;
      const json& v = g.at("metrics").at(m);
      o << "<tr><td>" << HtmlEscape(controller) << "</td><td>" << m << "</td><td>"
        << v.at("count").get<std::uint64_t>() << "</td><td>" << Num(v.at("min")) << "</td><td>"
        << Num(v.at("median")) << "</td><td>" << Num(v.at("p95")) << "</td><td>" << Num(v.at("max"))
        << "</td></tr>";
    }
  }
  o << "</table><p class=\"note\">over the runs that ran to the end (completed or unfinished)</p>";
  return o.str();
}

std::string KeptTable(const json& data) {
  const json& kept = data.at("kept");
  if (kept.empty()) return "<p class=\"note\">no run kept</p>";
  std::ostringstream o;
  o << "<table class=\"stats\"><tr><th>run</th><th>why</th><th>controller</th><th>outcome</th>"
       "<th>max_position_error_m</th><th>max_tilt_deg</th><th>time_s</th></tr>";
  for (const json& k : kept) {
    const std::string dir = k.at("dir").get<std::string>();
    const std::string outcome = k.at("outcome").get<std::string>();
    const bool bad = outcome != "completed" && outcome != "unfinished";
    o << "<tr><td><a href=\"" << HtmlEscape(dir) << "/report.html\">"
      << k.at("run").get<std::uint64_t>() << "</a></td><td>"
      << HtmlEscape(k.at("why").get<std::string>()) << "</td><td>"
      << HtmlEscape(k.at("controller").get<std::string>()) << "</td><td"
      << (bad ? " class=\"bad\"" : "") << ">" << HtmlEscape(outcome) << "</td><td>"
      << Num(k.at("metrics").at("max_position_error_m")) << "</td><td>"
      << Num(k.at("metrics").at("max_tilt_deg")) << "</td><td>" << Num(k.at("metrics").at("time_s"))
      << "</td></tr>";
  }
  o << "</table><p class=\"note\">each kept run's directory holds its complete mission file "
       "(mission.yaml), its log and its own report</p>";
  return o.str();
}

std::string CellTable(const json& s) {
  std::ostringstream o;
  const json& cells = s.at("cells");
  o << "<table class=\"stats\"><tr><th>cell</th>";
  for (const json& g : s.at("grid"))
    o << "<th>" << HtmlEscape(g.at("key").get<std::string>()) << "</th>";
  o << "<th>controller</th><th>runs</th><th>completed</th><th>unfinished</th><th>crashed</th>"
       "<th>median max_position_error_m</th></tr>";
  std::size_t rows = 0;
  for (const json& c : cells) {
    for (const auto& [controller, g] : c.at("controllers").items()) {
      if (rows++ >= kMaxCellRows) continue;
      o << "<tr><td>" << c.at("cell").get<std::uint64_t>() << "</td>";
      for (const json& g2 : s.at("grid")) {
        const json& v = c.at("values").at(g2.at("key").get<std::string>());
        o << "<td>" << HtmlEscape(v.is_string() ? v.get<std::string>() : Num(v, 6)) << "</td>";
      }
      const json& m = g.at("metrics");
      o << "<td>" << HtmlEscape(controller) << "</td><td>" << g.at("runs").get<std::uint64_t>()
        << "</td><td>" << Percent(g.at("outcomes").at("completed").at("fraction")) << "</td><td>"
        << Percent(g.at("outcomes").at("unfinished").at("fraction")) << "</td><td>"
        << Percent(g.at("outcomes").at("crashed").at("fraction")) << "</td><td>"
        << (m.contains("max_position_error_m") ? Num(m.at("max_position_error_m").at("median"))
                                               : "–")
        << "</td></tr>";
    }
  }
  o << "</table>";
  if (rows > kMaxCellRows) {
    o << "<p class=\"note\">the first " << kMaxCellRows << " of " << rows
      << " rows; campaign.json has every cell</p>";
  }
  return o.str();
}

constexpr const char* kExtraCss = R"css(
.controls { font-size: 13px; margin: 4px 0 6px; }
.controls label { margin-right: 14px; }
.controls select { font-size: 13px; }
table.stats td.bad { color: var(--bad); font-weight: 600; }
)css";

// Draws the figures from the embedded data and redraws one when its selectors change.
constexpr const char* kCampaignJs = R"js(
(function () {
  var root = document.documentElement;
  var S = JSON.parse(document.getElementById('arclmi-campaign').textContent);
  var D = JSON.parse(document.getElementById('arclmi-campaign-data').textContent);
  var config = {responsive: true, displaylogo: false, toImageButtonOptions: {format: 'png', scale: 2}};
  var colors = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2'];
  function el(id) { return document.getElementById(id); }
  function fill(id, options) {
    var s = el(id);
    if (!s) return;
    options.forEach(function (o) {
      var opt = document.createElement('option');
      opt.value = o[0]; opt.textContent = o[1]; s.appendChild(opt);
    });
  }
  function text(v) { return typeof v === 'string' ? v : JSON.stringify(v); }
  var controllers = S.controllers;
  var metricOptions = S.metrics.map(function (m) { return [m, m]; });
  var draws = [];
  var good = [[0, '#b3261e'], [0.5, '#f2c94c'], [1, '#1e7d32']];  // completed: 1 is green
  var bad = [[0, '#1e7d32'], [0.5, '#f2c94c'], [1, '#b3261e']];   // crashed, failed: 1 is red

  if (D.heatmaps.length > 0) {
    fill('hm-pair', D.heatmaps.map(function (h, i) {
      return [String(i), h.y_key === null ? h.x_key : h.x_key + ' × ' + h.y_key];
    }));
    fill('hm-controller', controllers.map(function (c) { return [c, c]; }));
    fill('hm-quantity', [['completed', 'completed fraction'], ['unfinished', 'unfinished fraction'],
                         ['crashed', 'crashed fraction'],
                         ['failed', 'failed fraction (not run to the end)']].concat(
      S.metrics.map(function (m) { return ['median:' + m, 'median ' + m]; })));
    var drawHeatmap = function () {
      var h = D.heatmaps[Number(el('hm-pair').value)];
      var c = h.controllers[el('hm-controller').value];
      var q = el('hm-quantity').value;
      var fraction = q.indexOf('median:') !== 0;
      var z = fraction ? c[q] : c.median[q.slice(7)];
      if (!z) z = c.runs.map(function (row) { return row.map(function () { return null; }); });
      var y = h.y_key === null ? [''] : h.y_values.map(text);
      var trace = {type: 'heatmap', x: h.x_values.map(text), y: y, z: z, customdata: c.runs,
                   hovertemplate: h.x_key + ' = %{x}' + (h.y_key === null ? '' : '<br>' + h.y_key + ' = %{y}') +
                                  '<br>%{z}<br>runs: %{customdata}<extra></extra>',
                   colorscale: q === 'completed' ? good : (fraction ? bad : 'Viridis'),
                   zmin: fraction ? 0 : undefined, zmax: fraction ? 1 : undefined};
      var layout = {margin: {t: 30, l: 90, r: 20, b: 60}, height: 460,
                    title: {text: (fraction ? q + ' fraction' : q.slice(7) + ' (median)') + ', ' +
                                  el('hm-controller').value, font: {size: 14}},
                    xaxis: {title: h.x_key, type: 'category'},
                    yaxis: {title: h.y_key === null ? '' : h.y_key, type: 'category'}};
      return Plotly.react('fig-heatmap', [trace], layout, config);
    };
    ['hm-pair', 'hm-controller', 'hm-quantity'].forEach(function (id) { el(id).onchange = drawHeatmap; });
    draws.push(drawHeatmap);
  }

  fill('cdf-metric', metricOptions);
  var drawCdf = function () {
    var m = el('cdf-metric').value;
    var traces = controllers.map(function (c, i) {
      var d = (D.cdfs[c] || {})[m];
      return {type: 'scatter', mode: 'lines', line: {shape: 'hv', color: colors[i % colors.length]},
              name: c + (d ? ' (' + d.runs + ' runs)' : ' (none)'),
              x: d ? d.x : [], y: d ? d.y : []};
    });
    return Plotly.react('fig-cdf', traces, {margin: {t: 20, l: 60, r: 20, b: 50}, height: 400,
      xaxis: {title: m}, yaxis: {title: 'fraction of runs ≤ x', range: [0, 1.02]}}, config);
  };
  el('cdf-metric').onchange = drawCdf;
  draws.push(drawCdf);

  if (D.x_keys.length > 0) {
    fill('sc-x', D.x_keys.map(function (k) { return [k, k]; }));
    fill('sc-metric', metricOptions);
    var drawScatter = function () {
      var xk = el('sc-x').value, m = el('sc-metric').value;
      var traces = controllers.map(function (c, i) {
        var d = D.scatter[c];
        return {type: 'scatter', mode: 'markers', name: c,
                x: (d.x || {})[xk] || [], y: (d.metrics || {})[m] || [],
                text: d.run.map(function (r, j) { return 'run ' + r + ' (' + d.outcome[j] + ')'; }),
                marker: {color: colors[i % colors.length], size: 6, opacity: 0.75,
                         symbol: d.outcome.map(function (o) {
                           return o === 'completed' || o === 'unfinished' ? 'circle' : 'x';
                         })}};
      });
      return Plotly.react('fig-scatter', traces, {margin: {t: 20, l: 60, r: 20, b: 50}, height: 420,
        xaxis: {title: xk}, yaxis: {title: m}}, config);
    };
    ['sc-x', 'sc-metric'].forEach(function (id) { el(id).onchange = drawScatter; });
    draws.push(drawScatter);
  }

  Promise.all(draws.map(function (f) { return f(); })).then(function () {
    root.setAttribute('data-plots-rendered', String(draws.length));
  }, function (err) {
    root.setAttribute('data-plot-error', String(err));
    console.error('arclmi campaign report: a plot failed: ' + err);
  });
})();
)js";

// The heading and the line under it: the mission, the runs, the grid and the drawn keys.
std::string CampaignHeading(const json& s) {
  const std::string name = s.value("campaign", std::string("campaign"));
  std::ostringstream o;
  o << "<h1>campaign: " << HtmlEscape(name) << "</h1>\n<p class=\"meta\">";
  if (!s.value("description", std::string()).empty())
    o << HtmlEscape(s.at("description").get<std::string>()) << "<br>";
  o << "mission " << HtmlEscape(s.value("mission", std::string())) << ", "
    << s.at("runs").get<std::uint64_t>() << " runs (" << s.at("cells").size() << " grid cells × "
    << s.at("runs_per_cell").get<std::uint64_t>() << " draws × " << s.at("controllers").size()
    << " controllers), master seed " << s.at("seed").get<std::uint64_t>();
  if (!s.at("grid").empty()) {
    o << "; grid:";
    for (const json& g : s.at("grid")) o << " " << HtmlEscape(g.at("key").get<std::string>());
  }
  if (!s.at("vary").empty()) {
    o << "; drawn:";
    for (const json& v : s.at("vary")) {
      o << " " << HtmlEscape(v.at("key").get<std::string>()) << " ("
        << HtmlEscape(v.at("distribution").get<std::string>()) << ")";
    }
  }
  o << "</p>\n";
  return o.str();
}

}  // namespace

std::string RenderCampaignReport(const json& s, const json& data) {
  const std::string name = s.value("campaign", std::string("campaign"));
  std::ostringstream o;
  o << internal::PageHead("arclmi campaign: " + name, internal::PlotlyCartesianJs(), kExtraCss);
  o << CampaignHeading(s);
  const bool any_heatmap = !data.at("heatmaps").empty(), any_x = !data.at("x_keys").empty();
  o << "<nav><a href=\"#outcomes\">outcomes</a>"
    << (any_heatmap ? "<a href=\"#envelope\">envelope</a>" : "")
    << "<a href=\"#cdf\">distributions</a>"
    << (any_x ? "<a href=\"#scatter\">against the values</a>" : "")
    << "<a href=\"#kept\">kept runs</a><a href=\"#cells\">cells</a></nav>\n";

  o << "<section id=\"outcomes\"><h2>Outcomes</h2><div class=\"card\">" << OutcomeTable(s)
    << MetricTable(s) << "</div></section>\n";
  if (any_heatmap) {
    o << "<section id=\"envelope\"><h2>The envelope</h2><div class=\"controls\">"
         "<label>grid keys <select id=\"hm-pair\"></select></label>"
         "<label>controller <select id=\"hm-controller\"></select></label>"
         "<label>shows <select id=\"hm-quantity\"></select></label></div>"
         "<div class=\"plot\" id=\"fig-heatmap\"></div><p class=\"note\">each square pools the "
         "runs of its two values over the other grid keys</p></section>\n";
  }
  o << "<section id=\"cdf\"><h2>Distributions</h2><div class=\"controls\"><label>metric <select "
       "id=\"cdf-metric\"></select></label></div><div class=\"plot\" id=\"fig-cdf\"></div>"
       "<p class=\"note\">empirical CDF over the runs that ran to the end</p></section>\n";
  if (any_x) {
    o << "<section id=\"scatter\"><h2>Metric against a grid or drawn value</h2><div "
         "class=\"controls\"><label>x <select id=\"sc-x\"></select></label><label>metric <select "
         "id=\"sc-metric\"></select></label></div><div class=\"plot\" id=\"fig-scatter\"></div>"
         "<p class=\"note\">a point per run (at most 4000 per controller, evenly by run id); x: a "
         "run that did not run to the end</p></section>\n";
  }
  o << "<section id=\"kept\"><h2>Kept runs</h2><div class=\"card\">" << KeptTable(data)
    << "</div></section>\n";
  o << "<section id=\"cells\"><h2>Grid cells</h2><div class=\"card\">" << CellTable(s)
    << "</div></section>\n";
  o << "<script type=\"application/json\" id=\"arclmi-campaign\">" << ScriptSafe(s.dump())
    << "</script>\n<script type=\"application/json\" id=\"arclmi-campaign-data\">"
    << ScriptSafe(data.dump()) << "</script>\n<script>" << kCampaignJs
    << "</script>\n</body></html>\n";
  return o.str();
}

}  // namespace arclmi::report
