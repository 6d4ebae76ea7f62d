#pragma once
// The run report's scene (internal to arclmi_report): what summary.json and the run directory's
// side files say about the flight (waypoints, payload releases, a building, the rotor limit), read
// from whichever of the documented keys a file uses.
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace arclmi::report::internal {

using nlohmann::json;

struct Point3 {
  double n, e, h;
};

struct Marker {
  Point3 p;
  std::string label;
};

struct Box {
  double n0, n1, e0, e1, h0, h1;
};

struct TimedEvent {
  std::optional<double> t_s;
  std::optional<Point3> p;
  std::string label;
};

/// The first non-null member of `j` under any of `keys`; null if none (or `j` is no object).
[[nodiscard]] const json* Find(const json& j, std::initializer_list<const char*> keys);
/// As Find, searching nested objects breadth-first.
[[nodiscard]] const json* FindDeep(const json& j, std::initializer_list<const char*> keys);
[[nodiscard]] std::optional<double> Number(const json* j);

[[nodiscard]] std::vector<Marker> Waypoints(const json& scene);
/// Payload releases from the summary and the events, each once.
[[nodiscard]] std::vector<TimedEvent> Releases(const json& scene);
/// The building, or nothing; `note` says why an entry that exists is not understood.
[[nodiscard]] std::optional<Box> Building(const json& scene, std::string& note);
[[nodiscard]] std::optional<double> RotorLimit(const json& summary);
/// Statuses of a run that ended as planned.
[[nodiscard]] bool IsGoodStatus(const std::string& s);
[[nodiscard]] std::string TitleFor(const json& summary, const std::string& fallback);

/// A JSON file of the run directory; null if it does not exist. Throws ReportInputError (too
/// large, not JSON) or ReportIoError (unreadable).
[[nodiscard]] json ReadJsonFile(const std::filesystem::path& p);
/// The scene of `run_dir`: `summary` merged with comparison.json, mission.json, events.json,
/// waypoints.csv, events.csv and the sub-runs' names.
[[nodiscard]] json LoadScene(const std::filesystem::path& run_dir, const json& summary,
                             const std::vector<std::string>& sub_runs);

}  // namespace arclmi::report::internal
