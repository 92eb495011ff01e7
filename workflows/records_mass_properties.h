#pragma once
/// The mass properties a database estimated from flight records holds
/// (core/mass_properties.h): the mean over the records of their mass, inertias and, when
/// every record states it, c.g. (station = x, waterline = z of the record's cg_m). The
/// coefficients were estimated at those conditions, so a user flying the database learns
/// what it was estimated at. Nothing when a record states no mass properties: a mean over
/// some of them would describe none.

#include <optional>
#include <span>
#include <string>

#include "core/mass_properties.h"
#include "flight_data/maneuver.h"

namespace tailsim::workflows {

/// `source` is stored with the result; the mean is taken in record order (deterministic).
std::optional<AircraftMassProperties> records_mass_properties(
    std::span<const flight_data::Maneuver> records, std::string source);

}  // namespace tailsim::workflows
