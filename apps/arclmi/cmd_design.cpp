// arclmi design FILE.yaml [--json]: Lemma 2.1.1 for a polytope file (docs/lmi.md).
// Exit 0 only for a verified optimal design; 1 infeasible / not verified / solver trouble,
// 3 malformed file, 4 unreadable file. One-line reason on stderr for every failure.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "arclmi/config/polytope_file.hpp"
#include "arclmi/config/yaml_view.hpp"
#include "arclmi/lmi/synthesis.hpp"
#include "commands.hpp"

namespace arclmi::app {
namespace {

nlohmann::ordered_json MatrixJson(const Eigen::MatrixXd& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

// A number for JSON; NaN/Inf (e.g. no design) become null.
nlohmann::ordered_json Number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

std::string Fmt(double v, int precision = 6) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

std::string MatrixText(const Eigen::MatrixXd& m, const std::string& indent) {
  std::ostringstream os;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    os << (i == 0 ? "[" : indent + " ") << "[";
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      os << (j == 0 ? "" : ", ") << std::setw(12) << Fmt(m(i, j), 6);
    }
    os << "]" << (i + 1 == m.rows() ? "]" : ",\n");
  }
  return os.str();
}

double BoundFactor(const lmi::SynthesisResult& r) {
  // Errata item 4: ||z(t)|| <= sqrt(eps / (lambda_min(P) alpha)) = factor sqrt(eps).
  if (!(r.lambda_min_P > 0.0)) return std::nan("");
  return 1.0 / std::sqrt(r.lambda_min_P * r.alpha);
}

nlohmann::ordered_json ResultJson(const config::PolytopeFile& file, const std::string& path,
                                  const lmi::SynthesisResult& r) {
  const lmi::Verification& v = r.verification;
  const bool designed = r.K.size() > 0;
  nlohmann::ordered_json j;
  j["file"] = path;
  j["name"] = file.name;
  j["status"] = lmi::ToString(r.status);
  j["reason"] = r.reason;
  j["verified"] = r.ok() && v.passed;
  j["alpha"] = r.alpha;
  j["n"] = file.system.n();
  j["m"] = file.system.m();
  j["l"] = file.system.uncertain.size();
  j["psi_names"] = file.psi_names;
  j["vertices"] = std::size_t{1} << file.system.uncertain.size();
  j["K"] = designed ? MatrixJson(r.K) : nlohmann::ordered_json();
  j["P"] = designed ? MatrixJson(r.P) : nlohmann::ordered_json();
  j["S"] = designed ? MatrixJson(r.S) : nlohmann::ordered_json();
  j["L"] = designed ? MatrixJson(r.L) : nlohmann::ordered_json();
  j["beta"] = designed ? Number(r.beta) : nlohmann::ordered_json();
  j["lambda_min_P"] = designed ? Number(r.lambda_min_P) : nlohmann::ordered_json();
  j["bound_factor"] = designed ? Number(BoundFactor(r)) : nlohmann::ordered_json();
  j["solve_time_s"] = r.solve_time_s;
  j["csdp_return_code"] = r.csdp_return_code;
  j["solver_scale"] = r.solver_scale;
  j["csdp_solves"] = r.csdp_solves;
  j["infeasibility_radius"] = r.status == lmi::SynthesisStatus::kInfeasible
                                  ? Number(r.infeasibility_radius)
                                  : nlohmann::ordered_json();
  nlohmann::ordered_json jv;
  jv["passed"] = v.passed;
  jv["failure"] = v.failure;
  jv["tolerance"] = v.tolerance;
  if (designed) {
    jv["max_vertex_lmi_eigenvalue"] = Number(v.max_vertex_lmi_eigenvalue);
    jv["min_s_minus_identity_eigenvalue"] = Number(v.min_s_minus_identity_eigenvalue);
    jv["min_schur_block_eigenvalue"] = Number(v.min_schur_block_eigenvalue);
    jv["max_closed_loop_real_part"] = Number(v.max_closed_loop_real_part);
    jv["max_lyapunov_decay_eigenvalue"] = Number(v.max_lyapunov_decay_eigenvalue);
    jv["k_s_kt_over_beta"] = Number(v.k_s_kt_over_beta);
    jv["certified_decay_rate"] = Number(v.certified_decay_rate);
  }
  j["verification"] = jv;
  return j;
}

void PrintText(const config::PolytopeFile& file, const std::string& path,
               const lmi::SynthesisResult& r) {
  const std::size_t l = file.system.uncertain.size();
  const std::size_t vertices = std::size_t{1} << l;
  std::ostringstream o;
  o << "arclmi design: " << (file.name.empty() ? std::string("(unnamed)") : file.name) << "  ["
    << path << "]\n";
  o << "  system      n = " << file.system.n() << " states, m = " << file.system.m()
    << " inputs, l = " << l << " uncertain parameters (" << vertices << " vertices)\n";
  o << "  status      " << lmi::ToString(r.status) << (r.ok() ? " (verified)" : "") << "\n";
  if (!r.reason.empty()) o << "  reason      " << r.reason << "\n";
  o << "  alpha       " << Fmt(r.alpha) << " 1/s  (||x|| decays at alpha, V = x'Px at 2 alpha)\n";
  if (r.K.size() > 0) {
    const std::string ind(14, ' ');
    o << "  K           " << MatrixText(r.K, ind) << "  (u = K x, thesis sign)\n";
    o << "  P = S^-1    " << MatrixText(r.P, ind) << "\n";
    o << "  beta        " << Fmt(r.beta, 8)
      << "  (minimal bound on lambda_max(K S K^T); ||K||^2 = " << Fmt(r.K.squaredNorm()) << ")\n";
    o << "  lambda_min(P)  " << Fmt(r.lambda_min_P) << "\n";
    o << "  bound factor   1/sqrt(lambda_min(P) alpha) = " << Fmt(BoundFactor(r), 4)
      << " s^1/2  (||z|| <= factor sqrt(eps), (2.40) with errata 4)\n";
    const lmi::Verification& v = r.verification;
    o << "verification (Eigen, worst case over the " << vertices << " vertices, relative tol "
      << Fmt(v.tolerance, 3) << "): " << (v.passed ? "passed" : "FAILED: " + v.failure) << "\n";
    auto line = [&o](const std::string& what, double value, const std::string& need) {
      o << "  " << std::left << std::setw(38) << what << std::right << std::setw(14)
        << Fmt(value, 7) << "  " << need << "\n";
    };
    line("certified decay rate [1/s]", v.certified_decay_rate, "need >= alpha (1 - tol)");
    line("max eig vertex LMI", v.max_vertex_lmi_eigenvalue, "need <= 0 (to tol)");
    line("min eig S - I", v.min_s_minus_identity_eigenvalue, "need >= 0 (to tol)");
    line("min eig [[beta I, L], [L', S]]", v.min_schur_block_eigenvalue, "need >= 0 (to tol)");
    line("max Re eig(A_j + B_j K) [1/s]", v.max_closed_loop_real_part, "need <= -alpha (to tol)");
    line("max eig P Acl + Acl'P + 2 alpha P", v.max_lyapunov_decay_eigenvalue,
         "need <= 0 (to tol)");
    line("lambda_max(K S K') / beta", v.k_s_kt_over_beta, "need <= 1 (to tol)");
  }
  o << "  solve time  " << Fmt(r.solve_time_s * 1e3, 3) << " ms  (" << r.csdp_solves
    << " CSDP call(s); kept: code " << r.csdp_return_code << ", S >= " << Fmt(r.solver_scale, 3)
    << " I)\n";
  std::cout << o.str();
}

struct DesignArgs {
  std::string file;
  bool json = false;
};

int RunDesign(const DesignArgs& args) {
  const std::filesystem::path path(args.file);
  config::PolytopeFile file;
  try {
    file = config::LoadPolytopeFile(path);  // one open: a FIFO or a pipe works
  } catch (const config::FileReadError& e) {
    std::cerr << "arclmi design: " << e.what() << "\n";
    return e.too_large() ? kExitBadInput : kExitIoError;
  } catch (const config::ConfigError& e) {
    std::cerr << "arclmi design: " << e.what() << "\n";
    return kExitBadInput;
  }
  // On a terminal: a line per CSDP solve (a large problem takes minutes; README "Limits").
  if (isatty(STDERR_FILENO) != 0) {
    const auto t0 = std::chrono::steady_clock::now();
    const double vertices = std::ldexp(1.0, static_cast<int>(file.system.uncertain.size()));
    file.options.progress = [t0, vertices, &file](int solve, double scale) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr,
                   "arclmi design: CSDP solve %d (S >= %.3g I; %d states, %.0f vertices), %.0f s "
                   "so far\n",
                   solve, scale, file.system.n(), vertices, s);
    };
  }
  lmi::SynthesisResult r;
  try {
    r = lmi::SynthesizeStateFeedback(file.system, file.options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "arclmi design: " << args.file << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (args.json) {
    std::cout << ResultJson(file, args.file, r).dump(2) << "\n";
  } else {
    PrintText(file, args.file, r);
  }
  std::cout.flush();
  if (!r.ok()) {
    std::cerr << "arclmi design: " << lmi::ToString(r.status) << ": " << r.reason << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace

void RegisterDesignCommand(CLI::App& app) {
  auto args = std::make_shared<DesignArgs>();
  auto* cmd = app.add_subcommand(
      "design",
      "State-feedback synthesis (thesis Lemma 2.1.1) for a polytope file: K, P, beta, verified");
  cmd->add_option("file", args->file, "polytope file (YAML: alpha, A0, B0, uncertain)")->required();
  cmd->add_flag("--json", args->json, "print one JSON object instead of the text report");
  cmd->callback([args] { PendingExitCode() = RunDesign(*args); });
}

}  // namespace arclmi::app
