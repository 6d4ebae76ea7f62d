// PX4's cascade behind the controller seam: schema, telemetry, design summary, registry entry.

#include "arclmi/controllers/px4/px4_controller.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "arclmi/control/attitude_geometry.hpp"
#include "arclmi/controllers/design_binding.hpp"

namespace arclmi::controllers::px4 {

namespace {

using Binding = DesignBinding<Px4Params>;
using Field = std::function<double&(Px4Params&)>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ValueRange kNonNegative{0.0, kInf, false, false};
constexpr ValueRange kPositive{0.0, kInf, true, false};

/// One binding; the ranges here only exclude the meaningless, Px4Params::Validate() holds PX4's.
Binding Bind(std::string section, std::string key, std::string unit, std::string description,
             Field field, ValueRange range = kNonNegative) {
  return {{std::move(section), std::move(key), std::move(unit), std::move(description), 0.0, range},
          std::move(field)};
}

// mc_pos_control: the position P and velocity PID gains, the tilt limit, the hover thrust.
std::vector<Binding> PositionBindings() {
  return {
      Bind("position", "mpc_xy_p", "1/s", "MPC_XY_P: velocity per horizontal position error",
           [](Px4Params& p) -> double& { return p.mpc_xy_p; }),
      Bind("position", "mpc_z_p", "1/s", "MPC_Z_P: velocity per vertical position error",
           [](Px4Params& p) -> double& { return p.mpc_z_p; }),
      Bind("position", "mpc_xy_vel_p_acc", "1/s", "MPC_XY_VEL_P_ACC: horizontal velocity P",
           [](Px4Params& p) -> double& { return p.mpc_xy_vel_p_acc; }),
      Bind("position", "mpc_xy_vel_i_acc", "1/s^2", "MPC_XY_VEL_I_ACC: horizontal velocity I",
           [](Px4Params& p) -> double& { return p.mpc_xy_vel_i_acc; }),
      Bind("position", "mpc_xy_vel_d_acc", "", "MPC_XY_VEL_D_ACC: horizontal velocity D",
           [](Px4Params& p) -> double& { return p.mpc_xy_vel_d_acc; }),
      Bind("position", "mpc_z_vel_p_acc", "1/s", "MPC_Z_VEL_P_ACC: vertical velocity P",
           [](Px4Params& p) -> double& { return p.mpc_z_vel_p_acc; }),
      Bind("position", "mpc_z_vel_i_acc", "1/s^2", "MPC_Z_VEL_I_ACC: vertical velocity I",
           [](Px4Params& p) -> double& { return p.mpc_z_vel_i_acc; }),
      Bind("position", "mpc_z_vel_d_acc", "", "MPC_Z_VEL_D_ACC: vertical velocity D",
           [](Px4Params& p) -> double& { return p.mpc_z_vel_d_acc; }),
      Bind(
          "position", "mpc_tiltmax_air_deg", "deg", "MPC_TILTMAX_AIR: tilt limit",
          [](Px4Params& p) -> double& { return p.mpc_tiltmax_air_deg; }, kPositive),
      Bind("position", "mpc_thr_hover", "norm",
           "MPC_THR_HOVER: hover thrust; 0 = the nominal model's m g / T_max",
           [](Px4Params& p) -> double& { return p.mpc_thr_hover; }),
  };
}

// mc_att_control's P gains, the hover-thrust estimator and the IMU filters.
std::vector<Binding> AttitudeHoverSensorBindings() {
  return {
      Bind("attitude", "mc_roll_p", "1/s", "MC_ROLL_P: roll rate per roll error",
           [](Px4Params& p) -> double& { return p.mc_roll_p; }),
      Bind("attitude", "mc_pitch_p", "1/s", "MC_PITCH_P: pitch rate per pitch error",
           [](Px4Params& p) -> double& { return p.mc_pitch_p; }),
      Bind("attitude", "mc_yaw_p", "1/s", "MC_YAW_P: yaw rate per yaw error",
           [](Px4Params& p) -> double& { return p.mc_yaw_p; }),
      Bind("attitude", "mc_yaw_weight", "", "MC_YAW_WEIGHT: yaw's share against roll and pitch",
           [](Px4Params& p) -> double& { return p.mc_yaw_weight; }),
      Bind(
          "hover_thrust", "hte_ht_noise", "norm/s", "HTE_HT_NOISE: estimator process noise",
          [](Px4Params& p) -> double& { return p.hte_ht_noise; }, kPositive),
      Bind(
          "hover_thrust", "hte_thr_range", "norm", "HTE_THR_RANGE: range around MPC_THR_HOVER",
          [](Px4Params& p) -> double& { return p.hte_thr_range; }, kPositive),
      Bind("sensors", "imu_gyro_cutoff_hz", "Hz", "IMU_GYRO_CUTOFF: rate low-pass (0 = none)",
           [](Px4Params& p) -> double& { return p.imu_gyro_cutoff_hz; }),
      Bind("sensors", "imu_dgyro_cutoff_hz", "Hz", "IMU_DGYRO_CUTOFF: D-term low-pass (0 = none)",
           [](Px4Params& p) -> double& { return p.imu_dgyro_cutoff_hz; }),
  };
}

// mc_rate_control's PID gains, appended per axis (roll, pitch, yaw).
void AppendRateBindings(std::vector<Binding>& b) {
  const char* axis[3] = {"roll", "pitch", "yaw"};
  const char* upper[3] = {"ROLL", "PITCH", "YAW"};
  for (int i = 0; i < 3; ++i) {
    const std::string a = axis[i], u = upper[i];
    b.push_back(Bind("rate", a + "_p", "norm/(rad/s)", "MC_" + u + "RATE_P",
                     [i](Px4Params& p) -> double& { return p.rate_p(i); }));
    b.push_back(Bind("rate", a + "_i", "norm/rad", "MC_" + u + "RATE_I",
                     [i](Px4Params& p) -> double& { return p.rate_i(i); }));
    b.push_back(Bind("rate", a + "_d", "norm/(rad/s^2)", "MC_" + u + "RATE_D",
                     [i](Px4Params& p) -> double& { return p.rate_d(i); }));
  }
}

std::vector<Binding> MakeBindings() {
  std::vector<Binding> b = PositionBindings();
  for (Binding& x : AttitudeHoverSensorBindings()) b.push_back(std::move(x));
  AppendRateBindings(b);
  return WithDefaults(std::move(b), Px4Params{});
}

const std::vector<Binding>& Bindings() {
  static const std::vector<Binding> kBindings = MakeBindings();
  return kBindings;
}

std::vector<TelemetryColumn> Columns() {
  return {
      {std::string(kMassEstimateColumn),
       "the mass the hover thrust in use implies, h T_max / g (MPC_THR_HOVER until the "
       "estimator is valid)"},
      {"hover_thrust_norm", "the hover thrust in use [norm]"},
      {"hover_thrust_valid", "1 once the hover-thrust estimator is valid and in use"},
      {"thrust_setpoint_norm", "collective thrust setpoint [norm]"},
      {"velocity_integral_n_mps2", "velocity PID integrator, N"},
      {"velocity_integral_e_mps2", "velocity PID integrator, E"},
      {"velocity_integral_d_mps2", "velocity PID integrator, D"},
      {"rate_integral_roll_norm", "rate PID integrator, roll [norm torque]"},
      {"rate_integral_pitch_norm", "rate PID integrator, pitch [norm torque]"},
      {"rate_integral_yaw_norm", "rate PID integrator, yaw [norm torque]"},
      {"tilt_limited", "1 while MPC_TILTMAX_AIR limits the thrust vector"},
  };
}

DesignSummary Summary(const Px4Params& p, const Px4Cascade& c, const vehicle::QuadrotorParams& m) {
  DesignSummary s;
  nlohmann::json& d = s.details;
  d["told"] = {{"mass_kg", m.mass_kg},
               {"mpc_thr_hover", c.hover_thrust_param()},
               {"hover_thrust_estimator", p.mpc_use_hte},
               {"mass",
                p.mpc_use_hte ? "the nominal mass as MPC_THR_HOVER = m g / T_max; PX4's "
                                "hover-thrust estimator learns the hover thrust in flight"
                              : "the nominal mass as MPC_THR_HOVER = m g / T_max, fixed"}};
  d["normalisation"] = {
      {"thrust_newton_per_norm", c.normalisation().thrust_newton_per_norm},
      {"torque_nm_per_norm",
       {c.normalisation().torque_nm_per_norm(0), c.normalisation().torque_nm_per_norm(1),
        c.normalisation().torque_nm_per_norm(2)}}};
  nlohmann::json params = nlohmann::json::object();
  Px4Params copy = p;
  for (const Binding& b : Bindings()) params[b.spec.Path()] = b.field(copy);
  d["parameters"] = params;
  return s;
}

}  // namespace

const std::vector<DesignValueSpec>& DesignValueSchema() {
  static const std::vector<DesignValueSpec> kSchema = SchemaOf(Bindings());
  return kSchema;
}

Px4Params ParamsFromDesignValues(const DesignValues& values) {
  const Px4Params p = ApplyDesignValues(Px4Params{}, Bindings(), values);
  p.Validate();
  return p;
}

Px4Controller::Px4Controller(const Px4Params& params, const vehicle::QuadrotorParams& model,
                             double period_s)
    : BaselineController(model, period_s, Columns()),
      params_(params),
      model_(model),
      cascade_(params, model) {
  SetDesign(Summary(params_, cascade_, model_));
  std::vector<double> initial(Columns().size(), 0.0);
  initial[0] = model.mass_kg;
  initial[1] = cascade_.hover_thrust_param();
  SetInitialTelemetry(initial);
}

BaselineController::LawOutput Px4Controller::Step(const control::VehicleState& state,
                                                  const Reference& reference, std::span<double> t) {
  const Px4Output o = cascade_.Update(state, reference, period_s());
  t[0] = o.mass_estimate_kg;
  t[1] = o.hover_thrust;
  t[2] = o.hover_thrust_valid ? 1.0 : 0.0;
  t[3] = o.thrust_norm;
  for (int i = 0; i < 3; ++i) {
    t[4 + static_cast<std::size_t>(i)] = o.vel_int_N_mps2(i);
    t[7 + static_cast<std::size_t>(i)] = o.rate_int(i);
  }
  t[10] = o.tilt_limited ? 1.0 : 0.0;
  return {o.thrust_newton, o.torque_B_Nm,
          control::ZyxEulerFromRotation(o.q_sp_NB.toRotationMatrix())};
}

void Px4Controller::Allocated(const allocation::Allocation& a) {
  cascade_.ReportAllocation(a.torque_B_Nm);
}

void Px4Controller::ResetLaw() { cascade_ = Px4Cascade(params_, model_); }

ControllerEntry RegistryEntry() {
  ControllerEntry e;
  e.name = "px4";
  e.description =
      "PX4's multicopter cascade with its default parameters: position P, velocity PID, "
      "quaternion attitude P, rate PID, hover-thrust estimator";
  e.design_values = DesignValueSchema();
  e.check = [](const DesignValues& v) { (void)ParamsFromDesignValues(v); };
  e.make = [](const vehicle::QuadrotorParams& model, const DesignValues& values,
              double period_s) -> std::unique_ptr<FlightController> {
    return std::make_unique<Px4Controller>(ParamsFromDesignValues(values), model, period_s);
  };
  return e;
}

}  // namespace arclmi::controllers::px4
