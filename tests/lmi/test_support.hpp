#pragma once
// Shared fixtures of the lmi tests.
#include <Eigen/Core>

#include "arclmi/lmi/synthesis.hpp"

namespace arclmi::lmi::test {

/// The single-link manipulator of thesis Section 2.3: x = [z1, z2], psi1 in [-1, 1] enters
/// the (2, 1) entry of A.
inline PolytopicSystem Manipulator() {
  PolytopicSystem s;
  s.A0 = (Eigen::MatrixXd(2, 2) << 0, 1, 0, 0).finished();
  s.B0 = (Eigen::MatrixXd(2, 1) << 0, 1).finished();
  UncertainDirection d;
  d.dA = (Eigen::MatrixXd(2, 2) << 0, 0, 1, 0).finished();
  d.dB = Eigen::MatrixXd::Zero(2, 1);
  d.min = -1.0;
  d.max = 1.0;
  s.uncertain.push_back(d);
  return s;
}

}  // namespace arclmi::lmi::test
