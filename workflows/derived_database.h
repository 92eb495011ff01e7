#pragma once
/// A database derived from another by a tailsim operation (tune; the pipeline's tune step):
/// the parent as a `--db` names it (workflows/database_source.h: reference, X.Y.Z of a
/// registry, or a path) with what lineage needs of it, and the derived file written with
/// the parent's provenance kept and the operation's added, and its lineage (the operation,
/// derived-from version, SHA-256 and file of the parent, the parent's whole chain nested:
/// database_builder/lineage.h), so the chain survives the parent's file.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/aero_database.h"
#include "database_builder/lineage.h"

namespace tailsim::workflows {

struct ParentDatabase {
  AeroDatabase database;
  database_builder::DerivedFrom derived_from;
  std::vector<database_builder::LineageStep> chain;  ///< the parent's, newest first
  ProvenanceAttributes provenance;                   ///< the parent's /provenance
};

/// The database `spec` names, as load_database reads it (hash checked against the index
/// for a version or a path inside a registry), with its lineage. A published file, named
/// by version or path, gives its version.
ParentDatabase load_parent_database(std::string_view spec,
                                    const std::filesystem::path& registry = "tables");

/// The same database, described by `identity`.
AeroDatabase with_identity(const AeroDatabase& database, DatabaseIdentity identity);

/// Writes `database` at `path` (replacing it, atomically) as derived from `parent` by `step`:
/// /provenance = the parent's attributes, each replaced by one of `added` of the same name,
/// then the rest of `added`; /lineage = `step` (its derived_from set to the parent's) over
/// the parent's chain.
void write_derived_database(const std::filesystem::path& path, const AeroDatabase& database,
                            const ParentDatabase& parent, database_builder::LineageStep step,
                            const ProvenanceAttributes& added);

}  // namespace tailsim::workflows
