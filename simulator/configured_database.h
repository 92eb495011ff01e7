#pragma once
/// The database of one run's configuration: every table held at the run's flap, and at its
/// thrust coefficient when that input is constant (core/table_slice.h), wherever that is
/// exact. A run looks up the same values bit for bit, with fewer axes to locate and half
/// the corners or fewer per table (flap is the second axis of most tables). Built once per
/// AircraftModel; it answers only at that flap (and CT): a lookup elsewhere throws.

#include <optional>

#include "core/aero_database.h"

namespace tailsim::simulator {

/// db held at flap (rad) and, if given, at thrust coefficient ct. InputError where a
/// lookup at those values would throw (an error axis that does not cover them).
AeroDatabase configured_database(const AeroDatabase& db, double flap,
                                 std::optional<double> thrust_coefficient);

}  // namespace tailsim::simulator
