#pragma once
/// @file
/// The I/O edge of `arclmi run manipulator`: the outputs of a ManipulatorResult (the run itself,
/// without I/O, is scenario/manipulator.hpp).

#include <filesystem>
#include <string>
#include <vector>

#include "arclmi/scenario/manipulator.hpp"

namespace arclmi::scenario {

struct ManipulatorWriteOptions {
  bool plots = true;        ///< write the PNG figures (skipped with a warning without gnuplot)
  bool html_report = true;  ///< write report.html (a failure is a warning)
  bool mat = false;         ///< also write log.mat (MATLAB/Octave, the columns of log.csv)
};

/// One line for `arclmi list`.
inline constexpr const char* kManipulatorDescription =
    "Section 2.3: single-link manipulator under ARC-LMI, switching disturbance until 15 s, 25 s";

/// Writes log.csv, summary.json (status completed | infeasible | crashed), log.mat if asked,
/// report.html and fig_2_2_tracking_error.png, fig_2_3_parameter_errors.png,
/// fig_2_4_control_input.png into `out_dir` through a StagedDirectory (complete or absent).
/// Returns warnings for the user (e.g. gnuplot missing). Throws std::runtime_error on I/O
/// failure.
std::vector<std::string> WriteManipulatorRun(const ManipulatorResult& result,
                                             const std::filesystem::path& out_dir,
                                             const ManipulatorWriteOptions& write_options = {});

}  // namespace arclmi::scenario
