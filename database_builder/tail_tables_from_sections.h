#pragma once
/// From wind-tunnel section runs to the database's tail tables (seed §3.2-3.3): pick the
/// runs of one ice shape at one tunnel speed, put them on one (alpha, elevator) grid (the
/// union of the runs' alpha points; each run linearly interpolated onto it, held at its
/// ends), turn them 3-D (tail_3d_correction.h) and rename them to the schema's tail tables
/// CL_t, CD_t, Cm_t, Ch_t over (alpha_tail [rad], elevator [rad]), both axes clamped (the
/// tested range is the range: past it the end values are held).

#include <string_view>

#include "core/aero_database.h"
#include "database_builder/data_coverage.h"
#include "database_builder/tail_3d_correction.h"
#include "windtunnel_data/section_run.h"

namespace tailsim::database_builder {

/// Throws InputError (channel = ice) when no run has that ice shape and speed (to 0.5 m/s),
/// or when two runs share a deflection.
SectionTables section_tables(const windtunnel_data::SectionDataSet& data, std::string_view ice,
                             double speed);

/// The runs section_tables(data, ice, speed) takes, each with its tested alpha range (the
/// tables hold a run's end values past it). Same errors as section_tables.
SectionCoverage section_coverage(const windtunnel_data::SectionDataSet& data, std::string_view ice,
                                 double speed);

/// The 3-D tables under the schema's names, with `eta` as the tail's eta table.
::tailsim::TailTables schema_tail_tables(const TailTables& tail_3d, GriddedTable eta);

}  // namespace tailsim::database_builder
