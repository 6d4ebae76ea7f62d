// What every report.html page shares (html_page.hpp).
#include "html_page.hpp"

#include <charconv>
#include <cmath>

namespace arclmi::report::internal {
namespace {

constexpr const char* kCss = R"css(
:root { --fg:#1d232a; --muted:#5b6670; --line:#d9dee3; --bad:#b3261e; --ok:#1e7d32; }
* { box-sizing: border-box; }
body { font-family: system-ui, -apple-system, "Segoe UI", "Liberation Sans", Arial, sans-serif; color: var(--fg);
       margin: 0; padding: 16px 24px 40px; background: #fafbfc; }
h1 { font-size: 22px; margin: 0 0 4px; }
h2 { font-size: 17px; margin: 26px 0 8px; border-bottom: 1px solid var(--line); padding-bottom: 4px; }
.meta { color: var(--muted); font-size: 13px; margin: 0 0 10px; }
nav { font-size: 13px; margin: 6px 0 0; }
nav a { margin-right: 12px; color: #1f5fa8; text-decoration: none; }
.banner { padding: 10px 14px; border-radius: 6px; margin: 10px 0; font-weight: 600; }
.banner.bad { background: #fdecea; color: var(--bad); border: 1px solid #f3b8b3; }
.banner.ok { background: #e8f5e9; color: var(--ok); border: 1px solid #b7dfb9; }
.top { display: grid; grid-template-columns: minmax(320px, 1fr) 2.2fr; gap: 18px; align-items: start; }
.top.single { grid-template-columns: 1fr; }
.card { background: #fff; border: 1px solid var(--line); border-radius: 6px; padding: 8px 10px; overflow: auto; }
details > summary { cursor: pointer; color: #1f5fa8; }
table.kv { border-collapse: collapse; font-size: 13px; width: 100%; }
table.kv td, table.kv th { border-bottom: 1px solid #eef0f2; padding: 3px 6px; text-align: left; vertical-align: top; }
table.kv td.k { color: var(--muted); white-space: nowrap; }
table.kv table.kv { margin: 0; }
td.ok { color: var(--ok); font-weight: 600; } td.bad { color: var(--bad); font-weight: 600; }
table.stats { border-collapse: collapse; font-size: 12px; font-variant-numeric: tabular-nums; }
table.stats td, table.stats th { border-bottom: 1px solid #eef0f2; padding: 2px 10px; text-align: right; }
table.stats td:first-child, table.stats th:first-child { text-align: left; }
.plot { background: #fff; border: 1px solid var(--line); border-radius: 6px; margin: 6px 0; }
.note { color: var(--muted); font-size: 12px; }
pre { font-size: 12px; max-height: 300px; overflow: auto; }
)css";

}  // namespace

std::string FormatNumber(double v, int digits) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, digits);
  return std::string(buf, r.ptr);
}

std::string HtmlEscape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string ScriptSafe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && (s[i + 1] == '/' || s[i + 1] == '!')) {
      out += "\\u003c";
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string PageHead(const std::string& title, std::span<const std::string_view> plotly,
                     std::string_view extra_css) {
  std::string o =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<meta name=\"generator\" content=\"arclmi report\">\n<title>";
  o += HtmlEscape(title);
  o += "</title>\n<style>";
  o += kCss;
  o += extra_css;
  o += "</style>\n<script>";
  for (std::string_view chunk : plotly) o += chunk;
  o += "</script>\n</head>\n<body>\n";
  return o;
}

}  // namespace arclmi::report::internal
