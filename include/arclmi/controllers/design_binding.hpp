#pragma once
/// @file
/// Design-value schemas bound to a controller's configuration struct: each DesignValueSpec
/// (section.key, unit, range) with the field of the struct it sets. A controller lists its
/// bindings once; its schema (the registry's design_values, with the defaults read from the
/// default configuration) and the configuration of a mission's design values follow from them.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "arclmi/controllers/controller_entry.hpp"

namespace arclmi::controllers {

template <class Config>
struct DesignBinding {
  DesignValueSpec spec;                   ///< default_value filled by WithDefaults()
  std::function<double&(Config&)> field;  ///< the member the value sets
};

/// The bindings with each spec's default read from `defaults`.
template <class Config>
[[nodiscard]] std::vector<DesignBinding<Config>> WithDefaults(std::vector<DesignBinding<Config>> b,
                                                              Config defaults) {
  for (DesignBinding<Config>& x : b) x.spec.default_value = x.field(defaults);
  return b;
}

/// The schema of the bindings, in their order.
template <class Config>
[[nodiscard]] std::vector<DesignValueSpec> SchemaOf(const std::vector<DesignBinding<Config>>& b) {
  std::vector<DesignValueSpec> s;
  s.reserve(b.size());
  for (const DesignBinding<Config>& x : b) s.push_back(x.spec);
  return s;
}

/// `config` with the values of `values` that the bindings know applied (others ignored).
template <class Config>
[[nodiscard]] Config ApplyDesignValues(Config config, const std::vector<DesignBinding<Config>>& b,
                                       const DesignValues& values) {
  for (const DesignBinding<Config>& x : b) {
    if (const auto it = values.find(x.spec.Path()); it != values.end())
      x.field(config) = it->second;
  }
  return config;
}

}  // namespace arclmi::controllers
