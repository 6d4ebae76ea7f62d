// Lemma 2.1.1 beyond the manipulator: analytic cases, seeded random polytopes checked inside
// the polytope and by simulation, infeasibility, malformed input, the verification itself,
// silence (no printing, no param.csdp), and concurrent callers.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include "arclmi/lmi/synthesis.hpp"
#include "test_support.hpp"

namespace arclmi::lmi {
namespace {

using Eigen::MatrixXd;

constexpr double kSdpRelTol = 1e-6;  // CSDP's default accuracy is ~1e-8 relative; margin x100

double RelErr(double got, double want) { return std::abs(got - want) / std::abs(want); }

MatrixXd M(int rows, int cols, std::initializer_list<double> v) {
  MatrixXd m(rows, cols);
  auto it = v.begin();
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = *it++;
  }
  return m;
}

SynthesisResult Solve(const PolytopicSystem& s, double alpha) {
  SynthesisOptions o;
  o.alpha = alpha;
  return SynthesizeStateFeedback(s, o);
}

// ---------------------------------------------------------------------------------------
// Analytic cases.

// x' = a x + b u, S >= 1: the vertex LMI is 2 (a + alpha) S + 2 b L <= 0 and the Schur block
// beta >= L^2 / S, so beta = (a + alpha)^2 / b^2 at S = 1, K = -(a + alpha) / b.
TEST(Analytic, ScalarSystem) {
  PolytopicSystem s;
  s.A0 = M(1, 1, {0.5});
  s.B0 = M(1, 1, {2.0});
  const double alpha = 3.0;
  const SynthesisResult r = Solve(s, alpha);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LT(RelErr(r.beta, 3.5 * 3.5 / 4.0), kSdpRelTol);
  EXPECT_LT(RelErr(r.K(0, 0), -3.5 / 2.0), kSdpRelTol);
  EXPECT_LT(RelErr(r.S(0, 0), 1.0), kSdpRelTol);
}

// a in [a1, a2], b in [b1, b2] > 0: the worst vertex is (a2, b1).
TEST(Analytic, ScalarSystemWithUncertainDriftAndInputGain) {
  PolytopicSystem s;
  s.A0 = M(1, 1, {0.0});
  s.B0 = M(1, 1, {1.0});
  s.uncertain.push_back({M(1, 1, {1.0}), M(1, 1, {0.0}), -0.5, 2.0});  // a in [-0.5, 2]
  s.uncertain.push_back({M(1, 1, {0.0}), M(1, 1, {1.0}), -0.5, 0.5});  // b in [0.5, 1.5]
  const double alpha = 1.0;
  const SynthesisResult r = Solve(s, alpha);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LT(RelErr(r.beta, 3.0 * 3.0 / (0.5 * 0.5)), kSdpRelTol);
  EXPECT_LT(RelErr(r.K(0, 0), -3.0 / 0.5), kSdpRelTol);
}

// Two decoupled scalar channels: the optimum is the worse of the two scalar optima
// (beta = max over channels), and each gain at least stabilises its channel at rate alpha.
TEST(Analytic, DecoupledChannelsTakeTheWorseChannel) {
  PolytopicSystem s;
  s.A0 = M(2, 2, {1.0, 0.0, 0.0, -0.5});
  s.B0 = M(2, 2, {1.0, 0.0, 0.0, 2.0});
  const double alpha = 2.0;
  const SynthesisResult r = Solve(s, alpha);
  ASSERT_TRUE(r.ok()) << r.reason;
  const double beta1 = (1.0 + alpha) * (1.0 + alpha) / 1.0;    // 9
  const double beta2 = (-0.5 + alpha) * (-0.5 + alpha) / 4.0;  // 0.5625
  EXPECT_LT(RelErr(r.beta, std::max(beta1, beta2)), kSdpRelTol);
}

// An uncontrollable mode with eigenvalue -1 allows any alpha < 1 and no alpha > 1.
TEST(Analytic, UncontrollableStableModeBoundsTheFeasibleDecayRate) {
  PolytopicSystem s;
  s.A0 = M(2, 2, {-1.0, 0.0, 0.0, 0.0});
  s.B0 = M(2, 1, {0.0, 1.0});
  const SynthesisResult below = Solve(s, 0.9);
  EXPECT_TRUE(below.ok()) << below.reason;
  const SynthesisResult above = Solve(s, 1.1);
  EXPECT_EQ(above.status, SynthesisStatus::kInfeasible) << ToString(above.status);
  EXPECT_NE(above.reason.find("infeasible"), std::string::npos) << above.reason;
}

// ---------------------------------------------------------------------------------------
// Infeasibility.

// An input gain of uncertain sign, B = [0; psi] with psi in [-1, 1]: summing the two vertex
// LMIs removes L and leaves (A0 + alpha I) S + S (A0 + alpha I)^T <= 0 with S > 0, impossible
// because A0 + alpha I has eigenvalue alpha > 0.
TEST(Infeasible, InputGainOfUncertainSign) {
  PolytopicSystem s;
  s.A0 = M(2, 2, {0, 1, 0, 0});
  s.B0 = M(2, 1, {0, 0});
  s.uncertain.push_back({MatrixXd::Zero(2, 2), M(2, 1, {0, 1}), -1.0, 1.0});
  const SynthesisResult r = Solve(s, 10.0);
  EXPECT_EQ(r.status, SynthesisStatus::kInfeasible) << ToString(r.status) << ": " << r.reason;
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.reason.empty());
  EXPECT_EQ(r.csdp_return_code, 2);
  // The certificate is checked with Eigen and excludes every design of any practical size.
  EXPECT_GT(r.infeasibility_radius, 1e12) << r.reason;
}

TEST(Infeasible, UncontrollableUnstableMode) {
  PolytopicSystem s;
  s.A0 = M(2, 2, {1.0, 0.0, 0.0, 0.0});
  s.B0 = M(2, 1, {0.0, 1.0});
  const SynthesisResult r = Solve(s, 0.1);
  EXPECT_EQ(r.status, SynthesisStatus::kInfeasible) << r.reason;
}

// ---------------------------------------------------------------------------------------
// Malformed input: std::invalid_argument naming the field.

void ExpectInvalid(const PolytopicSystem& s, double alpha, const std::string& field) {
  SynthesisOptions o;
  o.alpha = alpha;
  try {
    (void)SynthesizeStateFeedback(s, o);
    ADD_FAILURE() << "no exception; expected one naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos)
        << "message '" << e.what() << "' does not name " << field;
  }
}

TEST(Malformed, EachDefectNamesItsField) {
  const PolytopicSystem good = test::Manipulator();
  {
    PolytopicSystem s = good;
    s.A0 = MatrixXd::Zero(2, 3);
    ExpectInvalid(s, 10.0, "A0");
  }
  {
    PolytopicSystem s = good;
    s.B0 = MatrixXd::Zero(3, 1);
    ExpectInvalid(s, 10.0, "B0");
  }
  {
    PolytopicSystem s = good;
    s.uncertain[0].dA = MatrixXd::Zero(3, 3);
    ExpectInvalid(s, 10.0, "uncertain[0].dA");
  }
  {
    PolytopicSystem s = good;
    s.uncertain[0].dB = MatrixXd::Zero(2, 2);
    ExpectInvalid(s, 10.0, "uncertain[0].dB");
  }
  {
    PolytopicSystem s = good;
    s.uncertain[0].min = 2.0;
    ExpectInvalid(s, 10.0, "uncertain[0].min");
  }
  {
    PolytopicSystem s = good;
    s.uncertain[0].max = std::numeric_limits<double>::quiet_NaN();
    ExpectInvalid(s, 10.0, "uncertain[0].min/max");
  }
  {
    PolytopicSystem s = good;
    s.A0(1, 0) = std::numeric_limits<double>::quiet_NaN();
    ExpectInvalid(s, 10.0, "A0");
  }
  {
    PolytopicSystem s = good;
    s.uncertain[0].dB(0, 0) = std::numeric_limits<double>::infinity();
    ExpectInvalid(s, 10.0, "uncertain[0].dB");
  }
  {
    PolytopicSystem s = good;
    s.A0.resize(0, 0);
    ExpectInvalid(s, 10.0, "A0");
  }
  {
    PolytopicSystem s = good;
    s.B0.resize(2, 0);
    ExpectInvalid(s, 10.0, "B0");
  }
  ExpectInvalid(good, 0.0, "alpha");
  ExpectInvalid(good, -1.0, "alpha");
  ExpectInvalid(good, std::numeric_limits<double>::quiet_NaN(), "alpha");
  ExpectInvalid(good, std::numeric_limits<double>::infinity(), "alpha");
}

TEST(Malformed, OptionsOutsideTheirRanges) {
  SynthesisOptions o;
  o.alpha = 10.0;
  o.verify_tolerance = 0.0;
  EXPECT_THROW((void)SynthesizeStateFeedback(test::Manipulator(), o), std::invalid_argument);
  o.verify_tolerance = 1e-6;
  o.alpha_margin = -1e-3;
  EXPECT_THROW((void)SynthesizeStateFeedback(test::Manipulator(), o), std::invalid_argument);
  o.alpha_margin = 0.0;
  o.solver_scale = -1.0;
  EXPECT_THROW((void)SynthesizeStateFeedback(test::Manipulator(), o), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------
// Vertices.

TEST(Vertices, BitIOfIndexJSelectsMaxOfDirectionI) {
  PolytopicSystem s;
  s.A0 = M(1, 1, {10.0});
  s.B0 = M(1, 1, {0.0});
  s.uncertain.push_back({M(1, 1, {1.0}), M(1, 1, {0.0}), -1.0, 2.0});
  s.uncertain.push_back({M(1, 1, {100.0}), M(1, 1, {1.0}), 3.0, 5.0});
  const auto v = s.Vertices();
  ASSERT_EQ(v.size(), 4U);
  // j = 0: (min, min); 1: (max, min); 2: (min, max); 3: (max, max).
  EXPECT_DOUBLE_EQ(v[0].first(0, 0), 10.0 - 1.0 + 300.0);
  EXPECT_DOUBLE_EQ(v[1].first(0, 0), 10.0 + 2.0 + 300.0);
  EXPECT_DOUBLE_EQ(v[2].first(0, 0), 10.0 - 1.0 + 500.0);
  EXPECT_DOUBLE_EQ(v[3].first(0, 0), 10.0 + 2.0 + 500.0);
  EXPECT_DOUBLE_EQ(v[0].second(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(v[3].second(0, 0), 5.0);
  PolytopicSystem nominal = s;
  nominal.uncertain.clear();
  EXPECT_EQ(nominal.Vertices().size(), 1U);
}

// ---------------------------------------------------------------------------------------
// Random polytopes: every design verified, and its decay checked independently of the
// vertex enumeration: inside the polytope and by simulating a time-varying psi(t).

struct RandomCase {
  PolytopicSystem system;
  double alpha = 1.0;
};

RandomCase MakeRandomCase(std::mt19937& rng) {
  std::uniform_int_distribution<int> n_dist(1, 4);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomCase c;
  const int n = n_dist(rng);
  const int m = std::uniform_int_distribution<int>(1, std::min(n, 2))(rng);
  const int l = std::uniform_int_distribution<int>(0, 3)(rng);
  auto random = [&](int rows, int cols, double scale) {
    MatrixXd x(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) x(i, j) = scale * normal(rng);
    }
    return x;
  };
  c.system.A0 = random(n, n, 1.0);
  c.system.B0 = random(n, m, 1.0);
  for (int i = 0; i < l; ++i) {
    // Feasible by construction: uncertainty matched to the input (B0 R, any size, since a high
    // gain dominates it), an input gain B0 (I + psi D) that keeps its sign (|psi D| < 1/2),
    // and a small unmatched part. Unstructured random polytopes are often infeasible (a
    // random dB can reverse the input direction), which proves nothing about the solver.
    const MatrixXd R = random(m, n, 1.0);
    const MatrixXd D = random(m, m, 0.1);
    c.system.uncertain.push_back(
        {c.system.B0 * R + random(n, n, 0.05), c.system.B0 * D, -unit(rng), unit(rng)});
  }
  c.alpha = 0.2 + 2.8 * unit(rng);
  return c;
}

MatrixXd AtPsi(const PolytopicSystem& s, const Eigen::VectorXd& psi, MatrixXd* B) {
  MatrixXd A = s.A0;
  *B = s.B0;
  for (std::size_t i = 0; i < s.uncertain.size(); ++i) {
    A += psi(static_cast<Eigen::Index>(i)) * s.uncertain[i].dA;
    *B += psi(static_cast<Eigen::Index>(i)) * s.uncertain[i].dB;
  }
  return A;
}

Eigen::VectorXd RandomPsi(const PolytopicSystem& s, std::mt19937& rng) {
  Eigen::VectorXd psi(static_cast<Eigen::Index>(s.uncertain.size()));
  for (std::size_t i = 0; i < s.uncertain.size(); ++i) {
    psi(static_cast<Eigen::Index>(i)) =
        std::uniform_real_distribution<double>(s.uncertain[i].min, s.uncertain[i].max)(rng);
  }
  return psi;
}

TEST(RandomPolytopes, AllVerifiedAndDecayInsideThePolytope) {
  constexpr int kCases = 40;
  constexpr double kUselessDesignNorm = 1e8;
  constexpr int kInteriorSamples = 50;
  std::mt19937 rng(20150501);  // fixed seed
  int feasible = 0;
  for (int c = 0; c < kCases; ++c) {
    const RandomCase rc = MakeRandomCase(rng);
    const PolytopicSystem& s = rc.system;
    SCOPED_TRACE("case " + std::to_string(c) + ": n = " + std::to_string(s.n()) +
                 ", m = " + std::to_string(s.m()) + ", l = " + std::to_string(s.uncertain.size()) +
                 ", alpha = " + std::to_string(rc.alpha));
    const SynthesisResult r = Solve(s, rc.alpha);
    if (r.status == SynthesisStatus::kInfeasible) {
      // Allowed only with a certificate, checked with Eigen, that excludes every design of
      // useful size (beta is part of the bounded vector, so any design has beta > 1e8).
      EXPECT_GE(r.infeasibility_radius, kUselessDesignNorm) << r.reason;
      continue;
    }
    ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.reason;
    ++feasible;
    const Verification& v = r.verification;
    EXPECT_TRUE(v.passed) << v.failure;
    EXPECT_GE(v.certified_decay_rate, rc.alpha * (1.0 - kSdpRelTol));
    EXPECT_LE(v.k_s_kt_over_beta, 1.0 + kSdpRelTol);
    EXPECT_GE(v.min_s_minus_identity_eigenvalue, -kSdpRelTol);
    EXPECT_LE(v.max_closed_loop_real_part, -rc.alpha * (1.0 - kSdpRelTol) + 1e-6 * r.K.norm());

    // Inside the polytope, not only at the vertices: P Acl + Acl^T P <= -2 alpha (1 - tol) P,
    // i.e. the generalised eigenvalues of (P Acl + Acl^T P, P) are <= -2 alpha (1 - tol).
    for (int k = 0; k < kInteriorSamples; ++k) {
      MatrixXd B;
      const MatrixXd A = AtPsi(s, RandomPsi(s, rng), &B);
      const MatrixXd Acl = A + B * r.K;
      const MatrixXd Q = r.P * Acl + Acl.transpose() * r.P;
      Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> ges(0.5 * (Q + Q.transpose()), r.P,
                                                             Eigen::EigenvaluesOnly);
      ASSERT_EQ(ges.info(), Eigen::Success);
      EXPECT_LE(ges.eigenvalues().maxCoeff(), -2.0 * rc.alpha * (1.0 - kSdpRelTol));
    }
  }
  // The generator is built to be feasible; a certificate may cover a rare extreme case only.
  EXPECT_GE(feasible, kCases * 9 / 10);
}

// x' = (A(psi(t)) + B(psi(t)) K) x with psi switching at random inside the box: each piece is
// integrated exactly (matrix exponential), and V = x^T P x must fall at least as fast as
// exp(-2 alpha t), the claim of Lemma 2.1.1 (Section 2.4).
TEST(RandomPolytopes, SimulatedDecayWithTimeVaryingPsi) {
  constexpr int kCases = 15;
  constexpr int kPieces = 40;
  constexpr double kDecayRelTol = 1e-6;  // SDP accuracy plus expm rounding
  std::mt19937 rng(424242);
  int simulated = 0;
  for (int c = 0; c < kCases; ++c) {
    const RandomCase rc = MakeRandomCase(rng);
    const PolytopicSystem& s = rc.system;
    SCOPED_TRACE("case " + std::to_string(c));
    const SynthesisResult r = Solve(s, rc.alpha);
    if (r.status == SynthesisStatus::kInfeasible && r.infeasibility_radius >= 1e8) continue;
    ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.reason;
    ++simulated;
    Eigen::VectorXd x = Eigen::VectorXd::Random(s.n());
    const double v0 = x.dot(r.P * x);
    const double piece_s = 3.0 / (rc.alpha * kPieces);  // 3 time constants in all
    double t = 0.0;
    for (int p = 0; p < kPieces; ++p) {
      MatrixXd B;
      // Alternate vertices and interior points: switching is where a common P matters.
      Eigen::VectorXd psi = RandomPsi(s, rng);
      if (p % 2 == 0) {
        for (Eigen::Index i = 0; i < psi.size(); ++i) {
          psi(i) = (rng() & 1U) ? s.uncertain[static_cast<std::size_t>(i)].max
                                : s.uncertain[static_cast<std::size_t>(i)].min;
        }
      }
      const MatrixXd Acl = AtPsi(s, psi, &B) + B * r.K;
      const MatrixXd step = (Acl * piece_s).exp();
      x = step * x;
      t += piece_s;
      const double v = x.dot(r.P * x);
      EXPECT_LE(v, v0 * std::exp(-2.0 * rc.alpha * t) * (1.0 + kDecayRelTol) + 1e-300)
          << "piece " << p << ", t = " << t;
    }
  }
  EXPECT_GE(simulated, kCases * 9 / 10);
}

// ---------------------------------------------------------------------------------------
// Large alpha (errata item 5): beta reaches 1e6 and beyond; the automatic scaling keeps the
// result accurate, and the homogeneity S, L, beta -> c S, c L, c beta is exact.

TEST(Scaling, LargeAlphaSolvedAndScaleInvariant) {
  for (const double alpha : {40.0, 100.0, 300.0}) {
    SCOPED_TRACE("alpha " + std::to_string(alpha));
    const SynthesisResult r = Solve(test::Manipulator(), alpha);
    ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.reason;
    EXPECT_GT(r.beta, 1e6);
    // The automatic scale (errata item 5, docs/lmi.md): the kept solve used c = 1 / sqrt(beta),
    // which puts c and c beta on either side of 1.
    EXPECT_NEAR(std::log10(r.solver_scale), -0.5 * std::log10(r.beta), 0.5) << r.solver_scale;
    SynthesisOptions o;
    o.alpha = alpha;
    o.solver_scale = 1e-5;  // a different, fixed scale: same design after rescaling
    const SynthesisResult fixed = SynthesizeStateFeedback(test::Manipulator(), o);
    ASSERT_TRUE(fixed.ok()) << fixed.reason;
    EXPECT_LT(RelErr(fixed.beta, r.beta), 1e-5);
    EXPECT_DOUBLE_EQ(fixed.solver_scale, 1e-5);
  }
}

TEST(Margin, AlphaMarginCertifiesStrictlyMore) {
  SynthesisOptions o;
  o.alpha = 10.0;
  o.alpha_margin = 1e-3;
  const SynthesisResult r = SynthesizeStateFeedback(test::Manipulator(), o);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_DOUBLE_EQ(r.alpha, 10.0);
  EXPECT_GT(r.verification.certified_decay_rate, 10.0 * (1.0 + 0.5e-3));
}

// ---------------------------------------------------------------------------------------
// The verification rejects what is wrong.

TEST(Verify, AcceptsTheOptimumAndRejectsPerturbations) {
  const PolytopicSystem s = test::Manipulator();
  const SynthesisResult r = Solve(s, 10.0);
  ASSERT_TRUE(r.ok()) << r.reason;
  const double tol = 1e-6;
  EXPECT_TRUE(VerifySynthesis(s, 10.0, r.S, r.L, r.beta, tol).passed);

  // S shrunk below I (and the LMIs scaled with it, so only S >= I breaks).
  const Verification small = VerifySynthesis(s, 10.0, 0.5 * r.S, 0.5 * r.L, 0.5 * r.beta, tol);
  EXPECT_FALSE(small.passed);
  EXPECT_NE(small.failure.find("S - I"), std::string::npos) << small.failure;
  EXPECT_LT(small.min_s_minus_identity_eigenvalue, -0.4);

  // beta too small for the gain.
  const Verification low_beta = VerifySynthesis(s, 10.0, r.S, r.L, 0.9 * r.beta, tol);
  EXPECT_FALSE(low_beta.passed);
  EXPECT_GT(low_beta.k_s_kt_over_beta, 1.05);
  EXPECT_LT(low_beta.min_schur_block_eigenvalue, 0.0);

  // A design for alpha = 5 does not certify alpha = 10.
  const SynthesisResult slow = Solve(s, 5.0);
  ASSERT_TRUE(slow.ok());
  const Verification wrong = VerifySynthesis(s, 10.0, slow.S, slow.L, slow.beta, tol);
  EXPECT_FALSE(wrong.passed);
  EXPECT_GT(wrong.max_vertex_lmi_eigenvalue, 0.0);
  EXPECT_GT(wrong.max_lyapunov_decay_eigenvalue, 0.0);
  EXPECT_LT(wrong.certified_decay_rate, 10.0);
  EXPECT_GE(wrong.certified_decay_rate, 5.0 * (1.0 - tol));

  EXPECT_THROW((void)VerifySynthesis(s, 10.0, MatrixXd::Identity(3, 3), r.L, r.beta, tol),
               std::invalid_argument);
}

// A design whose LMIs hold at every vertex but one, for each vertex in turn. The polytope
// A_j = A0 + sigma_j I (B constant) shifts every closed-loop matrix by sigma_j I, which moves each
// per-vertex quantity of a design (S, L) for A0 exactly:
//   N_j + 2 alpha S = N_0 + 2 (alpha + sigma_j) S,   eig(Acl_j) = eig(Acl_0) + sigma_j,
//   P Acl_j + Acl_j^T P + 2 alpha P = Q_0 + 2 (alpha + sigma_j) P,   certified rate r0 - sigma_j.
// With dA_i = +-0.5 I and psi_i in [-1, 1] (sign + where bit i of the target t is set) the
// target has sigma_t = 1.5 and every other vertex sigma_j <= 0.5, so at alpha = r0 - 1 only
// vertex t fails; S >= I and the beta bound do not depend on the vertices and hold.
TEST(Verify, RejectsADesignThatFailsAtExactlyOneVertexEachInTurn) {
  PolytopicSystem nominal;
  nominal.A0 = M(2, 2, {0, 1, 0, 0});
  nominal.B0 = M(2, 1, {0, 1});
  const SynthesisResult d = Solve(nominal, 3.0);
  ASSERT_TRUE(d.ok()) << d.reason;
  const double tol = 1e-6;
  constexpr double kShiftTol = 1e-8;  // eigenvalues of 2 x 2 matrices with entries ~ 1e2
  const MatrixXd Acl0 = nominal.A0 + nominal.B0 * d.K;
  const MatrixXd N0 = nominal.A0 * d.S + nominal.B0 * d.L;
  const MatrixXd Q0 = d.P * Acl0 + Acl0.transpose() * d.P;
  // r0, the certified rate of the nominal design: the largest a with Q0 <= -2 a P.
  const double r0 =
      -0.5 * Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd>(Q0, d.P).eigenvalues().maxCoeff();
  ASSERT_GT(r0, 3.0 * (1.0 - tol));
  const double alpha = r0 - 1.0;
  const double sigma_t = 1.5;
  auto max_eig = [](const MatrixXd& m) {
    return Eigen::SelfAdjointEigenSolver<MatrixXd>(0.5 * (m + m.transpose()))
        .eigenvalues()
        .maxCoeff();
  };
  const double cl_t = Eigen::EigenSolver<MatrixXd>(Acl0).eigenvalues().real().maxCoeff() + sigma_t;
  for (int t = 0; t < 8; ++t) {
    SCOPED_TRACE("violated vertex " + std::to_string(t) + " of 8");
    PolytopicSystem s = nominal;
    for (int i = 0; i < 3; ++i) {
      UncertainDirection u;
      u.dA = (((t >> i) & 1) ? 0.5 : -0.5) * MatrixXd::Identity(2, 2);
      u.dB = MatrixXd::Zero(2, 1);
      u.min = -1.0;
      u.max = 1.0;
      s.uncertain.push_back(u);
    }
    // Exactly one vertex violates: each vertex as a polytope of its own.
    const auto vertices = s.Vertices();
    for (int j = 0; j < 8; ++j) {
      PolytopicSystem one;
      one.A0 = vertices[static_cast<std::size_t>(j)].first;
      one.B0 = vertices[static_cast<std::size_t>(j)].second;
      EXPECT_EQ(VerifySynthesis(one, alpha, d.S, d.L, d.beta, tol).passed, j != t)
          << "vertex " << j;
    }
    const Verification v = VerifySynthesis(s, alpha, d.S, d.L, d.beta, tol);
    EXPECT_FALSE(v.passed);
    EXPECT_NE(v.failure.find("vertex LMI"), std::string::npos) << v.failure;
    // Every per-vertex figure is the worst vertex's, i.e. the target's.
    EXPECT_NEAR(v.certified_decay_rate, r0 - sigma_t, kShiftTol * r0);
    EXPECT_NEAR(v.max_closed_loop_real_part, cl_t, kShiftTol * std::abs(cl_t));
    const double lmi_t = max_eig(N0 + N0.transpose() + 2.0 * (alpha + sigma_t) * d.S);
    EXPECT_GT(lmi_t, 0.0);
    EXPECT_NEAR(v.max_vertex_lmi_eigenvalue, lmi_t, kShiftTol * d.S.norm());
    const double lyap_t = max_eig(Q0 + 2.0 * (alpha + sigma_t) * d.P);
    EXPECT_GT(lyap_t, 0.0);
    EXPECT_NEAR(v.max_lyapunov_decay_eigenvalue, lyap_t, kShiftTol * d.P.norm());
    // The checks that do not depend on the vertices hold.
    EXPECT_GE(v.min_s_minus_identity_eigenvalue, -tol);
    EXPECT_LE(v.k_s_kt_over_beta, 1.0 + tol);
    // With the decay rate asked below what the target vertex gives, the design passes.
    EXPECT_TRUE(VerifySynthesis(s, r0 - sigma_t - 0.1, d.S, d.L, d.beta, tol).passed);
  }
}

// The certified decay rate is the largest a with P Acl + Acl^T P <= -2 a P at every vertex: the
// top of the generalised spectrum. At an SDP optimum that spectrum is often a single point (the
// LMI is tight in every direction), so the designs above cannot tell its top from its bottom;
// this one can. A0 = diag(-1, -3), no input, S = I: Q = diag(-2, -6) and P = I, so the rate
// is 1 1/s (the slow mode), not 3, and Re eig(Acl) = -1.
TEST(Verify, CertifiedRateIsTheSlowestDirectionOfTheLyapunovMatrix) {
  PolytopicSystem s;
  s.A0 = M(2, 2, {-1, 0, 0, -3});
  s.B0 = MatrixXd::Zero(2, 1);
  const MatrixXd S = MatrixXd::Identity(2, 2);
  const MatrixXd L = MatrixXd::Zero(1, 2);
  const Verification ok = VerifySynthesis(s, 0.9, S, L, 0.0, 1e-6);
  EXPECT_TRUE(ok.passed) << ok.failure;
  EXPECT_NEAR(ok.certified_decay_rate, 1.0, 1e-12);
  EXPECT_NEAR(ok.max_closed_loop_real_part, -1.0, 1e-12);
  EXPECT_NEAR(ok.max_lyapunov_decay_eigenvalue, -2.0 + 2.0 * 0.9, 1e-12);
  const Verification fast = VerifySynthesis(s, 2.0, S, L, 0.0, 1e-6);
  EXPECT_FALSE(fast.passed);
  EXPECT_NEAR(fast.certified_decay_rate, 1.0, 1e-12);
}

// The vertex-free conditions alone, each at its tolerance (tol = 1e-3, far above the
// SDP's digits). S >= I: the LMIs are homogeneous in (S, L, beta), so scaling a verified design
// by c moves only lambda_min(S) - 1 (to c lambda_min(S) - 1); the check is absolute,
// S - I >= -tol. The beta bound: beta below lambda_max(K S K^T) alone (S, L and so every vertex
// LMI unchanged); the check is K S K^T <= (1 + tol) beta.
TEST(Verify, RejectsADesignThatFailsOnlyAtSAboveIdentityOrOnlyAtTheBetaBound) {
  const PolytopicSystem s = test::Manipulator();
  const SynthesisResult r = Solve(s, 10.0);
  ASSERT_TRUE(r.ok()) << r.reason;
  const double tol = 1e-3;
  const double lambda_min_s = Eigen::SelfAdjointEigenSolver<MatrixXd>(r.S).eigenvalues().minCoeff();
  for (const double excess : {0.5, 2.0}) {  // in units of tol; passes below 1, fails above
    SCOPED_TRACE("S - I at -" + std::to_string(excess) + " tol");
    const double c = (1.0 - excess * tol) / lambda_min_s;
    const Verification v = VerifySynthesis(s, 10.0, c * r.S, c * r.L, c * r.beta, tol);
    EXPECT_NEAR(v.min_s_minus_identity_eigenvalue, -excess * tol, 1e-9);
    EXPECT_EQ(v.passed, excess < 1.0) << v.failure;
    if (!v.passed) {
      EXPECT_EQ(v.failure.rfind("S - I has eigenvalue", 0), 0u) << v.failure;
    }
    EXPECT_GE(v.certified_decay_rate, 10.0 * (1.0 - tol));
  }
  const double k_s_kt =
      Eigen::SelfAdjointEigenSolver<MatrixXd>(r.K * r.S * r.K.transpose()).eigenvalues().maxCoeff();
  for (const double excess : {0.5, 2.0}) {
    SCOPED_TRACE("K S K^T at 1 + " + std::to_string(excess) + " tol of beta");
    const Verification v = VerifySynthesis(s, 10.0, r.S, r.L, k_s_kt / (1.0 + excess * tol), tol);
    EXPECT_NEAR(v.k_s_kt_over_beta, 1.0 + excess * tol, 1e-9);
    EXPECT_EQ(v.passed, excess < 1.0) << v.failure;
    if (!v.passed) {
      EXPECT_NE(v.failure.find("lambda_max(K S K^T) / beta"), std::string::npos) << v.failure;
    }
    EXPECT_GE(v.min_s_minus_identity_eigenvalue, -tol);
    EXPECT_GE(v.certified_decay_rate, 10.0 * (1.0 - tol));
  }
}

// A tolerance far below CSDP's accuracy (it returns S - I ~ -1e-9) makes the check fail:
// the synthesis then reports kVerificationFailed instead of a design.
TEST(Verify, FailedCheckBecomesVerificationFailed) {
  SynthesisOptions o;
  o.alpha = 10.0;
  o.verify_tolerance = 1e-15;
  const SynthesisResult r = SynthesizeStateFeedback(test::Manipulator(), o);
  EXPECT_EQ(r.status, SynthesisStatus::kVerificationFailed) << r.reason;
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("eigenvalue check failed"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.verification.failure.empty());
}

// ---------------------------------------------------------------------------------------
// The library never prints and never reads ./param.csdp.

class CaptureStdoutStderr {
 public:
  CaptureStdoutStderr() {
    std::fflush(stdout);
    std::fflush(stderr);
    file_ = std::filesystem::temp_directory_path() /
            ("arclmi_lmi_capture_" + std::to_string(::getpid()));
    fd_ = ::open(file_.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
    saved_out_ = ::dup(1);
    saved_err_ = ::dup(2);
    ::dup2(fd_, 1);
    ::dup2(fd_, 2);
  }
  std::string Finish() {
    std::fflush(stdout);
    std::fflush(stderr);
    ::dup2(saved_out_, 1);
    ::dup2(saved_err_, 2);
    ::close(saved_out_);
    ::close(saved_err_);
    ::close(fd_);
    std::ifstream in(file_);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::filesystem::remove(file_);
    return text;
  }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  int saved_out_ = -1;
  int saved_err_ = -1;
};

TEST(Silence, NoOutputAndParamFileIgnored) {
  const SynthesisResult reference = Solve(test::Manipulator(), 10.0);
  ASSERT_TRUE(reference.ok());

  // A param.csdp that would make CSDP chatty and stop it after one iteration.
  const auto dir =
      std::filesystem::temp_directory_path() / ("arclmi_lmi_param_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream p(dir / "param.csdp");
    p << "axtol=1.0e-1\natytol=1.0e-1\nobjtol=1.0e-1\nmaxiter=1\nprintlevel=3\n";
  }
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  CaptureStdoutStderr capture;
  const SynthesisResult feasible = Solve(test::Manipulator(), 10.0);
  PolytopicSystem bad = test::Manipulator();
  bad.B0.setZero();
  bad.uncertain[0].dA.setZero();
  bad.uncertain[0].dB = M(2, 1, {0, 1});
  const SynthesisResult infeasible = Solve(bad, 10.0);
  const std::string printed = capture.Finish();
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);

  EXPECT_EQ(printed, "");
  ASSERT_TRUE(feasible.ok()) << feasible.reason;
  EXPECT_EQ(feasible.beta, reference.beta);  // deterministic, and maxiter=1 was not read
  EXPECT_EQ(infeasible.status, SynthesisStatus::kInfeasible);
}

// ---------------------------------------------------------------------------------------
// Concurrent callers: CSDP is serialised internally, so both threads get the serial answers.

TEST(Threads, TwoThreadsSolvingAtOnceGetCorrectResults) {
  std::mt19937 rng(7);
  RandomCase other = MakeRandomCase(rng);
  while (other.system.n() < 3) other = MakeRandomCase(rng);
  const SynthesisResult ref_a = Solve(test::Manipulator(), 10.0);
  const SynthesisResult ref_b = Solve(other.system, other.alpha);
  ASSERT_TRUE(ref_a.ok());
  ASSERT_TRUE(ref_b.ok()) << ref_b.reason;

  constexpr int kRepeats = 30;
  std::vector<double> beta_a(kRepeats), beta_b(kRepeats);
  std::vector<bool> ok_a(kRepeats), ok_b(kRepeats);
  std::thread ta([&] {
    for (int i = 0; i < kRepeats; ++i) {
      const SynthesisResult r = Solve(test::Manipulator(), 10.0);
      ok_a[static_cast<std::size_t>(i)] = r.ok();
      beta_a[static_cast<std::size_t>(i)] = r.beta;
    }
  });
  std::thread tb([&] {
    for (int i = 0; i < kRepeats; ++i) {
      const SynthesisResult r = Solve(other.system, other.alpha);
      ok_b[static_cast<std::size_t>(i)] = r.ok();
      beta_b[static_cast<std::size_t>(i)] = r.beta;
    }
  });
  ta.join();
  tb.join();
  for (int i = 0; i < kRepeats; ++i) {
    EXPECT_TRUE(ok_a[static_cast<std::size_t>(i)]);
    EXPECT_TRUE(ok_b[static_cast<std::size_t>(i)]);
    EXPECT_LT(RelErr(beta_a[static_cast<std::size_t>(i)], ref_a.beta), 1e-12);
    EXPECT_LT(RelErr(beta_b[static_cast<std::size_t>(i)], ref_b.beta), 1e-12);
  }
}

// Finding 11: beta bounds lambda_max(K S K^T) >= 0; a negative beta is no bound at any
// tolerance. The old check divided by max(beta, tol) and accepted beta = -1e-9.
TEST(Verify, ANegativeBetaIsRejected) {
  PolytopicSystem sys;
  sys.A0 = M(2, 2, {-1, 0, 0, -2});
  sys.B0 = M(2, 1, {1, 1});
  const MatrixXd S = 2.0 * MatrixXd::Identity(2, 2);
  const MatrixXd L = MatrixXd::Zero(1, 2);
  EXPECT_TRUE(VerifySynthesis(sys, 0.5, S, L, 0.0, kSdpRelTol).passed);
  const Verification v = VerifySynthesis(sys, 0.5, S, L, -1e-9, kSdpRelTol);
  EXPECT_FALSE(v.passed);
  EXPECT_NE(v.failure.find("beta = -1e-09 < 0"), std::string::npos) << v.failure;
}

// The open loop already decays at alpha: the optimum is K = 0, beta = 0 (CSDP lands a rounding
// error below it); the result is that K = 0, verified, never a negative beta.
TEST(Synthesis, AnOpenLoopThatDecaysAtAlphaGivesKZero) {
  PolytopicSystem sys;
  sys.A0 = M(2, 2, {-1, 0, 0, -2});
  sys.B0 = M(2, 1, {1, 1});
  for (const double alpha : {1e-300, 1e-6, 0.5}) {
    const SynthesisResult r = Solve(sys, alpha);
    ASSERT_TRUE(r.ok()) << alpha << ": " << r.reason;
    EXPECT_EQ(r.beta, 0.0) << alpha;
    EXPECT_EQ(r.K, MatrixXd::Zero(1, 2)) << alpha;
    EXPECT_TRUE(r.verification.passed);
  }
  // Past the open loop's rate (1 1/s) feedback is needed, and beta > 0.
  const SynthesisResult fast = Solve(sys, 2.0);
  ASSERT_TRUE(fast.ok()) << fast.reason;
  EXPECT_GT(fast.beta, 0.0);
}

TEST(Validate, SizesBeyondTheLimitsAreRejected) {
  PolytopicSystem sys;
  sys.A0 = MatrixXd::Zero(kMaxStates + 1, kMaxStates + 1);
  sys.B0 = MatrixXd::Ones(kMaxStates + 1, 1);
  EXPECT_THROW(sys.Validate(), std::invalid_argument);
  sys.A0 = MatrixXd::Zero(2, 2);
  sys.B0 = MatrixXd::Ones(2, 1);
  EXPECT_NO_THROW(sys.Validate());
  for (int k = 0; k < 15; ++k)
    sys.uncertain.push_back({M(2, 2, {0, 0, 1, 0}), MatrixXd::Zero(2, 1), -1, 1});
  EXPECT_GT(SdpSize(2, 1, 15), kMaxSdpSize);
  EXPECT_THROW(sys.Validate(), std::invalid_argument);
  sys.uncertain.pop_back();
  EXPECT_LE(SdpSize(2, 1, 14), kMaxSdpSize);
  EXPECT_NO_THROW(sys.Validate());
}

}  // namespace
}  // namespace arclmi::lmi
