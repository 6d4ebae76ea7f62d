#include "arclmi/config/wind_file.hpp"

#include <cmath>
#include <string>

namespace arclmi::config {

namespace {

using env::DrydenMode;
using env::DrydenOptions;
using env::DrydenSpec;
using env::ExceedanceProbability;
using env::RateSignVariant;

constexpr double kMaxSpeedMps = 200.0;  // far above any wind a multirotor meets

env::ConstantWind ParseConstant(const YamlView& c) {
  c.CheckKeys({"speed_mps", "from_deg"});
  env::ConstantWind w;
  w.speed_mps = c.Double("speed_mps", {0.0, kMaxSpeedMps, false, false, "m/s"});
  w.from_deg = c.Double("from_deg", 0.0, {-360.0, 360.0, false, false, "deg"});
  return w;
}

ExceedanceProbability ParsePoe(const YamlView& v) {
  const std::string s = v.AsEnum(
      {"2e-1", "1e-1", "1e-2", "1e-3", "1e-4", "1e-5", "1e-6", "light", "moderate", "severe"});
  if (s == "2e-1") return ExceedanceProbability::k2e1;
  if (s == "1e-1") return ExceedanceProbability::k1e1;
  if (s == "1e-2" || s == "light") return ExceedanceProbability::k1e2Light;
  if (s == "1e-3" || s == "moderate") return ExceedanceProbability::k1e3Moderate;
  if (s == "1e-4") return ExceedanceProbability::k1e4;
  if (s == "1e-5" || s == "severe") return ExceedanceProbability::k1e5Severe;
  return ExceedanceProbability::k1e6;
}

// [s] the sample period's range: 0 (every step) up to the Simulink block's own noise sample time.
constexpr double kMaxTurbulenceSamplePeriodS = 0.1;

std::optional<DrydenOptions> ParseTurbulence(const YamlView& t, double default_from_deg) {
  t.CheckKeys({"model", "spec", "w20_mps", "seed", "mode", "from_deg", "poe", "l_high_m",
               "wingspan_m", "noise_sample_time_s", "sample_period_s", "stationary_start",
               "rates", "rate_variant"});
  if (t.Child("model").AsEnum({"dryden", "none"}) == "none") return std::nullopt;
  DrydenOptions o;
  if (const auto spec = t.OptionalChild("spec")) {
    // 1797B: treated as the 1797 form (what it changes was not verified, wind-models.md §1.9).
    o.spec = spec->AsEnum({"mil-f-8785c", "mil-hdbk-1797", "mil-hdbk-1797b"}) == "mil-f-8785c"
                 ? DrydenSpec::kMilF8785C
                 : DrydenSpec::kMilHdbk1797;
  }
  o.w20_mps = t.Double("w20_mps", env::kLightW20Mps, {0.0, 100.0, false, false, "m/s"});
  if (const auto m = t.OptionalChild("mode")) {
    o.mode = m->AsEnum({"exact", "zoh"}) == "zoh" ? DrydenMode::kZoh : DrydenMode::kExact;
  }
  // The MathWorks default seeds 23341..23344 in the block-compatible mode.
  o.seed = o.mode == DrydenMode::kZoh ? 23341 : 42;
  if (const auto s = t.OptionalChild("seed")) {
    o.seed = static_cast<std::uint64_t>(s->AsInt(0, 4294967292L));
  }
  o.from_deg = t.Double("from_deg", default_from_deg, {-360.0, 360.0, false, false, "deg"});
  if (const auto p = t.OptionalChild("poe")) o.poe = ParsePoe(*p);
  o.l_high_m = t.Double("l_high_m", o.l_high_m, {0.0, 10000.0, true, false, "m"});
  o.wingspan_m = t.Double("wingspan_m", o.wingspan_m, {0.0, 100.0, true, false, "m"});
  o.noise_sample_time_s =
      t.Double("noise_sample_time_s", o.noise_sample_time_s, {0.0, 10.0, true, false, "s"});
  if (o.mode == DrydenMode::kExact && t.Has("noise_sample_time_s")) {
    throw t.Child("noise_sample_time_s")
        .Error(
            "noise_sample_time_s applies only to mode: zoh (the exact mode needs no held noise)");
  }
  o.stationary_start = t.Bool("stationary_start", false);
  if (o.stationary_start && o.mode == DrydenMode::kZoh) {
    throw t.Child("stationary_start")
        .Error(
            "stationary_start is available only with mode: exact (the Simulink block starts at "
            "zero)");
  }
  o.rates = t.Bool("rates", false);
  if (const auto v = t.OptionalChild("rate_variant")) {
    const std::string s = v->AsEnum({"+q-r", "+q+r", "-q+r"});
    o.variant = s == "+q-r"   ? RateSignVariant::kPlusQMinusR
                : s == "+q+r" ? RateSignVariant::kPlusQPlusR
                              : RateSignVariant::kMinusQPlusR;
  }
  return o;
}

void ParseGust(const YamlView& g, env::WindFieldOptions& out) {
  g.CheckKeys({"start_s", "end_s", "peak_ned_mps", "rise_s", "fall_s", "length_m"});
  const double start = g.Double("start_s", {0.0, 1e7, false, false, "s"});
  double end = env::kNever;
  if (const auto e = g.OptionalChild("end_s")) {
    end = e->AsDouble({0.0, 1e7, false, false, "s"});
    if (end < start) {
      throw e->Error("end_s = " + e->node().Scalar() + " is before start_s = " +
                     g.Child("start_s").node().Scalar() + "; allowed: end_s >= start_s [s]");
    }
  }
  const Eigen::Vector3d peak =
      g.Child("peak_ned_mps").AsVector(3, {-kMaxSpeedMps, kMaxSpeedMps, false, false, "m/s"});
  const bool by_time = g.Has("rise_s");
  const bool by_distance = g.Has("length_m");
  if (by_time == by_distance) {
    throw g.Error(by_time ? "a gust is shaped either over time (rise_s, fall_s) or over distance "
                            "(length_m), not both"
                          : "a gust needs rise_s (shaped over time) or length_m (shaped over the "
                            "distance flown through the air)");
  }
  if (by_time) {
    env::TimeGust t;
    t.start_s = start;
    t.end_s = end;
    t.rise_s = g.Double("rise_s", {0.0, 3600.0, false, false, "s"});
    t.fall_s = g.Double("fall_s", t.rise_s, {0.0, 3600.0, false, false, "s"});
    t.peak_N = peak;
    out.time_gusts.push_back(t);
    return;
  }
  if (g.Has("fall_s")) {
    throw g.Child("fall_s").Error(
        "fall_s applies to gusts shaped over time; a distance gust falls over its length_m");
  }
  env::DistanceGustSpec d;
  d.start_s = start;
  d.end_s = end;
  d.peak_N = peak;
  const YamlView len = g.Child("length_m");
  const Range len_range{0.0, 1e6, true, false, "m"};
  d.length_m = len.node().IsSequence() ? Eigen::Vector3d(len.AsVector(3, len_range))
                                       : Eigen::Vector3d::Constant(len.AsDouble(len_range));
  out.distance_gusts.push_back(d);
}

}  // namespace

env::WindFieldOptions ParseWindSection(const YamlView& wind) {
  wind.CheckKeys({"constant", "turbulence", "gusts", "airspeed_floor_mps"});
  env::WindFieldOptions o;
  if (const auto c = wind.OptionalChild("constant")) o.constant = ParseConstant(*c);
  if (const auto t = wind.OptionalChild("turbulence")) {
    o.turbulence = ParseTurbulence(*t, o.constant.from_deg);
    // zoh compares with a Simulink run: the block's output at every step by default.
    const bool zoh = o.turbulence && o.turbulence->mode == DrydenMode::kZoh;
    o.turbulence_sample_period_s =
        t->Double("sample_period_s", zoh ? 0.0 : env::kTurbulenceSamplePeriodS,
                  {0.0, kMaxTurbulenceSamplePeriodS, false, false, "s"});
  }
  if (const auto gusts = wind.OptionalChild("gusts")) {
    for (const YamlView& g : gusts->Elements()) ParseGust(g, o);
  }
  o.airspeed_floor_mps =
      wind.Double("airspeed_floor_mps", o.airspeed_floor_mps, {0.0, 50.0, false, false, "m/s"});
  return o;
}

env::WindFieldOptions LoadWindFile(const std::filesystem::path& path) {
  const YamlView root = YamlView::LoadFile(path);
  root.RequireMap();
  if (root.Has("wind")) return ParseWindSection(root.Child("wind"));
  return ParseWindSection(root);
}

}  // namespace arclmi::config
