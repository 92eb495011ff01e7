#pragma once
/// How `db show` reports a database's mass properties (core/mass_properties.h): the JSON
/// value of the key "mass_properties" and the text block. SI, units in the key names:
///   {"mass_kg", "ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2", "ixz_kg_m2",
///    "cg_station_m", "cg_waterline_m" (null when the c.g. is not recorded), "source"},
/// or null for a file that records none ("not recorded" in the text).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/mass_properties.h"

namespace tailsim::cli {

nlohmann::json mass_properties_json(const std::optional<AircraftMassProperties>& m);

/// Lines starting "mass properties", each ending in '\n'.
std::string mass_properties_text(const std::optional<AircraftMassProperties>& m);

}  // namespace tailsim::cli
