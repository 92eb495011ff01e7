#pragma once
/// A database given by path may lie inside a registry folder; then it is a published
/// version and must match the registry's index like a version given by number
/// (cli-contract: "a path inside a registry is checked against its index"). A tampered
/// published file must not be usable just by naming its path.
///
/// The registry a path lies in is the nearest folder, going up from the file's own folder,
/// that holds `.index.lock` (every registry tailsim wrote has one) or an `index.json` of the
/// registry schema; an unrelated index.json elsewhere does not make a folder a registry.
/// Both the path as written (made absolute, `..` folded) and its real path (symlinks
/// resolved) are looked at, so neither a symlink into a registry nor one out of it avoids
/// the check.

#include <filesystem>
#include <optional>
#include <string_view>

namespace tailsim::database_builder {

/// The registry folder `file` lies in, and the file's name relative to it; nothing if it
/// lies in none.
struct RegistryPlace {
  std::filesystem::path folder;
  std::filesystem::path relative;
};
std::optional<RegistryPlace> registry_place(const std::filesystem::path& file);

/// `file`, checked for use as a database: it must be a regular file, and if it lies in a
/// registry it must be a version listed in the index whose SHA-256 matches (what
/// Registry::resolve checks). InputError naming the file otherwise: missing, not a regular
/// file, in a registry but not listed, or damaged (expected and found SHA-256).
std::filesystem::path check_database_file(const std::filesystem::path& file);

/// What a command's VERSION argument names (`db show`, `diff`, `export`): a version X.Y.Z
/// of the registry `registry` (Registry::resolve: the folder must exist, the version be
/// listed and its SHA-256 match) or the path of a database file (check_database_file).
std::filesystem::path resolve_database_spec(std::string_view spec,
                                            const std::filesystem::path& registry);

/// InputError naming `output` if it lies in a registry: an export or any other output
/// must never replace a published version or the index.
void refuse_output_in_registry(const std::filesystem::path& output);

}  // namespace tailsim::database_builder
