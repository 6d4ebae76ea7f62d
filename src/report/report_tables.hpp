#pragma once
// The run report's tables (internal to arclmi_report): summary.json as nested tables, the
// comparison of `arclmi compare`, and every column's statistics.
#include <string>

#include <nlohmann/json.hpp>

#include "arclmi/report/time_series_log.hpp"
#include "report_columns.hpp"

namespace arclmi::report::internal {

/// A JSON object as a table: scalars first, nested objects collapsed, an object of objects with
/// shared keys as a matrix (a row per key, a column per member).
[[nodiscard]] std::string JsonTable(const nlohmann::json& j, int depth);

/// The comparison table of `arclmi compare` (comparison.json, scenario/comparison.hpp): a row per
/// flight linked to its report, the best value of each column in bold, and over several seeds
/// the mean (worst) per controller. `sub_runs`: the run directories beside this report, to link a
/// row to <controller>/ or seed-<N>/<controller>/. Empty if `table` is not such a table.
[[nodiscard]] std::string ComparisonHtml(const nlohmann::json& table,
                                         const nlohmann::json& sub_runs);

/// Every column's min, max (and when), final value and count of non-finite samples, over every
/// sample.
[[nodiscard]] std::string ColumnStatsTable(const TimeSeriesLog& log, const ClassifiedLog& c);

}  // namespace arclmi::report::internal
