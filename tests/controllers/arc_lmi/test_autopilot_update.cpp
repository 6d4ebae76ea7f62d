// Tests of Autopilot::Update(): hover trim, adaptation bounds under adversarial inputs,
// flagged commands, the command filter, the controller switches in action, and closed-loop
// smoke tests against the vehicle plant (Appendix B).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "arclmi/controllers/arc_lmi/autopilot.hpp"
#include "arclmi/sim/plant_step.hpp"
#include "arclmi/vehicle/payload.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"
#include "true_measurement.hpp"

namespace arclmi::controllers::arc_lmi {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 1e-3;  // [s] the controller rate of the missions

Measurement HoverMeasurement(const vehicle::QuadrotorParams& model) {
  Measurement m;
  m.p_N_m = Eigen::Vector3d(0.0, 0.0, -10.0);
  m.omega_radps = vehicle::HoverRotorSpeeds(model);
  return m;
}

Reference HoldReference(const Eigen::Vector3d& p_N) {
  Reference r;
  r.p_d_N_m = p_N;
  return r;
}

using testing::Measure;

// ---------------------------------------------------------------------------- hover trim

TEST(AutopilotHover, TrueModelAndZeroErrorsCommandTheTrim) {
  for (double payload_kg : {0.0, 0.5}) {
    SCOPED_TRACE(payload_kg);
    vehicle::Payload pl;
    pl.mass_kg = payload_kg;
    const vehicle::QuadrotorParams model = vehicle::ParamsWithPayload(vehicle::IrisTable31(), pl);
    Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(), model);
    ASSERT_TRUE(ap.design().ok) << ap.design().reason;
    const Measurement m = HoverMeasurement(model);
    const Command c = ap.Update(m, HoldReference(m.p_N_m), kDt);
    ASSERT_TRUE(c.valid);
    constexpr double kRoundTol = 1e-9;  // rounding through the mixing inverse
    EXPECT_NEAR(c.thrust_newton, model.mass_kg * model.g_mps2, kRoundTol);
    EXPECT_NEAR(c.torque_B_Nm.norm(), 0.0, kRoundTol);
    const Eigen::Vector4d trim = vehicle::HoverRotorSpeeds(model);
    EXPECT_LT((c.omega_cmd_radps - trim).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_FALSE(c.any_rotor_saturated);
    EXPECT_NEAR(c.mass_estimate_kg, model.mass_kg, 1e-12);
    // The thesis-derived numbers (errata 14, design notes): mean 426 / 502 rad/s, front pair
    // 430.7 and back pair 421.1 rad/s bare (printed to 0.1 rad/s, means to 1 rad/s).
    EXPECT_NEAR(c.omega_cmd_radps.mean(), payload_kg == 0.0 ? 426.0 : 502.0, 0.5);
    if (payload_kg == 0.0) {
      EXPECT_NEAR(c.omega_cmd_radps(0), 430.7, 0.05);
      EXPECT_NEAR(c.omega_cmd_radps(1), 430.7, 0.05);
      EXPECT_NEAR(c.omega_cmd_radps(2), 421.1, 0.05);
      EXPECT_NEAR(c.omega_cmd_radps(3), 421.1, 0.05);
    }
    // Zero errors: eta = 0, so no estimate moves.
    for (int ch = 0; ch < kChannelCount; ++ch) {
      EXPECT_DOUBLE_EQ(ap.state().estimates[ch].theta_u_hat, c.channels[ch].theta_u_hat);
    }
  }
}

// ------------------------------------------------------- adaptation under adversarial inputs

TEST(AutopilotAdaptation, EstimatesStayInTheirBoundsUnderAdversarialInputs) {
  Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(), vehicle::IrisTable31());
  std::mt19937 rng(2015);
  std::uniform_real_distribution<double> pos(-100, 100), vel(-30, 30), ang(-1.5, 1.5),
      rate(-20, 20), rotor(0, 800), step(1e-4, 0.05), unit(0, 1);
  int at_bound = 0;
  int moved = 0;
  const AutopilotState initial = ap.state();
  for (int k = 0; k < 20000; ++k) {
    Measurement m;
    m.p_N_m = {pos(rng), pos(rng), pos(rng)};
    m.v_N_mps = {vel(rng), vel(rng), vel(rng)};
    m.euler_rad = {ang(rng), 0.9 * ang(rng), 2.0 * ang(rng)};
    m.w_B_radps = {rate(rng), rate(rng), rate(rng)};
    m.omega_radps = {rotor(rng), rotor(rng), rotor(rng), rotor(rng)};
    Reference r;
    r.p_d_N_m = {pos(rng), pos(rng), pos(rng)};
    r.v_d_N_mps = {vel(rng), vel(rng), vel(rng)};
    r.a_d_N_mps2 = {vel(rng), vel(rng), vel(rng)};
    r.psi_d_rad = 3.0 * ang(rng);
    const Command c = ap.Update(m, r, step(rng));
    EXPECT_TRUE(c.omega_cmd_radps.allFinite());
    for (int ch = 0; ch < kChannelCount; ++ch) {
      const control::ArcChannelConfig& cfg = ap.design().channels[ch].config;
      const control::ArcChannelState& e = ap.state().estimates[ch];
      for (Eigen::Index i = 0; i < e.theta_hat.size(); ++i) {
        ASSERT_GE(e.theta_hat(i), cfg.theta_min(i)) << ChannelName(ch) << " " << i;
        ASSERT_LE(e.theta_hat(i), cfg.theta_max(i)) << ChannelName(ch) << " " << i;
        at_bound += e.theta_hat(i) == cfg.theta_min(i) || e.theta_hat(i) == cfg.theta_max(i);
      }
      ASSERT_GE(e.theta_u_hat, cfg.theta_u_min) << ChannelName(ch);
      ASSERT_LE(e.theta_u_hat, cfg.theta_u_max) << ChannelName(ch);
      at_bound += e.theta_u_hat == cfg.theta_u_min || e.theta_u_hat == cfg.theta_u_max;
      moved += e.theta_u_hat != initial.estimates[ch].theta_u_hat;
    }
  }
  // The inputs really were adversarial: estimates reached their bounds and moved.
  EXPECT_GT(at_bound, 1000);
  EXPECT_GT(moved, 1000);
}

TEST(AutopilotAdaptation, DrcFreezesEstimatesAndDirectAdaptiveHasNoRobustTerm) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  Measurement m = HoverMeasurement(model);
  m.v_N_mps = {0.3, -0.2, 0.4};
  m.w_B_radps = {0.5, -0.4, 0.3};
  m.euler_rad = {0.1, -0.05, 0.2};
  const Reference r = HoldReference({1.0, -0.5, -9.0});
  for (auto type : {ControllerType::kArcLmi, ControllerType::kDirectAdaptive,
                    ControllerType::kDeterministicRobust}) {
    SCOPED_TRACE(ToString(type));
    Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(type), model);
    const AutopilotState before = ap.state();
    Command c;
    for (int k = 0; k < 100; ++k) c = ap.Update(m, r, kDt);
    ASSERT_TRUE(c.valid);
    bool any_moved = false, any_ur = false;
    for (int ch = 0; ch < kChannelCount; ++ch) {
      const auto& e = ap.state().estimates[ch];
      any_moved = any_moved || e.theta_u_hat != before.estimates[ch].theta_u_hat ||
                  e.theta_hat != before.estimates[ch].theta_hat;
      any_ur = any_ur || c.channels[ch].u_r != 0.0;
      if (type == ControllerType::kDirectAdaptive) {
        EXPECT_EQ(c.channels[ch].u_r, 0.0);
      }
      EXPECT_GT(c.channels[ch].rho, 0.0);  // rho is still computed, only not applied
    }
    EXPECT_EQ(any_moved, type != ControllerType::kDeterministicRobust);
    EXPECT_EQ(any_ur, type != ControllerType::kDirectAdaptive);
  }
}

// ------------------------------------------------- at the tilt and thrust limits (envelope)

// A position error far beyond what the tilt cap allows: the demand is scaled to sin(max_tilt),
// its direction kept, so the total tilt asked for is the cap (the thesis's (3.79) alone clips
// phi_d and theta_d apart: a 60 deg tilt, and a turned force).
TEST(AutopilotLimits, HorizontalDemandIsScaledToTheTiltCapDirectionKept) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  const AutopilotConfig config = DefaultAutopilotConfig();
  Autopilot ap = Autopilot::Build(config, model);
  const Measurement m = HoverMeasurement(model);
  const Command c = ap.Update(m, HoldReference({-30.0, 40.0, -10.0}), kDt);
  ASSERT_TRUE(c.valid);
  const double n = c.channels[kNorth].u, e = c.channels[kEast].u;  // the laws' own outputs
  ASSERT_GT(std::hypot(n, e), 1.0);
  EXPECT_TRUE(c.horizontal_limited);
  EXPECT_TRUE(c.tilt_saturated);
  EXPECT_DOUBLE_EQ(c.horizontal_demand, std::hypot(n, e));
  EXPECT_NEAR(c.u2_u4.norm(), std::sin(config.max_tilt_rad), 1e-12);
  EXPECT_NEAR(c.u2_u4(0) * e - c.u2_u4(1) * n, 0.0, 1e-12);  // parallel
  EXPECT_GT(c.u2_u4(0) * n + c.u2_u4(1) * e, 0.0);            // not reversed
  const double phi = c.euler_raw_cmd_rad(0), theta = c.euler_raw_cmd_rad(1);
  EXPECT_NEAR(std::acos(std::cos(phi) * std::cos(theta)), config.max_tilt_rad, 1e-9);
  // A small error is not limited.
  Autopilot calm = Autopilot::Build(config, model);
  const Command s = calm.Update(m, HoldReference({0.1, -0.1, -10.0}), kDt);
  EXPECT_FALSE(s.horizontal_limited);
  EXPECT_EQ(s.u2_u4(0), s.channels[kNorth].u);
  EXPECT_EQ(s.u2_u4(1), s.channels[kEast].u);
}

// 30 m below its reference the altitude law asks for far more than the rotors give: the tilt
// is held to the horizontal margin (0.3 of the thrust), so the thrust goes to the altitude.
TEST(AutopilotLimits, AltitudeBeforePositionAtTheThrustLimit) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(), model);
  const Measurement m = HoverMeasurement(model);
  const Command c = ap.Update(m, HoldReference({100.0, 0.0, -40.0}), kDt);
  ASSERT_TRUE(c.valid);
  const double max_thrust = 4.0 * model.k_t_ns2 * model.omega_max_radps * model.omega_max_radps;
  ASSERT_GT(c.thrust_newton, max_thrust);
  EXPECT_TRUE(c.horizontal_limited);
  EXPECT_NEAR(c.horizontal_limit, 0.3, 1e-12);
  EXPECT_NEAR(c.u2_u4.norm(), 0.3, 1e-12);
  // At hover the limit is the tilt at which 0.9 of the largest thrust holds the weight.
  Autopilot hover = Autopilot::Build(DefaultAutopilotConfig(), model);
  const Command h = hover.Update(m, HoldReference(m.p_N_m), kDt);
  const double cos_min = h.thrust_newton / (0.9 * max_thrust);
  EXPECT_NEAR(h.horizontal_limit,
              std::min(std::sin(DefaultAutopilotConfig().max_tilt_rad),
                       std::sqrt(1.0 - cos_min * cos_min)),
              1e-12);
}

// The yaw demand of a half-turn and the thrust demand of a 30 m climb are beyond the rotors:
// their channels keep their estimates (they would adapt on torque and thrust never flown) while
// a delivered channel adapts.
TEST(AutopilotLimits, EstimatesAreHeldWhileTheirAxisIsNotDelivered) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  Measurement m = HoverMeasurement(model);
  m.w_B_radps = {0.2, -0.1, 0.3};
  m.v_N_mps = {0.2, 0.1, 0.0};
  Reference r = HoldReference({0.3, 0.0, -40.0});
  r.psi_d_rad = 3.0;
  Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(), model);
  const AutopilotState before = ap.state();
  Command c;
  for (int k = 0; k < 5; ++k) c = ap.Update(m, r, kDt);
  ASSERT_TRUE(c.valid);
  ASSERT_LT(c.allocation.axis_fraction(allocation::kYaw), 1.0);
  ASSERT_LT(c.allocation.axis_fraction(allocation::kThrust), 1.0);
  for (int ch : {kYaw, kAltitude, kNorth, kEast}) {
    SCOPED_TRACE(ChannelName(ch));
    EXPECT_TRUE(c.estimates_held[ch]);
    EXPECT_EQ(ap.state().estimates[ch].theta_hat, before.estimates[ch].theta_hat);
    EXPECT_EQ(ap.state().estimates[ch].theta_u_hat, before.estimates[ch].theta_u_hat);
  }
  // The same measurement with a reachable reference: every estimate is free to move.
  Autopilot free = Autopilot::Build(DefaultAutopilotConfig(), model);
  Command f;
  for (int k = 0; k < 5; ++k) f = free.Update(m, HoldReference({0.3, 0.0, -10.2}), kDt);
  ASSERT_EQ(f.allocation.axis_fraction, Eigen::Vector4d::Ones());
  for (int ch = 0; ch < kChannelCount; ++ch) {
    SCOPED_TRACE(ChannelName(ch));
    EXPECT_FALSE(f.estimates_held[ch]);
  }
  EXPECT_NE(free.state().estimates[kAltitude].theta_u_hat,
            before.estimates[kAltitude].theta_u_hat);
  EXPECT_NE(free.state().estimates[kYaw].theta_hat, before.estimates[kYaw].theta_hat);
}

// ------------------------------------------------------------------ invalid inputs flagged

TEST(AutopilotUpdate, NonFiniteInputsGiveAFlaggedCommandAndFreezeTheState) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(), model);
  // Before any valid step the fallback is the nominal hover trim.
  Measurement bad = HoverMeasurement(model);
  bad.w_B_radps(1) = std::nan("");
  const Command first = ap.Update(bad, HoldReference(bad.p_N_m), kDt);
  EXPECT_FALSE(first.valid);
  EXPECT_LT((first.omega_cmd_radps - vehicle::HoverRotorSpeeds(model)).norm(), 1e-6);

  Measurement m = HoverMeasurement(model);
  m.v_N_mps = {0.2, 0.1, -0.3};
  const Command good = ap.Update(m, HoldReference({0.5, 0, -10}), kDt);
  ASSERT_TRUE(good.valid);
  const AutopilotState before = ap.state();
  Reference bad_ref = HoldReference({0.5, 0, -10});
  bad_ref.a_d_N_mps2(0) = std::numeric_limits<double>::infinity();
  for (const auto& [meas, ref, dt] :
       {std::tuple{bad, HoldReference({0.5, 0, -10}), kDt}, std::tuple{m, bad_ref, kDt},
        std::tuple{m, HoldReference({0.5, 0, -10}), 0.0},
        std::tuple{m, HoldReference({0.5, 0, -10}), std::nan("")}}) {
    const Command c = ap.Update(meas, ref, dt);
    EXPECT_FALSE(c.valid);
    EXPECT_EQ(c.omega_cmd_radps, good.omega_cmd_radps);  // repeats the last valid command
    for (int ch = 0; ch < kChannelCount; ++ch) {
      EXPECT_EQ(ap.state().estimates[ch].theta_hat, before.estimates[ch].theta_hat);
      EXPECT_EQ(ap.state().estimates[ch].theta_u_hat, before.estimates[ch].theta_u_hat);
    }
    EXPECT_EQ(ap.state().filter, before.filter);
  }
}

// --------------------------------------------------------------------------- command filter

TEST(CommandFilter, StepResponseIsTheCriticallyDampedSolution) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  const AutopilotConfig cfg = DefaultAutopilotConfig();
  Autopilot ap = Autopilot::Build(cfg, model);
  const Measurement m = HoverMeasurement(model);
  Reference r = HoldReference(m.p_N_m);
  (void)ap.Update(m, r, kDt);  // initialises the filter at the measured psi = psi_d = 0
  r.psi_d_rad = 1.0;
  const double w = cfg.command_filter.omega_yaw_radps;
  for (int k = 0; k < 2000; ++k) {
    const Command c = ap.Update(m, r, kDt);
    // The command at call k is the filter state after k exact steps towards 1 rad.
    const double t = k * kDt;
    constexpr double kExactTol = 1e-12;  // the discretisation is exact for a held input
    EXPECT_NEAR(c.euler_cmd_rad(2), 1.0 - (1.0 + w * t) * std::exp(-w * t), kExactTol);
    EXPECT_NEAR(c.euler_rate_cmd_radps(2), w * w * t * std::exp(-w * t), kExactTol);
    EXPECT_NEAR(c.euler_accel_cmd_radps2(2), w * w * (1.0 - w * t) * std::exp(-w * t), 1e-9);
  }
}

TEST(CommandFilter, HeadingTurnsTheShortWayAcrossPi) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(), model);
  Measurement m = HoverMeasurement(model);
  m.euler_rad(2) = 3.0;  // the filter starts at the measured heading
  Reference r = HoldReference(m.p_N_m);
  r.psi_d_rad = 3.0;
  (void)ap.Update(m, r, kDt);
  r.psi_d_rad = -3.0;  // 2 pi - 6 = 0.283 rad from 3.0 across +pi, 5.7 rad the long way
  double last = 3.0;
  Command c;
  for (int k = 0; k < 5000; ++k) {
    c = ap.Update(m, r, kDt);
    EXPECT_GE(c.euler_cmd_rad(2), last - 1e-12);
    last = c.euler_cmd_rad(2);
  }
  EXPECT_NEAR(last, 3.0 + (2.0 * kPi - 6.0), 1e-6);
}

TEST(CommandFilter, DisabledGivesTheThesisZeroRatesAndTheReferencesHeadingRates) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  AutopilotConfig cfg = DefaultAutopilotConfig();
  cfg.command_filter.enabled = false;
  Autopilot ap = Autopilot::Build(cfg, model);
  Measurement m = HoverMeasurement(model);
  m.euler_rad(2) = 3.1;
  Reference r = HoldReference({2.0, 1.0, -10.0});
  r.psi_d_rad = -3.1;
  r.psi_dot_d_radps = 0.4;
  r.psi_ddot_d_radps2 = -0.1;
  const Command c = ap.Update(m, r, kDt);
  ASSERT_TRUE(c.valid);
  EXPECT_EQ(c.euler_rate_cmd_radps(0), 0.0);
  EXPECT_EQ(c.euler_rate_cmd_radps(1), 0.0);
  EXPECT_EQ(c.euler_rate_cmd_radps(2), 0.4);
  EXPECT_EQ(c.euler_accel_cmd_radps2(2), -0.1);
  EXPECT_EQ(c.euler_cmd_rad(0), c.euler_raw_cmd_rad(0));
  EXPECT_NE(c.euler_cmd_rad(0), 0.0);  // a position error commands a tilt
  // The yaw error is wrapped: 3.1 - (-3.1) = 6.2 rad is -0.083 rad the short way.
  EXPECT_NEAR(c.channels[kYaw].z1, 6.2 - 2.0 * kPi, 1e-12);
}

// ------------------------------------------------------------ closed loop against the plant

struct LoopStats {
  double max_position_error_m = 0.0;
  double max_attitude_error_rad = 0.0;  // |euler - euler_cmd| over roll, pitch, wrapped yaw
  double max_gust_altitude_error_m = 0.0;
  double max_rotor_ratio = 0.0;
  bool any_saturated = false;
  bool all_valid = true;
  double mass_estimate_at_5s_kg = 0.0;
  double final_heading_error_rad = 0.0;
};

double Gust(double t, double t0, double t1, double rise_s) {
  if (t < t0 || t > t1 + rise_s) return 0.0;
  if (t < t0 + rise_s) return 0.5 * (1.0 - std::cos(kPi * (t - t0) / rise_s));
  if (t < t1) return 1.0;
  return 0.5 * (1.0 + std::cos(kPi * (t - t1) / rise_s));
}

// (3.81)-(3.83) for one axis, from rest at x_i.
void Trajectory(double t, double x_i, double x_f, double a, double* x, double* v, double* acc) {
  const double d = x_f - x_i, e = std::exp(-a * t);
  *x = x_f - d * (1.0 + a * t) * e;
  *v = e * a * t * d * a;
  *acc = -a * e * d * a * (a * t - 1.0);
}

/// The plant carries 0.5 kg the controller does not know about (m_hat(0) = 1.282 kg, true
/// 1.782 kg) in a 1 m/s wind from the north-west; mode 0: a 3 m move north with a 1 rad turn;
/// mode 1: the altitude sinusoid of the comparison with a 7 m/s downward gust 5-12 s.
LoopStats RunClosedLoop(ControllerType type, int mode, double duration_s) {
  const vehicle::QuadrotorParams nominal = vehicle::IrisTable31();
  vehicle::Payload pl;
  pl.mass_kg = 0.5;
  const vehicle::QuadrotorParams plant = vehicle::ParamsWithPayload(nominal, pl);
  Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(type), nominal);
  vehicle::QuadrotorState s = vehicle::HoverState({0.0, 0.0, -10.0}, 0.0, plant);
  if (mode == 1) s.v_N.z() = -0.5;  // hdot(0) = hdot_d(0): z(0) = 0
  LoopStats st;
  const Eigen::Vector3d wind_const(std::sqrt(0.5), -std::sqrt(0.5), 0.0);  // from the north-west
  for (int k = 0; k * kDt < duration_s; ++k) {
    const double t = k * kDt;
    Reference r;
    if (mode == 0) {
      Trajectory(t, 0.0, 3.0, 0.5, &r.p_d_N_m(0), &r.v_d_N_mps(0), &r.a_d_N_mps2(0));
      r.p_d_N_m.z() = -10.0;
      r.psi_d_rad = 1.0 - std::exp(-0.5 * t);
      r.psi_dot_d_radps = 0.5 * std::exp(-0.5 * t);
      r.psi_ddot_d_radps2 = -0.25 * std::exp(-0.5 * t);
    } else {
      r.p_d_N_m.z() = -(10.0 + std::sin(0.5 * t));
      r.v_d_N_mps.z() = -0.5 * std::cos(0.5 * t);
      r.a_d_N_mps2.z() = 0.25 * std::sin(0.5 * t);
    }
    const Measurement m = Measure(s, t);
    const Command c = ap.Update(m, r, kDt);
    st.all_valid = st.all_valid && c.valid;
    st.max_position_error_m = std::max(st.max_position_error_m, (r.p_d_N_m - s.p_N).norm());
    const Eigen::Vector3d e = m.euler_rad - c.euler_cmd_rad;
    const double yaw_e = std::remainder(e(2), 2.0 * kPi);
    st.max_attitude_error_rad =
        std::max({st.max_attitude_error_rad, std::abs(e(0)), std::abs(e(1)), std::abs(yaw_e)});
    if (t >= 5.0 && t <= 12.0) {
      st.max_gust_altitude_error_m =
          std::max(st.max_gust_altitude_error_m, std::abs(r.p_d_N_m.z() - s.p_N.z()));
    }
    st.max_rotor_ratio =
        std::max(st.max_rotor_ratio, c.omega_cmd_radps.maxCoeff() / plant.omega_max_radps);
    st.any_saturated = st.any_saturated || c.any_rotor_saturated;
    if (k == 5000) st.mass_estimate_at_5s_kg = c.mass_estimate_kg;
    st.final_heading_error_rad = std::remainder(m.euler_rad(2) - r.psi_d_rad, 2.0 * kPi);
    sim::PlantInput in;
    in.omega_cmd_radps = c.omega_cmd_radps;
    in.v_wind_N = wind_const;
    if (mode == 1) in.v_wind_N.z() = 7.0 * Gust(t, 5.0, 12.0, 1.0);  // +D: downward
    s = sim::StepPlantRk4(s, t, kDt, in, plant);
  }
  return st;
}

TEST(AutopilotClosedLoop, TracksAMoveAndATurnWithAnUnknownPayload) {
  const LoopStats st = RunClosedLoop(ControllerType::kArcLmi, 0, 15.0);
  RecordProperty("max_position_error_m", std::to_string(st.max_position_error_m));
  RecordProperty("max_attitude_error_rad", std::to_string(st.max_attitude_error_rad));
  EXPECT_TRUE(st.all_valid);
  // Thesis-level accuracy (Section 3.3.1 claims 0.1 m for the whole mission).
  EXPECT_LT(st.max_position_error_m, 0.1);
  // The inner loop tracks its (filtered) command closely.
  EXPECT_LT(st.max_attitude_error_rad, 0.05);
  EXPECT_LT(std::abs(st.final_heading_error_rad), 0.01);
  EXPECT_FALSE(st.any_saturated);
  // The live mass estimate has learnt the 39 % mass error within 5 s (issue: 5 %).
  EXPECT_NEAR(st.mass_estimate_at_5s_kg, 1.782, 0.05 * 1.782);
}

TEST(AutopilotClosedLoop, AltitudeInADownwardGustArcLmiBeatsBothComparisonControllers) {
  // Figure 3.17's gust claim for the altitude channel alone (no package release here).
  const LoopStats arc = RunClosedLoop(ControllerType::kArcLmi, 1, 14.0);
  const LoopStats da = RunClosedLoop(ControllerType::kDirectAdaptive, 1, 14.0);
  const LoopStats drc = RunClosedLoop(ControllerType::kDeterministicRobust, 1, 14.0);
  EXPECT_TRUE(arc.all_valid && da.all_valid && drc.all_valid);
  RecordProperty("gust_error_m", std::to_string(arc.max_gust_altitude_error_m) + " " +
                                     std::to_string(da.max_gust_altitude_error_m) + " " +
                                     std::to_string(drc.max_gust_altitude_error_m));
  EXPECT_FALSE(arc.any_saturated);
  EXPECT_LT(arc.max_gust_altitude_error_m, 0.1);
  EXPECT_LT(arc.max_gust_altitude_error_m, da.max_gust_altitude_error_m);
  EXPECT_LT(arc.max_gust_altitude_error_m, drc.max_gust_altitude_error_m);
}

}  // namespace
}  // namespace arclmi::controllers::arc_lmi
