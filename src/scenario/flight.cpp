#include "arclmi/scenario/flight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "arclmi/controllers/registry.hpp"
#include "arclmi/guidance/planned_path.hpp"
#include "arclmi/scenario/plant_truth.hpp"
#include "arclmi/sim/multi_rate_loop.hpp"
#include "arclmi/sim/plant_step.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::scenario {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void Fail(const std::string& field, double value, const std::string& allowed,
                       const std::string& unit) {
  std::ostringstream msg;
  msg << "flight." << field << " = " << value << ": allowed " << allowed << " [" << unit << "]";
  throw std::invalid_argument(msg.str());
}

// [rad] (phi, theta, psi), the ZYX Euler angles of q_NB.
Eigen::Vector3d EulerVector(const Eigen::Quaterniond& q_NB) {
  const vehicle::EulerAngles e = vehicle::EulerFromQuaternion(q_NB);
  return {e.phi_rad, e.theta_rad, e.psi_rad};
}

/// The plant's state as measured, and the accelerometer's specific force R^T (a - g e3) of the
/// plant's forces (vehicle::SpecificForceBody) in the air of the last step.
controllers::Measurement Measure(double t_s, const vehicle::QuadrotorState& s,
                                 const Eigen::Vector3d& v_wind_N,
                                 const vehicle::QuadrotorParams& params,
                                 const vehicle::QuadrotorDerivedParams& derived) {
  controllers::Measurement m;
  m.t_s = t_s;
  m.p_N_m = s.p_N;
  m.v_N_mps = s.v_N;
  m.euler_rad = EulerVector(s.q_NB);
  m.q_NB = s.q_NB.normalized();
  m.w_B_radps = s.w_B;
  m.omega_radps = s.omega_radps;
  m.specific_force_B_mps2 = vehicle::SpecificForceBody(s, v_wind_N, params, derived);
  return m;
}

// The measurement with sensors (Figure 3.4): the IMU's rates and specific force less the
// filter's bias estimates for the inner loop, the filter's attitude, position and velocity for
// the outer one; the rotor speeds are the plant's (the ESCs report them).
controllers::Measurement Measure(double t_s, const estimation::NavigationOutput& nav,
                                 const vehicle::QuadrotorState& s) {
  controllers::Measurement m;
  m.t_s = t_s;
  m.p_N_m = nav.p_N_m;
  m.v_N_mps = nav.v_N_mps;
  m.q_NB = nav.q_NB.normalized();
  m.euler_rad = EulerVector(m.q_NB);
  m.w_B_radps = nav.w_B_radps;
  m.omega_radps = s.omega_radps;
  m.specific_force_B_mps2 = nav.f_B_mps2;
  return m;
}

bool StateFinite(const vehicle::QuadrotorState& s) {
  return s.p_N.allFinite() && s.v_N.allFinite() && s.q_NB.coeffs().allFinite() &&
         s.w_B.allFinite() && s.omega_radps.allFinite();
}

// cos of the angle between z_B and down: R_NB(2, 2) = 1 - 2 (x^2 + y^2) / |q|^2.
double CosTilt(const vehicle::QuadrotorState& s) {
  const Eigen::Quaterniond& q = s.q_NB;
  return 1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y()) / q.squaredNorm();
}

// [m] distance from p (NED) to a box building (0 inside).
double DistanceToBuilding(const Eigen::Vector3d& p_N, const Building& b) {
  const double h = -p_N.z();
  const double dn = std::max({b.north_min_m - p_N.x(), 0.0, p_N.x() - b.north_max_m});
  const double de = std::max({b.east_min_m - p_N.y(), 0.0, p_N.y() - b.east_max_m});
  const double dh = std::max({-h, 0.0, h - b.height_m});
  return std::sqrt(dn * dn + de * de + dh * dh);
}

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Why a waypoint flight that ran to the end is completed or unfinished: the waypoint it was
// still flying to (1-based, with the closest approach and the radius) or the hold that had not
// ended.
std::string WaypointOutcomeReason(const FlightMetrics& m, const WaypointPlan& plan,
                                  const guidance::WaypointGuidance& g, double duration_s) {
  std::ostringstream why;
  const std::size_t total = plan.waypoints.size();
  if (g.completed()) {
    why << "ran " << m.sim_time_s << " s; every waypoint reached and held by t = "
        << m.completion_time_s << " s";
    return why.str();
  }
  if (std::isfinite(m.beyond_tilt_authority_t_s)) {
    // Held at its limits: the horizontal demand cut to the tilt authority on nearly every step.
    why << (m.beyond_tilt_authority_wind_mps > 0.0 ? "wind" : "horizontal demand")
        << " beyond the tilt authority at t = " << m.beyond_tilt_authority_t_s << " s (";
    if (m.beyond_tilt_authority_wind_mps > 0.0) {
      why << m.beyond_tilt_authority_wind_mps << " m/s horizontal wind at the vehicle; ";
    }
    why << "the horizontal demand cut to the limit on at least "
        << controllers::kBeyondAuthorityShare * 100
        << " % of the controller's steps over 5 s); ";
  }
  const std::size_t k = g.active_waypoint();
  if (g.holding()) {
    const auto& events = g.events();
    const auto reached = std::find_if(events.rbegin(), events.rend(), [&](const auto& e) {
      return e.kind == guidance::GuidanceEvent::Kind::kReached && e.waypoint == k;
    });
    why << "waypoint " << k + 1 << " of " << total << " reached";
    if (reached != events.rend()) why << " at t = " << reached->t_s << " s";
    why << ", but its " << plan.waypoints[k].hold_s << " s hold had not ended by " << duration_s
        << " s";
  } else {
    why << "waypoint " << k + 1 << " of " << total << " not reached; ";
    if (std::isfinite(m.closest_to_active_waypoint_m)) {
      why << "closest " << m.closest_to_active_waypoint_m << " m at t = "
          << m.closest_to_active_waypoint_t_s << " s";
    } else {
      why << "no finite position measured";
    }
    why << " (reach radius " << plan.config.reached_radius_m << " m)";
  }
  why << "; " << m.waypoints_reached << " of " << total << " reached in " << m.sim_time_s << " s";
  return why.str();
}

// What the controller produced at one call; held by the loop until the next call.
struct ControlOutput {
  Eigen::Vector4d omega_cmd_radps = Eigen::Vector4d::Zero();
};

}  // namespace

const char* ToString(FlightStatus status) {
  switch (status) {
    case FlightStatus::kOk:
      return "ok";
    case FlightStatus::kNonFiniteState:
      return "non-finite-state";
    case FlightStatus::kGroundContact:
      return "ground-contact";
    case FlightStatus::kAttitudeLimit:
      return "attitude-limit";
    case FlightStatus::kDesignFailed:
      return "design-failed";
    case FlightStatus::kHoverBeyondRotorLimit:
      return "hover-beyond-rotor-limit";
    case FlightStatus::kAborted:
      return "aborted";
  }
  return "unknown";
}

bool Flown(FlightStatus status) {
  return status != FlightStatus::kDesignFailed && status != FlightStatus::kHoverBeyondRotorLimit;
}

const char* RunStatus(const FlightMetrics& m) {
  switch (m.status) {
    case FlightStatus::kOk:
      return m.completed ? "completed" : "unfinished";
    case FlightStatus::kNonFiniteState:
    case FlightStatus::kGroundContact:
    case FlightStatus::kAttitudeLimit:
      return "crashed";
    case FlightStatus::kDesignFailed:
    case FlightStatus::kHoverBeyondRotorLimit:
      return "infeasible";
    case FlightStatus::kAborted:
      return "aborted";
  }
  return "unknown";
}

namespace {

// The loop's rates, windows and stop limits.
void ValidateLoop(const FlightLoopConfig& loop) {
  if (!std::isfinite(loop.duration_s) || loop.duration_s <= 0.0)
    Fail("duration_s", loop.duration_s, "(0, inf)", "s");
  if (!std::isfinite(loop.plant_dt_s) || loop.plant_dt_s <= 0.0 || loop.plant_dt_s > 0.01)
    Fail("plant_dt_s", loop.plant_dt_s, "(0, 0.01]", "s");
  (void)sim::LoopTiming::FromRates(loop.plant_dt_s, loop.controller_rate_hz);  // throws with its message
  if (!std::isfinite(loop.log_period_s) || loop.log_period_s <= 0.0)
    Fail("log_period_s", loop.log_period_s, "(0, inf)", "s");
  if (!std::isfinite(loop.max_tilt_deg) || loop.max_tilt_deg <= 0.0 || loop.max_tilt_deg > 180.0)
    Fail("max_tilt_deg", loop.max_tilt_deg, "(0, 180]", "deg");
  if (!std::isfinite(loop.ground_altitude_m))
    Fail("ground_altitude_m", loop.ground_altitude_m, "finite", "m");
}

}  // namespace

void FlightConfig::Validate() const {
  plant.Validate();
  controller_model.Validate();
  try {
    controllers::RequireController(controller).check(design_values);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("flight.controller: ") + e.what());
  }
  ValidateFlight(PlantOf(*this), reference, LoopConfigOf(*this));
}

void ValidateFlight(const FlightPlant& plant, const ReferenceSource& reference,
                    const FlightLoopConfig& loop) {
  plant.params.Validate();
  if (plant.payload) plant.payload->Validate();
  ValidateLoop(loop);
  const Eigen::Vector3d& initial_p_N_m = plant.initial_p_N_m;
  if (!initial_p_N_m.allFinite() || !plant.initial_v_N_mps.allFinite() ||
      !std::isfinite(plant.initial_psi_rad))
    throw std::invalid_argument(
        "flight.initial_*: the initial position, velocity and heading must be finite");
  if (-initial_p_N_m.z() <= loop.ground_altitude_m)
    Fail("initial altitude", -initial_p_N_m.z(), "> ground_altitude_m", "m");
  if (const auto* plan = std::get_if<WaypointPlan>(&reference)) {
    plan->config.Validate();
    if (plan->waypoints.empty())
      throw std::invalid_argument("flight.waypoints: empty list (need >= 1)");
  }
  if (loop.gust_window_s && !(loop.gust_window_s->second >= loop.gust_window_s->first))
    Fail("gust_window_s.end", loop.gust_window_s->second, ">= start", "s");
  try {
    loop.navigation.sensors.Validate();
    if (!loop.navigation.Ideal()) {
      (void)estimation::FilterConfigForFlight(loop.navigation, plant.params.g_mps2, initial_p_N_m,
                                              plant.initial_v_N_mps);
      estimation::RequireSensorsWithinPlantRate(loop.navigation.sensors, loop.plant_dt_s);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("flight.") + e.what());
  }
}


// The plant's columns are the truth, with sensors too (phi_rad, theta_rad, psi_rad: the ZYX Euler
// angles of B in N); the estimate the controller flew on is in EstimationLogColumns' *_est_*.
std::vector<std::string> FlightLogColumns() {
  return {"t_s",
          "n_m",
          "e_m",
          "h_m",
          "n_d_m",
          "e_d_m",
          "h_d_m",
          "v_n_mps",
          "v_e_mps",
          "h_dot_mps",
          "phi_rad",
          "theta_rad",
          "psi_rad",
          "phi_cmd_rad",
          "theta_cmd_rad",
          "psi_cmd_rad",
          "omega1_radps",
          "omega2_radps",
          "omega3_radps",
          "omega4_radps",
          "omega1_ratio",
          "omega2_ratio",
          "omega3_ratio",
          "omega4_ratio",
          "thrust_newton",
          "wind_n_mps",
          "wind_e_mps",
          "wind_d_mps",
          "mass_true_kg",
          "mass_estimate_kg",
          "position_error_m",
          "altitude_error_m",
          "rotor_saturated",
          "waypoint_index",
          "payload_on_board"};
}

std::vector<std::string> EstimationLogColumns() {
  return {"n_est_m",
          "e_est_m",
          "h_est_m",
          "v_n_est_mps",
          "v_e_est_mps",
          "h_dot_est_mps",
          "phi_est_rad",
          "theta_est_rad",
          "psi_est_rad",
          "position_estimate_error_m",
          "attitude_estimate_error_deg",
          "n_3sigma_m",
          "e_3sigma_m",
          "h_3sigma_m",
          "gps_innovation_n_m",
          "gps_innovation_e_m",
          "gps_innovation_d_m",
          "gps_test_ratio",
          "gps_rejected"};
}

vehicle::QuadrotorParams ControllerModel(const FlightConfig& config) {
  // The controller knows the plant's rotor limits: it allocates where the motors clamp.
  vehicle::QuadrotorParams model = config.controller_model;
  model.omega_min_radps = config.plant.omega_min_radps;
  model.omega_max_radps = config.plant.omega_max_radps;
  return model;
}

std::unique_ptr<controllers::FlightController> MakeController(const FlightConfig& config) {
  const vehicle::QuadrotorParams model = ControllerModel(config);
  const double period_s =
      sim::LoopTiming::FromRates(config.plant_dt_s, config.controller_rate_hz).ControlPeriodS();
  return controllers::RequireController(config.controller)
      .make(model, config.design_values, period_s);
}

FlightPlant PlantOf(const FlightConfig& config) {
  return {config.plant, config.payload, config.initial_p_N_m, config.initial_v_N_mps,
          config.initial_psi_rad};
}

FlightLoopConfig LoopConfigOf(const FlightConfig& config) {
  return {config.duration_s,        config.plant_dt_s,        config.controller_rate_hz,
          config.log_period_s,      config.max_tilt_deg,      config.ground_altitude_m,
          config.gust_window_s,     config.late_window_start_s, config.buildings,
          config.navigation};
}

FlightResult FlyMission(const FlightConfig& config, const FlightMonitor& monitor) {
  config.Validate();
  const std::unique_ptr<controllers::FlightController> controller = MakeController(config);
  return FlyMission(config, *controller, monitor);
}

namespace {

// One flight on sim::RunZeroOrderHoldLoop: what the loop carries between its calls (the plant's
// parameters, which the payload's release changes, the air, the guidance, the navigation, the
// running metrics and the log row) and the loop's three steps (Control, Step, Observe).
// `config` is the loop's (FlightLoopConfig), `plant` the vehicle and its start.
struct Flight {
  Flight(const FlightPlant& flight_plant, env::WindField&& air, const ReferenceSource& ref_source,
         controllers::FlightController& controller, const FlightLoopConfig& loop,
         const FlightMonitor& flight_monitor, FlightRecord& flight_result)
      : config(loop),
        plant(flight_plant),
        reference(ref_source),
        ap(controller),
        monitor(flight_monitor),
        result(flight_result),
        m(flight_result.metrics),
        base(flight_plant.params),
        params(plant.payload ? vehicle::ParamsWithPayload(base, *plant.payload) : base),
        released_params(plant.payload ? vehicle::ParamsAfterRelease(base, *plant.payload) : base),
        payload_on_board(plant.payload.has_value() && plant.payload->mass_kg > 0.0),
        derived(vehicle::DeriveParams(params)),
        omega_max(base.omega_max_radps),
        wind(std::move(air)),
        min_cos_tilt(std::cos(loop.max_tilt_deg / kRadToDeg)) {
    std::vector<std::string> columns = FlightLogColumns();
    if (!config.navigation.Ideal()) {
      for (std::string& col : EstimationLogColumns()) columns.push_back(std::move(col));
    }
    result.log = report::TimeSeriesLog(columns);
    result.design = ap.design();
    m.true_mass_final_kg = params.mass_kg;
    if (const auto* plan = std::get_if<WaypointPlan>(&reference))
      m.waypoints_total = plan->waypoints.size();
  }

  // Decided before flying: the metrics of a flight are those of nothing (NaN, null in the
  // summary with the reason), not the zeros of a flight that never moved.
  void NotFlown(FlightStatus status, std::string reason) {
    m.status = status;
    m.reason = std::move(reason);
    for (double* x :
         {&m.max_position_error_m, &m.rms_position_error_m, &m.max_altitude_error_m,
          &m.max_pre_restart_error_m, &m.max_path_deviation_m, &m.rms_path_deviation_m,
          &m.max_rotor_speed_ratio, &m.rotor_saturation_fraction,
          &m.max_roll_pitch_torque_shortfall_nm, &m.max_tilt_deg, &m.min_building_clearance_m,
          &m.mass_estimate_final_kg, &m.max_altitude_error_gust_m,
          &m.mean_altitude_error_after_m})
      *x = kNaN;
    m.mass_error_before_release = kNaN;
    m.mass_error_5s_after_release = kNaN;
  }

  // False (and the metrics say why) when the flight is decided before flying: a start the
  // rotors cannot hold (the loaded vehicle's hover trim beyond the rotor limit: the plant would
  // start with its rotors above omega_max, and the first step would clamp them), or a failed
  // design.
  bool Feasible() {
    const Eigen::Vector4d hover_radps = vehicle::HoverRotorSpeeds(params);
    m.start_hover_rotor_speed_ratio = hover_radps.maxCoeff() / omega_max;
    if (m.start_hover_rotor_speed_ratio > 1.0) {
      std::ostringstream why;
      why << "the start's hover trim needs a rotor at " << hover_radps.maxCoeff() << " rad/s, "
          << m.start_hover_rotor_speed_ratio << " of the " << omega_max
          << " rad/s rotor limit: the " << params.mass_kg << " kg vehicle weighs "
          << params.mass_kg * params.g_mps2 << " N, the four rotors give at most "
          << 4.0 * params.k_t_ns2 * omega_max * omega_max << " N; nothing flown";
      NotFlown(FlightStatus::kHoverBeyondRotorLimit, why.str());
      return false;
    }
    if (!result.design.ok) {
      m.failed_channel = result.design.failed_part;
      NotFlown(FlightStatus::kDesignFailed, "autopilot design failed: " + result.design.reason);
      return false;
    }
    return true;
  }

  // The start: the controller's telemetry, the hover state, the guidance, the sensors and the
  // filter (aligned at the start pose before t = 0: the filter sees the plant at the start of
  // every plant step, so the controller at t reads the samples up to t - plant_dt_s).
  void Start() {
    telemetry.resize(ap.telemetry_columns().size());
    mass_column = controllers::FindTelemetryColumn(ap, controllers::kMassEstimateColumn);
    limited_share_column =
        controllers::FindTelemetryColumn(ap, controllers::kHorizontalLimitedShareColumn);
    s0 = vehicle::HoverState(plant.initial_p_N_m, plant.initial_psi_rad, params);
    s0.v_N = plant.initial_v_N_mps;
    sinusoid = std::get_if<guidance::SinusoidalAltitudeReference>(&reference);
    if (const auto* plan = std::get_if<WaypointPlan>(&reference)) {
      waypoints.emplace(plan->config, plan->waypoints, 0.0, s0.p_N, s0.v_N, plant.initial_psi_rad);
      planned_path = guidance::PlannedPath(s0.p_N, plan->waypoints);
    }
    // The start (the log's first row) counts: the observer sees only the states after a step.
    m.max_rotor_speed_ratio = s0.omega_radps.maxCoeff() / omega_max;
    if (!config.navigation.Ideal()) {
      nav.emplace(config.navigation, params.g_mps2, s0.p_N, s0.v_N, s0.q_NB, 0.0,
                  config.plant_dt_s);
    }
    m.mass_error_before_release = kNaN;
    m.mass_error_5s_after_release = kNaN;
    row.resize(result.log.columns().size());
    result.log.Reserve(static_cast<std::size_t>(config.duration_s / config.log_period_s) + 2);
  }

  // The controller's mass estimate (its telemetry column; NaN without one).
  double MassEstimate() {
    if (!mass_column) return kNaN;
    ap.Telemetry(telemetry);
    return telemetry[*mass_column];
  }

  void Release(double t_s) {
    if (!payload_on_board) return;
    payload_on_board = false;
    // The telemetry is the last Update's: the estimate just before the release.
    m.mass_error_before_release = std::abs(MassEstimate() - params.mass_kg) / params.mass_kg;
    params = released_params;
    derived = vehicle::DeriveParams(params);
    m.release_time_s = t_s;
  }

  // The controller's call at t_s: measure, guide, command, record.
  ControlOutput Control(double t_s, const vehicle::QuadrotorState& s) {
    if (payload_on_board && t_s >= plant.payload->release_time_s) Release(t_s);
    const controllers::Measurement meas =
        nav ? Measure(t_s, nav->Output(), s) : Measure(t_s, s, last_wind_N, params, derived);
    if (nav) nav->AccumulateErrors(s.p_N, s.v_N, s.q_NB);
    const guidance::Reference ref = Guide(t_s, meas);
    const controllers::Command cmd = ap.Update(meas, ref);
    const double position_error = (ref.p_d_N_m - s.p_N).norm();
    const double altitude_error = std::abs(ref.p_d_N_m.z() - s.p_N.z());
    Track(t_s, s, position_error, altitude_error);
    TrackCommand(t_s, cmd, altitude_error);
    if (t_s + 1e-9 >= next_log_s) Log(t_s, s, meas, ref, cmd, position_error, altitude_error);
    return ControlOutput{cmd.allocation.omega_cmd_radps};
  }

  // The reference at t_s: the waypoint guidance (it knows where the vehicle is from the
  // controller's measurement) or the sinusoid.
  guidance::Reference Guide(double t_s, const controllers::Measurement& meas) {
    if (!waypoints) return sinusoid->Evaluate(t_s);
    std::size_t n_new = 0;
    const guidance::Reference ref = waypoints->Update(t_s, meas.p_N_m, meas.v_N_mps, &n_new);
    const auto& events = waypoints->events();
    for (std::size_t i = events.size() - n_new; i < events.size(); ++i) {
      const guidance::GuidanceEvent& e = events[i];
      if (std::isfinite(e.error_before_restart_m)) {
        m.max_pre_restart_error_m = std::max(m.max_pre_restart_error_m, e.error_before_restart_m);
      }
      if (e.kind == guidance::GuidanceEvent::Kind::kReached) ++m.waypoints_reached;
      if (e.kind == guidance::GuidanceEvent::Kind::kComplete) m.completion_time_s = e.t_s;
      if (e.kind == guidance::GuidanceEvent::Kind::kAction &&
          e.action == guidance::WaypointAction::kReleasePayload) {
        Release(t_s);
      }
    }
    TrackClosestApproach(t_s, meas);
    return ref;
  }

  // The closest approach to the active waypoint since it became active (the guidance's
  // measured position, as it decides "reached").
  void TrackClosestApproach(double t_s, const controllers::Measurement& meas) {
    const std::size_t active = waypoints->active_waypoint();
    if (active != closest_for) {
      closest_for = active;
      m.closest_to_active_waypoint_m = kNaN;
      m.closest_to_active_waypoint_t_s = kNaN;
    }
    if (!waypoints->completed() && active < waypoints->waypoints().size()) {
      const double d = (waypoints->waypoints()[active].PositionNed() - meas.p_N_m).norm();
      if (std::isfinite(d) && !(d >= m.closest_to_active_waypoint_m)) {
        m.closest_to_active_waypoint_m = d;
        m.closest_to_active_waypoint_t_s = t_s;
      }
    }
  }

  // The tracking errors against the truth, the path deviation and the building clearance.
  void Track(double t_s, const vehicle::QuadrotorState& s, double position_error,
             double altitude_error) {
    const double path_deviation =
        waypoints ? planned_path.Distance(s.p_N, *waypoints) : position_error;
    if (std::isfinite(path_deviation)) {
      m.max_path_deviation_m = std::max(m.max_path_deviation_m, path_deviation);
      sum_sq_path += path_deviation * path_deviation;
    } else if (!non_finite_error_t_s) {
      non_finite_error_t_s = t_s;
    }
    if (std::isfinite(position_error)) {
      m.max_position_error_m = std::max(m.max_position_error_m, position_error);
      m.max_altitude_error_m = std::max(m.max_altitude_error_m, altitude_error);
      sum_sq_error += position_error * position_error;
    } else if (!non_finite_error_t_s) {
      non_finite_error_t_s = t_s;
    }
    for (const Building& b : config.buildings) {
      m.min_building_clearance_m =
          std::min(m.min_building_clearance_m, DistanceToBuilding(s.p_N, b));
    }
  }

  // The rotor clamping, the gust and late windows and the mass error 5 s after the release.
  void TrackCommand(double t_s, const controllers::Command& cmd, double altitude_error) {
    ++n_control;
    if (cmd.allocation.AnySaturated()) {
      ++n_saturated;
      // What the allocation realised of the roll and pitch torques (exact when nothing clamps).
      const Eigen::Vector3d& w = cmd.allocation.torque_B_Nm;
      m.max_roll_pitch_torque_shortfall_nm =
          std::max({m.max_roll_pitch_torque_shortfall_nm, std::abs(w(0) - cmd.torque_B_Nm(0)),
                    std::abs(w(1) - cmd.torque_B_Nm(1))});
    }
    if (config.gust_window_s && t_s >= config.gust_window_s->first &&
        t_s <= config.gust_window_s->second) {
      m.max_altitude_error_gust_m = std::max(m.max_altitude_error_gust_m, altitude_error);
      ++n_gust;
    }
    if (config.late_window_start_s && t_s >= *config.late_window_start_s) {
      sum_late += altitude_error;
      ++n_late;
    }
    TrackAuthority(t_s);
    if (m.release_time_s && !after_release_recorded && t_s >= *m.release_time_s + 5.0) {
      m.mass_error_5s_after_release = std::abs(MassEstimate() - params.mass_kg) / params.mass_kg;
      after_release_recorded = true;
    }
  }

  // When the controller was first held at its tilt authority (its limited share reached
  // kBeyondAuthorityShare) and the horizontal wind at the vehicle then.
  void TrackAuthority(double t_s) {
    if (!limited_share_column || std::isfinite(m.beyond_tilt_authority_t_s)) return;
    ap.Telemetry(telemetry);
    if (telemetry[*limited_share_column] >= controllers::kBeyondAuthorityShare) {
      m.beyond_tilt_authority_t_s = t_s;
      m.beyond_tilt_authority_wind_mps = last_wind_N.head<2>().norm();
    }
  }

  // The log's row at t_s (FlightLogColumns, then EstimationLogColumns with sensors).
  void Log(double t_s, const vehicle::QuadrotorState& s, const controllers::Measurement& meas,
           const guidance::Reference& ref, const controllers::Command& cmd, double position_error,
           double altitude_error) {
    next_log_s += config.log_period_s;
    std::size_t c = 0;
    row[c++] = t_s;
    row[c++] = s.p_N.x();
    row[c++] = s.p_N.y();
    row[c++] = -s.p_N.z();
    row[c++] = ref.p_d_N_m.x();
    row[c++] = ref.p_d_N_m.y();
    row[c++] = -ref.p_d_N_m.z();
    row[c++] = s.v_N.x();
    row[c++] = s.v_N.y();
    row[c++] = -s.v_N.z();
    // The true attitude: the ideal measurement's, computed from s.q_NB (with sensors the
    // controller's is the estimate: phi_est_rad, ...).
    const Eigen::Vector3d euler_rad = nav ? EulerVector(s.q_NB) : meas.euler_rad;
    for (int i = 0; i < 3; ++i) row[c++] = euler_rad[i];
    for (int i = 0; i < 3; ++i) row[c++] = cmd.euler_cmd_rad[i];
    for (int i = 0; i < 4; ++i) row[c++] = s.omega_radps[i];
    for (int i = 0; i < 4; ++i) row[c++] = s.omega_radps[i] / omega_max;
    row[c++] = cmd.allocation.thrust_newton;  // the realised collective thrust
    for (int i = 0; i < 3; ++i) row[c++] = last_wind_N[i];
    row[c++] = params.mass_kg;
    row[c++] = MassEstimate();
    row[c++] = position_error;
    row[c++] = altitude_error;
    row[c++] = cmd.allocation.AnySaturated() ? 1.0 : 0.0;
    row[c++] = waypoints ? static_cast<double>(waypoints->active_waypoint()) : 0.0;
    row[c++] = payload_on_board ? 1.0 : 0.0;
    if (nav) LogEstimation(c, s, meas);
    result.log.Append(row);
  }

  // The estimation columns from row[c] on: the estimate, its errors, the filter's 3-sigma
  // position bounds and the last GPS innovation.
  void LogEstimation(std::size_t c, const vehicle::QuadrotorState& s,
                     const controllers::Measurement& meas) {
    row[c++] = meas.p_N_m.x();
    row[c++] = meas.p_N_m.y();
    row[c++] = -meas.p_N_m.z();
    row[c++] = meas.v_N_mps.x();
    row[c++] = meas.v_N_mps.y();
    row[c++] = -meas.v_N_mps.z();
    for (int i = 0; i < 3; ++i) row[c++] = meas.euler_rad[i];
    row[c++] = (meas.p_N_m - s.p_N).norm();
    row[c++] = estimation::AttitudeErrorAngle(s.q_NB, meas.q_NB) * kRadToDeg;
    const estimation::ErrorCovariance& P = nav->filter().covariance();
    for (int i = 0; i < 3; ++i) {
      const int k = estimation::error_index::kPosition + i;
      row[c++] = 3.0 * std::sqrt(std::max(P(k, k), 0.0));
    }
    const estimation::AidStatistics& gps = nav->filter().Statistics(estimation::Aid::kGpsPosition);
    const bool fused = gps.last.t_s >= 0.0;
    for (int i = 0; i < 3; ++i) row[c++] = fused ? gps.last.value(i) : kNaN;
    row[c++] = fused ? gps.last.test_ratio : kNaN;
    row[c++] = static_cast<double>(gps.rejected);
  }

  // The plant over one step in the air sampled at its start (held over it); the sensors see it.
  vehicle::QuadrotorState Step(const vehicle::QuadrotorState& s, double t_s, double dt_s,
                               const ControlOutput& out) {
    const env::WindSample air = wind.Step(t_s, s.p_N, s.v_N, dt_s);
    last_wind_N = air.v_wind_N;
    if (nav) nav->Step(TruthOf(t_s, s, air.v_wind_N, params, derived));
    return sim::StepPlantRk4(s, t_s, dt_s, {out.omega_cmd_radps, air.v_wind_N}, params, derived);
  }

  // Runs every plant step: keep it cheap (no streams unless the run stops).
  bool Observe(double t_s, const vehicle::QuadrotorState& s) {
    if (monitor && t_s >= next_monitor_s) {
      next_monitor_s += kFlightMonitorPeriodS;
      if (!monitor(t_s)) return Stop(FlightStatus::kAborted, t_s, kNaN);
    }
    if (!StateFinite(s)) return Stop(FlightStatus::kNonFiniteState, t_s, kNaN);
    if (-s.p_N.z() <= config.ground_altitude_m) {
      return Stop(FlightStatus::kGroundContact, t_s, -s.p_N.z());
    }
    const double cos_tilt = CosTilt(s);
    lowest_cos_tilt = std::min(lowest_cos_tilt, cos_tilt);
    if (cos_tilt < min_cos_tilt) {
      return Stop(FlightStatus::kAttitudeLimit, t_s,
                  std::acos(std::clamp(cos_tilt, -1.0, 1.0)) * kRadToDeg);
    }
    m.max_rotor_speed_ratio =
        std::max(m.max_rotor_speed_ratio, s.omega_radps.maxCoeff() / omega_max);
    return true;
  }

  bool Stop(FlightStatus status, double t_s, double value) {
    std::ostringstream why;
    m.status = status;
    switch (status) {
      case FlightStatus::kNonFiniteState:
        why << "the plant state became non-finite at t = " << t_s << " s";
        break;
      case FlightStatus::kGroundContact:
        why << "ground contact (h = " << value << " m) at t = " << t_s << " s";
        break;
      case FlightStatus::kAborted:
        why << "interrupted at t = " << t_s << " s";
        break;
      default:
        why << "tilt " << value << " deg > " << config.max_tilt_deg << " deg at t = " << t_s
            << " s";
        break;
    }
    m.reason = why.str();
    return false;
  }

  // The metrics at the end of the loop (t_s reached).
  void Finish(double t_s) {
    m.max_tilt_deg = std::acos(std::clamp(lowest_cos_tilt, -1.0, 1.0)) * kRadToDeg;
    m.sim_time_s = t_s;
    m.stop_time_s = t_s;
    m.rms_position_error_m = n_control > 0 ? std::sqrt(sum_sq_error / n_control) : 0.0;
    m.rms_path_deviation_m = n_control > 0 ? std::sqrt(sum_sq_path / n_control) : 0.0;
    m.rotor_saturation_fraction =
        n_control > 0 ? static_cast<double>(n_saturated) / n_control : 0.0;
    // A window the flight never reached (it crashed or ended before) has no value.
    m.mean_altitude_error_after_m =
        n_late > 0 ? sum_late / n_late : (config.late_window_start_s ? kNaN : 0.0);
    if (config.gust_window_s && n_gust == 0) m.max_altitude_error_gust_m = kNaN;
    m.mass_estimate_final_kg = MassEstimate();
    m.true_mass_final_kg = params.mass_kg;
    m.max_position_error_m = std::max(m.max_position_error_m, m.max_pre_restart_error_m);
    if (non_finite_error_t_s) {
      std::ostringstream why;
      why << "the tracking error was not a finite number from t = " << *non_finite_error_t_s
          << " s (a reference or state beyond the range of double)";
      m.non_finite_error_reason = why.str();
      for (double* x : {&m.max_position_error_m, &m.rms_position_error_m, &m.max_altitude_error_m,
                        &m.max_path_deviation_m, &m.rms_path_deviation_m,
                        &m.max_altitude_error_gust_m, &m.mean_altitude_error_after_m})
        *x = kNaN;
    }
    FinishGuidanceAndNavigation(t_s);
  }

  // The waypoints' outcome, the navigation's errors and rejections, the controller's checks.
  void FinishGuidanceAndNavigation(double t_s) {
    if (waypoints) {
      result.events = waypoints->events();
      m.active_waypoint = waypoints->completed() ? m.waypoints_total : waypoints->active_waypoint();
    }
    if (nav) {
      using estimation::Aid;
      const estimation::NavigationFilter& f = nav->filter();
      m.estimation_errors = nav->Errors();
      m.gps_rejected =
          f.Statistics(Aid::kGpsPosition).rejected + f.Statistics(Aid::kGpsVelocity).rejected;
      m.baro_rejected = f.Statistics(Aid::kBaro).rejected;
      m.mag_rejected = f.Statistics(Aid::kMag).rejected;
    }
    result.checks = ap.FlightChecks();
    m.completed = m.status == FlightStatus::kOk && (!waypoints || waypoints->completed());
    if (!waypoints && m.completed) m.completion_time_s = t_s;
    if (!m.completed) m.completion_time_s = kNaN;
    if (m.status == FlightStatus::kOk) {
      m.reason = waypoints ? WaypointOutcomeReason(m, std::get<WaypointPlan>(reference),
                                                   *waypoints, config.duration_s)
                           : "ran " + FormatNumber(t_s) + " s";
    }
  }

  const FlightLoopConfig& config;
  const FlightPlant& plant;
  const ReferenceSource& reference;
  controllers::FlightController& ap;
  const FlightMonitor& monitor;
  FlightRecord& result;
  FlightMetrics& m;
  // The plant, with the payload on board from the start (errata 23), and its parameter
  // constants, recomputed only when the parameters change (the release).
  const vehicle::QuadrotorParams& base;
  vehicle::QuadrotorParams params;
  const vehicle::QuadrotorParams released_params;
  bool payload_on_board;
  vehicle::QuadrotorDerivedParams derived;
  const double omega_max;
  env::WindField wind;
  vehicle::QuadrotorState s0;
  std::optional<guidance::WaypointGuidance> waypoints;
  guidance::PlannedPath planned_path;
  const guidance::SinusoidalAltitudeReference* sinusoid = nullptr;
  std::optional<estimation::NavigationSystem> nav;
  std::vector<double> telemetry;
  std::optional<std::size_t> mass_column;
  std::optional<std::size_t> limited_share_column;
  // Running metrics.
  double sum_sq_error = 0.0, sum_sq_path = 0.0;
  std::size_t n_control = 0, n_saturated = 0;
  double sum_late = 0.0;
  std::size_t n_late = 0, n_gust = 0;
  std::size_t closest_for = 0;
  // When the tracking error first was not a finite number (a reference or state beyond double):
  // the error metrics are then NaN (null in summary.json, with the reason), never a max over the
  // finite steps only.
  std::optional<double> non_finite_error_t_s;
  double next_log_s = 0.0;
  bool after_release_recorded = false;
  Eigen::Vector3d last_wind_N = Eigen::Vector3d::Zero();
  std::vector<double> row;
  const double min_cos_tilt;
  double lowest_cos_tilt = 1.0;
  double next_monitor_s = kFlightMonitorPeriodS;
};

}  // namespace

FlightRecord FlyMission(const FlightPlant& plant, env::WindField wind,
                        const ReferenceSource& reference, controllers::FlightController& ap,
                        const FlightLoopConfig& config, const FlightMonitor& monitor) {
  ValidateFlight(plant, reference, config);
  FlightRecord result;
  Flight flight(plant, std::move(wind), reference, ap, config, monitor, result);
  if (!flight.Feasible()) return result;
  flight.Start();
  const auto loop = sim::RunZeroOrderHoldLoop(
      flight.s0, 0.0, config.duration_s,
      sim::LoopTiming::FromRates(config.plant_dt_s, config.controller_rate_hz),
      [&](double t_s, const vehicle::QuadrotorState& s) { return flight.Control(t_s, s); },
      [&](const vehicle::QuadrotorState& s, double t_s, double dt_s, const ControlOutput& out) {
        return flight.Step(s, t_s, dt_s, out);
      },
      [&](double t_s, const vehicle::QuadrotorState& s, const ControlOutput&) {
        return flight.Observe(t_s, s);
      });
  flight.Finish(loop.t_s);
  return result;
}

FlightResult FlyMission(const FlightConfig& config, controllers::FlightController& controller,
                        const FlightMonitor& monitor) {
  config.Validate();
  FlightRecord record = FlyMission(PlantOf(config), env::WindField(config.wind), config.reference,
                                   controller, LoopConfigOf(config), monitor);
  return FlightResult{std::move(record), config};
}

}  // namespace arclmi::scenario
