// Lemma 2.1.1 on the thesis's manipulator (Section 2.3) against the independently solved
// reference values of thesis-errata.md item 1 and the figures of item 5.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "arclmi/lmi/synthesis.hpp"
#include "test_support.hpp"

namespace arclmi::lmi {
namespace {

// An SDP solution is unique in its optimum value only; K and P come from a degenerate-looking
// optimum face, so they are compared loosely and beta tightly (thesis-errata.md item 1).
constexpr double kGainRelTol = 1e-3;
constexpr double kBetaRelTol = 1e-5;
// The errata print lambda_min(P) and 1/sqrt(lambda_min alpha) to 3-4 digits.
constexpr double kPrintedDigitsTol = 5e-3;

double RelErr(double got, double want) { return std::abs(got - want) / std::abs(want); }

SynthesisResult SolveManipulator(double alpha) {
  SynthesisOptions o;
  o.alpha = alpha;
  return SynthesizeStateFeedback(test::Manipulator(), o);
}

TEST(Manipulator, ReproducesTheReferenceDesignAtAlpha10) {
  const SynthesisResult r = SolveManipulator(10.0);
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.reason;
  ASSERT_EQ(r.K.rows(), 1);
  ASSERT_EQ(r.K.cols(), 2);
  EXPECT_LT(RelErr(r.K(0, 0), -152.95), kGainRelTol) << r.K;
  EXPECT_LT(RelErr(r.K(0, 1), -20.167), kGainRelTol) << r.K;
  EXPECT_LT(RelErr(r.P(0, 0), 0.99565), kGainRelTol) << r.P;
  EXPECT_LT(RelErr(r.P(0, 1), 0.065738), kGainRelTol) << r.P;
  EXPECT_LT(RelErr(r.P(1, 0), 0.065738), kGainRelTol) << r.P;
  EXPECT_LT(RelErr(r.P(1, 1), 0.0065492), kGainRelTol) << r.P;
  EXPECT_LT(RelErr(r.beta, 69393.24), kBetaRelTol) << r.beta;
  EXPECT_LT(RelErr(r.lambda_min_P, 0.002199), kPrintedDigitsTol) << r.lambda_min_P;
  EXPECT_DOUBLE_EQ(r.alpha, 10.0);
  EXPECT_TRUE(r.verification.passed) << r.verification.failure;
  EXPECT_GE(r.solve_time_s, 0.0);
}

TEST(Manipulator, ResultIsConsistent) {
  const SynthesisResult r = SolveManipulator(10.0);
  ASSERT_TRUE(r.ok()) << r.reason;
  constexpr double kAlgebraTol = 1e-9;  // double-precision linear algebra on O(1e4) entries
  // K = L S^-1 and P = S^-1, checked by their defining equations.
  EXPECT_LT((r.K * r.S - r.L).norm() / r.L.norm(), kAlgebraTol);
  EXPECT_LT((r.P * r.S - Eigen::MatrixXd::Identity(2, 2)).norm(), kAlgebraTol);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r.P);
  EXPECT_NEAR(r.lambda_min_P, es.eigenvalues().minCoeff(), kAlgebraTol);
}

// Errata item 2: beta bounds K S K^T (and is tight at the optimum), it is not ||K||^2.
TEST(Manipulator, BetaIsLambdaMaxOfKSKtNotTheSquaredGainNorm) {
  const SynthesisResult r = SolveManipulator(10.0);
  ASSERT_TRUE(r.ok()) << r.reason;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r.K * r.S * r.K.transpose());
  constexpr double kSdpRelTol = 1e-6;  // the Schur block is active at the optimum
  EXPECT_LT(RelErr(es.eigenvalues().maxCoeff(), r.beta), kSdpRelTol);
  const double k_norm_sq = r.K.squaredNorm();
  EXPECT_LT(RelErr(k_norm_sq, 23800.0), 1e-3) << k_norm_sq;
  EXPECT_GT(r.beta, 2.0 * k_norm_sq);
}

// Errata item 5: 1/sqrt(lambda_min(P) alpha) grows with alpha.
TEST(Manipulator, RadiusFactorGrowsWithAlphaAsTheErrataPrint) {
  const struct {
    double alpha;
    double factor;
  } cases[] = {{1.0, 2.98}, {10.0, 6.74}, {40.0, 13.4}};
  for (const auto& c : cases) {
    const SynthesisResult r = SolveManipulator(c.alpha);
    ASSERT_TRUE(r.ok()) << "alpha " << c.alpha << ": " << r.reason;
    const double factor = 1.0 / std::sqrt(r.lambda_min_P * c.alpha);
    EXPECT_LT(RelErr(factor, c.factor), kPrintedDigitsTol) << "alpha " << c.alpha << ": " << factor;
  }
}

}  // namespace
}  // namespace arclmi::lmi
