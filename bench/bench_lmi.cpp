// Cost of Lemma 2.1.1: CSDP synthesis (which includes one verification) and the Eigen
// verification alone, for the thesis's manipulator (n = 2, m = 1, l = 1) and a 4-state,
// 2-input, 3-parameter polytope (examples/two-cart-design.yaml, 8 vertices).
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "arclmi/lmi/synthesis.hpp"

namespace {

using arclmi::lmi::PolytopicSystem;
using arclmi::lmi::SynthesisOptions;
using Eigen::MatrixXd;

PolytopicSystem Manipulator() {
  PolytopicSystem s;
  s.A0 = (MatrixXd(2, 2) << 0, 1, 0, 0).finished();
  s.B0 = (MatrixXd(2, 1) << 0, 1).finished();
  s.uncertain.push_back(
      {(MatrixXd(2, 2) << 0, 0, 1, 0).finished(), MatrixXd::Zero(2, 1), -1.0, 1.0});
  return s;
}

PolytopicSystem TwoCart() {
  PolytopicSystem s;
  s.A0 = MatrixXd::Zero(4, 4);
  s.A0(0, 2) = 1.0;
  s.A0(1, 3) = 1.0;
  s.B0 = MatrixXd::Zero(4, 2);
  s.B0(2, 0) = 1.0;
  s.B0(3, 1) = 1.0;
  MatrixXd spring = MatrixXd::Zero(4, 4);
  spring(2, 0) = -1;
  spring(2, 1) = 1;
  spring(3, 0) = 1;
  spring(3, 1) = -1;
  MatrixXd damping = MatrixXd::Zero(4, 4);
  damping(3, 3) = -1;
  MatrixXd gain = MatrixXd::Zero(4, 2);
  gain(3, 1) = 1;
  s.uncertain.push_back({spring, MatrixXd::Zero(4, 2), 0.5, 2.0});
  s.uncertain.push_back({damping, MatrixXd::Zero(4, 2), 0.0, 0.4});
  s.uncertain.push_back({MatrixXd::Zero(4, 4), gain, -0.2, 0.2});
  return s;
}

void Synthesize(benchmark::State& state, const PolytopicSystem& s, double alpha) {
  SynthesisOptions o;
  o.alpha = alpha;
  int solves = 0;
  for (auto _ : state) {
    auto r = arclmi::lmi::SynthesizeStateFeedback(s, o);
    if (!r.ok()) state.SkipWithError(r.reason.c_str());
    solves = r.csdp_solves;
    benchmark::DoNotOptimize(r.K.data());
  }
  state.counters["csdp_solves"] = solves;
}

void Verify(benchmark::State& state, const PolytopicSystem& s, double alpha) {
  SynthesisOptions o;
  o.alpha = alpha;
  const auto r = arclmi::lmi::SynthesizeStateFeedback(s, o);
  if (!r.ok()) {
    state.SkipWithError(r.reason.c_str());
    return;
  }
  for (auto _ : state) {
    auto v = arclmi::lmi::VerifySynthesis(s, alpha, r.S, r.L, r.beta, 1e-6);
    benchmark::DoNotOptimize(v.passed);
  }
}

void BM_SynthesisManipulator(benchmark::State& s) { Synthesize(s, Manipulator(), 10.0); }
void BM_SynthesisManipulatorAlpha100(benchmark::State& s) { Synthesize(s, Manipulator(), 100.0); }
void BM_SynthesisTwoCart_n4_m2_l3(benchmark::State& s) { Synthesize(s, TwoCart(), 2.0); }
void BM_VerifyManipulator(benchmark::State& s) { Verify(s, Manipulator(), 10.0); }
void BM_VerifyTwoCart_n4_m2_l3(benchmark::State& s) { Verify(s, TwoCart(), 2.0); }

void BM_InfeasibleUncertainSignInput(benchmark::State& state) {
  PolytopicSystem s;
  s.A0 = (MatrixXd(2, 2) << 0, 1, 0, 0).finished();
  s.B0 = MatrixXd::Zero(2, 1);
  s.uncertain.push_back({MatrixXd::Zero(2, 2), (MatrixXd(2, 1) << 0, 1).finished(), -1, 1});
  SynthesisOptions o;
  o.alpha = 10.0;
  for (auto _ : state) {
    auto r = arclmi::lmi::SynthesizeStateFeedback(s, o);
    benchmark::DoNotOptimize(r.status);
  }
}

BENCHMARK(BM_SynthesisManipulator)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SynthesisManipulatorAlpha100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SynthesisTwoCart_n4_m2_l3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VerifyManipulator)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VerifyTwoCart_n4_m2_l3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InfeasibleUncertainSignInput)->Unit(benchmark::kMicrosecond);

}  // namespace
