// The covariance prediction from F's blocks against the dense F P F^T.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "arclmi/estimation/covariance_prediction.hpp"

namespace arclmi::estimation {
namespace {

namespace ei = error_index;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// A random symmetric positive definite P with the filter's spread of scales (1e-4 to 1 in
// standard deviation) and correlations everywhere.
ErrorCovariance RandomCovariance(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), log_sigma(-4.0, 0.0);
  ErrorCovariance L = ErrorCovariance::Zero();
  for (int j = 0; j < kErrorStateSize; ++j) {
    for (int i = j; i < kErrorStateSize; ++i) L(i, j) = u(rng);
    L(j, j) = 1.0 + std::abs(L(j, j));
  }
  ErrorCovariance P = L * L.transpose();
  ErrorVector s;
  for (int i = 0; i < kErrorStateSize; ++i) s(i) = std::pow(10.0, log_sigma(rng));
  P = s.asDiagonal() * P * s.asDiagonal();
  return 0.5 * (P + P.transpose());  // exactly symmetric
}

// A random transition: a frame of 1-50 ms at any attitude, accelerations up to 3 g.
ErrorTransition RandomTransition(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), period(1e-3, 0.05);
  ErrorTransition f;
  f.dt_s = period(rng);
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  const Eigen::Vector3d dv_N = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 30.0 * f.dt_s;
  f.A = -Skew(dv_N);
  f.B = -q.toRotationMatrix() * f.dt_s;
  f.phi = std::exp(-f.dt_s / (1.0 + 300.0 * std::abs(u(rng))));
  return f;
}

TEST(CovariancePrediction, StructuredProductIsTheDenseOne) {
  std::mt19937_64 rng(20261217);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const ErrorCovariance P0 = RandomCovariance(rng);
    const ErrorTransition f = RandomTransition(rng);
    const ErrorCovariance F = DenseTransition(f);
    const ErrorCovariance dense = F * P0 * F.transpose();
    ErrorCovariance P = P0;
    PropagateErrorCovariance(f, &P);
    ASSERT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0) << "trial " << trial;
    // Each entry relative to its row's and column's standard deviations (a correlation's scale).
    for (int j = 0; j < kErrorStateSize; ++j) {
      for (int i = 0; i < kErrorStateSize; ++i) {
        const double scale = std::sqrt(dense(i, i) * dense(j, j));
        worst = std::max(worst, std::abs(P(i, j) - dense(i, j)) / scale);
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
  ::testing::Test::RecordProperty("worst_relative_difference", std::to_string(worst));
}

}  // namespace
}  // namespace arclmi::estimation
