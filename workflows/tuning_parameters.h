#pragma once
/// The parameters of a database tuning (docs/output-error.md "Tuning a database"): table
/// scale factors and per-breakpoint increments (simulator/aero_adjustments.h), parsed from
/// the CLI's list, and the tuned database they make.
///   "Cmq_wb"      scale factor on table Cmq_wb (start 1)
///   "CZ_wb@4"     increment of CZ_wb at its first-axis breakpoint 4 deg (alpha, or alpha_t
///                 for the tail tables CL_t, CD_t, Cm_t; start 0, in the table's unit)
///   "CL_t@up"     scale factor on the elevator increment of a tail table (CL_t, CD_t, Cm_t)
///   "CL_t@down"   at trailing-edge-up (de < 0) or -down (de > 0) deflections: the elevator's
///                 effectiveness on that side (start 1; the table needs a breakpoint at 0)
/// Table names are the database's (CX_wb CZ_wb Cm_wb CZq_wb Cmq_wb CL_t CD_t Cm_t CY_beta
/// ... Cn_dr). The tail tables are those of the maneuvers' ice state.

#include <string>
#include <vector>

#include "core/aero_database.h"
#include "simulator/aero_adjustments.h"

namespace tailsim::workflows {

struct TuningParameter {
  std::string name;  ///< as written: "Cmq_wb", "CZ_wb@4"
  simulator::AdjustmentTerm term;
  double start = 0.0;  ///< 1 for a scale factor, 0 for an increment
};

/// The table an adjustment acts on in `db` (tail tables of ice state `ice`).
const GriddedTable& adjusted_table(const AeroDatabase& db, simulator::AdjustedTable table,
                                   IceState ice);

/// Parses a comma-separated list. Throws InputError (channel "--params") for an unknown
/// table, a breakpoint that is not one of the table's first-axis breakpoints (within
/// 1e-6 deg), a table whose first axis extrapolates (increments), or a name given twice.
std::vector<TuningParameter> parse_tuning_parameters(const AeroDatabase& db,
                                                     const std::string& list, IceState ice);

/// `db` with the adjustments applied to its tables (scale: every value times the factor;
/// increment: every entry at the breakpoint plus the value), kind candidate. values[i]
/// belongs to parameters[i].
AeroDatabase tuned_database(const AeroDatabase& db, const std::vector<TuningParameter>& parameters,
                            const std::vector<double>& values, IceState ice);

}  // namespace tailsim::workflows
