#pragma once
/// @file
/// A generic zero-order-hold multi-rate loop: the plant advances in fixed steps of plant_dt_s,
/// the controller is called every `plant_steps_per_control` plant steps, and its command is held
/// over the steps in between. Knows nothing about quadrotors, wind or controllers: the caller
/// supplies the three callables, so both closed loops are built on it: the quadrotor's flight
/// (scenario/flight.hpp: autopilot + wind + plant) and the single-link manipulator
/// (scenario/manipulator.hpp: ARC channel + plant).
///
///   for k = 0 .. n_steps-1:  t_k = t0 + k dt  (LoopEnd::kExactEnd: min(t0 + k dt, t1))
///     if k % N == 0:  command = controller(t_k, state)         // ZOH until the next call
///                     (a controller returning std::optional stops the run with nullopt)
///     state = step(state, t_k, h_k, command)                  // e.g. sample wind, StepPlantRk4
///     if observer(t_{k+1}, state, command) returns false: stop
/// Time is t0 + k dt (no accumulated round-off); h_k = dt, or t_{k+1} - t_k with kExactEnd.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace arclmi::sim {

/// Where the loop ends when t1 - t0 is not a whole number of plant steps.
enum class LoopEnd {
  /// round((t1 - t0) / dt) steps of dt: the run ends on the step nearest to t1.
  kNearestStep,
  /// ceil((t1 - t0) / dt - 1e-9) steps, the times clamped to t1 (t_k = min(t0 + k dt, t1)) and
  /// each step h_k = t_{k+1} - t_k: the last step is shortened to end exactly at t1.
  kExactEnd,
};

/// The two rates of the loop.
struct LoopTiming {
  double plant_dt_s = 1e-3;         ///< [s] fixed plant step, > 0
  int plant_steps_per_control = 1;  ///< [-] N >= 1: controller period = N plant_dt_s
  LoopEnd end = LoopEnd::kNearestStep;  ///< how the run meets t1

  /// [s] controller period N dt.
  [[nodiscard]] double ControlPeriodS() const { return plant_dt_s * plant_steps_per_control; }

  /// Timing from a plant step [s] and a controller rate [Hz]; the rate must divide 1/dt to
  /// within 1e-9 relative (throws std::invalid_argument otherwise).
  [[nodiscard]] static LoopTiming FromRates(double plant_dt_s, double controller_rate_hz) {
    if (!(plant_dt_s > 0.0) || !std::isfinite(plant_dt_s)) {
      throw std::invalid_argument("plant_dt_s = " + std::to_string(plant_dt_s) +
                                  ": allowed 0 < value < inf [s]");
    }
    if (!(controller_rate_hz > 0.0) || !std::isfinite(controller_rate_hz)) {
      throw std::invalid_argument("controller_rate_hz = " + std::to_string(controller_rate_hz) +
                                  ": allowed 0 < value < inf [Hz]");
    }
    const double ratio = 1.0 / (controller_rate_hz * plant_dt_s);
    const double n = std::round(ratio);
    if (n < 1.0 || std::abs(ratio - n) > 1e-9 * n) {
      throw std::invalid_argument(
          "controller_rate_hz = " + std::to_string(controller_rate_hz) +
          ": must be 1/(N plant_dt_s) for an integer N >= 1 (plant_dt_s = " +
          std::to_string(plant_dt_s) + " s) [Hz]");
    }
    return {plant_dt_s, static_cast<int>(n)};
  }

  /// [-] plant steps from t0_s to t1_s (see LoopEnd).
  [[nodiscard]] std::int64_t StepCount(double t0_s, double t1_s) const {
    const double steps = (t1_s - t0_s) / plant_dt_s;
    return end == LoopEnd::kNearestStep ? static_cast<std::int64_t>(std::llround(steps))
                                        : static_cast<std::int64_t>(std::ceil(steps - 1e-9));
  }
  /// [s] time of plant step k from t0_s (clamped to t1_s with LoopEnd::kExactEnd).
  [[nodiscard]] double TimeAt(double t0_s, double t1_s, std::int64_t k) const {
    const double t = t0_s + static_cast<double>(k) * plant_dt_s;
    return end == LoopEnd::kNearestStep ? t : std::min(t, t1_s);
  }

  /// Throws std::invalid_argument naming field, value, range and unit.
  void Validate() const {
    if (!(plant_dt_s > 0.0) || !std::isfinite(plant_dt_s)) {
      throw std::invalid_argument("plant_dt_s = " + std::to_string(plant_dt_s) +
                                  ": allowed 0 < value < inf [s]");
    }
    if (plant_steps_per_control < 1) {
      throw std::invalid_argument(
          "plant_steps_per_control = " + std::to_string(plant_steps_per_control) +
          ": allowed value >= 1 [-]");
    }
  }
};

/// What a loop run ended with.
template <class State>
struct LoopResult {
  State state;                        ///< state at t_s
  double t_s = 0.0;                   ///< [s] time reached
  std::int64_t plant_steps = 0;       ///< plant steps taken
  std::int64_t controller_calls = 0;  ///< controller evaluations
  bool stopped_by_observer = false;   ///< the observer asked to stop before t1
  /// the controller returned nullopt (state: the one it was given, at t_s)
  bool stopped_by_controller = false;
};

namespace internal {
template <class T>
struct OptionalValue {
  using type = T;
  static constexpr bool kOptional = false;
};
template <class T>
struct OptionalValue<std::optional<T>> {
  using type = T;
  static constexpr bool kOptional = true;
};
}  // namespace internal

/// Runs the multi-rate loop from (state0, t0_s) for timing.StepCount(t0_s, t1_s) plant steps.
///   controller(double t_s, const State&) -> Command, or std::optional<Command> (nullopt stops
///     the run before the step at t_s: LoopResult::stopped_by_controller)
///   step(const State&, double t_s, double h_s, const Command&) -> State (h_s: see LoopEnd)
///   observer(double t_s, const State&, const Command&) -> void or bool (false stops the run)
/// Throws std::invalid_argument for bad timing or t1_s < t0_s; exceptions of the callables pass.
template <class State, class Controller, class Step, class Observer>
[[nodiscard]] LoopResult<State> RunZeroOrderHoldLoop(State state0, double t0_s, double t1_s,
                                                     const LoopTiming& timing,
                                                     Controller&& controller, Step&& step,
                                                     Observer&& observer) {
  timing.Validate();
  if (!(t1_s >= t0_s) || !std::isfinite(t0_s) || !std::isfinite(t1_s)) {
    throw std::invalid_argument("t1_s = " + std::to_string(t1_s) + ": allowed t0_s (" +
                                std::to_string(t0_s) + ") <= value < inf [s]");
  }
  const std::int64_t n_steps = timing.StepCount(t0_s, t1_s);
  const std::int64_t n_ctrl = timing.plant_steps_per_control;

  LoopResult<State> result{std::move(state0), t0_s, 0, 0, false, false};
  using Returned = std::decay_t<decltype(controller(t0_s, result.state))>;
  using Command = typename internal::OptionalValue<Returned>::type;
  Command command{};
  for (std::int64_t k = 0; k < n_steps; ++k) {
    const double t_k = timing.TimeAt(t0_s, t1_s, k);
    const double t_next = timing.TimeAt(t0_s, t1_s, k + 1);
    if (k % n_ctrl == 0) {
      ++result.controller_calls;
      if constexpr (internal::OptionalValue<Returned>::kOptional) {
        std::optional<Command> next = controller(t_k, std::as_const(result.state));
        if (!next) {
          result.stopped_by_controller = true;
          break;
        }
        command = std::move(*next);
      } else {
        command = controller(t_k, std::as_const(result.state));
      }
    }
    const double h = timing.end == LoopEnd::kNearestStep ? timing.plant_dt_s : t_next - t_k;
    result.state = step(std::as_const(result.state), t_k, h, std::as_const(command));
    ++result.plant_steps;
    result.t_s = t_next;
    using ObserverReturn =
        decltype(observer(result.t_s, std::as_const(result.state), std::as_const(command)));
    if constexpr (std::is_same_v<ObserverReturn, bool>) {
      if (!observer(result.t_s, std::as_const(result.state), std::as_const(command))) {
        result.stopped_by_observer = true;
        break;
      }
    } else {
      observer(result.t_s, std::as_const(result.state), std::as_const(command));
    }
  }
  return result;
}

/// The same loop without an observer.
template <class State, class Controller, class Step>
[[nodiscard]] LoopResult<State> RunZeroOrderHoldLoop(State state0, double t0_s, double t1_s,
                                                     const LoopTiming& timing,
                                                     Controller&& controller, Step&& step) {
  return RunZeroOrderHoldLoop(std::move(state0), t0_s, t1_s, timing,
                              std::forward<Controller>(controller), std::forward<Step>(step),
                              [](double, const State&, const auto&) {});
}

}  // namespace arclmi::sim
