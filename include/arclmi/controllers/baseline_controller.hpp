#pragma once
/// @file
/// What the baseline controllers (px4, se3, se3-i, indi) share behind the controller seam: the
/// measurement as their laws read it (control::VehicleState), the finiteness test and the hover
/// fallback, the one shared allocation, the telemetry buffer. A baseline implements Step() (its
/// law: thrust, torques, attitude setpoint and its telemetry values) and ResetLaw().

#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "arclmi/allocation/allocation.hpp"
#include "arclmi/control/vehicle_state.hpp"
#include "arclmi/controllers/flight_controller.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::controllers {

/// The measurement as the baselines' laws read it.
[[nodiscard]] control::VehicleState ToVehicleState(const Measurement& m);

class BaselineController : public FlightController {
 public:
  [[nodiscard]] Command Update(const Measurement& measurement, const Reference& reference) final;
  void Reset() final;
  [[nodiscard]] const DesignSummary& design() const final { return design_; }
  [[nodiscard]] const std::vector<TelemetryColumn>& telemetry_columns() const final {
    return columns_;
  }
  void Telemetry(std::span<double> values) const final;

 protected:
  /// What a law returns at one step.
  struct LawOutput {
    double thrust_newton = 0.0;
    Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();
    Eigen::Vector3d euler_cmd_rad = Eigen::Vector3d::Zero();  ///< [rad] attitude setpoint (ZYX)
  };
  /// model: the vehicle the law believes it flies (with the plant's rotor limits); the columns
  /// of Telemetry().
  BaselineController(const vehicle::QuadrotorParams& model, double period_s,
                     std::vector<TelemetryColumn> columns);

  /// One step of the law over period_s(); writes its telemetry values (one per column, in
  /// order) into `telemetry`. Called only with finite inputs. Must not allocate.
  virtual LawOutput Step(const control::VehicleState& state, const Reference& reference,
                         std::span<double> telemetry) = 0;
  /// What the allocation made of the last step's wrench (PX4's rate integrators read it).
  virtual void Allocated(const allocation::Allocation& /*allocation*/) {}
  /// Back to the law's initial state.
  virtual void ResetLaw() = 0;
  /// The telemetry before the first step (and after Reset()); zeros unless set.
  void SetInitialTelemetry(std::span<const double> values);
  /// The design summary (the law's gains and what it was told), set once by the constructor.
  void SetDesign(DesignSummary design) { design_ = std::move(design); }

 private:
  allocation::AllocationModel allocation_model_;
  std::vector<TelemetryColumn> columns_;
  DesignSummary design_;
  std::vector<double> telemetry_;
  std::vector<double> telemetry_initial_;
  Command hover_;
  Command last_;
};

}  // namespace arclmi::controllers
