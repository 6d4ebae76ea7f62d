#include "arclmi/report/time_series_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "arclmi/report/input_file.hpp"
#include "arclmi/report/output_directory.hpp"

namespace arclmi::report {

TimeSeriesLog::TimeSeriesLog(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("TimeSeriesLog: at least one column is required");
}

void TimeSeriesLog::Append(std::span<const double> row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument("TimeSeriesLog::Append: row has " + std::to_string(row.size()) +
                                " values, the log has " + std::to_string(columns_.size()) +
                                " columns");
  }
  data_.insert(data_.end(), row.begin(), row.end());
}

std::span<const double> TimeSeriesLog::Row(std::size_t i) const {
  if (i >= rows()) throw std::out_of_range("TimeSeriesLog::Row: index " + std::to_string(i));
  return {data_.data() + i * columns_.size(), columns_.size()};
}

std::size_t TimeSeriesLog::ColumnIndex(std::string_view name) const {
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    if (columns_[j] == name) return j;
  }
  throw std::out_of_range("TimeSeriesLog: no column named '" + std::string(name) + "'");
}

std::vector<double> TimeSeriesLog::Column(std::string_view name) const {
  const std::size_t j = ColumnIndex(name);
  std::vector<double> out(rows());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = data_[i * columns_.size() + j];
  return out;
}

namespace {

// std::to_chars(double)'s text, with whole numbers of at most four digits (flags, indices,
// counts: a tenth of a flight log's cells) written as integers, ~10 times cheaper; the same
// characters (below 10^4 the fixed form is never longer than the exponent form). -0 keeps "-0".
std::to_chars_result ShortestText(char* first, char* last, double v) {
  constexpr double kIntegerTextBelow = 1e4;
  if (std::abs(v) < kIntegerTextBelow && !(v == 0.0 && std::signbit(v))) {
    const int i = static_cast<int>(v);
    if (static_cast<double>(i) == v) return std::to_chars(first, last, i);
  }
  return std::to_chars(first, last, v);
}

}  // namespace

struct CsvWriter::Impl {
  FileWriter out;
  std::size_t columns;
  std::string line;
  Impl(const std::filesystem::path& path, std::size_t n) : out(path), columns(n) {}
};

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns)
    : impl_(std::make_unique<Impl>(path, columns.size())) {
  std::string& line = impl_->line;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    line += columns[j];
    line += j + 1 < columns.size() ? ',' : '\n';
  }
  impl_->out.Write(line);
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::Append(std::span<const double> row) {
  if (row.size() != impl_->columns) {
    throw std::invalid_argument("CsvWriter::Append: row has " + std::to_string(row.size()) +
                                " values, the log has " + std::to_string(impl_->columns) +
                                " columns");
  }
  std::string& line = impl_->line;
  line.clear();
  // The shortest text that reads back to the same double (std::to_chars): exact like "%.17g",
  // shorter (0.1, not 0.10000000000000001), and several times cheaper than printf.
  char cell[32];
  for (std::size_t j = 0; j < row.size(); ++j) {
    const std::to_chars_result r = ShortestText(cell, cell + sizeof cell, row[j]);
    line.append(cell, r.ptr);
    line += j + 1 < row.size() ? ',' : '\n';
  }
  impl_->out.Write(line);
}

void CsvWriter::Close() { impl_->out.Close(); }

void TimeSeriesLog::WriteCsv(const std::filesystem::path& path) const {
  CsvWriter out(path, columns_);
  for (std::size_t i = 0; i < rows(); ++i) out.Append(Row(i));
  out.Close();
}

TimeSeriesLog TimeSeriesLog::ReadCsv(const std::filesystem::path& path, const LogLimits& limits) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > limits.max_file_bytes) {
      throw LogLimitError(path.string() + ": the file is " + std::to_string(size) +
                          " bytes; the limit of a log is " + DescribeBytes(limits.max_file_bytes));
    }
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path.string() + ":1: empty file");
  std::vector<std::string> cols;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cols.push_back(c);
  }
  if (cols.size() > limits.max_columns) {
    throw LogLimitError(path.string() + ":1: " + std::to_string(cols.size()) +
                        " columns; the limit of a log is " + std::to_string(limits.max_columns));
  }
  TimeSeriesLog log(cols);
  std::vector<double> row;
  std::size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (log.rows() == limits.max_rows) {
      throw LogLimitError(path.string() + ":" + std::to_string(lineno) + ": more than " +
                          std::to_string(limits.max_rows) + " rows; the limit of a log is " +
                          std::to_string(limits.max_rows));
    }
    row.clear();
    const char* p = line.data();
    const char* end = p + line.size();
    while (p <= end) {
      const char* comma = std::find(p, end, ',');
      double v = 0.0;
      std::string cell(p, comma);
      try {
        std::size_t used = 0;
        v = std::stod(cell, &used);
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        throw std::runtime_error(path.string() + ":" + std::to_string(lineno) +
                                 ": not a number: '" + cell + "'");
      }
      row.push_back(v);
      if (comma == end) break;
      p = comma + 1;
    }
    if (row.size() != cols.size()) {
      throw std::runtime_error(path.string() + ":" + std::to_string(lineno) + ": " +
                               std::to_string(row.size()) + " values, header has " +
                               std::to_string(cols.size()));
    }
    log.Append(row);
  }
  if (in.bad()) throw std::runtime_error("cannot read " + path.string() + ": I/O error");
  return log;
}

}  // namespace arclmi::report
