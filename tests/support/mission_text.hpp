#pragma once
// The message of the ConfigError a mission file's text raises ("" if it reads), for the tests of
// the mission-file keys.
#include <string>

#include "arclmi/mission_file/mission_file.hpp"

namespace arclmi::testing {

inline std::string MissionTextError(const std::string& text) {
  try {
    (void)config::ReadMissionFile(config::YamlView::LoadString(text, "m.yaml"));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace arclmi::testing
