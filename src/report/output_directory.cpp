// The output-directory contract (header and README "Output directories").
#include "arclmi/report/output_directory.hpp"

#include <fcntl.h>
#include <pwd.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

#include "arclmi/report/input_file.hpp"
#include "arclmi/report/interrupt.hpp"

namespace arclmi::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifestFormat = "arclmi-manifest-1";
constexpr const char* kStagingMarker = ".arclmi-staging";
constexpr std::uintmax_t kMaxManifestBytes = 64ull << 20;

std::string Errno(int err) { return std::strerror(err); }

[[noreturn]] void ThrowErrno(const std::string& what, const fs::path& path, int err) {
  throw std::runtime_error(what + " " + path.string() + ": " + Errno(err));
}

// True if `a` is `b` or one of its ancestors (both absolute and normal).
bool IsSelfOrAncestor(const fs::path& a, const fs::path& b) {
  auto ia = a.begin(), ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib) {
    if (ia->empty()) continue;  // a trailing separator
    if (ib == b.end() || *ia != *ib) return false;
  }
  return true;
}

fs::path Normal(const fs::path& p) {
  fs::path n = fs::absolute(p).lexically_normal();
  if (n.filename().empty() && n != n.root_path()) n = n.parent_path();
  return n;
}

// Canonical form of an existing path, or nullopt.
std::optional<fs::path> CanonicalIfExists(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::canonical(p, ec);
  if (ec) return std::nullopt;
  return c;
}

std::optional<fs::path> HomeDirectory() {
  if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0')
    return CanonicalIfExists(home);
  if (const passwd* pw = ::getpwuid(::getuid()); pw != nullptr && pw->pw_dir != nullptr)
    return CanonicalIfExists(pw->pw_dir);
  return std::nullopt;
}

std::string Refusal(const fs::path& shown, const std::string& why) {
  return "--out " + shown.string() + ": " + why;
}

// Every entry below `dir` (files, directories, links), as relative generic paths.
std::vector<std::string> EntriesBelow(const fs::path& dir) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    out.push_back(it->path().lexically_relative(dir).generic_string());
  }
  return out;
}

// Why `dir` (an existing, non-empty directory) is not a result directory of this tool, or
// nullopt if it is one.
std::optional<std::string> NotOwnBecause(const fs::path& dir) {
  const fs::path manifest_path = dir / kManifestFileName;
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(manifest_path, ec))) {
    return std::string("is not empty and was not written by arclmi (it has no ") +
           kManifestFileName + "); move or remove it yourself, or choose another --out";
  }
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(ReadInputFile(manifest_path, kMaxManifestBytes));
  } catch (const std::exception& e) {
    return std::string("has an unreadable ") + kManifestFileName + " (" + e.what() +
           "); move or remove the directory yourself, or choose another --out";
  }
  if (!manifest.is_object() || manifest.value("format", "") != kManifestFormat ||
      !manifest.contains("files") || !manifest["files"].is_array()) {
    return std::string("has a ") + kManifestFileName +
           " that is not arclmi's; move or remove the directory yourself, or choose another --out";
  }
  std::set<std::string> listed = {kManifestFileName};
  for (const char* key : {"files", "directories"}) {
    if (!manifest.contains(key) || !manifest[key].is_array()) continue;
    for (const auto& e : manifest[key]) {
      if (e.is_string()) listed.insert(e.get<std::string>());
      if (e.is_object() && e.contains("path") && e["path"].is_string())
        listed.insert(e["path"].get<std::string>());
    }
  }
  try {
    for (const std::string& entry : EntriesBelow(dir)) {
      if (listed.count(entry) == 0) {
        return "holds " + entry + ", which arclmi did not write (it is not in " +
               kManifestFileName + "); move it out, or choose another --out";
      }
    }
  } catch (const fs::filesystem_error& e) {
    return std::string("cannot be listed (") + e.code().message() + ")";
  }
  return std::nullopt;
}

// The rules that depend on what is at `target` (resolved, absolute), not on where it is:
// nothing, an empty directory, or an own result directory that is not a mount point.
void CheckTargetContent(const fs::path& target, const fs::path& shown) {
  struct stat st {};
  // Absent, or not reachable (a parent that is a file, no permission): creating it reports the
  // I/O error (exit 4); nothing is there to protect.
  if (::lstat(target.c_str(), &st) != 0) return;
  if (!S_ISDIR(st.st_mode)) {
    throw OutputRefused(Refusal(
        shown, std::string(S_ISREG(st.st_mode) ? "is a file" : "exists and is not a directory") +
                   ", not a result directory; choose another --out"));
  }
  struct stat parent {};
  if (::stat(target.parent_path().c_str(), &parent) == 0 && parent.st_dev != st.st_dev) {
    throw OutputRefused(Refusal(shown,
                                "is a mount point (a rename cannot replace it); use a "
                                "directory inside it as --out"));
  }
  std::error_code ec;
  const bool empty = fs::is_empty(target, ec);
  if (ec) throw OutputRefused(Refusal(shown, "cannot be listed (" + ec.message() + ")"));
  if (empty) return;
  if (auto why = NotOwnBecause(target)) throw OutputRefused(Refusal(shown, *why));
}

// `.NAME<suffix>` beside `path` (built by appending: GCC 12 warns falsely on "." + name + ...).
fs::path HiddenBeside(const fs::path& path, std::string_view suffix) {
  std::string name = ".";
  name += path.filename().string();
  name += suffix;
  return path.parent_path() / name;
}

fs::path StagingPrefix(const fs::path& target) { return HiddenBeside(target, ".partial-"); }

void SyncPath(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) ThrowErrno("cannot open", path, errno);
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int err = errno;
    ::close(fd);
    ThrowErrno("cannot write", path, err);
  }
  if (::close(fd) != 0) ThrowErrno("cannot write", path, errno);
}

// pid of the holder of an output lock, as the holder wrote it ("" if unknown).
std::string LockHolder(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

bool RenameExchange(const fs::path& a, const fs::path& b, int& err) {
#ifdef RENAME_EXCHANGE
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return true;
  err = errno;
#else
  err = EINVAL;
#endif
  return false;
}

// Protected places: the working directory, the home directory, the inputs, and above them.
void CheckNotProtected(const fs::path& resolved, const fs::path& target,
                       std::span<const fs::path> inputs) {
  std::error_code ec;
  std::vector<std::pair<fs::path, std::string>> protected_paths;
  if (const auto cwd = CanonicalIfExists(fs::current_path(ec)))
    protected_paths.emplace_back(*cwd, "the working directory");
  if (const auto home = HomeDirectory()) protected_paths.emplace_back(*home, "the home directory");
  for (const fs::path& in : inputs) {
    if (const auto c = CanonicalIfExists(in))
      protected_paths.emplace_back(*c, "the input file " + in.string());
  }
  for (const auto& [p, what] : protected_paths) {
    if (!IsSelfOrAncestor(resolved, p)) continue;
    const std::string where =
        resolved == p ? "is " + what : "contains " + what + " (" + p.string() + ")";
    throw OutputRefused(Refusal(target, where + "; choose a new directory for the results"));
  }
}

}  // namespace

fs::path CheckOutputTarget(const fs::path& target, std::span<const fs::path> inputs) {
  if (target.empty()) throw OutputRefused("--out: empty path");
  const fs::path abs = Normal(target);
  if (abs == abs.root_path()) {
    throw OutputRefused(Refusal(target, "is the root directory; choose a new directory"));
  }
  // Resolve symlinks: of the target itself (results land where it points) and of its parents.
  std::error_code ec;
  fs::path resolved;
  const fs::file_status link = fs::symlink_status(abs, ec);
  if (fs::is_symlink(link)) {
    const auto c = CanonicalIfExists(abs);
    if (!c) {
      throw OutputRefused(Refusal(target, "is a symbolic link to " +
                                              fs::read_symlink(abs, ec).string() +
                                              ", which does not exist (or is a loop)"));
    }
    resolved = *c;
  } else {
    resolved = fs::weakly_canonical(abs, ec);
    if (ec) resolved = abs;  // e.g. a parent that is a file: creating it will say so (exit 4)
  }
  resolved = Normal(resolved);
  if (resolved == resolved.root_path()) {
    throw OutputRefused(Refusal(target, "resolves to the root directory"));
  }
  CheckNotProtected(resolved, target, inputs);
  CheckTargetContent(resolved, target);
  return resolved;
}

std::vector<fs::path> StagingOfThisProcess(const fs::path& target) {
  std::vector<fs::path> out;
  std::error_code ec;
  fs::path resolved = fs::weakly_canonical(fs::absolute(target, ec), ec);
  if (ec) return out;
  resolved = Normal(resolved);
  const std::string prefix =
      StagingPrefix(resolved).filename().string() + std::to_string(::getpid()) + "-";
  for (auto it = fs::directory_iterator(resolved.parent_path(), ec);
       !ec && it != fs::directory_iterator(); it.increment(ec)) {
    if (it->path().filename().string().rfind(prefix, 0) == 0) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool IsOwnResultDirectory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return false;
  return !NotOwnBecause(dir).has_value();
}

std::string ResultName(const fs::path& dir) {
  const fs::path n = Normal(dir);
  std::string name = n.filename().string();
  const std::size_t partial = name.find(".partial");
  if (name.size() > 1 && name.front() == '.' && partial != std::string::npos && partial > 1)
    name = name.substr(1, partial - 1);
  return name;
}

void CheckNotAProtectedPlace(const fs::path& target, std::span<const fs::path> inputs) {
  if (target.empty()) throw OutputRefused("--out: empty path");
  std::error_code ec;
  fs::path resolved = fs::weakly_canonical(Normal(target), ec);
  resolved = Normal(ec ? fs::path(Normal(target)) : resolved);
  if (resolved == resolved.root_path()) {
    throw OutputRefused(Refusal(target, "is the root directory; choose a new directory"));
  }
  CheckNotProtected(resolved, target, inputs);
}

void AddToManifest(const fs::path& dir, const std::string& relative_path) {
  const fs::path manifest_path = dir / kManifestFileName;
  std::error_code ec;
  if (!fs::is_regular_file(manifest_path, ec)) return;
  nlohmann::json manifest = nlohmann::json::parse(ReadInputFile(manifest_path, kMaxManifestBytes));
  if (!manifest.is_object() || manifest.value("format", "") != kManifestFormat) return;
  nlohmann::json& files = manifest["files"];
  for (const auto& f : files) {
    if (f.is_object() && f.value("path", "") == relative_path) return;
  }
  files.push_back({{"path", relative_path}, {"bytes", fs::file_size(dir / relative_path, ec)}});
  WriteJsonFile(manifest_path, manifest);
}

// ------------------------------------------------------------------ StagedDirectory

StagedDirectory::StagedDirectory(fs::path target, std::span<const fs::path> inputs)
    : target_(CheckOutputTarget(target, inputs)) {
  const fs::path parent = target_.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create " + parent.string() + ": " + ec.message());

  // The lock: open, flock, and make sure the file locked is still the one at the path (its
  // holder unlinks it before unlocking).
  lock_path_ = HiddenBeside(target_, ".arclmi-lock");
  for (int attempt = 0; attempt < 100 && lock_fd_ < 0; ++attempt) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) ThrowErrno("cannot create the lock file", lock_path_, errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = LockHolder(fd);
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw OutputBusy("--out " + target_.string() + ": another arclmi (" +
                         (holder.empty() ? std::string("pid unknown") : "pid " + holder) +
                         ") is writing it right now (lock " + lock_path_.string() +
                         "); wait until it has finished, or choose another --out");
      }
      ThrowErrno("cannot lock", lock_path_, err);
    }
    struct stat held {
    }, now{};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path_.c_str(), &now) == 0 &&
        held.st_ino == now.st_ino && held.st_dev == now.st_dev) {
      lock_fd_ = fd;
    } else {
      ::close(fd);  // its holder removed it meanwhile: take the new one
    }
  }
  if (lock_fd_ < 0) throw OutputBusy("--out " + target_.string() + ": cannot take its lock");
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0) {
    // The pid is only for the message of a second writer; the lock holds without it.
  }

  std::string tmpl = StagingPrefix(target_).string() + std::to_string(::getpid()) + "-XXXXXX";
  if (::mkdtemp(tmpl.data()) == nullptr) {
    const int err = errno;
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
    lock_fd_ = -1;
    ThrowErrno("cannot create the staging directory", tmpl, err);
  }
  staging_ = tmpl;
  WriteTextFile(staging_ / kStagingMarker,
                "partial results of arclmi for " + target_.string() + " (not committed)\n");
}

StagedDirectory::~StagedDirectory() {
  if (!committed_ && !staging_.empty()) {
    // Nothing written but the marker (a run that failed before writing): leave nothing.
    std::error_code ec;
    std::size_t entries = 0;
    for (auto it = fs::directory_iterator(staging_, ec); !ec && it != fs::directory_iterator();
         it.increment(ec))
      ++entries;
    if (!ec && entries == 1) {
      fs::remove_all(staging_, ec);
    } else if (const int sig = StopSignal(); sig != 0 && !ec) {
      // Interrupted while the run wrote (figures, report): what is there must not look like
      // results. A summary already marked by the run keeps its more precise reason.
      bool marked = false;
      try {
        const nlohmann::json s =
            nlohmann::json::parse(ReadInputFile(staging_ / "summary.json", kMaxManifestBytes));
        marked = s.is_object() && s.value("status", "") == "aborted";
      } catch (const std::exception&) {
      }
      if (!marked) (void)Abort(std::string("interrupted by ") + SignalName(sig));
    }
  }
  ReleaseLock();
}

void StagedDirectory::ReleaseLock() noexcept {
  if (lock_fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // before the unlock: a waiter re-checks the path (above)
  ::close(lock_fd_);
  lock_fd_ = -1;
}

fs::path StagedDirectory::Commit() {
  if (committed_) return target_;
  ThrowIfInterrupted("committing the results");
  std::error_code ec;
  fs::remove(staging_ / kStagingMarker, ec);

  // Everything the run wrote reaches the disk before the manifest that vouches for it.
  nlohmann::json files = nlohmann::json::array();
  nlohmann::json dirs = nlohmann::json::array();
  for (auto it = fs::recursive_directory_iterator(staging_);
       it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = it->path().lexically_relative(staging_).generic_string();
    if (it->is_directory()) {
      SyncPath(it->path(), true);
      dirs.push_back(rel);
    } else {
      SyncPath(it->path(), false);
      files.push_back({{"path", rel}, {"bytes", it->file_size()}});
    }
  }
  auto by_path = [](const nlohmann::json& x, const nlohmann::json& y) {
    return (x.is_object() ? x["path"] : x).get<std::string>() <
           (y.is_object() ? y["path"] : y).get<std::string>();
  };
  std::sort(files.begin(), files.end(), by_path);  // deterministic, whatever the file system
  std::sort(dirs.begin(), dirs.end(), by_path);
  nlohmann::json manifest = {{"format", kManifestFormat},
                             {"written_by", "arclmi"},
                             {"target", target_.string()},
                             {"files", files},
                             {"directories", dirs}};
  WriteJsonFile(staging_ / kManifestFileName, manifest);
  SyncPath(staging_ / kManifestFileName, false);
  SyncPath(staging_, true);

  ThrowIfInterrupted("committing the results");
  // Under the lock: the target may only be what it was allowed to be.
  CheckTargetContent(target_, target_);
  const fs::path parent = target_.parent_path();
  if (fs::exists(fs::symlink_status(target_, ec))) {
    int err = 0;
    if (RenameExchange(staging_, target_, err)) {
      fs::remove_all(staging_, ec);  // now the previous results
      if (ec)
        throw std::runtime_error("cannot remove the previous results " + staging_.string() + ": " +
                                 ec.message());
    } else if (err == EINVAL || err == ENOSYS || err == ENOTSUP) {
      // No RENAME_EXCHANGE on this file system: rename aside, and back if the second fails.
      std::string old_tmpl =
          HiddenBeside(target_, ".old-" + std::to_string(::getpid()) + "-XXXXXX").string();
      if (::mkdtemp(old_tmpl.data()) == nullptr)
        ThrowErrno("cannot create a directory beside", target_, errno);
      if (::rename(target_.c_str(), old_tmpl.c_str()) != 0) {
        const int e = errno;
        ::rmdir(old_tmpl.c_str());
        ThrowErrno("cannot move aside the previous results", target_, e);
      }
      if (::rename(staging_.c_str(), target_.c_str()) != 0) {
        const int e = errno;
        ::rename(old_tmpl.c_str(), target_.c_str());  // restore
        ThrowErrno("cannot move the results to", target_, e);
      }
      fs::remove_all(old_tmpl, ec);
    } else {
      ThrowErrno("cannot replace", target_, err);
    }
  } else {
#ifdef RENAME_NOREPLACE
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) != 0) {
      const int e = errno;
      if (e != EINVAL && e != ENOSYS && e != ENOTSUP)
        ThrowErrno("cannot move the results to", target_, e);
      if (::rename(staging_.c_str(), target_.c_str()) != 0)
        ThrowErrno("cannot move the results to", target_, errno);
    }
#else
    if (::rename(staging_.c_str(), target_.c_str()) != 0)
      ThrowErrno("cannot move the results to", target_, errno);
#endif
  }
  committed_ = true;
  SyncPath(parent, true);
  // Leftovers of earlier interrupted or failed runs into this target are superseded now.
  const std::string prefix = StagingPrefix(target_).filename().string();
  for (auto it = fs::directory_iterator(parent, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) == 0 && fs::is_regular_file(it->path() / kStagingMarker, ec))
      fs::remove_all(it->path(), ec);
  }
  ReleaseLock();
  return target_;
}

bool StagedDirectory::Abort(const std::string& reason) noexcept {
  try {
    const fs::path summary_path = staging_ / "summary.json";
    nlohmann::json summary = nlohmann::json::object();
    std::error_code ec;
    if (fs::is_regular_file(summary_path, ec)) {
      try {
        summary = nlohmann::json::parse(ReadInputFile(summary_path, kMaxManifestBytes));
      } catch (const std::exception&) {
        summary = nlohmann::json::object();
      }
      if (!summary.is_object()) summary = nlohmann::json::object();
    }
    summary["status"] = "aborted";
    summary["reason"] = reason;
    WriteJsonFile(summary_path, summary);
    return true;
  } catch (...) {
    return false;
  }
}

// ------------------------------------------------------------------ checked writers

FileWriter::FileWriter(fs::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) ThrowErrno("cannot write", path_, errno);
  buffer_.reserve(1 << 16);
}

FileWriter::~FileWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
}

void FileWriter::Write(std::string_view bytes) {
  if (fd_ < 0) throw std::logic_error("FileWriter::Write after Close: " + path_.string());
  constexpr std::size_t kBufferBytes = 1u << 16;
  if (buffer_.size() + bytes.size() <= kBufferBytes) {
    buffer_.append(bytes);
    return;
  }
  Flush();
  if (bytes.size() <= kBufferBytes) {
    buffer_.append(bytes);
  } else {
    WriteAll(bytes.data(), bytes.size());
  }
}

void FileWriter::Flush() {
  WriteAll(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void FileWriter::WriteAll(const char* p, std::size_t left) {
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      ThrowErrno("error writing", path_, errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void FileWriter::Close() {
  if (fd_ < 0) return;
  Flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(path_.c_str());
    ThrowErrno("error writing", path_, err);
  }
}

void WriteTextFile(const fs::path& path, std::string_view text) {
  const fs::path tmp = HiddenBeside(path, ".tmp-" + std::to_string(::getpid()));
  {
    FileWriter out(tmp);
    out.Write(text);
    out.Close();
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    ThrowErrno("cannot write", path, err);
  }
}

void WriteJsonFile(const fs::path& path, const nlohmann::json& value) {
  WriteTextFile(path, value.dump(2) + "\n");
}

}  // namespace arclmi::report
