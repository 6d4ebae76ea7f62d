// Integrated behaviour of the plant against physics: free fall, motor lag, terminal velocity,
// conservation of angular momentum and energy, and a literal integration of Appendix B.
// Odeint's dense output copies fixed-size Eigen states before writing them; GCC flags that inside
// Eigen (false positive). The pragma must precede the includes.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "arclmi/sim/integrators.hpp"
#include "arclmi/sim/plant_step.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::vehicle {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::Vector4d;
using sim::PlantInput;
using sim::StepPlantRk4;

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1e-3;  // [s] the fixed step of the thesis-like runs

QuadrotorState RunRk4(QuadrotorState s, double duration_s, const PlantInput& in,
                      const QuadrotorParams& p) {
  const int n = static_cast<int>(std::lround(duration_s / kDt));
  for (int k = 0; k < n; ++k) s = StepPlantRk4(s, k * kDt, kDt, in, p);
  return s;
}

QuadrotorParams DragFree(QuadrotorParams p) {
  p.k_s_kg_per_m = 0.0;
  p.k_u_kg_per_m = 0.0;
  return p;
}

TEST(FreeFall, FollowsGravityWhateverTheAttitude) {
  const QuadrotorParams p = DragFree(IrisTable31());
  QuadrotorState s;
  s.p_N = Vector3d(0, 0, -100);
  s.q_NB = QuaternionFromEuler({0.6, -0.4, 1.2});
  s.v_N = Vector3d(1.0, -2.0, 0.0);
  const QuadrotorState e = RunRk4(s, 2.0, PlantInput{}, p);
  constexpr double kTol = 1e-9;  // RK4 is exact for polynomials of degree <= 4; round-off only
  EXPECT_NEAR(e.v_N.z(), p.g_mps2 * 2.0, kTol);
  EXPECT_NEAR(e.p_N.z(), -100.0 + 0.5 * p.g_mps2 * 4.0, kTol);
  EXPECT_NEAR(e.p_N.x(), 2.0, kTol);
  EXPECT_NEAR(e.p_N.y(), -4.0, kTol);
  EXPECT_LT(e.w_B.norm(), kTol);
}

TEST(Motor, ReachesSixtyThreePercentOfAStepAfterOneTimeConstant) {
  const QuadrotorParams p = IrisTable31();
  QuadrotorState s;
  s.omega_radps.setConstant(300.0);
  PlantInput in;
  in.omega_cmd_radps = Vector4d(500.0, 400.0, 300.0, 100.0);
  const QuadrotorState e = RunRk4(s, 1.0 / p.k_m_per_s, in, p);  // 50 steps of 1 ms
  constexpr double kTol = 1e-6;  // [rad/s] RK4 error of exp(-k_m t), (k_m dt)^5 / 120 per step
  for (int i = 0; i < 4; ++i) {
    const double step = in.omega_cmd_radps(i) - 300.0;
    EXPECT_NEAR(e.omega_radps(i) - 300.0, step * (1.0 - std::exp(-1.0)), kTol) << i;
  }
  EXPECT_NEAR((e.omega_radps(0) - 300.0) / 200.0, 0.632, 1e-3);
}

TEST(Motor, CommandIsClampedBeforeTheLag) {
  const QuadrotorParams p = IrisTable31();
  QuadrotorState s;
  s.omega_radps.setConstant(700.0);
  PlantInput in;
  in.omega_cmd_radps.setConstant(2000.0);
  const QuadrotorState e = RunRk4(s, 0.05, in, p);
  // Tends to 750, not 2000: 700 + 50 (1 - 1/e).
  EXPECT_NEAR(e.omega_radps(0), 700.0 + 50.0 * (1.0 - std::exp(-1.0)), 1e-6);
}

TEST(Drag, TerminalVerticalVelocityIsSqrtMgOverKu) {
  const QuadrotorParams p = IrisTable31();
  const double v_t = std::sqrt(p.mass_kg * p.g_mps2 / p.k_u_kg_per_m);
  EXPECT_NEAR(v_t, 7.092, 1e-3);
  QuadrotorState s;
  s.p_N.z() = -1000.0;
  // Analytic fall from rest: v = v_t tanh(g t / v_t).
  QuadrotorState one = RunRk4(s, 1.0, PlantInput{}, p);
  EXPECT_NEAR(one.v_N.z(), v_t * std::tanh(p.g_mps2 / v_t), 1e-8);
  const QuadrotorState e = RunRk4(one, 14.0, PlantInput{}, p);
  EXPECT_NEAR(e.v_N.z(), v_t, 1e-8);
  // In a 3 m/s updraft the terminal velocity is relative to the air.
  PlantInput up;
  up.v_wind_N = Vector3d(0, 0, -3.0);
  const QuadrotorState u = RunRk4(s, 15.0, up, p);
  EXPECT_NEAR(u.v_N.z(), v_t - 3.0, 1e-8);
}

// A free body: no gravity, thrust, rotor torques or drag, rotors spinning at constant speed.
QuadrotorParams FreeBody() {
  QuadrotorParams p = DragFree(IrisTable31());
  p.g_mps2 = 0.0;
  p.k_t_ns2 = 0.0;
  p.b_nms2 = 0.0;
  return p;
}

QuadrotorState IntegrateTight(const QuadrotorState& s, double t1, const Vector4d& cmd,
                              const QuadrotorParams& p) {
  return sim::IntegratePlantAdaptive(s, 0.0, t1, PlantInput{cmd, Vector3d::Zero()}, p, 1e-13,
                                     1e-13);
}

TEST(FreeBody, ConservesTotalAngularMomentumAndEnergyWithSpinningRotors) {
  const QuadrotorParams p = FreeBody();
  QuadrotorState s;
  s.q_NB = QuaternionFromEuler({0.2, 0.3, -0.4});
  s.w_B = Vector3d(2.0, -1.5, 1.0);
  s.omega_radps = Vector4d(600, 200, 500, 300);  // Omega_r = 600 rad/s
  const Vector3d h0 = TotalAngularMomentumNed(s, p);
  const double e0 = BodyRotationalEnergy(s, p);
  const QuadrotorState e = IntegrateTight(s, 2.0, s.omega_radps, p);
  // The gyroscopic moment dominates (I_r Omega_r = 0.053 against |I w| ~ 0.013 kg m^2/s), so
  // the body rates change a lot; TotalAngularMomentumNed takes the rotors' momentum from their
  // spin directions (rotors 1, 3 about -z_B, implied by the yaw row of (3.18)), so a wrong sign
  // of Gamma in the model (the printed (3.7), errata 10) breaks this check.
  EXPECT_GT((e.w_B - s.w_B).norm(), 0.5);
  constexpr double kConserveTol = 1e-9;  // relative, integration at 1e-13 tolerance
  EXPECT_LT((TotalAngularMomentumNed(e, p) - h0).norm() / h0.norm(), kConserveTol);
  EXPECT_NEAR(BodyRotationalEnergy(e, p) / e0, 1.0, kConserveTol);
}

TEST(FreeBody, ReactionTorqueOptionConservesMomentumDuringSpinUp) {
  QuadrotorParams p = FreeBody();
  QuadrotorState s;
  s.w_B = Vector3d(0.5, -0.3, 0.2);
  s.omega_radps = Vector4d(300, 300, 300, 300);
  const Vector4d cmd(600, 200, 500, 300);  // Omega_r goes 0 -> 600 rad/s
  p.rotor_reaction_torque = true;
  const Vector3d h0 = TotalAngularMomentumNed(s, p);
  const QuadrotorState e = IntegrateTight(s, 1.0, cmd, p);
  EXPECT_LT((TotalAngularMomentumNed(e, p) - h0).norm() / h0.norm(), 1e-9);
  // Neglected (the thesis's and our default plant): the body does not react to the spin-up,
  // so the total changes by about I_r Delta Omega_r = 0.05 kg m^2/s (~20 times h0).
  p.rotor_reaction_torque = false;
  const QuadrotorState n = IntegrateTight(s, 1.0, cmd, p);
  EXPECT_GT((TotalAngularMomentumNed(n, p) - h0).norm(), 0.5 * p.i_r_kgm2 * 600.0);
}

// --- Appendix B, typed literally -------------------------------------------------------------
// y = [N, E, h, u, v, w, phi, theta, psi, p, q, r, O1, O2, O3, O4].
using Vec16 = Eigen::Matrix<double, 16, 1>;

struct AppendixB {
  QuadrotorParams P;
  Vector3d wind_N;
  Vector4d (*cmd)(double);

  void operator()(const Vec16& y, Vec16& dy, double t) const {
    const double u = y(3), v = y(4), w = y(5);
    const double phi = y(6), theta = y(7), psi = y(8);
    const double p = y(9), q = y(10), r = y(11);
    const double O1 = y(12), O2 = y(13), O3 = y(14), O4 = y(15);
    const double m = P.mass_kg, g = P.g_mps2, ks = P.k_s_kg_per_m, ku = P.k_u_kg_per_m;
    const double Ixx = P.ixx_kgm2, Iyy = P.iyy_kgm2, Izz = P.izz_kgm2, Ixz = P.ixz_kgm2;
    const double Ir = P.i_r_kgm2;
    const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
                 cs = std::cos(psi), ss = std::sin(psi);
    // (3.16), (3.12)-(3.15) with errata 12 for tau_psi.
    const double f1 = P.k_t_ns2 * O1 * O1, f2 = P.k_t_ns2 * O2 * O2, f3 = P.k_t_ns2 * O3 * O3,
                 f4 = P.k_t_ns2 * O4 * O4;
    const double T = f1 + f2 + f3 + f4;
    const double tphi = P.l_phi_f_m * (-f1 + f2) + P.l_phi_b_m * (f3 - f4);
    const double ttheta = P.l_theta_f_m * (f1 + f2) - P.l_theta_b_m * (f3 + f4);
    const double tpsi = P.b_nms2 * (O1 * O1 - O2 * O2 + O3 * O3 - O4 * O4);
    const double Or = O1 - O2 + O3 - O4;  // errata 10
    // Body-axis wind (the thesis leaves it undefined): w_xyz = R_b^I w_N with (3.1).
    const double wx = ct * cs * wind_N.x() + ct * ss * wind_N.y() - st * wind_N.z();
    const double wy = (sf * st * cs - cf * ss) * wind_N.x() +
                      (sf * st * ss + cf * cs) * wind_N.y() + sf * ct * wind_N.z();
    const double wz = (cf * st * cs + sf * ss) * wind_N.x() +
                      (cf * st * ss - sf * cs) * wind_N.y() + cf * ct * wind_N.z();
    // (B.4)
    dy(0) = cs * ct * u + (cs * st * sf - ss * cf) * v + (cs * st * cf + ss * sf) * w;
    dy(1) = ss * ct * u + (ss * st * sf + cs * cf) * v + (ss * st * cf - cs * sf) * w;
    dy(2) = st * u - ct * sf * v - ct * cf * w;
    // (B.1)
    dy(3) = r * v - q * w - g * st - ks / m * (u - wx) * std::abs(u - wx);
    dy(4) = p * w - r * u + g * ct * sf - ks / m * (v - wy) * std::abs(v - wy);
    dy(5) = q * u - p * v + g * ct * cf - ku / m * (w - wz) * std::abs(w - wz) - T / m;
    // (B.2)
    dy(6) = p + (q * sf + r * cf) * std::tan(theta);
    dy(7) = q * cf - r * sf;
    dy(8) = (q * sf + r * cf) / ct;
    // (B.3), tau_w = 0
    const double gam = Ixx * Izz - Ixz * Ixz;
    dy(9) = (Ixz * (Ixx - Iyy + Izz) * p * q + (Iyy * Izz - Izz * Izz - Ixz * Ixz) * q * r +
             Izz * Ir * Or * q + Izz * tphi + Ixz * tpsi) /
            gam;
    dy(10) = ((Izz - Ixx) * p * r + Ixz * (r * r - p * p) - Ir * Or * p + ttheta) / Iyy;
    dy(11) = ((Ixx * Ixx - Ixx * Iyy + Ixz * Ixz) * p * q + Ixz * (-Ixx + Iyy - Izz) * q * r +
              Ixz * Ir * Or * q + Ixx * tpsi + Ixz * tphi) /
             gam;
    // (3.23)
    const Vector4d c = cmd(t);
    dy(12) = P.k_m_per_s * (c(0) - O1);
    dy(13) = P.k_m_per_s * (c(1) - O2);
    dy(14) = P.k_m_per_s * (c(2) - O3);
    dy(15) = P.k_m_per_s * (c(3) - O4);
  }
};

// Pitch-up doublet with roll and yaw activity: front rotors up, back down for 0.25 s, then the
// reverse, pitching to ~60 deg; rotors 1, 3 faster than 2, 4 for yaw (and Omega_r ~ 240 rad/s).
Vector4d Manoeuvre(double t) {
  const Vector4d hover(430.7, 430.7, 421.1, 421.1);
  const double pitch = t < 0.25 ? 12.0 : (t < 0.5 ? -12.0 : 0.0);
  const double roll = 2.0 * std::sin(2.0 * kPi * t);
  const double yaw = 60.0;
  return hover +
         Vector4d(pitch - roll + yaw, pitch + roll - yaw, -pitch + roll + yaw, -pitch - roll - yaw);
}

TEST(AppendixB, QuaternionModelAgreesWithTheEulerEquationsOnAnAggressiveManoeuvre) {
  QuadrotorParams P = IrisTable31();
  P.drag_frame = DragFrame::kBody;  // (B.1) applies drag in body axes
  const Vector3d wind_N(3.0, -2.0, 1.0);
  const AppendixB thesis{P, wind_N, &Manoeuvre};

  QuadrotorState s0 = HoverState(Vector3d(0, 0, -10), 0.3, P);
  s0.v_N = Vector3d(1.0, 0.5, -0.2);
  Vec16 y0;
  const Vector3d vb0 = s0.VelocityBody();
  y0 << s0.p_N.x(), s0.p_N.y(), -s0.p_N.z(), vb0, 0.0, 0.0, 0.3, s0.w_B, s0.omega_radps;

  namespace ode = boost::numeric::odeint;
  using Dopri16 = ode::runge_kutta_dopri5<Vec16, double, Vec16, double, ode::vector_space_algebra>;
  using Dopri17 = ode::runge_kutta_dopri5<QuadrotorStateVector, double, QuadrotorStateVector,
                                          double, ode::vector_space_algebra>;
  auto model = [&](const QuadrotorStateVector& x, QuadrotorStateVector& dx, double t) {
    dx = QuadrotorDerivative(t, x, Manoeuvre(t), wind_N, P);
  };

  constexpr double kTol = 1e-12;   // both integrations
  constexpr double kAgree = 1e-7;  // [m, m/s, rad, rad/s] agreement to integration accuracy
  Vec16 y = y0;
  QuadrotorStateVector x = PackState(s0);
  auto dense_b = ode::make_dense_output(kTol, kTol, Dopri16());
  auto dense_q = ode::make_dense_output(kTol, kTol, Dopri17());
  double max_theta = 0.0;
  double t = 0.0;
  constexpr double kSample = 0.05;  // [s] comparison interval
  for (int k = 1; k <= 30; ++k) {
    const double t1 = k * kSample;
    // Integrate both across the command switches at 0.25 s and 0.5 s (dense output handles
    // the discontinuity by shrinking the step).
    ode::integrate_adaptive(dense_b, thesis, y, t, t1, 1e-4);
    ode::integrate_adaptive(dense_q, model, x, t, t1, 1e-4);
    t = t1;
    const QuadrotorState s = UnpackState(x);
    const EulerAngles e = EulerFromQuaternion(s.q_NB);
    max_theta = std::max(max_theta, std::abs(e.theta_rad));
    EXPECT_NEAR(s.p_N.x(), y(0), kAgree) << "t " << t;
    EXPECT_NEAR(s.p_N.y(), y(1), kAgree) << "t " << t;
    EXPECT_NEAR(s.AltitudeM(), y(2), kAgree) << "t " << t;
    EXPECT_LT((s.VelocityBody() - y.segment<3>(3)).norm(), kAgree) << "t " << t;
    // The Euler integration is not wrapped; roll passes +-pi near the end.
    EXPECT_NEAR(std::remainder(e.phi_rad - y(6), 2 * kPi), 0.0, kAgree) << "t " << t;
    EXPECT_NEAR(e.theta_rad, y(7), kAgree) << "t " << t;
    EXPECT_NEAR(std::remainder(e.psi_rad - y(8), 2 * kPi), 0.0, kAgree) << "t " << t;
    EXPECT_LT((s.w_B - y.segment<3>(9)).norm(), kAgree) << "t " << t;
    EXPECT_LT((s.omega_radps - y.segment<4>(12)).norm(), kAgree) << "t " << t;
  }
  // The manoeuvre really was aggressive.
  EXPECT_GT(max_theta, 55.0 * kPi / 180.0);
  EXPECT_LT(max_theta, 80.0 * kPi / 180.0);  // stays clear of the Euler singularity
}

}  // namespace
}  // namespace arclmi::vehicle
