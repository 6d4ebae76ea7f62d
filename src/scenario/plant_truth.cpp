#include "arclmi/scenario/plant_truth.hpp"

namespace arclmi::scenario {

sensors::TruthSample TruthMotion(double t_s, const vehicle::QuadrotorState& state) {
  sensors::TruthSample truth;
  truth.t_s = t_s;
  truth.p_N_m = state.p_N;
  truth.v_N_mps = state.v_N;
  truth.q_NB = state.q_NB.normalized();
  truth.w_B_radps = state.w_B;
  return truth;
}

sensors::TruthSample TruthOf(double t_s, const vehicle::QuadrotorState& state,
                             const Eigen::Vector3d& v_wind_N, const vehicle::QuadrotorParams& params,
                             const vehicle::QuadrotorDerivedParams& derived) {
  sensors::TruthSample truth = TruthMotion(t_s, state);
  truth.f_B_mps2 = vehicle::SpecificForceBody(state, v_wind_N, params, derived);
  return truth;
}

}  // namespace arclmi::scenario
