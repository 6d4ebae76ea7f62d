#include "arclmi/config/polytope_file.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace arclmi::config {
namespace {

std::string Dims(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

// A matrix whose size is fixed by A0 and B0; the error sits at the offending key.
Eigen::MatrixXd ReadSizedMatrix(const YamlView& v, Eigen::Index rows, Eigen::Index cols,
                                const std::string& why) {
  const Eigen::MatrixXd m = v.AsMatrix();
  if (m.rows() != rows || m.cols() != cols) {
    throw v.Error("is " + Dims(m.rows(), m.cols()) + ", expected " + Dims(rows, cols) + " (" + why +
                  ")");
  }
  return m;
}

}  // namespace

PolytopeFile ReadPolytope(const YamlView& node) {
  node.CheckKeys({"name", "alpha", "A0", "B0", "uncertain", "alpha_margin", "verify_tolerance"});
  PolytopeFile out;
  out.name = node.String("name", "");
  out.options.alpha = node.Double("alpha", Range::Positive("1/s"));
  out.options.alpha_margin = node.Double("alpha_margin", 0.0, Range{0.0, 1.0, false, false, ""});
  out.options.verify_tolerance = node.Double("verify_tolerance", out.options.verify_tolerance,
                                             Range{0.0, 1e-2, true, false, ""});

  const YamlView a0 = node.Child("A0");
  out.system.A0 = a0.AsMatrix();
  const Eigen::Index n = out.system.A0.rows();
  if (out.system.A0.cols() != n) {
    throw a0.Error("is " + Dims(n, out.system.A0.cols()) +
                   ", expected a square n x n matrix (n = number of states)");
  }
  if (n > lmi::kMaxStates) {
    throw a0.Error("has " + std::to_string(n) + " states; the limit is " +
                   std::to_string(lmi::kMaxStates) + " (README \"Limits\")");
  }
  const YamlView b0 = node.Child("B0");
  out.system.B0 = b0.AsMatrix();
  if (out.system.B0.rows() != n) {
    throw b0.Error("has " + std::to_string(out.system.B0.rows()) + " rows, expected " +
                   std::to_string(n) + " (B0 is n x m, n = " + std::to_string(n) + " from A0)");
  }
  const Eigen::Index m = out.system.B0.cols();
  if (m > lmi::kMaxInputs) {
    throw b0.Error("has " + std::to_string(m) + " inputs (columns); the limit is " +
                   std::to_string(lmi::kMaxInputs) + " (README \"Limits\")");
  }
  // The SDP's size (vertices x decision variables^2), where it is exceeded.
  auto check_size = [&](const YamlView& at, std::size_t l) {
    const double size = lmi::SdpSize(static_cast<int>(n), static_cast<int>(m), static_cast<int>(l));
    if (size <= lmi::kMaxSdpSize) return;
    std::ostringstream msg;
    msg << "n = " << n << " states, m = " << m << " inputs and l = " << l
        << " uncertain parameters make 2^" << l << " vertices x "
        << static_cast<long long>(lmi::DecisionVariables(static_cast<int>(n), static_cast<int>(m)))
        << "^2 decision variables = " << static_cast<long long>(size) << ", beyond the limit "
        << static_cast<long long>(lmi::kMaxSdpSize)
        << " of the SDP's size (README \"Limits\"); use fewer uncertain parameters or states";
    throw at.Error(msg.str());
  };

  if (const auto uncertain = node.OptionalChild("uncertain")) {
    const bool empty = !uncertain->node() || uncertain->node().IsNull();
    if (!empty) {
      if (!uncertain->node().IsSequence())
        (void)uncertain->Elements();  // the "expected a list" error
      const std::size_t l = uncertain->node().size();
      if (l > static_cast<std::size_t>(lmi::kMaxUncertain)) {
        throw uncertain->Error("has " + std::to_string(l) + " uncertain parameters; the limit is " +
                               std::to_string(lmi::kMaxUncertain) + " (2^" +
                               std::to_string(lmi::kMaxUncertain) +
                               " vertices; README \"Limits\")");
      }
      check_size(*uncertain, l);
      const std::string dims_a = "n x n with n = " + std::to_string(n) + " from A0";
      const std::string dims_b =
          "n x m with n = " + std::to_string(n) + ", m = " + std::to_string(m) + " from B0";
      for (const YamlView& e : uncertain->Elements()) {
        e.CheckKeys({"name", "dA", "dB", "min", "max"});
        lmi::UncertainDirection d;
        const auto da = e.OptionalChild("dA");
        const auto db = e.OptionalChild("dB");
        if (!da && !db) throw e.Error("needs dA or dB (or both); an omitted one is zeros");
        d.dA = da ? ReadSizedMatrix(*da, n, n, dims_a) : Eigen::MatrixXd::Zero(n, n);
        d.dB = db ? ReadSizedMatrix(*db, n, m, dims_b) : Eigen::MatrixXd::Zero(n, m);
        d.min = e.Double("min", Range::Any(""));
        const YamlView max_node = e.Child("max");
        d.max = max_node.AsDouble(Range::Any(""));
        if (d.min > d.max) {
          throw e.Child("min").Error("min = " + e.Child("min").AsString() +
                                     " exceeds max = " + max_node.AsString() + "; need min <= max");
        }
        out.psi_names.push_back(e.String("name", "psi" + std::to_string(out.psi_names.size() + 1)));
        out.system.uncertain.push_back(std::move(d));
      }
    }
  }
  if (out.system.uncertain.empty()) check_size(b0, 0);
  try {
    out.system.Validate();  // everything is checked above; this guards the invariants
  } catch (const std::invalid_argument& err) {
    throw node.Error(err.what());
  }
  return out;
}

PolytopeFile LoadPolytopeFile(const std::filesystem::path& path) {
  return ReadPolytope(YamlView::LoadFile(path));
}

}  // namespace arclmi::config
