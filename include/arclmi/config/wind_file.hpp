#pragma once
/// @file
/// The `wind:` section of scenario files (docs/wind.md lists every key with its unit and range).

#include <filesystem>

#include "arclmi/config/yaml_view.hpp"
#include "arclmi/env/wind_field.hpp"

namespace arclmi::config {

/// Parses a wind section (the mapping under `wind:`). Every value is range-checked; unknown keys
/// are rejected with the nearest allowed key. Throws ConfigError with file:line:column.
[[nodiscard]] env::WindFieldOptions ParseWindSection(const YamlView& wind);

/// Loads a file that is either a scenario with a top-level `wind:` key (other top-level keys are
/// left to the scenario reader) or just a wind section. Throws ConfigError.
[[nodiscard]] env::WindFieldOptions LoadWindFile(const std::filesystem::path& path);

}  // namespace arclmi::config
