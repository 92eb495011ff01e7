#pragma once
/// Truth recovery: how far a database built from flight-test estimates lies from the
/// database the (synthetic) flight test was flown against, over the range the flight test
/// covered. Only the tables that come from the estimates are compared: the wing-body
/// CX_wb, CZ_wb, Cm_wb, CZq_wb, Cmq_wb and the 15 lateral-directional derivatives.
/// (Cm0_trim_bias is a trim aid, not an aerodynamic quantity; the tail, downwash and eta
/// tables come from the wind-tunnel data and the geometry, the same inputs in both.)
///
/// A grid point of the candidate is in the tested range when one of the estimated
/// configurations has its flap and thrust coefficient (for the axes the table has) and its
/// fitted alpha range holds the point's alpha. Differences as table_diff.h (the truth is
/// interpolated at the candidate's breakpoints when the grids differ).

#include <vector>

#include "core/aero_database.h"
#include "database_builder/estimated_totals.h"
#include "database_builder/table_diff.h"

namespace tailsim::database_builder {

/// The table paths compared, in this order.
std::vector<std::string> recovered_table_paths();

/// One difference per recovered table (path as recovered_table_paths()).
std::vector<TableDifference> truth_recovery(const AeroDatabase& candidate,
                                            const AeroDatabase& truth,
                                            const EstimatedTotals& tested);

}  // namespace tailsim::database_builder
