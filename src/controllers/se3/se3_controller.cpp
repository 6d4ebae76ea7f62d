// Lee, Leok and McClamroch's geometric tracking controller on SE(3), with the optional position
// integral of Goodarzi, Lee and Lee. docs/baselines.md.

#include "arclmi/controllers/se3/se3_controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "arclmi/control/attitude_geometry.hpp"

namespace arclmi::controllers::se3 {

namespace {

void CheckAxes(const std::string& name, const Eigen::Vector3d& v, double lo, double hi,
               bool open_low, const char* unit) {
  for (int i = 0; i < 3; ++i) {
    const double x = v(i);
    if (!(std::isfinite(x) && (open_low ? x > lo : x >= lo) && x <= hi)) {
      std::ostringstream s;
      s << "se3." << name << "[" << i << "] = " << x << ": allowed " << (open_low ? "> " : ">= ")
        << lo << " and <= " << hi << " [" << unit << "]";
      throw std::invalid_argument(s.str());
    }
  }
}

/// d/dt (x / |x|) for x with derivative x_dot.
Eigen::Vector3d UnitDerivative(const Eigen::Vector3d& x, const Eigen::Vector3d& x_dot) {
  const double n = x.norm();
  return x_dot / n - x * (x.dot(x_dot) / (n * n * n));
}

/// The desired attitude R_d = [b1 b2 b3] from the thrust axis b3 = -A / |A| (tilt-limited) and
/// the heading b1c = (cos psi_d, sin psi_d, 0), and W_d = vee(R_d^T R_d_dot) from A's
/// derivative (zero while the tilt limit holds b3).
void SetDesiredAttitude(const Eigen::Vector3d& A, const Eigen::Vector3d& A_dot,
                        const guidance::Reference& ref, double max_tilt_rad, Se3Output* out) {
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d b3 = -A.normalized();
  out->tilt_limited = control::LimitTilt(&b3, e3, max_tilt_rad);
  const Eigen::Vector3d b3_dot =
      out->tilt_limited ? Eigen::Vector3d::Zero() : Eigen::Vector3d(-UnitDerivative(A, A_dot));
  const double cp = std::cos(ref.psi_d_rad), sp = std::sin(ref.psi_d_rad);
  const Eigen::Vector3d b1c(cp, sp, 0.0);
  const Eigen::Vector3d b1c_dot = ref.psi_dot_d_radps * Eigen::Vector3d(-sp, cp, 0.0);
  const Eigen::Vector3d C = b3.cross(b1c);
  const Eigen::Vector3d C_dot = b3_dot.cross(b1c) + b3.cross(b1c_dot);
  const Eigen::Vector3d b2 = C.normalized();
  const Eigen::Vector3d b2_dot = UnitDerivative(C, C_dot);
  const Eigen::Vector3d b1 = b2.cross(b3);
  const Eigen::Vector3d b1_dot = b2_dot.cross(b3) + b2.cross(b3_dot);
  Eigen::Matrix3d R_d, R_d_dot;
  R_d << b1, b2, b3;
  R_d_dot << b1_dot, b2_dot, b3_dot;
  const Eigen::Matrix3d S = R_d.transpose() * R_d_dot;  // skew-symmetric up to rounding
  out->R_d_NB = R_d;
  out->W_d_B_radps = control::Vee(0.5 * (S - S.transpose()));
}

}  // namespace

void Se3Config::Validate() const {
  CheckAxes("k_x_per_s2", k_x_per_s2, 0.0, 1e4, true, "1/s^2");
  CheckAxes("k_v_per_s", k_v_per_s, 0.0, 1e4, true, "1/s");
  CheckAxes("k_r_per_s2", k_r_per_s2, 0.0, 1e6, true, "1/s^2");
  CheckAxes("k_w_per_s", k_w_per_s, 0.0, 1e4, true, "1/s");
  CheckAxes("max_tilt_rad", Eigen::Vector3d::Constant(max_tilt_rad), 0.0, 3.14159265358979323846,
            true, "rad");
  if (integral) {
    CheckAxes("k_i_per_s3", k_i_per_s3, 0.0, 1e4, false, "1/s^3");
    CheckAxes("integral_limit_mps2", Eigen::Vector3d::Constant(integral_limit_mps2), 0.0, 1e3,
              false, "m/s^2");
  }
}

Se3Config DefaultSe3Config() { return Se3Config{}; }

Se3Config DefaultSe3IntegralConfig() {
  Se3Config c;
  c.integral = true;
  for (int i = 0; i < 3; ++i) {
    const double wn = std::sqrt(c.k_x_per_s2(i));
    const double lambda = wn / 3.0;
    const double kx = c.k_x_per_s2(i), kv = c.k_v_per_s(i);
    c.k_v_per_s(i) = kv + lambda;
    c.k_x_per_s2(i) = kx + kv * lambda;
    c.k_i_per_s3(i) = lambda * kx;
  }
  return c;
}

Se3Controller::Se3Controller(const Se3Config& config, const vehicle::QuadrotorParams& model)
    : config_(config) {
  config.Validate();
  model.Validate();
  m_ = model.mass_kg;
  g_ = model.g_mps2;
  J_ = model.InertiaMatrix();
  k_r_ = J_.diagonal().cwiseProduct(config.k_r_per_s2);
  k_w_ = J_.diagonal().cwiseProduct(config.k_w_per_s);
}

// Position integral (Goodarzi et al.): integrate e_x while k_i e_i stays within its bound.
// Returns d e_i / dt as integrated this step.
Eigen::Vector3d Se3Controller::IntegratePositionError(const Eigen::Vector3d& e_x, double dt,
                                                      Se3Output* out) {
  Eigen::Vector3d e_x_rate = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double candidate = e_i_(i) + e_x(i) * dt;
    const double limit = config_.integral_limit_mps2 / config_.k_i_per_s3(i);
    if (std::abs(candidate) <= limit) {
      e_i_(i) = candidate;
      e_x_rate(i) = e_x(i);
    } else {
      e_i_(i) = std::copysign(limit, candidate);
      out->integral_limited = true;
    }
  }
  out->integral_N_mps2 = config_.k_i_per_s3.cwiseProduct(e_i_);
  return e_x_rate;
}

// Attitude law on SO(3): M = -k_R e_R - k_W e_W + W x J W - J (hat(W) R^T R_d W_d).
void Se3Controller::AttitudeMoment(const Eigen::Matrix3d& R, const Eigen::Vector3d& W,
                                   Se3Output* out) const {
  const Eigen::Matrix3d& R_d = out->R_d_NB;
  const Eigen::Matrix3d Rt_Rd = R.transpose() * R_d;
  const Eigen::Vector3d e_R = 0.5 * control::Vee(R_d.transpose() * R - Rt_Rd);
  const Eigen::Vector3d W_d_body = Rt_Rd * out->W_d_B_radps;
  const Eigen::Vector3d e_W = W - W_d_body;
  out->moment_B_Nm = -k_r_.cwiseProduct(e_R) - k_w_.cwiseProduct(e_W) + W.cross(J_ * W) -
                     J_ * (control::Hat(W) * W_d_body);
  out->e_R = e_R;
  out->e_W_B_radps = e_W;
  out->psi_error = control::AttitudeErrorFunction(R, R_d);
}

Se3Output Se3Controller::Update(const control::VehicleState& s, const guidance::Reference& ref,
                                double dt) {
  Se3Output out;
  const Eigen::Matrix3d R = s.q_NB.toRotationMatrix();
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d e_x = s.p_N_m - ref.p_d_N_m;
  const Eigen::Vector3d e_v = s.v_N_mps - ref.v_d_N_mps;
  out.e_x_N_m = e_x;
  out.e_v_N_mps = e_v;
  const Eigen::Vector3d e_x_rate = config_.integral ? IntegratePositionError(e_x, dt, &out)
                                                    : Eigen::Vector3d(Eigen::Vector3d::Zero());

  // --- Translational law: A and its derivative (measured acceleration, zero reference jerk).
  const Eigen::Vector3d A =
      m_ * (-config_.k_x_per_s2.cwiseProduct(e_x) - config_.k_v_per_s.cwiseProduct(e_v) -
            out.integral_N_mps2 - g_ * e3 + ref.a_d_N_mps2);
  const Eigen::Vector3d e_v_dot = control::AccelerationNed(s, g_) - ref.a_d_N_mps2;
  const Eigen::Vector3d A_dot =
      m_ * (-config_.k_x_per_s2.cwiseProduct(e_v) - config_.k_v_per_s.cwiseProduct(e_v_dot) -
            config_.k_i_per_s3.cwiseProduct(e_x_rate));
  out.thrust_newton = -A.dot(R * e3);

  SetDesiredAttitude(A, A_dot, ref, config_.max_tilt_rad, &out);
  AttitudeMoment(R, s.w_B_radps, &out);
  return out;
}

}  // namespace arclmi::controllers::se3
