#pragma once
// What every report.html page shares (internal to arclmi_report): escaping, the house style sheet
// and the page head with Plotly inlined, so a page opens offline.
#include <span>
#include <string>
#include <string_view>

namespace arclmi::report::internal {

// Generated at build time from node_modules/plotly.js-dist-min/plotly.min.js
// (cmake/EmbedFile.cmake).
std::span<const std::string_view> PlotlyJs();

/// `v` with `digits` significant digits (shortest form); NaN, inf, -inf as such.
[[nodiscard]] std::string FormatNumber(double v, int digits = 6);
/// Text for HTML: & < > " escaped.
[[nodiscard]] std::string HtmlEscape(std::string_view s);
/// JSON placed inside <script>: "</" and "<!" would end the element.
[[nodiscard]] std::string ScriptSafe(const std::string& s);
/// The page up to and including <body>: charset, viewport, generator, `title`, the style sheet
/// (plus `extra_css`) and Plotly.
[[nodiscard]] std::string PageHead(const std::string& title, std::string_view extra_css = {});

}  // namespace arclmi::report::internal
