#include "arclmi/report/mat_file.hpp"

#include <dlfcn.h>
#include <matio.h>

#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

namespace arclmi::report {

namespace {

// matio is opened when a MAT file is first written, not linked: its HDF5 dependency brings ~40
// shared libraries (curl, TLS, Kerberos, LDAP) whose loading and relocation cost every arclmi
// process ~20 ms of CPU at start-up, for a format few runs ask for. ARCLMI_MATIO_SONAME is the
// soname of the library the build found (CMakeLists.txt).
struct Matio {
  decltype(&Mat_CreateVer) create_ver = nullptr;
  decltype(&Mat_VarCreate) var_create = nullptr;
  decltype(&Mat_VarWrite) var_write = nullptr;
  decltype(&Mat_VarFree) var_free = nullptr;
  decltype(&Mat_Close) close = nullptr;
};

template <class F>
void Bind(void* handle, const char* name, F& f) {
  f = reinterpret_cast<F>(dlsym(handle, name));
  if (f == nullptr) {
    throw std::runtime_error(std::string("MAT-file export: ") + ARCLMI_MATIO_SONAME + " lacks " +
                             name);
  }
}

Matio LoadMatio() {
  void* handle = dlopen(ARCLMI_MATIO_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error(std::string("MAT-file export needs ") + ARCLMI_MATIO_SONAME +
                             " (Debian package libmatio11, which libmatio-dev installs): " +
                             (why != nullptr ? why : "dlopen failed"));
  }
  Matio m;  // the handle stays open for the process's lifetime
  Bind(handle, "Mat_CreateVer", m.create_ver);
  Bind(handle, "Mat_VarCreate", m.var_create);
  Bind(handle, "Mat_VarWrite", m.var_write);
  Bind(handle, "Mat_VarFree", m.var_free);
  Bind(handle, "Mat_Close", m.close);
  return m;
}

const Matio& MatioLibrary() {
  static const Matio library = LoadMatio();  // thread-safe; retried after a throw
  return library;
}

std::string MatlabName(const std::string& column) {
  std::string name;
  for (char c : column) name += (std::isalnum(static_cast<unsigned char>(c)) != 0) ? c : '_';
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) != 0) name = "c_" + name;
  return name.substr(0, 63);  // MATLAB's identifier length limit
}

}  // namespace

void WriteMatFile(const std::filesystem::path& path, const TimeSeriesLog& log) {
  const Matio& matio = MatioLibrary();
  const std::filesystem::path tmp = path.parent_path() / (path.filename().string() + ".tmp");
  mat_t* mat = matio.create_ver(tmp.c_str(), "arclmi time series", MAT_FT_MAT5);
  if (mat == nullptr) throw std::runtime_error("cannot create " + tmp.string());
  bool ok = true;
  for (const auto& column : log.columns()) {
    std::vector<double> values = log.Column(column);
    std::size_t dims[2] = {values.size(), 1};
    matvar_t* var = matio.var_create(MatlabName(column).c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                  values.data(), MAT_F_DONT_COPY_DATA);
    if (var == nullptr) {
      ok = false;
      break;
    }
    ok = matio.var_write(mat, var, MAT_COMPRESSION_ZLIB) == 0;
    matio.var_free(var);
    if (!ok) break;
  }
  matio.close(mat);
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
}

}  // namespace arclmi::report
