// Lemma 2.1.1 as a CSDP problem, and its independent verification (docs/lmi.md).
#include "arclmi/lmi/synthesis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "csdp_backend.hpp"

namespace arclmi::lmi {
namespace {

constexpr int kMaxUncertain = 16;  // 2^16 vertices is far beyond what an SDP this size solves.

std::string Dims(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

void RequireShape(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols,
                  const std::string& field) {
  if (m.rows() != rows || m.cols() != cols) {
    throw std::invalid_argument("PolytopicSystem: " + field + " is " + Dims(m) + ", expected " +
                                std::to_string(rows) + " x " + std::to_string(cols));
  }
  if (!m.allFinite()) {
    throw std::invalid_argument("PolytopicSystem: " + field + " has a non-finite entry (NaN or Inf)");
  }
}

double MaxEigenvalue(const Eigen::MatrixXd& symmetric) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(symmetric, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

double MinEigenvalue(const Eigen::MatrixXd& symmetric) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(symmetric, Eigen::EigenvaluesOnly);
  return es.eigenvalues().minCoeff();
}

Eigen::MatrixXd Sym(const Eigen::MatrixXd& m) { return 0.5 * (m + m.transpose()); }

std::string Num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// Index of the decision variables in the CSDP vector y (0-based here):
// S(i, j), i <= j, column by column; then L(r, c) column-major; then beta.
struct VariableMap {
  int n = 0;
  int m = 0;
  [[nodiscard]] int NumS() const { return n * (n + 1) / 2; }
  [[nodiscard]] int S(int i, int j) const {
    if (i > j) std::swap(i, j);
    return j * (j + 1) / 2 + i;
  }
  [[nodiscard]] int L(int r, int c) const { return NumS() + c * m + r; }
  [[nodiscard]] int Beta() const { return NumS() + m * n; }
  [[nodiscard]] int Count() const { return NumS() + m * n + 1; }
};

// The SDP of Lemma 2.1.1 in CSDP's dual form, sum_k y_k F_k - C >= 0, with S >= c I.
internal::DualLmiProblem BuildProblem(
    const std::vector<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>>& vertices, int n, int m,
    double alpha, double c) {
  const VariableMap vars{n, m};
  const int k = vars.Count();
  internal::DualLmiProblem p;
  p.num_vars = k;
  p.cost = Eigen::VectorXd::Zero(k);
  p.cost(vars.Beta()) = 1.0;  // minimise beta

  // Basis matrices of the variables.
  auto s_basis = [&](int i, int j) {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, n);
    e(i, j) = 1.0;
    e(j, i) = 1.0;
    return e;
  };
  auto l_basis = [&](int r, int col) {
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(m, n);
    f(r, col) = 1.0;
    return f;
  };

  // One block per vertex: -(A_j S + B_j L + S A_j^T + L^T B_j^T + 2 alpha S) >= 0.
  for (const auto& [A, B] : vertices) {
    std::vector<Eigen::MatrixXd> f(static_cast<std::size_t>(k), Eigen::MatrixXd::Zero(n, n));
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i <= j; ++i) {
        const Eigen::MatrixXd e = s_basis(i, j);
        f[static_cast<std::size_t>(vars.S(i, j))] = -Sym(2.0 * (A * e) + 2.0 * alpha * e);
      }
    }
    for (int col = 0; col < n; ++col) {
      for (int r = 0; r < m; ++r) {
        const Eigen::MatrixXd bl = B * l_basis(r, col);
        f[static_cast<std::size_t>(vars.L(r, col))] = -(bl + bl.transpose());
      }
    }
    p.C.push_back(Eigen::MatrixXd::Zero(n, n));
    p.F.push_back(std::move(f));
  }

  // S - c I >= 0.
  {
    std::vector<Eigen::MatrixXd> f(static_cast<std::size_t>(k), Eigen::MatrixXd::Zero(n, n));
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i <= j; ++i) f[static_cast<std::size_t>(vars.S(i, j))] = s_basis(i, j);
    }
    p.C.push_back(c * Eigen::MatrixXd::Identity(n, n));
    p.F.push_back(std::move(f));
  }

  // [[beta I_m, L], [L^T, S]] >= 0 (errata item 1).
  {
    const int size = m + n;
    std::vector<Eigen::MatrixXd> f(static_cast<std::size_t>(k),
                                   Eigen::MatrixXd::Zero(size, size));
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i <= j; ++i) {
        f[static_cast<std::size_t>(vars.S(i, j))].bottomRightCorner(n, n) = s_basis(i, j);
      }
    }
    for (int col = 0; col < n; ++col) {
      for (int r = 0; r < m; ++r) {
        Eigen::MatrixXd& g = f[static_cast<std::size_t>(vars.L(r, col))];
        g(r, m + col) = 1.0;
        g(m + col, r) = 1.0;
      }
    }
    f[static_cast<std::size_t>(vars.Beta())].topLeftCorner(m, m).setIdentity();
    p.C.push_back(Eigen::MatrixXd::Zero(size, size));
    p.F.push_back(std::move(f));
  }
  return p;
}

void ValidateOptions(const SynthesisOptions& o) {
  if (!std::isfinite(o.alpha) || o.alpha <= 0.0) {
    throw std::invalid_argument("SynthesisOptions: alpha = " + Num(o.alpha) +
                                " [1/s] is not allowed; need 0 < alpha < inf");
  }
  if (!std::isfinite(o.verify_tolerance) || o.verify_tolerance <= 0.0 ||
      o.verify_tolerance > 1e-2) {
    throw std::invalid_argument("SynthesisOptions: verify_tolerance = " + Num(o.verify_tolerance) +
                                " is not allowed; need 0 < verify_tolerance <= 0.01");
  }
  if (!std::isfinite(o.alpha_margin) || o.alpha_margin < 0.0 || o.alpha_margin > 1.0) {
    throw std::invalid_argument("SynthesisOptions: alpha_margin = " + Num(o.alpha_margin) +
                                " is not allowed; need 0 <= alpha_margin <= 1");
  }
  if (!std::isfinite(o.solver_scale) || o.solver_scale < 0.0) {
    throw std::invalid_argument("SynthesisOptions: solver_scale = " + Num(o.solver_scale) +
                                " is not allowed; need 0 (automatic) or > 0");
  }
}

}  // namespace

void PolytopicSystem::Validate() const {
  if (A0.size() == 0) throw std::invalid_argument("PolytopicSystem: A0 is empty");
  if (B0.size() == 0) throw std::invalid_argument("PolytopicSystem: B0 is empty");
  const Eigen::Index n = A0.rows();
  const Eigen::Index m = B0.cols();
  RequireShape(A0, n, n, "A0");
  RequireShape(B0, n, m, "B0");
  if (static_cast<int>(uncertain.size()) > kMaxUncertain) {
    throw std::invalid_argument("PolytopicSystem: uncertain has " +
                                std::to_string(uncertain.size()) + " directions; at most " +
                                std::to_string(kMaxUncertain) + " are allowed");
  }
  for (std::size_t i = 0; i < uncertain.size(); ++i) {
    const UncertainDirection& d = uncertain[i];
    const std::string name = "uncertain[" + std::to_string(i) + "]";
    RequireShape(d.dA, n, n, name + ".dA");
    RequireShape(d.dB, n, m, name + ".dB");
    if (!std::isfinite(d.min) || !std::isfinite(d.max)) {
      throw std::invalid_argument("PolytopicSystem: " + name + ".min/max must be finite (min = " +
                                  Num(d.min) + ", max = " + Num(d.max) + ")");
    }
    if (d.min > d.max) {
      throw std::invalid_argument("PolytopicSystem: " + name + ".min = " + Num(d.min) +
                                  " exceeds " + name + ".max = " + Num(d.max));
    }
  }
}

std::vector<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>> PolytopicSystem::Vertices() const {
  Validate();
  const std::size_t l = uncertain.size();
  std::vector<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>> out;
  out.reserve(std::size_t{1} << l);
  for (std::size_t j = 0; j < (std::size_t{1} << l); ++j) {
    Eigen::MatrixXd A = A0;
    Eigen::MatrixXd B = B0;
    for (std::size_t i = 0; i < l; ++i) {
      const double psi = ((j >> i) & 1U) ? uncertain[i].max : uncertain[i].min;
      A += psi * uncertain[i].dA;
      B += psi * uncertain[i].dB;
    }
    out.emplace_back(std::move(A), std::move(B));
  }
  return out;
}

const char* ToString(SynthesisStatus status) {
  switch (status) {
    case SynthesisStatus::kOptimal: return "optimal";
    case SynthesisStatus::kInfeasible: return "infeasible";
    case SynthesisStatus::kNumericalTrouble: return "numerical_trouble";
    case SynthesisStatus::kVerificationFailed: return "verification_failed";
  }
  return "unknown";
}

Verification VerifySynthesis(const PolytopicSystem& system, double alpha, const Eigen::MatrixXd& S,
                             const Eigen::MatrixXd& L, double beta, double tolerance) {
  const auto vertices = system.Vertices();  // validates
  const int n = system.n();
  const int m = system.m();
  if (S.rows() != n || S.cols() != n || L.rows() != m || L.cols() != n) {
    throw std::invalid_argument("VerifySynthesis: S must be " + std::to_string(n) + " x " +
                                std::to_string(n) + " and L " + std::to_string(m) + " x " +
                                std::to_string(n) + "; got S " + Dims(S) + ", L " + Dims(L));
  }
  Verification v;
  v.tolerance = tolerance;
  auto fail = [&v](const std::string& why) {
    if (v.failure.empty()) v.failure = why;
  };
  if (!S.allFinite() || !L.allFinite() || !std::isfinite(beta)) {
    v.failure = "S, L or beta has a non-finite entry";
    return v;
  }
  const Eigen::MatrixXd Ss = Sym(S);
  const double eps = std::numeric_limits<double>::epsilon();

  // S - I >= 0 (absolute: S >= (1 - tol) I keeps K K^T <= beta / (1 - tol)).
  v.min_s_minus_identity_eigenvalue = MinEigenvalue(Ss - Eigen::MatrixXd::Identity(n, n));
  if (v.min_s_minus_identity_eigenvalue < -tolerance) {
    fail("S - I has eigenvalue " + Num(v.min_s_minus_identity_eigenvalue) + " < -" +
         Num(tolerance));
  }
  const Eigen::LLT<Eigen::MatrixXd> s_llt(Ss);
  if (s_llt.info() != Eigen::Success) {
    fail("S is not positive definite");
    return v;
  }
  const double lambda_min_s = MinEigenvalue(Ss);

  // Schur block, relative to its size.
  Eigen::MatrixXd schur(m + n, m + n);
  schur << beta * Eigen::MatrixXd::Identity(m, m), L, L.transpose(), Ss;
  v.min_schur_block_eigenvalue = MinEigenvalue(schur);
  const double schur_scale = std::max({1.0, std::abs(beta), MaxEigenvalue(Ss)});
  if (v.min_schur_block_eigenvalue < -tolerance * schur_scale) {
    fail("[[beta I, L], [L^T, S]] has eigenvalue " + Num(v.min_schur_block_eigenvalue) + " < -" +
         Num(tolerance * schur_scale));
  }

  const Eigen::MatrixXd K = s_llt.solve(L.transpose()).transpose();  // K = L S^-1
  const Eigen::MatrixXd P = Sym(s_llt.solve(Eigen::MatrixXd::Identity(n, n)));
  const double lambda_min_p = MinEigenvalue(P);
  v.k_s_kt_over_beta = beta > 0.0 ? MaxEigenvalue(Sym(K * Ss * K.transpose())) / beta
                                   : std::numeric_limits<double>::infinity();
  if (!(v.k_s_kt_over_beta <= 1.0 + tolerance)) {
    fail("lambda_max(K S K^T) / beta = " + Num(v.k_s_kt_over_beta) + " > 1 + " + Num(tolerance));
  }

  v.max_vertex_lmi_eigenvalue = -std::numeric_limits<double>::infinity();
  v.max_closed_loop_real_part = -std::numeric_limits<double>::infinity();
  v.max_lyapunov_decay_eigenvalue = -std::numeric_limits<double>::infinity();
  v.certified_decay_rate = std::numeric_limits<double>::infinity();
  double cl_slack = 0.0;
  for (std::size_t j = 0; j < vertices.size(); ++j) {
    const auto& [A, B] = vertices[j];
    const Eigen::MatrixXd AS_BL = A * Ss + B * L;
    const Eigen::MatrixXd N = AS_BL + AS_BL.transpose();
    v.max_vertex_lmi_eigenvalue =
        std::max(v.max_vertex_lmi_eigenvalue, MaxEigenvalue(N + 2.0 * alpha * Ss));

    const Eigen::MatrixXd Acl = A + B * K;
    const Eigen::EigenSolver<Eigen::MatrixXd> es(Acl, false);
    v.max_closed_loop_real_part =
        std::max(v.max_closed_loop_real_part, es.eigenvalues().real().maxCoeff());
    // Eigenvalues of a non-normal (possibly defective, at the optimum) matrix carry an error
    // up to ~sqrt(machine eps) ||Acl||.
    cl_slack = std::max(cl_slack, std::sqrt(eps) * Acl.norm());

    const Eigen::MatrixXd Q = Sym(P * Acl + Acl.transpose() * P);
    v.max_lyapunov_decay_eigenvalue =
        std::max(v.max_lyapunov_decay_eigenvalue, MaxEigenvalue(Q + 2.0 * alpha * P));
    // Largest a with Q <= -2 a P: generalised eigenvalues of (Q, P).
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(Q, P,
                                                                        Eigen::EigenvaluesOnly);
    if (ges.info() != Eigen::Success) {
      fail("the generalised eigenvalue problem (P Acl + Acl^T P, P) failed at vertex " +
           std::to_string(j));
      v.certified_decay_rate = 0.0;
    } else {
      v.certified_decay_rate =
          std::min(v.certified_decay_rate, -0.5 * ges.eigenvalues().maxCoeff());
    }
  }

  // A vertex LMI violated by e costs at most e / (2 lambda_min(S)) of decay rate; allow
  // a relative loss of tol.
  const double lmi_allowed = 2.0 * alpha * tolerance * lambda_min_s;
  if (v.max_vertex_lmi_eigenvalue > lmi_allowed) {
    fail("a vertex LMI has eigenvalue " + Num(v.max_vertex_lmi_eigenvalue) + " > " +
         Num(lmi_allowed));
  }
  const double lyap_allowed = 2.0 * alpha * tolerance * lambda_min_p;
  if (v.max_lyapunov_decay_eigenvalue > lyap_allowed) {
    fail("P Acl + Acl^T P + 2 alpha P has eigenvalue " + Num(v.max_lyapunov_decay_eigenvalue) +
         " > " + Num(lyap_allowed));
  }
  if (v.certified_decay_rate < alpha * (1.0 - tolerance)) {
    fail("certified decay rate " + Num(v.certified_decay_rate) + " 1/s < alpha (1 - tol) = " +
         Num(alpha * (1.0 - tolerance)) + " 1/s");
  }
  const double cl_allowed = -alpha * (1.0 - tolerance) + cl_slack;
  if (v.max_closed_loop_real_part > cl_allowed) {
    fail("a closed-loop eigenvalue has real part " + Num(v.max_closed_loop_real_part) + " > " +
         Num(cl_allowed) + " 1/s");
  }
  v.passed = v.failure.empty();
  return v;
}

SynthesisResult SynthesizeStateFeedback(const PolytopicSystem& system,
                                        const SynthesisOptions& options) {
  system.Validate();
  ValidateOptions(options);
  const auto vertices = system.Vertices();
  const int n = system.n();
  const int m = system.m();

  SynthesisResult r;
  r.alpha = options.alpha;
  const double alpha_solve = options.alpha * (1.0 + options.alpha_margin);

  const auto t0 = std::chrono::steady_clock::now();
  const VariableMap vars{n, m};
  auto solve = [&](double c) {
    return internal::SolveWithCsdp(BuildProblem(vertices, n, m, alpha_solve, c));
  };
  // Scale choice (errata item 5; measurements in docs/lmi.md). CSDP declares the LMIs
  // infeasible once |y| passes dinftol = 1e8, so with S >= I a feasible problem whose beta
  // exceeds ~1e8 (manipulator at alpha = 100) is reported infeasible, and beyond ~1e6 the
  // accuracy drops (code 3). A tiny c is no cure either: C = c I then sinks below CSDP's
  // absolute tolerances. Automatic: solve with c = 1; if beta lands outside [1e-3, 1e5] or the
  // answer is infeasible/inaccurate, estimate beta with smaller c and solve again with
  // c = 1 / sqrt(beta), which puts c and c beta on either side of 1.
  double c = options.solver_scale > 0.0 ? options.solver_scale : 1.0;
  internal::CsdpOutcome out = solve(c);
  bool probed = false;
  if (options.solver_scale == 0.0) {
    auto scaled_beta = [&](const internal::CsdpOutcome& o) { return o.y(vars.Beta()); };
    const bool good = out.return_code == 0 && scaled_beta(out) >= 1e-3 && scaled_beta(out) <= 1e5;
    if (!good) {
      double beta_estimate = std::numeric_limits<double>::quiet_NaN();
      if (out.return_code == 0 || out.return_code == 3) {
        beta_estimate = scaled_beta(out) / c;
      } else {
        probed = true;
        for (const double c_probe : {1e-4, 1e-8}) {
          const internal::CsdpOutcome probe = solve(c_probe);
          if (probe.return_code == 0 || probe.return_code == 3) {
            beta_estimate = scaled_beta(probe) / c_probe;
            break;
          }
        }
      }
      if (std::isfinite(beta_estimate) && beta_estimate > 0.0) {
        const double c_new = 1.0 / std::sqrt(beta_estimate);
        internal::CsdpOutcome second = solve(c_new);
        // Keep the first answer only if it was usable and the second is not.
        const bool second_usable = second.return_code == 0 || second.return_code == 3;
        const bool first_usable = out.return_code == 0 || out.return_code == 3;
        if (second_usable || !first_usable) {
          out = std::move(second);
          c = c_new;
        }
      }
    }
  }
  r.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.csdp_return_code = out.return_code;
  r.solver_scale = c;

  if (out.return_code == 1 || out.return_code == 2) {
    r.status = SynthesisStatus::kInfeasible;
    std::ostringstream os;
    if (out.return_code == 2) {
      // Certificate X >= 0 with A(X) = 0 and tr(C X) > 0: no (S, L, beta) satisfies the LMIs.
      os << "no S, L satisfy the LMIs of Lemma 2.1.1 for alpha = " << options.alpha
         << " 1/s over the " << vertices.size()
         << " vertices (CSDP: dual infeasible, certificate tr(C X) = " << out.primal_objective
         << ")";
      if (probed) os << "; also infeasible when solved with S >= 1e-4 I and S >= 1e-8 I";
    } else {
      os << "CSDP reports the SDP primal infeasible (code 1): " << internal::DescribeCsdpCode(1);
    }
    r.reason = os.str();
    return r;
  }
  if (out.return_code != 0 && out.return_code != 3) {
    r.status = SynthesisStatus::kNumericalTrouble;
    r.reason = "CSDP stopped with code " + std::to_string(out.return_code) + ": " +
               internal::DescribeCsdpCode(out.return_code);
    return r;
  }

  r.S.resize(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) r.S(i, j) = out.y(vars.S(i, j)) / c;
  }
  r.L.resize(m, n);
  for (int col = 0; col < n; ++col) {
    for (int row = 0; row < m; ++row) r.L(row, col) = out.y(vars.L(row, col)) / c;
  }
  r.beta = out.y(vars.Beta()) / c;
  const Eigen::LLT<Eigen::MatrixXd> s_llt(r.S);
  if (s_llt.info() == Eigen::Success) {
    r.K = s_llt.solve(r.L.transpose()).transpose();
    r.P = Sym(s_llt.solve(Eigen::MatrixXd::Identity(n, n)));
    r.lambda_min_P = MinEigenvalue(r.P);
  }
  r.verification = VerifySynthesis(system, options.alpha, r.S, r.L, r.beta,
                                    options.verify_tolerance);
  if (!r.verification.passed) {
    r.status = SynthesisStatus::kVerificationFailed;
    r.reason = "CSDP reported " + internal::DescribeCsdpCode(out.return_code) +
               ", but the eigenvalue check failed: " + r.verification.failure;
    return r;
  }
  r.status = SynthesisStatus::kOptimal;
  if (out.return_code == 3) {
    r.reason = "CSDP solved to reduced accuracy only; the eigenvalue check passed";
  }
  return r;
}

}  // namespace arclmi::lmi
