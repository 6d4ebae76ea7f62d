// The part every baseline controller shares behind the seam.

#include "arclmi/controllers/baseline_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace arclmi::controllers {

namespace {

bool AllFinite(const Measurement& m, const Reference& r) {
  return m.p_N_m.allFinite() && m.v_N_mps.allFinite() && m.euler_rad.allFinite() &&
         m.w_B_radps.allFinite() && m.omega_radps.allFinite() &&
         m.specific_force_B_mps2.allFinite() && r.p_d_N_m.allFinite() && r.v_d_N_mps.allFinite() &&
         r.a_d_N_mps2.allFinite() && std::isfinite(r.psi_d_rad) && std::isfinite(r.psi_dot_d_radps);
}

}  // namespace

control::VehicleState ToVehicleState(const Measurement& m) {
  control::VehicleState s;
  s.p_N_m = m.p_N_m;
  s.v_N_mps = m.v_N_mps;
  s.q_NB = m.q_NB;
  s.w_B_radps = m.w_B_radps;
  s.omega_radps = m.omega_radps;
  s.specific_force_B_mps2 = m.specific_force_B_mps2;
  return s;
}

BaselineController::BaselineController(const vehicle::QuadrotorParams& model, double period_s,
                                       std::vector<TelemetryColumn> columns)
    : FlightController(period_s),
      allocation_model_(allocation::MakeAllocationModel(model)),
      columns_(std::move(columns)),
      telemetry_(columns_.size(), 0.0) {
  // The fallback before any valid step: the hover trim of the model.
  hover_.thrust_newton = model.mass_kg * model.g_mps2;
  hover_.allocation =
      allocation::Allocate(hover_.thrust_newton, Eigen::Vector3d::Zero(), allocation_model_);
  hover_.valid = false;
  last_ = hover_;
  telemetry_initial_ = telemetry_;
}

Command BaselineController::Update(const Measurement& m, const Reference& r) {
  if (!AllFinite(m, r)) {
    Command c = last_;
    c.valid = false;
    return c;
  }
  const LawOutput out = Step(ToVehicleState(m), r, telemetry_);
  if (!std::isfinite(out.thrust_newton) || !out.torque_B_Nm.allFinite()) {
    Command c = last_;
    c.valid = false;
    return c;
  }
  Command c;
  c.thrust_newton = out.thrust_newton;
  c.torque_B_Nm = out.torque_B_Nm;
  c.euler_cmd_rad = out.euler_cmd_rad;
  c.allocation = allocation::Allocate(out.thrust_newton, out.torque_B_Nm, allocation_model_);
  c.valid = true;
  Allocated(c.allocation);
  last_ = c;
  return c;
}

void BaselineController::Reset() {
  ResetLaw();
  telemetry_ = telemetry_initial_;
  last_ = hover_;
}

void BaselineController::SetInitialTelemetry(std::span<const double> values) {
  if (values.size() != telemetry_.size()) {
    throw std::invalid_argument(
        "BaselineController::SetInitialTelemetry: " + std::to_string(values.size()) +
        " values for " + std::to_string(telemetry_.size()) + " columns");
  }
  telemetry_.assign(values.begin(), values.end());
  telemetry_initial_ = telemetry_;
}

void BaselineController::Telemetry(std::span<double> values) const {
  if (values.size() != telemetry_.size()) {
    throw std::invalid_argument("BaselineController::Telemetry: " + std::to_string(values.size()) +
                                " values for " + std::to_string(telemetry_.size()) + " columns");
  }
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = telemetry_[i];
}

}  // namespace arclmi::controllers
