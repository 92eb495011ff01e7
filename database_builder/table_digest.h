#pragma once
/// The tables' digest: one SHA-256 over every table dataset of a database file, so that a
/// record about the tables (the acceptance record, acceptance_record.h) can say which
/// tables it judged, whatever else in the file changes (attributes, provenance, lineage,
/// the release metadata publishing adds).
///
/// Canonical form hashed, tables in sorted path order ("/downwash/epsilon" < ...), every
/// string as its byte length (uint64) then its UTF-8 bytes, every count as uint64 and every
/// number as IEEE-754 binary64, all little-endian:
///   "tailsim-table-digest 1", then per table: path, value unit, rank, per axis (name,
///   unit, out-of-range policy, breakpoint count, breakpoints), value count, values
///   (row-major).
/// Description strings and every other attribute (valid ranges, envelope) are not part of
/// it: the digest changes exactly when a lookup of some table can.

#include <filesystem>
#include <string>

namespace tailsim::hdf5 {
class Group;
}

namespace tailsim::database_builder {

/// The digest (64 lower-case hex digits) of the tables below `root`.
std::string table_digest(const hdf5::Group& root);

/// The digest of the tables of a tailsim database file (InputError if it cannot be read).
std::string table_digest(const std::filesystem::path& file);

}  // namespace tailsim::database_builder
