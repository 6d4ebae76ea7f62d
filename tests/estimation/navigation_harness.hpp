#pragma once
// Truth and bookkeeping for the navigation-filter tests: a smooth kinematic flight (a figure of
// eight with height and heading changes, the attitude a multirotor needs for its acceleration),
// stepped at 1 kHz through the sensor suite into the filter, with the true sensor errors recorded
// so that the estimation error of every state is known at the fusion horizon.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arclmi/estimation/navigation_filter.hpp"
#include "arclmi/scenario/plant_truth.hpp"
#include "arclmi/sensors/sensor_models.hpp"
#include "arclmi/sensors/sensor_specs.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"

namespace arclmi::estimation::testing {

inline constexpr double kG = 9.81;

/// p(t) = p0 + r(t) m(t), psi(t) = psi0 + r(t) Y sin(w_y t), with r a C3 ramp from 0 at t <= 0 to 1
/// at t >= ramp_s: at rest before t = 0 (the alignment), then flying.
struct KinematicFlight {
  Eigen::Vector3d p0 = Eigen::Vector3d(0.0, 0.0, -10.0);
  Eigen::Vector3d amplitude_m = Eigen::Vector3d(4.0, 3.0, 1.0);
  double omega_radps = 0.3;  // N at w, E at 2 w, D at 1.3 w
  double psi0_rad = 0.3;
  double yaw_amplitude_rad = 0.8;
  double yaw_omega_radps = 0.2;
  double ramp_s = 5.0;
  bool hover = false;  // true: stay at rest (p0, psi0) for ever

  // The ramp and its first three derivatives.
  void Ramp(double t, double r[4]) const {
    if (hover || t <= 0.0) {
      r[0] = r[1] = r[2] = r[3] = 0.0;
      return;
    }
    if (t >= ramp_s) {
      r[0] = 1.0;
      r[1] = r[2] = r[3] = 0.0;
      return;
    }
    const double T = ramp_s, x = t / T;
    // 35 x^4 - 84 x^5 + 70 x^6 - 20 x^7.
    r[0] = x * x * x * x * (35.0 - 84.0 * x + 70.0 * x * x - 20.0 * x * x * x);
    r[1] = x * x * x * (140.0 - 420.0 * x + 420.0 * x * x - 140.0 * x * x * x) / T;
    r[2] = x * x * (420.0 - 1680.0 * x + 2100.0 * x * x - 840.0 * x * x * x) / (T * T);
    r[3] = x * (840.0 - 5040.0 * x + 8400.0 * x * x - 4200.0 * x * x * x) / (T * T * T);
  }
  // m(t) and its derivatives, component-wise.
  void Motion(double t, Eigen::Vector3d m[3]) const {
    const Eigen::Vector3d w(omega_radps, 2.0 * omega_radps, 1.3 * omega_radps);
    for (int i = 0; i < 3; ++i) {
      const double a = amplitude_m(i), s = std::sin(w(i) * t), c = std::cos(w(i) * t);
      m[0](i) = a * s;
      m[1](i) = a * w(i) * c;
      m[2](i) = -a * w(i) * w(i) * s;
    }
  }
  void Kinematics(double t, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a,
                  double* psi) const {
    double r[4];
    Ramp(t, r);
    Eigen::Vector3d m[3];
    Motion(t, m);
    *p = p0 + r[0] * m[0];
    *v = r[1] * m[0] + r[0] * m[1];
    *a = r[2] * m[0] + 2.0 * r[1] * m[1] + r[0] * m[2];
    *psi = psi0_rad + r[0] * yaw_amplitude_rad * std::sin(yaw_omega_radps * t);
  }
  // The attitude that points the thrust along -(a - g e3) with heading psi.
  Eigen::Matrix3d Attitude(double t) const {
    Eigen::Vector3d p, v, a;
    double psi = 0.0;
    Kinematics(t, &p, &v, &a, &psi);
    const Eigen::Vector3d f = a - Eigen::Vector3d(0.0, 0.0, kG);
    const Eigen::Vector3d z = -f.normalized();
    const Eigen::Vector3d xc(std::cos(psi), std::sin(psi), 0.0);
    const Eigen::Vector3d y = z.cross(xc).normalized();
    Eigen::Matrix3d R;
    R.col(0) = y.cross(z);
    R.col(1) = y;
    R.col(2) = z;
    return R;
  }
  sensors::TruthSample Truth(double t) const {
    sensors::TruthSample s;
    s.t_s = t;
    Eigen::Vector3d a;
    double psi = 0.0;
    Kinematics(t, &s.p_N_m, &s.v_N_mps, &a, &psi);
    const Eigen::Matrix3d R = Attitude(t);
    s.q_NB = Eigen::Quaterniond(R);
    // [w]x = R^T R_dot (central difference).
    const double h = 1e-5;
    const Eigen::Matrix3d W = R.transpose() * (Attitude(t + h) - Attitude(t - h)) / (2.0 * h);
    s.w_B_radps = Eigen::Vector3d(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
                                  0.5 * (W(1, 0) - W(0, 1)));
    s.f_B_mps2 = R.transpose() * (a - Eigen::Vector3d(0.0, 0.0, kG));
    return s;
  }
};

/// The true values of the filter's bias states at one instant.
struct TrueErrors {
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  double baro_offset_pa = 0.0;
  Eigen::Vector3d gps_error_m = Eigen::Vector3d::Zero();
};

/// Flies `flight` from t0_s (the start of the alignment) to t1_s at dt_s, recording the true
/// sensor errors at every step; calls on_step(t, truth, readings) after the filter took the step.
struct Harness {
  KinematicFlight flight;
  sensors::SensorSuiteSpec spec;
  FilterConfig config;
  double t0_s = -5.0;
  double dt_s = 1e-3;
  std::vector<TrueErrors> history;

  Harness(const sensors::SensorSuiteSpec& s, const KinematicFlight& f) : flight(f), spec(s) {
    config = FilterConfigForSensors(spec, kG, flight.p0);
    config.alignment_s = 5.0;
  }

  template <class OnStep>
  void Run(NavigationFilter& filter, sensors::SensorSuite& suite, double t1_s, OnStep&& on_step) {
    const auto n = static_cast<std::int64_t>(std::llround((t1_s - t0_s) / dt_s));
    history.clear();
    history.reserve(static_cast<std::size_t>(n) + 1);
    for (std::int64_t k = 0; k <= n; ++k) {
      const double t = t0_s + static_cast<double>(k) * dt_s;
      const sensors::TruthSample truth = flight.Truth(t);
      sensors::SensorReadings r;
      suite.Step(truth, &r);
      history.push_back(
          {suite.GyroBias(), suite.AccelBias(), suite.BaroOffsetPa(), suite.GpsPositionError()});
      on_step(t, truth, r);
      filter.Add(r);
    }
  }

  [[nodiscard]] const TrueErrors& ErrorsAt(double t_s) const {
    const auto k = static_cast<std::size_t>(std::llround((t_s - t0_s) / dt_s));
    return history.at(std::min(k, history.size() - 1));
  }

  /// The true error x_true - x_hat of every state at the filter's horizon.
  [[nodiscard]] ErrorVector ErrorAtHorizon(const NavigationFilter& filter) const {
    const DelayedState d = filter.Delayed();
    const sensors::TruthSample truth = flight.Truth(d.t_s);
    const TrueErrors& e = ErrorsAt(d.t_s);
    ErrorVector x;
    namespace ei = error_index;
    x.segment<3>(ei::kPosition) = truth.p_N_m - d.p_N_m;
    x.segment<3>(ei::kVelocity) = truth.v_N_mps - d.v_N_mps;
    x.segment<3>(ei::kAttitude) = AttitudeErrorNed(truth.q_NB, d.q_NB);
    x.segment<3>(ei::kGyroBias) = e.gyro_bias - d.gyro_bias_radps;
    x.segment<3>(ei::kAccelBias) = e.accel_bias - d.accel_bias_mps2;
    // The filter's barometric height is ISA altitude - home - datum = h + b_h.
    const double h = -truth.p_N_m.z();
    const double home = spec.baro.home_altitude_msl_m;
    const double b_h_true =
        sensors::IsaAltitudeM(sensors::IsaPressurePa(home + h) + e.baro_offset_pa) - home -
        d.baro_datum_m - h;
    x(ei::kBaroBias) = b_h_true - d.baro_bias_m;
    x.segment<3>(ei::kGpsBias) = e.gps_error_m - d.gps_bias_m;
    return x;
  }
};

// What the sensors see of a plant state in the air `v_wind_N`: the flights' own sampling.
using scenario::TruthOf;

/// Normalised estimation error squared e^T P^-1 e.
inline double Nees(const ErrorVector& e, const ErrorCovariance& P) {
  return e.dot(P.ldlt().solve(e));
}

}  // namespace arclmi::estimation::testing
