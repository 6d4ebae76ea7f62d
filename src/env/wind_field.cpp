#include "arclmi/env/wind_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace arclmi::env {

WindField::WindField(const WindFieldOptions& options)
    : options_(options), v_constant_N_(ConstantWindN(options.constant)) {
  if (!std::isfinite(options.airspeed_floor_mps) || options.airspeed_floor_mps < 0.0) {
    throw std::invalid_argument(
        "wind airspeed_floor_mps = " + std::to_string(options.airspeed_floor_mps) +
        ": allowed value >= 0 [m/s]");
  }
  if (!std::isfinite(options.turbulence_sample_period_s) ||
      options.turbulence_sample_period_s < 0.0) {
    throw std::invalid_argument("wind turbulence_sample_period_s = " +
                                std::to_string(options.turbulence_sample_period_s) +
                                ": allowed value >= 0 [s] (0: every step)");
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
    std::tie(s.v_turbulence_N, s.w_turbulence_N) =
        TurbulenceAt(t_s, dt_s, -p_N(2), s.airspeed_mps);
  }
  s.v_wind_N = s.v_constant_N + s.v_turbulence_N + s.v_gust_N;
  return s;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> WindField::TurbulenceAt(double t_s, double dt_s,
                                                                   double h_m,
                                                                   double airspeed_mps) {
  // A time this close to the span's end belongs to the next span (the loop's t accumulates).
  const double eps_s = 1e-9 * std::max(sample_span_s_, dt_s);
  const double span_end_s = sample_t_s_ + sample_span_s_;
  if (sample_span_s_ == 0.0 || t_s >= span_end_s - eps_s) {
    // A step that does not divide Ts overshoots the span's end: the filters catch up first, so
    // that the turbulence's time stays the flight's.
    if (sample_span_s_ > 0.0 && t_s - span_end_s > eps_s)
      (void)turbulence_->Step(span_end_s, t_s - span_end_s, h_m, airspeed_mps);
    sample_span_s_ = std::max(dt_s, options_.turbulence_sample_period_s);
    sample_t_s_ = t_s;
    sample_a_ = turbulence_->Step(t_s, sample_span_s_, h_m, airspeed_mps);
    if (sample_span_s_ == dt_s) return {sample_a_.v_N, sample_a_.w_N};  // sampled every step
    sample_b_ = turbulence_->Output(h_m);
  }
  const double a = std::clamp((t_s - sample_t_s_) / sample_span_s_, 0.0, 1.0);
  return {sample_a_.v_N + a * (sample_b_.v_N - sample_a_.v_N),
          sample_a_.w_N + a * (sample_b_.w_N - sample_a_.w_N)};
}

}  // namespace arclmi::env
