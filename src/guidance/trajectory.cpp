#include "arclmi/guidance/trajectory.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace arclmi::guidance {
namespace {

void RequireFinite(double value, const char* name, const char* unit) {
  if (!std::isfinite(value)) {
    std::ostringstream msg;
    msg << name << " = " << value << " " << unit << ": must be finite";
    throw std::invalid_argument(msg.str());
  }
}

/// The inputs of OptimalTrajectoryParameter(): finite, and 0 < a_min <= a_max.
void RequireParameterInputs(double move_m, double x_dot_i_mps, double x_ddot_i_mps2,
                            double a_min_per_s, double a_max_per_s) {
  RequireFinite(move_m, "move x_f - x_i", "m");
  RequireFinite(x_dot_i_mps, "x_dot_i", "m/s");
  RequireFinite(x_ddot_i_mps2, "x_ddot_i", "m/s^2");
  if (!std::isfinite(a_min_per_s) || !std::isfinite(a_max_per_s) || a_min_per_s <= 0.0 ||
      a_max_per_s < a_min_per_s) {
    std::ostringstream msg;
    msg << "trajectory parameter range [a_min, a_max] = [" << a_min_per_s << ", " << a_max_per_s
        << "] 1/s: need 0 < a_min <= a_max (errata 21)";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

AxisTrajectory::AxisTrajectory(double x_i, double x_dot_i, double x_f, double a_per_s)
    : x_i_(x_i), x_dot_i_(x_dot_i), x_f_(x_f), a_(a_per_s) {
  RequireFinite(x_i, "x_i", "m");
  RequireFinite(x_dot_i, "x_dot_i", "m/s");
  RequireFinite(x_f, "x_f", "m");
  if (!std::isfinite(a_per_s) || a_per_s <= 0.0) {
    std::ostringstream msg;
    msg << "trajectory parameter a = " << a_per_s << " 1/s: must be finite and > 0 (3.81)";
    throw std::invalid_argument(msg.str());
  }
}

AxisSample AxisTrajectory::Evaluate(double t_s) const {
  const double t = t_s > 0.0 ? t_s : 0.0;
  return EvaluateWithDecay(t, std::exp(-a_ * t));
}

double AxisTrajectory::InitialAcceleration() const {
  return InitialDesiredAcceleration(x_f_ - x_i_, x_dot_i_, a_);
}

double InitialDesiredAcceleration(double move_m, double x_dot_i_mps, double a_per_s) {
  return move_m * a_per_s * a_per_s - 2.0 * x_dot_i_mps * a_per_s;  // (3.84)
}

ParameterResult OptimalTrajectoryParameter(double move_m, double x_dot_i_mps, double x_ddot_i_mps2,
                                           double a_min_per_s, double a_max_per_s) {
  RequireParameterInputs(move_m, x_dot_i_mps, x_ddot_i_mps2, a_min_per_s, a_max_per_s);
  const double d = move_m;
  const double v = x_dot_i_mps;
  const double acc = x_ddot_i_mps2;
  // Mismatch of (3.85): f(a) = D a^2 - 2 xdot_i a - xddot_i.
  auto mismatch = [&](double a) { return std::abs(d * a * a - 2.0 * v * a - acc); };

  struct Candidate {
    double a;
    ParameterChoice choice;
  };
  std::array<Candidate, 5> candidates{};
  std::size_t n = 0;
  auto in_range = [&](double a) {
    return std::isfinite(a) && a >= a_min_per_s && a <= a_max_per_s;
  };
  // The scale of D below which the quadratic is treated as linear (an axis that barely moves).
  constexpr double kTinyMoveM = 1e-12;
  if (std::abs(d) > kTinyMoveM) {
    const double disc = v * v + d * acc;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      const double a_plus = (v + root) / d;  // errata 21's closed form
      const double a_minus = (v - root) / d;
      if (in_range(a_plus)) candidates[n++] = {a_plus, ParameterChoice::kRoot};
      if (in_range(a_minus)) candidates[n++] = {a_minus, ParameterChoice::kRoot};
    }
    const double a_stat = v / d;  // f'(a) = 0: extremum of f where f does not cross zero
    if (in_range(a_stat)) candidates[n++] = {a_stat, ParameterChoice::kStationary};
  } else if (std::abs(v) > 0.0) {
    const double a_lin = -acc / (2.0 * v);  // -2 xdot_i a - xddot_i = 0
    if (in_range(a_lin)) candidates[n++] = {a_lin, ParameterChoice::kRoot};
  }
  candidates[n++] = {a_min_per_s, ParameterChoice::kLowerBound};
  candidates[n++] = {a_max_per_s, ParameterChoice::kUpperBound};

  ParameterResult best{candidates[0].a, mismatch(candidates[0].a), candidates[0].choice};
  for (std::size_t i = 1; i < n; ++i) {
    const double m = mismatch(candidates[i].a);
    if (m < best.mismatch_mps2) best = {candidates[i].a, m, candidates[i].choice};
  }
  return best;
}

std::string ParameterModeName(ParameterMode mode) {
  return mode == ParameterMode::kFixed ? "fixed" : "optimal";
}

void TrajectoryParameterConfig::Validate() const {
  auto fail = [](const char* field, double value, const char* range) {
    std::ostringstream msg;
    msg << "trajectory." << field << " = " << value << " 1/s: allowed " << range;
    throw std::invalid_argument(msg.str());
  };
  if (!std::isfinite(fixed_a_per_s) || fixed_a_per_s <= 0.0)
    fail("fixed_a_per_s", fixed_a_per_s, "(0, inf)");
  if (!std::isfinite(a_min_per_s) || a_min_per_s <= 0.0)
    fail("a_min_per_s", a_min_per_s, "(0, inf)");
  if (!std::isfinite(a_max_per_s) || a_max_per_s < a_min_per_s)
    fail("a_max_per_s", a_max_per_s, "[a_min_per_s, inf)");
}

double ChooseTrajectoryParameter(const TrajectoryParameterConfig& config, double move_m,
                                 double x_dot_i_mps, double x_ddot_i_mps2) {
  if (config.mode == ParameterMode::kFixed) return config.fixed_a_per_s;
  return OptimalTrajectoryParameter(move_m, x_dot_i_mps, x_ddot_i_mps2, config.a_min_per_s,
                                    config.a_max_per_s)
      .a_per_s;
}

}  // namespace arclmi::guidance
