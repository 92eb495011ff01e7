#pragma once
/// The elevator increment of a tail table over (alpha_t, elevator): v(alpha_t, de) minus the
/// zero-deflection value v(alpha_t, 0) of its row, and that increment scaled on one side of
/// zero deflection only (trailing edge up, de < 0, or down, de > 0): the elevator's
/// effectiveness on that side. Two users: the output-error tuning's CL_t@up / CL_t@down
/// (simulator/aero_adjustments.h) and the builder's matching of a flight estimate per side
/// (database_builder/database_build.h). With a breakpoint at de = 0, editing the entries is
/// exactly the same change of the linearly interpolated table.

#include "core/gridded_table.h"

namespace tailsim {

enum class ElevatorSide { trailing_edge_up, trailing_edge_down };

/// Whether deflection de (rad) lies on `side` (zero lies on neither).
inline bool on_side(ElevatorSide side, double de) {
  return side == ElevatorSide::trailing_edge_up ? de < 0.0 : de > 0.0;
}

/// Whether `table` is 2-D with an "elevator" second axis that has a breakpoint at 0.
bool has_zero_elevator(const GriddedTable& table);

/// `table` with every entry on `side` moved to v0 + factor (v - v0), v0 its row's entry at
/// zero elevator. Throws InputError (channel = the table's name) unless has_zero_elevator.
GriddedTable scaled_elevator_increment(const GriddedTable& table, ElevatorSide side, double factor);

}  // namespace tailsim
