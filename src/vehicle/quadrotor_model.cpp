#include "arclmi/vehicle/quadrotor_model.hpp"

#include <algorithm>
#include <cmath>

namespace arclmi::vehicle {
namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;
using Eigen::Vector4d;

/// (3.4): the drag with components in N (params.drag_frame = kInertial).
Vector3d InertialDragNed(const Vector3d& v_rel_N, const QuadrotorParams& p) {
  const Vector3d k(p.k_s_kg_per_m, p.k_s_kg_per_m, p.k_u_kg_per_m);
  return -(k.array() * v_rel_N.array() * v_rel_N.array().abs()).matrix();
}

// [m/s^2] (R (-T e3) + F_drag) / m of (3.4): everything but gravity, the specific force in N;
// z_B_N = R_NB e3 is the thrust axis.
Vector3d NonGravitationalAccelerationNed(const Vector3d& z_B_N, double thrust_newton,
                                         const Vector3d& f_drag_N, const QuadrotorParams& p) {
  return (z_B_N * (-thrust_newton) + f_drag_N) / p.mass_kg;
}

// The thrust axis z_B_N = R_NB e3 and the drag force in N at the unit attitude q_unit.
struct AxisAndDrag {
  Vector3d z_B_N;
  Vector3d f_drag_N;
};
AxisAndDrag ThrustAxisAndDragNed(const Eigen::Quaterniond& q_unit, const Vector3d& v_rel_N,
                                 const QuadrotorParams& p) {
  if (p.drag_frame == DragFrame::kBody) {
    const Matrix3d R_NB = q_unit.toRotationMatrix();
    return {R_NB.col(2), DragForceNed(v_rel_N, R_NB, p)};
  }
  // Drag in N needs no rotation: only R's third column is formed.
  return {q_unit.toRotationMatrix().col(2), InertialDragNed(v_rel_N, p)};
}

// Rotation (3.8): J w_dot = tau - w x J w, with the rotors' torques and the gyroscopic moment
// I_r Omega_r (w x e3) = I_r Omega_r [q, -p, 0] (errata 10).
Vector3d BodyAngularAcceleration(const Vector3d& w_B, const Vector4d& wrench, const Vector4d& omega,
                                 const Vector4d& omega_dot, const QuadrotorParams& p,
                                 const QuadrotorDerivedParams& derived) {
  const double omega_r = RelativeRotorSpeed(omega);
  Vector3d tau_B = wrench.tail<3>();
  tau_B += p.i_r_kgm2 * omega_r * Vector3d(w_B.y(), -w_B.x(), 0.0);
  if (p.rotor_reaction_torque) {
    // The rotors' momentum along z_B is -I_r Omega_r; its rate reacts on the body.
    tau_B.z() += p.i_r_kgm2 * RelativeRotorSpeed(omega_dot);
  }
  return derived.inverse_inertia_per_kgm2 * (tau_B - w_B.cross(derived.inertia_kgm2 * w_B));
}

// Attitude kinematics q_dot = 1/2 q (x) (0, w_B) for q = (w, x, y, z); norm-preserving in exact
// arithmetic.
Vector4d QuaternionRate(const Vector4d& q, const Vector3d& w_B) {
  const double qw = q(0), qx = q(1), qy = q(2), qz = q(3);
  const double wx = w_B.x();
  const double wy = w_B.y();
  const double wz = w_B.z();
  return Vector4d(0.5 * (-qx * wx - qy * wy - qz * wz), 0.5 * (qw * wx + qy * wz - qz * wy),
                  0.5 * (qw * wy + qz * wx - qx * wz), 0.5 * (qw * wz + qx * wy - qy * wx));
}

}  // namespace

Vector3d SpecificForceBody(const QuadrotorState& s, const Vector3d& v_wind_N,
                           const QuadrotorParams& p, const QuadrotorDerivedParams& derived) {
  const Matrix3d R_NB = s.q_NB.normalized().toRotationMatrix();
  const double thrust_newton = derived.mixing.row(0).dot(s.omega_radps.array().square().matrix());
  return R_NB.transpose() * NonGravitationalAccelerationNed(R_NB.col(2), thrust_newton,
                                                            DragForceNed(s.v_N - v_wind_N, R_NB, p),
                                                            p);
}

Vector3d QuadrotorState::VelocityBody() const {
  return q_NB.normalized().toRotationMatrix().transpose() * v_N;
}

QuadrotorStateVector PackState(const QuadrotorState& s) {
  QuadrotorStateVector x;
  x.segment<3>(state_index::kPosition) = s.p_N;
  x.segment<3>(state_index::kVelocity) = s.v_N;
  x(state_index::kQuaternion + 0) = s.q_NB.w();
  x(state_index::kQuaternion + 1) = s.q_NB.x();
  x(state_index::kQuaternion + 2) = s.q_NB.y();
  x(state_index::kQuaternion + 3) = s.q_NB.z();
  x.segment<3>(state_index::kBodyRate) = s.w_B;
  x.segment<4>(state_index::kRotorSpeed) = s.omega_radps;
  return x;
}

QuadrotorState UnpackState(const QuadrotorStateVector& x) {
  QuadrotorState s;
  s.p_N = x.segment<3>(state_index::kPosition);
  s.v_N = x.segment<3>(state_index::kVelocity);
  s.q_NB = Eigen::Quaterniond(x(state_index::kQuaternion + 0), x(state_index::kQuaternion + 1),
                              x(state_index::kQuaternion + 2), x(state_index::kQuaternion + 3));
  s.w_B = x.segment<3>(state_index::kBodyRate);
  s.omega_radps = x.segment<4>(state_index::kRotorSpeed);
  return s;
}

RotorWrench RotorWrenchFromSpeeds(const Vector4d& omega_radps, const QuadrotorParams& params) {
  const Vector4d w = MixingMatrix(params) * omega_radps.array().square().matrix();
  return {w(0), w.tail<3>()};
}

QuadrotorDerivedParams DeriveParams(const QuadrotorParams& params) {
  QuadrotorDerivedParams d;
  d.inertia_kgm2 = params.InertiaMatrix();
  d.inverse_inertia_per_kgm2 = params.InverseInertiaMatrix();
  d.mixing = MixingMatrix(params);
  d.inverse_mixing = InverseMixingMatrix(params);
  return d;
}

RotorCommand ClampRotorCommand(const Vector4d& omega_cmd_radps, const QuadrotorParams& params) {
  RotorCommand cmd;
  for (int i = 0; i < 4; ++i) {
    const double w = omega_cmd_radps(i);
    double out = w;
    bool sat = false;
    if (!std::isfinite(w) || w < params.omega_min_radps) {
      out = params.omega_min_radps;
      sat = true;
    } else if (w > params.omega_max_radps) {
      out = params.omega_max_radps;
      sat = true;
    }
    cmd.omega_radps(i) = out;
    cmd.saturated[static_cast<std::size_t>(i)] = sat;
  }
  return cmd;
}

double MeanHoverRotorSpeed(const QuadrotorParams& p) {
  return std::sqrt(p.mass_kg * p.g_mps2 / (4.0 * p.k_t_ns2));
}

Vector4d HoverRotorSpeeds(const QuadrotorParams& p) {
  Vector4d wrench(p.mass_kg * p.g_mps2, 0.0, 0.0, 0.0);
  return (InverseMixingMatrix(p) * wrench).cwiseMax(0.0).cwiseSqrt();
}

Vector3d DragForceNed(const Vector3d& v_rel_N, const Matrix3d& R_NB, const QuadrotorParams& p) {
  const Vector3d k(p.k_s_kg_per_m, p.k_s_kg_per_m, p.k_u_kg_per_m);
  if (p.drag_frame == DragFrame::kBody) {
    // (B.1): components of the air-relative velocity in B.
    const Vector3d v_rel_B = R_NB.transpose() * v_rel_N;
    const Vector3d f_B = -(k.array() * v_rel_B.array() * v_rel_B.array().abs()).matrix();
    return R_NB * f_B;
  }
  return InertialDragNed(v_rel_N, p);
}

QuadrotorStateVector QuadrotorDerivative(double t_s, const QuadrotorStateVector& x,
                                         const Vector4d& omega_cmd_radps, const Vector3d& v_wind_N,
                                         const QuadrotorParams& p) {
  return QuadrotorDerivative(t_s, x, omega_cmd_radps, v_wind_N, p, DeriveParams(p));
}

QuadrotorStateVector QuadrotorDerivative(double /*t_s*/, const QuadrotorStateVector& x,
                                         const Vector4d& omega_cmd_radps, const Vector3d& v_wind_N,
                                         const QuadrotorParams& p,
                                         const QuadrotorDerivedParams& derived) {
  // Motors (3.23) are driven by the clamped command (errata 14).
  return QuadrotorDerivativeClampedCommand(x, ClampRotorCommand(omega_cmd_radps, p).omega_radps,
                                           v_wind_N, p, derived);
}

QuadrotorStateVector QuadrotorDerivativeClampedCommand(const QuadrotorStateVector& x,
                                                       const Vector4d& omega_cmd,
                                                       const Vector3d& v_wind_N,
                                                       const QuadrotorParams& p,
                                                       const QuadrotorDerivedParams& derived) {
  namespace si = state_index;
  const Vector3d v_N = x.segment<3>(si::kVelocity);
  const double qw = x(si::kQuaternion + 0);
  const double qx = x(si::kQuaternion + 1);
  const double qy = x(si::kQuaternion + 2);
  const double qz = x(si::kQuaternion + 3);
  const Vector3d w_B = x.segment<3>(si::kBodyRate);
  const Vector4d omega = x.segment<4>(si::kRotorSpeed);

  // The attitude from the normalised quaternion: the physics ignores norm drift.
  const AxisAndDrag attitude =
      ThrustAxisAndDragNed(Eigen::Quaterniond(qw, qx, qy, qz).normalized(), v_N - v_wind_N, p);

  // Motors (3.23) driven by the clamped command (errata 14).
  const Vector4d omega_dot = p.k_m_per_s * (omega_cmd - omega);

  // Rotor thrust and torques (3.16)-(3.18).
  const Vector4d wrench = derived.mixing * omega.array().square().matrix();
  const double thrust_newton = wrench(0);

  // Translation (3.4): m a = m g e3 + R (-T e3) + F_drag.
  const Vector3d a_N =
      Vector3d(0.0, 0.0, p.g_mps2) +
      NonGravitationalAccelerationNed(attitude.z_B_N, thrust_newton, attitude.f_drag_N, p);

  QuadrotorStateVector dx;
  dx.segment<3>(si::kPosition) = v_N;
  dx.segment<3>(si::kVelocity) = a_N;
  dx.segment<4>(si::kQuaternion) = QuaternionRate(x.segment<4>(si::kQuaternion), w_B);
  dx.segment<3>(si::kBodyRate) = BodyAngularAcceleration(w_B, wrench, omega, omega_dot, p, derived);
  dx.segment<4>(si::kRotorSpeed) = omega_dot;
  return dx;
}

Vector3d TotalAngularMomentumNed(const QuadrotorState& s, const QuadrotorParams& p) {
  const Matrix3d R_NB = s.q_NB.normalized().toRotationMatrix();
  const Vector3d h_B = p.InertiaMatrix() * s.w_B -
                       p.i_r_kgm2 * RelativeRotorSpeed(s.omega_radps) * Vector3d::UnitZ();
  return R_NB * h_B;
}

double BodyRotationalEnergy(const QuadrotorState& s, const QuadrotorParams& p) {
  return 0.5 * s.w_B.dot(p.InertiaMatrix() * s.w_B);
}

Matrix3d RotationNedFromBody(const EulerAngles& e) {
  const double cf = std::cos(e.phi_rad), sf = std::sin(e.phi_rad);
  const double ct = std::cos(e.theta_rad), st = std::sin(e.theta_rad);
  const double cp = std::cos(e.psi_rad), sp = std::sin(e.psi_rad);
  Matrix3d R;
  // (3.2).
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
      sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
      -st, ct * sf, ct * cf;
  return R;
}

Eigen::Quaterniond QuaternionFromEuler(const EulerAngles& e) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(e.psi_rad, Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(e.theta_rad, Vector3d::UnitY()) *
                            Eigen::AngleAxisd(e.phi_rad, Vector3d::UnitX()));
}

EulerAngles EulerFromQuaternion(const Eigen::Quaterniond& q_NB) {
  const Matrix3d R = q_NB.normalized().toRotationMatrix();
  EulerAngles e;
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  e.theta_rad = std::asin(s);
  constexpr double kGimbalLockTol = 1e-12;  // |cos theta| below ~1.4e-6: phi and psi coupled
  if (1.0 - std::abs(s) > kGimbalLockTol) {
    e.phi_rad = std::atan2(R(2, 1), R(2, 2));
    e.psi_rad = std::atan2(R(1, 0), R(0, 0));
  } else {
    e.phi_rad = 0.0;
    e.psi_rad = std::atan2(-R(0, 1), R(1, 1));
  }
  return e;
}

Vector3d EulerRatesFromBodyRates(const EulerAngles& e, const Vector3d& w_B) {
  const double cf = std::cos(e.phi_rad), sf = std::sin(e.phi_rad);
  const double ct = std::cos(e.theta_rad), tt = std::tan(e.theta_rad);
  const double p = w_B.x(), q = w_B.y(), r = w_B.z();
  return {p + (q * sf + r * cf) * tt, q * cf - r * sf, (q * sf + r * cf) / ct};
}

Vector3d BodyRatesFromEulerRates(const EulerAngles& e, const Vector3d& d) {
  const double cf = std::cos(e.phi_rad), sf = std::sin(e.phi_rad);
  const double ct = std::cos(e.theta_rad), st = std::sin(e.theta_rad);
  return {d.x() - st * d.z(), cf * d.y() + ct * sf * d.z(), -sf * d.y() + ct * cf * d.z()};
}

QuadrotorState HoverState(const Vector3d& p_N, double psi_rad, const QuadrotorParams& params) {
  QuadrotorState s;
  s.p_N = p_N;
  s.q_NB = QuaternionFromEuler({0.0, 0.0, psi_rad});
  s.omega_radps = HoverRotorSpeeds(params);
  return s;
}

}  // namespace arclmi::vehicle
