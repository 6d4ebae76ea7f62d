// The controller's own model (mission files: `controller.model`): the flown vehicle and the one
// the controller was designed for can differ; every registered controller is built from the
// model, and summary.json says which model that was.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"
#include "../support/mission_text.hpp"
#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/runner/mission_runs.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::scenario {
namespace {

const auto& ErrorOf = arclmi::testing::MissionTextError;

constexpr const char* kWaypoint = "waypoints:\n  - {n_m: 1, e_m: 0, h_m: 10}\n";

FlightConfig Read(const std::string& text) {
  const config::MissionFile m =
      config::ReadMissionFile(config::YamlView::LoadString(text, "m.yaml"));
  EXPECT_EQ(m.flights.size(), 1u);
  return m.flights.front();
}

// A vehicle mapping: the IRIS of Table 3.1 with its mass replaced.
std::string VehicleWithMass(double mass_kg) {
  return "vehicle: {name: v, mass_kg: " + std::to_string(mass_kg) +
         ", g_mps2: 9.81, ixx_kgm2: 4.856e-3, iyy_kgm2: 4.856e-3, izz_kgm2: 8.801e-3, "
         "ixz_kgm2: 2.428e-4, i_r_kgm2: 8.801e-5, k_t_ns2: 1.733e-5, b_nms2: 1.140e-7, "
         "l_phi_f_m: 0.222, l_phi_b_m: 0.206, l_theta_f_m: 0.130, l_theta_b_m: 0.136, "
         "k_s_kg_per_m: 0.25, k_u_kg_per_m: 0.25, k_m_per_s: 20, omega_min_radps: 0, "
         "omega_max_radps: 750}\n";
}

TEST(ControllerModel, DefaultsToTheFlownVehicleWithoutItsPayload) {
  const FlightConfig f =
      Read(VehicleWithMass(1.1) + "payload: {mass_kg: 0.5}\n" + std::string(kWaypoint));
  EXPECT_EQ(f.controller_model.mass_kg, 1.1);
  EXPECT_EQ(f.plant.mass_kg, 1.1);
  ASSERT_TRUE(f.payload.has_value());
  EXPECT_EQ(f.payload->mass_kg, 0.5);
}

TEST(ControllerModel, ANamedVehicleOrKeysAndFactorsOverTheFlownVehicle) {
  // A name: that vehicle, whatever is flown.
  const FlightConfig named =
      Read(VehicleWithMass(1.1) + "controller: {model: iris}\n" + std::string(kWaypoint));
  EXPECT_EQ(named.controller_model.mass_kg, vehicle::IrisTable31().mass_kg);
  EXPECT_EQ(named.plant.mass_kg, 1.1);

  // Keys: those values, every other the flown vehicle's; factors multiply after the keys.
  const FlightConfig keyed = Read(VehicleWithMass(1.1) +
                                  "controller: {model: {mass_kg: 1.5, k_s_kg_per_m: 0.3, "
                                  "mass_factor: 2, inertia_factor: 1.3, drag_factor: 0.5}}\n" +
                                  std::string(kWaypoint));
  const vehicle::QuadrotorParams iris = vehicle::IrisTable31();
  const vehicle::QuadrotorParams& m = keyed.controller_model;
  EXPECT_EQ(m.mass_kg, 3.0);
  EXPECT_EQ(m.ixx_kgm2, iris.ixx_kgm2 * 1.3);
  EXPECT_EQ(m.iyy_kgm2, iris.iyy_kgm2 * 1.3);
  EXPECT_EQ(m.izz_kgm2, iris.izz_kgm2 * 1.3);
  EXPECT_EQ(m.ixz_kgm2, iris.ixz_kgm2 * 1.3);
  EXPECT_EQ(m.i_r_kgm2, iris.i_r_kgm2);  // the rotors' inertia is not the body's
  EXPECT_EQ(m.k_s_kg_per_m, 0.3 * 0.5);
  EXPECT_EQ(m.k_u_kg_per_m, 0.25 * 0.5);
  EXPECT_EQ(m.k_t_ns2, iris.k_t_ns2);
  EXPECT_EQ(keyed.plant.mass_kg, 1.1);  // the flown vehicle is untouched
  EXPECT_EQ(keyed.plant.ixx_kgm2, iris.ixx_kgm2);
}

TEST(ControllerModel, BrokenModelsAreLocatedAndPrecise) {
  struct Case {
    std::string model, expect_a, expect_b;
  };
  const Case cases[] = {
      {"{mass_kg: -1}", "m.yaml:1:46: controller.model.mass_kg", "[kg]"},
      {"{mass_factor: 0}", "controller.model.mass_factor", "0 < value <= 10"},
      {"{drag_factor: 11}", "controller.model.drag_factor", "0 < value <= 10"},
      {"{mass: 1}", "controller.model", "did you mean 'mass_kg'"},
      {"{payload: {mass_kg: 1}}", "controller.model", "payload"},
      {"{ixz_kgm2: 1}", "controller.model.ixz_kgm2", "ixz_kgm2"},
      {"hummingbird", "controller.model", "iris"},
      {"[1, 2]", "controller.model", "mapping"},
  };
  for (const Case& c : cases) {
    const std::string text =
        "controller: {type: arc-lmi, model: " + c.model + "}\n" + std::string(kWaypoint);
    const std::string e = ErrorOf(text);
    ASSERT_FALSE(e.empty()) << "accepted:\n" << text;
    EXPECT_NE(e.find(c.expect_a), std::string::npos) << e << "\n--- for:\n" << text;
    EXPECT_NE(e.find(c.expect_b), std::string::npos) << e << "\n--- for:\n" << text;
  }
}

// Every registered controller is built from the model, not from the flown vehicle: what it was
// told about the mass (its design summary) is the model's, and summary.json names the model.
TEST(ControllerModel, EveryControllerIsBuiltForTheModelAndTheSummarySaysWhich) {
  for (const std::string& name : controllers::ControllerNames()) {
    SCOPED_TRACE(name);
    FlightConfig f = Read("controller: {type: " + name +
                          ", model: {mass_factor: 1.1}}\n"
                          "simulation: {duration_s: 0.5}\n" +
                          std::string(kWaypoint));
    const double model_mass_kg = vehicle::IrisTable31().mass_kg * 1.1;
    EXPECT_EQ(f.controller_model.mass_kg, model_mass_kg);
    const FlightResult r = FlyMission(f);
    EXPECT_EQ(r.metrics.status, FlightStatus::kOk) << r.metrics.reason;
    const nlohmann::json j = SummaryJson(r);
    ASSERT_TRUE(j.contains("controller_model"));
    EXPECT_EQ(j["controller_model"]["mass_kg"].get<double>(), model_mass_kg);
    EXPECT_EQ(j["controller_model"]["ixx_kgm2"].get<double>(), vehicle::IrisTable31().ixx_kgm2);
    EXPECT_EQ(j["controller_model"]["omega_max_radps"].get<double>(), f.plant.omega_max_radps);
    // "say in each summary what each controller was told about the mass"
    ASSERT_TRUE(j["design"].contains("told")) << j["design"].dump();
    EXPECT_EQ(j["design"]["told"]["mass_kg"].get<double>(), model_mass_kg);
    EXPECT_EQ(j["true_mass_final_kg"].get<double>(), vehicle::IrisTable31().mass_kg);
  }
}

/// The shipped delivery with `controller.model` set to `model` (a flow mapping).
std::string DeliveryWithModel(const std::string& model) {
  std::string text = arclmi::testing::ReadText(std::filesystem::path(ARCLMI_SOURCE_DIR) /
                                               "scenarios" / "package-delivery.yaml");
  const std::string key = "  type: arc-lmi ";
  const std::size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos);
  text.insert(at, "  model: " + model + "\n");
  return text;
}

// The projection boxes follow the model (issue 10 item 5): a model or a flown vehicle 30 %
// lighter than Table 3.1 flies (the fixed 1.2 .. 2.0 kg box made both exit 5, "internal error").
TEST(ControllerModel, ALighterModelOrVehicleFlies) {
  const FlightConfig light_model = Read(DeliveryWithModel("{mass_factor: 0.7}"));
  EXPECT_NEAR(light_model.controller_model.mass_kg, 0.7 * 1.282, 1e-12);
  const FlightResult a = FlyMission(light_model);
  EXPECT_TRUE(a.metrics.completed) << a.metrics.reason;
  const FlightResult b = FlyMission(Read(VehicleWithMass(0.9) + std::string(kWaypoint)));
  EXPECT_EQ(b.metrics.status, FlightStatus::kOk) << b.metrics.reason;
  EXPECT_TRUE(b.metrics.completed) << b.metrics.reason;
}

// The mismatch criterion: the delivery flown with the vehicle's mass, inertia and drag
// 30 % off the controller's model, both ways (the vehicle 1.3 x and 0.7 x the model: model
// factors 1/1.3 and 1/0.7), completes within 0.1 m. Measured 0.044 and 0.056 m (the 0.5 kg
// package on top: the vehicle is 1.81 x the 1/1.3 model until the drop, above the 1.56 mass
// bound, so the mass estimate sits on its bound; with 1/0.7 it ends on its lower bound, 1.34 x
// the true 1.282 kg).
TEST(ControllerModel, DeliveryCompletesWithTheModelThirtyPercentOff) {
  for (const double vehicle_over_model : {1.3, 0.7}) {
    SCOPED_TRACE(vehicle_over_model);
    const std::string f = std::to_string(1.0 / vehicle_over_model);
    const FlightResult r = FlyMission(Read(DeliveryWithModel(
        "{mass_factor: " + f + ", inertia_factor: " + f + ", drag_factor: " + f + "}")));
    EXPECT_NEAR(r.config.controller_model.mass_kg, 1.282 / vehicle_over_model, 1e-5);
    EXPECT_TRUE(r.metrics.completed) << r.metrics.reason;
    EXPECT_LT(r.metrics.max_position_error_m, 0.1);
  }
}

// A declared box wider than errata 9's closed form of rho allows (-30 % .. +60 % of the model's
// mass; refused before as "mass_max_kg / mass_min_kg - 1 < 0.9") flies with the general robust
// bound: the vehicle 0.7 x the model is inside it, so the mass estimate ends at the true 1.282 kg
// (the default box, down to 0.936 x the model's 1.831 kg, holds it on 1.714 kg). Measured 0.029 m.
TEST(ControllerModel, AWideDeclaredMassBoxFliesAndHoldsTheTrueMass) {
  const std::string f = std::to_string(1.0 / 0.7);
  std::string text = DeliveryWithModel("{mass_factor: " + f + ", inertia_factor: " + f +
                                       ", drag_factor: " + f + "}");
  const std::string from = "altitude: {gamma_c_m: 5}";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(),
               "altitude: {gamma_c_m: 5, mass_min_ratio: 0.7, mass_max_ratio: 1.6}");
  const FlightResult r = FlyMission(Read(text));
  EXPECT_TRUE(r.metrics.completed) << r.metrics.reason;
  EXPECT_LT(r.metrics.max_position_error_m, 0.1);
  EXPECT_NEAR(r.metrics.mass_estimate_final_kg, 1.282, 0.05);
}

}  // namespace
}  // namespace arclmi::scenario
