// The SE(3) controller behind the controller seam.

#include "arclmi/controllers/se3/se3_flight_controller.hpp"

#include <limits>
#include <memory>
#include <string>

#include "arclmi/control/attitude_geometry.hpp"
#include "arclmi/controllers/design_binding.hpp"

namespace arclmi::controllers::se3 {

namespace {

using Binding = DesignBinding<Se3Config>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ValueRange kPositive{0.0, kInf, true, false};
constexpr ValueRange kNonNegative{0.0, kInf, false, false};

std::vector<Binding> MakeBindings(bool integral) {
  std::vector<Binding> b;
  const char* pos_axis[3] = {"north", "east", "down"};
  const char* att_axis[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    const std::string p = pos_axis[i], a = att_axis[i];
    b.push_back({{"position", "k_x_" + p + "_per_s2", "1/s^2", "k_x / m, " + p, 0.0, kPositive},
                 [i](Se3Config& c) -> double& { return c.k_x_per_s2(i); }});
    b.push_back({{"position", "k_v_" + p + "_per_s", "1/s", "k_v / m, " + p, 0.0, kPositive},
                 [i](Se3Config& c) -> double& { return c.k_v_per_s(i); }});
    if (integral) {
      b.push_back(
          {{"integral", "k_i_" + p + "_per_s3", "1/s^3", "k_i / m, " + p, 0.0, kNonNegative},
           [i](Se3Config& c) -> double& { return c.k_i_per_s3(i); }});
    }
    b.push_back({{"attitude", "k_r_" + a + "_per_s2", "1/s^2", "k_R / J, " + a, 0.0, kPositive},
                 [i](Se3Config& c) -> double& { return c.k_r_per_s2(i); }});
    b.push_back({{"attitude", "k_w_" + a + "_per_s", "1/s", "k_W / J, " + a, 0.0, kPositive},
                 [i](Se3Config& c) -> double& { return c.k_w_per_s(i); }});
  }
  if (integral) {
    b.push_back(
        {{"integral", "limit_mps2", "m/s^2", "bound on |k_i e_i| / m per axis", 0.0, kPositive},
         [](Se3Config& c) -> double& { return c.integral_limit_mps2; }});
  }
  b.push_back(
      {{"envelope", "max_tilt_rad", "rad", "largest tilt of b3_d (pi: none)", 0.0, kPositive},
       [](Se3Config& c) -> double& { return c.max_tilt_rad; }});
  return WithDefaults(std::move(b), integral ? DefaultSe3IntegralConfig() : DefaultSe3Config());
}

const std::vector<Binding>& Bindings(bool integral) {
  static const std::vector<Binding> kPlain = MakeBindings(false);
  static const std::vector<Binding> kIntegral = MakeBindings(true);
  return integral ? kIntegral : kPlain;
}

std::vector<TelemetryColumn> Columns(bool integral) {
  std::vector<TelemetryColumn> c = {
      {"attitude_error_psi", "Lee's attitude error function tr(I - R_d^T R) / 2"},
      {"tilt_limited", "1 while the tilt envelope turns b3_d"},
  };
  if (integral) {
    c.push_back({"integral_n_mps2", "k_i e_i / m, N"});
    c.push_back({"integral_e_mps2", "k_i e_i / m, E"});
    c.push_back({"integral_d_mps2", "k_i e_i / m, D"});
  }
  return c;
}

DesignSummary Summary(const Se3Config& c, const vehicle::QuadrotorParams& m) {
  DesignSummary s;
  const Eigen::Vector3d J = m.InertiaMatrix().diagonal();
  s.details["told"] = {
      {"mass_kg", m.mass_kg},
      {"inertia_kgm2", {J(0), J(1), J(2)}},
      {"mass", c.integral ? "the nominal mass in m g e3 and m a_d; the position integral "
                            "absorbs a weight error"
                          : "the nominal mass in m g e3 and m a_d, fixed: a weight error "
                            "leaves a vertical offset"}};
  auto v = [](const Eigen::Vector3d& x) { return nlohmann::json{x(0), x(1), x(2)}; };
  s.details["gains"] = {{"k_x_N_per_m", v(m.mass_kg * c.k_x_per_s2)},
                        {"k_v_Ns_per_m", v(m.mass_kg * c.k_v_per_s)},
                        {"k_R_Nm", v(J.cwiseProduct(c.k_r_per_s2))},
                        {"k_W_Nms", v(J.cwiseProduct(c.k_w_per_s))}};
  if (c.integral) {
    s.details["gains"]["k_i_N_per_ms"] = v(m.mass_kg * c.k_i_per_s3);
    s.details["gains"]["integral_limit_mps2"] = c.integral_limit_mps2;
  }
  s.details["max_tilt_rad"] = c.max_tilt_rad;
  return s;
}

ControllerEntry Entry(bool integral) {
  ControllerEntry e;
  e.name = integral ? "se3-i" : "se3";
  e.description = integral ? "Lee's geometric SE(3) tracking controller with the position "
                             "integral of Goodarzi, Lee and Lee (2013)"
                           : "Lee, Leok and McClamroch's geometric tracking controller on SE(3) "
                             "(2010), gains matched to ARC-LMI's linear design";
  e.design_values = DesignValueSchema(integral);
  e.check = [integral](const DesignValues& v) { (void)ConfigFromDesignValues(integral, v); };
  e.make = [integral](const vehicle::QuadrotorParams& model, const DesignValues& values,
                      double period_s) -> std::unique_ptr<FlightController> {
    return std::make_unique<Se3FlightController>(ConfigFromDesignValues(integral, values), model,
                                                 period_s);
  };
  return e;
}

}  // namespace

const std::vector<DesignValueSpec>& DesignValueSchema(bool integral) {
  static const std::vector<DesignValueSpec> kPlain = SchemaOf(Bindings(false));
  static const std::vector<DesignValueSpec> kIntegral = SchemaOf(Bindings(true));
  return integral ? kIntegral : kPlain;
}

Se3Config ConfigFromDesignValues(bool integral, const DesignValues& values) {
  const Se3Config c = ApplyDesignValues(integral ? DefaultSe3IntegralConfig() : DefaultSe3Config(),
                                        Bindings(integral), values);
  c.Validate();
  return c;
}

Se3FlightController::Se3FlightController(const Se3Config& config,
                                         const vehicle::QuadrotorParams& model, double period_s)
    : BaselineController(model, period_s, Columns(config.integral)),
      config_(config),
      model_(model),
      law_(config, model) {
  SetDesign(Summary(config_, model_));
}

BaselineController::LawOutput Se3FlightController::Step(const control::VehicleState& state,
                                                        const Reference& reference,
                                                        std::span<double> t) {
  const Se3Output o = law_.Update(state, reference, period_s());
  t[0] = o.psi_error;
  t[1] = o.tilt_limited ? 1.0 : 0.0;
  if (config_.integral) {
    for (std::size_t i = 0; i < 3; ++i) t[2 + i] = o.integral_N_mps2(static_cast<int>(i));
  }
  return {o.thrust_newton, o.moment_B_Nm, control::ZyxEulerFromRotation(o.R_d_NB)};
}

void Se3FlightController::ResetLaw() { law_ = Se3Controller(config_, model_); }

std::vector<ControllerEntry> RegistryEntries() { return {Entry(false), Entry(true)}; }

}  // namespace arclmi::controllers::se3
