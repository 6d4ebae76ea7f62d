#pragma once
/// @file
/// The cascaded ARC-LMI quadrotor autopilot of thesis Section 3.2 with the errata of
/// shared/docs/thesis-errata.md (items 9-11, 15-19) applied; equations as implemented are in
/// docs/autopilot.md.
///
///   outer loop (3.62)-(3.79): N, E position channels (ARC backstepping, regressor
///     [-T u2, -Ndot|Ndot|], errata 18) -> u2, u4 -> phi_d, theta_d (errata 19), sat at pi/4
///   inner loop (3.38)-(3.61): ARC-LMI altitude (adapts c_h and c_m = 1/m, errata 17) -> T;
///     ARC-LMI roll, pitch, yaw (errata 15, 16) -> tau_phi, tau_theta, tau_psi
///   motor mixing (3.19) with clamping to the rotor limits (errata 14).
///
/// Every channel is the one law of include/arclmi/control/arc_channel.hpp; the three
/// controllers of the comparison are that law with the robust term off ("direct-adaptive")
/// or the adaptation frozen ("drc"). Every LMI gain is synthesised from the channel's polytope
/// in Build(), never pasted in.
///
/// Frames: N = local NED, B = FRD. Altitude h = -D. Euler angles ZYX (phi, theta, psi).

#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "arclmi/allocation/allocation.hpp"
#include "arclmi/control/arc_channel.hpp"
#include "arclmi/controllers/flight_controller.hpp"
#include "arclmi/lmi/synthesis.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::controllers::arc_lmi {

/// The three controllers of the comparison (thesis Section 3.3.1, Figures 3.16-3.17).
enum class ControllerType {
  kArcLmi,              ///< "arc-lmi": robust term and adaptation on
  kDirectAdaptive,      ///< "direct-adaptive": u_r = 0 in every channel
  kDeterministicRobust  ///< "drc": estimates frozen at their initial values
};

/// "arc-lmi", "direct-adaptive" or "drc".
[[nodiscard]] const char* ToString(ControllerType type);
/// Inverse of ToString(); throws std::invalid_argument naming the allowed names.
[[nodiscard]] ControllerType ParseControllerType(std::string_view name);
/// The two switches of the channel law for a controller type: {robust_term, adaptation}.
struct ChannelSwitches {
  bool robust_term = true;
  bool adaptation = true;
};
[[nodiscard]] ChannelSwitches SwitchesFor(ControllerType type);

/// Design values of an ARC-LMI attitude channel (roll, pitch or yaw), (3.38)-(3.55).
/// The uncertain coefficients c1..c3 lie in nominal * [1 - spread, 1 + spread] (sign-aware);
/// the input gain c4 in nominal * [input_gain_min_ratio, input_gain_max_ratio].
struct AttitudeChannelConfig {
  /// [1/s] LMI decay rate alpha. 16 for roll and pitch (the design notes' 8 leaves too little
  /// margin under Dryden turbulence, docs/autopilot.md), 3 for yaw.
  double alpha_per_s = 16.0;
  double epsilon = 0.1;             ///< [rad^2/s^3] eps of (3.50) (bound on eta * smoothing loss)
  double delta_radps2 = 2.0;        ///< [rad/s^2] bound on |Delta| (residuals, cross terms)
  double coefficient_spread = 0.3;  ///< [-] relative half-width of the c1..c3 bounds
  double input_gain_min_ratio = 0.85;  ///< [-] c4_min / c4_nominal
  double input_gain_max_ratio = 1.2;   ///< [-] c4_max / c4_nominal
  double gamma_coefficients = 1.0;     ///< [-] Gamma of the adapted c1..c3 (physical units)
  double gamma_input_gain = 1.0e4;     ///< [-] Gamma of c4 (physical units, 1/(kg m^2))
};

/// Design values of the ARC-LMI altitude channel, (3.56)-(3.61) with errata 17.
struct AltitudeChannelConfig {
  double alpha_per_s = 2.5;  ///< [1/s] LMI decay rate
  double epsilon = 1.0;      ///< [m^2/s^3] eps of (3.50)
  double delta_mps2 = 10.0;  ///< [m/s^2] bound on |Delta_h| (a 7 m/s gust's drag ~9.6 m/s^2)
  /// [-] the declared mass uncertainty over the controller's model m0: c_m = 1/m lies in
  /// [1 / (mass_max_ratio m0), 1 / (mass_min_ratio m0)]. The defaults are the thesis's
  /// 1.2 .. 2.0 kg over Table 3.1's 1.282 kg, exactly that box for it (the vehicle up to 6.4 %
  /// lighter, with the package and more up to 56 % heavier); mass_max_ratio / mass_min_ratio
  /// < 1.9 (the closed form of rho, errata 9).
  double mass_min_ratio = 1.2 / 1.282;
  double mass_max_ratio = 2.0 / 1.282;
  double gamma_c_m = 3.0;  ///< [-] Gamma of c_m
  /// [-] c_h = k_u / m lies in [c_h_min_ratio, c_h_max_ratio] times the model's k_u0 / m0 (the
  /// defaults: the thesis's 0.05 .. 0.35 1/m over Table 3.1's 0.25 / 1.282 1/m, exactly).
  double c_h_min_ratio = 0.2564;
  double c_h_max_ratio = 1.7948;
  double gamma_c_h = 20.0;  ///< [-] Gamma of c_h
};

/// Design values of one ARC backstepping position channel (N or E), (3.62)-(3.74), errata 18.
struct PositionChannelConfig {
  double k_position_per_s = 1.5;  ///< [1/s] k1 (N) or k3 (E) of the virtual control alpha
  double k_velocity_per_s = 3.0;  ///< [1/s] k2 (N) or k4 (E) of (3.70), (3.71)
  double epsilon = 1.0;           ///< [m^2/s^3] eps of the robust term (eta = z2 of (3.64))
  /// [m/s^2] bound on |Delta_N|: the drag of the wind and its turbulence (0.8 covers ~1.5 m/s
  /// gusts on a 1 m/s mean wind; the design notes' 0.3 misses 0.2 m in Dryden turbulence).
  double delta_mps2 = 0.8;
  /// [-] c1 = 1/m in [1 / (mass_max_ratio m0), 1 / (mass_min_ratio m0)], m0 the model's mass
  /// (as the altitude channel's; used only without the wind estimate, else mass_error_cover).
  double mass_min_ratio = 1.2 / 1.282;
  double mass_max_ratio = 2.0 / 1.282;
  double gamma_c1 = 2.0;  ///< [-] Gamma of c1
  /// [-] c2 = k_s / m in [c2_min_ratio, c2_max_ratio] times the model's k_s0 / m0 (only without
  /// the wind estimate; the thesis's 0.05 .. 0.35 1/m over 0.195 1/m).
  double c2_min_ratio = 0.2564;
  double c2_max_ratio = 1.7948;
  double gamma_c2 = 2.0;  ///< [-] Gamma of c2 (only without the wind estimate)
  /// [m/s] the steady wind along this axis is adapted inside +-wind_max_mps and the drag taken
  /// on the air-relative velocity, c2 = k_s_nominal c1_hat (docs/autopilot.md "Wind in the
  /// model"); 0: the thesis's drag on the ground velocity with c2 adapted in [c2_min, c2_max].
  double wind_max_mps = 12.0;
  double gamma_wind = 20.0;  ///< [-] Gamma of the wind estimate
  /// [m/s] the wind-estimate error the robust term covers (the wind's varying part): the
  /// transient bound assumes |w - w_hat| <= it, not the whole +-wind_max_mps box.
  double wind_error_cover_mps = 1.0;
  /// [m/s] floor on the air speed in the wind's regressor 2 c2_hat max(|v - w_hat|, floor):
  /// the drag's sensitivity to the wind vanishes at zero air speed, which would make
  /// w_hat = v a rest point of the adaptation with the error not zero.
  double wind_sensitivity_floor_mps = 1.0;
  /// [-] relative error of c2 = k_s_nominal c1_hat that Delta covers (the package changes k_s
  /// by 10 %, Table 3.2).
  double drag_coefficient_cover = 0.2;
  /// [-] with the wind estimate, 1/m is the altitude channel's estimate (errata 18: one
  /// estimate, not three; gamma_c1 unused) and the robust term covers this relative error of
  /// it instead of the [1/mass_max, 1/mass_min] box; 0: the channel adapts its own c1.
  double mass_error_cover = 0.1;
  /// Add the -z1 term of standard backstepping to (3.70) (errata 18; the thesis omits it).
  bool backstepping_z1_term = true;
};

/// Critically damped second-order filter x'' = w^2 (x_cmd - x) - 2 w x' on phi_d, theta_d, psi_d
/// supplying their first and second derivatives (design notes). Disabled: the thesis's
/// phi_dot_d = theta_dot_d = 0, and psi_d with the Reference's own derivatives.
struct CommandFilterConfig {
  bool enabled = true;
  double omega_roll_pitch_radps = 15.0;  ///< [rad/s] natural frequency for phi_d, theta_d
  double omega_yaw_radps = 5.0;          ///< [rad/s] natural frequency for psi_d
};

struct AutopilotConfig {
  ControllerType type = ControllerType::kArcLmi;
  AttitudeChannelConfig roll;
  AttitudeChannelConfig pitch;
  AttitudeChannelConfig yaw{.alpha_per_s = 3.0, .epsilon = 0.1, .delta_radps2 = 1.0};
  AltitudeChannelConfig altitude;
  PositionChannelConfig north;
  PositionChannelConfig east;
  CommandFilterConfig command_filter;
  /// [rad/s] bound on the pitch rate |q| in the roll and yaw polytopes (errata 15, 16): the
  /// guarantee is regional, valid while |q| <= q_max.
  double q_max_radps = 3.0;
  /// [rad] the tilt cap: the total tilt the outer loop may ask for (its demand scaled, direction
  /// kept), and the saturation angle of (3.79) on phi_d, theta_d (the thesis's "beta"; not the
  /// LMI's), which then no longer binds.
  double max_tilt_rad = 0.7853981633974483;
  /// [-] the floor on cos(theta) cos(phi) in the altitude law and on T / (m_nominal g) in the
  /// position laws, so a momentary extreme attitude cannot divide by ~0.
  double min_thrust_direction = 0.2;
  /// Verification tolerance handed to the LMI synthesis.
  double lmi_verify_tolerance = 1e-6;

  /// Throws std::invalid_argument naming field, value, allowed range and unit.
  void Validate() const;
};

/// The defaults of shared/docs/autopilot-design-notes.md for a controller type.
[[nodiscard]] AutopilotConfig DefaultAutopilotConfig(ControllerType type = ControllerType::kArcLmi);

/// The controller's channel coefficients computed from a model (Table 3.1 -> errata 16):
/// roll   p_dot = c1 pq + c2 qr + c3 Omega_r q + c4 tau_phi + c_cross tau_psi        (3.38)
/// pitch  q_dot = c1 pr + c2 (r^2 - p^2) - c3 Omega_r p + c4 tau_theta              (3.54)
/// yaw    r_dot = c1 pq + c2 qr + c3 Omega_r q + c4 tau_psi + c_cross tau_phi        (3.55)
/// with Omega_r = Omega1 - Omega2 + Omega3 - Omega4 (errata 10) and c_cross = I_xz / gamma.
struct ChannelCoefficients {
  Eigen::Vector4d roll;         ///< c1..c4 of (3.38)
  Eigen::Vector4d pitch;        ///< c1q..c4q of (3.54)
  Eigen::Vector4d yaw;          ///< c1r..c4r of (3.55), c1r per errata 11
  double cross_per_kgm2 = 0.0;  ///< [1/(kg m^2)] I_xz / gamma, the known tau cross coupling
};
[[nodiscard]] ChannelCoefficients ComputeChannelCoefficients(const vehicle::QuadrotorParams& model);

/// (3.69): u2 = c psi s theta c phi + s psi s phi, u4 = s psi s theta c phi - c psi s phi.
[[nodiscard]] Eigen::Vector2d ThrustDirectionFromAngles(double phi_rad, double theta_rad,
                                                        double psi_rad);

struct AngleCommand {
  double phi_d_rad = 0.0;
  double theta_d_rad = 0.0;
  bool saturated = false;  ///< an asin argument was clamped to [-1, 1] or an angle to max_tilt
};
/// (3.76), (3.77) and the corrected (3.78) (errata 19):
///   phi_d = sat(asin(s psi u2 - c psi u4)),
///   theta_d = sat(asin((c psi u2 + s psi u4) / cos phi_d)), phi_d after its saturation,
/// asin arguments clamped to [-1, 1], sat at max_tilt_rad (3.79). Never throws.
[[nodiscard]] AngleCommand InvertAngleCommands(double u2, double u4, double psi_rad,
                                               double max_tilt_rad);
/// The same with cos(psi), sin(psi) supplied (what Update() passes, computed early from the
/// measurement); InvertAngleCommands(u2, u4, psi, .) is this with std::cos(psi), std::sin(psi).
[[nodiscard]] AngleCommand InvertAngleCommandsWithHeading(double u2, double u4, double cos_psi,
                                                          double sin_psi, double max_tilt_rad);

/// Identifiers of the six channels, in evaluation order of the report arrays.
enum Channel : int { kRoll = 0, kPitch, kYaw, kAltitude, kNorth, kEast, kChannelCount };
[[nodiscard]] const char* ChannelName(int channel);

/// The polytope of an ARC-LMI channel's error dynamics (roll, pitch, yaw, altitude):
/// roll dA1 = [[0,0],[0,1]], psi1 = c1_tilde q in +-max|c1_tilde| q_max (errata 15);
/// pitch and altitude none (A = A0); yaw dA1 = [[0,0],[0,1]], psi1 = c2r_tilde q (errata 16).
/// Throws std::invalid_argument for kNorth / kEast (backstepping, no LMI).
[[nodiscard]] lmi::PolytopicSystem ChannelPolytope(int channel, const AutopilotConfig& config,
                                                   const vehicle::QuadrotorParams& model);

/// Design result of one channel.
struct ChannelDesignReport {
  std::string name;
  bool uses_lmi = false;             ///< false for the backstepping position channels
  lmi::SynthesisResult synthesis;    ///< the LMI result with its verification (LMI channels)
  control::ArcChannelConfig config;  ///< the channel law's configuration as used
  /// sqrt(eps / (lambda_min(P) alpha)): the radius (2.40) certifies for z(0) = 0.
  double certified_radius = 0.0;
  std::string reason;  ///< empty when the channel is designed
  [[nodiscard]] bool ok() const { return reason.empty(); }
};

struct DesignReport {
  std::array<ChannelDesignReport, kChannelCount> channels;
  bool ok = false;     ///< every channel designed and verified
  std::string reason;  ///< first failing channel and why; empty when ok
};

/// What the controller measures at one step, and the guidance output: the types of the
/// controller seam (controllers/flight_controller.hpp).
using Measurement = controllers::Measurement;
using Reference = controllers::Reference;

/// Telemetry of one channel at one step.
struct ChannelTelemetry {
  double z1 = 0.0;   ///< tracking error [rad] or [m]
  double z2 = 0.0;   ///< rate error [rad/s] or [m/s]
  double eta = 0.0;  ///< p12 z1 + p22 z2 (k1 z1 + z2 for position)
  double u_m = 0.0, u_s = 0.0, u_r = 0.0, rho = 0.0;
  double u = 0.0;  ///< the channel's output (torque, thrust or u2 / u4)
  Eigen::Vector3d theta_hat = Eigen::Vector3d::Zero();  ///< estimates (unused entries 0)
  double theta_u_hat = 0.0;                             ///< input-gain estimate (c4, c_m or c1)
  bool valid = true;
};

struct Command {
  Eigen::Vector4d omega_cmd_radps = Eigen::Vector4d::Zero();  ///< [rad/s] clamped to limits
  double thrust_newton = 0.0;                                 ///< [N] T from the altitude law
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();      ///< [N m] tau_phi, theta, psi
  /// [rad] attitude command after the command filter (what the inner loop tracks).
  Eigen::Vector3d euler_cmd_rad = Eigen::Vector3d::Zero();
  /// [rad/s], [rad/s^2] its derivatives (zero for phi, theta without a filter).
  Eigen::Vector3d euler_rate_cmd_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_accel_cmd_radps2 = Eigen::Vector3d::Zero();
  /// [rad] the raw outer-loop command (3.77), (3.78) before the filter, and psi_d.
  Eigen::Vector3d euler_raw_cmd_rad = Eigen::Vector3d::Zero();
  Eigen::Vector2d u2_u4 = Eigen::Vector2d::Zero();  ///< [-] intermediate inputs of (3.69)
  double mass_estimate_kg = 0.0;                    ///< [kg] 1 / c_m_hat of the altitude channel
  /// [-] fraction of torque_B_Nm(2) the mixer realised (< 1 only when the full yaw torque would
  /// push a rotor past a limit: allocation::MixYawLast).
  double yaw_torque_fraction = 1.0;
  bool any_rotor_saturated = false;
  std::array<bool, 4> rotor_saturated{};
  /// The shared allocation's result (allocation::Allocate) of thrust_newton and torque_B_Nm.
  allocation::Allocation allocation;
  bool tilt_saturated = false;  ///< (3.79), an asin clamp or the horizontal limit was active
  /// [-] |(u2, u4)| the position laws asked for: the sine of the tilt they want.
  double horizontal_demand = 0.0;
  /// [-] the largest |(u2, u4)| allowed this step: sin(max_tilt_rad) or less, when holding the
  /// altitude law's vertical force at that tilt would need more than 0.9 of the rotors' largest
  /// thrust (altitude before position; docs/autopilot.md "At the tilt and thrust limits").
  double horizontal_limit = 1.0;
  /// The horizontal demand exceeded horizontal_limit and was scaled to it (direction kept).
  bool horizontal_limited = false;
  /// [-] the share of recent steps (first order, 5 s) with horizontal_limited: near 1 when a
  /// wind beyond the tilt authority holds the vehicle at its limits.
  double horizontal_limited_share = 0.0;
  /// Per channel: its estimates were held this step (its input not delivered in full, or for
  /// N and E the horizontal demand limited).
  std::array<bool, kChannelCount> estimates_held{};
  /// False when the measurement, reference or dt was non-finite / invalid or the design
  /// failed: the command then repeats the last valid one (hover trim before any) and no
  /// estimate moves.
  bool valid = true;
  std::array<ChannelTelemetry, kChannelCount> channels{};
};

/// Everything the autopilot carries between steps.
struct AutopilotState {
  std::array<control::ArcChannelState, kChannelCount> estimates;
  Eigen::Matrix<double, 3, 2> filter =
      Eigen::Matrix<double, 3, 2>::Zero();  ///< (x, xdot) rows phi, theta, psi
  bool filter_initialized = false;
  double filter_dt_s = 0.0;              ///< [s] the step the cached decays below belong to
  double filter_decay_roll_pitch = 1.0;  ///< exp(-w dt) for phi, theta
  double filter_decay_yaw = 1.0;         ///< exp(-w dt) for psi
  double tau_psi_prev_nm =
      0.0;  ///< [N m] last yaw torque realised (roll's cross-term compensation)
  bool has_command = false;
  double horizontal_limited_share = 0.0;  ///< [-] Command::horizontal_limited_share
  double limited_share_dt_s = 0.0;        ///< [s] the step the cached gain below belongs to
  double limited_share_gain = 0.0;        ///< [-] 1 - exp(-dt / 5 s) of that step
};

class Autopilot {
 public:
  /// Synthesises every channel's LMI gain from its polytope; estimates start at the values of
  /// `nominal_model` (Table 3.1: m_hat = 1.282 kg) and are projected into the config's ratios of
  /// them (any model's values lie inside). Throws std::invalid_argument for a bad config or
  /// model; an infeasible channel is reported in design(), not thrown.
  static Autopilot Build(const AutopilotConfig& config,
                         const vehicle::QuadrotorParams& nominal_model);

  [[nodiscard]] const DesignReport& design() const { return design_; }
  [[nodiscard]] const AutopilotConfig& config() const { return config_; }
  [[nodiscard]] const vehicle::QuadrotorParams& model() const { return model_; }
  [[nodiscard]] const ChannelCoefficients& coefficients() const { return coefficients_; }
  [[nodiscard]] const AutopilotState& state() const { return state_; }

  /// One controller step: measurement + reference -> rotor speed commands; then advances the
  /// estimates (projection, clamped) and the command filter over dt_s. Never throws. The
  /// command is written in place, not copied: the reference is last_output(), valid until the
  /// next Update() or Reset() (copy it to keep it).
  const Command& Update(const Measurement& measurement, const Reference& reference, double dt_s);

  /// The command of the last Update() (before the first, and after Reset(): the hover trim
  /// with valid false).
  [[nodiscard]] const Command& last_output() const { return slots_[output_slot_]; }
  /// The last valid command, which an invalid step repeats (the hover trim before any).
  [[nodiscard]] const Command& last_valid_command() const { return slots_[valid_slot_]; }

  /// Estimates back to the nominal model, command filter re-initialised at the next Update().
  void Reset();

 private:
  Autopilot() = default;

  // The steps of Update(), in order.
  struct AttitudeKinematics;
  struct AttitudeReference;
  static AttitudeKinematics MeasuredKinematics(const Measurement& measurement);
  void SetAltitudeInput(const Measurement& measurement, const Reference& reference,
                        const AttitudeKinematics& kinematics);
  void SetPositionInputs(const Measurement& measurement, const Reference& reference);
  void EvaluateOuterLoop(Command* cmd);
  AttitudeReference CommandedAttitude(const Measurement& measurement, const Reference& reference,
                                      const AttitudeKinematics& kinematics, Command* cmd);
  void EvaluateAttitudeChannels(const AttitudeKinematics& kinematics,
                                const AttitudeReference& attitude_ref, Command* cmd);
  bool MixAndReport(Command* cmd) const;
  void HoldUndeliveredEstimates(Command* cmd);
  void TrackLimitedShare(double dt_s, Command* cmd);
  void Advance(const Command& cmd, double dt_s);

  AutopilotConfig config_;
  vehicle::QuadrotorParams model_;
  ChannelCoefficients coefficients_;
  DesignReport design_;
  AutopilotState state_;
  AutopilotState initial_state_;
  std::array<control::ArcChannelInput, kChannelCount> inputs_;  ///< preallocated regressors
  /// Scratch for the channel outputs of one Update() (every field rewritten each step).
  std::array<control::ArcChannelOutput, kChannelCount> outputs_;
  allocation::AllocationModel allocation_;  ///< the mixing of model_ and its rotor limits, once
  double max_thrust_newton_ = 0.0;          ///< [N] every rotor of allocation_ at omega_max
  double sin_max_tilt_ = 0.0;               ///< [-] sin(config_.max_tilt_rad), once
  /// Two command slots, so that no step copies a command: slots_[valid_slot_] holds the last
  /// valid command, a step writes the other one, which becomes the valid slot when the step is
  /// valid; output_slot_ is the one the last Update() returned.
  std::array<Command, 2> slots_{};
  int valid_slot_ = 0;
  int output_slot_ = 0;
};

}  // namespace arclmi::controllers::arc_lmi
