#include "arclmi/config/vehicle_file.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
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

}  // namespace

VehicleFile ReadVehicle(const YamlView& node) {
  const std::vector<std::string> keys = {"name",
                                         "mass_kg",
                                         "g_mps2",
                                         "ixx_kgm2",
                                         "iyy_kgm2",
                                         "izz_kgm2",
                                         "ixz_kgm2",
                                         "i_r_kgm2",
                                         "k_t_ns2",
                                         "b_nms2",
                                         "l_phi_f_m",
                                         "l_phi_b_m",
                                         "l_theta_f_m",
                                         "l_theta_b_m",
                                         "k_s_kg_per_m",
                                         "k_u_kg_per_m",
                                         "k_m_per_s",
                                         "omega_min_radps",
                                         "omega_max_radps",
                                         "drag_frame",
                                         "rotor_reaction_torque",
                                         "payload"};
  RejectKeysWithoutUnit(node, keys);
  node.CheckKeys(keys);
  VehicleFile out;
  out.name = node.String("name");
  QuadrotorParams& p = out.params;
  p.mass_kg = node.Double("mass_kg", Range::Positive("kg"));
  p.g_mps2 = node.Double("g_mps2", Range::NonNegative("m/s^2"));
  p.ixx_kgm2 = node.Double("ixx_kgm2", Range::Positive("kg m^2"));
  p.iyy_kgm2 = node.Double("iyy_kgm2", Range::Positive("kg m^2"));
  p.izz_kgm2 = node.Double("izz_kgm2", Range::Positive("kg m^2"));
  p.ixz_kgm2 = node.Double("ixz_kgm2", Range::Any("kg m^2"));
  p.i_r_kgm2 = node.Double("i_r_kgm2", Range::NonNegative("kg m^2"));
  p.k_t_ns2 = node.Double("k_t_ns2", Range::Positive("N s^2"));
  p.b_nms2 = node.Double("b_nms2", Range::Positive("N m s^2"));
  p.l_phi_f_m = node.Double("l_phi_f_m", Range::Positive("m"));
  p.l_phi_b_m = node.Double("l_phi_b_m", Range::Positive("m"));
  p.l_theta_f_m = node.Double("l_theta_f_m", Range::Positive("m"));
  p.l_theta_b_m = node.Double("l_theta_b_m", Range::Positive("m"));
  p.k_s_kg_per_m = node.Double("k_s_kg_per_m", Range::NonNegative("kg/m"));
  p.k_u_kg_per_m = node.Double("k_u_kg_per_m", Range::NonNegative("kg/m"));
  p.k_m_per_s = node.Double("k_m_per_s", Range::Positive("1/s"));
  p.omega_min_radps = node.Double("omega_min_radps", Range::NonNegative("rad/s"));
  p.omega_max_radps = node.Double("omega_max_radps", Range::Positive("rad/s"));
  if (const auto frame = node.OptionalChild("drag_frame")) {
    p.drag_frame =
        frame->AsEnum({"inertial", "body"}) == "body" ? DragFrame::kBody : DragFrame::kInertial;
  }
  p.rotor_reaction_torque = node.Bool("rotor_reaction_torque", false);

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

VehicleFile LoadVehicleFile(const std::filesystem::path& path) {
  return ReadVehicle(YamlView::LoadFile(path));
}

}  // namespace arclmi::config
