#pragma once
/// @file
/// Polytope files for `arclmi design` (e.g. examples/manipulator-design.yaml): the system
/// (2.8)-(2.10), A = A0 + sum psi_i dA_i, B = B0 + sum psi_i dB_i with min_i <= psi_i <= max_i,
/// and the decay rate alpha of Lemma 2.1.1.
///
///   name: manipulator            # optional, free-form
///   alpha: 10.0                  # required decay rate [1/s], > 0
///   A0: [[0, 1], [0, 0]]         # n x n
///   B0: [[0], [1]]               # n x m
///   uncertain:                   # optional; one entry per psi_i
///     - name: psi1               # optional
///       dA: [[0, 0], [1, 0]]     # n x n; may be omitted (zeros), but not together with dB
///       dB: [[0], [0]]           # n x m; may be omitted (zeros)
///       min: -1.0
///       max: 1.0
///   alpha_margin: 0.0            # optional, relative, see SynthesisOptions
///   verify_tolerance: 1.0e-6     # optional, relative, see SynthesisOptions
///
/// Unknown keys are errors with the nearest valid key suggested; a matrix of the wrong size or
/// min > max is an error at that key with file:line:column and the expected dimensions.

#include <filesystem>
#include <string>
#include <vector>

#include "arclmi/config/yaml_view.hpp"
#include "arclmi/lmi/synthesis.hpp"

namespace arclmi::config {

struct PolytopeFile {
  std::string name;                    ///< "" if the file has none
  lmi::PolytopicSystem system;         ///< validated
  std::vector<std::string> psi_names;  ///< one per uncertain direction ("psi1", ... by default)
  lmi::SynthesisOptions options;       ///< alpha [1/s] and the optional tolerances
};

/// Reads a polytope from a mapping node. Throws ConfigError.
[[nodiscard]] PolytopeFile ReadPolytope(const YamlView& node);
/// Loads and reads a polytope file. Throws ConfigError (also for a missing or unreadable file).
[[nodiscard]] PolytopeFile LoadPolytopeFile(const std::filesystem::path& path);

}  // namespace arclmi::config
