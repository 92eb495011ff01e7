#include "core/elevator_increment.h"

#include <algorithm>

#include "core/input_error.h"

namespace tailsim {

bool has_zero_elevator(const GriddedTable& table) {
  const std::vector<Axis>& axes = table.grid().axes();
  if (axes.size() != 2 || axes[1].name != "elevator") return false;
  const std::vector<double>& de = axes[1].breakpoints;
  return std::find(de.begin(), de.end(), 0.0) != de.end();
}

GriddedTable scaled_elevator_increment(const GriddedTable& table, ElevatorSide side,
                                       double factor) {
  if (!has_zero_elevator(table))
    throw InputError({.channel = table.name()},
                     "the table has no elevator axis with a breakpoint at zero deflection",
                     "scale the table's elevator increment only on tail tables tested at 0");
  const std::vector<double>& de = table.grid().axis(1).breakpoints;
  const std::size_t ne = de.size();
  const auto zero = static_cast<std::size_t>(std::find(de.begin(), de.end(), 0.0) - de.begin());
  std::vector<double> v = table.values();  // row-major, elevator fastest
  for (std::size_t row = 0; row < v.size() / ne; ++row)
    for (std::size_t j = 0; j < ne; ++j)
      if (on_side(side, de[j]))
        v[row * ne + j] = v[row * ne + zero] + factor * (v[row * ne + j] - v[row * ne + zero]);
  return GriddedTable(table.name(), table.unit(), table.description(), table.grid().axes(),
                      std::move(v));
}

}  // namespace tailsim
