#pragma once
/// `tailsim db export VERSION --csv DIR`: one CSV file per table of a database, for a
/// spreadsheet or any tool without HDF5 (docs/publishing.md "Export to CSV").
///
/// File name: the table's path without its leading '/', each '/' replaced by "__", and
/// ".csv" (/wing_body/CX_wb -> wing_body__CX_wb.csv, /tail/clean/CL_t ->
/// tail__clean__CL_t.csv), all in DIR.
/// Content (UTF-8, '\n' line ends):
///   - comment lines starting with "# ": the table's path, the source (version and
///     SHA-256), the value unit and description, one line per axis (name, unit, breakpoint
///     count, out-of-range policy), then one line per other attribute of the table dataset
///     ("# attribute NAME: JSON"), whatever it is (fitted ranges, envelope, ...);
///   - the column header: one column per axis, "<axis>_<unit>", then "<table>_<unit>",
///     then one column per per-breakpoint attribute (below);
///   - one row per grid point, in the HDF5 order (row-major: the last axis varies
///     fastest); numbers in the shortest form that reads back to the same double.
/// A per-breakpoint attribute is an attribute named `<base>_<i>` (i a 0-based axis index)
/// with as many values as axis i has breakpoints, whose base does not end in "range" (a
/// [min, max] pair like valid_range_<i> stays a header line even on a two-breakpoint axis):
/// its column, named after the attribute, holds the entry of the row's breakpoint along
/// axis i. Strings are quoted as RFC 4180 says when they hold a comma, quote or line end.

#include <filesystem>
#include <string>

#include "database_builder/database_tables.h"
#include "database_builder/export_label.h"

namespace tailsim::database_builder {

/// The file name of a table's CSV ("wing_body__CX_wb.csv").
std::string csv_file_name(const std::string& table_path);

/// The CSV text of one table (deterministic: same table, same bytes).
std::string table_csv(const StoredTable& table, const ExportLabel& label);

/// Writes every table of `database` into the new folder `dir`, atomically
/// (core/atomic_directory.h). InputError if `dir` exists and is not an empty folder, its
/// parent does not exist, or the database cannot be read; nothing is left behind then.
void write_tables_csv(const std::filesystem::path& dir, const std::filesystem::path& database,
                      const ExportLabel& label);

}  // namespace tailsim::database_builder
