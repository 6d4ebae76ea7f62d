// The allocation: the mixer (3.19) with per-rotor clamping, yaw last at the rotor limits, and the
// shared Allocate() (the sequential desaturation) with its realised wrench and axis fractions, checked against the plant's own
// forward mixing (vehicle::RotorWrenchFromSpeeds).
#include "arclmi/allocation/allocation.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::allocation {
namespace {

using Eigen::Matrix4d;
using Eigen::Vector3d;
using Eigen::Vector4d;
using vehicle::IrisTable31;
using vehicle::QuadrotorParams;
using vehicle::RotorWrench;
using vehicle::RotorWrenchFromSpeeds;

constexpr double kWrenchTol = 1e-9;  // [N, N m] sqrt and back on ~1e5 rad^2/s^2

TEST(Mixer, RealisesFeasibleWrenchesAndFlagsInfeasibleOnes) {
  const QuadrotorParams p = IrisTable31();
  const AllocationModel model = MakeAllocationModel(p);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> thrust(8.0, 25.0), torque(-0.1, 0.1), yaw(-0.005, 0.005);
  for (int i = 0; i < 100; ++i) {
    const double T = thrust(rng);
    const Vector3d tau(torque(rng), torque(rng), yaw(rng));
    const RotorSpeeds cmd = MixClamped(T, tau, model);
    if (cmd.AnySaturated()) continue;
    const RotorWrench got = RotorWrenchFromSpeeds(cmd.omega_radps, p);
    EXPECT_NEAR(got.thrust_newton, T, 1e-9 * T);
    EXPECT_LT((got.tau_B - tau).norm(), 1e-11);
  }
  // Too much thrust: every rotor at omega_max, flagged.
  const RotorSpeeds hi = MixClamped(100.0, Vector3d::Zero(), model);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(hi.omega_radps(i), p.omega_max_radps);
    EXPECT_TRUE(hi.saturated[static_cast<std::size_t>(i)]);
  }
  // A big roll torque at low thrust asks for negative Omega_1^2, Omega_4^2 (errata 14).
  const RotorSpeeds neg = MixClamped(2.0, Vector3d(0.5, 0.0, 0.0), model);
  EXPECT_TRUE(neg.saturated[0]);
  EXPECT_TRUE(neg.saturated[3]);
  EXPECT_FALSE(neg.saturated[1]);
  EXPECT_EQ(neg.omega_radps(0), p.omega_min_radps);
  // NaN never propagates.
  const RotorSpeeds nan =
      MixClamped(std::numeric_limits<double>::quiet_NaN(), Vector3d::Zero(), model);
  EXPECT_TRUE(nan.AnySaturated());
  EXPECT_TRUE(nan.omega_radps.allFinite());
}

// The survey-drop crash (docs in the report of this fix): in a banked turn the yaw channel asked
// for more yaw torque than the rotors have (0.1 N m at hover thrust), and the per-rotor clamp
// turned that into lost roll and pitch torque. With yaw mixed last, thrust, roll and pitch are
// realised exactly and yaw gets the largest share that fits.
TEST(Mixer, YawLastKeepsThrustRollPitchAndRealisesTheLargestFeasibleYaw) {
  const QuadrotorParams p = IrisTable31();
  const AllocationModel model = MakeAllocationModel(p);
  const Matrix4d Minv = model.inverse_mixing;
  const double hi_sq = p.omega_max_radps * p.omega_max_radps;
  // The wrench of seed 3 at 42.42 s: hover thrust of the bare vehicle, a roll and pitch torque,
  // 0.12 N m of yaw.
  const double T = 12.8;
  const Vector3d tau(0.15, -0.05, 0.12);
  const RotorSpeeds plain = MixClamped(T, tau, model);
  ASSERT_TRUE(plain.AnySaturated());  // the case of interest: the full yaw does not fit
  const RotorWrench lost = RotorWrenchFromSpeeds(plain.omega_radps, p);
  // The per-rotor clamp misses the roll torque by more than a tenth: the failure mode.
  EXPECT_GT(std::abs(lost.tau_B(0) - tau(0)), 0.1 * std::abs(tau(0)));

  const RotorSpeeds c = MixYawLast(T, tau, model);
  ASSERT_GT(c.yaw_fraction, 0.0);
  ASSERT_LT(c.yaw_fraction, 1.0);
  EXPECT_TRUE(c.AnySaturated());  // a rotor sits at its limit: reported
  const RotorWrench got = RotorWrenchFromSpeeds(c.omega_radps, p);
  EXPECT_NEAR(got.thrust_newton, T, kWrenchTol * T);
  EXPECT_NEAR(got.tau_B(0), tau(0), kWrenchTol);
  EXPECT_NEAR(got.tau_B(1), tau(1), kWrenchTol);
  EXPECT_NEAR(got.tau_B(2), c.yaw_fraction * tau(2), kWrenchTol);
  // The largest fraction: one rotor is at a limit, and 1 % more yaw would push it past.
  const Vector4d sq = c.omega_radps.cwiseAbs2();
  const double at_limit = std::min(sq.minCoeff(), hi_sq - sq.maxCoeff());
  EXPECT_LT(at_limit, 1e-6 * hi_sq);
  Vector4d wrench;
  wrench << T, tau(0), tau(1), 1.01 * c.yaw_fraction * tau(2);
  const Vector4d more = Minv * wrench;
  EXPECT_TRUE(more.minCoeff() < 0.0 || more.maxCoeff() > hi_sq);

  // Nothing saturates: bit for bit the plain mixer.
  const Vector3d small(0.02, -0.01, 0.002);
  const RotorSpeeds a = MixClamped(T, small, model), b = MixYawLast(T, small, model);
  EXPECT_FALSE(a.AnySaturated());
  EXPECT_EQ(a.omega_radps, b.omega_radps);
  EXPECT_EQ(b.yaw_fraction, 1.0);

  // Thrust and roll alone infeasible: yaw is dropped, the rest clamped as by the plain mixer.
  const Vector3d big_roll(0.5, 0.0, 0.05);
  const RotorSpeeds d = MixYawLast(2.0, big_roll, model);
  const RotorSpeeds e = MixClamped(2.0, Vector3d(0.5, 0.0, 0.0), model);
  EXPECT_EQ(d.yaw_fraction, 0.0);
  EXPECT_EQ(d.omega_radps, e.omega_radps);
  EXPECT_EQ(d.saturated, e.saturated);

  // NaN never propagates.
  const RotorSpeeds nan =
      MixYawLast(std::numeric_limits<double>::quiet_NaN(), Vector3d::Zero(), model);
  EXPECT_TRUE(nan.AnySaturated());
  EXPECT_TRUE(nan.omega_radps.allFinite());
}

TEST(Allocate, DeliversEveryAxisExactlyInsideTheLimits) {
  const QuadrotorParams p = IrisTable31();
  const AllocationModel model = MakeAllocationModel(p);
  const double T = 14.0;
  const Vector3d tau(0.03, -0.02, 0.004);
  const Allocation a = Allocate(T, tau, model);
  ASSERT_FALSE(a.AnySaturated());
  EXPECT_FALSE(a.desaturated);
  EXPECT_EQ(a.axis_fraction, Vector4d::Ones());
  EXPECT_EQ(a.omega_cmd_radps, MixClamped(T, tau, model).omega_radps);
  const RotorWrench plant = RotorWrenchFromSpeeds(a.omega_cmd_radps, p);
  EXPECT_NEAR(a.thrust_newton, plant.thrust_newton, 1e-12 * T);
  EXPECT_LT((a.torque_B_Nm - plant.tau_B).norm(), 1e-14);
  EXPECT_NEAR(a.thrust_newton, T, kWrenchTol * T);
  EXPECT_LT((a.torque_B_Nm - tau).norm(), kWrenchTol);
}

TEST(Allocate, ReportsTheYawShareWhenYawIsScaled) {
  const QuadrotorParams p = IrisTable31();
  const AllocationModel model = MakeAllocationModel(p);
  const double T = 12.8;
  const Vector3d tau(0.15, -0.05, 0.12);  // the banked-turn wrench: the full yaw does not fit
  const Allocation a = Allocate(T, tau, model);
  const RotorSpeeds r = MixYawLast(T, tau, model);  // the yaw-last mixer scales yaw alone too
  ASSERT_GT(r.yaw_fraction, 0.0);
  ASSERT_LT(r.yaw_fraction, 1.0);
  EXPECT_TRUE(a.desaturated);
  EXPECT_TRUE(a.AnySaturated());
  EXPECT_LT((a.omega_cmd_radps - r.omega_radps).norm(), 1e-9);
  EXPECT_EQ(a.axis_fraction.head<3>(), Eigen::Vector3d::Ones());
  EXPECT_NEAR(a.axis_fraction(kYaw), r.yaw_fraction, 1e-12);
  // The realised wrench is the plant's, and it is the commanded one with yaw scaled.
  const RotorWrench plant = RotorWrenchFromSpeeds(a.omega_cmd_radps, p);
  EXPECT_NEAR(a.thrust_newton, plant.thrust_newton, 1e-12 * T);
  EXPECT_LT((a.torque_B_Nm - plant.tau_B).norm(), 1e-14);
  EXPECT_NEAR(a.torque_B_Nm(2), r.yaw_fraction * tau(2), kWrenchTol);
  EXPECT_NEAR(a.torque_B_Nm(0), tau(0), kWrenchTol);
}

// Thrust and roll alone do not fit at 2 N: the per-rotor clamp (the allocation before the
// desaturation) gives up part of the roll torque; Allocate() raises the collective instead and
// delivers all of it, and reports the thrust share it took.
TEST(Allocate, KeepsRollAndPitchByMovingTheCollective) {
  const QuadrotorParams p = IrisTable31();
  const AllocationModel model = MakeAllocationModel(p);
  const double T = 2.0;
  const Vector3d tau(0.5, 0.0, 0.05);
  const RotorWrench clamped = RotorWrenchFromSpeeds(MixClamped(T, tau, model).omega_radps, p);
  ASSERT_LT(clamped.tau_B(0), 0.99 * tau(0));  // the clamp loses roll
  const Allocation a = Allocate(T, tau, model);
  ASSERT_TRUE(a.desaturated);
  const RotorWrench plant = RotorWrenchFromSpeeds(a.omega_cmd_radps, p);
  EXPECT_LT((a.torque_B_Nm - plant.tau_B).norm(), 1e-14);
  EXPECT_NEAR(a.thrust_newton, plant.thrust_newton, 1e-12);
  EXPECT_EQ(a.axis_fraction(kRoll), 1.0);
  EXPECT_EQ(a.axis_fraction(kPitch), 1.0);
  EXPECT_NEAR(a.torque_B_Nm(0), tau(0), kWrenchTol);
  EXPECT_GT(a.axis_fraction(kThrust), 1.0);  // the collective was raised
  EXPECT_NEAR(a.axis_fraction(kThrust), a.thrust_newton / T, 1e-9);
  EXPECT_LE(a.axis_fraction(kYaw), 1.0);
  EXPECT_NEAR(a.torque_B_Nm(2), a.axis_fraction(kYaw) * tau(2), kWrenchTol);
}

// The inspection's crash: the wound-up altitude law asks for 1400 N with a pitch torque. The
// per-rotor clamp pins all four rotors, and with IRIS's unequal front and rear arms four pinned
// rotors make a fixed pitch torque whatever was asked (here the reverse of the command);
// Allocate() delivers the commanded pitch in full and gives up the thrust it cannot make.
TEST(Allocate, GivesUpThrustNotPitchAtTheUpperLimit) {
  const QuadrotorParams p = IrisTable31();
  const AllocationModel model = MakeAllocationModel(p);
  const Vector3d tau(0.0, 0.2, 0.01);
  const RotorWrench clamped = RotorWrenchFromSpeeds(MixClamped(1400.0, tau, model).omega_radps, p);
  EXPECT_LT(clamped.tau_B(1), -0.05);  // all four pinned: nose down, the pitch torque reversed
  const Allocation a = Allocate(1400.0, tau, model);
  ASSERT_TRUE(a.desaturated);
  EXPECT_EQ(a.axis_fraction(kPitch), 1.0);
  EXPECT_NEAR(a.torque_B_Nm(1), tau(1), kWrenchTol);
  const double t_max = 4.0 * p.k_t_ns2 * p.omega_max_radps * p.omega_max_radps;
  EXPECT_LT(a.thrust_newton, t_max);
  EXPECT_GT(a.thrust_newton, 0.9 * t_max);
  EXPECT_NEAR(a.axis_fraction(kThrust), a.thrust_newton / 1400.0, 1e-12);
  EXPECT_TRUE(a.AnySaturated());
}

TEST(Allocate, NonFiniteCommandsDeliverNothingAndStayFinite) {
  const AllocationModel model = MakeAllocationModel(IrisTable31());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Allocation a = Allocate(nan, Vector3d(0.0, nan, 0.0), model);
  EXPECT_TRUE(a.desaturated);
  EXPECT_TRUE(a.AnySaturated());
  EXPECT_TRUE(a.omega_cmd_radps.allFinite());
  EXPECT_EQ(a.axis_fraction, Vector4d::Zero());
}

}  // namespace
}  // namespace arclmi::allocation
