// Design of the channel feedback from a polytope (Lemma 2.1.1 through lmi::SynthesizeStateFeedback).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "arclmi/control/channel_design.hpp"

namespace arclmi::control {
namespace {

lmi::PolytopicSystem ManipulatorPolytope() {
  lmi::PolytopicSystem sys;
  sys.A0 = (Eigen::Matrix2d() << 0, 1, 0, 0).finished();
  sys.B0 = Eigen::Vector2d(0, 1);
  lmi::UncertainDirection d;
  d.dA = (Eigen::Matrix2d() << 0, 0, 1, 0).finished();
  d.dB = Eigen::Vector2d::Zero();
  d.min = -1.0;
  d.max = 1.0;
  sys.uncertain.push_back(d);
  return sys;
}

ArcChannelConfig Base() {
  ArcChannelConfig c;
  c.epsilon = 0.01;
  c.theta_min = Eigen::Vector2d(4.5, 0.9);
  c.theta_max = Eigen::Vector2d(5.5, 1.1);
  c.gamma = Eigen::Vector2d(500, 100);
  return c;
}

TEST(DesignArcChannel, ManipulatorMatchesTheThesisAndCertifiesTheDecay) {
  lmi::SynthesisOptions o;
  o.alpha = 10.0;
  const ArcChannelDesign d = DesignArcChannel(ManipulatorPolytope(), o, Base());
  ASSERT_TRUE(d.ok()) << d.reason;
  // thesis-errata.md section 1 (independent SDP): compare to ~1e-4 relative.
  constexpr double kSdpRel = 1e-3;
  EXPECT_NEAR(d.config.K(0), -152.950, 152.950 * kSdpRel);
  EXPECT_NEAR(d.config.K(1), -20.167, 20.167 * kSdpRel);
  EXPECT_NEAR(d.config.lambda_min_P, 0.002199, 0.002199 * kSdpRel);
  EXPECT_EQ(d.config.alpha, 10.0);
  EXPECT_EQ(d.config.epsilon, 0.01);  // the rest of the base is kept
  EXPECT_EQ(d.config.gamma, Base().gamma);
  EXPECT_NO_THROW(d.config.Validate());
  // The property the channel relies on, checked here by eigenvalues at both vertices:
  // P (A_j + B K) + (.)^T + 2 alpha P <= 0 (to SDP accuracy, scaled by ||P||).
  for (double psi : {-1.0, 1.0}) {
    Eigen::Matrix2d A;
    A << 0, 1, psi, 0;
    const Eigen::Matrix2d Acl = A + Eigen::Vector2d(0, 1) * d.config.K;
    const Eigen::Matrix2d M = d.config.P * Acl + Acl.transpose() * d.config.P + 20.0 * d.config.P;
    EXPECT_LE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(M).eigenvalues()(1), 1e-6);
  }
}

TEST(DesignArcChannel, RejectsSystemsTheChannelCannotUse) {
  lmi::SynthesisOptions o;
  o.alpha = 1.0;
  lmi::PolytopicSystem sys = ManipulatorPolytope();
  sys.B0 = Eigen::Vector2d(0, 2);
  EXPECT_THROW((void)DesignArcChannel(sys, o, Base()), std::invalid_argument);
  sys = ManipulatorPolytope();
  sys.uncertain[0].dB = Eigen::Vector2d(0, 0.1);
  EXPECT_THROW((void)DesignArcChannel(sys, o, Base()), std::invalid_argument);
  sys = ManipulatorPolytope();
  sys.A0 = Eigen::Matrix3d::Zero();
  EXPECT_THROW((void)DesignArcChannel(sys, o, Base()), std::invalid_argument);
}

TEST(WithFeedback, ComputesLambdaMinAndSymmetrises) {
  Eigen::Matrix2d P;
  P << 2.0, 1.0, 1.0 + 1e-12, 2.0;  // eigenvalues 1 and 3 (up to the asymmetry)
  const ArcChannelConfig c = WithFeedback(Base(), Eigen::RowVector2d(-1, -2), P, 3.0);
  EXPECT_NEAR(c.lambda_min_P, 1.0, 1e-11);
  EXPECT_EQ(c.P(0, 1), c.P(1, 0));
  EXPECT_EQ(c.alpha, 3.0);
  EXPECT_EQ(c.K, Eigen::RowVector2d(-1, -2));
  EXPECT_THROW((void)WithFeedback(Base(), c.K, -P, 3.0), std::invalid_argument);
  EXPECT_THROW((void)WithFeedback(Base(), c.K, P, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace arclmi::control
