#pragma once
/// Every table's validity envelope (core/table_envelope.h) as the build made it
/// (database_build.h's steps; docs/aero-database.md "Envelope" lists the rules):
///   totals-based tables (wing-body, lateral, downwash, eta_t): covered alpha = the fitted
///     ranges' intersection over the configurations the table is built from (every one for
///     CX_wb, CZ_wb, Cm_wb, Cm0_trim_bias and eta_t; the lowest CT's for the rate, lateral
///     and downwash tables), covered flap and CT = the tested ones; breakpoints `estimated`
///     there (`reference` for totals of a reference model: a source beginning "reference");
///     past the fitted alpha `extrapolated: lift_extension` (CX, CZ, downwash),
///     `extrapolated: cm_edge_slope` (Cm) or `extrapolated: hold_nearest` (trim bias, rate,
///     lateral); an untested flap `extrapolated: highest_tested_flap`; the iced eta_t
///     `extrapolated: iced_eta_factor`; the flight data's airspeed, sideslip and rate ranges
///     added where the table depends on them;
///   tail tables: covered alpha_tail = where every run was tested, elevator = the runs';
///     outside a run's alpha `extrapolated: hold_nearest`.
/// A part the coverage does not give (no section runs) gets no envelope.

#include "core/aero_database.h"
#include "database_builder/database_build.h"

namespace tailsim::database_builder {

/// `db` is the database build_database made from `inputs` (its grids).
DatabaseEnvelope build_envelope(const BuildInputs& inputs, const AeroDatabase& db);

}  // namespace tailsim::database_builder
