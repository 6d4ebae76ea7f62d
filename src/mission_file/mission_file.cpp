// Mission files: the YAML form of scenario::FlightConfig (include/arclmi/mission_file/mission_file.hpp).
// Compiled into arclmi_scenario (it builds scenario types; arclmi_config stays below scenario).
#include "arclmi/mission_file/mission_file.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "arclmi/config/sensors_file.hpp"
#include "arclmi/config/vehicle_file.hpp"
#include "arclmi/config/wind_file.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::config {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
// [s] smallest plant step: 1e6 s of flight stays within an int64 step count, and the controller
// period N dt (rate >= 1 Hz) within an int N (found by the mission-file fuzzer).
constexpr double kMinPlantDtS = 1e-6;

// A number for a message, at full precision (0.001, 3.3333333333333335).
std::string FormatNumber(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  std::string s = out.str();
  std::ostringstream shortest;
  shortest << v;  // 6 significant digits, when that is exact
  return std::stod(shortest.str()) == v ? shortest.str() : s;
}

const controllers::ControllerEntry& ReadControllerName(const YamlView& v) {
  return controllers::RequireController(v.AsEnum(controllers::ControllerNames()));
}

// The design values of `c` that the listed controllers' schemas name: every section is a map
// of numbers, each checked against the first listed schema that has it.
controllers::DesignValues ReadDesignValues(
    const YamlView& c, const std::vector<const controllers::ControllerEntry*>& listed) {
  // "type" and "model" are read elsewhere: the sections of design values follow them.
  std::vector<std::string> sections = {"type", "model"};
  for (const controllers::ControllerEntry* e : listed) {
    for (const controllers::DesignValueSpec& v : e->design_values) {
      if (std::find(sections.begin(), sections.end(), v.section) == sections.end())
        sections.push_back(v.section);
    }
  }
  c.CheckKeys(sections);
  controllers::DesignValues values;
  for (std::size_t i = 2; i < sections.size(); ++i) {
    const std::optional<YamlView> section = c.OptionalChild(sections[i]);
    if (!section) continue;
    section->RequireMap();
    std::vector<const controllers::DesignValueSpec*> specs;
    std::vector<std::string> keys;
    for (const controllers::ControllerEntry* e : listed) {
      for (const controllers::DesignValueSpec& v : e->design_values) {
        if (v.section != sections[i] || std::find(keys.begin(), keys.end(), v.key) != keys.end())
          continue;
        specs.push_back(&v);
        keys.push_back(v.key);
      }
    }
    section->CheckKeys(keys);
    for (const controllers::DesignValueSpec* v : specs) {
      if (!section->Has(v->key)) continue;
      const Range range{v->range.min, v->range.max, v->range.min_exclusive, v->range.max_exclusive,
                        v->unit};
      values[v->Path()] = section->Double(v->key, range);
    }
  }
  return values;
}

}  // namespace

YAML::Node ControllerSectionFor(const YAML::Node& section, const std::string& controller) {
  const controllers::ControllerEntry& entry = controllers::RequireController(controller);
  YAML::Node out(YAML::NodeType::Map);
  out["type"] = controller;
  if (!section.IsDefined() || !section.IsMap()) return out;
  for (const auto& item : section) {
    const std::string name = item.first.Scalar();
    if (name == "type") continue;
    if (!item.second.IsMap()) {
      out[name] = YAML::Clone(item.second);  // not a section of design values: the reader judges
      continue;
    }
    YAML::Node kept(YAML::NodeType::Map);
    for (const auto& value : item.second) {
      const std::string key = value.first.Scalar();
      if (controllers::Accepts(entry, name, key) || !controllers::AnyAccepts(name, key))
        kept[key] = YAML::Clone(value.second);
    }
    if (kept.size() > 0) out[name] = kept;
  }
  return out;
}

namespace {

// controller: {type: NAME | [NAMES], <section>: {<key>: value}, ...} -> the controllers' names
// (distinct, in order) and the design values, checked by each listed controller.
std::pair<std::vector<std::string>, controllers::DesignValues> ReadController(const YamlView& c) {
  c.RequireMap();
  std::vector<const controllers::ControllerEntry*> listed;
  if (!c.Has("type")) {
    listed.push_back(&controllers::Registry().front());  // `controller: {model: ...}` alone
  } else if (const YamlView type = c.Child("type"); type.node().IsSequence()) {
    for (const YamlView& t : type.Elements()) {
      const controllers::ControllerEntry* e = &ReadControllerName(t);
      if (std::find(listed.begin(), listed.end(), e) != listed.end())
        throw t.Error("listed twice: each controller flies once");
      listed.push_back(e);
    }
    if (listed.empty()) throw type.Error("empty list: name at least one controller");
  } else {
    listed.push_back(&ReadControllerName(type));
  }
  controllers::DesignValues values = ReadDesignValues(c, listed);
  std::vector<std::string> names;
  for (const controllers::ControllerEntry* e : listed) {
    try {
      e->check(values);
    } catch (const std::invalid_argument& err) {
      throw c.Error(err.what());
    }
    names.push_back(e->name);
  }
  return {names, values};
}

vehicle::QuadrotorParams ReadVehicleEntry(const YamlView& v,
                                          std::optional<vehicle::Payload>& payload) {
  if (v.node().IsScalar()) {
    return *NamedVehicle(v.AsEnum(NamedVehicleNames()));
  }
  VehicleFile f = ReadVehicle(v);
  payload = f.payload;
  return f.params;
}

// controller.model: a named vehicle, or a mapping of vehicle-file keys and factors over the
// flown vehicle without its payload (config::ReadVehicleOver).
vehicle::QuadrotorParams ReadControllerModel(const YamlView& m,
                                             const vehicle::QuadrotorParams& flown) {
  if (m.node().IsScalar()) return *NamedVehicle(m.AsEnum(NamedVehicleNames()));
  return ReadVehicleOver(m, flown);
}

vehicle::Payload ReadPayload(const YamlView& p) {
  p.RequireMap();
  p.CheckKeys({"mass_kg", "release_time_s"});
  vehicle::Payload out;
  out.mass_kg = p.Double("mass_kg", Range::NonNegative("kg"));
  out.release_time_s = p.Double("release_time_s", out.release_time_s, Range::Any("s"));
  return out;
}

guidance::GuidanceConfig ReadGuidance(const YamlView& g) {
  guidance::GuidanceConfig c;
  g.RequireMap();
  g.CheckKeys({"a_per_s", "heading_a_per_s", "reached_radius_m", "heading_min_horizontal_m"});
  c.trajectory.mode = guidance::ParameterMode::kFixed;
  c.trajectory.fixed_a_per_s =
      g.Double("a_per_s", c.trajectory.fixed_a_per_s, Range::Positive("1/s"));
  c.heading_a_per_s = g.Double("heading_a_per_s", c.heading_a_per_s, Range::Positive("1/s"));
  c.reached_radius_m = g.Double("reached_radius_m", c.reached_radius_m, Range::Positive("m"));
  c.heading_min_horizontal_m =
      g.Double("heading_min_horizontal_m", c.heading_min_horizontal_m, Range::NonNegative("m"));
  return c;
}

guidance::Waypoint ReadWaypoint(const YamlView& w) {
  w.RequireMap();
  w.CheckKeys({"n_m", "e_m", "h_m", "hold_s", "action", "action_delay_s"});
  guidance::Waypoint p;
  p.north_m = w.Double("n_m", Range::Any("m"));
  p.east_m = w.Double("e_m", Range::Any("m"));
  p.altitude_m = w.Double("h_m", Range::Any("m"));
  p.hold_s = w.Double("hold_s", 0.0, Range::NonNegative("s"));
  if (auto a = w.OptionalChild("action")) {
    p.action = a->AsEnum({"none", "release-payload"}) == "release-payload"
                   ? guidance::WaypointAction::kReleasePayload
                   : guidance::WaypointAction::kNone;
  }
  // The action fires during the hold: its delay is in [0, hold_s].
  p.action_delay_s = w.Double("action_delay_s", 0.0, {0.0, p.hold_s, false, false, "s"});
  return p;
}

guidance::SinusoidalAltitudeReference ReadReference(const YamlView& r) {
  r.RequireMap();
  r.CheckKeys({"type", "n_m", "e_m", "mean_h_m", "amplitude_m", "omega_radps", "psi_deg"});
  (void)r.Child("type").AsEnum({"sinusoidal-altitude"});
  guidance::SinusoidalAltitudeReference s;
  s.north_m = r.Double("n_m", s.north_m, Range::Any("m"));
  s.east_m = r.Double("e_m", s.east_m, Range::Any("m"));
  s.mean_altitude_m = r.Double("mean_h_m", s.mean_altitude_m, Range::Any("m"));
  s.amplitude_m = r.Double("amplitude_m", s.amplitude_m, Range::NonNegative("m"));
  s.omega_radps = r.Double("omega_radps", s.omega_radps, Range::NonNegative("rad/s"));
  s.psi_rad = kDegToRad * r.Double("psi_deg", 0.0, {-360.0, 360.0, false, false, "deg"});
  return s;
}

scenario::Building ReadBuilding(const YamlView& b) {
  b.RequireMap();
  b.CheckKeys({"min_m", "max_m"});
  const Eigen::VectorXd lo = b.Child("min_m").AsVector(3, Range::Any("m"));
  const Eigen::VectorXd hi = b.Child("max_m").AsVector(3, Range::Any("m"));
  if (lo(2) != 0.0) throw b.Child("min_m").Error("the building stands on the ground: h min = 0");
  if (!(hi(0) > lo(0) && hi(1) > lo(1) && hi(2) > 0.0))
    throw b.Child("max_m").Error("each of N, E, h must exceed min_m's");
  return scenario::Building{lo(0), hi(0), lo(1), hi(1), hi(2)};
}

}  // namespace

namespace {

// The flown vehicle, the controller's model and the payload (a vehicle entry's or the file's).
void ReadVehicleAndPayload(const YamlView& root, scenario::FlightConfig& c) {
  std::optional<vehicle::Payload> vehicle_payload;
  c.plant = root.Has("vehicle") ? ReadVehicleEntry(root.Child("vehicle"), vehicle_payload)
                                : *NamedVehicle(NamedVehicleNames().front());
  // The controller's model: by default the flown vehicle without the package (the estimates
  // start without it); `controller.model` replaces it.
  c.controller_model = c.plant;
  if (auto ctl = root.OptionalChild("controller")) {
    if (ctl->node().IsMap() && ctl->Has("model"))
      c.controller_model = ReadControllerModel(ctl->Child("model"), c.plant);
  }
  c.payload = vehicle_payload;
  if (auto p = root.OptionalChild("payload")) c.payload = ReadPayload(*p);
}

// Waypoints (with their guidance) or a reference: exactly one of the two.
void ReadPlan(const YamlView& root, scenario::FlightConfig& c) {
  const bool has_waypoints = root.Has("waypoints"), has_reference = root.Has("reference");
  if (has_waypoints == has_reference) {
    throw root.Error(has_waypoints ? "give either waypoints or reference, not both"
                                   : "missing key: waypoints (or reference)");
  }
  if (has_waypoints) {
    scenario::WaypointPlan plan;
    if (auto g = root.OptionalChild("guidance")) plan.config = ReadGuidance(*g);
    const YamlView list = root.Child("waypoints");
    for (const YamlView& w : list.Elements()) plan.waypoints.push_back(ReadWaypoint(w));
    if (plan.waypoints.empty()) throw list.Error("empty list: give at least one waypoint");
    c.reference = plan;
  } else {
    if (root.Has("guidance"))
      throw root.Child("guidance").Error("guidance applies to waypoints, not to a reference");
    c.reference = ReadReference(root.Child("reference"));
  }
}

void ReadStart(const YamlView& s, scenario::FlightConfig& c) {
  s.RequireMap();
  s.CheckKeys({"n_m", "e_m", "h_m", "v_ned_mps", "psi_deg"});
  c.initial_p_N_m = {s.Double("n_m", 0.0, Range::Any("m")), s.Double("e_m", 0.0, Range::Any("m")),
                     -s.Double("h_m", 10.0, Range::Any("m"))};
  if (auto v = s.OptionalChild("v_ned_mps")) c.initial_v_N_mps = v->AsVector(3, Range::Any("m/s"));
  c.initial_psi_rad = kDegToRad * s.Double("psi_deg", 0.0, {-360.0, 360.0, false, false, "deg"});
}

// The loop calls the controller every N plant steps (sim::LoopTiming::FromRates, same
// tolerance), so the rate must be 1/(N plant_dt_s); 1 Hz <= rate and dt >= 1 us keep N an int.
void RequireWholeStepsPerControl(const YamlView& s, const scenario::FlightConfig& c) {
  const double ratio = 1.0 / (c.controller_rate_hz * c.plant_dt_s);
  const double n = std::round(ratio);
  if (n < 1.0 || std::abs(ratio - n) > 1e-9 * n) {
    const YamlView at =
        s.Has("controller_rate_hz") ? s.Child("controller_rate_hz") : s.Child("plant_dt_s");
    throw at.Error("controller_rate_hz = " + FormatNumber(c.controller_rate_hz) +
                   " Hz is not 1/(N plant_dt_s) for an integer N >= 1 (plant_dt_s = " +
                   FormatNumber(c.plant_dt_s) + " s, 1/plant_dt_s = " +
                   FormatNumber(1.0 / c.plant_dt_s) + " Hz); allowed: 1/(N plant_dt_s) [Hz]");
  }
}

// The runner reserves duration_s / log_period_s rows up front and logs at most once a plant
// step: a shorter period only over-allocates (1e-300 s: a size_t overflow).
void RequireLogPeriod(const YamlView& s, const scenario::FlightConfig& c) {
  if (c.log_period_s < c.plant_dt_s || c.duration_s / c.log_period_s > kMaxLogRows) {
    const YamlView at = s.Has("log_period_s") ? s.Child("log_period_s") : s.Child("duration_s");
    throw at.Error("log_period_s = " + FormatNumber(c.log_period_s) + " s with duration_s = " +
                   FormatNumber(c.duration_s) + " s; allowed: plant_dt_s (" +
                   FormatNumber(c.plant_dt_s) +
                   ") <= log_period_s and duration_s / log_period_s <= " +
                   FormatNumber(kMaxLogRows) + " rows [s]");
  }
}

void ReadSimulation(const YamlView& s, scenario::FlightConfig& c) {
  s.RequireMap();
  s.CheckKeys({"duration_s", "plant_dt_s", "controller_rate_hz", "log_period_s", "max_tilt_deg",
               "ground_altitude_m"});
  c.duration_s = s.Double("duration_s", c.duration_s, {0.0, 1e6, true, false, "s"});
  c.plant_dt_s = s.Double("plant_dt_s", c.plant_dt_s, {kMinPlantDtS, 0.01, false, false, "s"});
  // At least one plant step (a shorter duration rounds to a flight of no step at all).
  if (s.Has("duration_s") && c.duration_s < c.plant_dt_s) {
    throw s.Child("duration_s")
        .Error("duration_s = " + FormatNumber(c.duration_s) +
               " is shorter than one plant step (" + FormatNumber(c.plant_dt_s) +
               "); allowed: value >= plant_dt_s [s]");
  }
  c.controller_rate_hz =
      s.Double("controller_rate_hz", c.controller_rate_hz, {1.0, kInf, false, false, "Hz"});
  RequireWholeStepsPerControl(s, c);
  c.log_period_s = s.Double("log_period_s", c.log_period_s, Range::Positive("s"));
  RequireLogPeriod(s, c);
  c.max_tilt_deg = s.Double("max_tilt_deg", c.max_tilt_deg, {0.0, 180.0, true, false, "deg"});
  c.ground_altitude_m = s.Double("ground_altitude_m", c.ground_altitude_m, Range::Any("m"));
}

void ReadMetrics(const YamlView& s, scenario::FlightConfig& c) {
  s.RequireMap();
  s.CheckKeys({"thesis_max_position_error_m", "gust_window_s", "late_window_start_s"});
  c.claimed_max_position_error_m =
      s.Double("thesis_max_position_error_m", 0.0, Range::NonNegative("m"));
  if (auto g = s.OptionalChild("gust_window_s")) {
    const Eigen::VectorXd w = g->AsVector(2, Range::NonNegative("s"));
    if (!(w(1) >= w(0))) throw g->Error("the window's end must not precede its start");
    c.gust_window_s = std::make_pair(w(0), w(1));
  }
  if (s.Has("late_window_start_s"))
    c.late_window_start_s = s.Double("late_window_start_s", Range::NonNegative("s"));
}

void ReadSensors(const YamlView& s, scenario::FlightConfig& c) {
  c.navigation = ParseSensorsSection(s);
  // With the flight's own step: each sensor samples at most once a plant step.
  if (c.navigation.Ideal()) return;
  try {
    estimation::RequireSensorsWithinPlantRate(c.navigation.sensors, c.plant_dt_s);
  } catch (const std::invalid_argument& e) {
    // Located at the rate the message names if the file sets it, else at the section.
    throw config::SensorsRuleError(s, e.what());
  }
}

// One flight per controller of the file (without a controller section: the registry's first
// controller with its defaults), each validated.
std::vector<scenario::FlightConfig> FlightsPerController(const YamlView& root,
                                                         scenario::FlightConfig c) {
  std::pair<std::vector<std::string>, controllers::DesignValues> controller = {
      {controllers::Registry().front().name}, {}};
  if (auto ctl = root.OptionalChild("controller")) controller = ReadController(*ctl);
  c.design_values = controller.second;
  std::vector<scenario::FlightConfig> flights;
  for (const std::string& name : controller.first) {
    scenario::FlightConfig f = c;
    f.controller = name;
    try {
      f.Validate();
    } catch (const std::invalid_argument& e) {
      throw root.Error(std::string("inconsistent mission: ") + e.what());
    }
    flights.push_back(std::move(f));
  }
  return flights;
}

}  // namespace

MissionFile ReadMissionFile(const YamlView& root) {
  root.RequireMap();
  root.CheckKeys({"name", "description", "vehicle", "payload", "wind", "controller", "guidance",
                  "waypoints", "reference", "start", "simulation", "metrics", "buildings",
                  "sensors"});
  MissionFile m;
  m.name = root.String("name", "mission");
  m.description = root.String("description", "");

  scenario::FlightConfig c;
  c.name = m.name;
  ReadVehicleAndPayload(root, c);
  if (auto w = root.OptionalChild("wind")) c.wind = ParseWindSection(*w);
  ReadPlan(root, c);
  if (auto s = root.OptionalChild("start")) ReadStart(*s, c);
  if (auto s = root.OptionalChild("simulation")) ReadSimulation(*s, c);
  if (auto s = root.OptionalChild("metrics")) ReadMetrics(*s, c);
  if (auto b = root.OptionalChild("buildings")) {
    for (const YamlView& e : b->Elements()) c.buildings.push_back(ReadBuilding(e));
  }
  if (auto s = root.OptionalChild("sensors")) ReadSensors(*s, c);
  m.flights = FlightsPerController(root, std::move(c));
  return m;
}

MissionFile LoadMissionFile(const std::filesystem::path& path) {
  const YamlView root = YamlView::LoadFile(path);
  MissionFile m = ReadMissionFile(root);
  if (!root.Has("name")) {
    m.name = path.stem().string();
    for (scenario::FlightConfig& f : m.flights) f.name = m.name;
  }
  return m;
}

}  // namespace arclmi::config
