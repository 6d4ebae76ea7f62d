#pragma once
/// @file
/// Result directories that are complete or absent, never half-written.

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace arclmi::report {

/// Collects a run's files in a hidden staging directory beside the target
/// (`.<name>.partial`); Commit() replaces the target with it in one rename. If the
/// process dies first, the target is untouched and the staging directory shows what
/// was written so far.
class StagedDirectory {
 public:
  /// Creates (or empties) the staging directory; throws std::runtime_error on I/O failure.
  explicit StagedDirectory(std::filesystem::path target);
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// Where to write the files now.
  [[nodiscard]] const std::filesystem::path& path() const { return staging_; }
  /// Moves the staged files into place, replacing any previous target. Returns the target.
  std::filesystem::path Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// Writes `value` pretty-printed (2-space indent) to `path` via a temporary file and a rename.
void WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& value);

/// Writes `text` to `path` via a temporary file and a rename.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace arclmi::report
