#pragma once
/// The warning `sim`, `replay` and `pushover` print when their runs left a table's
/// estimated envelope (workflows/envelope_check.h): to stderr, so that --json output stays
/// one document, one line per distinct excursion naming every table it concerns, e.g.
///   tailsim: warning: /wing_body/CX_wb, /wing_body/CZ_wb queried at flap = 30 deg, outside
///   its estimated envelope 0..10 deg (extrapolated: highest_tested_flap)

#include <string>
#include <vector>

#include "core/aero_database.h"
#include "workflows/envelope_check.h"

namespace tailsim::cli {

/// The warning lines (without "tailsim: warning: " and newline), tables of one excursion
/// joined, in the order of their first table.
std::vector<std::string> envelope_warnings(const AeroDatabase& db,
                                           const workflows::QueriedRanges& queried);

/// Prints envelope_warnings to stderr, each after "tailsim: warning: ".
void warn_outside_envelope(const AeroDatabase& db, const workflows::QueriedRanges& queried);

}  // namespace tailsim::cli
