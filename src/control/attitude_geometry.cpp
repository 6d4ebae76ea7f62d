// Rotation helpers of the flight controllers.

#include "arclmi/control/attitude_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace arclmi::control {

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return s;
}

Eigen::Vector3d Vee(const Eigen::Matrix3d& s) { return {s(2, 1), s(0, 2), s(1, 0)}; }

Eigen::Vector3d QuaternionAttitudeError(const Eigen::Quaterniond& q_NB,
                                        const Eigen::Quaterniond& q_d_NB) {
  const Eigen::Quaterniond q_e = q_NB.conjugate() * q_d_NB;
  const double sign = q_e.w() >= 0.0 ? 2.0 : -2.0;  // the canonical (w >= 0) representative
  return sign * q_e.vec();
}

bool LimitTilt(Eigen::Vector3d* axis, const Eigen::Vector3d& reference, double max_angle_rad) {
  const double dot = std::clamp(axis->dot(reference), -1.0, 1.0);
  if (std::acos(dot) <= max_angle_rad) return false;
  Eigen::Vector3d rejection = *axis - dot * reference;
  if (rejection.squaredNorm() < 1e-14) rejection = Eigen::Vector3d::UnitX();  // (anti)parallel
  *axis = std::cos(max_angle_rad) * reference + std::sin(max_angle_rad) * rejection.normalized();
  return true;
}

Eigen::Vector3d ZyxEulerFromRotation(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), -std::asin(std::clamp(R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Quaterniond QuaternionFromZyxEuler(double phi, double theta, double psi) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()));
}

double AttitudeErrorFunction(const Eigen::Matrix3d& R_NB, const Eigen::Matrix3d& R_d_NB) {
  return 0.5 * (3.0 - (R_d_NB.transpose() * R_NB).trace());
}

}  // namespace arclmi::control
