// Lemma 2.1.1 as a CSDP problem, and its independent verification (docs/lmi.md).
#include "arclmi/lmi/synthesis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "csdp_backend.hpp"
#include "synthesis_memo_internal.hpp"

namespace arclmi::lmi {
namespace {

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
    throw std::invalid_argument("PolytopicSystem: " + field +
                                " has a non-finite entry (NaN or Inf)");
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
    std::vector<Eigen::MatrixXd> f(static_cast<std::size_t>(k), Eigen::MatrixXd::Zero(size, size));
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
  if (n > kMaxStates) {
    throw std::invalid_argument("PolytopicSystem: A0 has " + std::to_string(n) +
                                " states; at most " + std::to_string(kMaxStates) + " are allowed");
  }
  if (m > kMaxInputs) {
    throw std::invalid_argument("PolytopicSystem: B0 has " + std::to_string(m) +
                                " inputs; at most " + std::to_string(kMaxInputs) + " are allowed");
  }
  if (static_cast<int>(uncertain.size()) > kMaxUncertain) {
    throw std::invalid_argument("PolytopicSystem: uncertain has " +
                                std::to_string(uncertain.size()) + " directions; at most " +
                                std::to_string(kMaxUncertain) + " are allowed");
  }
  if (const double size =
          SdpSize(static_cast<int>(n), static_cast<int>(m), static_cast<int>(uncertain.size()));
      size > kMaxSdpSize) {
    throw std::invalid_argument("PolytopicSystem: 2^" + std::to_string(uncertain.size()) +
                                " vertices x " + Num(DecisionVariables(n, m)) +
                                "^2 decision variables = " + Num(size) + " exceeds the limit " +
                                Num(kMaxSdpSize));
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

double DecisionVariables(int n, int m) {
  return 0.5 * n * (n + 1.0) + static_cast<double>(m) * n + 1.0;
}

double SdpSize(int n, int m, int l) {
  const double k = DecisionVariables(n, m);
  return std::ldexp(k * k, l);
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
    case SynthesisStatus::kOptimal:
      return "optimal";
    case SynthesisStatus::kInfeasible:
      return "infeasible";
    case SynthesisStatus::kNumericalTrouble:
      return "numerical_trouble";
    case SynthesisStatus::kVerificationFailed:
      return "verification_failed";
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

  // beta bounds lambda_max(K S K^T) >= 0: a negative one is no bound, whatever the tolerance.
  if (beta < 0.0) {
    fail("beta = " + Num(beta) + " < 0, but it bounds lambda_max(K S K^T) >= 0");
  }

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
  // beta is 0 when K = 0 is optimal (the open loop already decays at alpha): divide by a
  // floor of tol so that 0 / 0 reads as satisfied (beta < 0 failed above).
  v.k_s_kt_over_beta = MaxEigenvalue(Sym(K * Ss * K.transpose())) / std::max(beta, tolerance);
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

  // The decisive check is the certified decay rate (scale-free). The raw eigenvalues are
  // held to what it implies: N_j + 2 alpha (1 - tol) S <= 0 gives
  // N_j + 2 alpha S <= 2 alpha tol S <= 2 alpha tol lambda_max(S) I, and likewise in P.
  // (Dividing by lambda_min instead would be sufficient but needlessly strict when S is
  // ill-conditioned, as at a flat optimum with cond(S) ~ 1e5.)
  const double lmi_allowed = 2.0 * alpha * tolerance * MaxEigenvalue(Ss);
  if (v.max_vertex_lmi_eigenvalue > lmi_allowed) {
    fail("a vertex LMI has eigenvalue " + Num(v.max_vertex_lmi_eigenvalue) + " > " +
         Num(lmi_allowed));
  }
  const double lyap_allowed = 2.0 * alpha * tolerance * MaxEigenvalue(P);
  if (v.max_lyapunov_decay_eigenvalue > lyap_allowed) {
    fail("P Acl + Acl^T P + 2 alpha P has eigenvalue " + Num(v.max_lyapunov_decay_eigenvalue) +
         " > " + Num(lyap_allowed));
  }
  if (v.certified_decay_rate < alpha * (1.0 - tolerance)) {
    fail("certified decay rate " + Num(v.certified_decay_rate) +
         " 1/s < alpha (1 - tol) = " + Num(alpha * (1.0 - tolerance)) + " 1/s");
  }
  const double cl_allowed = -alpha * (1.0 - tolerance) + cl_slack;
  if (v.max_closed_loop_real_part > cl_allowed) {
    fail("a closed-loop eigenvalue has real part " + Num(v.max_closed_loop_real_part) + " > " +
         Num(cl_allowed) + " 1/s");
  }
  v.passed = v.failure.empty();
  return v;
}

namespace {

bool Usable(int code) { return code == 0 || code == 3; }

// One CSDP attempt turned into a (not yet classified) result: S, L, beta rescaled by 1/c,
// K, P and the verification.
SynthesisResult FromOutcome(const PolytopicSystem& system, const SynthesisOptions& options,
                            const internal::CsdpOutcome& out, double c) {
  const int n = system.n();
  const int m = system.m();
  const VariableMap vars{n, m};
  SynthesisResult r;
  r.alpha = options.alpha;
  r.csdp_return_code = out.return_code;
  r.solver_scale = c;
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
  r.verification =
      VerifySynthesis(system, options.alpha, r.S, r.L, r.beta, options.verify_tolerance);
  if (!r.verification.passed && r.beta < 0.0 && s_llt.info() == Eigen::Success) {
    // The optimum beta = 0 (K = 0) reached from below by rounding: check K = 0 itself.
    const Eigen::MatrixXd L0 = Eigen::MatrixXd::Zero(m, n);
    Verification v0 =
        VerifySynthesis(system, options.alpha, r.S, L0, 0.0, options.verify_tolerance);
    if (v0.passed) {
      std::ostringstream why;
      why << "beta = 0, K = 0: the open loop already decays at alpha (CSDP's beta "
          << std::setprecision(3) << r.beta << " < 0 is rounding of 0; K = 0 verified)";
      r.L = L0;
      r.K = Eigen::MatrixXd::Zero(m, n);
      r.beta = 0.0;
      r.verification = std::move(v0);
      r.status = SynthesisStatus::kOptimal;
      r.reason = why.str();
      return r;
    }
  }
  if (r.verification.passed) {
    r.status = SynthesisStatus::kOptimal;
    if (out.return_code == 3) {
      r.reason = "CSDP solved to reduced accuracy only; the eigenvalue check passed";
    }
  } else {
    r.status = SynthesisStatus::kVerificationFailed;
    r.reason = "CSDP reported " + internal::DescribeCsdpCode(out.return_code) +
               ", but the eigenvalue check failed: " + r.verification.failure;
  }
  return r;
}

// Checks CSDP's infeasibility certificate with Eigen. X >= 0 (projected onto the PSD cone)
// with r_k = sum_b <F_bk, X_b> and t = sum_b <C_b, X_b> > 0 gives, for any feasible y,
// 0 <= <sum_k y_k F_k - C, X> = y^T r - t, so ||y|| >= t / ||r||: no solution of the scaled
// problem is shorter than that, and none of the original one shorter than t / (c ||r||).
// Returns that radius (in the norm of the vector of S's upper triangle, L and beta), or 0 if
// X certifies nothing.
double CertifiedInfeasibilityRadius(const internal::DualLmiProblem& p,
                                    const std::vector<Eigen::MatrixXd>& X, double c) {
  if (X.size() != p.C.size()) return 0.0;
  std::vector<Eigen::MatrixXd> Xp;
  for (const Eigen::MatrixXd& x : X) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Sym(x));
    const Eigen::VectorXd lambda = es.eigenvalues().cwiseMax(0.0);
    Xp.push_back(es.eigenvectors() * lambda.asDiagonal() * es.eigenvectors().transpose());
  }
  double t = 0.0;
  Eigen::VectorXd r = Eigen::VectorXd::Zero(p.num_vars);
  for (std::size_t b = 0; b < p.C.size(); ++b) {
    t += (p.C[b].array() * Xp[b].array()).sum();
    for (std::size_t k = 0; k < p.F[b].size(); ++k) {
      if (p.F[b][k].size() == 0) continue;
      r(static_cast<Eigen::Index>(k)) += (p.F[b][k].array() * Xp[b].array()).sum();
    }
  }
  if (!(t > 0.0)) return 0.0;
  const double r_norm = r.norm();
  if (r_norm == 0.0) return std::numeric_limits<double>::infinity();
  return t / (c * r_norm);
}

std::string ScaleText(double c) {
  std::ostringstream os;
  os << "S >= " << c << " I";
  return os.str();
}

// The solve behind SynthesizeStateFeedback, on a validated problem.
SynthesisResult Solve(const PolytopicSystem& system, const SynthesisOptions& options) {
  const auto vertices = system.Vertices();
  const int n = system.n();
  const int m = system.m();
  const VariableMap vars{n, m};
  const double alpha_solve = options.alpha * (1.0 + options.alpha_margin);

  const auto t0 = std::chrono::steady_clock::now();
  struct Attempt {
    double c;
    internal::CsdpOutcome out;
  };
  std::vector<Attempt> attempts;
  auto solve = [&](double c) -> const Attempt& {
    if (options.progress) options.progress(static_cast<int>(attempts.size()) + 1, c);
    attempts.push_back({c, internal::SolveWithCsdp(BuildProblem(vertices, n, m, alpha_solve, c))});
    return attempts.back();
  };

  // Scale choice (errata item 5; measurements in docs/lmi.md). The problem is homogeneous,
  // so S >= c I with the solution divided by c is the same problem for every c > 0, but not
  // for CSDP: it declares the LMIs infeasible once |y| passes dinftol = 1e8, so with c = 1 a
  // feasible problem whose beta exceeds ~1e8 (manipulator at alpha = 100) is reported
  // infeasible, and beyond ~1e6 the accuracy drops (code 3) or it stalls (codes 5-7). A tiny
  // c alone is no cure: C = c I then sinks below CSDP's absolute tolerances. Automatic: solve
  // with c = 1; if that is not a full-accuracy answer with c beta in [1e-3, 1e5], find an
  // estimate of beta (probing c = 1e-2 ... 1e-8 if needed) and solve again with
  // c = 1 / sqrt(beta), which puts c and c beta on either side of 1.
  const bool automatic = options.solver_scale == 0.0;
  const Attempt& first = solve(automatic ? 1.0 : options.solver_scale);
  const double first_beta = first.out.y(vars.Beta());
  const bool first_good = first.out.return_code == 0 && first_beta >= 1e-3 && first_beta <= 1e5;
  if (automatic && !first_good) {
    double beta_estimate = Usable(first.out.return_code) ? first_beta : -1.0;
    if (!Usable(first.out.return_code)) {
      for (const double c_probe : {1e-2, 1e-4, 1e-6, 1e-8}) {
        const Attempt& probe = solve(c_probe);
        if (Usable(probe.out.return_code)) {
          beta_estimate = probe.out.y(vars.Beta()) / c_probe;
          break;
        }
      }
    }
    if (std::isfinite(beta_estimate) && beta_estimate > 0.0) {
      (void)solve(1.0 / std::sqrt(beta_estimate));
    }
  }
  const double solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Prefer a verified full-accuracy answer, then a verified reduced-accuracy one, then (to
  // report it) an unverified one; the latest attempt wins a tie (it has the better scale).
  std::optional<SynthesisResult> best;
  auto rank = [](const SynthesisResult& r) {
    return r.ok() ? (r.csdp_return_code == 0 ? 3 : 2) : 1;
  };
  for (const Attempt& a : attempts) {
    if (!Usable(a.out.return_code)) continue;
    SynthesisResult r = FromOutcome(system, options, a.out, a.c);
    if (!best || rank(r) >= rank(*best)) best = std::move(r);
  }
  std::string tried;
  for (const Attempt& a : attempts) {
    tried += (tried.empty() ? "" : ", ") + ScaleText(a.c) + ": code " +
             std::to_string(a.out.return_code);
  }
  if (best) {
    best->solve_time_s = solve_time_s;
    best->csdp_solves = static_cast<int>(attempts.size());
    if (!best->ok()) best->reason += " (CSDP attempts: " + tried + ")";
    return *best;
  }

  // No usable answer: infeasible if CSDP produced an infeasibility certificate at any scale,
  // otherwise numerical trouble.
  SynthesisResult r;
  r.alpha = options.alpha;
  r.solve_time_s = solve_time_s;
  r.csdp_solves = static_cast<int>(attempts.size());
  // Of several certificates keep the strongest (CSDP stops once |y| passes dinftol = 1e8, so
  // a certificate at scale c excludes solutions up to about 1e8 / c).
  const Attempt* certificate = nullptr;
  double radius = -1.0;
  for (const Attempt& a : attempts) {
    if (a.out.return_code != 2 && a.out.return_code != 1) continue;
    const double ra = a.out.return_code == 2
                          ? CertifiedInfeasibilityRadius(
                                BuildProblem(vertices, n, m, alpha_solve, a.c), a.out.X, a.c)
                          : 0.0;
    if (certificate == nullptr || ra > radius) {
      certificate = &a;
      radius = ra;
    }
  }
  if (certificate != nullptr) {
    r.status = SynthesisStatus::kInfeasible;
    r.csdp_return_code = certificate->out.return_code;
    r.solver_scale = certificate->c;
    std::ostringstream os;
    if (certificate->out.return_code == 2) {
      r.infeasibility_radius = radius;
      os << "no S, L satisfy the LMIs of Lemma 2.1.1 for alpha = " << options.alpha
         << " 1/s over the " << vertices.size() << " vertices (CSDP: dual infeasible; its "
         << "certificate, checked with Eigen, excludes every solution with |(S, L, beta)| < "
         << std::setprecision(3) << r.infeasibility_radius << ")";
    } else {
      os << "CSDP reports the SDP primal infeasible (the objective unbounded below)";
    }
    if (attempts.size() > 1) os << "; CSDP attempts: " << tried;
    r.reason = os.str();
    return r;
  }
  r.status = SynthesisStatus::kNumericalTrouble;
  r.csdp_return_code = attempts.back().out.return_code;
  r.solver_scale = attempts.back().c;
  r.reason = "CSDP found no usable answer (" + internal::DescribeCsdpCode(r.csdp_return_code) +
             "); attempts: " + tried;
  return r;
}

}  // namespace

SynthesisResult SynthesizeStateFeedback(const PolytopicSystem& system,
                                        const SynthesisOptions& options) {
  system.Validate();
  ValidateOptions(options);
  if (auto kept = internal::MemoLookup(system, options)) return *std::move(kept);
  SynthesisResult result = Solve(system, options);
  internal::MemoKeep(system, options, result);
  return result;
}

}  // namespace arclmi::lmi
