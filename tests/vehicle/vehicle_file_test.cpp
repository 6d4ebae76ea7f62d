// vehicles/iris.yaml is Table 3.1; bad vehicle files give precise errors.
#include "arclmi/config/vehicle_file.hpp"

#include <string>

#include <gtest/gtest.h>

#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::config {
namespace {

using vehicle::QuadrotorParams;

const std::string kIris = std::string(ARCLMI_SOURCE_DIR) + "/vehicles/iris.yaml";

// A complete valid file, edited by each test.
std::string ValidText() {
  return "name: test\n"
         "mass_kg: 1.282\n"
         "g_mps2: 9.81\n"
         "ixx_kgm2: 4.856e-3\n"
         "iyy_kgm2: 4.856e-3\n"
         "izz_kgm2: 8.801e-3\n"
         "ixz_kgm2: 2.428e-4\n"
         "i_r_kgm2: 8.801e-5\n"
         "k_t_ns2: 1.733e-5\n"
         "b_nms2: 1.140e-7\n"
         "l_phi_f_m: 0.222\n"
         "l_phi_b_m: 0.206\n"
         "l_theta_f_m: 0.130\n"
         "l_theta_b_m: 0.136\n"
         "k_s_kg_per_m: 0.25\n"
         "k_u_kg_per_m: 0.25\n"
         "k_m_per_s: 20\n"
         "omega_min_radps: 0\n"
         "omega_max_radps: 750\n";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  try {
    (void)ReadVehicle(YamlView::LoadString(text, "v.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void ExpectSameParams(const QuadrotorParams& a, const QuadrotorParams& b) {
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_EQ(a.g_mps2, b.g_mps2);
  EXPECT_EQ(a.ixx_kgm2, b.ixx_kgm2);
  EXPECT_EQ(a.iyy_kgm2, b.iyy_kgm2);
  EXPECT_EQ(a.izz_kgm2, b.izz_kgm2);
  EXPECT_EQ(a.ixz_kgm2, b.ixz_kgm2);
  EXPECT_EQ(a.i_r_kgm2, b.i_r_kgm2);
  EXPECT_EQ(a.k_t_ns2, b.k_t_ns2);
  EXPECT_EQ(a.b_nms2, b.b_nms2);
  EXPECT_EQ(a.l_phi_f_m, b.l_phi_f_m);
  EXPECT_EQ(a.l_phi_b_m, b.l_phi_b_m);
  EXPECT_EQ(a.l_theta_f_m, b.l_theta_f_m);
  EXPECT_EQ(a.l_theta_b_m, b.l_theta_b_m);
  EXPECT_EQ(a.k_s_kg_per_m, b.k_s_kg_per_m);
  EXPECT_EQ(a.k_u_kg_per_m, b.k_u_kg_per_m);
  EXPECT_EQ(a.k_m_per_s, b.k_m_per_s);
  EXPECT_EQ(a.omega_min_radps, b.omega_min_radps);
  EXPECT_EQ(a.omega_max_radps, b.omega_max_radps);
  EXPECT_EQ(a.drag_frame, b.drag_frame);
  EXPECT_EQ(a.rotor_reaction_torque, b.rotor_reaction_torque);
}

TEST(VehicleFile, ShippedIrisIsTable31) {
  const VehicleFile v = LoadVehicleFile(kIris);
  EXPECT_EQ(v.name, "iris");
  ExpectSameParams(v.params, vehicle::IrisTable31());
  EXPECT_FALSE(v.payload.has_value());
}

TEST(VehicleFile, ShippedPx4SitlIrisLoadsAndHovers) {
  const VehicleFile v =
      LoadVehicleFile(std::string(ARCLMI_SOURCE_DIR) + "/vehicles/iris_px4_sitl.yaml");
  EXPECT_EQ(v.name, "iris_px4_sitl");
  EXPECT_EQ(v.params.izz_kgm2, 0.055225);
  EXPECT_NEAR(v.params.b_nms2, 0.06 * v.params.k_t_ns2, 1e-20);  // momentConstant 0.06 m
  // Hover about 793 rad/s, thrust-to-weight about 1.9 at 1100 rad/s.
  EXPECT_NEAR(vehicle::MeanHoverRotorSpeed(v.params), 793.0, 1.0);
  const double tw = 4 * v.params.k_t_ns2 * 1100.0 * 1100.0 / (v.params.mass_kg * v.params.g_mps2);
  EXPECT_NEAR(tw, 1.92, 0.01);
}

TEST(VehicleFile, OptionsAndPayload) {
  const VehicleFile v = ReadVehicle(YamlView::LoadString(
      ValidText() + "drag_frame: body\nrotor_reaction_torque: true\n"
                    "payload: {mass_kg: 0.5, release_time_s: 20, release_factors: {izz: 0.8}}\n",
      "v.yaml"));
  EXPECT_EQ(v.params.drag_frame, vehicle::DragFrame::kBody);
  EXPECT_TRUE(v.params.rotor_reaction_torque);
  ASSERT_TRUE(v.payload.has_value());
  EXPECT_EQ(v.payload->mass_kg, 0.5);
  EXPECT_EQ(v.payload->release_time_s, 20.0);
  EXPECT_EQ(v.payload->factors.izz, 0.8);
  EXPECT_EQ(v.payload->factors.ixx, 0.95);  // default of Table 3.2
}

TEST(VehicleFile, UnknownKeySuggestsTheNearest) {
  const std::string m = ErrorOf(Replace(ValidText(), "k_m_per_s: 20", "km_per_s: 20"));
  EXPECT_NE(m.find("v.yaml:17:1"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key 'km_per_s'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'k_m_per_s'"), std::string::npos) << m;
  // A key without its unit is unknown too.
  const std::string u = ErrorOf(Replace(ValidText(), "mass_kg: 1.282", "mass: 1.282"));
  EXPECT_NE(u.find("did you mean 'mass_kg'"), std::string::npos) << u;
}

TEST(VehicleFile, OutOfRangeNamesPositionKeyValueRangeAndUnit) {
  const std::string m = ErrorOf(Replace(ValidText(), "mass_kg: 1.282", "mass_kg: -2"));
  EXPECT_NE(m.find("v.yaml:2:10"), std::string::npos) << m;
  EXPECT_NE(m.find("mass_kg"), std::string::npos) << m;
  EXPECT_NE(m.find("-2"), std::string::npos) << m;
  EXPECT_NE(m.find("[kg]"), std::string::npos) << m;
  const std::string t = ErrorOf(Replace(ValidText(), "k_t_ns2: 1.733e-5", "k_t_ns2: fast"));
  EXPECT_NE(t.find("k_t_ns2"), std::string::npos) << t;
  EXPECT_NE(t.find("[N s^2]"), std::string::npos) << t;
}

TEST(VehicleFile, MissingKeyIsNamed) {
  const std::string m = ErrorOf(Replace(ValidText(), "b_nms2: 1.140e-7\n", ""));
  EXPECT_NE(m.find("b_nms2"), std::string::npos) << m;
}

TEST(VehicleFile, CrossFieldChecksPointAtTheKey) {
  const std::string ixz = ErrorOf(Replace(ValidText(), "ixz_kgm2: 2.428e-4", "ixz_kgm2: 0.01"));
  EXPECT_NE(ixz.find("v.yaml:7:"), std::string::npos) << ixz;
  EXPECT_NE(ixz.find("ixz_kgm2 = 0.01"), std::string::npos) << ixz;
  const std::string w = ErrorOf(Replace(ValidText(), "omega_min_radps: 0", "omega_min_radps: 900"));
  EXPECT_NE(w.find("v.yaml:18:"), std::string::npos) << w;
  EXPECT_NE(w.find("omega_max_radps (750)"), std::string::npos) << w;
}

TEST(VehicleFile, BadEnumAndPayloadAreReported) {
  const std::string f = ErrorOf(ValidText() + "drag_frame: wind\n");
  EXPECT_NE(f.find("drag_frame"), std::string::npos) << f;
  EXPECT_NE(f.find("inertial"), std::string::npos) << f;
  const std::string p = ErrorOf(ValidText() + "payload: {mass_kg: 0.5, relase_time_s: 3}\n");
  EXPECT_NE(p.find("did you mean 'release_time_s'"), std::string::npos) << p;
  const std::string n = ErrorOf(ValidText() + "payload: {mass_kg: -1}\n");
  EXPECT_NE(n.find("payload.mass_kg"), std::string::npos) << n;
  EXPECT_NE(n.find("[kg]"), std::string::npos) << n;
}

TEST(VehicleFile, MissingFileIsAConfigError) {
  EXPECT_THROW((void)LoadVehicleFile("/nonexistent/v.yaml"), ConfigError);
}

}  // namespace
}  // namespace arclmi::config
