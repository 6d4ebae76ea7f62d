#include "arclmi/report/html_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>

#include <nlohmann/json.hpp>

#include "arclmi/report/input_file.hpp"
#include "arclmi/report/output_directory.hpp"
#include "html_page.hpp"

namespace arclmi::report {

namespace {

using internal::HtmlEscape;
using internal::ScriptSafe;

namespace fs = std::filesystem;
using nlohmann::json;

// ----------------------------------------------------------------------------------------------
// Column names

struct ColumnName {
  std::string name;
  std::string unit;                 // the suffix as written (e.g. "radps"); empty if none
  std::vector<std::string> tokens;  // the base, lower case, split at '_'
};

// Unit suffixes and how an axis shows them.
const std::map<std::string, std::string>& Units() {
  static const std::map<std::string, std::string> kUnits = {
      {"s", "s"},         {"m", "m"},           {"mps", "m/s"}, {"mps2", "m/s²"},   {"rad", "rad"},
      {"radps", "rad/s"}, {"radps2", "rad/s²"}, {"deg", "deg"}, {"degps", "deg/s"}, {"Nm", "N·m"},
      {"newton", "N"},    {"kg", "kg"},         {"rpm", "rpm"}, {"Hz", "Hz"},       {"pct", "%"}};
  return kUnits;
}

// "per_<unit>" (e.g. theta_hat_1_per_s2) is the reciprocal unit.
const std::map<std::string, std::string>& PerUnits() {
  static const std::map<std::string, std::string> kPer = {
      {"s", "1/s"}, {"s2", "1/s²"}, {"rad", "1/rad"}, {"m", "1/m"}, {"kg", "1/kg"}};
  return kPer;
}

std::string UnitLabel(const std::string& unit) {
  if (unit.empty()) return "-";
  if (unit.rfind("per_", 0) == 0) return PerUnits().at(unit.substr(4));
  return Units().at(unit);
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

ColumnName ParseColumn(const std::string& name) {
  ColumnName c;
  c.name = name;
  std::vector<std::string> raw;
  std::stringstream ss(name);
  std::string tok;
  while (std::getline(ss, tok, '_')) {
    if (!tok.empty()) raw.push_back(tok);
  }
  if (raw.size() >= 3 && raw[raw.size() - 2] == "per" && PerUnits().count(raw.back()) != 0) {
    c.unit = "per_" + raw.back();
    raw.resize(raw.size() - 2);
  } else if (raw.size() >= 2 && Units().count(raw.back()) != 0) {
    c.unit = raw.back();
    raw.pop_back();
  }
  for (auto& t : raw) c.tokens.push_back(Lower(t));
  return c;
}

bool Has(const ColumnName& c, std::initializer_list<std::string_view> words) {
  for (const auto& t : c.tokens) {
    for (auto w : words) {
      if (t == w) return true;
    }
  }
  return false;
}

bool FirstIs(const ColumnName& c, std::initializer_list<std::string_view> words) {
  if (c.tokens.empty()) return false;
  for (auto w : words) {
    if (c.tokens.front() == w) return true;
  }
  return false;
}

bool FirstMatches(const ColumnName& c, const char* pattern) {
  return !c.tokens.empty() && std::regex_match(c.tokens.front(), std::regex(pattern));
}

bool AnyMatches(const ColumnName& c, const char* pattern) {
  const std::regex re(pattern);
  return std::any_of(c.tokens.begin(), c.tokens.end(),
                     [&](const std::string& t) { return std::regex_match(t, re); });
}

constexpr std::string_view kDesiredWords[] = {
    "d", "des", "desired", "ref", "cmd", "sp", "setpoint", "target", "c", "command", "commanded"};

bool IsDesired(const ColumnName& c) {
  for (std::size_t i = 1; i < c.tokens.size(); ++i) {
    for (auto w : kDesiredWords) {
      if (c.tokens[i] == w) return true;
    }
  }
  return false;
}

char AxisOf(const std::string& t) {
  if (t == "n" || t == "north" || t == "x") return 'n';
  if (t == "e" || t == "east" || t == "y") return 'e';
  if (t == "h" || t == "alt" || t == "altitude" || t == "height") return 'h';
  if (t == "d" || t == "down" || t == "z") return 'd';
  return 0;
}

struct PositionColumn {
  char axis;  // 'n', 'e', 'h' or 'd'
  bool desired;
};

std::optional<PositionColumn> AsPosition(const ColumnName& c) {
  if (c.unit != "m") return std::nullopt;
  std::vector<std::string> rest;
  bool desired = false;
  for (const auto& t : c.tokens) {
    if (t == "p" || t == "pos" || t == "position") continue;
    if (t == "des" || t == "desired" || t == "ref" || t == "cmd" || t == "sp" || t == "setpoint" ||
        t == "target") {
      desired = true;
      continue;
    }
    rest.push_back(t);
  }
  if (rest.size() == 1 && AxisOf(rest[0]) != 0) return PositionColumn{AxisOf(rest[0]), desired};
  if (rest.size() == 2) {  // one of the two is the desired marker 'd'
    if (rest[1] == "d" && rest[0] != "d" && AxisOf(rest[0]) != 0)
      return PositionColumn{AxisOf(rest[0]), true};
    if (rest[0] == "d" && rest[1] != "d" && AxisOf(rest[1]) != 0)
      return PositionColumn{AxisOf(rest[1]), true};
  }
  return std::nullopt;
}

// ----------------------------------------------------------------------------------------------
// Sections, panels, traces

enum class Style { kSolid, kDashed, kLimit };

struct Trace {
  std::string label;
  std::vector<double> y;
  Style style = Style::kSolid;
};

struct Panel {
  std::string key;
  std::string y_title;
  std::vector<Trace> traces;
  std::optional<double> limit;  // drawn as a red dashed horizontal line
  std::string limit_label = "limit";
};

enum class Kind {
  kPosition,
  kErrors,
  kVelocity,
  kAttitude,
  kRates,
  kRotors,
  kWind,
  kMass,
  kEstimates,
  kControl,
  kDisturbance,
  kStates,
  kOther,
};

struct SectionInfo {
  const char* id;
  const char* title;
  const char* short_name;
};

SectionInfo Info(Kind k) {
  switch (k) {
    case Kind::kPosition:
      return {"position", "Position: actual and desired", "position"};
    case Kind::kErrors:
      return {"errors", "Errors and bounds", "error"};
    case Kind::kVelocity:
      return {"velocity", "Velocity", "velocity"};
    case Kind::kAttitude:
      return {"attitude", "Attitude: actual and commanded", "attitude"};
    case Kind::kRates:
      return {"rates", "Angular rates", "rate"};
    case Kind::kRotors:
      return {"rotors", "Rotor speeds", "rotor speed"};
    case Kind::kWind:
      return {"wind", "Wind", "wind"};
    case Kind::kMass:
      return {"mass", "Mass: true and estimated", "mass"};
    case Kind::kEstimates:
      return {"estimates", "Parameter estimates", "estimate"};
    case Kind::kControl:
      return {"control", "Control", "control"};
    case Kind::kDisturbance:
      return {"disturbance", "Disturbance", "disturbance"};
    case Kind::kStates:
      return {"states", "States and reference", "state"};
    case Kind::kOther:
      return {"other", "Other columns", "value"};
  }
  return {"other", "Other columns", "value"};
}

struct Placement {
  Kind kind;
  std::string panel_key;
  std::string panel_title;  // without the unit
  Style style = Style::kSolid;
  bool ratio = false;
};

std::string AngleName(const ColumnName& c) {
  if (Has(c, {"phi", "roll"})) return "roll φ";
  if (Has(c, {"theta", "pitch"})) return "pitch θ";
  return "yaw ψ";
}

Placement Classify(const ColumnName& c) {
  const std::string unit = c.unit;
  auto by_unit = [&](Kind k, Style s = Style::kSolid) {
    return Placement{k, unit, Info(k).short_name, s, false};
  };
  const Style desired_style = IsDesired(c) ? Style::kDashed : Style::kSolid;
  if (auto p = AsPosition(c)) {
    const std::string key(1, static_cast<char>(std::toupper(p->axis == 'd' ? 'h' : p->axis)));
    const std::string title = key == "H" ? "h" : key;
    return Placement{Kind::kPosition, key, title, p->desired ? Style::kDashed : Style::kSolid};
  }
  const bool error_word = Has(c, {"err", "error", "errors", "norm", "tilde", "bound"});
  // A qualified altitude (e.g. h_arc_lmi_m, one per controller in a comparison) joins the h panel.
  if (unit == "m" && !error_word && FirstIs(c, {"h", "alt", "altitude", "height"})) {
    return Placement{Kind::kPosition, "H", "h", desired_style};
  }
  if (Has(c, {"zpz", "lyapunov"})) {
    return Placement{Kind::kErrors, "lyapunov", "Lyapunov zᵀPz",
                     Has(c, {"bound"}) ? Style::kLimit : Style::kSolid};
  }
  if (error_word || FirstMatches(c, "[ze][0-9]+") || (FirstIs(c, {"e"}) && c.tokens.size() >= 2)) {
    return by_unit(Kind::kErrors, Has(c, {"bound"}) ? Style::kLimit : Style::kSolid);
  }
  if (FirstIs(c, {"v", "vel", "velocity"}) || (Has(c, {"dot"}) && (unit == "mps" || unit == "m"))) {
    return by_unit(Kind::kVelocity, desired_style);
  }
  const bool angle = Has(c, {"phi", "theta", "psi", "roll", "pitch", "yaw", "heading"});
  if (angle && (unit == "rad" || unit == "deg")) {
    const std::string name = AngleName(c);
    return Placement{Kind::kAttitude, name + unit, name, desired_style};
  }
  if (FirstIs(c, {"w"}) || Has(c, {"rate", "rates"}) ||
      (angle && (unit == "radps" || unit == "degps"))) {
    return by_unit(Kind::kRates, desired_style);
  }
  if (Has(c, {"omega", "rotor", "rotors", "motor", "motors"}) ||
      AnyMatches(c, "(omega|rotor|motor)[0-9]+")) {
    if (Has(c, {"ratio"})) {
      return Placement{Kind::kRotors, "ratio", "ratio to the limit", Style::kSolid, true};
    }
    return by_unit(Kind::kRotors, Has(c, {"max", "limit"}) ? Style::kLimit : desired_style);
  }
  if (Has(c, {"wind", "gust", "turb", "turbulence"})) return by_unit(Kind::kWind);
  if (Has(c, {"mass"})) {
    return by_unit(Kind::kMass, Has(c, {"hat", "est", "estimate", "estimated"}) ? Style::kSolid
                                                                                : Style::kDashed);
  }
  if (Has(c, {"hat", "est", "estimate", "estimated"})) {
    // One panel per estimate: their scales differ by orders of magnitude.
    return Placement{Kind::kEstimates, c.name, c.name, Style::kSolid};
  }
  if (FirstIs(c, {"u", "tau", "torque", "thrust", "force", "f", "rho"}))
    return by_unit(Kind::kControl, desired_style);
  if ((FirstIs(c, {"d", "dist", "disturbance", "delta"}) && unit != "m") ||
      Has(c, {"disturbance"})) {
    return by_unit(Kind::kDisturbance);
  }
  if (FirstMatches(c, "[xq][0-9]*(dot)?")) return by_unit(Kind::kStates, desired_style);
  return by_unit(Kind::kOther, desired_style);
}

// ----------------------------------------------------------------------------------------------
// Numbers

// 7 significant digits: enough for any plot, and keeps the page small.
double Round7(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 7);
  double out = v;
  std::from_chars(buf, r.ptr, out);
  return out;
}

std::string FormatNumber(double v, int digits = 6) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, digits);
  return std::string(buf, r.ptr);
}

json Values(const std::vector<double>& v, const std::vector<std::size_t>& idx, double scale = 1.0) {
  json a = json::array();
  for (std::size_t i : idx) {
    const double x = v[i] * scale;
    a.push_back(std::isfinite(x) ? json(Round7(x)) : json(nullptr));  // null: a gap in the line
  }
  return a;
}

// ----------------------------------------------------------------------------------------------
// The scene: waypoints, payload release, building, from summary.json and mission files

struct Point3 {
  double n, e, h;
};

struct Marker {
  Point3 p;
  std::string label;
};

struct Box {
  double n0, n1, e0, e1, h0, h1;
};

const json* Find(const json& j, std::initializer_list<const char*> keys) {
  if (!j.is_object()) return nullptr;
  for (const char* k : keys) {
    auto it = j.find(k);
    if (it != j.end() && !it->is_null()) return &*it;
  }
  return nullptr;
}

// First value under any of `keys`, searching nested objects breadth-first.
const json* FindDeep(const json& j, std::initializer_list<const char*> keys) {
  if (!j.is_object()) return nullptr;
  if (const json* v = Find(j, keys)) return v;
  for (const auto& [k, v] : j.items()) {
    if (v.is_object()) {
      if (const json* w = FindDeep(v, keys)) return w;
    }
  }
  return nullptr;
}

std::optional<double> Number(const json* j) {
  if (j != nullptr && j->is_number()) return j->get<double>();
  return std::nullopt;
}

// A point written as [N, E, h], or an object with N/E and h (or D) keys, or a nested position.
std::optional<Point3> AsPoint(const json& j) {
  if (j.is_array() && j.size() >= 2 && j.size() <= 3 &&
      std::all_of(j.begin(), j.end(), [](const json& x) { return x.is_number(); })) {
    return Point3{j[0].get<double>(), j[1].get<double>(), j.size() == 3 ? j[2].get<double>() : 0.0};
  }
  if (!j.is_object()) return std::nullopt;
  if (const json* ned = Find(j, {"p_N_m", "ned_m", "position_ned_m", "p_ned_m"})) {
    if (auto p = AsPoint(*ned)) return Point3{p->n, p->e, -p->h};
  }
  if (const json* pos = Find(j, {"position_m", "position", "p_m", "neh_m", "p"})) {
    if (auto p = AsPoint(*pos)) return p;
  }
  const auto n = Number(Find(j, {"n_m", "north_m", "n", "north", "N", "x_m"}));
  const auto e = Number(Find(j, {"e_m", "east_m", "e", "east", "E", "y_m"}));
  auto h = Number(Find(j, {"h_m", "alt_m", "altitude_m", "height_m", "h"}));
  if (!h) {
    if (auto d = Number(Find(j, {"d_m", "down_m", "D", "z_m"}))) h = -*d;
  }
  if (n && e) return Point3{*n, *e, h.value_or(0.0)};
  return std::nullopt;
}

std::string LabelOf(const json& j, const std::string& fallback) {
  if (j.is_object()) {
    if (const json* name = Find(j, {"name", "id", "label"})) {
      return name->is_string() ? name->get<std::string>() : name->dump();
    }
  }
  return fallback;
}

std::vector<Marker> Waypoints(const json& scene) {
  std::vector<Marker> out;
  const json* wps = FindDeep(scene, {"waypoints", "waypoints_m"});
  if (wps == nullptr || !wps->is_array()) return out;
  for (std::size_t i = 0; i < wps->size(); ++i) {
    if (auto p = AsPoint((*wps)[i]))
      out.push_back({*p, LabelOf((*wps)[i], "WP" + std::to_string(i + 1))});
  }
  return out;
}

struct TimedEvent {
  std::optional<double> t_s;
  std::optional<Point3> p;
  std::string label;
};

std::optional<double> TimeOf(const json& j) {
  return Number(Find(j, {"t_s", "time_s", "release_time_s", "release_t_s", "t"}));
}

std::vector<TimedEvent> Releases(const json& scene) {
  std::vector<TimedEvent> out;
  auto add = [&](const json& j, const std::string& label) {
    if (j.is_number()) {
      out.push_back({j.get<double>(), std::nullopt, label});
    } else if (j.is_object()) {
      out.push_back({TimeOf(j), AsPoint(j), LabelOf(j, label)});
    } else if (j.is_array()) {
      for (const auto& x : j) {
        if (x.is_object() || x.is_number())
          out.push_back({x.is_number() ? std::optional(x.get<double>()) : TimeOf(x),
                         x.is_object() ? AsPoint(x) : std::nullopt, label});
      }
    }
  };
  if (const json* r =
          FindDeep(scene, {"payload_release", "release", "payload_releases", "releases"})) {
    add(*r, "payload release");
  } else if (const json* t =
                 FindDeep(scene, {"release_time_s", "payload_release_time_s", "release_t_s"})) {
    add(*t, "payload release");
  }
  if (const json* events = FindDeep(scene, {"events"}); events != nullptr && events->is_array()) {
    for (const auto& ev : *events) {
      if (!ev.is_object()) continue;
      const json* type = Find(ev, {"type", "kind", "event", "name", "action"});
      if (type == nullptr || !type->is_string()) continue;
      const std::string s = Lower(type->get<std::string>());
      if (s.find("release") != std::string::npos || s.find("drop") != std::string::npos) {
        out.push_back({TimeOf(ev), AsPoint(ev), type->get<std::string>()});
      }
    }
  }
  // The same release may be in the summary and in the event list: keep the first.
  std::vector<TimedEvent> unique;
  for (const auto& e : out) {
    const bool dup = std::any_of(unique.begin(), unique.end(), [&](const TimedEvent& u) {
      return e.t_s && u.t_s && std::abs(*e.t_s - *u.t_s) < 1e-9;
    });
    if (!dup) unique.push_back(e);
  }
  return unique;
}

std::optional<Box> Building(const json& scene, std::string& note) {
  const json* b = FindDeep(scene, {"building", "buildings", "obstacle"});
  if (b == nullptr) return std::nullopt;
  if (b->is_array() && !b->empty()) b = &(*b)[0];
  if (!b->is_object()) {
    note = "summary has a building entry the report does not understand";
    return std::nullopt;
  }
  const json* lo = Find(*b, {"min_m", "min", "corner_min_m"});
  const json* hi = Find(*b, {"max_m", "max", "corner_max_m"});
  if (lo != nullptr && hi != nullptr) {
    auto p = AsPoint(*lo);
    auto q = AsPoint(*hi);
    if (p && q) return Box{p->n, q->n, p->e, q->e, p->h, q->h};
  }
  std::optional<Point3> c;
  if (const json* cj = Find(*b, {"center_m", "centre_m", "center", "centre"})) c = AsPoint(*cj);
  if (!c) c = AsPoint(*b);
  double ln = 0, le = 0, lh = 0;
  if (const json* s = Find(*b, {"size_m", "size", "dimensions_m"});
      s != nullptr && s->is_array() && s->size() == 3) {
    ln = (*s)[0].get<double>();
    le = (*s)[1].get<double>();
    lh = (*s)[2].get<double>();
  } else {
    ln = Number(Find(*b, {"length_m", "size_n_m", "length_n_m", "depth_m"})).value_or(0.0);
    le = Number(Find(*b, {"width_m", "size_e_m", "width_e_m"})).value_or(0.0);
    lh = Number(Find(*b, {"height_m", "size_h_m"})).value_or(0.0);
  }
  if (c && ln > 0 && le > 0 && lh > 0) {
    return Box{c->n - ln / 2, c->n + ln / 2, c->e - le / 2, c->e + le / 2, c->h, c->h + lh};
  }
  note = "summary has a building entry the report does not understand: " + b->dump();
  return std::nullopt;
}

std::optional<double> RotorLimit(const json& summary) {
  const std::regex re(
      "(omega|rotor_speed|rotor|motor_speed)_(max|limit)(_radps)?|.*rotor.*limit.*_radps");
  std::optional<double> found;
  std::function<void(const json&)> walk = [&](const json& j) {
    if (found || !j.is_object()) return;
    for (const auto& [k, v] : j.items()) {
      if (v.is_number() && std::regex_match(k, re)) {
        found = v.get<double>();
        return;
      }
    }
    for (const auto& [k, v] : j.items()) walk(v);
  };
  walk(summary);
  return found;
}

// ----------------------------------------------------------------------------------------------
// Figures (Plotly JSON)

struct Figure {
  std::string id;
  json data = json::array();
  json layout = json::object();
  double height_px = 0;
};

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

struct VerticalMark {
  double t_s;
  std::string label;
};

Figure TimeFigure(const std::string& id, const std::vector<Panel>& panels,
                  const std::vector<double>& t, const std::string& t_title,
                  const std::vector<VerticalMark>& marks, std::size_t max_points) {
  Figure f;
  f.id = id;
  const std::size_t k = panels.size();
  constexpr double kPanelPx = 210.0;
  constexpr double kMarginPx = 90.0;
  f.height_px = kMarginPx + kPanelPx * static_cast<double>(k);
  const double gap = k > 1 ? 0.06 : 0.0;
  const double h = (1.0 - gap * static_cast<double>(k - 1)) / static_cast<double>(k);
  json shapes = json::array();
  json annotations = json::array();
  for (std::size_t i = 0; i < k; ++i) {
    const std::string sfx = i == 0 ? "" : std::to_string(i + 1);
    const double top = 1.0 - static_cast<double>(i) * (h + gap);
    json yaxis = {{"domain", {std::max(0.0, top - h), top}},
                  {"title", {{"text", panels[i].y_title}}},
                  {"zeroline", false},
                  {"anchor", "x" + sfx}};
    json xaxis = {{"anchor", "y" + sfx}, {"showticklabels", i + 1 == k}};
    if (i > 0) xaxis["matches"] = "x";
    if (i + 1 == k) xaxis["title"] = {{"text", t_title}};
    f.layout["yaxis" + sfx] = yaxis;
    f.layout["xaxis" + sfx] = xaxis;
    for (const auto& tr : panels[i].traces) {
      const auto idx = MinMaxDecimate(tr.y, max_points);
      f.data.push_back({{"type", "scatter"},
                        {"mode", "lines"},
                        {"name", tr.label},
                        {"x", Values(t, idx)},
                        {"y", Values(tr.y, idx)},
                        {"xaxis", "x" + sfx},
                        {"yaxis", "y" + sfx},
                        {"line", Line(tr.style)}});
    }
    if (panels[i].limit) {
      shapes.push_back({{"type", "line"},
                        {"xref", "x" + sfx + " domain"},
                        {"x0", 0},
                        {"x1", 1},
                        {"yref", "y" + sfx},
                        {"y0", *panels[i].limit},
                        {"y1", *panels[i].limit},
                        {"line", {{"color", kLimitColor}, {"dash", "dot"}, {"width", 1.5}}}});
      annotations.push_back({{"xref", "x" + sfx + " domain"},
                             {"x", 1},
                             {"xanchor", "right"},
                             {"yref", "y" + sfx},
                             {"y", *panels[i].limit},
                             {"yanchor", "bottom"},
                             {"text", panels[i].limit_label + " " + FormatNumber(*panels[i].limit)},
                             {"showarrow", false},
                             {"font", {{"color", kLimitColor}, {"size", 11}}}});
    }
    for (const auto& m : marks) {
      shapes.push_back({{"type", "line"},
                        {"xref", "x" + sfx},
                        {"x0", m.t_s},
                        {"x1", m.t_s},
                        {"yref", "y" + sfx + " domain"},
                        {"y0", 0},
                        {"y1", 1},
                        {"line", {{"color", "#7f7f7f"}, {"dash", "dot"}, {"width", 1}}}});
      if (i == 0) {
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
  }
  f.layout["shapes"] = shapes;
  f.layout["annotations"] = annotations;
  f.layout["height"] = f.height_px;
  f.layout["margin"] = {{"l", 80}, {"r", 20}, {"t", 30}, {"b", 50}};
  f.layout["legend"] = {{"orientation", "v"}, {"x", 1.01}, {"y", 1}};
  f.layout["hovermode"] = "x unified";
  return f;
}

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

// ----------------------------------------------------------------------------------------------
// Summary table

bool IsScalar(const json& j) { return !j.is_object() && !j.is_array(); }

// Statuses of a run that ended as planned.
bool IsGoodStatus(const std::string& s) { return s == "completed" || s == "ok" || s == "success"; }

std::string ScalarText(const json& j) {
  if (j.is_string()) return HtmlEscape(j.get<std::string>());
  if (j.is_number_float()) return FormatNumber(j.get<double>());
  if (j.is_null()) return "null";
  return HtmlEscape(j.dump());
}

std::string JsonTable(const json& j, int depth);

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

std::string JsonTable(const json& j, int depth) {
  if (!j.is_object()) return ValueHtml(j, depth);
  std::ostringstream o;
  if (IsMatrix(j)) {
    std::vector<std::string> rows;
    std::set<std::string> seen;
    for (const auto& [k, v] : j.items()) {
      for (const auto& [k2, v2] : v.items()) {
        if (seen.insert(k2).second) rows.push_back(k2);
      }
    }
    o << "<table class=\"kv matrix\"><tr><th></th>";
    for (const auto& [k, v] : j.items()) o << "<th>" << HtmlEscape(k) << "</th>";
    o << "</tr>";
    for (const auto& r : rows) {
      o << "<tr><td class=\"k\">" << HtmlEscape(r) << "</td>";
      for (const auto& [k, v] : j.items()) {
        auto it = v.find(r);
        std::string cell;
        if (it != v.end() && it->is_object()) {
          cell = "<details><summary>" + std::to_string(it->size()) + " keys</summary>" +
                 JsonTable(*it, depth + 1) + "</details>";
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
  o << "<table class=\"kv\">";
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [k, v] : j.items()) {
      const bool simple = IsScalar(v) || (v.is_array() && v.size() <= 12 &&
                                          std::all_of(v.begin(), v.end(), IsScalar));
      if (simple != (pass == 0)) continue;
      std::string cls = "";
      if (k == "status" && v.is_string())
        cls = IsGoodStatus(v.get<std::string>()) ? " class=\"ok\"" : " class=\"bad\"";
      std::string cell;
      if (v.is_object() && !IsMatrix(v)) {
        cell = "<details><summary>" + std::to_string(v.size()) + " keys</summary>" +
               JsonTable(v, depth + 1) + "</details>";
      } else {
        cell = ValueHtml(v, depth);
      }
      o << "<tr><td class=\"k\">" << HtmlEscape(k) << "</td><td" << cls << ">" << cell
        << "</td></tr>";
    }
  }
  o << "</table>";
  return o.str();
}

// ----------------------------------------------------------------------------------------------
// The page

// The comparison table of `arclmi compare` (comparison.json, scenario/comparison.hpp): a row per
// flight linked to its report, the best value of each column in bold, and over several seeds
// the mean (worst) per controller. `sub_runs`: the run directories beside this report, to link a
// row to <controller>/ or seed-<N>/<controller>/.
std::string ComparisonHtml(const json& table, const json& sub_runs) {
  if (!table.is_object() || !table.contains("rows") || !table.contains("metrics")) return "";
  const json& metrics = table["metrics"];
  if (!metrics.is_array() || !table["rows"].is_array()) return "";
  auto has_sub = [&](const std::string& n) {
    return sub_runs.is_array() && std::find(sub_runs.begin(), sub_runs.end(), json(n)) != sub_runs.end();
  };
  auto cell = [](const json& v) {
    return v.is_number() ? FormatNumber(v.get<double>(), 4) : std::string("–");
  };
  auto heading = [](const json& m) {
    return HtmlEscape(m.value("label", m.value("key", "")) + " [" + m.value("unit", "-") + "]");
  };
  const bool seeded = table.contains("seeds");
  std::ostringstream o;
  o << "<section id=\"comparison\"><h2>Comparison</h2><div class=\"card\"><table class=\"stats\">"
    << "<tr><th>controller</th>" << (seeded ? "<th>seed</th>" : "") << "<th>status</th>";
  for (const json& m : metrics) o << "<th>" << heading(m) << "</th>";
  o << "</tr>";
  for (const json& row : table["rows"]) {
    const std::string controller = row.value("controller", "");
    std::string link;
    if (has_sub(controller)) {
      link = controller;
    } else if (seeded && row.contains("seed")) {
      const std::string group = "seed-" + row["seed"].dump();
      if (has_sub(group)) link = group + "/" + controller;
    }
    o << "<tr><td>"
      << (link.empty() ? HtmlEscape(controller)
                       : "<a href=\"" + HtmlEscape(link) + "/report.html\">" +
                             HtmlEscape(controller) + "</a>")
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
      o << "<td>" << (bold ? "<b>" + cell(v) + "</b>" : cell(v)) << "</td>";
    }
    o << "</tr>";
  }
  o << "</table><p class=\"note\">bold: the best" << (seeded ? " of its seed" : "")
    << " among the flights that ran to the end; hover a status for its reason.</p>";
  if (seeded && table.contains("aggregate") && table["aggregate"].is_array()) {
    o << "<table class=\"stats\"><tr><th>over the seeds: mean (worst)</th><th>ran to the end</th>"
      << "<th>completed</th>";
    for (const json& m : metrics) o << "<th>" << heading(m) << "</th>";
    o << "</tr>";
    for (const json& a : table["aggregate"]) {
      const std::string of = "/" + a.value("flights", json(0)).dump();
      o << "<tr><td>" << HtmlEscape(a.value("controller", "")) << "</td><td>"
        << a.value("ran_to_end", json(0)).dump() << of << "</td><td>"
        << a.value("completed", json(0)).dump() << of << "</td>";
      for (const json& m : metrics) {
        const std::string key = m.value("key", "");
        o << "<td>" << cell(a.value("mean", json::object()).value(key, json(nullptr))) << " ("
          << cell(a.value("worst", json::object()).value(key, json(nullptr))) << ")</td>";
      }
      o << "</tr>";
    }
    o << "</table>";
  }
  o << "</div></section>\n";
  return o.str();
}


constexpr const char* kRenderJs = R"js(
(function () {
  var root = document.documentElement;
  var figures = JSON.parse(document.getElementById('arclmi-figures').textContent);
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

std::string TitleFor(const json& summary, const std::string& fallback) {
  if (const json* name = Find(summary, {"mission", "scenario", "name", "run"});
      name != nullptr && name->is_string()) {
    return name->get<std::string>();
  }
  return fallback;
}

std::size_t TimeColumn(const std::vector<ColumnName>& cols, bool& found) {
  found = true;
  for (std::size_t j = 0; j < cols.size(); ++j) {
    if (cols[j].name == "t_s" || cols[j].name == "time_s") return j;
  }
  for (std::size_t j = 0; j < cols.size(); ++j) {
    if (cols[j].unit == "s") return j;
  }
  found = false;
  return 0;
}

// Rows of a small CSV side file as objects (numbers where a cell parses, strings otherwise); empty
// if the file is absent. Rows with the wrong number of cells are skipped: these files only add
// markers to the page.
json ReadSimpleCsv(const fs::path& path) {
  json rows = json::array();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return rows;
  std::ifstream in(path);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!l.empty() && l.back() == ',') cells.emplace_back();
    return cells;
  };
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) continue;
    json row = json::object();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      double v = 0;
      const auto r = std::from_chars(cells[k].data(), cells[k].data() + cells[k].size(), v);
      if (cells[k].empty()) {
        row[header[k]] = nullptr;
      } else if (r.ec == std::errc() && r.ptr == cells[k].data() + cells[k].size()) {
        row[header[k]] = v;
      } else {
        row[header[k]] = cells[k];
      }
    }
    rows.push_back(row);
  }
  return rows;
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
  std::vector<ColumnName> cols;
  for (const auto& c : log.columns()) cols.push_back(ParseColumn(c));
  const std::size_t rows = log.rows();

  bool has_time = false;
  const std::size_t jt = TimeColumn(cols, has_time);
  std::vector<double> t(rows);
  for (std::size_t i = 0; i < rows; ++i) t[i] = has_time ? log.Row(i)[jt] : static_cast<double>(i);
  const std::string t_title =
      has_time ? cols[jt].name + " [" + UnitLabel(cols[jt].unit) + "]" : "sample [-]";

  // Classify every column into a section and a panel.
  std::map<Kind, std::vector<Panel>> sections;
  std::map<char, std::vector<double>> pos_actual, pos_desired;
  for (std::size_t j = 0; j < cols.size(); ++j) {
    if (has_time && j == jt) continue;
    const ColumnName& c = cols[j];
    const Placement pl = Classify(c);
    std::vector<double> y = log.Column(c.name);
    if (auto p = AsPosition(c)) {
      auto& dst = p->desired ? pos_desired : pos_actual;
      if (dst.count(p->axis) == 0) dst[p->axis] = y;
      if (p->axis == 'd') {
        for (double& v : y) v = -v;  // plotted as height h = -d
      }
    }
    auto& panels = sections[pl.kind];
    auto it = std::find_if(panels.begin(), panels.end(),
                           [&](const Panel& p) { return p.key == pl.panel_key; });
    if (it == panels.end()) {
      Panel p;
      p.key = pl.panel_key;
      const std::string unit = pl.kind == Kind::kPosition ? "m" : UnitLabel(c.unit);
      p.y_title = pl.panel_title + " [" + unit + "]";
      if (pl.ratio) p.limit = 1.0;
      panels.push_back(std::move(p));
      it = std::prev(panels.end());
    }
    std::string label = c.name;
    if (pl.kind == Kind::kPosition && c.tokens.size() == 1 && c.tokens[0] == "d")
      label = "-" + c.name;
    it->traces.push_back({label, std::move(y), pl.style});
  }
  if (auto lim = RotorLimit(summary); lim && sections.count(Kind::kRotors) != 0) {
    for (auto& p : sections[Kind::kRotors]) {
      if (p.key == "radps") p.limit = *lim;
    }
  }
  // A panel with few traces is titled by their columns (e.g. "z1 [rad]", "norm_z, bound [-]").
  for (auto& [kind, panels] : sections) {
    if (kind == Kind::kPosition || kind == Kind::kAttitude) continue;
    for (auto& p : panels) {
      if (p.traces.size() > 3) continue;
      std::string names;
      std::string unit;
      for (const auto& tr : p.traces) {
        const ColumnName c = ParseColumn(tr.label);
        unit = c.unit;
        names += (names.empty() ? "" : ", ") +
                 c.name.substr(0, c.name.size() - (c.unit.empty() ? 0 : c.unit.size() + 1));
      }
      if (names.size() <= 32) p.y_title = names + " [" + UnitLabel(unit) + "]";
    }
  }
  // The thesis's claimed bound on the position error, where the summary gives one.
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
  // Position panels in N, E, h order.
  if (sections.count(Kind::kPosition) != 0) {
    auto& p = sections[Kind::kPosition];
    auto rank = [](const Panel& x) { return x.key == "N" ? 0 : x.key == "E" ? 1 : 2; };
    std::stable_sort(p.begin(), p.end(),
                     [&](const Panel& a, const Panel& b) { return rank(a) < rank(b); });
  }

  // Scene: waypoints, payload release, building.
  const std::vector<Marker> waypoints = Waypoints(scene);
  std::vector<TimedEvent> releases = Releases(scene);
  std::string building_note;
  const std::optional<Box> building = Building(scene, building_note);
  auto height_series =
      [&](const std::map<char, std::vector<double>>& m) -> std::optional<std::vector<double>> {
    if (m.count('h') != 0) return m.at('h');
    if (m.count('d') != 0) {
      std::vector<double> h = m.at('d');
      for (double& v : h) v = -v;
      return h;
    }
    return std::nullopt;
  };
  const bool has_path =
      pos_actual.count('n') != 0 && pos_actual.count('e') != 0 && height_series(pos_actual);
  auto position_at = [&](double ts) -> std::optional<Point3> {
    if (!has_path || rows == 0) return std::nullopt;
    const auto it = std::lower_bound(t.begin(), t.end(), ts);
    const std::size_t i = it == t.end() ? rows - 1 : static_cast<std::size_t>(it - t.begin());
    const auto h = *height_series(pos_actual);
    return Point3{pos_actual.at('n')[i], pos_actual.at('e')[i], h[i]};
  };
  std::vector<VerticalMark> marks;
  std::vector<Marker> release_markers;
  for (auto& r : releases) {
    if (r.t_s) marks.push_back({*r.t_s, r.label});
    if (!r.p && r.t_s) r.p = position_at(*r.t_s);
    if (r.p)
      release_markers.push_back(
          {*r.p, r.label + (r.t_s ? " at t = " + FormatNumber(*r.t_s) + " s" : "")});
  }
  std::string status;
  if (const json* s = Find(summary, {"status"}); s != nullptr && s->is_string())
    status = s->get<std::string>();

  std::vector<Figure> figures;
  std::ostringstream body;
  std::vector<std::pair<std::string, std::string>> nav;  // id, title

  // 3-D flight path.
  std::string path_html;
  if (has_path) {
    Figure f;
    f.id = "fig-path";
    const auto h = *height_series(pos_actual);
    const auto& n = pos_actual.at('n');
    const auto& e = pos_actual.at('e');
    auto path_indices = [&](const std::vector<double>& a, const std::vector<double>& b,
                            const std::vector<double>& c) {
      std::set<std::size_t> s;
      const std::size_t each = std::max<std::size_t>(4, max_points / 3);
      for (const auto* v : {&a, &b, &c}) {
        for (std::size_t i : MinMaxDecimate(*v, each)) s.insert(i);
      }
      return std::vector<std::size_t>(s.begin(), s.end());
    };
    const auto idx = path_indices(n, e, h);
    f.data.push_back({{"type", "scatter3d"},
                      {"mode", "lines"},
                      {"name", "actual"},
                      {"x", Values(e, idx)},
                      {"y", Values(n, idx)},
                      {"z", Values(h, idx)},
                      {"line", {{"width", 5}, {"color", "#1f77b4"}}}});
    if (pos_desired.count('n') != 0 && pos_desired.count('e') != 0 && height_series(pos_desired)) {
      const auto hd = *height_series(pos_desired);
      const auto& nd = pos_desired.at('n');
      const auto& ed = pos_desired.at('e');
      const auto idd = path_indices(nd, ed, hd);
      f.data.push_back({{"type", "scatter3d"},
                        {"mode", "lines"},
                        {"name", "desired"},
                        {"x", Values(ed, idd)},
                        {"y", Values(nd, idd)},
                        {"z", Values(hd, idd)},
                        {"line", {{"width", 3}, {"color", "#222222"}, {"dash", "dash"}}}});
    }
    if (rows > 0) {
      std::vector<Marker> ends = {{{n.front(), e.front(), h.front()}, "start"}};
      f.data.push_back(Markers3d(ends, "start", "circle", "#2ca02c", 5, false));
      const bool crashed = !status.empty() && !IsGoodStatus(status);
      // The last finite sample: a diverged run may end in NaN.
      std::size_t last = rows - 1;
      while (last > 0 &&
             !(std::isfinite(n[last]) && std::isfinite(e[last]) && std::isfinite(h[last])))
        --last;
      std::vector<Marker> fin = {{{n[last], e[last], h[last]}, crashed ? status : "end"}};
      f.data.push_back(Markers3d(fin, crashed ? status : "end", crashed ? "x" : "square",
                                 crashed ? kLimitColor : "#444", 5, crashed));
    }
    if (!waypoints.empty())
      f.data.push_back(Markers3d(waypoints, "waypoints", "diamond-open", "#9467bd", 6, true));
    if (!release_markers.empty()) {
      f.data.push_back(
          Markers3d(release_markers, "payload release", "diamond", "#d62728", 7, false));
      // The package's fall line to the ground (as Figure 3.9).
      json x = json::array(), y = json::array(), z = json::array();
      for (const auto& m : release_markers) {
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
    if (building) f.data.push_back(Box3d(*building));
    // Equal scale on every axis, except that an axis the path barely uses (a climb straight up, a
    // flight along one line) still gets a third of the widest span, so the scene never collapses.
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const auto& tr : f.data) {
      const char* keys[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        for (const auto& v : tr[keys[a]]) {
          if (!v.is_number()) continue;
          lo[a] = std::min(lo[a], v.get<double>());
          hi[a] = std::max(hi[a], v.get<double>());
        }
      }
    }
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
    const char* names[3] = {"x", "y", "z"};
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
    figures.push_back(f);
    path_html = "<div class=\"plot\" id=\"fig-path\" style=\"height:" + FormatNumber(f.height_px) +
                "px\"></div>";
    if (!building_note.empty())
      path_html += "<p class=\"note\">" + HtmlEscape(building_note) + "</p>";
  }

  // Time-series sections.
  const Kind order[] = {Kind::kPosition,  Kind::kErrors,  Kind::kVelocity,    Kind::kAttitude,
                        Kind::kRates,     Kind::kRotors,  Kind::kWind,        Kind::kMass,
                        Kind::kEstimates, Kind::kControl, Kind::kDisturbance, Kind::kStates,
                        Kind::kOther};
  for (Kind k : order) {
    auto it = sections.find(k);
    if (it == sections.end() || it->second.empty()) continue;
    const SectionInfo info = Info(k);
    Figure f = TimeFigure(std::string("fig-") + info.id, it->second, t, t_title, marks, max_points);
    figures.push_back(f);
    std::string title = info.title;
    if (k == Kind::kOther) title += " (not recognised by name; grouped by unit)";
    nav.emplace_back(info.id, info.title);
    body << "<section id=\"" << info.id << "\"><h2>" << HtmlEscape(title)
         << "</h2><div class=\"plot\" id=\"" << f.id
         << "\" style=\"height:" << FormatNumber(f.height_px) << "px\"></div></section>\n";
  }

  // Column statistics over every sample (not the decimated ones).
  std::ostringstream stats;
  stats << "<table class=\"stats\"><tr><th>column</th><th>unit</th><th>min</th><th>max</th><th>"
        << (has_time ? "at " + HtmlEscape(cols[jt].name) : std::string("at row"))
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
        t_hi = t[i];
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

  // Assemble the page.
  const std::string title = options.title.empty() ? TitleFor(summary, "run") : options.title;
  std::ostringstream o;
  o << internal::PageHead("arclmi report: " + title);
  o << "<h1>" << HtmlEscape(title) << "</h1>\n<p class=\"meta\">";
  const json* index_of = rows == 0 ? Find(scene, {"sub_runs"}) : nullptr;
  if (index_of != nullptr && index_of->is_array() && log.columns().size() <= 1) {
    o << "An index of " << index_of->size()
      << " runs (linked below); this directory has no log of its own.</p>\n";
  } else {
  o << rows << " samples";
  if (has_time && rows > 0) {
    o << " over " << HtmlEscape(cols[jt].name) << " = " << FormatNumber(t.front()) << " … "
      << FormatNumber(t.back()) << " s";
  }
  o << ", " << cols.size() << " columns. Traces longer than " << max_points
    << " samples are thinned keeping each interval's minimum and maximum; the column table below "
       "uses every "
       "sample.</p>\n";
  }
  if (!status.empty()) {
    std::string why;
    if (const json* r = Find(summary, {"reason", "status_reason", "message", "crash_reason"});
        r != nullptr) {
      why = r->is_string() ? r->get<std::string>() : r->dump();
    }
    if (auto ts = Number(Find(summary, {"crash_time_s", "stop_time_s", "end_time_s", "time_s"}));
        ts && !IsGoodStatus(status)) {
      why += (why.empty() ? "" : ", ") + std::string("at t = ") + FormatNumber(*ts) + " s";
    }
    o << "<div class=\"banner " << (IsGoodStatus(status) ? "ok" : "bad")
      << "\">status: " << HtmlEscape(status) << (why.empty() ? "" : " (" + HtmlEscape(why) + ")")
      << "</div>\n";
  }
  o << "<nav><a href=\"#summary\">summary</a>";
  if (Find(scene, {"comparison"}) != nullptr) o << "<a href=\"#comparison\">comparison</a>";
  if (has_path) o << "<a href=\"#path\">flight path</a>";
  for (const auto& [id, name] : nav)
    o << "<a href=\"#" << id << "\">" << HtmlEscape(name) << "</a>";
  o << "<a href=\"#columns\">columns</a></nav>\n";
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
  if (const json* table = Find(scene, {"comparison"}); table != nullptr) {
    const json* subs = Find(scene, {"sub_runs"});
    o << ComparisonHtml(*table, subs != nullptr ? *subs : json());
  }
  if (const json* subs = Find(scene, {"sub_runs"});
      subs != nullptr && subs->is_array() && !subs->empty()) {
    o << "<section id=\"runs\"><h2>Runs in this directory</h2><p>";
    for (const auto& sr : *subs) {
      const std::string name = sr.is_string() ? sr.get<std::string>() : sr.dump();
      o << "<a href=\"" << HtmlEscape(name) << "/report.html\">" << HtmlEscape(name) << "</a> ";
    }
    o << "</p></section>\n";
  }
  o << body.str();
  o << "<section id=\"columns\"><h2>Columns</h2><details open><summary class=\"note\">every column "
       "of log.csv"
       "</summary>"
    << stats.str() << "</details></section>\n";
  json figs = json::array();
  for (const auto& f : figures)
    figs.push_back({{"id", f.id}, {"data", f.data}, {"layout", f.layout}});
  o << "<script type=\"application/json\" id=\"arclmi-figures\">" << ScriptSafe(figs.dump())
    << "</script>\n";
  o << "<script>" << kRenderJs << "</script>\n</body></html>\n";
  return o.str();
}

fs::path WriteHtmlReport(const fs::path& run_dir, const HtmlReportOptions& options) {
  const fs::path log_path = run_dir / "log.csv";
  std::error_code ec;
  // Sub-runs (a comparison keeps one run directory per controller, or per seed).
  std::vector<std::string> subs;
  for (const auto& entry : fs::directory_iterator(run_dir, ec)) {
    if (entry.is_directory(ec) && fs::is_regular_file(entry.path() / "log.csv", ec)) {
      subs.push_back(entry.path().filename().string());
    }
  }
  std::sort(subs.begin(), subs.end());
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
  } else if (subs.empty()) {
    throw ReportIoError("no log.csv in " + run_dir.string() + " (looked for " + log_path.string() +
                        ") and no sub-directory with one");
  }  // else: an index page of the sub-runs
  auto read_json = [](const fs::path& p) -> json {
    std::error_code e2;
    if (!fs::exists(p, e2)) return nullptr;
    std::string text;
    try {
      text = ReadInputFile(p, kMaxReportJsonBytes);
    } catch (const InputFileError& e) {
      if (e.kind() == InputFileError::Kind::kTooLarge) throw ReportInputError(e.what());
      throw ReportIoError(e.what());
    }
    try {
      return json::parse(text);
    } catch (const json::parse_error& e) {
      throw ReportInputError(p.string() + ": not valid JSON: " + e.what());
    }
  };
  const json summary = read_json(run_dir / "summary.json");
  if (!summary.is_null() && !summary.is_object()) {
    throw ReportInputError((run_dir / "summary.json").string() +
                           ": expected a JSON object of the run's results, found " +
                           std::string(summary.type_name()));
  }
  json scene = summary.is_object() ? summary : json::object();
  if (const json table = read_json(run_dir / "comparison.json"); table.is_object())
    scene["comparison"] = table;
  for (const char* extra : {"mission.json", "events.json"}) {
    const json j = read_json(run_dir / extra);
    if (j.is_object()) {
      for (const auto& [k, v] : j.items()) scene[k] = v;
    } else if (j.is_array() && std::string(extra) == "events.json") {
      scene["events"] = j;
    }
  }
  // The mission runner's side files: waypoints.csv (index,n_m,e_m,h_m,hold_s,release_payload) and
  // events.csv (t_s,event,...).
  const json wp_rows = ReadSimpleCsv(run_dir / "waypoints.csv");
  if (!wp_rows.empty() && !scene.contains("waypoints")) {
    json wps = json::array();
    for (json w : wp_rows) {
      const std::string index = w.contains("index") && w["index"].is_number()
                                    ? std::to_string(std::llround(w["index"].get<double>()))
                                    : std::to_string(wps.size());
      w["name"] = "WP" + index + (w.value("release_payload", 0.0) == 1.0 ? " (release)" : "");
      wps.push_back(w);
    }
    scene["waypoints"] = wps;
  }
  for (const json& e : ReadSimpleCsv(run_dir / "events.csv")) {
    if (!scene.contains("events") || !scene["events"].is_array()) scene["events"] = json::array();
    scene["events"].push_back(e);
  }
  if (!subs.empty()) scene["sub_runs"] = subs;
  HtmlReportOptions opts = options;
  if (opts.title.empty()) {
    // A staged run directory is ".<name>.partial-...": title it by <name>.
    const std::string name = ResultName(run_dir);
    opts.title = TitleFor(summary, name);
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
