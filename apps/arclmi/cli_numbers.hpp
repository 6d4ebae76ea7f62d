#pragma once
/// @file
/// Validators for the number flags of every command: the text must be a number (no NaN, no
/// infinity, nothing after it) inside the flag's range, else exit 2 with
/// "--flag: 'TEXT' is not allowed; allowed: 0 < value <= 0.01 [s]". Seeds are decimal integers
/// 0 <= seed <= 2^64 - 1, never clamped. They check the text before CLI11 converts it.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace arclmi::app {

/// A finite number in [min, max] (either end exclusive if asked); `unit` for the message.
[[nodiscard]] CLI::Validator NumberIn(double min, double max, std::string unit,
                                      bool min_exclusive = false, bool max_exclusive = false);
/// A finite number > 0 (no upper bound).
[[nodiscard]] CLI::Validator PositiveNumber(std::string unit);
/// A decimal integer in [min, max].
[[nodiscard]] CLI::Validator IntegerIn(std::uint64_t min, std::uint64_t max, std::string unit);
/// A Dryden seed: a decimal integer 0 <= seed <= 18446744073709551615.
[[nodiscard]] CLI::Validator Seed();

}  // namespace arclmi::app
