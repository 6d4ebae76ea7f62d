// The run report's reading of log.csv's columns (report_columns.hpp).
#include "report_columns.hpp"

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>
#include <string_view>

namespace arclmi::report::internal {
namespace {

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

}  // namespace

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

namespace {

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

}  // namespace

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

namespace {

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

Placement ByUnit(const ColumnName& c, Kind k, Style s = Style::kSolid) {
  return Placement{k, c.unit, Info(k).short_name, s, false};
}

// Position, errors, velocity, attitude and rates: the columns of the motion and its tracking.
std::optional<Placement> ClassifyMotion(const ColumnName& c, Style desired_style) {
  const std::string& unit = c.unit;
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
    return ByUnit(c, Kind::kErrors, Has(c, {"bound"}) ? Style::kLimit : Style::kSolid);
  }
  if (FirstIs(c, {"v", "vel", "velocity"}) || (Has(c, {"dot"}) && (unit == "mps" || unit == "m"))) {
    return ByUnit(c, Kind::kVelocity, desired_style);
  }
  const bool angle = Has(c, {"phi", "theta", "psi", "roll", "pitch", "yaw", "heading"});
  if (angle && (unit == "rad" || unit == "deg")) {
    const std::string name = AngleName(c);
    return Placement{Kind::kAttitude, name + unit, name, desired_style};
  }
  if (FirstIs(c, {"w"}) || Has(c, {"rate", "rates"}) ||
      (angle && (unit == "radps" || unit == "degps"))) {
    return ByUnit(c, Kind::kRates, desired_style);
  }
  return std::nullopt;
}

Placement Classify(const ColumnName& c) {
  const Style desired_style = IsDesired(c) ? Style::kDashed : Style::kSolid;
  if (auto motion = ClassifyMotion(c, desired_style)) return *motion;
  if (Has(c, {"omega", "rotor", "rotors", "motor", "motors"}) ||
      AnyMatches(c, "(omega|rotor|motor)[0-9]+")) {
    if (Has(c, {"ratio"})) {
      return Placement{Kind::kRotors, "ratio", "ratio to the limit", Style::kSolid, true};
    }
    return ByUnit(c, Kind::kRotors, Has(c, {"max", "limit"}) ? Style::kLimit : desired_style);
  }
  if (Has(c, {"wind", "gust", "turb", "turbulence"})) return ByUnit(c, Kind::kWind);
  if (Has(c, {"mass"})) {
    return ByUnit(c, Kind::kMass,
                  Has(c, {"hat", "est", "estimate", "estimated"}) ? Style::kSolid : Style::kDashed);
  }
  if (Has(c, {"hat", "est", "estimate", "estimated"})) {
    // One panel per estimate: their scales differ by orders of magnitude.
    return Placement{Kind::kEstimates, c.name, c.name, Style::kSolid};
  }
  if (FirstIs(c, {"u", "tau", "torque", "thrust", "force", "f", "rho"}))
    return ByUnit(c, Kind::kControl, desired_style);
  if ((FirstIs(c, {"d", "dist", "disturbance", "delta"}) && c.unit != "m") ||
      Has(c, {"disturbance"})) {
    return ByUnit(c, Kind::kDisturbance);
  }
  if (FirstMatches(c, "[xq][0-9]*(dot)?")) return ByUnit(c, Kind::kStates, desired_style);
  return ByUnit(c, Kind::kOther, desired_style);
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

// Adds column `c` (its samples `y`) to its section's panel, opening the panel if it is new.
void Place(const ColumnName& c, std::vector<double> y, Sections& sections) {
  const Placement pl = Classify(c);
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

// A panel with few traces is titled by their columns (e.g. "z1 [rad]", "norm_z, bound [-]").
void TitleSmallPanels(Sections& sections) {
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
}

}  // namespace

ClassifiedLog ClassifyColumns(const TimeSeriesLog& log) {
  ClassifiedLog out;
  for (const auto& c : log.columns()) out.columns.push_back(ParseColumn(c));
  const auto& cols = out.columns;
  const std::size_t rows = log.rows();
  out.time_column = TimeColumn(cols, out.has_time);
  const std::size_t jt = out.time_column;
  out.t.resize(rows);
  for (std::size_t i = 0; i < rows; ++i)
    out.t[i] = out.has_time ? log.Row(i)[jt] : static_cast<double>(i);
  out.t_title = out.has_time ? cols[jt].name + " [" + UnitLabel(cols[jt].unit) + "]" : "sample [-]";
  for (std::size_t j = 0; j < cols.size(); ++j) {
    if (out.has_time && j == jt) continue;
    const ColumnName& c = cols[j];
    std::vector<double> y = log.Column(c.name);
    if (auto p = AsPosition(c)) {
      auto& dst = p->desired ? out.pos_desired : out.pos_actual;
      if (dst.count(p->axis) == 0) dst[p->axis] = y;
      if (p->axis == 'd') {
        for (double& v : y) v = -v;  // plotted as height h = -d
      }
    }
    Place(c, std::move(y), out.sections);
  }
  TitleSmallPanels(out.sections);
  // Position panels in N, E, h order.
  if (out.sections.count(Kind::kPosition) != 0) {
    auto& p = out.sections[Kind::kPosition];
    auto rank = [](const Panel& x) { return x.key == "N" ? 0 : x.key == "E" ? 1 : 2; };
    std::stable_sort(p.begin(), p.end(),
                     [&](const Panel& a, const Panel& b) { return rank(a) < rank(b); });
  }
  return out;
}

std::optional<std::vector<double>> HeightSeries(const PositionSeries& m) {
  if (m.count('h') != 0) return m.at('h');
  if (m.count('d') != 0) {
    std::vector<double> h = m.at('d');
    for (double& v : h) v = -v;
    return h;
  }
  return std::nullopt;
}

}  // namespace arclmi::report::internal
