#pragma once
/// Differences between two databases, table by table (`tailsim db diff A B`): for every
/// table path in either file, the largest absolute change |B - A| with the breakpoint
/// coordinates where it occurs, and the RMS change over A's grid points.
///
/// Grids: when both tables have the same axes (names, units) and identical breakpoints,
/// values are compared point by point. When the breakpoints differ, B is interpolated
/// (multilinearly, as the simulator would look it up, clamped at B's ends) at A's grid
/// points and the result is flagged resampled. Tables with other axes cannot be compared
/// and are reported as such; a table in one file only is reported too. The first grid
/// point in row-major order wins ties for the maximum, so output is deterministic.

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/gridded_table.h"

namespace tailsim::database_builder {

enum class DiffStatus { compared, only_in_a, only_in_b, incomparable };
std::string_view to_string(DiffStatus status);

struct AxisCoordinate {
  std::string axis;
  std::string unit;
  double value = 0.0;  ///< in the axis unit (SI)
};

struct TableDifference {
  std::string path;  ///< e.g. "/tail/iced/CL_t"
  DiffStatus status = DiffStatus::compared;
  std::string unit;  ///< of the values
  bool resampled = false;
  std::size_t points = 0;  ///< grid points compared (A's grid)
  double max_abs = 0.0;
  double rms = 0.0;
  std::vector<AxisCoordinate> where;    ///< grid point of max_abs (A's breakpoints)
  double value_a = 0.0, value_b = 0.0;  ///< at `where`
  std::string detail;                   ///< why incomparable
};

/// Which of A's grid points a comparison covers, from their coordinates (A's axis order).
using PointFilter = std::function<bool(std::span<const AxisCoordinate>)>;

/// Compares two tables (path only labels the result) over A's grid points that `include`
/// accepts (all when empty); `points` is 0 when it accepts none.
TableDifference diff_tables(std::string path, const GriddedTable& a, const GriddedTable& b,
                            const PointFilter& include = {});

/// Every table of two database files, sorted by path. InputError for an unreadable file.
std::vector<TableDifference> diff_database_files(const std::filesystem::path& a,
                                                 const std::filesystem::path& b);

}  // namespace tailsim::database_builder
