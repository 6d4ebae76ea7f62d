// Payload attach/release (Table 3.2 with the semantics of errata 23).
#include "arclmi/vehicle/payload.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::vehicle {
namespace {

constexpr double kRel = 1e-15;  // a product of two typed numbers

TEST(Payload, BeforeReleaseIsTable31InertiasWithTheExtraMass) {
  const QuadrotorParams base = IrisTable31();
  const Payload pkg;  // 0.5 kg, Table 3.2 factors
  const QuadrotorParams on = ParamsWithPayload(base, pkg);
  EXPECT_NEAR(on.mass_kg, 1.782, 1e-12);
  EXPECT_EQ(on.ixx_kgm2, 4.856e-3);
  EXPECT_EQ(on.iyy_kgm2, 4.856e-3);
  EXPECT_EQ(on.izz_kgm2, 8.801e-3);
  EXPECT_EQ(on.ixz_kgm2, 2.428e-4);
  EXPECT_EQ(on.k_s_kg_per_m, 0.25);
  EXPECT_EQ(on.k_u_kg_per_m, 0.25);
  EXPECT_NO_THROW(on.Validate());
  // errata section 3: hover needs ~502 rad/s mean with 0.5 kg, 466 with 0.25 kg.
  EXPECT_NEAR(MeanHoverRotorSpeed(on), 502.0, 0.5);
  Payload quarter;
  quarter.mass_kg = 0.25;
  EXPECT_NEAR(MeanHoverRotorSpeed(ParamsWithPayload(base, quarter)), 466.0, 0.5);
}

TEST(Payload, AfterReleaseIsTable32) {
  const QuadrotorParams base = IrisTable31();
  const QuadrotorParams off = ParamsAfterRelease(base, Payload{});
  EXPECT_EQ(off.mass_kg, 1.282);
  EXPECT_NEAR(off.ixx_kgm2, 0.95 * 4.856e-3, kRel * 4.856e-3);
  EXPECT_NEAR(off.iyy_kgm2, 0.95 * 4.856e-3, kRel * 4.856e-3);
  EXPECT_NEAR(off.izz_kgm2, 0.90 * 8.801e-3, kRel * 8.801e-3);
  EXPECT_NEAR(off.ixz_kgm2, 0.90 * 2.428e-4, kRel * 2.428e-4);
  EXPECT_NEAR(off.k_s_kg_per_m, 0.90 * 0.25, kRel);
  EXPECT_NEAR(off.k_u_kg_per_m, 0.90 * 0.25, kRel);
  // Unchanged by the drop.
  EXPECT_EQ(off.k_t_ns2, base.k_t_ns2);
  EXPECT_EQ(off.i_r_kgm2, base.i_r_kgm2);
  EXPECT_EQ(off.l_theta_b_m, base.l_theta_b_m);
  EXPECT_NO_THROW(off.Validate());
}

TEST(Payload, FactorsAreParameters) {
  Payload pkg;
  pkg.factors.ixx = 0.8;
  pkg.factors.k_u = 0.5;
  const QuadrotorParams off = ParamsAfterRelease(IrisTable31(), pkg);
  EXPECT_NEAR(off.ixx_kgm2, 0.8 * 4.856e-3, kRel);
  EXPECT_NEAR(off.k_u_kg_per_m, 0.125, kRel);
  EXPECT_NEAR(off.iyy_kgm2, 0.95 * 4.856e-3, kRel);
}

// Table 3.2 gives I_zz and I_xz the same factor (0.90), and k_s and k_u too, so its defaults
// cannot tell a factor applied to the wrong entry: six distinct factors can.
TEST(Payload, EachFactorScalesItsOwnEntry) {
  const QuadrotorParams base = IrisTable31();
  Payload pkg;
  pkg.factors = {.ixx = 0.5, .iyy = 0.6, .izz = 0.7, .ixz = 0.8, .k_s = 1.1, .k_u = 1.2};
  const QuadrotorParams off = ParamsAfterRelease(base, pkg);
  EXPECT_NEAR(off.ixx_kgm2, 0.5 * base.ixx_kgm2, kRel * base.ixx_kgm2);
  EXPECT_NEAR(off.iyy_kgm2, 0.6 * base.iyy_kgm2, kRel * base.iyy_kgm2);
  EXPECT_NEAR(off.izz_kgm2, 0.7 * base.izz_kgm2, kRel * base.izz_kgm2);
  EXPECT_NEAR(off.ixz_kgm2, 0.8 * base.ixz_kgm2, kRel * base.ixz_kgm2);
  EXPECT_NEAR(off.k_s_kg_per_m, 1.1 * base.k_s_kg_per_m, kRel * base.k_s_kg_per_m);
  EXPECT_NEAR(off.k_u_kg_per_m, 1.2 * base.k_u_kg_per_m, kRel * base.k_u_kg_per_m);
}

TEST(Payload, SwitchesAtTheReleaseTimeOrOnTheEvent) {
  const QuadrotorParams base = IrisTable31();
  Payload pkg;
  pkg.release_time_s = 20.0;
  EXPECT_NEAR(ParamsAtTime(base, pkg, 19.999).mass_kg, 1.782, 1e-12);
  EXPECT_EQ(ParamsAtTime(base, pkg, 20.0).mass_kg, 1.282);
  EXPECT_NEAR(ParamsAtTime(base, pkg, 25.0).izz_kgm2, 0.9 * 8.801e-3, kRel);
  // Event-driven (mission raises it; release time infinite by default).
  const Payload by_event;
  EXPECT_NEAR(ParamsAtTime(base, by_event, 1e6).mass_kg, 1.782, 1e-12);
  EXPECT_EQ(ParamsAtTime(base, by_event, 3.0, /*released_by_event=*/true).mass_kg, 1.282);
}

TEST(Payload, ValidateNamesTheField) {
  Payload pkg;
  pkg.mass_kg = -0.1;
  try {
    pkg.Validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mass_kg = -0.1"), std::string::npos) << m;
    EXPECT_NE(m.find("[kg]"), std::string::npos) << m;
  }
  pkg = Payload{};
  pkg.factors.izz = 0.0;
  EXPECT_THROW(pkg.Validate(), std::invalid_argument);
  pkg = Payload{};
  pkg.release_time_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(pkg.Validate(), std::invalid_argument);
  EXPECT_NO_THROW(Payload{}.Validate());
}

}  // namespace
}  // namespace arclmi::vehicle
