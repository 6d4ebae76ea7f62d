// Cascaded INDI behind the controller seam.

#include "arclmi/controllers/indi/indi_flight_controller.hpp"

#include <limits>
#include <memory>
#include <string>

#include "arclmi/controllers/design_binding.hpp"

namespace arclmi::controllers::indi {

namespace {

using Binding = DesignBinding<IndiConfig>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ValueRange kPositive{0.0, kInf, true, false};

std::vector<Binding> MakeBindings() {
  std::vector<Binding> b;
  const char* pos_axis[3] = {"north", "east", "down"};
  const char* att_axis[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const std::string p = pos_axis[i], a = att_axis[i];
    b.push_back({{"position", "k_p_" + p + "_per_s2", "1/s^2", "K_p, " + p, 0.0, kPositive},
                 [i](IndiConfig& c) -> double& { return c.k_position_per_s2(i); }});
    b.push_back({{"position", "k_v_" + p + "_per_s", "1/s", "K_v, " + p, 0.0, kPositive},
                 [i](IndiConfig& c) -> double& { return c.k_velocity_per_s(i); }});
    b.push_back({{"attitude", "k_eta_" + a + "_per_s", "1/s",
                  "K_eta (rate per attitude error), " + a, 0.0, kPositive},
                 [i](IndiConfig& c) -> double& { return c.k_attitude_per_s(i); }});
    b.push_back({{"attitude", "k_w_" + a + "_per_s", "1/s",
                  "K_w (angular acceleration per rate error), " + a, 0.0, kPositive},
                 [i](IndiConfig& c) -> double& { return c.k_rate_per_s(i); }});
  }
  b.push_back(
      {{"filter", "cutoff_hz", "Hz", "cut-off of the matched Butterworth filter", 0.0, kPositive},
       [](IndiConfig& c) -> double& { return c.filter_cutoff_hz; }});
  b.push_back(
      {{"envelope", "max_tilt_rad", "rad", "limit on the commanded roll and pitch", 0.0, kPositive},
       [](IndiConfig& c) -> double& { return c.max_tilt_rad; }});
  b.push_back(
      {{"envelope", "max_rate_radps", "rad/s", "bound on the rate reference", 0.0, kPositive},
       [](IndiConfig& c) -> double& { return c.max_rate_radps; }});
  return WithDefaults(std::move(b), IndiConfig{});
}

const std::vector<Binding>& Bindings() {
  static const std::vector<Binding> kBindings = MakeBindings();
  return kBindings;
}

std::vector<TelemetryColumn> Columns() {
  return {
      {"thrust_filtered_newton", "T_f: thrust of the filtered measured rotor speeds"},
      {"accel_filtered_n_mps2", "a_f: filtered measured acceleration, N"},
      {"accel_filtered_e_mps2", "a_f, E"},
      {"accel_filtered_d_mps2", "a_f, D"},
      {"tilt_limited", "1 while the commanded roll or pitch is limited"},
  };
}

DesignSummary Summary(const IndiConfig& c, const vehicle::QuadrotorParams& m) {
  DesignSummary s;
  const Eigen::Vector3d J = m.InertiaMatrix().diagonal();
  auto v = [](const Eigen::Vector3d& x) { return nlohmann::json{x(0), x(1), x(2)}; };
  s.details["told"] = {{"mass_kg", m.mass_kg},
                       {"inertia_kgm2", v(J)},
                       {"mass",
                        "the nominal mass only in the thrust effectiveness 1/m of the outer "
                        "increment; the measured specific force carries the rest"}};
  s.details["gains"] = {{"k_position_per_s2", v(c.k_position_per_s2)},
                        {"k_velocity_per_s", v(c.k_velocity_per_s)},
                        {"k_attitude_per_s", v(c.k_attitude_per_s)},
                        {"k_rate_per_s", v(c.k_rate_per_s)}};
  s.details["filter_cutoff_hz"] = c.filter_cutoff_hz;
  s.details["accel_increment_limit_mps2"] = v(c.accel_increment_limit_mps2);
  s.details["max_rate_radps"] = c.max_rate_radps;
  s.details["max_tilt_rad"] = c.max_tilt_rad;
  return s;
}

}  // namespace

const std::vector<DesignValueSpec>& DesignValueSchema() {
  static const std::vector<DesignValueSpec> kSchema = SchemaOf(Bindings());
  return kSchema;
}

IndiConfig ConfigFromDesignValues(const DesignValues& values) {
  const IndiConfig c = ApplyDesignValues(IndiConfig{}, Bindings(), values);
  c.Validate();
  return c;
}

IndiFlightController::IndiFlightController(const IndiConfig& config,
                                           const vehicle::QuadrotorParams& model, double period_s)
    : BaselineController(model, period_s, Columns()),
      config_(config),
      model_(model),
      law_(config, model) {
  SetDesign(Summary(config_, model_));
}

BaselineController::LawOutput IndiFlightController::Step(const control::VehicleState& state,
                                                         const Reference& reference,
                                                         std::span<double> t) {
  const IndiOutput o = law_.Update(state, reference, period_s());
  t[0] = o.thrust_filtered_newton;
  for (std::size_t i = 0; i < 3; ++i) t[1 + i] = o.accel_filtered_N_mps2(static_cast<int>(i));
  t[4] = o.tilt_limited ? 1.0 : 0.0;
  return {o.thrust_newton, o.torque_B_Nm, o.euler_cmd_rad};
}

void IndiFlightController::ResetLaw() { law_ = IndiController(config_, model_); }

ControllerEntry RegistryEntry() {
  ControllerEntry e;
  e.name = "indi";
  e.description =
      "cascaded incremental nonlinear dynamic inversion (Smeur, Chu, de Croon 2016, 2018): "
      "incremental attitude and specific-force loops, matched filters";
  e.design_values = DesignValueSchema();
  e.check = [](const DesignValues& v) { (void)ConfigFromDesignValues(v); };
  e.make = [](const vehicle::QuadrotorParams& model, const DesignValues& values,
              double period_s) -> std::unique_ptr<FlightController> {
    return std::make_unique<IndiFlightController>(ConfigFromDesignValues(values), model, period_s);
  };
  return e;
}

}  // namespace arclmi::controllers::indi
