#pragma once
/// @file
/// Polytopic state-feedback synthesis, Lemma 2.1.1 of the thesis (with the Schur block of
/// errata item 1): minimise beta over S, L subject to, at every vertex (A_j, B_j),
///   A_j S + B_j L + S A_j^T + L^T B_j^T + 2 alpha S <= 0,   S >= I,   [[beta I_m, L], [L^T, S]] >=
///   0,
/// then K = L S^-1 and P = S^-1, so that u = K x gives V = x^T P x decay rate alpha.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace arclmi::lmi {

/// Size limits of a synthesis (README "Limits", measurements in docs/lmi.md): the largest
/// accepted problem solves in about 3 minutes on one core and in under 100 MB. The time of a
/// CSDP solve grows with the number of vertex blocks and the square of the decision variables,
/// so the last limit bounds their product; the others bound each dimension on its own.
inline constexpr int kMaxStates = 40;       ///< n, the rows of A0
inline constexpr int kMaxInputs = 40;       ///< m, the columns of B0
inline constexpr int kMaxUncertain = 16;    ///< l, uncertain parameters (2^l vertices)
inline constexpr double kMaxSdpSize = 1e6;  ///< 2^l (n (n + 1) / 2 + m n + 1)^2

/// Decision variables of the SDP of Lemma 2.1.1: n (n + 1) / 2 (S) + m n (L) + 1 (beta).
[[nodiscard]] double DecisionVariables(int n, int m);
/// 2^l DecisionVariables(n, m)^2, the measure limited by kMaxSdpSize.
[[nodiscard]] double SdpSize(int n, int m, int l);

/// One uncertain direction psi_i of A = A0 + sum psi_i dA_i, B = B0 + sum psi_i dB_i.
struct UncertainDirection {
  Eigen::MatrixXd dA;  ///< n x n (zeros if the direction does not enter A)
  Eigen::MatrixXd dB;  ///< n x m (zeros if the direction does not enter B)
  double min = 0.0;    ///< a_i <= psi_i
  double max = 0.0;    ///< psi_i <= b_i
};

/// x_dot = A(psi) x + B(psi) u with psi in a box: the system (2.8)-(2.10).
struct PolytopicSystem {
  Eigen::MatrixXd A0;  ///< n x n
  Eigen::MatrixXd B0;  ///< n x m
  std::vector<UncertainDirection> uncertain;

  /// Throws std::invalid_argument naming the field (dimension mismatch, min > max,
  /// non-finite entry, empty matrices, a size beyond the limits above).
  void Validate() const;
  /// The 2^l vertex pairs (A_j, B_j); vertex j takes psi_i = max if bit i of j is set.
  [[nodiscard]] std::vector<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>> Vertices() const;
  [[nodiscard]] int n() const { return static_cast<int>(A0.rows()); }
  [[nodiscard]] int m() const { return static_cast<int>(B0.cols()); }
};

struct SynthesisOptions {
  double alpha = 1.0;  ///< [1/s] required decay rate, > 0
  /// Relative tolerance of the independent eigenvalue verification (SDP interior-point
  /// accuracy); see Verification for how each check uses it. In (0, 1e-2].
  double verify_tolerance = 1e-6;
  /// Relative safety margin: the SDP is solved for alpha (1 + alpha_margin), so that the
  /// result verifies at alpha with room for the solver's last digits. >= 0.
  double alpha_margin = 0.0;
  /// The problem is homogeneous in (S, L, beta): it is solved with S >= solver_scale I and
  /// the solution divided by solver_scale (errata item 5: keeps CSDP's numbers near 1 when
  /// beta is large). 0 chooses it automatically; otherwise > 0.
  double solver_scale = 0.0;
  /// Called before each CSDP solve with its number (1-based) and its scale c (S >= c I), for a
  /// progress line; the synthesis itself never prints. Empty: none.
  std::function<void(int solve, double scale)> progress;
};

enum class SynthesisStatus {
  kOptimal,            ///< solved and verified
  kInfeasible,         ///< no (S, L) satisfies the LMIs; reason says which certificate
  kNumericalTrouble,   ///< the solver stopped without a trustworthy answer
  kVerificationFailed  ///< the solver claimed success but the eigenvalue check failed
};

/// Independent check of a result with Eigen; every number is the worst case over vertices.
/// tol is the relative tolerance; the decisive, scale-free check is certified_decay_rate, and
/// the raw eigenvalues are held to what it implies (docs/lmi.md).
struct Verification {
  bool passed = false;
  /// of A_j S + B_j L + (.)^T + 2 alpha S; must be <= 2 alpha tol lambda_max(S)
  double max_vertex_lmi_eigenvalue = 0.0;
  double min_s_minus_identity_eigenvalue = 0.0;  ///< of S - I; must be >= -tol
  /// of [[beta I, L], [L^T, S]]; must be >= -tol max(1, beta, lambda_max(S))
  double min_schur_block_eigenvalue = 0.0;
  /// [1/s] of eig(A_j + B_j K); must be <= -alpha (1 - tol) + sqrt(machine eps) ||Acl_j||_F
  /// (eigenvalues of a non-normal matrix carry that much rounding)
  double max_closed_loop_real_part = 0.0;
  /// of P Acl_j + Acl_j^T P + 2 alpha P; must be <= 2 alpha tol lambda_max(P)
  double max_lyapunov_decay_eigenvalue = 0.0;
  /// lambda_max(K S K^T) / max(beta, tol); must be <= 1 + tol (beta = 0 when K = 0 is optimal).
  /// beta itself must be >= 0 (it bounds lambda_max(K S K^T) >= 0): a negative beta fails.
  double k_s_kt_over_beta = 0.0;
  /// [1/s] the largest a with P Acl_j + Acl_j^T P <= -2 a P at every vertex (generalised
  /// eigenvalues of (P Acl_j + Acl_j^T P, P)); must be >= alpha (1 - tol). This is the
  /// guarantee of Lemma 2.1.1 actually delivered by the numbers.
  double certified_decay_rate = 0.0;
  double tolerance = 0.0;  ///< the relative tolerance used
  std::string failure;     ///< which check failed, empty if passed
};

struct SynthesisResult {
  SynthesisStatus status = SynthesisStatus::kNumericalTrouble;
  std::string reason;          ///< human-readable; set for every status other than kOptimal
  double alpha = 0.0;          ///< [1/s]
  Eigen::MatrixXd S, L, K, P;  ///< K = L S^-1 (m x n), P = S^-1 (n x n)
  double beta = 0.0;           ///< minimal bound on K S K^T (not ||K||^2; errata item 2)
  double lambda_min_P = 0.0;   ///< smallest eigenvalue of P, for the bound (2.40)
  Verification verification;
  double solve_time_s = 0.0;  ///< [s] wall time of the SDP solve (set-up + CSDP)
  int csdp_return_code = -1;  ///< CSDP's raw code (0 solved, 1/2 infeasible, 3 reduced, ...)
  double solver_scale = 0.0;  ///< the c of S >= c I used by the solve that was kept
  int csdp_solves = 0;        ///< CSDP calls made (1 unless the automatic scale search ran)
  /// kInfeasible only: CSDP's Farkas certificate, checked with Eigen, proves that no solution
  /// has ||(S upper triangle, L, beta)||_2 below this (inf: exact certificate; 0: none).
  double infeasibility_radius = 0.0;
  [[nodiscard]] bool ok() const { return status == SynthesisStatus::kOptimal; }
};

[[nodiscard]] const char* ToString(SynthesisStatus status);

/// Solves Lemma 2.1.1 with CSDP (docs/lmi.md). Never prints and never reads files (CSDP's
/// param.csdp is ignored: parameters are set in code). CSDP keeps static work arrays, so
/// solves are serialised behind one process-wide mutex: safe to call from several threads,
/// but they do not run in parallel. With solver_scale = 0 it may call CSDP up to 6 times
/// (scale search); the result always carries the Verification of the answer it kept.
/// kInfeasible comes with CSDP's certificate checked by Eigen (infeasibility_radius).
/// When CSDP's beta is below 0 (the optimum is beta = 0: the open loop already decays at alpha,
/// and the interior point lands a rounding error below it), K = 0, L = 0, beta = 0 with CSDP's S
/// is verified instead, and kept if it passes (reason says so).
/// Throws std::invalid_argument for a malformed problem (see PolytopicSystem::Validate,
/// alpha <= 0 or not finite, options out of range); an infeasible problem is a result, not
/// an exception.
[[nodiscard]] SynthesisResult SynthesizeStateFeedback(const PolytopicSystem& system,
                                                      const SynthesisOptions& options);

/// Runs the eigenvalue checks of Verification on any (S, L, beta) for `system`, with the
/// relative `tolerance` (see Verification). Throws std::invalid_argument for a malformed
/// system or S, L of the wrong size; never throws for a bad design (passed = false).
[[nodiscard]] Verification VerifySynthesis(const PolytopicSystem& system, double alpha,
                                           const Eigen::MatrixXd& S, const Eigen::MatrixXd& L,
                                           double beta, double tolerance);

}  // namespace arclmi::lmi
