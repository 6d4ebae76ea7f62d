// Tests of the autopilot's pure pieces and its design: channel coefficients (errata 16), the
// polytopes and LMI gains (errata 15, 16), the angle inversion (errata 19), the controller
// switches, configuration validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "arclmi/controllers/arc_lmi/autopilot.hpp"
#include "arclmi/vehicle/payload.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::controllers::arc_lmi {
namespace {

constexpr double kPi = 3.14159265358979323846;

const Autopilot& DefaultAutopilot() {
  static const Autopilot ap = Autopilot::Build(DefaultAutopilotConfig(), vehicle::IrisTable31());
  return ap;
}

// ------------------------------------------------------------ channel coefficients (errata 16)

// The printed values have 3-4 significant digits: half a unit of the last printed digit.
void ExpectPrinted(double value, double printed, double last_digit, const char* what) {
  EXPECT_NEAR(value, printed, 0.5 * last_digit) << what;
}

TEST(ChannelCoefficients, ReproduceTheNumbersOfErrata16FromTable31) {
  const ChannelCoefficients c = ComputeChannelCoefficients(vehicle::IrisTable31());
  ExpectPrinted(c.roll(0), 0.0501, 1e-4, "roll c1");
  ExpectPrinted(c.roll(1), -0.815, 1e-3, "roll c2");
  ExpectPrinted(c.roll(2), 0.0181, 1e-4, "roll c3");
  ExpectPrinted(c.roll(3), 206.2, 0.1, "roll c4");
  ExpectPrinted(c.pitch(0), 0.812, 1e-3, "pitch c1");
  ExpectPrinted(c.pitch(1), 0.0500, 1e-4, "pitch c2");
  ExpectPrinted(c.pitch(2), 0.0181, 1e-4, "pitch c3");
  ExpectPrinted(c.pitch(3), 205.9, 0.1, "pitch c4");
  ExpectPrinted(c.yaw(0), 1.38e-3, 1e-5, "yaw c1");
  ExpectPrinted(c.yaw(1), -0.0501, 1e-4, "yaw c2");
  ExpectPrinted(c.yaw(2), 5.0e-4, 1e-5, "yaw c3");
  ExpectPrinted(c.yaw(3), 113.8, 0.1, "yaw c4");
}

// Two independent implementations: the channel models (3.38), (3.54), (3.55) with the cross
// terms against the plant's w_B_dot = I^-1 (-w x I w + I_r Omega_r [q, -p, 0] + tau).
TEST(ChannelCoefficients, ChannelModelsEqualThePlantsRotationalDynamics) {
  vehicle::QuadrotorParams params = vehicle::IrisTable31();
  params.ixz_kgm2 = 9e-4;  // a larger cross inertia so that every Ixz term is visible
  const ChannelCoefficients c = ComputeChannelCoefficients(params);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> rate(-3.0, 3.0), speed(300.0, 700.0);
  for (int k = 0; k < 200; ++k) {
    vehicle::QuadrotorState s = vehicle::HoverState({0, 0, -10}, 0.0, params);
    s.w_B = Eigen::Vector3d(rate(rng), rate(rng), rate(rng));
    s.omega_radps = Eigen::Vector4d(speed(rng), speed(rng), speed(rng), speed(rng));
    const vehicle::QuadrotorStateVector dx = vehicle::QuadrotorDerivative(
        0.0, vehicle::PackState(s), s.omega_radps, Eigen::Vector3d::Zero(), params);
    const Eigen::Vector3d w_dot = dx.segment<3>(vehicle::state_index::kBodyRate);
    const vehicle::RotorWrench wr = vehicle::RotorWrenchFromSpeeds(s.omega_radps, params);
    const double p = s.w_B(0), q = s.w_B(1), r = s.w_B(2);
    const double om = s.omega_radps(0) - s.omega_radps(1) + s.omega_radps(2) - s.omega_radps(3);
    const Eigen::Vector3d tau = wr.tau_B;
    const double p_dot = c.roll(0) * p * q + c.roll(1) * q * r + c.roll(2) * om * q +
                         c.roll(3) * tau(0) + c.cross_per_kgm2 * tau(2);
    const double q_dot = c.pitch(0) * p * r + c.pitch(1) * (r * r - p * p) - c.pitch(2) * om * p +
                         c.pitch(3) * tau(1);
    const double r_dot = c.yaw(0) * p * q + c.yaw(1) * q * r + c.yaw(2) * om * q +
                         c.yaw(3) * tau(2) + c.cross_per_kgm2 * tau(0);
    constexpr double kTol = 1e-9;  // rounding of terms of size ~1e2 rad/s^2
    const double scale = 1.0 + w_dot.cwiseAbs().maxCoeff();
    EXPECT_NEAR(p_dot, w_dot(0), kTol * scale);
    EXPECT_NEAR(q_dot, w_dot(1), kTol * scale);
    EXPECT_NEAR(r_dot, w_dot(2), kTol * scale);
  }
}

TEST(ChannelCoefficients, EveryMissionPlantLiesInsideTheDefaultBounds) {
  // Assumption 3.2.1 for the missions: the true coefficients of the plants flown (Table 3.1 with
  // 0, 0.25 or 0.5 kg on board, and after the Table 3.2 release) lie inside the bounds the
  // default design adapts within, or the guarantee is void (errata 10, 17).
  const vehicle::QuadrotorParams base = vehicle::IrisTable31();
  const Autopilot& ap = DefaultAutopilot();
  vehicle::Payload half, quarter;
  half.mass_kg = 0.5;
  quarter.mass_kg = 0.25;
  for (const vehicle::QuadrotorParams& plant :
       {base, vehicle::ParamsWithPayload(base, half), vehicle::ParamsWithPayload(base, quarter),
        vehicle::ParamsAfterRelease(base, half)}) {
    SCOPED_TRACE(plant.mass_kg);
    const ChannelCoefficients c = ComputeChannelCoefficients(plant);
    const Eigen::Vector4d* coef[3] = {&c.roll, &c.pitch, &c.yaw};
    for (int ch : {kRoll, kPitch, kYaw}) {
      SCOPED_TRACE(ChannelName(ch));
      const control::ArcChannelConfig& cfg = ap.design().channels[ch].config;
      for (int i = 0; i < 3; ++i) {
        EXPECT_GE((*coef[ch])(i), cfg.theta_min(i)) << "c" << i + 1;
        EXPECT_LE((*coef[ch])(i), cfg.theta_max(i)) << "c" << i + 1;
      }
      EXPECT_GE((*coef[ch])(3), cfg.theta_u_min);
      EXPECT_LE((*coef[ch])(3), cfg.theta_u_max);
    }
    const control::ArcChannelConfig& alt = ap.design().channels[kAltitude].config;
    EXPECT_GE(plant.k_u_kg_per_m / plant.mass_kg, alt.theta_min(0));
    EXPECT_LE(plant.k_u_kg_per_m / plant.mass_kg, alt.theta_max(0));
    EXPECT_GE(1.0 / plant.mass_kg, alt.theta_u_min);
    EXPECT_LE(1.0 / plant.mass_kg, alt.theta_u_max);
    for (int ch : {kNorth, kEast}) {
      const control::ArcChannelConfig& pos = ap.design().channels[ch].config;
      EXPECT_GE(plant.k_s_kg_per_m / plant.mass_kg, pos.theta_min(0));
      EXPECT_LE(plant.k_s_kg_per_m / plant.mass_kg, pos.theta_max(0));
      EXPECT_GE(1.0 / plant.mass_kg, pos.theta_u_min);
      EXPECT_LE(1.0 / plant.mass_kg, pos.theta_u_max);
    }
  }
}

// ------------------------------------------------------------------ polytopes and LMI gains

TEST(ChannelPolytope, RollAndYawHaveTheRateDirectionPitchAndAltitudeNone) {
  const AutopilotConfig cfg = DefaultAutopilotConfig();
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  const ChannelCoefficients c = ComputeChannelCoefficients(model);
  Eigen::Matrix2d dA_expected;
  dA_expected << 0, 0, 0, 1;  // errata 15: psi1 multiplies z2, not z1
  const lmi::PolytopicSystem roll = ChannelPolytope(kRoll, cfg, model);
  ASSERT_EQ(roll.uncertain.size(), 1u);
  EXPECT_EQ(Eigen::Matrix2d(roll.uncertain[0].dA), dA_expected);
  EXPECT_TRUE(roll.uncertain[0].dB.isZero());
  const double roll_bound = cfg.roll.coefficient_spread * std::abs(c.roll(0)) * cfg.q_max_radps;
  EXPECT_DOUBLE_EQ(roll.uncertain[0].max, roll_bound);
  EXPECT_DOUBLE_EQ(roll.uncertain[0].min, -roll_bound);
  const lmi::PolytopicSystem yaw = ChannelPolytope(kYaw, cfg, model);
  ASSERT_EQ(yaw.uncertain.size(), 1u);
  EXPECT_EQ(Eigen::Matrix2d(yaw.uncertain[0].dA), dA_expected);
  EXPECT_DOUBLE_EQ(yaw.uncertain[0].max,
                   cfg.yaw.coefficient_spread * std::abs(c.yaw(1)) * cfg.q_max_radps);
  EXPECT_TRUE(ChannelPolytope(kPitch, cfg, model).uncertain.empty());
  EXPECT_TRUE(ChannelPolytope(kAltitude, cfg, model).uncertain.empty());
  EXPECT_THROW((void)ChannelPolytope(kNorth, cfg, model), std::invalid_argument);
}

TEST(AutopilotDesign, EveryLmiGainIsSynthesisedAndVerified) {
  const Autopilot& ap = DefaultAutopilot();
  ASSERT_TRUE(ap.design().ok) << ap.design().reason;
  for (int ch : {kRoll, kPitch, kYaw, kAltitude}) {
    const ChannelDesignReport& r = ap.design().channels[ch];
    SCOPED_TRACE(r.name);
    EXPECT_TRUE(r.uses_lmi);
    EXPECT_TRUE(r.synthesis.ok()) << r.synthesis.reason;
    EXPECT_TRUE(r.synthesis.verification.passed) << r.synthesis.verification.failure;
    // The channel law runs exactly the synthesised gain (K = L S^-1, P = S^-1).
    EXPECT_TRUE(r.config.K.isApprox(Eigen::RowVector2d(r.synthesis.K), 1e-12));
    EXPECT_TRUE(r.config.P.isApprox(Eigen::Matrix2d(r.synthesis.P), 1e-12));
    EXPECT_GT(r.certified_radius, 0.0);
  }
}

TEST(AutopilotDesign, PolytopeFreeGainsMatchTheIndependentPrototype) {
  // The design notes' prototype (another SDP solver) printed K for pitch at alpha = 8 and for
  // altitude at alpha = 2.5; without a polytope the problem is the same, so K must agree to the
  // printed digits. (Roll and yaw depend on coefficient bounds the notes do not state exactly.)
  AutopilotConfig cfg = DefaultAutopilotConfig();
  cfg.pitch.alpha_per_s = 8.0;
  const Autopilot ap = Autopilot::Build(cfg, vehicle::IrisTable31());
  const Eigen::RowVector2d k_pitch = ap.design().channels[kPitch].config.K;
  const Eigen::RowVector2d k_alt = ap.design().channels[kAltitude].config.K;
  EXPECT_NEAR(k_pitch(0), -96.2, 0.05);
  EXPECT_NEAR(k_pitch(1), -16.0, 0.05);
  EXPECT_NEAR(k_alt(0), -9.59, 0.005);
  EXPECT_NEAR(k_alt(1), -5.00, 0.005);
}

// Independent check of the decay: at every vertex of the channel's polytope,
// P (A_j + B K) + (A_j + B K)^T P + 2 alpha P <= 0.
void ExpectDecayAtVertices(const lmi::PolytopicSystem& sys, const control::ArcChannelConfig& c) {
  const Eigen::Matrix2d P = c.P;
  const Eigen::Vector2d B(0.0, 1.0);
  constexpr double kSdpTol = 1e-5;  // interior-point accuracy, relative to ||P||
  for (const auto& [A, Bj] : sys.Vertices()) {
    const Eigen::Matrix2d Acl = Eigen::Matrix2d(A) + B * c.K;
    const Eigen::Matrix2d M = P * Acl + Acl.transpose() * P + 2.0 * c.alpha * P;
    const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(M).eigenvalues()(1);
    EXPECT_LE(lmax, kSdpTol * P.norm());
    // and the closed loop is Hurwitz with margin alpha
    const auto eig = Eigen::EigenSolver<Eigen::Matrix2d>(Acl).eigenvalues();
    for (int i = 0; i < 2; ++i) EXPECT_LE(eig(i).real(), -c.alpha + 1e-4);
  }
}

TEST(AutopilotDesign, LyapunovDecayHoldsAtEveryVertex) {
  const Autopilot& ap = DefaultAutopilot();
  for (int ch : {kRoll, kPitch, kYaw, kAltitude}) {
    SCOPED_TRACE(ChannelName(ch));
    ExpectDecayAtVertices(ChannelPolytope(ch, ap.config(), ap.model()),
                          ap.design().channels[ch].config);
  }
  // Backstepping position channels (no polytope): A = A0.
  lmi::PolytopicSystem nominal;
  nominal.A0 = (Eigen::MatrixXd(2, 2) << 0, 1, 0, 0).finished();
  nominal.B0 = (Eigen::MatrixXd(2, 1) << 0, 1).finished();
  for (int ch : {kNorth, kEast}) {
    SCOPED_TRACE(ChannelName(ch));
    const control::ArcChannelConfig& c = ap.design().channels[ch].config;
    EXPECT_FALSE(ap.design().channels[ch].uses_lmi);
    EXPECT_DOUBLE_EQ(
        c.alpha, std::min(ap.config().north.k_position_per_s, ap.config().north.k_velocity_per_s));
    ExpectDecayAtVertices(nominal, c);
    // eta = k1 z1 + z2: the backstepping error z2 of (3.64).
    EXPECT_DOUBLE_EQ(c.P(1, 0), ap.config().north.k_position_per_s);
    EXPECT_DOUBLE_EQ(c.P(1, 1), 1.0);
  }
}

TEST(AutopilotDesign, PositionLawWithoutTheZ1TermIsTheThesisLawAndStillDecays) {
  AutopilotConfig cfg = DefaultAutopilotConfig();
  cfg.north.backstepping_z1_term = false;  // (3.70) as printed
  const Autopilot ap = Autopilot::Build(cfg, vehicle::IrisTable31());
  const control::ArcChannelConfig& n = ap.design().channels[kNorth].config;
  const control::ArcChannelConfig& e = ap.design().channels[kEast].config;
  const double k1 = cfg.north.k_position_per_s, k2 = cfg.north.k_velocity_per_s;
  // (3.70): u_bar = Ndd_d - k1 (Ndot - Ndot_d) - k2 (Ndot - alpha_N) + ...: K = [-k1 k2, -(k1 +
  // k2)].
  EXPECT_DOUBLE_EQ(n.K(0), -k1 * k2);
  EXPECT_DOUBLE_EQ(n.K(1), -(k1 + k2));
  EXPECT_DOUBLE_EQ(e.K(0), -(1.0 + k1 * k2));  // east keeps the default
  EXPECT_LT(n.alpha, std::min(k1, k2));        // the uncancelled z1 z2 cross term costs decay
  EXPECT_GT(n.alpha, 0.0);
  lmi::PolytopicSystem nominal;
  nominal.A0 = (Eigen::MatrixXd(2, 2) << 0, 1, 0, 0).finished();
  nominal.B0 = (Eigen::MatrixXd(2, 1) << 0, 1).finished();
  ExpectDecayAtVertices(nominal, n);
}

TEST(AutopilotDesign, DecayHoldsAlongRandomlySwitchingPolytopeTrajectories) {
  // z_dot = (A0 + psi(t) dA) z + B u_s with psi(t) switching at random inside its bounds:
  // V = z^T P z must satisfy V(t) <= V(0) exp(-2 alpha t) (Lemma 2.1.1).
  const Autopilot& ap = DefaultAutopilot();
  std::mt19937 rng(5);
  for (int ch : {kRoll, kYaw}) {
    SCOPED_TRACE(ChannelName(ch));
    const lmi::PolytopicSystem sys = ChannelPolytope(ch, ap.config(), ap.model());
    const control::ArcChannelConfig& c = ap.design().channels[ch].config;
    std::uniform_real_distribution<double> psi_dist(sys.uncertain[0].min, sys.uncertain[0].max);
    Eigen::Vector2d z(1.0, -0.5);
    const double v0 = z.dot(c.P * z);
    const double dt = 1e-4;
    double psi = psi_dist(rng);
    for (int k = 1; k <= 5000; ++k) {
      if (k % 50 == 0) psi = psi_dist(rng);
      auto f = [&](const Eigen::Vector2d& x) {
        Eigen::Matrix2d A = sys.A0 + psi * sys.uncertain[0].dA;
        return Eigen::Vector2d(A * x + Eigen::Vector2d(0, 1) * c.K.dot(x));
      };
      const Eigen::Vector2d k1 = f(z), k2 = f(z + dt / 2 * k1), k3 = f(z + dt / 2 * k2),
                            k4 = f(z + dt * k3);
      z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      const double t = k * dt;
      ASSERT_LE(z.dot(c.P * z), v0 * std::exp(-2.0 * c.alpha * t) * (1.0 + 1e-6)) << "t=" << t;
    }
  }
}

// ------------------------------------------------------------ angle inversion (errata 19)

TEST(InvertAngleCommands, RoundTripsThroughTheDefinitionOf369) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-kPi / 4 + 1e-3, kPi / 4 - 1e-3);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int k = 0; k < 5000; ++k) {
    const double phi = angle(rng), theta = angle(rng), psi = heading(rng);
    const Eigen::Vector2d u = ThrustDirectionFromAngles(phi, theta, psi);
    const AngleCommand a = InvertAngleCommands(u(0), u(1), psi, kPi / 4);
    constexpr double kTol = 1e-12;  // asin of exact arguments
    EXPECT_NEAR(a.phi_d_rad, phi, kTol);
    EXPECT_NEAR(a.theta_d_rad, theta, kTol);
    EXPECT_FALSE(a.saturated);
    // and forwards: (3.69) of the inverted angles reproduces (u2, u4)
    const Eigen::Vector2d back = ThrustDirectionFromAngles(a.phi_d_rad, a.theta_d_rad, psi);
    EXPECT_NEAR(back(0), u(0), kTol);
    EXPECT_NEAR(back(1), u(1), kTol);
  }
}

TEST(InvertAngleCommands, ThePrintedSignOf378WouldNotRoundTrip) {
  // (3.78) as printed: theta = asin(c psi / c phi u2 - s psi / c phi u4). At psi = 1 rad it
  // disagrees with the corrected form, so the round trip above really tests the correction.
  const double phi = 0.2, theta = 0.3, psi = 1.0;
  const Eigen::Vector2d u = ThrustDirectionFromAngles(phi, theta, psi);
  const double printed = std::asin((std::cos(psi) * u(0) - std::sin(psi) * u(1)) / std::cos(phi));
  EXPECT_GT(std::abs(printed - theta), 0.1);
  EXPECT_NEAR(InvertAngleCommands(u(0), u(1), psi, kPi / 4).theta_d_rad, theta, 1e-12);
}

TEST(InvertAngleCommands, SaturatesAtBetaAndClampsAsinArguments) {
  const double beta = kPi / 4;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> big(-50.0, 50.0), heading(-kPi, kPi);
  for (int k = 0; k < 2000; ++k) {
    const AngleCommand a = InvertAngleCommands(big(rng), big(rng), heading(rng), beta);
    EXPECT_TRUE(std::isfinite(a.phi_d_rad) && std::isfinite(a.theta_d_rad));
    EXPECT_LE(std::abs(a.phi_d_rad), beta);
    EXPECT_LE(std::abs(a.theta_d_rad), beta);
  }
  // psi = 0: sin(phi) = -u4; u4 = -2 -> asin clamped -> phi = +beta, flagged.
  const AngleCommand a = InvertAngleCommands(0.0, -2.0, 0.0, beta);
  EXPECT_DOUBLE_EQ(a.phi_d_rad, beta);
  EXPECT_TRUE(a.saturated);
  // theta uses the saturated phi_d: u2 = sin(0.5) cos(beta) gives theta = 0.5 exactly.
  const AngleCommand b = InvertAngleCommands(std::sin(0.5) * std::cos(beta), -2.0, 0.0, beta);
  EXPECT_NEAR(b.theta_d_rad, 0.5, 1e-12);
  const AngleCommand n = InvertAngleCommands(std::nan(""), 0.0, 0.0, beta);
  EXPECT_EQ(n.phi_d_rad, 0.0);
  EXPECT_TRUE(n.saturated);
}

// ------------------------------------------------------- the three controllers (two switches)

TEST(ControllerTypes, DifferExactlyInTheTwoSwitches) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  const Autopilot arc = Autopilot::Build(DefaultAutopilotConfig(ControllerType::kArcLmi), model);
  const Autopilot da =
      Autopilot::Build(DefaultAutopilotConfig(ControllerType::kDirectAdaptive), model);
  const Autopilot drc =
      Autopilot::Build(DefaultAutopilotConfig(ControllerType::kDeterministicRobust), model);
  for (int ch = 0; ch < kChannelCount; ++ch) {
    SCOPED_TRACE(ChannelName(ch));
    const control::ArcChannelConfig& a = arc.design().channels[ch].config;
    for (const Autopilot* other : {&da, &drc}) {
      control::ArcChannelConfig o = other->design().channels[ch].config;
      // Put the switches back: everything else must be identical (same synthesis, bounds, Gamma).
      EXPECT_TRUE(o.robust_term != a.robust_term || o.adaptation != a.adaptation);
      o.robust_term = a.robust_term;
      o.adaptation = a.adaptation;
      constexpr double kSdpRepeatTol = 1e-9;  // same problem, same deterministic solver
      EXPECT_TRUE(o.K.isApprox(a.K, kSdpRepeatTol));
      EXPECT_TRUE(o.P.isApprox(a.P, kSdpRepeatTol));
      EXPECT_EQ(o.alpha, a.alpha);
      EXPECT_EQ(o.epsilon, a.epsilon);
      EXPECT_EQ(o.theta_min, a.theta_min);
      EXPECT_EQ(o.theta_max, a.theta_max);
      EXPECT_EQ(o.gamma, a.gamma);
      EXPECT_EQ(o.input_gain_uncertain, a.input_gain_uncertain);
      EXPECT_EQ(o.theta_u_min, a.theta_u_min);
      EXPECT_EQ(o.theta_u_max, a.theta_u_max);
      EXPECT_EQ(o.gamma_u, a.gamma_u);
      EXPECT_EQ(o.kappa, a.kappa);
    }
    EXPECT_TRUE(a.robust_term && a.adaptation);
    EXPECT_FALSE(da.design().channels[ch].config.robust_term);
    EXPECT_TRUE(da.design().channels[ch].config.adaptation);
    EXPECT_TRUE(drc.design().channels[ch].config.robust_term);
    EXPECT_FALSE(drc.design().channels[ch].config.adaptation);
  }
}

TEST(ControllerTypes, NamesRoundTripAndBadNamesThrow) {
  for (auto t : {ControllerType::kArcLmi, ControllerType::kDirectAdaptive,
                 ControllerType::kDeterministicRobust}) {
    EXPECT_EQ(ParseControllerType(ToString(t)), t);
  }
  EXPECT_STREQ(ToString(ControllerType::kDeterministicRobust), "drc");
  try {
    (void)ParseControllerType("arc_lmi");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("arc_lmi"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("direct-adaptive"), std::string::npos);
  }
}

// --------------------------------------------------------------- configuration validation

void ExpectRejected(const AutopilotConfig& cfg, const std::string& field, const std::string& unit) {
  try {
    cfg.Validate();
    FAIL() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(field), std::string::npos) << m;
    EXPECT_NE(m.find("allowed"), std::string::npos) << m;
    EXPECT_NE(m.find("[" + unit + "]"), std::string::npos) << m;
  }
}

TEST(AutopilotConfig, DefaultsAreValid) { EXPECT_NO_THROW(DefaultAutopilotConfig().Validate()); }

TEST(AutopilotConfig, BadValuesNameFieldValueRangeAndUnit) {
  AutopilotConfig c = DefaultAutopilotConfig();
  c.roll.alpha_per_s = -1.0;
  ExpectRejected(c, "roll.alpha_per_s = -1", "1/s");
  c = DefaultAutopilotConfig();
  c.yaw.epsilon = 0.0;
  ExpectRejected(c, "yaw.epsilon = 0", "rad^2/s^3");
  c = DefaultAutopilotConfig();
  c.altitude.delta_mps2 = std::nan("");
  ExpectRejected(c, "altitude.delta_mps2", "m/s^2");
  c = DefaultAutopilotConfig();
  c.altitude.mass_max_ratio = 0.9;  // the model's own mass must lie inside its bounds
  ExpectRejected(c, "altitude.mass_max_ratio = 0.9", "-");
  c = DefaultAutopilotConfig();
  c.north.mass_min_ratio = 1.1;  // the model's own mass must lie inside its bounds
  ExpectRejected(c, "north.mass_min_ratio = 1.1", "-");
  c = DefaultAutopilotConfig();
  c.altitude.c_h_max_ratio = 0.9;
  ExpectRejected(c, "altitude.c_h_max_ratio = 0.9", "-");
  c = DefaultAutopilotConfig();
  c.pitch.input_gain_min_ratio = 0.5;  // c4 spread (1.2 - 0.5) / 0.5 = 1.4
  ExpectRejected(c, "pitch.input_gain_max_ratio", "-");
  c = DefaultAutopilotConfig();
  c.max_tilt_rad = 1.6;
  ExpectRejected(c, "max_tilt_rad = 1.6", "rad");
  c = DefaultAutopilotConfig();
  c.east.k_velocity_per_s = 0.0;
  ExpectRejected(c, "east.k_velocity_per_s = 0", "1/s");
  c = DefaultAutopilotConfig();
  c.command_filter.omega_yaw_radps = -5.0;
  ExpectRejected(c, "command_filter.omega_yaw_radps = -5", "rad/s");
  c.command_filter.enabled = false;  // not used when the filter is off
  EXPECT_NO_THROW(c.Validate());
  c = DefaultAutopilotConfig();
  c.q_max_radps = 0.0;
  ExpectRejected(c, "q_max_radps = 0", "rad/s");
}

// The projection boxes are the declared ratios of the model's values (issue 10 item 5): a model
// 30 % lighter or twice as heavy as Table 3.1 builds (the fixed 1.2 .. 2.0 kg box rejected both,
// exit 5), every box holds the model's own value, the initial estimate.
TEST(AutopilotConfig, ProjectionBoundsFollowTheModel) {
  const AutopilotConfig config = DefaultAutopilotConfig();
  for (double factor : {0.7, 1.0, 2.0}) {
    vehicle::QuadrotorParams model = vehicle::IrisTable31();
    model.mass_kg *= factor;
    model.k_s_kg_per_m *= 1.3;
    SCOPED_TRACE(model.mass_kg);
    const Autopilot ap = Autopilot::Build(config, model);
    ASSERT_TRUE(ap.design().ok) << ap.design().reason;
    const double m = model.mass_kg;
    const control::ArcChannelConfig& h = ap.design().channels[kAltitude].config;
    EXPECT_DOUBLE_EQ(h.theta_u_min, 1.282 / (2.0 * m));
    EXPECT_DOUBLE_EQ(h.theta_u_max, 1.282 / (1.2 * m));
    EXPECT_DOUBLE_EQ(h.theta_min(0), 0.2564 * model.k_u_kg_per_m / m);
    EXPECT_DOUBLE_EQ(h.theta_max(0), 1.7948 * model.k_u_kg_per_m / m);
    const control::ArcChannelState& st = ap.state().estimates[kAltitude];
    EXPECT_EQ(st.theta_u_hat, 1.0 / m);
    EXPECT_GE(st.theta_hat(0), h.theta_min(0));
    EXPECT_LE(st.theta_hat(0), h.theta_max(0));
    for (int ch : {kNorth, kEast}) {
      const control::ArcChannelConfig& p = ap.design().channels[ch].config;
      EXPECT_DOUBLE_EQ(p.theta_u_min, 1.282 / (2.0 * m));
      EXPECT_DOUBLE_EQ(p.theta_u_max, 1.282 / (1.2 * m));
    }
  }
  // For Table 3.1 the boxes are the thesis's, to the bit: its flights are those of the fixed box.
  {
    const Autopilot iris = Autopilot::Build(config, vehicle::IrisTable31());
    const control::ArcChannelConfig& h = iris.design().channels[kAltitude].config;
    EXPECT_EQ(h.theta_u_min, 1.0 / 2.0);
    EXPECT_EQ(h.theta_u_max, 1.0 / 1.2);
    EXPECT_EQ(h.theta_min(0), 0.05);
    EXPECT_EQ(h.theta_max(0), 0.35);
    EXPECT_EQ(iris.design().channels[kNorth].config.theta_u_min, 1.0 / 2.0);
    EXPECT_EQ(iris.design().channels[kEast].config.theta_u_max, 1.0 / 1.2);
  }
  // Without the wind estimate the position channels adapt c2 = k_s / m inside its ratios.
  AutopilotConfig no_wind = config;
  no_wind.north.wind_max_mps = 0.0;
  vehicle::QuadrotorParams light = vehicle::IrisTable31();
  light.mass_kg *= 0.7;
  const Autopilot ap = Autopilot::Build(no_wind, light);
  const double c2 = light.k_s_kg_per_m / light.mass_kg;
  EXPECT_DOUBLE_EQ(ap.design().channels[kNorth].config.theta_min(0), 0.2564 * c2);
  EXPECT_DOUBLE_EQ(ap.design().channels[kNorth].config.theta_max(0), 1.7948 * c2);
  EXPECT_EQ(ap.state().estimates[kNorth].theta_hat(0), c2);

  vehicle::QuadrotorParams broken = vehicle::IrisTable31();
  broken.ixx_kgm2 = -1.0;
  EXPECT_THROW((void)Autopilot::Build(DefaultAutopilotConfig(), broken), std::invalid_argument);
}

}  // namespace
}  // namespace arclmi::controllers::arc_lmi
