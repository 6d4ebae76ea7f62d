// Table 3.1 as printed, the inertia inverse (3.9), and precise validation messages.
#include "arclmi/vehicle/quadrotor_params.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace arclmi::vehicle {
namespace {

constexpr double kExact = 0.0;         // values typed from the table
constexpr double kInverseTol = 1e-12;  // closed form vs LU, relative to ||I^-1|| ~ 200

std::string ValidateMessage(const QuadrotorParams& p) {
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(QuadrotorParams, IrisIsTable31) {
  const QuadrotorParams p = IrisTable31();
  EXPECT_NEAR(p.mass_kg, 1.282, kExact);
  EXPECT_NEAR(p.g_mps2, 9.810, kExact);
  EXPECT_NEAR(p.ixx_kgm2, 4.856e-3, kExact);
  EXPECT_NEAR(p.iyy_kgm2, 4.856e-3, kExact);
  EXPECT_NEAR(p.izz_kgm2, 8.801e-3, kExact);
  EXPECT_NEAR(p.ixz_kgm2, 2.428e-4, kExact);
  EXPECT_NEAR(p.i_r_kgm2, 8.801e-5, kExact);
  EXPECT_NEAR(p.k_s_kg_per_m, 0.250, kExact);
  EXPECT_NEAR(p.k_u_kg_per_m, 0.250, kExact);
  EXPECT_NEAR(p.k_t_ns2, 1.733e-5, kExact);
  EXPECT_NEAR(p.k_m_per_s, 0.200e2, kExact);
  EXPECT_NEAR(p.b_nms2, 1.140e-7, kExact);
  EXPECT_NEAR(p.l_phi_f_m, 0.222, kExact);
  EXPECT_NEAR(p.l_phi_b_m, 0.206, kExact);
  EXPECT_NEAR(p.l_theta_f_m, 0.130, kExact);
  EXPECT_NEAR(p.l_theta_b_m, 0.136, kExact);
  EXPECT_NEAR(kIrisPackageMassKg, 0.500, kExact);
  // Documented assumptions.
  EXPECT_EQ(p.omega_min_radps, 0.0);
  EXPECT_EQ(p.omega_max_radps, 750.0);
  EXPECT_EQ(p.drag_frame, DragFrame::kInertial);
  EXPECT_FALSE(p.rotor_reaction_torque);
  EXPECT_NO_THROW(p.Validate());
}

TEST(QuadrotorParams, InertiaMatrixHasMinusIxzAndClosedFormInverse) {
  const QuadrotorParams p = IrisTable31();
  const Eigen::Matrix3d I = p.InertiaMatrix();
  EXPECT_EQ(I(0, 2), -p.ixz_kgm2);
  EXPECT_EQ(I(2, 0), -p.ixz_kgm2);
  EXPECT_EQ(I(0, 1), 0.0);
  const Eigen::Matrix3d inv_lu = I.inverse();
  const Eigen::Matrix3d inv = p.InverseInertiaMatrix();
  EXPECT_LT((inv - inv_lu).norm() / inv_lu.norm(), kInverseTol);
  EXPECT_LT((inv * I - Eigen::Matrix3d::Identity()).norm(), kInverseTol);
}

TEST(QuadrotorParams, ValidateNamesFieldValueRangeAndUnit) {
  QuadrotorParams p = IrisTable31();
  p.mass_kg = -1.0;
  const std::string m = ValidateMessage(p);
  EXPECT_NE(m.find("mass_kg"), std::string::npos) << m;
  EXPECT_NE(m.find("-1"), std::string::npos) << m;
  EXPECT_NE(m.find("0 < value"), std::string::npos) << m;
  EXPECT_NE(m.find("[kg]"), std::string::npos) << m;

  p = IrisTable31();
  p.k_t_ns2 = 0.0;
  EXPECT_NE(ValidateMessage(p).find("k_t_ns2"), std::string::npos);
  EXPECT_NE(ValidateMessage(p).find("[N s^2]"), std::string::npos);

  p = IrisTable31();
  p.k_m_per_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ValidateMessage(p).find("k_m_per_s = nan"), std::string::npos) << ValidateMessage(p);

  p = IrisTable31();
  p.ixz_kgm2 = 7e-3;  // > sqrt(Ixx Izz) = 6.54e-3: not positive definite
  EXPECT_NE(ValidateMessage(p).find("ixz_kgm2"), std::string::npos) << ValidateMessage(p);

  p = IrisTable31();
  p.izz_kgm2 = 10e-3;  // > Ixx + Iyy: no rigid body has these moments
  EXPECT_NE(ValidateMessage(p).find("triangle"), std::string::npos) << ValidateMessage(p);

  p = IrisTable31();
  p.omega_min_radps = 800.0;
  const std::string w = ValidateMessage(p);
  EXPECT_NE(w.find("omega_min_radps = 800"), std::string::npos) << w;
  EXPECT_NE(w.find("[rad/s]"), std::string::npos) << w;

  p = IrisTable31();
  p.k_s_kg_per_m = -0.1;
  EXPECT_NE(ValidateMessage(p).find("k_s_kg_per_m"), std::string::npos);
  p = IrisTable31();
  p.k_s_kg_per_m = 0.0;  // drag-free is allowed
  EXPECT_EQ(ValidateMessage(p), "");
}

}  // namespace
}  // namespace arclmi::vehicle
