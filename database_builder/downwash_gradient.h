#pragma once
/// The downwash gradient d eps/d alpha derived from the eps table itself, so that the two
/// downwash tables of a database agree by construction: the lag of simulator/downwash_lag.h
/// reads d eps/d alpha, the tail's steady flow reads eps, and a manoeuvre must move the
/// lag's input by exactly what it moves the table's eps.
///
/// eps is linear in alpha between its breakpoints x_0 < ... < x_{n-1} (slopes
/// s_i = (eps_{i+1} - eps_i)/(x_{i+1} - x_i)) and held outside them, so d eps/d alpha is s_i
/// inside cell i, 0 outside, and jumps at each breakpoint. The gradient table has alpha
/// breakpoints x_i - d and x_i + d around every x_i (d = 1e-3 of the narrowest cell), value
/// s_{i-1} before and s_i after (0 outside the ends), the other axes as eps's. Read linearly
/// (as every table), it equals d eps/d alpha exactly wherever alpha is farther than d from
/// a breakpoint, and within d it passes linearly from one slope to the next: the integral
/// of the gradient over any alpha interval whose ends are not within d of a breakpoint is
/// the change of eps over it, exactly. A single breakpoint along alpha gives g = 0.

#include <string>

#include "core/gridded_table.h"

namespace tailsim::database_builder {

/// The gradient table (unit "1") of `epsilon` along its first axis, named `name`.
GriddedTable alpha_gradient(const GriddedTable& epsilon, std::string name, std::string description);

}  // namespace tailsim::database_builder
