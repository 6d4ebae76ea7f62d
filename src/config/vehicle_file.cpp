#include "arclmi/config/vehicle_file.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace arclmi::config {
namespace {

using vehicle::DragFrame;
using vehicle::Payload;
using vehicle::QuadrotorParams;

/// A key typed without its unit suffix ("mass" for "mass_kg") is too far from the right key for
/// the edit-distance suggestion: name the unit-carrying key explicitly.
void RejectKeysWithoutUnit(const YamlView& node, const std::vector<std::string>& keys) {
  node.RequireMap();
  for (const auto& kv : node.node()) {
    const std::string key = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    for (const auto& k : keys) {
      if (k.size() > key.size() + 1 && k.compare(0, key.size() + 1, key + "_") == 0) {
        const YamlView at = node.Child(key);
        throw ConfigError(
            node.source(), kv.first.Mark().line + 1, kv.first.Mark().column + 1, at.key_path(),
            "unknown key '" + key + "': keys carry their unit; did you mean '" + k + "'?");
      }
    }
  }
}

// The numeric keys of a vehicle file, in file order (the reader and VehicleYaml share them).
struct NumberField {
  const char* key;
  double QuadrotorParams::*member;
  Range range;
};

const std::vector<NumberField>& NumberFields() {
  static const std::vector<NumberField> kFields = {
      {"mass_kg", &QuadrotorParams::mass_kg, Range::Positive("kg")},
      {"g_mps2", &QuadrotorParams::g_mps2, Range::NonNegative("m/s^2")},
      {"ixx_kgm2", &QuadrotorParams::ixx_kgm2, Range::Positive("kg m^2")},
      {"iyy_kgm2", &QuadrotorParams::iyy_kgm2, Range::Positive("kg m^2")},
      {"izz_kgm2", &QuadrotorParams::izz_kgm2, Range::Positive("kg m^2")},
      {"ixz_kgm2", &QuadrotorParams::ixz_kgm2, Range::Any("kg m^2")},
      {"i_r_kgm2", &QuadrotorParams::i_r_kgm2, Range::NonNegative("kg m^2")},
      {"k_t_ns2", &QuadrotorParams::k_t_ns2, Range::Positive("N s^2")},
      {"b_nms2", &QuadrotorParams::b_nms2, Range::Positive("N m s^2")},
      {"l_phi_f_m", &QuadrotorParams::l_phi_f_m, Range::Positive("m")},
      {"l_phi_b_m", &QuadrotorParams::l_phi_b_m, Range::Positive("m")},
      {"l_theta_f_m", &QuadrotorParams::l_theta_f_m, Range::Positive("m")},
      {"l_theta_b_m", &QuadrotorParams::l_theta_b_m, Range::Positive("m")},
      {"k_s_kg_per_m", &QuadrotorParams::k_s_kg_per_m, Range::NonNegative("kg/m")},
      {"k_u_kg_per_m", &QuadrotorParams::k_u_kg_per_m, Range::NonNegative("kg/m")},
      {"k_m_per_s", &QuadrotorParams::k_m_per_s, Range::Positive("1/s")},
      {"omega_min_radps", &QuadrotorParams::omega_min_radps, Range::NonNegative("rad/s")},
      {"omega_max_radps", &QuadrotorParams::omega_max_radps, Range::Positive("rad/s")},
  };
  return kFields;
}

Payload ReadPayload(const YamlView& node) {
  RejectKeysWithoutUnit(node, {"mass_kg", "release_time_s", "release_factors"});
  node.CheckKeys({"mass_kg", "release_time_s", "release_factors"});
  Payload payload;
  payload.mass_kg = node.Double("mass_kg", Range::NonNegative("kg"));
  payload.release_time_s = node.Double("release_time_s", payload.release_time_s, Range::Any("s"));
  if (const auto f = node.OptionalChild("release_factors")) {
    f->CheckKeys({"ixx", "iyy", "izz", "ixz", "k_s", "k_u"});
    const Range factor{0.0, 2.0, true, false, ""};
    payload.factors.ixx = f->Double("ixx", payload.factors.ixx, factor);
    payload.factors.iyy = f->Double("iyy", payload.factors.iyy, factor);
    payload.factors.izz = f->Double("izz", payload.factors.izz, factor);
    payload.factors.ixz = f->Double("ixz", payload.factors.ixz, factor);
    payload.factors.k_s = f->Double("k_s", payload.factors.k_s, factor);
    payload.factors.k_u = f->Double("k_u", payload.factors.k_u, factor);
  }
  return payload;
}

// The number keys and the modelling options of `node` over `p` (each key optional when
// `base_given`, else the numbers required), then the relations between the fields.
void ReadParams(const YamlView& node, bool base_given, QuadrotorParams& p,
                const std::vector<std::pair<const char*, std::vector<double*>>>& factors = {}) {
  for (const NumberField& f : NumberFields()) {
    p.*f.member =
        base_given ? node.Double(f.key, p.*f.member, f.range) : node.Double(f.key, f.range);
  }
  if (const auto frame = node.OptionalChild("drag_frame")) {
    p.drag_frame =
        frame->AsEnum({"inertial", "body"}) == "body" ? DragFrame::kBody : DragFrame::kInertial;
  }
  p.rotor_reaction_torque = node.Bool("rotor_reaction_torque", p.rotor_reaction_torque);
  for (const auto& [key, members] : factors) {
    const double factor = node.Double(key, 1.0, {0.0, 10.0, true, false, ""});
    for (double* m : members) *m *= factor;
  }

  // Relations between fields (inertia positive definite and physical, omega_min < omega_max):
  // report them at the key they concern.
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const char* key : {"ixz_kgm2", "omega_min_radps"}) {
      if (what.find(key) != std::string::npos && node.Has(key)) {
        throw node.Child(key).Error(what);
      }
    }
    throw node.Error(what);
  }
}

std::vector<std::string> VehicleKeys() {
  std::vector<std::string> keys = {"name"};
  for (const NumberField& f : NumberFields()) keys.emplace_back(f.key);
  for (const char* k : {"drag_frame", "rotor_reaction_torque"}) keys.emplace_back(k);
  return keys;
}

}  // namespace

VehicleFile ReadVehicle(const YamlView& node) {
  std::vector<std::string> keys = VehicleKeys();
  keys.emplace_back("payload");
  RejectKeysWithoutUnit(node, keys);
  node.CheckKeys(keys);
  VehicleFile out;
  out.name = node.String("name");
  ReadParams(node, false, out.params);

  if (const auto payload = node.OptionalChild("payload")) {
    out.payload = ReadPayload(*payload);
    try {
      out.payload->Validate();
    } catch (const std::invalid_argument& e) {
      throw payload->Error(e.what());
    }
  }
  return out;
}

QuadrotorParams ReadVehicleOver(const YamlView& node, const QuadrotorParams& base) {
  std::vector<std::string> keys = VehicleKeys();
  for (const char* k : {"mass_factor", "inertia_factor", "drag_factor"}) keys.emplace_back(k);
  RejectKeysWithoutUnit(node, keys);
  node.CheckKeys(keys);
  (void)node.String("name", "");
  QuadrotorParams p = base;
  ReadParams(node, true, p,
             {{"mass_factor", {&p.mass_kg}},
              {"inertia_factor", {&p.ixx_kgm2, &p.iyy_kgm2, &p.izz_kgm2, &p.ixz_kgm2}},
              {"drag_factor", {&p.k_s_kg_per_m, &p.k_u_kg_per_m}}});
  return p;
}

VehicleFile LoadVehicleFile(const std::filesystem::path& path) {
  return ReadVehicle(YamlView::LoadFile(path));
}

std::optional<QuadrotorParams> NamedVehicle(std::string_view name) {
  if (name == "iris") return vehicle::IrisTable31();
  return std::nullopt;
}

std::vector<std::string> NamedVehicleNames() { return {"iris"}; }

YAML::Node VehicleYaml(const std::string& name, const QuadrotorParams& params) {
  YAML::Node n(YAML::NodeType::Map);
  n["name"] = name;
  for (const NumberField& f : NumberFields()) n[f.key] = ShortestNumber(params.*f.member);
  n["drag_frame"] = vehicle::DragFrameName(params.drag_frame);
  n["rotor_reaction_torque"] = params.rotor_reaction_torque ? "true" : "false";
  return n;
}

}  // namespace arclmi::config
