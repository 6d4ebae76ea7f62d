#include "arclmi/vehicle/payload.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace arclmi::vehicle {
namespace {

void RequireFactor(const char* field, double v) {
  if (!(std::isfinite(v) && v > 0.0 && v <= 2.0)) {
    std::ostringstream os;
    os.precision(10);
    os << "Payload.factors." << field << " = " << v << ": allowed 0 < value <= 2 [-]";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

void Payload::Validate() const {
  if (!(std::isfinite(mass_kg) && mass_kg >= 0.0)) {
    std::ostringstream os;
    os.precision(10);
    os << "Payload.mass_kg = " << mass_kg << ": allowed 0 <= value < inf [kg]";
    throw std::invalid_argument(os.str());
  }
  if (std::isnan(release_time_s)) {
    throw std::invalid_argument(
        "Payload.release_time_s = nan: allowed -inf < value <= inf (inf = by event) [s]");
  }
  RequireFactor("ixx", factors.ixx);
  RequireFactor("iyy", factors.iyy);
  RequireFactor("izz", factors.izz);
  RequireFactor("ixz", factors.ixz);
  RequireFactor("k_s", factors.k_s);
  RequireFactor("k_u", factors.k_u);
}

QuadrotorParams ParamsWithPayload(const QuadrotorParams& base, const Payload& payload) {
  QuadrotorParams p = base;
  p.mass_kg = base.mass_kg + payload.mass_kg;
  return p;
}

QuadrotorParams ParamsAfterRelease(const QuadrotorParams& base, const Payload& payload) {
  QuadrotorParams p = base;
  p.ixx_kgm2 *= payload.factors.ixx;
  p.iyy_kgm2 *= payload.factors.iyy;
  p.izz_kgm2 *= payload.factors.izz;
  p.ixz_kgm2 *= payload.factors.ixz;
  p.k_s_kg_per_m *= payload.factors.k_s;
  p.k_u_kg_per_m *= payload.factors.k_u;
  return p;
}

QuadrotorParams ParamsAtTime(const QuadrotorParams& base, const Payload& payload, double t_s,
                             bool released_by_event) {
  if (released_by_event || t_s >= payload.release_time_s) {
    return ParamsAfterRelease(base, payload);
  }
  return ParamsWithPayload(base, payload);
}

}  // namespace arclmi::vehicle
