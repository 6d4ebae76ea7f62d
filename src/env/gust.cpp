#include "arclmi/env/gust.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace arclmi::env {

double OneMinusCosineRamp(double x, double d) {
  if (x < 0.0) return 0.0;
  if (d <= 0.0) return 1.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * std::min(x, d) / d));
}

void Validate(const TimeGust& g) {
  const auto bad = [](const std::string& m) { throw std::invalid_argument("time gust: " + m); };
  if (!std::isfinite(g.start_s)) bad("start_s must be finite [s]");
  if (std::isnan(g.end_s) || g.end_s < g.start_s) {
    bad("end_s = " + std::to_string(g.end_s) +
        " must be >= start_s = " + std::to_string(g.start_s) + " [s]");
  }
  if (!std::isfinite(g.rise_s) || g.rise_s < 0.0) bad("rise_s: allowed value >= 0 [s]");
  if (!std::isfinite(g.fall_s) || g.fall_s < 0.0) bad("fall_s: allowed value >= 0 [s]");
  if (!g.peak_N.allFinite()) bad("peak_N must be finite [m/s]");
}

Eigen::Vector3d TimeGustN(const TimeGust& g, double t_s) {
  Validate(g);
  double factor = OneMinusCosineRamp(t_s - g.start_s, g.rise_s);
  if (std::isfinite(g.end_s)) factor -= OneMinusCosineRamp(t_s - g.end_s, g.fall_s);
  return factor * g.peak_N;
}

DistanceGust::DistanceGust(const DistanceGustSpec& spec) : spec_(spec) {
  const auto bad = [](const std::string& m) { throw std::invalid_argument("distance gust: " + m); };
  if (!std::isfinite(spec.start_s)) bad("start_s must be finite [s]");
  if (std::isnan(spec.end_s) || spec.end_s < spec.start_s) bad("end_s must be >= start_s [s]");
  if (!spec.length_m.allFinite() || (spec.length_m.array() <= 0.0).any()) {
    bad("length_m: allowed values > 0 [m]");
  }
  if (!spec.peak_N.allFinite()) bad("peak_N must be finite [m/s]");
}

Eigen::Vector3d DistanceGust::VelocityN() const {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    const double d = spec_.length_m(i);
    // Distances start at 0 when a block switches on, so the ramp of an unstarted block is 0.
    out(i) = spec_.peak_N(i) * (OneMinusCosineRamp(x_on_m_, d) - OneMinusCosineRamp(x_off_m_, d));
  }
  return out;
}

Eigen::Vector3d DistanceGust::Step(double t_s, double dt_s, double airspeed_mps) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("distance gust Step: dt_s must be > 0 [s]");
  const Eigen::Vector3d out = VelocityN();
  const double v = std::isfinite(airspeed_mps) ? std::max(airspeed_mps, 0.0) : 0.0;
  const double d_max = spec_.length_m.maxCoeff();  // beyond the longest axis nothing changes
  const double t_end = t_s + dt_s;
  // Only the part of the step after the switch-on time flies "through the gust".
  const auto advance = [&](double& x, double t_on) {
    const double on_for = t_end - std::max(t_s, t_on);
    if (on_for > 0.0) x = std::min(x + v * on_for, d_max);
  };
  advance(x_on_m_, spec_.start_s);
  if (std::isfinite(spec_.end_s)) advance(x_off_m_, spec_.end_s);
  return out;
}

}  // namespace arclmi::env
