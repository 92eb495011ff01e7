#pragma once
/// The tables of a database file as stored: every table dataset (core/table_hdf5.h) by its
/// absolute path, with the attributes it carries beyond the table format (the fitted ranges
/// of published files, the envelope, whatever a later writer adds). For readers that must
/// carry everything a table holds without knowing each attribute: the CSV and MATLAB
/// exports, and the comparison of two files' tables.

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "core/gridded_table.h"

namespace tailsim::database_builder {

/// One attribute of a table dataset: its values, read as strings or as numbers (integers
/// become doubles); a scalar reads as one value.
struct TableAttribute {
  std::string name;
  std::variant<std::vector<std::string>, std::vector<double>> values;
  std::size_t size() const;
};

struct StoredTable {
  std::string path;  ///< e.g. "/tail/clean/CL_t"
  GriddedTable table;
  /// The dataset's attributes other than the table format's (tailsim_table_schema, unit,
  /// description, axis_names, axis_units, axis_out_of_range, breakpoints_<i>), sorted by
  /// name. An attribute of a type none of the readers takes (compound, ...) is left out.
  std::vector<TableAttribute> attributes;
};

/// Every table of the file, sorted by path. InputError naming the file for an unreadable
/// file or table.
std::vector<StoredTable> read_stored_tables(const std::filesystem::path& file);

/// True when the attribute belongs to the table format itself (listed above).
bool is_table_format_attribute(const std::string& name);

}  // namespace tailsim::database_builder
