#include "arclmi/report/time_series_log.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

void TimeSeriesLog::WriteCsv(const std::filesystem::path& path) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + path.string());
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    std::fputs(columns_[j].c_str(), f);
    std::fputc(j + 1 < columns_.size() ? ',' : '\n', f);
  }
  const std::size_t n = columns_.size();
  for (std::size_t i = 0; i < rows(); ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      std::fprintf(f, "%.17g", data_[i * n + j]);
      std::fputc(j + 1 < n ? ',' : '\n', f);
    }
  }
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(f) != 0 || failed) throw std::runtime_error("error writing " + path.string());
}

TimeSeriesLog TimeSeriesLog::ReadCsv(const std::filesystem::path& path) {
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
  TimeSeriesLog log(cols);
  std::vector<double> row;
  std::size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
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
  return log;
}

}  // namespace arclmi::report
