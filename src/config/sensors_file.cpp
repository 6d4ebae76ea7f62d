// The `sensors:` section of a mission file (include/arclmi/config/sensors_file.hpp).
#include "arclmi/config/sensors_file.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "arclmi/sensors/sensor_specs.hpp"

namespace arclmi::config {
namespace {

// The allowed range of a key under `sensors.` (sensors::LimitOf, docs/sensors.md "Allowed
// values").
Range Bound(const std::string& key) {
  const sensors::SpecLimit l = sensors::LimitOf(key);
  return {l.min, l.max, false, false, l.unit};
}

// One numeric key of a section: its name (with its unit), the value it overrides, its range.
struct NumberKey {
  std::string key;
  double* value;
  Range range;
};

// Checks the section's keys (the numbers and `extra`) and reads every number present.
void ReadNumbers(const YamlView& v, const std::vector<NumberKey>& numbers,
                 const std::vector<std::string>& extra = {}) {
  v.RequireMap();
  std::vector<std::string> allowed = extra;
  for (const NumberKey& n : numbers) allowed.push_back(n.key);
  v.CheckKeys(allowed);
  for (const NumberKey& n : numbers) {
    if (v.Has(n.key)) *n.value = v.Double(n.key, n.range);
  }
}

// The keys `section.name` of `section` with their bounds.
NumberKey Key(const std::string& section, const std::string& name, double* value) {
  return {name, value, Bound(section + "." + name)};
}

// gyro: unit "radps" (random walk "radps2"), accel: "mps2" ("mps3").
void ReadTriad(const YamlView& v, sensors::TriadSpec& t, const std::string& section,
               const std::string& unit, const std::string& rate_unit) {
  const std::string turn_on = "turn_on_bias_" + unit;
  ReadNumbers(v,
              {Key(section, "range_" + unit, &t.range),
               Key(section, "resolution_" + unit, &t.resolution),
               Key(section, "noise_density_" + unit + "_per_rthz", &t.noise_density),
               Key(section, "bias_random_walk_" + rate_unit + "_per_rthz", &t.bias_random_walk),
               Key(section, "bias_instability_" + unit, &t.bias_instability_sigma),
               Key(section, "bias_correlation_time_s", &t.bias_correlation_time_s)},
              {turn_on});
  if (const auto b = v.OptionalChild(turn_on)) {
    const Range r = Bound(section + "." + turn_on);
    t.turn_on_bias_sigma = b->node().IsSequence() ? Eigen::Vector3d(b->AsVector(3, r))
                                                  : Eigen::Vector3d::Constant(b->AsDouble(r));
  }
}

void ReadImu(const YamlView& v, sensors::ImuSpec& s) {
  ReadNumbers(v,
              {Key("imu", "rate_hz", &s.rate_hz), Key("imu", "latency_s", &s.latency_s),
               Key("imu", "bias_update_period_s", &s.bias_update_period_s)},
              {"gyro", "accel"});
  if (const auto g = v.OptionalChild("gyro")) ReadTriad(*g, s.gyro, "imu.gyro", "radps", "radps2");
  if (const auto a = v.OptionalChild("accel")) ReadTriad(*a, s.accel, "imu.accel", "mps2", "mps3");
}

void ReadBaro(const YamlView& v, sensors::BaroSpec& s) {
  ReadNumbers(v, {Key("baro", "rate_hz", &s.rate_hz), Key("baro", "latency_s", &s.latency_s),
                  Key("baro", "noise_pa", &s.noise_pa),
                  Key("baro", "resolution_pa", &s.resolution_pa),
                  Key("baro", "range_min_pa", &s.range_min_pa),
                  Key("baro", "range_max_pa", &s.range_max_pa),
                  Key("baro", "turn_on_offset_sigma_pa", &s.turn_on_offset_sigma_pa),
                  Key("baro", "offset_random_walk_pa_per_sqrt_s",
                      &s.offset_random_walk_pa_per_sqrt_s),
                  Key("baro", "home_altitude_msl_m", &s.home_altitude_msl_m)});
}

void ReadMag(const YamlView& v, sensors::MagSpec& s) {
  ReadNumbers(v,
              {Key("mag", "rate_hz", &s.rate_hz), Key("mag", "latency_s", &s.latency_s),
               Key("mag", "noise_gauss", &s.noise_gauss),
               Key("mag", "resolution_gauss", &s.resolution_gauss),
               Key("mag", "range_gauss", &s.range_gauss),
               Key("mag", "hard_iron_sigma_gauss", &s.hard_iron_sigma_gauss)},
              {"field_ned_gauss"});
  if (const auto f = v.OptionalChild("field_ned_gauss")) {
    s.field_N_gauss = f->AsVector(3, Bound("mag.field_ned_gauss"));
    if (s.field_N_gauss.head<2>().norm() < 1e-3)
      throw f->Error("the field needs a horizontal component >= 0.001 G (the heading is taken "
                     "from it)");
  }
}

void ReadGps(const YamlView& v, sensors::GpsSpec& s) {
  ReadNumbers(v,
              {Key("gps", "rate_hz", &s.rate_hz), Key("gps", "latency_s", &s.latency_s),
               Key("gps", "horizontal_white_m", &s.horizontal_white_m),
               Key("gps", "vertical_white_m", &s.vertical_white_m),
               Key("gps", "horizontal_gm_sigma_m", &s.horizontal_gm_sigma_m),
               Key("gps", "vertical_gm_sigma_m", &s.vertical_gm_sigma_m),
               Key("gps", "gm_correlation_time_s", &s.gm_correlation_time_s),
               Key("gps", "horizontal_velocity_sigma_mps", &s.horizontal_velocity_sigma_mps),
               Key("gps", "vertical_velocity_sigma_mps", &s.vertical_velocity_sigma_mps),
               Key("gps", "north_resolution_m", &s.north_resolution_m),
               Key("gps", "east_resolution_m", &s.east_resolution_m),
               Key("gps", "down_resolution_m", &s.down_resolution_m),
               Key("gps", "velocity_resolution_mps", &s.velocity_resolution_mps)},
              {"outages_s"});
  if (const auto list = v.OptionalChild("outages_s")) {
    s.outages_s.clear();
    for (const YamlView& o : list->Elements()) {
      const Eigen::VectorXd w = o.AsVector(2, Bound("gps.outages_s"));
      if (!(w(1) > w(0))) throw o.Error("an outage [start, end] must end after it starts [s]");
      s.outages_s.emplace_back(w(0), w(1));
    }
  }
}

void ReadEstimator(const YamlView& v, estimation::EstimatorOptions& o) {
  const auto key = [](const std::string& name, double* value) {
    const sensors::SpecLimit l = estimation::EstimatorLimitOf("estimator." + name);
    return NumberKey{name, value, Range{l.min, l.max, false, false, l.unit}};
  };
  double gps_delay_s = o.gps_delay_s.value_or(-1.0);
  ReadNumbers(v, {key("predict_period_s", &o.predict_period_s),
                  key("gps_delay_s", &gps_delay_s),
                  key("alignment_s", &o.alignment_s),
                  key("coarse_alignment_s", &o.coarse_alignment_s),
                  key("gps_position_gate_sd", &o.gps_position_gate),
                  key("gps_velocity_gate_sd", &o.gps_velocity_gate),
                  key("baro_gate_sd", &o.baro_gate),
                  key("mag_gate_sd", &o.mag_gate),
                  key("output_velocity_tau_s", &o.output_velocity_tau_s),
                  key("output_position_tau_s", &o.output_position_tau_s)});
  if (v.Has("gps_delay_s")) o.gps_delay_s = gps_delay_s;
}

}  // namespace

estimation::NavigationSpec ParseSensorsSection(const YamlView& v) {
  v.RequireMap();
  v.CheckKeys({"profile", "seed", "imu", "baro", "mag", "gps", "estimator"});
  estimation::NavigationSpec spec;
  const std::string profile =
      v.Has("profile") ? v.Child("profile").AsEnum(sensors::SensorProfileNames()) : "ideal";
  spec.sensors = sensors::SensorProfile(profile);
  if (spec.Ideal()) {
    for (const char* key : {"seed", "imu", "baro", "mag", "gps", "estimator"}) {
      if (v.Has(key))
        throw v.Child(key).Error(std::string(key) +
                                 " applies to the profiles rtk and gps; profile ideal measures the "
                                 "true state (no sensors, no estimator)");
    }
    return spec;
  }
  if (const auto s = v.OptionalChild("seed"))
    spec.sensors.seed = static_cast<unsigned long long>(s->AsInt(0, 4294967295L));
  if (const auto s = v.OptionalChild("imu")) ReadImu(*s, spec.sensors.imu);
  if (const auto s = v.OptionalChild("baro")) ReadBaro(*s, spec.sensors.baro);
  if (const auto s = v.OptionalChild("mag")) ReadMag(*s, spec.sensors.mag);
  if (const auto s = v.OptionalChild("gps")) ReadGps(*s, spec.sensors.gps);
  if (const auto s = v.OptionalChild("estimator")) ReadEstimator(*s, spec.estimator);
  try {
    spec.sensors.Validate();
    // The filter's own checks (e.g. the coarse alignment within the whole alignment).
    (void)estimation::FilterConfigForFlight(spec, 9.81, Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero());
  } catch (const std::invalid_argument& e) {
    throw SensorsRuleError(v, e.what());
  }
  return spec;
}

ConfigError SensorsRuleError(const YamlView& sensors, const std::string& message) {
  const std::string prefix = "sensors.";
  const std::size_t eq = message.find(" = ");
  if (!message.starts_with(prefix) || eq == std::string::npos) return sensors.Error(message);
  const std::string key = message.substr(prefix.size(), eq - prefix.size());
  const std::string rule = message.substr(eq + 3);  // "VALUE: allowed ..."
  // Down the key's names ("gps.rate_hz"); an element ("gps.outages_s[0][1]") at its sequence.
  const std::string path = key.substr(0, key.find('['));
  const std::string index = key.substr(path.size());
  std::optional<YamlView> at = sensors;
  for (std::size_t begin = 0; at && begin <= path.size();) {
    const std::size_t end = std::min(path.find('.', begin), path.size());
    at = at->node().IsMap() ? at->OptionalChild(path.substr(begin, end - begin)) : std::nullopt;
    begin = end + 1;
  }
  if (at && !index.empty()) return at->Error(index + " = " + rule);
  if (at) return at->Error("value " + rule);
  return sensors.Error(key + " = " + rule);
}

}  // namespace arclmi::config
