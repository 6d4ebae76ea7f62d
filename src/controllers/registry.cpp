// The registered controllers: one line per controller folder.
#include "arclmi/controllers/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "arclmi/controllers/arc_lmi/arc_lmi_controller.hpp"
#include "arclmi/controllers/indi/indi_flight_controller.hpp"
#include "arclmi/controllers/px4/px4_controller.hpp"
#include "arclmi/controllers/se3/se3_flight_controller.hpp"

namespace arclmi::controllers {

const std::vector<ControllerEntry>& Registry() {
  static const std::vector<ControllerEntry> kRegistry = [] {
    std::vector<ControllerEntry> all;
    for (ControllerEntry& e : arc_lmi::RegistryEntries()) all.push_back(std::move(e));
    all.push_back(px4::RegistryEntry());
    for (ControllerEntry& e : se3::RegistryEntries()) all.push_back(std::move(e));
    all.push_back(indi::RegistryEntry());
    return all;
  }();
  return kRegistry;
}

const ControllerEntry* FindController(std::string_view name) {
  for (const ControllerEntry& e : Registry()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const ControllerEntry& RequireController(std::string_view name) {
  if (const ControllerEntry* e = FindController(name)) return *e;
  throw std::invalid_argument("controller \"" + std::string(name) + "\": allowed " +
                              ControllerNameList());
}

bool Accepts(const ControllerEntry& entry, std::string_view section, std::string_view key) {
  return std::any_of(entry.design_values.begin(), entry.design_values.end(),
                     [&](const DesignValueSpec& v) { return v.section == section && v.key == key; });
}

bool AnyAccepts(std::string_view section, std::string_view key) {
  return std::any_of(Registry().begin(), Registry().end(),
                     [&](const ControllerEntry& e) { return Accepts(e, section, key); });
}

DesignValues AcceptedValues(const ControllerEntry& entry, const DesignValues& values) {
  DesignValues out;
  for (const DesignValueSpec& v : entry.design_values) {
    if (const auto it = values.find(v.Path()); it != values.end()) out.insert(*it);
  }
  return out;
}

std::vector<std::string> ControllerNames() {
  std::vector<std::string> names;
  for (const ControllerEntry& e : Registry()) names.push_back(e.name);
  return names;
}

std::string ControllerNameList() {
  std::string list;
  for (const ControllerEntry& e : Registry()) list += (list.empty() ? "" : ", ") + e.name;
  return list;
}

}  // namespace arclmi::controllers
