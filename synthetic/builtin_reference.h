#pragma once
/// The built-in reference databases, by the name a command or a campaign gives: "reference"
/// (also "reference-twin-otter", its database name: the reference Twin Otter,
/// synthetic/reference_twin_otter.h) and "reference-trainer" (the SYNTHETIC trainer's truth,
/// synthetic/reference_trainer.h), with the totals each is built from and the aircraft it
/// is. The canonical spec of each is the one tailsim writes back: "reference" and
/// "reference-trainer".

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aircraft/aircraft_definition.h"
#include "core/aero_database.h"
#include "database_builder/estimated_totals.h"

namespace tailsim::synthetic {

/// The canonical spec of a built-in reference database, or nothing for another name.
std::optional<std::string> builtin_reference_spec(std::string_view name);

/// The canonical specs, in a fixed order ("reference", "reference-trainer").
std::vector<std::string> builtin_reference_specs();

/// The database, its truth totals and its aircraft. std::invalid_argument for a name
/// builtin_reference_spec does not know.
AeroDatabase builtin_reference(std::string_view name);
database_builder::EstimatedTotals builtin_reference_totals(std::string_view name);
aircraft::AircraftDefinition builtin_reference_aircraft(std::string_view name);

}  // namespace tailsim::synthetic
