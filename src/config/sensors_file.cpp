// The `sensors:` section of a mission file (include/arclmi/config/sensors_file.hpp).
#include "arclmi/config/sensors_file.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "arclmi/sensors/sensor_specs.hpp"

namespace arclmi::config {
namespace {

// One numeric key of a section: its name (with its unit), the value it overrides, its range.
struct NumberKey {
  const char* key;
  double* value;
  Range range;
};

// Checks the section's keys (the numbers and `extra`) and reads every number present.
void ReadNumbers(const YamlView& v, const std::vector<NumberKey>& numbers,
                 const std::vector<std::string>& extra = {}) {
  v.RequireMap();
  std::vector<std::string> allowed = extra;
  for (const NumberKey& n : numbers) allowed.emplace_back(n.key);
  v.CheckKeys(allowed);
  for (const NumberKey& n : numbers) {
    if (v.Has(n.key)) *n.value = v.Double(n.key, n.range);
  }
}

Range Rate() { return Range::Positive("Hz"); }
Range Latency() { return {0.0, 1.0, false, false, "s"}; }

// gyro: unit "radps" (random walk "radps2"), accel: "mps2" ("mps3").
void ReadTriad(const YamlView& v, sensors::TriadSpec& t, const std::string& unit,
               const std::string& rate_unit, const std::string& unit_text) {
  const std::string range = "range_" + unit, resolution = "resolution_" + unit,
                    density = "noise_density_" + unit + "_per_rthz",
                    walk = "bias_random_walk_" + rate_unit + "_per_rthz",
                    instability = "bias_instability_" + unit, turn_on = "turn_on_bias_" + unit;
  ReadNumbers(v,
              {{range.c_str(), &t.range, Range::Positive(unit_text)},
               {resolution.c_str(), &t.resolution, Range::NonNegative(unit_text)},
               {density.c_str(), &t.noise_density, Range::NonNegative(unit_text + "/sqrt(Hz)")},
               {walk.c_str(), &t.bias_random_walk, Range::NonNegative(unit_text + "/s/sqrt(Hz)")},
               {instability.c_str(), &t.bias_instability_sigma, Range::NonNegative(unit_text)},
               {"bias_correlation_time_s", &t.bias_correlation_time_s, Range::Positive("s")}},
              {turn_on});
  if (const auto b = v.OptionalChild(turn_on)) {
    t.turn_on_bias_sigma = b->node().IsSequence()
                               ? Eigen::Vector3d(b->AsVector(3, Range::NonNegative(unit_text)))
                               : Eigen::Vector3d::Constant(b->AsDouble(Range::NonNegative(unit_text)));
  }
}

void ReadImu(const YamlView& v, sensors::ImuSpec& s) {
  ReadNumbers(v,
              {{"rate_hz", &s.rate_hz, Rate()},
               {"latency_s", &s.latency_s, Latency()},
               {"bias_update_period_s", &s.bias_update_period_s, Range::Positive("s")}},
              {"gyro", "accel"});
  if (const auto g = v.OptionalChild("gyro")) ReadTriad(*g, s.gyro, "radps", "radps2", "rad/s");
  if (const auto a = v.OptionalChild("accel")) ReadTriad(*a, s.accel, "mps2", "mps3", "m/s^2");
}

void ReadBaro(const YamlView& v, sensors::BaroSpec& s) {
  ReadNumbers(v, {{"rate_hz", &s.rate_hz, Rate()},
                  {"latency_s", &s.latency_s, Latency()},
                  {"noise_pa", &s.noise_pa, Range::NonNegative("Pa")},
                  {"resolution_pa", &s.resolution_pa, Range::NonNegative("Pa")},
                  {"range_min_pa", &s.range_min_pa, Range::Positive("Pa")},
                  {"range_max_pa", &s.range_max_pa, Range::Positive("Pa")},
                  {"turn_on_offset_sigma_pa", &s.turn_on_offset_sigma_pa, Range::NonNegative("Pa")},
                  {"offset_random_walk_pa_per_sqrt_s", &s.offset_random_walk_pa_per_sqrt_s,
                   Range::NonNegative("Pa/sqrt(s)")},
                  {"home_altitude_msl_m", &s.home_altitude_msl_m,
                   {-500.0, 10000.0, false, false, "m"}}});
}

void ReadMag(const YamlView& v, sensors::MagSpec& s) {
  ReadNumbers(v,
              {{"rate_hz", &s.rate_hz, Rate()},
               {"latency_s", &s.latency_s, Latency()},
               {"noise_gauss", &s.noise_gauss, Range::NonNegative("G")},
               {"resolution_gauss", &s.resolution_gauss, Range::NonNegative("G")},
               {"range_gauss", &s.range_gauss, Range::Positive("G")},
               {"hard_iron_sigma_gauss", &s.hard_iron_sigma_gauss, Range::NonNegative("G")}},
              {"field_ned_gauss"});
  if (const auto f = v.OptionalChild("field_ned_gauss")) {
    s.field_N_gauss = f->AsVector(3, {-10.0, 10.0, false, false, "G"});
    if (s.field_N_gauss.head<2>().norm() < 1e-3)
      throw f->Error("the field needs a horizontal component >= 0.001 G (the heading is taken "
                     "from it)");
  }
}

void ReadGps(const YamlView& v, sensors::GpsSpec& s) {
  ReadNumbers(
      v,
      {{"rate_hz", &s.rate_hz, Rate()},
       {"latency_s", &s.latency_s, Latency()},
       {"horizontal_white_m", &s.horizontal_white_m, Range::NonNegative("m")},
       {"vertical_white_m", &s.vertical_white_m, Range::NonNegative("m")},
       {"horizontal_gm_sigma_m", &s.horizontal_gm_sigma_m, Range::NonNegative("m")},
       {"vertical_gm_sigma_m", &s.vertical_gm_sigma_m, Range::NonNegative("m")},
       {"gm_correlation_time_s", &s.gm_correlation_time_s, Range::Positive("s")},
       {"horizontal_velocity_sigma_mps", &s.horizontal_velocity_sigma_mps,
        Range::NonNegative("m/s")},
       {"vertical_velocity_sigma_mps", &s.vertical_velocity_sigma_mps, Range::NonNegative("m/s")},
       {"north_resolution_m", &s.north_resolution_m, Range::NonNegative("m")},
       {"east_resolution_m", &s.east_resolution_m, Range::NonNegative("m")},
       {"down_resolution_m", &s.down_resolution_m, Range::NonNegative("m")},
       {"velocity_resolution_mps", &s.velocity_resolution_mps, Range::NonNegative("m/s")}},
      {"outages_s"});
  if (const auto list = v.OptionalChild("outages_s")) {
    s.outages_s.clear();
    for (const YamlView& o : list->Elements()) {
      const Eigen::VectorXd w = o.AsVector(2, {0.0, 1e7, false, false, "s"});
      if (!(w(1) > w(0))) throw o.Error("an outage [start, end] must end after it starts [s]");
      s.outages_s.emplace_back(w(0), w(1));
    }
  }
}

void ReadEstimator(const YamlView& v, estimation::EstimatorOptions& o) {
  double gps_delay_s = o.gps_delay_s.value_or(-1.0);
  ReadNumbers(v, {{"predict_period_s", &o.predict_period_s, {1e-3, 0.05, false, false, "s"}},
                  {"gps_delay_s", &gps_delay_s, Latency()},
                  {"alignment_s", &o.alignment_s, {0.05, 3600.0, false, false, "s"}},
                  {"coarse_alignment_s", &o.coarse_alignment_s, {0.05, 600.0, false, false, "s"}},
                  {"gps_position_gate_sd", &o.gps_position_gate, {1.0, 1e6, false, false, "SD"}},
                  {"gps_velocity_gate_sd", &o.gps_velocity_gate, {1.0, 1e6, false, false, "SD"}},
                  {"baro_gate_sd", &o.baro_gate, {1.0, 1e6, false, false, "SD"}},
                  {"mag_gate_sd", &o.mag_gate, {1.0, 1e6, false, false, "SD"}},
                  {"output_velocity_tau_s", &o.output_velocity_tau_s, {1e-3, 10.0, false, false, "s"}},
                  {"output_position_tau_s", &o.output_position_tau_s,
                   {1e-3, 10.0, false, false, "s"}}});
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
    throw v.Error(e.what());
  }
  return spec;
}

}  // namespace arclmi::config
