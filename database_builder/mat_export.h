#pragma once
/// `tailsim db export VERSION --mat FILE`: a MATLAB level-5 MAT-file (written with matio,
/// uncompressed) holding one struct per table of a database (docs/publishing.md "Export to
/// MATLAB").
///
/// Variable name: the table's path without its leading '/', each '/' replaced by "__"
/// (/wing_body/CX_wb -> wing_body__CX_wb, /tail/clean/CL_t -> tail__clean__CL_t). Fields:
///   path, name, unit, description   char (UTF-16, as MATLAB stores text)
///   axis_names, axis_units,         1 x rank cell of char
///   axis_out_of_range
///   breakpoints                     1 x rank cell of n_i x 1 double (SI)
///   values                          n_1 x n_2 x ... x n_rank double: values(i1, i2, ...)
///                                   is the value at breakpoints{1}(i1), breakpoints{2}(i2),
///                                   ... (MATLAB's ndgrid order, so
///                                   griddedInterpolant(breakpoints, values) looks it up);
///                                   a one-axis table is n_1 x 1
///   attributes                      1 x 1 struct: every other attribute of the table dataset
///                                   (fitted ranges, envelope, ...), numbers as 1 x n double,
///                                   strings as 1 x n cell of char; names made MATLAB-valid
/// and one variable tailsim_export (source, sha256, tables: cell of the variable names,
/// paths: cell of the table paths, in the same order).

#include <filesystem>
#include <string>

#include "database_builder/export_label.h"

namespace tailsim::database_builder {

/// The MAT variable name of a table path ("wing_body__CX_wb").
std::string mat_variable_name(const std::string& table_path);

/// Writes the MAT-file atomically, refusing an existing `file` (Publish::no_clobber).
/// InputError if it exists, the database cannot be read or matio fails to write.
void write_tables_mat(const std::filesystem::path& file, const std::filesystem::path& database,
                      const ExportLabel& label);

}  // namespace tailsim::database_builder
