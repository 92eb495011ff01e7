#pragma once
/// `tailsim db publish|list|show|verify|diff|gc|export`: the registry of published,
/// immutable database versions (database_builder/registry.h, docs/publishing.md). A VERSION
/// argument is X.Y.Z in the registry (its SHA-256 is checked before use) or, for show, diff
/// and export, the path of a database .h5 file (checked against its registry's index if it
/// lies in one).

#include <string>

namespace CLI {
class App;
}

namespace tailsim::cli {

/// Adds the `db` subcommand group to `app`; the chosen command stores its exit code in
/// `result` when it runs.
void add_db_commands(CLI::App& app, int& result);

/// Adds `--registry DIR` to a command with a `--db` option (workflows/database_source.h):
/// where a --db given as a version X.Y.Z is looked up.
void add_registry_option(CLI::App& command, std::string& registry);

/// Adds the required `--db SPEC` (workflows/database_source.h: a built-in reference, a
/// published X.Y.Z or a file; its help opens with `what`) and `--registry DIR`.
void add_database_options(CLI::App& command, std::string& db, std::string& registry,
                          const std::string& what = "Database");

}  // namespace tailsim::cli
