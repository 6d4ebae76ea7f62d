// The certified bound (2.40) checked over a flight (CertifiedBoundCheck, ArcLmiController's
// FlightChecks): its ratio is ||z|| / control::ErrorBound(config, t) of every step, evaluated
// independently here; an error above the bound is reported with its time; the controllers
// without a robust term certify nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arclmi/control/arc_channel.hpp"
#include "arclmi/controllers/arc_lmi/arc_lmi_controller.hpp"
#include "arclmi/sim/plant_step.hpp"
#include "arclmi/vehicle/payload.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"
#include "true_measurement.hpp"

namespace arclmi::controllers::arc_lmi {
namespace {

constexpr double kDt = 1e-3;  // [s] the controller rate of the missions

using testing::Measure;

// The independent evaluation of one channel over the steps.
struct Expected {
  double max_ratio = 0.0;
  double first_outside_s = std::numeric_limits<double>::quiet_NaN();
};

void Expect(const ArcLmiController& c, double t0, double t, std::array<Expected, 4>* e) {
  for (int ch = 0; ch < 4; ++ch) {
    if (!(t - t0 > 0.0)) continue;  // the first step: the bound's premise z(0) = 0
    const ChannelTelemetry& z = c.last_command().channels[ch];
    const double ratio = std::hypot(z.z1, z.z2) /
                         control::ErrorBound(c.autopilot().design().channels[ch].config, t - t0);
    (*e)[ch].max_ratio = std::max((*e)[ch].max_ratio, ratio);
    if (ratio > 1.0 && std::isnan((*e)[ch].first_outside_s)) (*e)[ch].first_outside_s = t;
  }
}

void ExpectSame(const ArcLmiController& c, const std::array<Expected, 4>& e) {
  for (int ch = 0; ch < 4; ++ch) {
    SCOPED_TRACE(ChannelName(ch));
    const CertifiedBoundCheck::Channel& got = c.bound_check().channels()[ch];
    EXPECT_TRUE(got.checked);
    // Squares against the bound's own square root: a few ulps apart.
    EXPECT_NEAR(got.max_error_to_bound, e[ch].max_ratio, 1e-12 * e[ch].max_ratio);
    if (std::isnan(e[ch].first_outside_s)) {
      EXPECT_TRUE(std::isnan(got.first_outside_s)) << got.first_outside_s;
    } else {
      EXPECT_EQ(got.first_outside_s, e[ch].first_outside_s);
    }
  }
}

TEST(CertifiedBound, RatioIsTheLargestErrorOverTheBoundOfAClosedLoopFlight) {
  // An unknown 0.5 kg payload, a 3 m move north with a 1 rad turn, a 1 m/s wind, started at
  // t = 2 s (the bound's time counts from the first step).
  const vehicle::QuadrotorParams nominal = vehicle::IrisTable31();
  vehicle::Payload pl;
  pl.mass_kg = 0.5;
  const vehicle::QuadrotorParams plant = vehicle::ParamsWithPayload(nominal, pl);
  ArcLmiController c(DefaultAutopilotConfig(ControllerType::kArcLmi), nominal, kDt);
  ASSERT_TRUE(c.design().ok) << c.design().reason;
  vehicle::QuadrotorState s = vehicle::HoverState({0.0, 0.0, -10.0}, 0.0, plant);
  std::array<Expected, 4> e{};
  constexpr double kT0 = 2.0;
  for (int k = 0; k * kDt < 8.0; ++k) {
    const double t = kT0 + k * kDt, tr = k * kDt;
    Reference r;
    const double a = 0.5, ex = std::exp(-a * tr);
    r.p_d_N_m << 3.0 - 3.0 * (1.0 + a * tr) * ex, 0.0, -10.0;
    r.v_d_N_mps.x() = ex * a * tr * 3.0 * a;
    r.a_d_N_mps2.x() = -a * ex * 3.0 * a * (a * tr - 1.0);
    r.psi_d_rad = 1.0 - std::exp(-0.5 * tr);
    r.psi_dot_d_radps = 0.5 * std::exp(-0.5 * tr);
    r.psi_ddot_d_radps2 = -0.25 * std::exp(-0.5 * tr);
    const controllers::Command cmd = c.Update(Measure(s, t), r);
    ASSERT_TRUE(cmd.valid);
    Expect(c, kT0, t, &e);
    sim::PlantInput in;
    in.omega_cmd_radps = cmd.allocation.omega_cmd_radps;
    in.v_wind_N = Eigen::Vector3d(std::sqrt(0.5), -std::sqrt(0.5), 0.0);
    s = sim::StepPlantRk4(s, t, kDt, in, plant);
  }
  for (int ch = 0; ch < 4; ++ch) {
    RecordProperty(std::string(ChannelName(ch)) + "_error_to_bound",
                   std::to_string(e[ch].max_ratio));
    EXPECT_GT(e[ch].max_ratio, 0.0);  // the flight moved every channel
  }
  ExpectSame(c, e);
  // The JSON of summary.json's flight_checks says the same.
  const nlohmann::json j = c.FlightChecks().at("certified_bound");
  int outside = 0;
  for (int ch = 0; ch < 4; ++ch) {
    const nlohmann::json& jc = j.at(ChannelName(ch));
    EXPECT_EQ(jc.at("inside").get<bool>(), std::isnan(e[ch].first_outside_s));
    EXPECT_EQ(jc.at("max_error_to_bound").get<double>(),
              c.bound_check().channels()[ch].max_error_to_bound);
    outside += std::isnan(e[ch].first_outside_s) ? 0 : 1;
  }
  EXPECT_EQ(j.at("channels_outside"), outside);
  EXPECT_FALSE(j.contains("north"));  // backstepping: no certified bound
  // Reset: back to before the first step.
  c.Reset();
  for (const auto& ch : c.bound_check().channels()) {
    EXPECT_EQ(ch.max_error_to_bound, 0.0);
    EXPECT_TRUE(std::isnan(ch.first_outside_s));
  }
}

TEST(CertifiedBound, AnErrorAboveTheBoundIsReportedWithItsTime) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  ArcLmiController c(DefaultAutopilotConfig(ControllerType::kDeterministicRobust), model, kDt);
  ASSERT_TRUE(c.design().ok);
  const vehicle::QuadrotorState hover = vehicle::HoverState({0.0, 0.0, -10.0}, 0.0, model);
  Reference r;
  r.p_d_N_m = hover.p_N;
  std::array<Expected, 4> e{};
  // Hover exactly for 1 s: no error, every channel inside.
  int k = 0;
  for (; k < 1000; ++k) {
    (void)c.Update(Measure(hover, k * kDt), r);
    Expect(c, 0.0, k * kDt, &e);
  }
  EXPECT_EQ(c.bound_check().ChannelsOutside(), 0);
  for (const auto& ch : c.bound_check().channels()) EXPECT_EQ(ch.max_error_to_bound, 0.0);
  // Then 20 m below the reference: the altitude error is above its bound (3.5 m at t = 1 s).
  vehicle::QuadrotorState low = hover;
  low.p_N.z() += 20.0;
  const double t_low = k * kDt;
  (void)c.Update(Measure(low, t_low), r);
  Expect(c, 0.0, t_low, &e);
  ASSERT_GT(e[kAltitude].max_ratio, 1.0) << "the test's error is not above the bound";
  ExpectSame(c, e);
  EXPECT_EQ(c.bound_check().channels()[kAltitude].first_outside_s, t_low);
  const nlohmann::json j = c.FlightChecks().at("certified_bound");
  EXPECT_FALSE(j.at("altitude").at("inside").get<bool>());
  EXPECT_EQ(j.at("altitude").at("first_outside_s").get<double>(), t_low);
  EXPECT_GE(j.at("channels_outside").get<int>(), 1);
}

TEST(CertifiedBound, WithoutTheRobustTermNothingIsCertified) {
  const vehicle::QuadrotorParams model = vehicle::IrisTable31();
  const ArcLmiController direct(DefaultAutopilotConfig(ControllerType::kDirectAdaptive), model,
                                kDt);
  EXPECT_FALSE(direct.bound_check().AnyChecked());
  EXPECT_TRUE(direct.FlightChecks().empty());
  const ArcLmiController drc(DefaultAutopilotConfig(ControllerType::kDeterministicRobust), model,
                             kDt);
  EXPECT_TRUE(drc.FlightChecks().contains("certified_bound"));
}

}  // namespace
}  // namespace arclmi::controllers::arc_lmi
