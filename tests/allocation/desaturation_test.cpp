// Sequential desaturation at the rotor limits (allocation/desaturation.hpp): the plain inverse
// when it fits, otherwise roll/pitch kept (never reversed, never turned), collective moved as
// little as possible, yaw given up first; each step checked against an independent search.
#include "arclmi/allocation/desaturation.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "arclmi/allocation/allocation.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace {

using arclmi::allocation::DesaturatedWrench;
using arclmi::allocation::DesaturateSequentially;
using arclmi::vehicle::QuadrotorParams;
using Eigen::Vector3d;
using Eigen::Vector4d;

constexpr double kWrenchTol = 1e-9;  // [N], [N m]: the wrench is rebuilt from speeds (rounding)
constexpr double kShareStep = 1e-7;  // [-] a share this much larger must not fit

struct Rotors {
  QuadrotorParams params = arclmi::vehicle::IrisTable31();
  Eigen::Matrix4d inverse = arclmi::vehicle::InverseMixingMatrix(params);
  DesaturatedWrench Run(double t, const Vector3d& tau) const {
    return DesaturateSequentially(t, tau, params, inverse);
  }
  double Lo() const { return params.omega_min_radps * params.omega_min_radps; }
  double Hi() const { return params.omega_max_radps * params.omega_max_radps; }
  /// The smallest distance of a_i T + s r_i + y d_i to the limits (negative: a limit violated).
  double Slack(double t, const Vector3d& tau, double s, double y) const {
    Vector4d w;
    w << t, s * tau(0), s * tau(1), y * tau(2);
    const Vector4d u = inverse * w;
    return std::min((u.array() - Lo()).minCoeff(), (Hi() - u.array()).minCoeff());
  }
  /// Independent of the pairwise formula: the largest slack over T' for roll/pitch share s
  /// (slack is concave in T': a ternary search finds its maximum).
  double BestSlackOverThrust(const Vector3d& tau, double s) const {
    double lo = -100.0, hi = 200.0;
    for (int k = 0; k < 300; ++k) {
      const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
      if (Slack(m1, tau, s, 0.0) < Slack(m2, tau, s, 0.0)) {
        lo = m1;
      } else {
        hi = m2;
      }
    }
    return Slack(0.5 * (lo + hi), tau, s, 0.0);
  }
};

Vector3d WrenchTorque(const DesaturatedWrench& d, const QuadrotorParams& p) {
  return arclmi::vehicle::RotorWrenchFromSpeeds(d.omega_radps, p).tau_B;
}

TEST(Desaturation, IdenticalToThePlainInverseWhenNothingSaturates) {
  const Rotors s;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> thrust(8.0, 25.0), torque(-0.3, 0.3), yaw(-0.02, 0.02);
  int checked = 0;
  for (int k = 0; k < 5000; ++k) {
    const double t = thrust(rng);
    const Vector3d tau(torque(rng), torque(rng), yaw(rng));
    const auto plain = arclmi::allocation::MixClamped(t, tau, arclmi::allocation::MakeAllocationModel(s.params));
    if (plain.AnySaturated()) continue;
    ++checked;
    const DesaturatedWrench d = s.Run(t, tau);
    EXPECT_FALSE(d.desaturated);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(d.omega_radps(i), plain.omega_radps(i));  // bit for bit
    EXPECT_EQ(d.thrust_newton, t);
    EXPECT_EQ(d.torque_B_Nm, tau);
    EXPECT_EQ(d.roll_pitch_fraction, 1.0);
    EXPECT_EQ(d.thrust_fraction, 1.0);
    EXPECT_EQ(d.yaw_fraction, 1.0);
  }
  EXPECT_GT(checked, 2000);
}

TEST(Desaturation, RollPitchNeverReversedNorTurnedAndLimitsHeld) {
  const Rotors s;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> thrust(-20.0, 1500.0), torque(-3.0, 3.0), yaw(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double t = thrust(rng);
    const Vector3d tau(torque(rng), torque(rng), yaw(rng));
    const DesaturatedWrench d = s.Run(t, tau);
    // The speeds stay inside the limits.
    EXPECT_GE(d.omega_radps.minCoeff(), s.params.omega_min_radps);
    EXPECT_LE(d.omega_radps.maxCoeff(), s.params.omega_max_radps);
    // What the rotors really give (from the speeds, (3.18)) is what is reported...
    const auto real = arclmi::vehicle::RotorWrenchFromSpeeds(d.omega_radps, s.params);
    EXPECT_NEAR(real.thrust_newton, d.thrust_newton, kWrenchTol * 1e3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(real.tau_B(i), d.torque_B_Nm(i), kWrenchTol);
    // ...and its roll/pitch part is s times the demand: same signs, same direction.
    ASSERT_GE(d.roll_pitch_fraction, 0.0);
    ASSERT_LE(d.roll_pitch_fraction, 1.0);
    EXPECT_GE(real.tau_B(0) * tau(0), -kWrenchTol);
    EXPECT_GE(real.tau_B(1) * tau(1), -kWrenchTol);
    EXPECT_NEAR(real.tau_B(0) * tau(1) - real.tau_B(1) * tau(0), 0.0, kWrenchTol);
    ASSERT_GE(d.yaw_fraction, 0.0);
    ASSERT_LE(d.yaw_fraction, 1.0);
  }
}

TEST(Desaturation, RollPitchShareIsTheLargestAnyCollectiveAdmits) {
  const Rotors s;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> thrust(0.0, 60.0), torque(-4.0, 4.0);
  int reduced = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = thrust(rng);
    const Vector3d tau(torque(rng), torque(rng), 0.0);
    const DesaturatedWrench d = s.Run(t, tau);
    // The share taken fits with the thrust taken...
    EXPECT_GE(s.Slack(d.thrust_newton, tau, d.roll_pitch_fraction, 0.0), -1e-6 * s.Hi());
    if (d.roll_pitch_fraction < 1.0) {
      ++reduced;
      // ...and a slightly larger one fits with no thrust at all (independent search).
      EXPECT_LT(s.BestSlackOverThrust(tau, d.roll_pitch_fraction + kShareStep), 0.0);
    }
  }
  EXPECT_GT(reduced, 100);  // the sample reaches past the torque authority
}

TEST(Desaturation, CollectiveGivenUpBeforeRollAndPitch) {
  const Rotors s;
  // The inspection's crash: the wound-up altitude law asks for 1400 N with a nose-up torque.
  const Vector3d tau(0.05, 0.3, 0.0);
  const DesaturatedWrench d = s.Run(1400.0, tau);
  EXPECT_TRUE(d.desaturated);
  EXPECT_EQ(d.roll_pitch_fraction, 1.0);
  EXPECT_LT(d.thrust_fraction, 0.03);
  EXPECT_NEAR(WrenchTorque(d, s.params)(1), 0.3, kWrenchTol);
  // The collective is the largest that keeps that torque: a little more breaks a limit.
  EXPECT_LT(s.Slack(d.thrust_newton + 1e-6, tau, 1.0, 0.0), 0.0);
  // A per-rotor clamp pins all four rotors: the pitch torque is then the arm difference alone,
  // nose DOWN (l_theta_b > l_theta_f), against the demand: how the vehicle flipped.
  const auto clamped = arclmi::allocation::MixClamped(
      1400.0, tau, arclmi::allocation::MakeAllocationModel(s.params));
  EXPECT_LT(arclmi::vehicle::RotorWrenchFromSpeeds(clamped.omega_radps, s.params).tau_B(1), 0.0);

  // Near zero thrust the collective is raised instead, so the torque is still delivered.
  const DesaturatedWrench low = s.Run(0.5, Vector3d(0.4, 0.0, 0.0));
  EXPECT_EQ(low.roll_pitch_fraction, 1.0);
  EXPECT_GT(low.thrust_fraction, 1.0);
  EXPECT_NEAR(WrenchTorque(low, s.params)(0), 0.4, kWrenchTol);
}

TEST(Desaturation, YawGivenUpFirst) {
  const Rotors s;
  // Hover thrust of the loaded vehicle with a banked-turn torque and a yaw demand past the
  // rotors' authority (b / k_t = 6.6 mm).
  const double t = 1.782 * 9.81;
  const Vector3d tau(0.2, -0.1, 0.2);
  const DesaturatedWrench d = s.Run(t, tau);
  EXPECT_TRUE(d.desaturated);
  EXPECT_EQ(d.thrust_newton, t);
  EXPECT_EQ(d.roll_pitch_fraction, 1.0);
  EXPECT_EQ(d.thrust_fraction, 1.0);
  EXPECT_GT(d.yaw_fraction, 0.0);
  EXPECT_LT(d.yaw_fraction, 1.0);
  // The largest share that fits.
  EXPECT_GE(s.Slack(t, tau, 1.0, d.yaw_fraction), -1e-6 * s.Hi());
  EXPECT_LT(s.Slack(t, tau, 1.0, d.yaw_fraction + kShareStep), 0.0);
  const Vector3d real = WrenchTorque(d, s.params);
  EXPECT_NEAR(real(0), 0.2, kWrenchTol);
  EXPECT_NEAR(real(1), -0.1, kWrenchTol);
  EXPECT_NEAR(real(2), d.yaw_fraction * 0.2, kWrenchTol);
}

TEST(Desaturation, IdleSpeedLimitRespected) {
  Rotors s;
  s.params.omega_min_radps = 100.0;
  const DesaturatedWrench d = s.Run(2.0, Vector3d(0.3, 0.3, 0.05));
  EXPECT_GE(d.omega_radps.minCoeff(), 100.0 - 1e-9);
  EXPECT_LE(d.omega_radps.maxCoeff(), 750.0);
  EXPECT_EQ(d.roll_pitch_fraction, 1.0);
  EXPECT_NEAR(WrenchTorque(d, s.params)(0), 0.3, kWrenchTol);
}

TEST(Desaturation, NonFiniteDemandIdlesEveryRotor) {
  const Rotors s;
  for (const auto& [t, tau] : {std::pair{std::nan(""), Vector3d::Zero().eval()},
                               std::pair{10.0, Vector3d(0.0, INFINITY, 0.0)}}) {
    const DesaturatedWrench d = s.Run(t, tau);
    EXPECT_EQ(d.omega_radps, Vector4d::Zero());
    EXPECT_TRUE(d.desaturated);
    EXPECT_EQ(d.roll_pitch_fraction, 0.0);
    EXPECT_EQ(d.yaw_fraction, 0.0);
    for (bool b : d.at_limit) EXPECT_TRUE(b);
  }
}

}  // namespace
