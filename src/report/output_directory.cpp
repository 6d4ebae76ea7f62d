#include "arclmi/report/output_directory.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

namespace arclmi::report {

namespace fs = std::filesystem;

StagedDirectory::StagedDirectory(fs::path target) : target_(std::move(target)) {
  if (target_.empty()) throw std::invalid_argument("output directory: empty path");
  fs::path abs = fs::absolute(target_).lexically_normal();
  if (abs.filename().empty()) abs = abs.parent_path();
  target_ = abs;
  staging_ = target_.parent_path() / ("." + target_.filename().string() + ".partial");
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create " + target_.parent_path().string() + ": " + ec.message());
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw std::runtime_error("cannot create " + staging_.string() + ": " + ec.message());
}

fs::path StagedDirectory::Commit() {
  if (committed_) return target_;
  std::error_code ec;
  // Move any previous result aside first so the rename below cannot fail on a non-empty target.
  const fs::path old = target_.parent_path() / ("." + target_.filename().string() + ".old");
  fs::remove_all(old, ec);
  if (fs::exists(target_)) {
    fs::rename(target_, old, ec);
    if (ec) throw std::runtime_error("cannot replace " + target_.string() + ": " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) throw std::runtime_error("cannot move results to " + target_.string() + ": " + ec.message());
  fs::remove_all(old, ec);
  committed_ = true;
  return target_;
}

void WriteTextFile(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.parent_path() / (path.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("error writing " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
}

void WriteJsonFile(const fs::path& path, const nlohmann::json& value) {
  WriteTextFile(path, value.dump(2) + "\n");
}

}  // namespace arclmi::report
