#pragma once
/// @file
/// The registry of flight controllers: the one place a controller's name is spelled. The
/// mission-file parser, `arclmi list`, `arclmi compare`, `--help` and the docs read it. Adding a
/// controller is one folder under controllers/ (its FlightController and its ControllerEntry)
/// and one line in src/controllers/registry.cpp.

#include <string>
#include <string_view>
#include <vector>

#include "arclmi/controllers/controller_entry.hpp"

namespace arclmi::controllers {

/// Every registered controller, in the order of tables and listings.
[[nodiscard]] const std::vector<ControllerEntry>& Registry();

/// The entry named `name`, or nullptr.
[[nodiscard]] const ControllerEntry* FindController(std::string_view name);
/// The entry named `name`; throws std::invalid_argument naming the allowed names.
[[nodiscard]] const ControllerEntry& RequireController(std::string_view name);

/// Whether `entry`'s schema has the design value `section.key`.
[[nodiscard]] bool Accepts(const ControllerEntry& entry, std::string_view section,
                           std::string_view key);
/// Whether any registered controller's schema has the design value `section.key`.
[[nodiscard]] bool AnyAccepts(std::string_view section, std::string_view key);
/// The design values of `values` that `entry`'s schema has: what a mission's values become when
/// `entry` flies them instead of the controller they were written for.
[[nodiscard]] DesignValues AcceptedValues(const ControllerEntry& entry, const DesignValues& values);
/// The registered names in registry order.
[[nodiscard]] std::vector<std::string> ControllerNames();
/// "arc-lmi, direct-adaptive, drc": the names joined for messages and help texts.
[[nodiscard]] std::string ControllerNameList();

}  // namespace arclmi::controllers
