#include "database_builder/table_diff.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/hdf5_file.h"
#include "core/table_hdf5.h"
#include "database_builder/published_database.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;

std::map<std::string, GriddedTable> tables_of(const fs::path& file) {
  std::map<std::string, GriddedTable> out;
  const std::vector<std::string> paths = table_paths(file);
  const hdf5::File f = hdf5::File::open(file);
  const hdf5::Group root = f.root();
  for (const std::string& path : paths) {
    const std::size_t slash = path.rfind('/');
    const std::string parent = path.substr(1, slash == 0 ? 0 : slash - 1);
    const std::string name = path.substr(slash + 1);
    out.emplace(
        path, parent.empty() ? read_table(root, name) : read_table(root.open_group(parent), name));
  }
  return out;
}

// B's table with every axis clamped, for lookups at A's grid points.
GriddedTable clamped(const GriddedTable& t) {
  std::vector<Axis> axes = t.grid().axes();
  for (Axis& a : axes) a.out_of_range = OutOfRange::clamp;
  return GriddedTable(t.name(), t.unit(), t.description(), std::move(axes), t.values());
}

}  // namespace

std::string_view to_string(DiffStatus status) {
  switch (status) {
    case DiffStatus::compared: return "compared";
    case DiffStatus::only_in_a: return "only in A";
    case DiffStatus::only_in_b: return "only in B";
    case DiffStatus::incomparable: return "incomparable";
  }
  return "compared";
}

TableDifference diff_tables(std::string path, const GriddedTable& a, const GriddedTable& b,
                            const PointFilter& include) {
  TableDifference d;
  d.path = std::move(path);
  d.unit = a.unit();
  const std::vector<Axis>& ax = a.grid().axes();
  const std::vector<Axis>& bx = b.grid().axes();
  bool same_axes = ax.size() == bx.size() && a.unit() == b.unit();
  bool same_breakpoints = same_axes;
  for (std::size_t i = 0; same_axes && i < ax.size(); ++i) {
    same_axes = ax[i].name == bx[i].name && ax[i].unit == bx[i].unit;
    same_breakpoints = same_breakpoints && same_axes && ax[i].breakpoints == bx[i].breakpoints;
  }
  if (!same_axes) {
    d.status = DiffStatus::incomparable;
    d.detail = "the tables have different axes or value units";
    return d;
  }
  d.resampled = !same_breakpoints;
  const GriddedTable b_lookup = clamped(b);
  const std::size_t rank = ax.size();
  const std::vector<std::size_t> shape = a.grid().shape();
  std::vector<std::size_t> index(rank, 0);
  std::vector<double> query(rank);
  std::vector<AxisCoordinate> point(rank);
  double sum_sq = 0.0;
  for (std::size_t k = 0; k < a.values().size(); ++k) {
    // Row-major index of point k (last axis fastest).
    std::size_t rest = k;
    for (std::size_t i = rank; i-- > 0;) {
      index[i] = rest % shape[i];
      rest /= shape[i];
      query[i] = ax[i].breakpoints[index[i]];
      point[i] = {ax[i].name, ax[i].unit, query[i]};
    }
    if (include && !include(point)) continue;
    const double vb = same_breakpoints ? b.values()[k] : b_lookup(std::span<const double>(query));
    const double change = std::abs(vb - a.values()[k]);
    sum_sq += change * change;
    if (change > d.max_abs || d.points == 0) {
      d.max_abs = change;
      d.value_a = a.values()[k];
      d.value_b = vb;
      d.where = point;
    }
    ++d.points;
  }
  d.rms = d.points == 0 ? 0.0 : std::sqrt(sum_sq / static_cast<double>(d.points));
  return d;
}

std::vector<TableDifference> diff_database_files(const fs::path& a, const fs::path& b) {
  const std::map<std::string, GriddedTable> ta = tables_of(a), tb = tables_of(b);
  std::vector<TableDifference> out;
  for (const auto& [path, table] : ta) {
    const auto other = tb.find(path);
    if (other == tb.end()) {
      TableDifference d;
      d.path = path;
      d.status = DiffStatus::only_in_a;
      d.unit = table.unit();
      out.push_back(std::move(d));
    } else {
      out.push_back(diff_tables(path, table, other->second));
    }
  }
  for (const auto& [path, table] : tb)
    if (!ta.contains(path)) {
      TableDifference d;
      d.path = path;
      d.status = DiffStatus::only_in_b;
      d.unit = table.unit();
      out.push_back(std::move(d));
    }
  std::sort(out.begin(), out.end(),
            [](const TableDifference& x, const TableDifference& y) { return x.path < y.path; });
  return out;
}

}  // namespace tailsim::database_builder
