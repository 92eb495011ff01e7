#pragma once
/// Whether two databases hold the same tables bit for bit, the registry's test for "this
/// candidate was published already" (Registry::publish refuses it, the pipeline reports
/// the version instead of publishing again). Same tables means: the same set of table
/// paths, and for each the same value unit, the same axes (names, units, out-of-range
/// policies, and breakpoints compared as bits) and the same values compared as bits (so
/// -0.0 and 0.0 differ). Nothing else is compared: a candidate published again differs from
/// its published copy in the release attributes and fitted ranges, a rebuilt candidate in
/// its timestamps and provenance, neither in what a simulation looks up.

#include <filesystem>
#include <span>

#include "database_builder/database_tables.h"

namespace tailsim::database_builder {

bool same_tables(std::span<const StoredTable> a, std::span<const StoredTable> b);

/// same_tables of the two files' tables. InputError for an unreadable file.
bool same_tables(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace tailsim::database_builder
