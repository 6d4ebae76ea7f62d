#include "arclmi/report/mat_file.hpp"

#include <matio.h>

#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

namespace arclmi::report {

namespace {

std::string MatlabName(const std::string& column) {
  std::string name;
  for (char c : column) name += (std::isalnum(static_cast<unsigned char>(c)) != 0) ? c : '_';
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) != 0) name = "c_" + name;
  return name.substr(0, 63);  // MATLAB's identifier length limit
}

}  // namespace

void WriteMatFile(const std::filesystem::path& path, const TimeSeriesLog& log) {
  const std::filesystem::path tmp = path.parent_path() / (path.filename().string() + ".tmp");
  mat_t* mat = Mat_CreateVer(tmp.c_str(), "arclmi time series", MAT_FT_MAT5);
  if (mat == nullptr) throw std::runtime_error("cannot create " + tmp.string());
  bool ok = true;
  for (const auto& column : log.columns()) {
    std::vector<double> values = log.Column(column);
    std::size_t dims[2] = {values.size(), 1};
    matvar_t* var = Mat_VarCreate(MatlabName(column).c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                  values.data(), MAT_F_DONT_COPY_DATA);
    if (var == nullptr) {
      ok = false;
      break;
    }
    ok = Mat_VarWrite(mat, var, MAT_COMPRESSION_ZLIB) == 0;
    Mat_VarFree(var);
    if (!ok) break;
  }
  Mat_Close(mat);
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
}

}  // namespace arclmi::report
