#include "arclmi/controllers/flight_controller.hpp"

#include <cmath>
#include <stdexcept>

#include "arclmi/controllers/controller_entry.hpp"

namespace arclmi::controllers {

FlightController::FlightController(double period_s) : period_s_(period_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("controller period_s = " + std::to_string(period_s) +
                                ": allowed 0 < value < inf [s]");
  }
}

std::optional<std::size_t> FindTelemetryColumn(const FlightController& controller,
                                               std::string_view name) {
  const std::vector<TelemetryColumn>& columns = controller.telemetry_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == name) return i;
  }
  return std::nullopt;
}

double DesignValue(const DesignValues& values, const DesignValueSpec& spec) {
  const auto it = values.find(spec.Path());
  return it == values.end() ? spec.default_value : it->second;
}

}  // namespace arclmi::controllers
