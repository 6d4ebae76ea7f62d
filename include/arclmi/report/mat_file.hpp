#pragma once
/// @file
/// MATLAB/Octave .mat export of a TimeSeriesLog (matio), for users who post-process there.

#include <filesystem>

#include "arclmi/report/time_series_log.hpp"

namespace arclmi::report {

/// Writes every column of `log` as a double column vector named after the column (names are
/// already valid MATLAB identifiers: letters, digits, underscores), in a MAT 5 file (zlib
/// compressed) that MATLAB and Octave's `load` read. Throws std::runtime_error on failure.
void WriteMatFile(const std::filesystem::path& path, const TimeSeriesLog& log);

}  // namespace arclmi::report
