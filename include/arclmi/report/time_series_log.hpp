#pragma once
/// @file
/// A table of samples over time, written as CSV with the units in the column names.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace arclmi::report {

/// Rows of doubles under named columns. Column names carry their unit as a suffix
/// (`t_s`, `u_Nm`, `wind_n_mps`), so the CSV header is self-describing.
class TimeSeriesLog {
 public:
  explicit TimeSeriesLog(std::vector<std::string> columns);

  /// Appends one row; throws std::invalid_argument if its length differs from the columns'.
  void Append(std::span<const double> row);
  void Append(std::initializer_list<double> row) { Append(std::span<const double>(row.begin(), row.size())); }
  void Reserve(std::size_t rows) { data_.reserve(rows * columns_.size()); }

  [[nodiscard]] std::size_t rows() const { return columns_.empty() ? 0 : data_.size() / columns_.size(); }
  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  [[nodiscard]] std::span<const double> Row(std::size_t i) const;
  /// Index of a column; throws std::out_of_range naming the column if absent.
  [[nodiscard]] std::size_t ColumnIndex(std::string_view name) const;
  [[nodiscard]] std::vector<double> Column(std::string_view name) const;

  /// Writes a header row and one line per row (17 significant digits, so values round-trip).
  void WriteCsv(const std::filesystem::path& path) const;
  /// Reads a file written by WriteCsv; throws std::runtime_error with file:line on bad input.
  static TimeSeriesLog ReadCsv(const std::filesystem::path& path);

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

}  // namespace arclmi::report
