// Tests of PositionWindLaw (docs/autopilot.md "Wind in the model"): the regressor against the
// plant's drag law by finite differences, the floor, and the Delta bound on sampled states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "arclmi/controllers/arc_lmi/position_wind_law.hpp"
#include "arclmi/vehicle/quadrotor_model.hpp"
#include "arclmi/vehicle/quadrotor_params.hpp"

namespace arclmi::controllers::arc_lmi {
namespace {

/// [m/s^2] the plant's drag acceleration along N, (3.4): -k_s / m (v - w) |v - w|, from the
/// vehicle model (an implementation independent of the law's).
double PlantDragAcceleration(const vehicle::QuadrotorParams& model, double v_mps, double w_mps) {
  const Eigen::Vector3d v_rel_N(v_mps - w_mps, 0.0, 0.0);
  return vehicle::DragForceNed(v_rel_N, Eigen::Matrix3d::Identity(), model).x() / model.mass_kg;
}

vehicle::QuadrotorParams InertialDragModel() {
  vehicle::QuadrotorParams model = vehicle::IrisTable31();
  model.drag_frame = vehicle::DragFrame::kInertial;
  return model;
}

/// The defaults of PositionChannelConfig for a given state.
PositionWindLawInput LawInput(double c2_hat, double v, double v_d, double w_hat) {
  return {.v_mps = v,
          .v_d_mps = v_d,
          .w_hat_mps = w_hat,
          .c2_hat_per_m = c2_hat,
          .delta_mps2 = 0.8,
          .drag_coefficient_cover = 0.2,
          .wind_error_cover_mps = 1.0,
          .wind_sensitivity_floor_mps = 1.0};
}

TEST(PositionWindLaw, RegressorIsTheDragsSensitivityToTheWind) {
  const vehicle::QuadrotorParams model = InertialDragModel();
  const double c2 = model.k_s_kg_per_m / model.mass_kg;
  // Central differences of a quadratic are exact but for rounding: h small against |v - w|.
  constexpr double kStepMps = 1e-4;
  constexpr double kFdTol = 1e-7;  // [1/s] rounding of the drag over 2 h
  for (double v : {-9.0, -3.5, 0.0, 2.0, 7.0}) {
    for (double w_hat : {-6.0, -1.5, 0.0, 4.0, 8.5}) {
      if (std::abs(v - w_hat) < 1.5) continue;  // the floor's domain: tested below
      SCOPED_TRACE(testing::Message() << "v " << v << " w_hat " << w_hat);
      const PositionWindLawTerms t = PositionWindLaw(LawInput(c2, v, v, w_hat));
      const double fd = (PlantDragAcceleration(model, v, w_hat + kStepMps) -
                         PlantDragAcceleration(model, v, w_hat - kStepMps)) /
                        (2.0 * kStepMps);
      EXPECT_NEAR(t.phi_w_per_s, fd, kFdTol);
    }
  }
}

TEST(PositionWindLaw, KnownTermIsTheDragAtTheReferenceAirVelocity) {
  const vehicle::QuadrotorParams model = InertialDragModel();
  const double c2 = model.k_s_kg_per_m / model.mass_kg;
  constexpr double kRoundTol = 1e-12;  // [m/s^2] one product's rounding
  for (double v : {-4.0, 0.5, 6.0}) {
    for (double v_d : {-5.0, 0.0, 3.0}) {
      for (double w_hat : {-2.0, 0.0, 7.0}) {
        const PositionWindLawTerms t = PositionWindLaw(LawInput(c2, v, v_d, w_hat));
        // Compensated at v_d, not v: the measured velocity does not enter.
        EXPECT_NEAR(t.f_known_mps2, PlantDragAcceleration(model, v_d, w_hat), kRoundTol);
      }
    }
  }
}

TEST(PositionWindLaw, FloorKeepsTheRegressorPositiveAtLowAirSpeed) {
  const double c2 = 0.2;  // [1/m]
  const double floor_mps = 1.0;
  const double w_hat = 3.0;
  // Zero air speed: 2 c2 floor, not 0 (no rest point of the adaptation away from z = 0).
  EXPECT_DOUBLE_EQ(PositionWindLaw(LawInput(c2, w_hat, w_hat, w_hat)).phi_w_per_s,
                   2.0 * c2 * floor_mps);
  for (double v_air : {-3.0, -1.0, -0.999, -0.3, 0.0, 0.4, 0.999, 1.0, 1.001, 2.5}) {
    SCOPED_TRACE(v_air);
    const double phi = PositionWindLaw(LawInput(c2, w_hat + v_air, 0.0, w_hat)).phi_w_per_s;
    const double expected = 2.0 * c2 * (std::abs(v_air) < floor_mps ? floor_mps : std::abs(v_air));
    EXPECT_NEAR(phi, expected, 1e-14);
    EXPECT_GT(phi, 0.0);  // the sign of the drag's sensitivity, whichever way the air flows
  }
}

TEST(PositionWindLaw, DeltaBoundsTheDragLeftToTheRobustTerm) {
  constexpr double kCoverMps = 1.0, kDragCover = 0.2, kFloorMps = 1.0;
  constexpr double kRoundTol = 1e-9;  // [m/s^2] rounding of drags up to ~50 m/s^2
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> speed(-12.0, 12.0), unit(-1.0, 1.0);
  const double c2_hat = 0.15;  // [1/m]
  int above_floor = 0;
  for (int i = 0; i < 20000; ++i) {
    const double v = speed(rng), v_d = speed(rng), w_hat = speed(rng);
    const double w = w_hat + kCoverMps * unit(rng);  // |w - w_hat| <= cover_w
    const double c2 = c2_hat;  // the drag coefficient exact: its error checked below
    PositionWindLawInput in = LawInput(c2_hat, v, v_d, w_hat);
    in.drag_coefficient_cover = kDragCover;
    in.wind_error_cover_mps = kCoverMps;
    in.wind_sensitivity_floor_mps = kFloorMps;
    const PositionWindLawTerms t = PositionWindLaw(in);
    const double drag_bound = t.delta_mps2 - in.delta_mps2;  // the wind law's share of Delta
    const double true_drag = -c2 * (v - w) * std::abs(v - w);
    const double total = true_drag - t.f_known_mps2;
    // What the robust term's rho0 = Delta + phi_w cover_w must cover (arc_channel.cpp).
    ASSERT_LE(std::abs(total), drag_bound + t.phi_w_per_s * kCoverMps + kRoundTol)
        << "v " << v << " v_d " << v_d << " w_hat " << w_hat << " w " << w;
    if (std::abs(v - w_hat) > kFloorMps) {
      ++above_floor;
      ASSERT_LE(std::abs(total - t.phi_w_per_s * (w - w_hat)), drag_bound + kRoundTol)
          << "v " << v << " v_d " << v_d << " w_hat " << w_hat << " w " << w;
    }
  }
  EXPECT_GT(above_floor, 15000);
}

TEST(PositionWindLaw, DeltaBoundsTheDragCoefficientErrorAtAnExactWindEstimate) {
  // The c2 error alone (w = w_hat); both errors at once are checked below.
  constexpr double kDragCover = 0.2;
  constexpr double kRoundTol = 1e-9;  // [m/s^2] rounding of drags up to ~50 m/s^2
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> speed(-12.0, 12.0), unit(-1.0, 1.0);
  const double c2_hat = 0.15;  // [1/m]
  for (int i = 0; i < 20000; ++i) {
    const double v = speed(rng), v_d = speed(rng), w_hat = speed(rng);
    const double c2 = c2_hat * (1.0 + kDragCover * unit(rng));  // |c2 - c2_hat| <= cover c2_hat
    PositionWindLawInput in = LawInput(c2_hat, v, v_d, w_hat);
    in.drag_coefficient_cover = kDragCover;
    const PositionWindLawTerms t = PositionWindLaw(in);
    const double total = -c2 * (v - w_hat) * std::abs(v - w_hat) - t.f_known_mps2;
    ASSERT_LE(std::abs(total), t.delta_mps2 - in.delta_mps2 + kRoundTol)
        << "v " << v << " v_d " << v_d << " w_hat " << w_hat << " c2 " << c2;
  }
}

TEST(PositionWindLaw, DeltaBoundsBothErrorsAtOnceWithTheCrossTerm) {
  // |c2 - c2_hat| <= drag_cover c2_hat and |w - w_hat| <= cover_w together: the remainder holds
  // the cross term 2 (c2 - c2_hat) |v - w_hat| (w - w_hat), which Delta carries as
  // 2 drag_cover c2_hat |v - w_hat| cover_w (docs/autopilot.md "Wind in the model").
  constexpr double kCoverMps = 1.0, kDragCover = 0.2, kFloorMps = 1.0;
  constexpr double kRoundTol = 1e-9;  // [m/s^2] rounding of drags up to ~50 m/s^2
  std::mt19937 rng(2026121702);
  std::uniform_real_distribution<double> speed(-12.0, 12.0), unit(-1.0, 1.0);
  const double c2_hat = 0.195;  // [1/m] the nominal IRIS's k_s / m
  int short_without_cross_term = 0;
  for (int i = 0; i < 200000; ++i) {
    const double v = speed(rng), v_d = speed(rng), w_hat = speed(rng);
    const double w = w_hat + kCoverMps * unit(rng);
    const double c2 = c2_hat * (1.0 + kDragCover * unit(rng));
    PositionWindLawInput in = LawInput(c2_hat, v, v_d, w_hat);
    in.drag_coefficient_cover = kDragCover;
    in.wind_error_cover_mps = kCoverMps;
    in.wind_sensitivity_floor_mps = kFloorMps;
    const PositionWindLawTerms t = PositionWindLaw(in);
    const double total = -c2 * (v - w) * std::abs(v - w) - t.f_known_mps2;
    const double rho0 = t.delta_mps2 - in.delta_mps2 + t.phi_w_per_s * kCoverMps;
    ASSERT_LE(std::abs(total), rho0 + kRoundTol)
        << "v " << v << " v_d " << v_d << " w_hat " << w_hat << " w " << w << " c2 " << c2;
    const double cross_term_cover = 2.0 * kDragCover * c2_hat * std::abs(v - w_hat) * kCoverMps;
    if (std::abs(total) > rho0 - cross_term_cover + kRoundTol) ++short_without_cross_term;
  }
  // The term is needed: without it the bound fails on some of the states.
  EXPECT_GT(short_without_cross_term, 0);
}

}  // namespace
}  // namespace arclmi::controllers::arc_lmi
