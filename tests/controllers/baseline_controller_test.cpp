// Tests of the baselines behind the controller seam: every registered baseline builds from the
// registry with its defaults, holds the hover trim through the seam, falls back on a non-finite
// measurement, resets to its first command, reports telemetry of its declared width and says in
// its design summary what it was told about the mass; the design values reach the law.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "arclmi/controllers/px4/px4_controller.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/controllers/se3/se3_flight_controller.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"
#include "arclmi/vehicle/rotor_geometry.hpp"

namespace arclmi::controllers {
namespace {

constexpr double kPeriodS = 1e-3;
const std::vector<std::string> kBaselines = {"px4", "se3", "se3-i", "indi"};

Measurement HoverMeasurement(const vehicle::QuadrotorParams& model) {
  Measurement m;
  m.p_N_m = Eigen::Vector3d(0.0, 0.0, -10.0);
  m.omega_radps = vehicle::HoverRotorSpeeds(model);
  m.specific_force_B_mps2 = Eigen::Vector3d(0.0, 0.0, -model.g_mps2);
  return m;
}

Reference Hold(const Eigen::Vector3d& p) {
  Reference r;
  r.p_d_N_m = p;
  return r;
}

TEST(Baselines, AreRegisteredWithADescriptionAndASchema) {
  for (const std::string& name : kBaselines) {
    SCOPED_TRACE(name);
    const ControllerEntry* e = FindController(name);
    ASSERT_NE(e, nullptr);
    EXPECT_FALSE(e->description.empty());
    EXPECT_FALSE(e->design_values.empty());
    for (const DesignValueSpec& s : e->design_values) {
      EXPECT_TRUE(std::isfinite(s.default_value)) << s.Path();
      EXPECT_NO_THROW(e->check({{s.Path(), s.default_value}})) << s.Path();
    }
  }
}

TEST(Baselines, HoldTheHoverTrimThroughTheSeam) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  for (const std::string& name : kBaselines) {
    SCOPED_TRACE(name);
    auto c = RequireController(name).make(model, {}, kPeriodS);
    ASSERT_TRUE(c->design().ok) << c->design().reason;
    const Measurement m = HoverMeasurement(model);
    const Command cmd = c->Update(m, Hold(m.p_N_m));
    EXPECT_TRUE(cmd.valid);
    EXPECT_NEAR(cmd.thrust_newton, model.mass_kg * model.g_mps2, 1e-9);
    EXPECT_LT(cmd.torque_B_Nm.norm(), 1e-9);
    EXPECT_LT((cmd.allocation.omega_cmd_radps - vehicle::HoverRotorSpeeds(model)).cwiseAbs().maxCoeff(),
              1e-6);
    EXPECT_LT(cmd.euler_cmd_rad.norm(), 1e-9);
  }
}

TEST(Baselines, NonFiniteInputsRepeatTheLastValidCommandFlagged) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  for (const std::string& name : kBaselines) {
    SCOPED_TRACE(name);
    auto c = RequireController(name).make(model, {}, kPeriodS);
    Measurement m = HoverMeasurement(model);
    // Before any valid step: the hover trim, flagged.
    m.v_N_mps.x() = std::numeric_limits<double>::quiet_NaN();
    const Command first = c->Update(m, Hold(Eigen::Vector3d(0.0, 0.0, -10.0)));
    EXPECT_FALSE(first.valid);
    EXPECT_NEAR(first.thrust_newton, model.mass_kg * model.g_mps2, 1e-9);
    // After a valid step towards a displaced setpoint: that step's command, flagged.
    m = HoverMeasurement(model);
    const Command good = c->Update(m, Hold(Eigen::Vector3d(1.0, 0.0, -11.0)));
    ASSERT_TRUE(good.valid);
    m.specific_force_B_mps2.z() = std::numeric_limits<double>::infinity();
    const Command bad = c->Update(m, Hold(Eigen::Vector3d(1.0, 0.0, -11.0)));
    EXPECT_FALSE(bad.valid);
    EXPECT_EQ(bad.allocation.omega_cmd_radps, good.allocation.omega_cmd_radps);
    Reference r = Hold(Eigen::Vector3d(1.0, 0.0, -11.0));
    r.psi_d_rad = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(c->Update(HoverMeasurement(model), r).valid);
  }
}

TEST(Baselines, ResetReturnsToTheFirstCommandAndTelemetryHasItsWidth) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  for (const std::string& name : kBaselines) {
    SCOPED_TRACE(name);
    auto c = RequireController(name).make(model, {}, kPeriodS);
    const std::size_t width = c->telemetry_columns().size();
    std::vector<double> before(width), after(width);
    c->Telemetry(before);
    Measurement m = HoverMeasurement(model);
    const Reference r = Hold(Eigen::Vector3d(2.0, -1.0, -12.0));
    const Command first = c->Update(m, r);
    m.v_N_mps = Eigen::Vector3d(0.3, -0.2, 0.1);
    for (int k = 0; k < 500; ++k) (void)c->Update(m, r);  // integrators and filters move
    c->Reset();
    c->Telemetry(after);
    EXPECT_EQ(before, after);
    const Command again = c->Update(HoverMeasurement(model), r);
    EXPECT_EQ(again.allocation.omega_cmd_radps, first.allocation.omega_cmd_radps);
    std::vector<double> wrong(width + 1);
    EXPECT_THROW(c->Telemetry(wrong), std::invalid_argument);
  }
}

TEST(Baselines, DesignSummariesSayWhatTheyWereToldAboutTheMass) {
  vehicle::QuadrotorParams model = vehicle::IrisTable31();
  model.mass_kg = 1.4;
  // Every registered controller (the ARC-LMI family too): the mass it was given and one line
  // on what it does with it, which the comparison's table repeats.
  for (const std::string& name : ControllerNames()) {
    SCOPED_TRACE(name);
    auto c = RequireController(name).make(model, {}, kPeriodS);
    ASSERT_TRUE(c->design().details.contains("told"));
    const nlohmann::json& told = c->design().details.at("told");
    EXPECT_DOUBLE_EQ(told.at("mass_kg").get<double>(), 1.4);
    EXPECT_FALSE(told.at("mass").get<std::string>().empty());
  }
  // ARC-LMI is told the bounds its adaptation stays within (the model's mass times the declared
  // ratios: the thesis's 1.2 .. 2.0 kg for Table 3.1's 1.282 kg); drc's estimate is frozen.
  auto arc = RequireController("arc-lmi").make(model, {}, kPeriodS);
  const nlohmann::json bounds = arc->design().details.at("told").at("mass_bounds_kg");
  EXPECT_DOUBLE_EQ(bounds.at(0).get<double>(), 1.4 * 1.2 / 1.282);
  EXPECT_DOUBLE_EQ(bounds.at(1).get<double>(), 1.4 * 2.0 / 1.282);
  EXPECT_EQ(RequireController("arc-lmi")
                .make(vehicle::IrisTable31(), {}, kPeriodS)
                ->design()
                .details.at("told")
                .at("mass_bounds_kg"),
            nlohmann::json({1.2, 2.0}));
  EXPECT_NE(RequireController("drc").make(model, {}, kPeriodS)->design().details.at("told").at(
                "mass").get<std::string>().find("frozen"),
            std::string::npos);
  // PX4: MPC_THR_HOVER is the told mass's hover thrust, m g / T_max.
  auto px4 = RequireController("px4").make(model, {}, kPeriodS);
  const double t_max = 4.0 * model.k_t_ns2 * model.omega_max_radps * model.omega_max_radps;
  EXPECT_NEAR(px4->design().details.at("told").at("mpc_thr_hover").get<double>(),
              1.4 * model.g_mps2 / t_max, 1e-12);
  // Only PX4 estimates the mass: the mass_estimate_kg column, starting at the told mass.
  const auto column = FindTelemetryColumn(*px4, kMassEstimateColumn);
  ASSERT_TRUE(column.has_value());
  std::vector<double> t(px4->telemetry_columns().size());
  px4->Telemetry(t);
  EXPECT_NEAR(t[*column], 1.4, 1e-12);
  for (const char* name : {"se3", "se3-i", "indi"}) {
    EXPECT_FALSE(FindTelemetryColumn(*RequireController(name).make(model, {}, kPeriodS),
                                     kMassEstimateColumn)
                     .has_value())
        << name;
  }
}

TEST(Baselines, DesignValuesReachTheLaw) {
  const DesignValues v = {{"attitude.mc_roll_p", 5.0},
                          {"rate.pitch_d", 0.004},
                          {"altitude.gamma_c_m", 99.0}};  // not PX4's: ignored
  const px4::Px4Params p = px4::ParamsFromDesignValues(v);
  EXPECT_EQ(p.mc_roll_p, 5.0);
  EXPECT_EQ(p.rate_d(1), 0.004);
  EXPECT_EQ(p.mc_pitch_p, px4::Px4Params{}.mc_pitch_p);
  EXPECT_THROW(px4::ParamsFromDesignValues({{"attitude.mc_yaw_weight", 1.5}}),
               std::invalid_argument);  // PX4's range [0, 1]
  const se3::Se3Config s = se3::ConfigFromDesignValues(true, {{"integral.k_i_down_per_s3", 2.0}});
  EXPECT_EQ(s.k_i_per_s3.z(), 2.0);
  EXPECT_TRUE(s.integral);
}

}  // namespace
}  // namespace arclmi::controllers
