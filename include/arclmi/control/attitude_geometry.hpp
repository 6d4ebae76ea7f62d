#pragma once
/// @file
/// Rotation helpers shared by the flight controllers: the hat and vee maps of so(3), the
/// quaternion attitude error of PX4's attitude controller and of INDI's attitude loop, and the
/// rotation of a unit thrust axis. Frames: N = local NED, B = FRD; q_NB rotates B into N.
/// Pure functions, never throw.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace arclmi::control {

/// hat(w) v = w x v.
[[nodiscard]] Eigen::Matrix3d Hat(const Eigen::Vector3d& w);
/// The inverse of Hat on skew-symmetric matrices: vee(S) = (S32, S13, S21) (the entries are read
/// as they are; pass a skew-symmetric matrix).
[[nodiscard]] Eigen::Vector3d Vee(const Eigen::Matrix3d& s);

/// [rad] the attitude error of a quaternion P controller: 2 sgn(q_e,w) vec(q_e) with
/// q_e = q^-1 q_d (the rotation from the attitude q to the desired q_d, in B). Its norm is
/// 2 sin(angle/2) <= 2, the shortest way round (antipodal quaternions give the same error); for
/// small angles it is the rotation vector. PX4's AttitudeControl::update() and the INDI attitude
/// loop use it.
[[nodiscard]] Eigen::Vector3d QuaternionAttitudeError(const Eigen::Quaterniond& q_NB,
                                                      const Eigen::Quaterniond& q_d_NB);

/// Rotates the unit vector axis towards the unit vector reference until the angle between them
/// is at most max_angle_rad (PX4's ControlMath::limitTilt; the tilt envelope of PX4's position
/// controller and of the SE(3) law). Returns whether it was limited. An axis exactly opposite
/// the reference is turned towards x.
bool LimitTilt(Eigen::Vector3d* axis, const Eigen::Vector3d& reference, double max_angle_rad);

/// [rad] the ZYX Euler angles (phi, theta, psi) of R_NB: theta = -asin R31, phi = atan2(R32, R33),
/// psi = atan2(R21, R11).
[[nodiscard]] Eigen::Vector3d ZyxEulerFromRotation(const Eigen::Matrix3d& R_NB);
/// q_NB = q_z(psi) q_y(theta) q_x(phi) of ZYX Euler angles (phi, theta, psi) [rad].
[[nodiscard]] Eigen::Quaterniond QuaternionFromZyxEuler(double phi_rad, double theta_rad,
                                                        double psi_rad);

/// [-] Lee's attitude error function Psi(R, R_d) = tr(I - R_d^T R) / 2 in [0, 2].
[[nodiscard]] double AttitudeErrorFunction(const Eigen::Matrix3d& R_NB,
                                           const Eigen::Matrix3d& R_d_NB);

}  // namespace arclmi::control
