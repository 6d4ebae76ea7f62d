#pragma once
/// @file
/// Reading a user's input file: opened exactly once (a FIFO or a pipe works: there is no probe
/// that opens it first), its size bounded while it is read, errors naming the path with errno's
/// text.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace arclmi::report {

/// An input file cannot be read (missing, a directory, permission, I/O error; exit 4) or is
/// larger than its limit (exit 3). what() names the path.
class InputFileError : public std::runtime_error {
 public:
  enum class Kind { kCannotRead, kTooLarge };
  /// what() is "cannot read PATH: REASON" or "PATH: REASON" (too large).
  InputFileError(Kind kind, const std::filesystem::path& path, std::string reason);
  [[nodiscard]] Kind kind() const { return kind_; }
  /// Without the path: "No such file or directory", "the file is 5000000 bytes; the limit is 4
  /// MiB".
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  Kind kind_;
  std::string reason_;
};

/// The whole content of `path`, read through one open(2), at most `max_bytes` bytes (a larger
/// file, or a stream that goes on, is an error of kind kTooLarge before more is read).
[[nodiscard]] std::string ReadInputFile(const std::filesystem::path& path,
                                        std::uintmax_t max_bytes);

/// "16 MiB", "1 GiB", "512 bytes": a size limit for messages.
[[nodiscard]] std::string DescribeBytes(std::uintmax_t bytes);

}  // namespace arclmi::report
