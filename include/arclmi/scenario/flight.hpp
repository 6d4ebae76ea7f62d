#pragma once
/// @file
/// The closed loop of a mission: quadrotor plant (RK4 at plant_dt_s), the air (an env::WindField,
/// sampled once per plant step and held over it), a flight controller (called every
/// plant_steps_per_control plant steps, its rotor commands held in between: ZOH), and the
/// reference (waypoints with restarts, or the comparison's sinusoidal altitude). Built on
/// sim::RunZeroOrderHoldLoop. Deterministic; no clock, no file: the runner times the flights and
/// writes their outputs (runner/timed_flight.hpp, runner/mission_runs.hpp).
///
/// The loop, FlyMission(plant, wind, reference, controller, loop, monitor), is given its parts and
/// returns a FlightRecord; it does not read the mission's FlightConfig. FlyMission(config, ...)
/// builds the parts from a FlightConfig (PlantOf, env::WindField(config.wind), config.reference,
/// MakeController, LoopConfigOf) and returns the record with the config (FlightResult).
///
/// Payload: carried from the start (ParamsWithPayload, errata 23) and released at
/// payload.release_time_s or when a waypoint's release action fires (ParamsAfterRelease,
/// Table 3.2). The controller never learns of it except through its own estimates.
///
/// Before flying: a failed controller design or a start whose hover trim (the loaded vehicle's)
/// needs a rotor beyond omega_max ends the run as infeasible, nothing flown; its flight metrics
/// are NaN (null in summary.json, with the reason).
///
/// The run stops early on a non-finite state, ground contact (h <= ground_altitude_m) or a tilt
/// past max_tilt_deg (angle between z_B and down), or when the caller's FlightMonitor says so;
/// FlightMetrics::status names the reason.

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "arclmi/controllers/controller_entry.hpp"
#include "arclmi/controllers/flight_controller.hpp"
#include "arclmi/env/wind_field.hpp"
#include "arclmi/estimation/navigation_system.hpp"
#include "arclmi/guidance/waypoints.hpp"
#include "arclmi/report/time_series_log.hpp"
#include "arclmi/vehicle/payload.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::scenario {

/// A waypoint plan for the guidance of guidance/waypoints.hpp.
struct WaypointPlan {
  guidance::GuidanceConfig config;
  std::vector<guidance::Waypoint> waypoints;
};

/// A box-shaped building standing on the ground (for the inspection's clearance and figure).
struct Building {
  double north_min_m = 0.0, north_max_m = 0.0;  ///< [m] extent along N
  double east_min_m = 0.0, east_max_m = 0.0;    ///< [m] extent along E
  double height_m = 0.0;                        ///< [m] roof height
};

/// Where the reference comes from.
using ReferenceSource = std::variant<WaypointPlan, guidance::SinusoidalAltitudeReference>;

/// The vehicle a flight flies: the plant's base parameters, the payload it carries from t = 0 and
/// its start. The rotors start at the zero-torque hover trim of the true (loaded) mass.
struct FlightPlant {
  vehicle::QuadrotorParams params;          ///< base plant parameters (Table 3.1 + rotor limits)
  std::optional<vehicle::Payload> payload;  ///< carried from t = 0 (none: bare vehicle)
  Eigen::Vector3d initial_p_N_m{0.0, 0.0, -10.0};             ///< [m] start position (NED)
  Eigen::Vector3d initial_v_N_mps = Eigen::Vector3d::Zero();  ///< [m/s] start velocity
  double initial_psi_rad = 0.0;                               ///< [rad] start heading
};

/// How the loop runs and what it measures with and records, the vehicle, the air, the reference
/// and the controller aside (the fields of FlightConfig of the same names).
struct FlightLoopConfig {
  double duration_s = 60.0;          ///< [s] simulated time
  double plant_dt_s = 1e-3;          ///< [s] RK4 step of the plant
  double controller_rate_hz = 1000;  ///< [Hz] controller rate; 1/(N plant_dt_s)
  double log_period_s = 0.01;        ///< [s] row spacing of the log (metrics use every step)
  double max_tilt_deg = 90.0;        ///< [deg] stop when the tilt exceeds this
  double ground_altitude_m = 0.0;    ///< [m] stop when h <= this (ground contact)
  /// [s] window for max_altitude_error_gust_m; none if empty.
  std::optional<std::pair<double, double>> gust_window_s;
  /// [s] start of the window of mean_altitude_error_after_m; none if empty.
  std::optional<double> late_window_start_s;
  /// Buildings near the path: the smallest distance flown from them is reported.
  std::vector<Building> buildings;
  /// What the controller and the guidance measure with (FlightConfig::navigation).
  estimation::NavigationSpec navigation;
};

/// Everything that defines one closed-loop flight.
struct FlightConfig {
  std::string name;                         ///< mission name, for reports
  vehicle::QuadrotorParams plant;           ///< base plant parameters (Table 3.1 + rotor limits)
  std::optional<vehicle::Payload> payload;  ///< carried from t = 0 (none: bare vehicle)
  /// The controller's model (mission files: `controller.model`, by default the flown vehicle
  /// without the payload): every controller is built for it, not for the plant, and the
  /// estimates start from it (Table 3.1, bare: m_hat = 1.282 kg). Its rotor limits are replaced
  /// by the plant's (ControllerModel()) so the controller allocates where the motors clamp.
  vehicle::QuadrotorParams controller_model;
  /// The controller: a registered name (controllers/registry.hpp).
  std::string controller = "arc-lmi";
  /// The mission's design values ("section.key" -> value); each controller reads those of its
  /// schema and takes its defaults for the rest.
  controllers::DesignValues design_values;
  ReferenceSource reference;
  env::WindFieldOptions wind;

  Eigen::Vector3d initial_p_N_m{0.0, 0.0, -10.0};             ///< [m] start position (NED)
  Eigen::Vector3d initial_v_N_mps = Eigen::Vector3d::Zero();  ///< [m/s] start velocity
  double initial_psi_rad = 0.0;                               ///< [rad] start heading
  /// Rotors start at the zero-torque hover trim of the true (loaded) mass.

  double duration_s = 60.0;          ///< [s] simulated time
  double plant_dt_s = 1e-3;          ///< [s] RK4 step of the plant
  double controller_rate_hz = 1000;  ///< [Hz] autopilot rate; 1/(N plant_dt_s)
  double log_period_s = 0.01;        ///< [s] row spacing of the log (metrics use every step)

  double max_tilt_deg = 90.0;      ///< [deg] stop when the tilt exceeds this
  double ground_altitude_m = 0.0;  ///< [m] stop when h <= this (ground contact)

  /// [s] window for max_altitude_error_gust_m (the comparison's 5-12 s gust); none if empty.
  std::optional<std::pair<double, double>> gust_window_s;
  /// [s] start of the window of mean_altitude_error_after_m (the comparison's 15 s); none if empty.
  std::optional<double> late_window_start_s;

  /// Buildings near the path: the runner reports the smallest distance flown from them.
  std::vector<Building> buildings;

  /// What the controller and the guidance measure with (thesis Figure 3.4): profile `ideal`
  /// (the default) hands them the true state; `rtk` or `gps` the sensors of that profile and the
  /// navigation filter (estimation/navigation_system.hpp), aligned at the start pose for the
  /// estimator's alignment_s before t = 0. The tracking errors stay measured against the truth.
  estimation::NavigationSpec navigation;

  /// [m] the thesis's claimed bound on ||xi_e|| (0.1 delivery, 0.2 inspection; 0 = none): drawn
  /// in the error figure and reported, not enforced.
  double claimed_max_position_error_m = 0.0;

  /// Throws std::invalid_argument naming field, value, allowed range and unit.
  void Validate() const;
};

/// How a flight ended.
enum class FlightStatus {
  kOk,              ///< ran for duration_s
  kNonFiniteState,  ///< the plant state became NaN / Inf
  kGroundContact,   ///< h <= ground_altitude_m
  kAttitudeLimit,   ///< tilt > max_tilt_deg
  kDesignFailed,    ///< the controller's design failed, e.g. an LMI (nothing flown)
  /// the loaded vehicle's hover trim needs a rotor faster than omega_max (nothing flown)
  kHoverBeyondRotorLimit,
  kAborted,  ///< the FlightMonitor asked to stop (e.g. SIGINT)
};
/// "ok", "non-finite-state", "ground-contact", "attitude-limit", "design-failed",
/// "hover-beyond-rotor-limit", "aborted".
[[nodiscard]] const char* ToString(FlightStatus status);
/// False for the statuses decided before anything flew (design-failed, hover-beyond-rotor-limit).
[[nodiscard]] bool Flown(FlightStatus status);
/// Ran for the whole duration_s (kOk), whether or not the mission was done.
[[nodiscard]] inline bool RanToEnd(FlightStatus status) { return status == FlightStatus::kOk; }

struct FlightMetrics;
/// The one outcome of a flight (summary.json's `status`):
/// - "completed": ran to the end and the mission is done (every waypoint reached and held; a
///   reference without waypoints: flown to the end);
/// - "unfinished": ran to the end, the mission not done (FlightMetrics::reason says what is left);
/// - "crashed": non-finite state, ground contact or attitude limit (reason and time);
/// - "infeasible": decided before flying (the controller's design failed, or the start's hover
///   trim exceeds the rotor limit, with the numbers);
/// - "aborted": the FlightMonitor stopped it (SIGINT, SIGTERM).
/// FlightMetrics::completed is true exactly when this is "completed".
[[nodiscard]] const char* RunStatus(const FlightMetrics& metrics);

/// The figures of merit of one flight (the keys of summary.json).
struct FlightMetrics {
  FlightStatus status = FlightStatus::kOk;
  std::string reason;                    ///< human-readable, with the time
  double stop_time_s = 0.0;              ///< [s] when the run ended
  std::string failed_channel;            ///< the controller part whose design failed
  bool completed = false;                ///< ran to the end and (waypoints) every waypoint reached
  double max_position_error_m = 0.0;     ///< max ||xi_d - xi|| incl. the errors before restarts
  double rms_position_error_m = 0.0;     ///< over controller steps
  double max_altitude_error_m = 0.0;     ///< max |h - h_d|
  double max_pre_restart_error_m = 0.0;  ///< max ||xi_d - xi|| just before a guidance restart
  /// [m] max and rms over controller steps of the distance to the planned path (the leg being
  /// flown, guidance/planned_path.hpp): unlike ||xi_d - xi|| no restart of the trajectory
  /// generator resets it. Without waypoints (the sinusoidal reference) it is ||xi_d - xi||.
  double max_path_deviation_m = 0.0;
  double rms_path_deviation_m = 0.0;
  /// [s] when the mission completed (every waypoint reached and held; the end of the run for a
  /// reference without waypoints that ran to the end); NaN when it did not.
  double completion_time_s = std::numeric_limits<double>::quiet_NaN();
  /// max Omega_i / Omega_max of the plant's rotors, from the start's trim on (the log's first
  /// row included); NaN when nothing flew
  double max_rotor_speed_ratio = 0.0;
  /// [-] the largest rotor speed of the loaded vehicle's hover trim at the start, over omega_max
  /// (above 1: kHoverBeyondRotorLimit)
  double start_hover_rotor_speed_ratio = 0.0;
  double rotor_saturation_fraction = 0.0;  ///< fraction of controller steps with a clamped rotor
  /// [N m] largest |realised - commanded| roll or pitch torque over controller steps, realised =
  /// what the rotor commands give through the mixing (3.18) of the controller's model: the roll
  /// and pitch authority the allocation gave up at the rotor limits (yaw is given up first)
  double max_roll_pitch_torque_shortfall_nm = 0.0;
  double max_tilt_deg = 0.0;  ///< [deg] largest tilt flown
  /// [m] smallest distance from the vehicle's centre to any building (inf without buildings)
  double min_building_clearance_m = std::numeric_limits<double>::infinity();
  /// [kg] the controller's mass estimate at the end (its telemetry column mass_estimate_kg; NaN
  /// for a controller without one)
  double mass_estimate_final_kg = 0.0;
  double true_mass_final_kg = 0.0;       ///< [kg] plant mass at the end
  std::optional<double> release_time_s;  ///< [s] when the payload was released
  /// [-] |m_hat - m| / m just before the release and 5 s after it (NaN without release).
  double mass_error_before_release = 0.0;
  double mass_error_5s_after_release = 0.0;
  /// [m] in gust_window_s (0 without a window; NaN when the flight ended before the window)
  double max_altitude_error_gust_m = 0.0;
  /// [m] from late_window_start_s (0 without a window; NaN when the flight ended before it)
  double mean_altitude_error_after_m = 0.0;
  double sim_time_s = 0.0;                   ///< [s] simulated
  /// [s] wall-clock time of the simulation loop (set by the runner that timed it,
  /// FlyMissionTimed; 0 otherwise)
  double wall_time_s = 0.0;
  /// [s] CPU time of this thread in the loop (on a shared machine wall time overstates the cost;
  /// set by the runner that timed it, FlyMissionTimed; 0 otherwise)
  double cpu_time_s = 0.0;
  std::size_t waypoints_reached = 0;
  std::size_t waypoints_total = 0;
  /// The waypoint being flown to when the run ended (index; waypoints_total once complete), and
  /// the closest the guidance's measured position came to it since it became active [m] and
  /// when [s] (NaN if no finite measurement).
  std::size_t active_waypoint = 0;
  double closest_to_active_waypoint_m = std::numeric_limits<double>::quiet_NaN();
  double closest_to_active_waypoint_t_s = std::numeric_limits<double>::quiet_NaN();
  /// [s] when the controller's share of horizontally limited steps
  /// (controllers::kHorizontalLimitedShareColumn) first reached kBeyondAuthorityShare: the
  /// vehicle held at its tilt authority (a wind it cannot hold station in); NaN if never or for
  /// a controller without the column. [m/s] the wind's horizontal speed at the vehicle then.
  double beyond_tilt_authority_t_s = std::numeric_limits<double>::quiet_NaN();
  double beyond_tilt_authority_wind_mps = std::numeric_limits<double>::quiet_NaN();
  /// With sensors: the estimate the controller was given against the truth, over the controller
  /// steps, and the measurements each innovation gate rejected. Empty with the ideal profile.
  std::optional<estimation::EstimationErrors> estimation_errors;
  std::int64_t gps_rejected = 0;   ///< GPS position and velocity fixes the gates rejected
  std::int64_t baro_rejected = 0;  ///< barometer observations rejected
  std::int64_t mag_rejected = 0;   ///< magnetometer observations rejected
  /// Why the error metrics are NaN (the tracking error was not finite at some step); empty if
  /// they are not.
  std::string non_finite_error_reason;
};

/// The column names of FlightResult::log (units in the names).
[[nodiscard]] std::vector<std::string> FlightLogColumns();
/// The columns appended to the log of a flight with sensors: the estimate the controller was
/// given (position, velocity, attitude), its errors against the truth, the filter's 3-sigma
/// position bounds at its fusion horizon, the last GPS position innovation, its test ratio and
/// the GPS fixes rejected so far.
[[nodiscard]] std::vector<std::string> EstimationLogColumns();

/// What the loop returns: the metrics, the log, the guidance's events, the controller's design
/// summary and checks.
struct FlightRecord {
  FlightMetrics metrics;
  report::TimeSeriesLog log{FlightLogColumns()};  ///< rows every log_period_s
  std::vector<guidance::GuidanceEvent> events;    ///< waypoint events (empty otherwise)
  controllers::DesignSummary design;
  /// What the controller checked about the flight (FlightController::FlightChecks(); empty for
  /// one that checks nothing, or when the design failed).
  nlohmann::json checks = nlohmann::json::object();
};

/// A flight's record with the mission config it was flown from (FlyMission(config, ...)).
struct FlightResult : FlightRecord {
  FlightConfig config;
};

/// Called by FlyMission every kFlightMonitorPeriodS of simulated time with the time reached [s];
/// returning false stops the flight (FlightStatus::kAborted). For progress display and
/// interruption at the I/O edge; it must not throw.
using FlightMonitor = std::function<bool(double t_s)>;
/// [s] simulated time between two FlightMonitor calls.
inline constexpr double kFlightMonitorPeriodS = 0.05;

/// The model a flight's controller is built for: config.controller_model with the plant's rotor
/// limits (the controller allocates where the motors clamp).
[[nodiscard]] vehicle::QuadrotorParams ControllerModel(const FlightConfig& config);

/// The controller of a flight: the registry's factory for config.controller with the controller
/// model (its rotor limits the plant's), config.design_values and the controller period. Throws
/// std::invalid_argument for an unknown name or bad design values.
[[nodiscard]] std::unique_ptr<controllers::FlightController> MakeController(
    const FlightConfig& config);

/// The parts of a FlightConfig the loop takes (copies of its fields).
[[nodiscard]] FlightPlant PlantOf(const FlightConfig& config);
[[nodiscard]] FlightLoopConfig LoopConfigOf(const FlightConfig& config);

/// Throws std::invalid_argument (naming field, value, allowed range and unit) unless the loop
/// can fly these parts (FlightConfig::Validate checks them, and the controller's fields).
void ValidateFlight(const FlightPlant& plant, const ReferenceSource& reference,
                    const FlightLoopConfig& loop);

/// The loop: flies `plant` in `wind` after `reference` with `controller` (built for this flight:
/// its period 1 / loop.controller_rate_hz) as `loop` says. No clock, no file, no mission config.
/// Throws std::invalid_argument for invalid parts (ValidateFlight); a failed design, a crash or
/// an abort by `monitor` is a record (metrics.status), not an exception.
[[nodiscard]] FlightRecord FlyMission(const FlightPlant& plant, env::WindField wind,
                                      const ReferenceSource& reference,
                                      controllers::FlightController& controller,
                                      const FlightLoopConfig& loop,
                                      const FlightMonitor& monitor = {});

/// The loop on the parts of `config` with `controller` (built for it: its period the config's
/// controller period; config.controller and design_values are not read). Throws
/// std::invalid_argument for an invalid config.
[[nodiscard]] FlightResult FlyMission(const FlightConfig& config,
                                      controllers::FlightController& controller,
                                      const FlightMonitor& monitor = {});

/// MakeController(config), then FlyMission. Untimed (metrics.wall_time_s and cpu_time_s 0): the
/// runner times its flights (runner/timed_flight.hpp).
[[nodiscard]] FlightResult FlyMission(const FlightConfig& config,
                                      const FlightMonitor& monitor = {});

}  // namespace arclmi::scenario
