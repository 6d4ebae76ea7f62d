#include "arclmi/vehicle/rotor_geometry.hpp"

namespace arclmi::vehicle {

Eigen::Matrix4d MixingMatrix(const QuadrotorParams& p) {
  const double kt = p.k_t_ns2;
  const double b = p.b_nms2;
  Eigen::Matrix4d M;
  // (3.18); row 4 with the signs of errata 12.
  M << kt, kt, kt, kt,                                                                   //
      -p.l_phi_f_m * kt, p.l_phi_f_m * kt, p.l_phi_b_m * kt, -p.l_phi_b_m * kt,          //
      p.l_theta_f_m * kt, p.l_theta_f_m * kt, -p.l_theta_b_m * kt, -p.l_theta_b_m * kt,  //
      b, -b, b, -b;
  return M;
}

Eigen::Matrix4d InverseMixingMatrix(const QuadrotorParams& p) {
  // (3.19)-(3.22).
  const double c1 = 2.0 * p.k_t_ns2 * (p.l_theta_f_m + p.l_theta_b_m);
  const double c2 = 2.0 * p.k_t_ns2 * (p.l_phi_f_m + p.l_phi_b_m);
  const double c3 = 2.0 * p.b_nms2 * (p.l_phi_f_m + p.l_phi_b_m);
  Eigen::Matrix4d Minv;
  Minv << p.l_theta_b_m / c1, -1.0 / c2, 1.0 / c1, p.l_phi_b_m / c3,  //
      p.l_theta_b_m / c1, 1.0 / c2, 1.0 / c1, -p.l_phi_b_m / c3,      //
      p.l_theta_f_m / c1, 1.0 / c2, -1.0 / c1, p.l_phi_f_m / c3,      //
      p.l_theta_f_m / c1, -1.0 / c2, -1.0 / c1, -p.l_phi_f_m / c3;
  return Minv;
}

}  // namespace arclmi::vehicle
