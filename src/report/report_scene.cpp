// The run report's scene (report_scene.hpp).
#include "report_scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <system_error>

#include "arclmi/report/html_report.hpp"
#include "arclmi/report/input_file.hpp"
#include "report_columns.hpp"

namespace arclmi::report::internal {

namespace fs = std::filesystem;

const json* Find(const json& j, std::initializer_list<const char*> keys) {
  if (!j.is_object()) return nullptr;
  for (const char* k : keys) {
    auto it = j.find(k);
    if (it != j.end() && !it->is_null()) return &*it;
  }
  return nullptr;
}

// First value under any of `keys`, searching nested objects breadth-first.
const json* FindDeep(const json& j, std::initializer_list<const char*> keys) {
  if (!j.is_object()) return nullptr;
  if (const json* v = Find(j, keys)) return v;
  for (const auto& [k, v] : j.items()) {
    if (v.is_object()) {
      if (const json* w = FindDeep(v, keys)) return w;
    }
  }
  return nullptr;
}

std::optional<double> Number(const json* j) {
  if (j != nullptr && j->is_number()) return j->get<double>();
  return std::nullopt;
}

// A point written as [N, E, h], or an object with N/E and h (or D) keys, or a nested position.
namespace {

std::optional<Point3> AsPoint(const json& j) {
  if (j.is_array() && j.size() >= 2 && j.size() <= 3 &&
      std::all_of(j.begin(), j.end(), [](const json& x) { return x.is_number(); })) {
    return Point3{j[0].get<double>(), j[1].get<double>(), j.size() == 3 ? j[2].get<double>() : 0.0};
  }
  if (!j.is_object()) return std::nullopt;
  if (const json* ned = Find(j, {"p_N_m", "ned_m", "position_ned_m", "p_ned_m"})) {
    if (auto p = AsPoint(*ned)) return Point3{p->n, p->e, -p->h};
  }
  if (const json* pos = Find(j, {"position_m", "position", "p_m", "neh_m", "p"})) {
    if (auto p = AsPoint(*pos)) return p;
  }
  const auto n = Number(Find(j, {"n_m", "north_m", "n", "north", "N", "x_m"}));
  const auto e = Number(Find(j, {"e_m", "east_m", "e", "east", "E", "y_m"}));
  auto h = Number(Find(j, {"h_m", "alt_m", "altitude_m", "height_m", "h"}));
  if (!h) {
    if (auto d = Number(Find(j, {"d_m", "down_m", "D", "z_m"}))) h = -*d;
  }
  if (n && e) return Point3{*n, *e, h.value_or(0.0)};
  return std::nullopt;
}

std::string LabelOf(const json& j, const std::string& fallback) {
  if (j.is_object()) {
    if (const json* name = Find(j, {"name", "id", "label"})) {
      return name->is_string() ? name->get<std::string>() : name->dump();
    }
  }
  return fallback;
}

std::optional<double> TimeOf(const json& j) {
  return Number(Find(j, {"t_s", "time_s", "release_time_s", "release_t_s", "t"}));
}

}  // namespace

std::vector<Marker> Waypoints(const json& scene) {
  std::vector<Marker> out;
  const json* wps = FindDeep(scene, {"waypoints", "waypoints_m"});
  if (wps == nullptr || !wps->is_array()) return out;
  for (std::size_t i = 0; i < wps->size(); ++i) {
    if (auto p = AsPoint((*wps)[i]))
      out.push_back({*p, LabelOf((*wps)[i], "WP" + std::to_string(i + 1))});
  }
  return out;
}

std::vector<TimedEvent> Releases(const json& scene) {
  std::vector<TimedEvent> out;
  auto add = [&](const json& j, const std::string& label) {
    if (j.is_number()) {
      out.push_back({j.get<double>(), std::nullopt, label});
    } else if (j.is_object()) {
      out.push_back({TimeOf(j), AsPoint(j), LabelOf(j, label)});
    } else if (j.is_array()) {
      for (const auto& x : j) {
        if (x.is_object() || x.is_number())
          out.push_back({x.is_number() ? std::optional(x.get<double>()) : TimeOf(x),
                         x.is_object() ? AsPoint(x) : std::nullopt, label});
      }
    }
  };
  if (const json* r =
          FindDeep(scene, {"payload_release", "release", "payload_releases", "releases"})) {
    add(*r, "payload release");
  } else if (const json* t =
                 FindDeep(scene, {"release_time_s", "payload_release_time_s", "release_t_s"})) {
    add(*t, "payload release");
  }
  if (const json* events = FindDeep(scene, {"events"}); events != nullptr && events->is_array()) {
    for (const auto& ev : *events) {
      if (!ev.is_object()) continue;
      const json* type = Find(ev, {"type", "kind", "event", "name", "action"});
      if (type == nullptr || !type->is_string()) continue;
      const std::string s = Lower(type->get<std::string>());
      if (s.find("release") != std::string::npos || s.find("drop") != std::string::npos) {
        out.push_back({TimeOf(ev), AsPoint(ev), type->get<std::string>()});
      }
    }
  }
  // The same release may be in the summary and in the event list: keep the first.
  std::vector<TimedEvent> unique;
  for (const auto& e : out) {
    const bool dup = std::any_of(unique.begin(), unique.end(), [&](const TimedEvent& u) {
      return e.t_s && u.t_s && std::abs(*e.t_s - *u.t_s) < 1e-9;
    });
    if (!dup) unique.push_back(e);
  }
  return unique;
}

std::optional<Box> Building(const json& scene, std::string& note) {
  const json* b = FindDeep(scene, {"building", "buildings", "obstacle"});
  if (b == nullptr) return std::nullopt;
  if (b->is_array() && !b->empty()) b = &(*b)[0];
  if (!b->is_object()) {
    note = "summary has a building entry the report does not understand";
    return std::nullopt;
  }
  const json* lo = Find(*b, {"min_m", "min", "corner_min_m"});
  const json* hi = Find(*b, {"max_m", "max", "corner_max_m"});
  if (lo != nullptr && hi != nullptr) {
    auto p = AsPoint(*lo);
    auto q = AsPoint(*hi);
    if (p && q) return Box{p->n, q->n, p->e, q->e, p->h, q->h};
  }
  std::optional<Point3> c;
  if (const json* cj = Find(*b, {"center_m", "centre_m", "center", "centre"})) c = AsPoint(*cj);
  if (!c) c = AsPoint(*b);
  double ln = 0, le = 0, lh = 0;
  if (const json* s = Find(*b, {"size_m", "size", "dimensions_m"});
      s != nullptr && s->is_array() && s->size() == 3) {
    ln = (*s)[0].get<double>();
    le = (*s)[1].get<double>();
    lh = (*s)[2].get<double>();
  } else {
    ln = Number(Find(*b, {"length_m", "size_n_m", "length_n_m", "depth_m"})).value_or(0.0);
    le = Number(Find(*b, {"width_m", "size_e_m", "width_e_m"})).value_or(0.0);
    lh = Number(Find(*b, {"height_m", "size_h_m"})).value_or(0.0);
  }
  if (c && ln > 0 && le > 0 && lh > 0) {
    return Box{c->n - ln / 2, c->n + ln / 2, c->e - le / 2, c->e + le / 2, c->h, c->h + lh};
  }
  note = "summary has a building entry the report does not understand: " + b->dump();
  return std::nullopt;
}

std::optional<double> RotorLimit(const json& summary) {
  const std::regex re(
      "(omega|rotor_speed|rotor|motor_speed)_(max|limit)(_radps)?|.*rotor.*limit.*_radps");
  std::optional<double> found;
  std::function<void(const json&)> walk = [&](const json& j) {
    if (found || !j.is_object()) return;
    for (const auto& [k, v] : j.items()) {
      if (v.is_number() && std::regex_match(k, re)) {
        found = v.get<double>();
        return;
      }
    }
    for (const auto& [k, v] : j.items()) walk(v);
  };
  walk(summary);
  return found;
}

// Statuses of a run that ended as planned.
bool IsGoodStatus(const std::string& s) { return s == "completed" || s == "ok" || s == "success"; }

std::string TitleFor(const json& summary, const std::string& fallback) {
  if (const json* name = Find(summary, {"mission", "scenario", "name", "run"});
      name != nullptr && name->is_string()) {
    return name->get<std::string>();
  }
  return fallback;
}

namespace {

// Rows of a small CSV side file as objects (numbers where a cell parses, strings otherwise); empty
// if the file is absent. Rows with the wrong number of cells are skipped: these files only add
// markers to the page.
json ReadSimpleCsv(const fs::path& path) {
  json rows = json::array();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return rows;
  std::ifstream in(path);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!l.empty() && l.back() == ',') cells.emplace_back();
    return cells;
  };
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) continue;
    json row = json::object();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      double v = 0;
      const auto r = std::from_chars(cells[k].data(), cells[k].data() + cells[k].size(), v);
      if (cells[k].empty()) {
        row[header[k]] = nullptr;
      } else if (r.ec == std::errc() && r.ptr == cells[k].data() + cells[k].size()) {
        row[header[k]] = v;
      } else {
        row[header[k]] = cells[k];
      }
    }
    rows.push_back(row);
  }
  return rows;
}

// The mission runner's waypoints.csv (index,n_m,e_m,h_m,hold_s,release_payload), each named.
json WaypointRows(const fs::path& path) {
  json wps = json::array();
  for (json w : ReadSimpleCsv(path)) {
    const std::string index = w.contains("index") && w["index"].is_number()
                                  ? std::to_string(std::llround(w["index"].get<double>()))
                                  : std::to_string(wps.size());
    w["name"] = "WP" + index + (w.value("release_payload", 0.0) == 1.0 ? " (release)" : "");
    wps.push_back(w);
  }
  return wps;
}

}  // namespace

json ReadJsonFile(const fs::path& p) {
  std::error_code e2;
  if (!fs::exists(p, e2)) return nullptr;
  std::string text;
  try {
    text = ReadInputFile(p, kMaxReportJsonBytes);
  } catch (const InputFileError& e) {
    if (e.kind() == InputFileError::Kind::kTooLarge) throw ReportInputError(e.what());
    throw ReportIoError(e.what());
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw ReportInputError(p.string() + ": not valid JSON: " + e.what());
  }
}

json LoadScene(const fs::path& run_dir, const json& summary,
               const std::vector<std::string>& sub_runs) {
  json scene = summary.is_object() ? summary : json::object();
  if (const json table = ReadJsonFile(run_dir / "comparison.json"); table.is_object())
    scene["comparison"] = table;
  for (const char* extra : {"mission.json", "events.json"}) {
    const json j = ReadJsonFile(run_dir / extra);
    if (j.is_object()) {
      for (const auto& [k, v] : j.items()) scene[k] = v;
    } else if (j.is_array() && std::string(extra) == "events.json") {
      scene["events"] = j;
    }
  }
  // The mission runner's side files: waypoints.csv and events.csv (t_s,event,...).
  if (const json wps = WaypointRows(run_dir / "waypoints.csv");
      !wps.empty() && !scene.contains("waypoints")) {
    scene["waypoints"] = wps;
  }
  for (const json& e : ReadSimpleCsv(run_dir / "events.csv")) {
    if (!scene.contains("events") || !scene["events"].is_array()) scene["events"] = json::array();
    scene["events"].push_back(e);
  }
  if (!sub_runs.empty()) scene["sub_runs"] = sub_runs;
  return scene;
}

}  // namespace arclmi::report::internal
