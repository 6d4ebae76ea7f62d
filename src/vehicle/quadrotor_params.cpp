#include "arclmi/vehicle/quadrotor_params.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace arclmi::vehicle {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Format(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

/// Throws unless lo <= value <= hi (or lo < value with lo_open) and value finite.
void Require(const char* field, double value, double lo, bool lo_open, double hi,
             const char* unit) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    std::ostringstream os;
    os << "QuadrotorParams." << field << " = " << Format(value) << ": allowed " << Format(lo)
       << (lo_open ? " < " : " <= ") << "value";
    if (hi < kInf) os << " <= " << Format(hi);
    os << " [" << unit << "]";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

std::string DragFrameName(DragFrame frame) {
  return frame == DragFrame::kBody ? "body" : "inertial";
}

Eigen::Matrix3d QuadrotorParams::InertiaMatrix() const {
  Eigen::Matrix3d I;
  I << ixx_kgm2, 0.0, -ixz_kgm2,  //
      0.0, iyy_kgm2, 0.0,         //
      -ixz_kgm2, 0.0, izz_kgm2;
  return I;
}

Eigen::Matrix3d QuadrotorParams::InverseInertiaMatrix() const {
  // (3.9): gamma = Ixx Izz - Ixz^2.
  const double gamma = ixx_kgm2 * izz_kgm2 - ixz_kgm2 * ixz_kgm2;
  Eigen::Matrix3d inv;
  inv << izz_kgm2 / gamma, 0.0, ixz_kgm2 / gamma,  //
      0.0, 1.0 / iyy_kgm2, 0.0,                    //
      ixz_kgm2 / gamma, 0.0, ixx_kgm2 / gamma;
  return inv;
}

void QuadrotorParams::Validate() const {
  Require("mass_kg", mass_kg, 0.0, true, kInf, "kg");
  Require("g_mps2", g_mps2, 0.0, false, kInf, "m/s^2");
  Require("ixx_kgm2", ixx_kgm2, 0.0, true, kInf, "kg m^2");
  Require("iyy_kgm2", iyy_kgm2, 0.0, true, kInf, "kg m^2");
  Require("izz_kgm2", izz_kgm2, 0.0, true, kInf, "kg m^2");
  // Positive definiteness of I: Ixz^2 < Ixx Izz.
  const double ixz_max = std::sqrt(ixx_kgm2 * izz_kgm2);
  if (!(std::abs(ixz_kgm2) < ixz_max)) {
    throw std::invalid_argument("QuadrotorParams.ixz_kgm2 = " + Format(ixz_kgm2) + ": allowed " +
                                Format(-ixz_max) + " < value < " + Format(ixz_max) +
                                " (sqrt(Ixx Izz), inertia positive definite) [kg m^2]");
  }
  // A rigid body's principal moments obey the triangle inequality; check it on the
  // eigenvalues of I so that an impossible body is rejected.
  {
    const Eigen::Vector3d ev =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(InertiaMatrix(), Eigen::EigenvaluesOnly)
            .eigenvalues();
    const double slack = 1e-12 * ev.sum();
    if (ev(2) > ev(0) + ev(1) + slack) {
      throw std::invalid_argument(
          "QuadrotorParams inertia: principal moments " + Format(ev(0)) + ", " + Format(ev(1)) +
          ", " + Format(ev(2)) +
          " violate the triangle inequality (largest <= sum of the other two) [kg m^2]");
    }
  }
  Require("i_r_kgm2", i_r_kgm2, 0.0, false, kInf, "kg m^2");
  Require("k_t_ns2", k_t_ns2, 0.0, true, kInf, "N s^2");
  Require("b_nms2", b_nms2, 0.0, true, kInf, "N m s^2");
  Require("l_phi_f_m", l_phi_f_m, 0.0, true, kInf, "m");
  Require("l_phi_b_m", l_phi_b_m, 0.0, true, kInf, "m");
  Require("l_theta_f_m", l_theta_f_m, 0.0, true, kInf, "m");
  Require("l_theta_b_m", l_theta_b_m, 0.0, true, kInf, "m");
  Require("k_s_kg_per_m", k_s_kg_per_m, 0.0, false, kInf, "kg/m");
  Require("k_u_kg_per_m", k_u_kg_per_m, 0.0, false, kInf, "kg/m");
  Require("k_m_per_s", k_m_per_s, 0.0, true, kInf, "1/s");
  Require("omega_max_radps", omega_max_radps, 0.0, true, kInf, "rad/s");
  Require("omega_min_radps", omega_min_radps, 0.0, false, kInf, "rad/s");
  if (!(omega_min_radps < omega_max_radps)) {
    throw std::invalid_argument("QuadrotorParams.omega_min_radps = " + Format(omega_min_radps) +
                                ": allowed 0 <= value < omega_max_radps (" +
                                Format(omega_max_radps) + ") [rad/s]");
  }
  if (drag_frame != DragFrame::kInertial && drag_frame != DragFrame::kBody) {
    throw std::invalid_argument("QuadrotorParams.drag_frame: not a DragFrame value");
  }
}

QuadrotorParams IrisTable31() { return QuadrotorParams{}; }

}  // namespace arclmi::vehicle
