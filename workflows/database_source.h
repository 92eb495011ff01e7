#pragma once
/// What a `--db` option names (cli-contract "Additions for the second wave"): `reference`
/// (the built-in reference Twin Otter model), `reference-trainer` (the SYNTHETIC trainer's
/// built-in truth, synthetic/builtin_reference.h), a published version `X.Y.Z` of the registry
/// `--registry DIR` (default ./tables; its SHA-256 is checked against the index), or the
/// path of a database HDF5 file (candidate or published). A path that lies inside a
/// registry folder is checked against that registry's index too
/// (database_builder/registry_path.h), so a tampered published file is refused however it
/// is named.

#include <filesystem>
#include <string_view>

#include "core/aero_database.h"

namespace tailsim::workflows {

/// Throws InputError naming the file for a missing, damaged or invalid database, or the
/// index for a version the registry does not list.
AeroDatabase load_database(std::string_view spec, const std::filesystem::path& registry = "tables");

}  // namespace tailsim::workflows
