#pragma once
/// The ranges flight data covered, for the validity envelope of the tables estimated from
/// them (database_builder/data_coverage.h): airspeed (m/s), sideslip beta (rad) and the
/// non-dimensional rates phat = p b/2V, qhat = q cbar/2V, rhat = r b/2V (1), over every
/// sample of the maneuvers flown with the tail in `ice` (those the estimation used). A
/// channel no maneuver has is left out.

#include <vector>

#include "core/aero_database.h"
#include "core/table_envelope.h"
#include "flight_data/maneuver.h"

namespace tailsim::workflows {

std::vector<CoveredRange> flight_coverage(const std::vector<flight_data::Maneuver>& maneuvers,
                                          const WingGeometry& wing, IceState ice);

}  // namespace tailsim::workflows
