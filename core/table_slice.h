#pragma once
/// A table held at one value of one axis, for a run that never moves along it (the flap
/// and, with a constant thrust input, the thrust coefficient of one simulation): the axis
/// keeps the single breakpoint `value` (policy error: the slice answers only there) and
/// each row of values along it is blended once, (1 - t) a + t b, with the t of the table's
/// own lookup (core/gridded_table.h).
///
/// The slice is offered only where it is exact: a lookup of the slice equals the table's
/// lookup at `value` bit for bit (values and Jet derivatives; an exact zero may change
/// sign). The table blends its axes last to first, so that holds when every axis after
/// this one has a single breakpoint (the slice's blend is the table's innermost one), or
/// when t is exactly 0 or 1 (value on a breakpoint or held by clamp). Elsewhere the blend
/// order would change the last bits, and the table is kept whole.

#include <optional>
#include <string_view>

#include "core/gridded_table.h"

namespace tailsim {

/// The table held at `axis` = `value` when that is exact (above); nullopt when it is not,
/// or when there is nothing to hold (no such axis, or one breakpoint already: the table
/// then answers there as it is). NumericalError as a lookup of `value` along the axis would
/// throw (outside an error axis, not finite).
std::optional<GriddedTable> exact_slice(const GriddedTable& table, std::string_view axis,
                                        double value);

}  // namespace tailsim
