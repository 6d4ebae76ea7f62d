#include "arclmi/env/wind_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace arclmi::env {

WindField::WindField(const WindFieldOptions& options)
    : options_(options), v_constant_N_(ConstantWindN(options.constant)) {
  if (!std::isfinite(options.airspeed_floor_mps) || options.airspeed_floor_mps < 0.0) {
    throw std::invalid_argument(
        "wind airspeed_floor_mps = " + std::to_string(options.airspeed_floor_mps) +
        ": allowed value >= 0 [m/s]");
  }
  if (options.turbulence) {
    DrydenOptions d = *options.turbulence;
    d.airspeed_floor_mps = options.airspeed_floor_mps;
    options_.turbulence = d;
    turbulence_.emplace(d);
  }
  for (const auto& g : options.time_gusts) Validate(g);
  for (const auto& g : options.distance_gusts) distance_gusts_.emplace_back(g);
}

WindSample WindField::Step(double t_s, const Eigen::Vector3d& p_N, const Eigen::Vector3d& v_N,
                           double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("WindField Step: dt_s = " + std::to_string(dt_s) +
                                ": allowed value > 0 [s]");
  }
  WindSample s;
  s.v_constant_N = v_constant_N_;
  for (const auto& g : options_.time_gusts) s.v_gust_N += TimeGustN(g, t_s);
  for (const auto& g : distance_gusts_) s.v_gust_N += g.VelocityN();
  // The turbulence is a frozen field advected by the mean air: airspeed relative to the mean wind.
  const double rel = (v_N - s.v_constant_N - s.v_gust_N).norm();
  s.airspeed_mps = std::max(std::isfinite(rel) ? rel : 0.0, options_.airspeed_floor_mps);
  for (auto& g : distance_gusts_) g.Step(t_s, dt_s, s.airspeed_mps);
  if (turbulence_) {
    const DrydenOutput o = turbulence_->Step(t_s, dt_s, -p_N(2), s.airspeed_mps);
    s.v_turbulence_N = o.v_N;
    s.w_turbulence_N = o.w_N;
  }
  s.v_wind_N = s.v_constant_N + s.v_turbulence_N + s.v_gust_N;
  return s;
}

}  // namespace arclmi::env
