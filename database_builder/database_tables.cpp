#include "database_builder/database_tables.h"

#include <cctype>
#include <optional>

#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "core/table_hdf5.h"
#include "database_builder/published_database.h"

namespace tailsim::database_builder {
namespace {

// The attribute as the first reader that takes its type; nothing if none does.
std::optional<TableAttribute> read_attribute(const hdf5::Dataset& ds, const std::string& name) {
  try {
    return TableAttribute{name, ds.read_strings_attribute(name)};
  } catch (const InputError&) {}
  try {
    return TableAttribute{name, ds.read_doubles_attribute(name)};
  } catch (const InputError&) {}
  try {
    return TableAttribute{name,
                          std::vector<double>{static_cast<double>(ds.read_int_attribute(name))}};
  } catch (const InputError&) {}
  return std::nullopt;
}

}  // namespace

std::size_t TableAttribute::size() const {
  return std::visit([](const auto& v) { return v.size(); }, values);
}

bool is_table_format_attribute(const std::string& name) {
  static const char* const kFormat[] = {"tailsim_table_schema", "unit",       "description",
                                        "axis_names",           "axis_units", "axis_out_of_range"};
  for (const char* f : kFormat)
    if (name == f) return true;
  constexpr std::string_view kBreakpoints = "breakpoints_";
  if (!name.starts_with(kBreakpoints) || name.size() == kBreakpoints.size()) return false;
  for (std::size_t i = kBreakpoints.size(); i < name.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

std::vector<StoredTable> read_stored_tables(const std::filesystem::path& file) {
  const std::vector<std::string> paths = table_paths(file);
  const hdf5::File f = hdf5::File::open(file);
  const hdf5::Group root = f.root();
  std::vector<StoredTable> out;
  for (const std::string& path : paths) {
    const std::size_t slash = path.rfind('/');
    const std::string parent = path.substr(1, slash == 0 ? 0 : slash - 1);
    const std::string name = path.substr(slash + 1);
    StoredTable t{
        path,
        parent.empty() ? read_table(root, name) : read_table(root.open_group(parent), name),
        {}};
    const hdf5::Dataset ds = root.open_dataset(path.substr(1));
    for (const std::string& a : ds.attribute_names())
      if (!is_table_format_attribute(a))
        if (std::optional<TableAttribute> attribute = read_attribute(ds, a))
          t.attributes.push_back(std::move(*attribute));
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace tailsim::database_builder
