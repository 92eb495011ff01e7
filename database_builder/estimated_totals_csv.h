#pragma once
/// Estimated totals as CSV (docs/database-build.md): '#' header lines
///   # schema: tailsim-estimated-totals 1.0
///   # source: <text>
///   # cx_includes_thrust: true|false
/// then one header row and one row per (flap, CT, alpha breakpoint). Columns, any order,
/// each exactly once, named <quantity>_<unit> with the unit fixed per column:
///   flap_deg, CT_1, alpha_deg, alpha_min_deg, alpha_max_deg, elevator_deg
///   CX_1 CZ_1 Cm_1 (values at alpha, elevator, q = 0), CZq_per_rad Cmq_per_rad (per qhat),
///   CZde_per_rad Cmde_per_rad, CYbeta CYp CYr CYda CYdr Clbeta Clp Clr Clda Cldr
///   Cnbeta Cnp Cnr Cnda Cndr (all _per_rad),
///   and for every value column V its standard error V_se (same unit, e.g. CZq_se_per_rad);
///   optionally, all four or none, Cmde_up_per_rad Cmde_up_se_per_rad Cmde_down_per_rad
///   Cmde_down_se_per_rad (ElevatorSides; empty cells in the rows of a configuration
///   without them).
/// Rows of one configuration share alpha_min/alpha_max. Reading is strict: an unknown,
/// missing or repeated column, a bad number or a wrong schema is an InputError with file,
/// line and column.

#include <filesystem>

#include "database_builder/estimated_totals.h"

namespace tailsim::database_builder {

EstimatedTotals read_estimated_totals_csv(const std::filesystem::path& path);

/// Writes atomically, numbers with 17 significant digits (read back bit-exactly).
void write_estimated_totals_csv(const std::filesystem::path& path, const EstimatedTotals& totals);

}  // namespace tailsim::database_builder
