#include "cli_numbers.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "arclmi/config/yaml_view.hpp"

namespace arclmi::app {
namespace {

std::string Quoted(const std::string& text) { return "'" + text + "' is not allowed; allowed: "; }

// The number in `text` (one optional '+', then what std::from_chars reads, nothing after it).
bool ParseDouble(const std::string& text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && end == last && first != last;
}

bool ParseUnsigned(const std::string& text, std::uint64_t& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  if (first == last || *first < '0' || *first > '9') return false;
  const auto [end, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && end == last;
}

}  // namespace

CLI::Validator NumberIn(double min, double max, std::string unit, bool min_exclusive,
                        bool max_exclusive) {
  const config::Range range{min, max, min_exclusive, max_exclusive, std::move(unit)};
  const std::string allowed = range.Describe();
  return CLI::Validator(
      [range, allowed](std::string& text) -> std::string {
        double v = 0.0;
        if (!ParseDouble(text, v) || !range.Contains(v)) return Quoted(text) + allowed;
        return "";
      },
      allowed);
}

CLI::Validator PositiveNumber(std::string unit) {
  return NumberIn(0.0, std::numeric_limits<double>::infinity(), std::move(unit), true, false);
}

CLI::Validator IntegerIn(std::uint64_t min, std::uint64_t max, std::string unit) {
  std::string allowed = "an integer " + std::to_string(min) + " <= value <= " + std::to_string(max);
  if (!unit.empty()) allowed += " [" + unit + "]";
  return CLI::Validator(
      [min, max, allowed](std::string& text) -> std::string {
        std::uint64_t v = 0;
        if (!ParseUnsigned(text, v) || v < min || v > max) return Quoted(text) + allowed;
        return "";
      },
      allowed);
}

CLI::Validator Seed() { return IntegerIn(0, std::numeric_limits<std::uint64_t>::max(), "-"); }

}  // namespace arclmi::app
