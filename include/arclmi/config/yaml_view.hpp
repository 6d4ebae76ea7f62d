#pragma once
/// @file
/// Reading user YAML files with messages a person can act on: every error names
/// `file:line:column`, the key path, what was found and what is allowed.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace arclmi::config {

/// Bad user input in a file. what() is the whole one-line message.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, int column, std::string key_path, std::string message);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }      ///< 1-based; 0 if unknown
  [[nodiscard]] int column() const { return column_; }  ///< 1-based; 0 if unknown
  [[nodiscard]] const std::string& key_path() const { return key_path_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_path_;
  std::string message_;
};

/// An input file cannot be read (missing, a directory, no permission, I/O error: exit 4) or is
/// larger than kMaxYamlFileBytes (exit 3, too_large()). A ConfigError without line and column.
class FileReadError : public ConfigError {
 public:
  FileReadError(std::string file, bool too_large, std::string message);
  [[nodiscard]] bool too_large() const { return too_large_; }

 private:
  bool too_large_;
};

/// Largest YAML file read (README "Limits"): yaml-cpp needs about 60 bytes of memory per byte of
/// a file of numbers, so 4 MiB parse in about 250 MB and 5 s.
inline constexpr std::uintmax_t kMaxYamlFileBytes = std::uintmax_t{4} << 20;

/// Closed range with a unit, for messages like "allowed: 0 < value <= 100 [m/s]".
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::string unit;  ///< shown in brackets; empty for dimensionless

  [[nodiscard]] bool Contains(double v) const;
  [[nodiscard]] std::string Describe() const;
  static Range Positive(std::string unit) { return {0.0, std::numeric_limits<double>::infinity(), true, false, std::move(unit)}; }
  static Range NonNegative(std::string unit) { return {0.0, std::numeric_limits<double>::infinity(), false, false, std::move(unit)}; }
  static Range Any(std::string unit) { return {.unit = std::move(unit)}; }
};

/// A node of a loaded YAML document together with where it came from.
class YamlView {
 public:
  /// Reads a file (one open; FileReadError if it cannot be read or passes kMaxYamlFileBytes) and
  /// parses it as LoadString.
  static YamlView LoadFile(const std::filesystem::path& path);
  /// Parses text; `source_name` stands for the file name in messages. Malformed YAML, an empty
  /// document, a key repeated in a mapping and a second document are ConfigError with
  /// file:line:column.
  static YamlView LoadString(const std::string& text, std::string source_name);
  /// A view of a tree built in memory (e.g. a mission with a campaign's values written in);
  /// `source_name` stands for the file name in messages.
  static YamlView FromNode(YAML::Node node, std::string source_name);

  [[nodiscard]] const YAML::Node& node() const { return node_; }
  [[nodiscard]] const std::string& key_path() const { return key_path_; }
  [[nodiscard]] const std::string& source() const { return *source_; }

  /// Throws ConfigError if this node is not a mapping.
  void RequireMap() const;
  /// Rejects keys outside `allowed`, suggesting the nearest allowed key.
  void CheckKeys(std::initializer_list<std::string_view> allowed) const;
  void CheckKeys(const std::vector<std::string>& allowed) const;
  [[nodiscard]] bool Has(std::string_view key) const;

  /// Required child; a missing key is a ConfigError that names it.
  [[nodiscard]] YamlView Child(std::string_view key) const;
  [[nodiscard]] std::optional<YamlView> OptionalChild(std::string_view key) const;
  /// Elements of a sequence node (throws if not a sequence).
  [[nodiscard]] std::vector<YamlView> Elements() const;

  // Scalars of this node.
  [[nodiscard]] double AsDouble(const Range& range = {}) const;
  [[nodiscard]] long AsInt(long min, long max) const;
  [[nodiscard]] bool AsBool() const;
  [[nodiscard]] std::string AsString() const;
  /// One of `choices`; anything else is an error listing them.
  [[nodiscard]] std::string AsEnum(std::initializer_list<std::string_view> choices) const;
  [[nodiscard]] std::string AsEnum(const std::vector<std::string>& choices) const;
  /// A sequence of numbers (optionally of a fixed length).
  [[nodiscard]] Eigen::VectorXd AsVector(std::optional<std::size_t> length = std::nullopt,
                                         const Range& range = {}) const;
  /// A list of equal-length rows of numbers: [[1, 2], [3, 4]].
  [[nodiscard]] Eigen::MatrixXd AsMatrix() const;

  // Shorthands for a child: required, or optional with a default.
  [[nodiscard]] double Double(std::string_view key, const Range& range = {}) const;
  [[nodiscard]] double Double(std::string_view key, double fallback, const Range& range) const;
  [[nodiscard]] std::string String(std::string_view key) const;
  [[nodiscard]] std::string String(std::string_view key, std::string fallback) const;
  [[nodiscard]] bool Bool(std::string_view key, bool fallback) const;

  /// An error located at this node.
  [[nodiscard]] ConfigError Error(const std::string& message) const;

 private:
  YamlView(YAML::Node node, std::shared_ptr<const std::string> source, std::string key_path);
  [[nodiscard]] std::string Found() const;

  YAML::Node node_;
  std::shared_ptr<const std::string> source_;
  std::string key_path_;
};

/// A double as the shortest text that reads back as the same double (std::to_chars): 0.1, 1e-05,
/// 3.3333333333333335. What a file this tool writes for itself to read again carries.
[[nodiscard]] std::string ShortestNumber(double value);

/// The candidate closest to `word` by edit distance, or "" if none is reasonably close.
[[nodiscard]] std::string NearestWord(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace arclmi::config
