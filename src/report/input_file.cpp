#include "arclmi/report/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace arclmi::report {

InputFileError::InputFileError(Kind kind, const std::filesystem::path& path, std::string reason)
    : std::runtime_error(kind == Kind::kCannotRead ? "cannot read " + path.string() + ": " + reason
                                                   : path.string() + ": " + reason),
      kind_(kind),
      reason_(std::move(reason)) {}

std::string DescribeBytes(std::uintmax_t bytes) {
  constexpr std::uintmax_t kKiB = 1024, kMiB = kKiB * 1024, kGiB = kMiB * 1024;
  for (const auto& [unit, name] : {std::pair{kGiB, " GiB"}, {kMiB, " MiB"}, {kKiB, " KiB"}}) {
    if (bytes >= unit && bytes % unit == 0) return std::to_string(bytes / unit) + name;
  }
  return std::to_string(bytes) + " bytes";
}

std::string ReadInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  using Kind = InputFileError::Kind;
  auto cannot = [&path](int err) {
    return InputFileError(Kind::kCannotRead, path, std::strerror(err));
  };
  auto too_large = [&](const std::string& size) {
    return InputFileError(Kind::kTooLarge, path,
                          "the file is " + size + "; the limit is " + DescribeBytes(max_bytes));
  };
  int fd = -1;
  do {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) throw cannot(errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw cannot(errno);
  if (S_ISDIR(st.st_mode)) throw cannot(EISDIR);
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw too_large(std::to_string(st.st_size) + " bytes");
  std::string out;
  if (S_ISREG(st.st_mode)) out.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw cannot(errno);
    }
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > max_bytes)
      throw too_large("more than " + std::to_string(max_bytes) + " bytes");
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace arclmi::report
