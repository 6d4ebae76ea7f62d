#include "arclmi/campaign/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "arclmi/campaign/random.hpp"
#include "arclmi/mission_file/mission_file.hpp"
#include "arclmi/controllers/registry.hpp"
#include "arclmi/config/vehicle_file.hpp"

namespace arclmi::campaign {
namespace {

using config::ConfigError;
using config::YamlView;

// One value written into a mission: where, what, and where the campaign file says so.
struct Assignment {
  const KeyPath* path;
  YAML::Node value;
  const YamlView* at;  // the grid value or the vary item's distribution
  bool drawn;
};

const KeyPath& ControllerTypePath() {
  static const KeyPath kPath = KeyPath::Parse("controller.type");
  return kPath;
}

YAML::Node Scalar(const std::string& text) { return YAML::Node(text); }

// An error of the mission file read from a run's tree, moved to the campaign file: at the value
// whose key path it concerns (the last written wins), else at the campaign with its context.
[[noreturn]] void Relocate(const ConfigError& e, const std::vector<Assignment>& assigned,
                           const YamlView& campaign, const std::string& context) {
  for (auto it = assigned.rbegin(); it != assigned.rend(); ++it) {
    if (!PathsOverlap(e.key_path(), it->path->text())) continue;
    throw it->at->Error(std::string(it->drawn ? "drawn value: " : "") + it->path->text() + " = " +
                        NodeText(it->value) + ": " + e.message());
  }
  throw campaign.Error(context + ": the mission is invalid: " + e.what());
}

// Where an item's value may be: the values the validation tries for a vary item.
std::vector<YAML::Node> Probes(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::kUniform:
      return {Scalar(config::ShortestNumber(d.a)), Scalar(config::ShortestNumber(d.b))};
    case Distribution::Kind::kNormal:
      return {Scalar(config::ShortestNumber(d.min.value_or(d.a))),
              Scalar(config::ShortestNumber(d.max.value_or(d.a)))};
    case Distribution::Kind::kChoice:
      return d.choices;
    case Distribution::Kind::kSeed:
      return {Scalar("0"), Scalar(std::to_string(kMaxDrawnSeed))};
  }
  return {};
}

YAML::Node Draw(const Distribution& d, DrawStream s) {
  switch (d.kind) {
    case Distribution::Kind::kUniform: {
      const double u = s.NextOpenUnit();
      return Scalar(config::ShortestNumber(std::min(d.a + (d.b - d.a) * u, d.b)));
    }
    case Distribution::Kind::kNormal: {
      if (d.b == 0.0) return Scalar(config::ShortestNumber(d.a));
      // Inversion over [Phi(min), Phi(max)]: one word per value, truncated exactly.
      const double lo = d.min ? StandardNormalCdf((*d.min - d.a) / d.b) : 0.0;
      const double hi = d.max ? StandardNormalCdf((*d.max - d.a) / d.b) : 1.0;
      const double p = std::clamp(lo + (hi - lo) * s.NextOpenUnit(),
                                  std::numeric_limits<double>::min(), std::nextafter(1.0, 0.0));
      double x = d.a + d.b * StandardNormalQuantile(p);
      if (d.min) x = std::max(x, *d.min);
      if (d.max) x = std::min(x, *d.max);
      return Scalar(config::ShortestNumber(x));
    }
    case Distribution::Kind::kChoice: {
      const auto n = d.choices.size();
      const auto i =
          std::min(static_cast<std::size_t>(s.NextOpenUnit() * static_cast<double>(n)), n - 1);
      return YAML::Clone(d.choices[i]);
    }
    case Distribution::Kind::kSeed:
      return Scalar(std::to_string(s.NextWord() % (kMaxDrawnSeed + 1)));
  }
  return {};
}

// Whether a key path goes below `controller.model` (controller.model.mass_kg).
bool UnderControllerModel(const KeyPath& path) {
  const auto& s = path.steps();
  return s.size() > 2 && s[0].key == "controller" && s[1].key == "model" && !s[1].index;
}

// Writes the assignments and the controller into a copy of `base`, expanding a named vehicle
// first when a key path goes under `vehicle.`, and a named controller model (`controller.model:
// iris`) when one goes under `controller.model.` (without a model nothing is expanded: the
// model's mapping gives keys over the flown vehicle).
YAML::Node Compose(const YAML::Node& base, const std::vector<Assignment>& assigned,
                   const std::string& controller) {
  YAML::Node tree = YAML::Clone(base);
  const bool under_vehicle = std::any_of(assigned.begin(), assigned.end(), [](const auto& a) {
    return a.path->head() == "vehicle" && a.path->steps().size() > 1;
  });
  const YAML::Node& view = tree;
  if (under_vehicle && (!view["vehicle"].IsDefined() || view["vehicle"].IsScalar())) {
    const std::string name = view["vehicle"].IsDefined() ? view["vehicle"].Scalar()
                                                         : config::NamedVehicleNames().front();
    if (const auto params = config::NamedVehicle(name))
      tree["vehicle"] = config::VehicleYaml(name, *params);
  }
  const bool under_model = std::any_of(assigned.begin(), assigned.end(),
                                       [](const auto& a) { return UnderControllerModel(*a.path); });
  const YAML::Node model =
      under_model && view["controller"].IsMap() ? view["controller"]["model"] : YAML::Node();
  if (model.IsDefined() && model.IsScalar()) {
    const std::string name = model.Scalar();
    if (const auto params = config::NamedVehicle(name))
      tree["controller"]["model"] = config::VehicleYaml(name, *params);
  }
  for (const Assignment& a : assigned) {
    try {
      SetAtPath(tree, *a.path, a.value);
    } catch (const std::invalid_argument& e) {
      throw a.at->Error(std::string("cannot write this key path into the mission: ") + e.what());
    }
  }
  // The controller flown, with the mission's design values that it accepts: those only another
  // controller accepts would be unknown keys to it (an ARC-LMI mission flown by px4).
  if (!controller.empty()) {
    if (controllers::FindController(controller) == nullptr) {
      SetAtPath(tree, ControllerTypePath(), Scalar(controller));  // the reader names the choices
    } else {
      tree["controller"] = config::ControllerSectionFor(view["controller"], controller);
    }
  }
  return tree;
}

// A run's values with the campaign-file nodes they come from.
std::vector<Assignment> RunAssignments(const CampaignSpec& spec,
                                       const std::vector<std::size_t>& idx,
                                       const RunValues& values) {
  std::vector<Assignment> assigned;
  for (std::size_t a = 0; a < spec.grid.size(); ++a)
    assigned.push_back({&spec.grid[a].path, values.grid[a], &spec.grid[a].values[idx[a]], false});
  for (std::size_t i = 0; i < spec.vary.size(); ++i)
    assigned.push_back({&spec.vary[i].path, values.drawn[i], &spec.vary[i].at, true});
  return assigned;
}

}  // namespace

CampaignPlan CampaignPlan::Build(CampaignSpec spec, const BaseMission& mission) {
  CampaignPlan p;
  p.spec_ = std::move(spec);
  p.mission_source_ = mission.source;
  const YamlView& campaign = *p.spec_.root;

  // The base mission as a file of its own (its errors are located in it).
  const YamlView root = YamlView::LoadString(mission.text, mission.source);
  const config::MissionFile base = config::ReadMissionFile(root);
  p.base_ = YAML::Clone(root.node());
  p.mission_name_ = root.Has("name") ? base.name : mission.stem;
  if (!root.Has("name")) p.base_["name"] = p.mission_name_;
  if (p.spec_.controllers.empty()) {
    for (const scenario::FlightConfig& f : base.flights)
      p.controllers_.emplace_back(f.controller);
  } else {
    p.controllers_ = p.spec_.controllers;
  }

  // Size: cells x runs x controllers, bounded.
  long double runs = static_cast<long double>(p.spec_.runs) * p.controllers_.size();
  for (const GridAxis& a : p.spec_.grid) {
    p.cell_count_ *= a.values.size();
    runs *= a.values.size();
    if (runs > static_cast<long double>(kMaxCampaignRuns)) break;
  }
  if (runs > static_cast<long double>(kMaxCampaignRuns)) {
    throw p.spec_.runs_at->Error("grid cells x runs x controllers is more than " +
                                 std::to_string(kMaxCampaignRuns) +
                                 " runs; allowed: at most that many (split the campaign)");
  }

  auto read = [&](const std::vector<Assignment>& assigned, const std::string& controller,
                  const std::string& context) {
    const YAML::Node tree = Compose(p.base_, assigned, controller);
    try {
      (void)config::ReadMissionFile(YamlView::FromNode(tree, p.mission_source_));
    } catch (const ConfigError& e) {
      Relocate(e, assigned, campaign, context);
    }
  };

  // Each controller on the base mission.
  for (std::size_t i = 0; i < p.spec_.controllers.size(); ++i) {
    const YAML::Node tree = Compose(p.base_, {}, p.spec_.controllers[i]);
    try {
      (void)config::ReadMissionFile(YamlView::FromNode(tree, p.mission_source_));
    } catch (const ConfigError& e) {
      if (PathsOverlap(e.key_path(), "controller.type"))
        throw p.spec_.controller_nodes[i].Error("not a controller: " + e.message());
      throw p.spec_.controller_nodes[i].Error("the mission flown by " + p.spec_.controllers[i] +
                                              " is invalid: " + e.what());
    }
  }

  // Every cell with each vary item at its extremes (probe set j takes each item's j-th probe).
  std::vector<std::vector<YAML::Node>> probes;
  std::size_t probe_sets = 1;
  for (const VaryItem& v : p.spec_.vary) {
    probes.push_back(Probes(v.distribution));
    probe_sets = std::max(probe_sets, probes.back().size());
  }
  for (std::uint64_t cell = 0; cell < p.cell_count_; ++cell) {
    const std::vector<std::size_t> idx = p.CellIndices(cell);
    std::vector<Assignment> assigned;
    std::string context = "grid cell";
    for (std::size_t a = 0; a < p.spec_.grid.size(); ++a) {
      const GridAxis& axis = p.spec_.grid[a];
      assigned.push_back({&axis.path, axis.values[idx[a]].node(), &axis.values[idx[a]], false});
      context += " " + axis.path.text() + " = " + NodeText(axis.values[idx[a]].node());
    }
    if (p.spec_.grid.empty()) context = "the mission";
    const std::size_t grid_size = assigned.size();
    for (std::size_t j = 0; j < probe_sets; ++j) {
      assigned.resize(grid_size);
      for (std::size_t v = 0; v < p.spec_.vary.size(); ++v) {
        const VaryItem& item = p.spec_.vary[v];
        assigned.push_back({&item.path, probes[v][j % probes[v].size()], &item.at, true});
      }
      read(assigned, p.controllers_.front(), context);
    }
  }
  return p;
}

RunCoordinates CampaignPlan::Locate(std::uint64_t run) const {
  if (run >= run_count()) {
    throw std::out_of_range("run " + std::to_string(run) + ": the campaign has runs 0 to " +
                            std::to_string(run_count() - 1));
  }
  RunCoordinates c;
  c.run = run;
  c.controller = static_cast<std::size_t>(run % controllers_.size());
  c.sample = run / controllers_.size();
  c.cell = c.sample / spec_.runs;
  c.replicate = c.sample % spec_.runs;
  return c;
}

std::vector<std::size_t> CampaignPlan::CellIndices(std::uint64_t cell) const {
  std::vector<std::size_t> idx(spec_.grid.size());
  for (std::size_t a = spec_.grid.size(); a-- > 0;) {
    const std::size_t n = spec_.grid[a].values.size();
    idx[a] = static_cast<std::size_t>(cell % n);
    cell /= n;
  }
  return idx;
}

RunValues CampaignPlan::Values(std::uint64_t run) const {
  RunValues v;
  v.at = Locate(run);
  v.sample_seed = SampleSeed(spec_.seed, v.at.sample);
  const std::vector<std::size_t> idx = CellIndices(v.at.cell);
  for (std::size_t a = 0; a < spec_.grid.size(); ++a)
    v.grid.push_back(spec_.grid[a].values[idx[a]].node());
  for (std::size_t i = 0; i < spec_.vary.size(); ++i)
    v.drawn.push_back(Draw(spec_.vary[i].distribution, DrawStream(v.sample_seed, i)));
  return v;
}

YAML::Node CampaignPlan::MissionTree(const RunValues& values) const {
  return Compose(base_, RunAssignments(spec_, CellIndices(values.at.cell), values),
                 controllers_[values.at.controller]);
}

scenario::FlightConfig CampaignPlan::Flight(const RunValues& values) const {
  const std::vector<Assignment> assigned =
      RunAssignments(spec_, CellIndices(values.at.cell), values);
  const YAML::Node tree = Compose(base_, assigned, controllers_[values.at.controller]);
  try {
    config::MissionFile m = config::ReadMissionFile(YamlView::FromNode(tree, mission_source_));
    return std::move(m.flights.front());
  } catch (const ConfigError& e) {
    Relocate(e, assigned, *spec_.root, "run " + std::to_string(values.at.run));
  }
}

}  // namespace arclmi::campaign
