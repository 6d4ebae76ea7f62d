// The report's numbers as Plotly typed arrays (plot_data.hpp).
#include "plot_data.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

namespace arclmi::report::internal {
namespace {

using nlohmann::json;

// Appends `value`'s bytes, least significant first (typed arrays in the browser are
// little-endian).
template <typename UInt>
void PutLittleEndian(UInt value, std::vector<unsigned char>& out) {
  for (std::size_t b = 0; b < sizeof(UInt); ++b)
    out.push_back(static_cast<unsigned char>(value >> (8 * b)));
}

// Whether float32 keeps every finite sample within kF4RangeTolerance of the samples' range.
template <typename Get>
bool FitsFloat32(std::size_t n, Get get) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, largest = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double v = get(k);
    if (!std::isfinite(v)) continue;
    if (std::abs(v) > std::numeric_limits<float>::max()) return false;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    largest = std::max(largest, std::abs(v));
  }
  const double range = hi > lo ? hi - lo : largest;
  const double tolerance = kF4RangeTolerance * range;
  for (std::size_t k = 0; k < n; ++k) {
    const double v = get(k);
    if (std::isfinite(v) && std::abs(static_cast<double>(static_cast<float>(v)) - v) > tolerance)
      return false;
  }
  return true;
}

template <typename Get>
json Encode(std::size_t n, Get get) {
  std::vector<unsigned char> bytes;
  const bool f4 = FitsFloat32(n, get);
  bytes.reserve(n * (f4 ? 4 : 8));
  for (std::size_t k = 0; k < n; ++k) {
    const double v = std::isfinite(get(k)) ? get(k) : std::numeric_limits<double>::quiet_NaN();
    if (f4) {
      PutLittleEndian(std::bit_cast<std::uint32_t>(static_cast<float>(v)), bytes);
    } else {
      PutLittleEndian(std::bit_cast<std::uint64_t>(v), bytes);
    }
  }
  return {{"dtype", f4 ? "f4" : "f8"}, {"bdata", Base64(bytes)}};
}

}  // namespace

std::string Base64(std::span<const unsigned char> bytes) {
  namespace it = boost::archive::iterators;
  using Encoder = it::base64_from_binary<it::transform_width<const unsigned char*, 6, 8>>;
  std::string out(Encoder(bytes.data()), Encoder(bytes.data() + bytes.size()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

json TypedArray(std::span<const double> v, std::span<const std::size_t> idx) {
  return Encode(idx.size(), [&](std::size_t k) { return v[idx[k]]; });
}

json TypedArray(std::span<const double> v) {
  return Encode(v.size(), [&](std::size_t k) { return v[k]; });
}

json RowSteps(std::span<const std::size_t> idx) {
  std::size_t largest = 0;
  for (std::size_t k = 0; k < idx.size(); ++k)
    largest = std::max(largest, idx[k] - (k == 0 ? 0 : idx[k - 1]));
  const int width = largest <= 0xff ? 1 : largest <= 0xffff ? 2 : 4;
  std::vector<unsigned char> bytes;
  bytes.reserve(idx.size() * static_cast<std::size_t>(width));
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const std::size_t step = idx[k] - (k == 0 ? 0 : idx[k - 1]);
    if (width == 1) PutLittleEndian(static_cast<std::uint8_t>(step), bytes);
    if (width == 2) PutLittleEndian(static_cast<std::uint16_t>(step), bytes);
    if (width == 4) PutLittleEndian(static_cast<std::uint32_t>(step), bytes);
  }
  return {{"dtype", width == 1 ? "u1" : width == 2 ? "u2" : "u4"}, {"bdata", Base64(bytes)}};
}

}  // namespace arclmi::report::internal
