// Cascaded INDI (Smeur, Chu, de Croon 2016; Smeur, de Croon, Chu 2018). docs/baselines.md.

#include "arclmi/controllers/indi/indi_controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "arclmi/control/attitude_geometry.hpp"
#include "arclmi/vehicle/rotor_geometry.hpp"

namespace arclmi::controllers::indi {

namespace {

constexpr double kMinSpecificThrustFraction = 0.1;  // [-] of g: G stays invertible in free fall

void Check(const std::string& name, double x, double lo, double hi, const char* unit) {
  if (!(std::isfinite(x) && x > lo && x <= hi)) {
    std::ostringstream s;
    s << "indi." << name << " = " << x << ": allowed > " << lo << " and <= " << hi << " [" << unit
      << "]";
    throw std::invalid_argument(s.str());
  }
}

void CheckAxes(const std::string& name, const Eigen::Vector3d& v, double hi, const char* unit) {
  for (int i = 0; i < 3; ++i) Check(name + "[" + std::to_string(i) + "]", v(i), 0.0, hi, unit);
}

}  // namespace

void IndiConfig::Validate() const {
  CheckAxes("k_rate_per_s", k_rate_per_s, 1e4, "1/s");
  CheckAxes("k_attitude_per_s", k_attitude_per_s, 1e4, "1/s");
  CheckAxes("k_position_per_s2", k_position_per_s2, 1e4, "1/s^2");
  CheckAxes("k_velocity_per_s", k_velocity_per_s, 1e4, "1/s");
  Check("filter_cutoff_hz", filter_cutoff_hz, 0.0, 1e4, "Hz");
  Check("max_tilt_rad", max_tilt_rad, 0.0, 1.5, "rad");
  CheckAxes("accel_increment_limit_mps2", accel_increment_limit_mps2, 1e3, "m/s^2");
  Check("max_rate_radps", max_rate_radps, 0.0, 1e3, "rad/s");
}

Eigen::Matrix3d OuterEffectiveness(double phi, double theta, double psi, double specific_thrust,
                                   double mass_kg) {
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  // r = R e3 = (c psi s theta c phi + s psi s phi, s psi s theta c phi - c psi s phi, c theta c
  // phi)
  const Eigen::Vector3d r(cp * st * cf + sp * sf, sp * st * cf - cp * sf, ct * cf);
  const Eigen::Vector3d dr_dphi(-cp * st * sf + sp * cf, -sp * st * sf - cp * cf, -ct * sf);
  const Eigen::Vector3d dr_dtheta(cp * ct * cf, sp * ct * cf, -st * cf);
  Eigen::Matrix3d G;
  G << -specific_thrust * dr_dphi, -specific_thrust * dr_dtheta, -r / mass_kg;
  return G;
}

IndiController::IndiController(const IndiConfig& config, const vehicle::QuadrotorParams& model)
    : config_(config) {
  config.Validate();
  model.Validate();
  m_ = model.mass_kg;
  g_ = model.g_mps2;
  J_ = model.InertiaMatrix();
  mixing_ = vehicle::MixingMatrix(model);
  thrust_max_newton_ = 4.0 * model.k_t_ns2 * model.omega_max_radps * model.omega_max_radps;
  rate_filter_ = control::SecondOrderLowPass<3>::ButterworthHz(config.filter_cutoff_hz);
  wrench_filter_ = control::SecondOrderLowPass<4>::ButterworthHz(config.filter_cutoff_hz);
  accel_filter_ = control::SecondOrderLowPass<3>::ButterworthHz(config.filter_cutoff_hz);
  attitude_filter_ = control::SecondOrderLowPass<2>::ButterworthHz(config.filter_cutoff_hz);
}

// The matched filter H(s) on every incremental signal.
IndiController::FilteredSignals IndiController::FilterSignals(const control::VehicleState& s,
                                                              double phi, double theta, double dt) {
  FilteredSignals f;
  rate_filter_.Update(s.w_B_radps, dt);
  f.w_dot_B_radps2 = rate_filter_.derivative();
  const Eigen::Vector4d wrench_meas = mixing_ * s.omega_radps.array().square().matrix();
  f.wrench = wrench_filter_.Update(wrench_meas, dt);
  f.accel_N_mps2 = accel_filter_.Update(control::AccelerationNed(s, g_), dt);
  f.roll_pitch_rad = attitude_filter_.Update(Eigen::Vector2d(phi, theta), dt);
  return f;
}

// Outer loop: linear acceleration reference, increment through G^-1 -> the attitude command
// (phi_c, theta_c, psi_d) and the thrust.
void IndiController::OuterLoop(const control::VehicleState& s, const guidance::Reference& ref,
                               const FilteredSignals& f, double psi, IndiOutput* out) const {
  const Eigen::Vector3d nu_a = ref.a_d_N_mps2 +
                               config_.k_velocity_per_s.cwiseProduct(ref.v_d_N_mps - s.v_N_mps) +
                               config_.k_position_per_s2.cwiseProduct(ref.p_d_N_m - s.p_N_m);
  out->accel_ref_N_mps2 = nu_a;
  // The papers' T / m: the filtered thrust of the measured rotor speeds over the nominal mass
  // (not the accelerometer's specific force along z_B, which carries the vertical drag: in a
  // 7 m/s downdraught it reads 40 % below T / m and the outer loop's gain rises accordingly).
  const double specific_thrust = std::max(f.wrench(0) / m_, kMinSpecificThrustFraction * g_);
  const Eigen::Vector2d& att_f = f.roll_pitch_rad;
  const Eigen::Matrix3d G = OuterEffectiveness(att_f(0), att_f(1), psi, specific_thrust, m_);
  // The acceleration increment bounded so that the linearisation still holds.
  const Eigen::Vector3d a_diff = (nu_a - f.accel_N_mps2)
                                     .cwiseMax(-config_.accel_increment_limit_mps2)
                                     .cwiseMin(config_.accel_increment_limit_mps2);
  const Eigen::Vector3d du = G.partialPivLu().solve(a_diff);
  const double phi_c = att_f(0) + du(0), theta_c = att_f(1) + du(1);
  const double phi_lim = std::clamp(phi_c, -config_.max_tilt_rad, config_.max_tilt_rad);
  const double theta_lim = std::clamp(theta_c, -config_.max_tilt_rad, config_.max_tilt_rad);
  out->tilt_limited = phi_lim != phi_c || theta_lim != theta_c;
  out->thrust_newton = std::clamp(f.wrench(0) + du(2), 0.0, thrust_max_newton_);
  out->euler_cmd_rad << phi_lim, theta_lim, ref.psi_d_rad;
}

// Inner loop: attitude error -> rate reference -> angular acceleration reference, increment
// through J.
void IndiController::InnerLoop(const control::VehicleState& s, const guidance::Reference& ref,
                               const Eigen::Matrix3d& R, const FilteredSignals& f,
                               IndiOutput* out) const {
  const Eigen::Quaterniond q_c =
      control::QuaternionFromZyxEuler(out->euler_cmd_rad(0), out->euler_cmd_rad(1), ref.psi_d_rad);
  const Eigen::Vector3d e = control::QuaternionAttitudeError(s.q_NB, q_c);
  const Eigen::Vector3d w_ref = (config_.k_attitude_per_s.cwiseProduct(e) +
                                 R.transpose() * Eigen::Vector3d::UnitZ() * ref.psi_dot_d_radps)
                                    .cwiseMax(-config_.max_rate_radps)
                                    .cwiseMin(config_.max_rate_radps);
  const Eigen::Vector3d nu_w = config_.k_rate_per_s.cwiseProduct(w_ref - s.w_B_radps);
  out->angular_accel_ref_B = nu_w;
  out->torque_B_Nm = f.wrench.tail<3>() + J_ * (nu_w - f.w_dot_B_radps2);
}

IndiOutput IndiController::Update(const control::VehicleState& s, const guidance::Reference& ref,
                                  double dt) {
  IndiOutput out;
  const Eigen::Matrix3d R = s.q_NB.toRotationMatrix();
  const Eigen::Vector3d euler = control::ZyxEulerFromRotation(R);
  const FilteredSignals f = FilterSignals(s, euler(0), euler(1), dt);
  out.accel_filtered_N_mps2 = f.accel_N_mps2;
  out.angular_accel_filtered_B = f.w_dot_B_radps2;
  out.thrust_filtered_newton = f.wrench(0);
  OuterLoop(s, ref, f, euler(2), &out);
  InnerLoop(s, ref, R, f, &out);
  return out;
}

}  // namespace arclmi::controllers::indi
