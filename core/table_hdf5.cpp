#include "core/table_hdf5.h"

#include <string>

#include "core/input_error.h"

namespace tailsim {
namespace {

constexpr const char* kSchema = "tailsim_table_schema";
constexpr const char* kFix = "rewrite the table file with tailsim";

std::string breakpoints_key(std::size_t axis) { return "breakpoints_" + std::to_string(axis); }

std::vector<std::string> read_per_axis(const hdf5::Dataset& ds, const char* key, std::size_t rank) {
  std::vector<std::string> v = ds.read_strings_attribute(key);
  if (v.size() != rank)
    throw ds.error("attribute '" + std::string(key) + "' has " + std::to_string(v.size()) +
                       " entries for " + std::to_string(rank) + " axes",
                   kFix);
  return v;
}

}  // namespace

void write_table(const hdf5::Group& group, const GriddedTable& table) {
  const std::string& name = table.name();
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw group.error("table name '" + name + "' cannot name an HDF5 dataset",
                      "use a table name without '/' that is not empty or '.'");
  if (group.exists(name))
    throw group.error("a table or group named '" + name + "' is already in the file",
                      "give every table a distinct name");
  const TableGrid& grid = table.grid();
  const std::vector<std::size_t> shape = grid.shape();
  const hdf5::Dataset ds = group.write_dataset(name, shape, table.values());
  ds.write_int_attribute(kSchema, kTableSchemaVersion);
  ds.write_string_attribute("unit", table.unit());
  ds.write_string_attribute("description", table.description());
  std::vector<std::string> names, units, policies;
  for (const Axis& a : grid.axes()) {
    names.push_back(a.name);
    units.push_back(a.unit);
    policies.emplace_back(to_string(a.out_of_range));
  }
  ds.write_strings_attribute("axis_names", names);
  ds.write_strings_attribute("axis_units", units);
  ds.write_strings_attribute("axis_out_of_range", policies);
  for (std::size_t i = 0; i < grid.rank(); ++i)
    ds.write_doubles_attribute(breakpoints_key(i), grid.axis(i).breakpoints);
}

GriddedTable read_table(const hdf5::Group& group, std::string_view name) {
  const hdf5::Dataset ds = group.open_dataset(name);
  if (!ds.has_attribute(kSchema))
    throw ds.error("not a tailsim table (no '" + std::string(kSchema) + "' attribute)", kFix);
  const std::int64_t schema = ds.read_int_attribute(kSchema);
  if (schema != kTableSchemaVersion)
    throw ds.error("table schema version " + std::to_string(schema) + " is not supported (" +
                       "this tailsim reads version " + std::to_string(kTableSchemaVersion) + ")",
                   "use the tailsim version that wrote the file");
  const std::vector<std::size_t> shape = ds.dims();
  const std::size_t rank = shape.size();
  if (rank < 1 || rank > TableGrid::max_rank)
    throw ds.error("a table has 1 to " + std::to_string(TableGrid::max_rank) +
                       " dimensions, this dataset has " + std::to_string(rank),
                   kFix);
  const std::vector<std::string> names = read_per_axis(ds, "axis_names", rank);
  const std::vector<std::string> units = read_per_axis(ds, "axis_units", rank);
  const std::vector<std::string> policies = read_per_axis(ds, "axis_out_of_range", rank);
  std::vector<Axis> axes;
  for (std::size_t i = 0; i < rank; ++i) {
    const std::optional<OutOfRange> policy = parse_out_of_range(policies[i]);
    if (!policy)
      throw ds.error("axis '" + names[i] + "': unknown out_of_range '" + policies[i] + "'",
                     "use clamp, extrapolate or error");
    std::vector<double> b = ds.read_doubles_attribute(breakpoints_key(i));
    if (b.size() != shape[i])
      throw ds.error("axis '" + names[i] + "' has " + std::to_string(b.size()) +
                         " breakpoints but the dataset has " + std::to_string(shape[i]) +
                         " points along it",
                     kFix);
    axes.push_back({names[i], units[i], std::move(b), *policy});
  }
  std::string unit = ds.read_string_attribute("unit");
  std::string description = ds.read_string_attribute("description");
  std::vector<double> values = ds.read();
  try {
    return GriddedTable(std::string(name), std::move(unit), std::move(description), std::move(axes),
                        std::move(values));
  } catch (const InputError& e) {
    throw ds.error(e.problem(), e.fix());
  }
}

std::vector<GriddedTable> read_tables(const hdf5::Group& group) {
  std::vector<GriddedTable> tables;
  for (const std::string& name : group.children())
    if (!group.is_group(name)) tables.push_back(read_table(group, name));
  return tables;
}

void write_tables(const std::filesystem::path& path, std::span<const GriddedTable> tables,
                  Publish mode) {
  hdf5::write_file(path, mode, [&](const hdf5::Group& root) {
    for (const GriddedTable& table : tables) write_table(root, table);
  });
}

std::vector<GriddedTable> read_tables(const std::filesystem::path& path) {
  return read_tables(hdf5::File::open(path).root());
}

}  // namespace tailsim
