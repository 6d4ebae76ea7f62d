#pragma once
/// @file
/// A table of samples over time, written as CSV with the units in the column names.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace arclmi::report {

/// Most rows of a log: the most a run writes (a mission file's duration / log period, the
/// manipulator's steps / --log-every) and the most `arclmi report` reads (README "Limits").
inline constexpr std::size_t kMaxLogRows = 1'000'000;

/// What ReadCsv accepts (README "Limits"): about 0.6 GB of memory for `arclmi report` at the
/// largest accepted log of a mission (35 columns).
struct LogLimits {
  std::size_t max_rows = kMaxLogRows;
  std::size_t max_columns = 256;
  std::uintmax_t max_file_bytes = std::uintmax_t{1} << 30;  ///< 1 GiB
};

/// A log beyond LogLimits: what() names file:line, the count and the limit.
class LogLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A CSV log written row by row (the format of TimeSeriesLog::WriteCsv, which uses it), for a
/// log too long to hold in memory. Every write and the close are checked (std::runtime_error
/// naming the path with errno's text); destroyed without Close() it removes the file.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter();
  /// One row of numbers, each the shortest text that reads back to the same double; throws std::invalid_argument on a wrong length.
  void Append(std::span<const double> row);
  void Close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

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

  /// Writes a header row and one line per row (shortest round-trip digits, so values read back exactly);
  /// every write and the close are checked (std::runtime_error with errno's text).
  void WriteCsv(const std::filesystem::path& path) const;
  /// Reads a file written by WriteCsv; throws std::runtime_error with file:line on bad input and
  /// LogLimitError (a std::runtime_error) at the line that passes `limits`.
  static TimeSeriesLog ReadCsv(const std::filesystem::path& path, const LogLimits& limits = {});

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

}  // namespace arclmi::report
