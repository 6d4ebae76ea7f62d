#pragma once
/// @file
/// The output-directory contract of every command that writes a result directory (`--out DIR`),
/// as a reusable API: check the target before any work, claim it against concurrent writers,
/// stage the files beside it, commit them in one rename. Anything that writes run directories
/// (a mission run, a comparison, a campaign's runs) uses StagedDirectory and the checked writers
/// below; README "Output directories" documents the same rules for users.
///
/// The rules (CheckOutputTarget):
/// - DIR may be missing (it and its parents are created), an empty directory, or a directory this
///   tool wrote: one holding the manifest `arclmi-manifest.json` (written last by every commit; it
///   lists every file and sub-directory of the run) and nothing the manifest does not list. Only
///   such a directory is ever replaced, as a whole.
/// - Refused, naming the path (OutputRefused; exit 2 at the command line), before any work: a
///   file or anything else that is not a directory; a non-empty directory without a manifest, or
///   with entries the manifest does not list (a user's file added to old results); `/`, the home
///   directory, the working directory, an input file's directory and every ancestor of these; a
///   mount point (a rename cannot replace it). There is no override: the user moves or removes
///   the directory. Nothing the tool did not write is ever deleted or overwritten.
/// - Symlinks: a DIR that is a symlink to a directory is resolved and the results land where it
///   points (the link stays); symlinks among DIR's parents are resolved the same way; a dangling
///   link is refused. The rules above apply to the resolved directory.
/// - One writer per DIR: StagedDirectory holds an flock(2) on `.NAME.arclmi-lock` beside DIR from
///   construction to destruction; a second writer is refused at once (OutputBusy; exit 4) with the
///   holder's pid. The lock file is removed by its holder.
/// - Staging: `.NAME.partial-<pid>-<random>` beside DIR (same file system, so the commit is a
///   rename), unique per process, marked by `.arclmi-staging`. What an interrupted or failed run
///   leaves there is named in the command's message, carries an `aborted` summary when
///   interrupted (Abort), has no manifest, and is removed by the next successful commit into DIR.
/// - Commit: every file is fsync'ed, the manifest is written last, the staging directory is
///   exchanged with DIR (renameat2 RENAME_EXCHANGE; where unsupported, DIR is renamed aside and
///   restored if the second rename fails), the old results are removed, the parent is fsync'ed.
///
/// The writers check every write and the close, and report errno's text ("No space left on
/// device"); a failed write leaves no temporary file behind.

#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace arclmi::report {

/// `--out` breaks the contract above (exit 2). what() names the path and the rule.
class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Another process is writing the same output directory (exit 4). what() names its pid.
class OutputBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The manifest file name, in every committed result directory.
inline constexpr const char* kManifestFileName = "arclmi-manifest.json";

/// The resolved target of `--out` (absolute, symlinks resolved) if it may be written under the
/// rules above, given the input files of the command (their directories and ancestors are
/// protected). Throws OutputRefused naming the path and the rule. Does not create anything.
[[nodiscard]] std::filesystem::path CheckOutputTarget(
    const std::filesystem::path& target, std::span<const std::filesystem::path> inputs = {});

/// Only the rules of where DIR may be (not `/`, the home directory, the working directory, an
/// input's directory or an ancestor of these; symlinks resolved), for a command that writes into
/// DIR in place rather than replacing it (a campaign directory, which is resumed). Throws
/// OutputRefused.
void CheckNotAProtectedPlace(const std::filesystem::path& target,
                             std::span<const std::filesystem::path> inputs = {});

/// The staging directories this process left beside `target` (a run that failed or was
/// interrupted before its commit), to name them in the command's message.
[[nodiscard]] std::vector<std::filesystem::path> StagingOfThisProcess(
    const std::filesystem::path& target);

/// True if `dir` holds a manifest of this tool and nothing the manifest does not list.
[[nodiscard]] bool IsOwnResultDirectory(const std::filesystem::path& dir);

/// The name of the result a directory holds: its own name, or for a staging directory
/// (`.NAME.partial-...`) the NAME it will be committed as.
[[nodiscard]] std::string ResultName(const std::filesystem::path& dir);

/// Adds `relative_path` (a file written into a committed result directory afterwards, e.g. by
/// `arclmi report`) to `dir`'s manifest, if it has one, so that the directory stays replaceable.
void AddToManifest(const std::filesystem::path& dir, const std::string& relative_path);

/// A run's files in a staging directory beside the target; Commit() replaces the target with it
/// in one rename. If the process dies first, the target is untouched.
class StagedDirectory {
 public:
  /// Checks `target` (CheckOutputTarget with `inputs`), creates its parents, takes its lock and
  /// creates a fresh staging directory. Throws OutputRefused, OutputBusy, or std::runtime_error
  /// (I/O, with errno's text).
  explicit StagedDirectory(std::filesystem::path target,
                           std::span<const std::filesystem::path> inputs = {});
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  /// Releases the lock (if Commit did not). An uncommitted staging directory stays (it is named
  /// in the messages), unless nothing was written into it; after a stop signal it is marked as
  /// aborted (Abort) unless the run marked it already.
  ~StagedDirectory();

  /// Where to write the files now.
  [[nodiscard]] const std::filesystem::path& path() const { return staging_; }
  /// The resolved target.
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }
  [[nodiscard]] bool committed() const { return committed_; }

  /// fsyncs the files, writes the manifest, replaces the target (re-checked under the lock) and
  /// removes the old results and leftover staging directories of the target, and releases the
  /// lock. Returns the target.
  /// Throws OutputRefused if the target changed into something not replaceable meanwhile, and
  /// std::runtime_error on I/O failure (the target is then as before).
  std::filesystem::path Commit();

  /// Marks the staging directory as an interrupted run: summary.json (if the run wrote one; else
  /// a new one) gets `"status": "aborted"` and `reason`. Best effort (a full disk may prevent
  /// it); returns false if it could not be written.
  bool Abort(const std::string& reason) noexcept;

 private:
  void ReleaseLock() noexcept;
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path lock_path_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

/// Writes `value` pretty-printed (2-space indent) to `path` via a temporary file and a rename.
/// Throws std::runtime_error naming the path and errno's text.
void WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& value);

/// Writes `text` to `path` via a temporary file and a rename (the temporary is removed if any
/// write, the close or the rename fails). Throws std::runtime_error naming the path and errno's
/// text.
void WriteTextFile(const std::filesystem::path& path, std::string_view text);

/// A file written sequentially with buffered, checked writes: Close() must be called; it flushes
/// and closes, and throws (as every Write) std::runtime_error naming the path and errno's text.
/// A FileWriter destroyed without Close() (an exception) removes the file.
class FileWriter {
 public:
  explicit FileWriter(std::filesystem::path path);
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;
  ~FileWriter();
  void Write(std::string_view bytes);
  void Close();

 private:
  void Flush();
  void WriteAll(const char* bytes, std::size_t size);
  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace arclmi::report
