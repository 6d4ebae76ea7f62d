#pragma once
// The report's numbers as Plotly typed arrays (internal to arclmi_report): binary samples in
// base64 instead of one JSON number per sample (plotly.js >= 2.28 decodes {dtype, bdata}).
#include <cstddef>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "arclmi/report/html_report.hpp"  // kF4RangeTolerance

namespace arclmi::report::internal {


/// {"dtype": "f4" (float32, where kF4RangeTolerance holds) or "f8", "bdata": base64 of the little-endian values v[idx[0]], v[idx[1]], ...};
/// non-finite samples become NaN (a gap in the line).
[[nodiscard]] nlohmann::json TypedArray(std::span<const double> v,
                                        std::span<const std::size_t> idx);
/// The same of every sample of `v`.
[[nodiscard]] nlohmann::json TypedArray(std::span<const double> v);

/// Ascending row indices as the steps between them (the first from row 0), a typed array of the
/// smallest unsigned type that holds the largest step ("u1", "u2" or "u4"); the page adds them up
/// and looks the rows up in the shared time column.
[[nodiscard]] nlohmann::json RowSteps(std::span<const std::size_t> idx);

/// Base64 (RFC 4648, padded) of `bytes`.
[[nodiscard]] std::string Base64(std::span<const unsigned char> bytes);

}  // namespace arclmi::report::internal
