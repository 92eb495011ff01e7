#pragma once
/// Internal helpers of the output-error models: channels with a metadata fallback (mass,
/// inertias, reference geometry) and the errors that name the file, channel and fix.

#include <fmt/format.h>

#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "flight_data/maneuver.h"

namespace tailsim::estimation::detail {

inline std::vector<double> required(const flight_data::Maneuver& m, const std::string& name,
                                    const std::string& model) {
  if (!m.has(name)) {
    throw InputError({.file = m.metadata().source_file, .channel = name},
                     fmt::format("maneuver '{}' has no '{}' channel, needed by the {} "
                                 "output-error model",
                                 m.metadata().maneuver_id, name, model),
                     fmt::format("add the {} channel to the file", name));
  }
  const auto v = m.values(name);
  return {v.begin(), v.end()};
}

/// The channel, else a constant from the metadata (mass properties, reference geometry).
inline std::vector<double> channel_or(const flight_data::Maneuver& m, const std::string& name,
                                      std::optional<double> fallback, const std::string& model) {
  if (m.has(name) || !fallback) return required(m, name, model);
  return std::vector<double>(m.samples(), *fallback);
}

inline std::vector<double> mass_property(const flight_data::Maneuver& m, const std::string& name,
                                         const std::string& model) {
  std::optional<double> v;
  if (const auto& mp = m.metadata().mass_properties) {
    if (name == "mass") v = mp->mass_kg;
    if (name == "Ixx") v = mp->ixx_kg_m2;
    if (name == "Iyy") v = mp->iyy_kg_m2;
    if (name == "Izz") v = mp->izz_kg_m2;
    if (name == "Ixz") v = mp->ixz_kg_m2;
  }
  return channel_or(m, name, v, model);
}

inline std::vector<double> geometry(const flight_data::Maneuver& m, const std::string& name,
                                    const std::string& model) {
  std::optional<double> v;
  if (const auto& g = m.metadata().reference_geometry) {
    if (name == "S") v = g->area_m2;
    if (name == "b") v = g->span_m;
    if (name == "cbar") v = g->chord_m;
  }
  return channel_or(m, name, v, model);
}

inline double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace tailsim::estimation::detail
