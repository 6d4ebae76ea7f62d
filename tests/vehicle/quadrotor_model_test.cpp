// Instantaneous properties of the plant derivative: hover trim, signs of thrust, torques and
// drag, the mixing matrices (3.18)/(3.19), saturation, and the Euler angle helpers.
#include "arclmi/vehicle/quadrotor_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace arclmi::vehicle {
namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;
using Eigen::Vector4d;

constexpr double kPi = std::numbers::pi;
constexpr double kRoundOff = 1e-12;      // double arithmetic on O(1) quantities
constexpr double kTrimTol = 1e-9;        // [m/s^2, rad/s^2] residual of the hover trim
constexpr double kPrintedDigits = 0.05;  // [rad/s] errata 14 prints one decimal

QuadrotorStateVector Derivative(const QuadrotorState& s, const Vector4d& cmd,
                                const QuadrotorParams& p, const Vector3d& wind = Vector3d::Zero()) {
  return QuadrotorDerivative(0.0, PackState(s), cmd, wind, p);
}

// The precomputed constants are the defining matrices of their own parameter set: I I^-1 = 1
// and M M^-1 = 1 (fails if DeriveParams mixed up fields or parameter sets), for a changed mass
// and a larger I_xz so that no entry is the Table 3.1 default.
TEST(DeriveParams, ConstantsInvertEachOther) {
  QuadrotorParams p = IrisTable31();
  p.mass_kg += 0.5;
  p.ixz_kgm2 *= 3.0;
  p.l_phi_b_m = 0.19;
  const QuadrotorDerivedParams d = DeriveParams(p);
  EXPECT_TRUE((d.inertia_kgm2 * d.inverse_inertia_per_kgm2).isIdentity(kRoundOff));
  EXPECT_TRUE((d.mixing * d.inverse_mixing).isIdentity(kRoundOff));
  EXPECT_EQ(d.inertia_kgm2(0, 2), -p.ixz_kgm2);
  EXPECT_EQ(d.mixing(1, 2), p.l_phi_b_m * p.k_t_ns2);
}

TEST(HoverTrim, RotorSpeedsMatchTheThesisAndErrata14) {
  const QuadrotorParams p = IrisTable31();
  // Issue/errata: about 426 rad/s mean; front 430.7, back 421.1 rad/s.
  EXPECT_NEAR(MeanHoverRotorSpeed(p), std::sqrt(1.282 * 9.81 / (4 * 1.733e-5)), kRoundOff);
  EXPECT_NEAR(MeanHoverRotorSpeed(p), 426.0, 0.5);
  const Vector4d w = HoverRotorSpeeds(p);
  EXPECT_NEAR(w(0), 430.7, kPrintedDigits);
  EXPECT_NEAR(w(1), 430.7, kPrintedDigits);
  EXPECT_NEAR(w(2), 421.1, kPrintedDigits);
  EXPECT_NEAR(w(3), 421.1, kPrintedDigits);
  // Front rotors carry 51 % of the thrust.
  const double front = w(0) * w(0) + w(1) * w(1);
  EXPECT_NEAR(front / w.squaredNorm(), 0.136 / 0.266, kRoundOff);
}

TEST(HoverTrim, IsAnEquilibriumAtAnyYaw) {
  const QuadrotorParams p = IrisTable31();
  for (double psi : {0.0, 0.7, -2.5}) {
    const QuadrotorState s = HoverState(Vector3d(1.0, -2.0, -10.0), psi, p);
    EXPECT_DOUBLE_EQ(s.AltitudeM(), 10.0);
    const QuadrotorStateVector dx = Derivative(s, s.omega_radps, p);
    EXPECT_LT(dx.segment<3>(state_index::kVelocity).norm(), kTrimTol) << "psi " << psi;
    EXPECT_LT(dx.segment<3>(state_index::kBodyRate).norm(), kTrimTol) << "psi " << psi;
    EXPECT_LT(dx.segment<4>(state_index::kRotorSpeed).norm(), kTrimTol);
    EXPECT_LT(dx.segment<4>(state_index::kQuaternion).norm(), kRoundOff);
    EXPECT_LT(dx.segment<3>(state_index::kPosition).norm(), kRoundOff);
  }
}

TEST(HoverTrim, EqualSpeedsBalanceWeightButPitchTheNoseDown) {
  // With l_theta_b > l_theta_f equal speeds give a nose-down torque: the split matters.
  const QuadrotorParams p = IrisTable31();
  QuadrotorState s;
  s.omega_radps.setConstant(MeanHoverRotorSpeed(p));
  const QuadrotorStateVector dx = Derivative(s, s.omega_radps, p);
  EXPECT_NEAR(dx(state_index::kVelocity + 2), 0.0, kTrimTol);
  const double tau_theta =
      p.k_t_ns2 * s.omega_radps(0) * s.omega_radps(0) * 2.0 * (p.l_theta_f_m - p.l_theta_b_m);
  EXPECT_LT(tau_theta, 0.0);
  EXPECT_NEAR(dx(state_index::kBodyRate + 1), tau_theta / p.iyy_kgm2, kTrimTol);
}

TEST(Forces, ThrustAlongMinusZBodyAndMassOnGravity) {
  QuadrotorParams p = IrisTable31();
  p.mass_kg = 2.0;  // a wrong mass placement (errata 12) would show with m != 1
  const double phi = 0.5;
  QuadrotorState s;
  s.q_NB = QuaternionFromEuler({phi, 0.0, 0.0});
  // Equal speeds giving T = m g (pitch torque irrelevant for the instantaneous acceleration).
  s.omega_radps.setConstant(MeanHoverRotorSpeed(p));
  const Vector3d a = Derivative(s, s.omega_radps, p).segment<3>(state_index::kVelocity);
  // Rolling right (phi > 0) tilts the thrust towards +E.
  EXPECT_NEAR(a.x(), 0.0, kTrimTol);
  EXPECT_NEAR(a.y(), p.g_mps2 * std::sin(phi), kTrimTol);
  EXPECT_NEAR(a.z(), p.g_mps2 * (1.0 - std::cos(phi)), kTrimTol);
}

TEST(Torques, SignsFollowFigure33) {
  const QuadrotorParams p = IrisTable31();
  const Vector4d base = Vector4d::Constant(400.0);
  auto rates = [&](const Vector4d& w) {
    QuadrotorState s;
    s.omega_radps = w;
    return Vector3d(Derivative(s, w, p).segment<3>(state_index::kBodyRate));
  };
  const Vector3d w0 = rates(base);
  // Roll right: more thrust on the left rotors 2, 3.
  EXPECT_GT(rates(base + Vector4d(0, 20, 20, 0))(0) - w0(0), 0.0);
  // Pitch up: more thrust on the front rotors 1, 2.
  EXPECT_GT(rates(base + Vector4d(20, 20, 0, 0))(1) - w0(1), 0.0);
  // Yaw clockwise from above: rotors 1, 3 faster (errata 12: tau_psi = b(O1^2-O2^2+O3^2-O4^2)).
  const Vector4d yaw = base + Vector4d(20, 0, 20, 0);
  const RotorWrench wr = RotorWrenchFromSpeeds(yaw, p);
  EXPECT_NEAR(wr.tau_B.z(), p.b_nms2 * (420.0 * 420.0 * 2 - 400.0 * 400.0 * 2), kRoundOff);
  EXPECT_GT(rates(yaw)(2), 0.0);
}

TEST(Torques, GyroscopicMomentUsesErrata10Sign) {
  // Omega_r = O1 - O2 + O3 - O4 and Gamma = I_r Omega_r [q, -p, 0] (3.7).
  QuadrotorParams p = IrisTable31();
  p.ixz_kgm2 = 0.0;  // isolate the gyroscopic term in each axis
  QuadrotorState s;
  s.omega_radps = Vector4d(500, 300, 500, 300);
  s.w_B = Vector3d(0.3, -0.2, 0.0);
  const double omega_r = RelativeRotorSpeed(s.omega_radps);
  EXPECT_EQ(omega_r, 400.0);
  const Vector3d wdot = Derivative(s, s.omega_radps, p).segment<3>(state_index::kBodyRate);
  const RotorWrench wr = RotorWrenchFromSpeeds(s.omega_radps, p);
  const Matrix3d I = p.InertiaMatrix();
  const Vector3d gyro(p.i_r_kgm2 * omega_r * s.w_B.y(), -p.i_r_kgm2 * omega_r * s.w_B.x(), 0.0);
  const Vector3d expected = I.inverse() * (wr.tau_B + gyro - s.w_B.cross(I * s.w_B));
  EXPECT_LT((wdot - expected).norm(), kRoundOff * expected.norm() + kRoundOff);
}

TEST(Drag, InertialFrameFormIsEquation34AgainstTheAir) {
  QuadrotorParams p = IrisTable31();
  p.k_s_kg_per_m = 0.1;
  p.k_u_kg_per_m = 0.4;
  QuadrotorState s;
  s.q_NB = QuaternionFromEuler({0.3, -0.2, 1.0});  // attitude must not matter in (3.4)
  s.v_N = Vector3d(2.0, -1.0, 0.5);
  const Vector3d wind(5.0, 1.0, -1.5);
  const Vector3d a = Derivative(s, Vector4d::Zero(), p, wind).segment<3>(state_index::kVelocity);
  const Vector3d rel = s.v_N - wind;  // (-3, -2, 2)
  const Vector3d expected(-0.1 * rel.x() * std::abs(rel.x()) / p.mass_kg,
                          -0.1 * rel.y() * std::abs(rel.y()) / p.mass_kg,
                          p.g_mps2 - 0.4 * rel.z() * std::abs(rel.z()) / p.mass_kg);
  EXPECT_LT((a - expected).norm(), kRoundOff);
  // A vehicle at rest in a north wind is pushed north.
  EXPECT_GT(a.x(), 0.0);
}

TEST(Drag, BodyFrameFormIsB1AndDiffersWhenTilted) {
  QuadrotorParams p = IrisTable31();
  p.k_s_kg_per_m = 0.1;
  p.k_u_kg_per_m = 0.4;
  const Vector3d v_rel(0.0, 3.0, 0.0);  // eastward through still air
  // Level: both forms agree.
  const Matrix3d level = Matrix3d::Identity();
  p.drag_frame = DragFrame::kBody;
  const Vector3d f_body_level = DragForceNed(v_rel, level, p);
  p.drag_frame = DragFrame::kInertial;
  EXPECT_LT((f_body_level - DragForceNed(v_rel, level, p)).norm(), kRoundOff);
  // Rolled 90 deg: z_B points west, so the eastward air meets the k_u face.
  const Matrix3d rolled = RotationNedFromBody({kPi / 2, 0.0, 0.0});
  p.drag_frame = DragFrame::kBody;
  EXPECT_LT((DragForceNed(v_rel, rolled, p) - Vector3d(0, -0.4 * 9.0, 0)).norm(), kRoundOff);
  p.drag_frame = DragFrame::kInertial;
  EXPECT_LT((DragForceNed(v_rel, rolled, p) - Vector3d(0, -0.1 * 9.0, 0)).norm(), kRoundOff);
}

TEST(Mixing, MatricesAreExactInverses) {
  for (QuadrotorParams p : {IrisTable31(), [] {
                              QuadrotorParams q = IrisTable31();
                              q.l_phi_f_m = 0.3;
                              q.l_theta_b_m = 0.2;
                              q.b_nms2 = 3e-7;
                              return q;
                            }()}) {
    const Matrix4d M = MixingMatrix(p);
    const Matrix4d Minv = InverseMixingMatrix(p);
    EXPECT_LT((M * Minv - Matrix4d::Identity()).cwiseAbs().maxCoeff(), kRoundOff);
    EXPECT_LT((Minv * M - Matrix4d::Identity()).cwiseAbs().maxCoeff(), kRoundOff);
    // And against a numerical inverse of (3.18).
    const Matrix4d lu = M.inverse();
    EXPECT_LT((Minv - lu).norm() / lu.norm(), 1e-12);
  }
}

TEST(Mixing, ClampRotorCommandFlagsEachLimit) {
  QuadrotorParams p = IrisTable31();
  p.omega_min_radps = 100.0;
  const RotorCommand c =
      ClampRotorCommand(Vector4d(50.0, 400.0, 900.0, std::numeric_limits<double>::quiet_NaN()), p);
  EXPECT_EQ(c.omega_radps, Vector4d(100.0, 400.0, 750.0, 100.0));
  EXPECT_TRUE(c.saturated[0]);
  EXPECT_FALSE(c.saturated[1]);
  EXPECT_TRUE(c.saturated[2]);
  EXPECT_TRUE(c.saturated[3]);
  // The derivative drives the motors towards the clamped command.
  QuadrotorState s;
  s.omega_radps.setConstant(700.0);
  const Vector4d wdot =
      Derivative(s, Vector4d::Constant(2000.0), p).segment<4>(state_index::kRotorSpeed);
  EXPECT_LT((wdot - Vector4d::Constant(p.k_m_per_s * 50.0)).norm(), kRoundOff * 1e3);
}

// --- Euler angles ---------------------------------------------------------------------------

// (3.1) typed from the thesis: R_b^I, N to B.
Matrix3d ThesisRbI(double f, double t, double s) {
  const double cf = std::cos(f), sf = std::sin(f), ct = std::cos(t), st = std::sin(t),
               cs = std::cos(s), ss = std::sin(s);
  Matrix3d R;
  R << ct * cs, ct * ss, -st,                                   //
      sf * st * cs - cf * ss, sf * st * ss + cf * cs, sf * ct,  //
      cf * st * cs + sf * ss, cf * st * ss - sf * cs, cf * ct;
  return R;
}

TEST(Euler, QuaternionMatchesEquations31And32AndRoundTrips) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-kPi + 1e-6, kPi),
      pitch(-kPi / 2 + 1e-3, kPi / 2 - 1e-3);
  for (int i = 0; i < 500; ++i) {
    const EulerAngles e{ang(rng), pitch(rng), ang(rng)};
    const Matrix3d R = QuaternionFromEuler(e).toRotationMatrix();
    EXPECT_LT((R - RotationNedFromBody(e)).norm(), kRoundOff);
    EXPECT_LT((R.transpose() - ThesisRbI(e.phi_rad, e.theta_rad, e.psi_rad)).norm(), kRoundOff);
    // Scale the quaternion: extraction must not care about the norm.
    Eigen::Quaterniond q = QuaternionFromEuler(e);
    q.coeffs() *= 1.7;
    const EulerAngles back = EulerFromQuaternion(q);
    EXPECT_NEAR(back.phi_rad, e.phi_rad, 1e-9);
    EXPECT_NEAR(back.theta_rad, e.theta_rad, 1e-9);
    EXPECT_NEAR(back.psi_rad, e.psi_rad, 1e-9);
  }
}

TEST(Euler, GimbalLockKeepsTheRotation) {
  for (double theta : {kPi / 2, -kPi / 2}) {
    const EulerAngles e{0.4, theta, -1.1};
    const EulerAngles back = EulerFromQuaternion(QuaternionFromEuler(e));
    EXPECT_NEAR(back.theta_rad, theta, 1e-6);
    EXPECT_LT((RotationNedFromBody(back) - RotationNedFromBody(e)).norm(), 1e-6);
  }
}

TEST(Euler, RateTransformsOf33AreInverse) {
  const EulerAngles e{0.4, -0.9, 2.0};
  const Vector3d w(0.3, -1.2, 0.7);
  const Vector3d d = EulerRatesFromBodyRates(e, w);
  EXPECT_LT((BodyRatesFromEulerRates(e, d) - w).norm(), kRoundOff);
  // Kinematics: the quaternion derivative of the model moves the Euler angles at (3.3)'s rate.
  QuadrotorState s;
  s.q_NB = QuaternionFromEuler(e);
  s.w_B = w;
  const QuadrotorStateVector dx = Derivative(s, Vector4d::Zero(), IrisTable31());
  constexpr double h = 1e-6;  // [s] central difference
  Eigen::Vector4d qc = PackState(s).segment<4>(state_index::kQuaternion);
  auto euler_at = [&](double dt) {
    const Eigen::Vector4d v = qc + dt * dx.segment<4>(state_index::kQuaternion);
    const EulerAngles a = EulerFromQuaternion(Eigen::Quaterniond(v(0), v(1), v(2), v(3)));
    return Vector3d(a.phi_rad, a.theta_rad, a.psi_rad);
  };
  const Vector3d fd = (euler_at(h) - euler_at(-h)) / (2 * h);
  EXPECT_LT((fd - d).norm(), 1e-7);  // O(h^2) truncation + round-off / h
}

TEST(State, PackUnpackRoundTripAndBodyVelocity) {
  QuadrotorState s;
  s.p_N = Vector3d(1, 2, -3);
  s.v_N = Vector3d(4, 5, 6);
  s.q_NB = QuaternionFromEuler({0.1, 0.2, 0.3});
  s.w_B = Vector3d(7, 8, 9);
  s.omega_radps = Vector4d(10, 11, 12, 13);
  const QuadrotorState t = UnpackState(PackState(s));
  EXPECT_EQ(t.p_N, s.p_N);
  EXPECT_EQ(t.v_N, s.v_N);
  EXPECT_EQ(t.q_NB.coeffs(), s.q_NB.coeffs());
  EXPECT_EQ(t.w_B, s.w_B);
  EXPECT_EQ(t.omega_radps, s.omega_radps);
  EXPECT_DOUBLE_EQ(t.AltitudeM(), 3.0);
  EXPECT_LT((s.VelocityBody() - ThesisRbI(0.1, 0.2, 0.3) * s.v_N).norm(), kRoundOff * 10);
}

}  // namespace
}  // namespace arclmi::vehicle
