#pragma once
// What every report.html page shares (internal to arclmi_report): escaping, the house style sheet
// and the page head with Plotly inlined, so a page opens offline.
#include <span>
#include <string>
#include <string_view>

namespace arclmi::report::internal {

// Generated at build time from the npm packages' partial bundles (cmake/EmbedFile.cmake):
// node_modules/plotly.js-gl3d-dist-min/plotly-gl3d.min.js (scatter, scatter3d, mesh3d, ...) and
// node_modules/plotly.js-cartesian-dist-min/plotly-cartesian.min.js (scatter, heatmap, ...).
std::span<const std::string_view> PlotlyGl3dJs();
std::span<const std::string_view> PlotlyCartesianJs();

/// `v` with `digits` significant digits (shortest form); NaN, inf, -inf as such.
[[nodiscard]] std::string FormatNumber(double v, int digits = 6);
/// Text for HTML: & < > " escaped.
[[nodiscard]] std::string HtmlEscape(std::string_view s);
/// JSON placed inside <script>: "</" and "<!" would end the element.
[[nodiscard]] std::string ScriptSafe(const std::string& s);
/// The page up to and including <body>: charset, viewport, generator, `title`, the style sheet
/// (plus `extra_css`) and the Plotly bundle `plotly` (PlotlyGl3dJs() or PlotlyCartesianJs()).
[[nodiscard]] std::string PageHead(const std::string& title,
                                   std::span<const std::string_view> plotly,
                                   std::string_view extra_css = {});

}  // namespace arclmi::report::internal
