#pragma once
/// `tailsim db export VERSION --csv DIR | --mat FILE | --jsbsim FILE.xml` (cli-contract),
/// and the older `tailsim db export --jsbsim VERSION --out FILE.xml`. VERSION is X.Y.Z in
/// the registry (hash checked) or a database .h5 (checked against its registry's index if
/// it lies in one). Outputs are never written inside a registry and never replace an
/// existing file or non-empty folder; each appears whole or not at all.
/// Formats: database_builder/csv_export.h, mat_export.h, jsbsim_export.h.

#include <string>

namespace CLI {
class App;
}

namespace tailsim::cli {

/// Adds `export` to the `db` group; its run stores the exit code in `result`.
void add_db_export_command(CLI::App& db, int& result);

}  // namespace tailsim::cli
