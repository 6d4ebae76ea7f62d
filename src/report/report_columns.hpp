#pragma once
// The run report's reading of log.csv (internal to arclmi_report): a column's name parsed into its
// unit and tokens, and every column placed in a section and a panel by that name
// (include/arclmi/report/html_report.hpp documents the patterns).
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "arclmi/report/time_series_log.hpp"

namespace arclmi::report::internal {

struct ColumnName {
  std::string name;
  std::string unit;                 // the suffix as written (e.g. "radps"); empty if none
  std::vector<std::string> tokens;  // the base, lower case, split at '_'
};

[[nodiscard]] ColumnName ParseColumn(const std::string& name);
/// How an axis shows a unit suffix ("radps" -> "rad/s", "" -> "-").
[[nodiscard]] std::string UnitLabel(const std::string& unit);
[[nodiscard]] std::string Lower(std::string s);

struct PositionColumn {
  char axis;  // 'n', 'e', 'h' or 'd'
  bool desired;
};

/// A position column (unit m, one axis token, perhaps a desired marker), or nothing.
[[nodiscard]] std::optional<PositionColumn> AsPosition(const ColumnName& c);

enum class Style { kSolid, kDashed, kLimit };

struct Trace {
  std::string label;
  std::vector<double> y;
  Style style = Style::kSolid;
};

struct Panel {
  std::string key;
  std::string y_title;
  std::vector<Trace> traces;
  std::optional<double> limit;  // drawn as a red dashed horizontal line
  std::string limit_label = "limit";
};

enum class Kind {
  kPosition,
  kErrors,
  kVelocity,
  kAttitude,
  kRates,
  kRotors,
  kWind,
  kMass,
  kEstimates,
  kControl,
  kDisturbance,
  kStates,
  kOther,
};

/// The order of the sections on the page.
inline constexpr Kind kSectionOrder[] = {
    Kind::kPosition,    Kind::kErrors, Kind::kVelocity, Kind::kAttitude,  Kind::kRates,
    Kind::kRotors,      Kind::kWind,   Kind::kMass,     Kind::kEstimates, Kind::kControl,
    Kind::kDisturbance, Kind::kStates, Kind::kOther};

struct SectionInfo {
  const char* id;
  const char* title;
  const char* short_name;
};

[[nodiscard]] SectionInfo Info(Kind k);

using Sections = std::map<Kind, std::vector<Panel>>;
using PositionSeries = std::map<char, std::vector<double>>;  // by axis 'n', 'e', 'h', 'd'

/// log.csv read for the report: the time axis and every other column in its panel.
struct ClassifiedLog {
  std::vector<ColumnName> columns;
  bool has_time = false;
  std::size_t time_column = 0;  // meaningful if has_time
  std::vector<double> t;        // the time column, or the row number
  std::string t_title;          // the time axis's title with its unit
  Sections sections;
  PositionSeries pos_actual, pos_desired;
};

/// Every column placed by its name; panels with few traces titled by their columns, the position
/// panels in N, E, h order.
[[nodiscard]] ClassifiedLog ClassifyColumns(const TimeSeriesLog& log);

/// The height series of positions: h, or -d.
[[nodiscard]] std::optional<std::vector<double>> HeightSeries(const PositionSeries& m);

}  // namespace arclmi::report::internal
