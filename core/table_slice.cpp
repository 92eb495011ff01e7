#include "core/table_slice.h"

#include <array>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace tailsim {

std::optional<GriddedTable> exact_slice(const GriddedTable& table, std::string_view axis,
                                        double value) {
  const TableGrid& grid = table.grid();
  std::size_t k = 0;
  while (k < grid.rank() && grid.axis(k).name != axis) ++k;
  if (k == grid.rank() || grid.axis(k).breakpoints.size() == 1) return std::nullopt;

  // t along this axis as the table's lookup finds it (its errors name the table): the
  // other axes at their first breakpoint, where they weigh nothing.
  std::array<double, TableGrid::max_rank> query{};
  for (std::size_t d = 0; d < grid.rank(); ++d) query[d] = grid.axis(d).breakpoints.front();
  query[k] = value;
  const GridPoint<double> p =
      locate_point(grid, std::span<const double>(query.data(), grid.rank()), table.name());
  const std::size_t n = grid.axis(k).breakpoints.size();
  std::size_t slot = 0;  // axis k among the point's active axes
  for (std::size_t d = 0; d < k; ++d) slot += grid.axis(d).breakpoints.size() > 1 ? 1 : 0;
  const double t = p.t[slot], one_minus_t = p.one_minus_t[slot];
  const std::size_t lower = p.offset / grid.stride(k);

  bool inner_constant = true;
  for (std::size_t d = k + 1; d < grid.rank(); ++d)
    inner_constant = inner_constant && grid.axis(d).breakpoints.size() == 1;
  if (!inner_constant && t != 0.0 && t != 1.0) return std::nullopt;

  const std::size_t inner = grid.stride(k);
  const std::size_t outer = grid.size() / (n * inner);
  const std::vector<double>& v = table.values();
  std::vector<double> sliced;
  sliced.reserve(outer * inner);
  for (std::size_t o = 0; o < outer; ++o) {
    const std::size_t row = (o * n + lower) * inner;
    for (std::size_t i = 0; i < inner; ++i)
      sliced.push_back(one_minus_t * v[row + i] + t * v[row + inner + i]);
  }
  std::vector<Axis> axes = grid.axes();
  axes[k].breakpoints = {value};
  axes[k].out_of_range = OutOfRange::error;
  return GriddedTable(table.name(), table.unit(), table.description(), std::move(axes),
                      std::move(sliced));
}

}  // namespace tailsim
