#pragma once
/// What a `--db` option names: `reference` (the built-in reference Twin Otter model) or
/// the path of a database HDF5 file (candidate or published).

#include <string_view>

#include "core/aero_database.h"

namespace tailsim::workflows {

/// Throws InputError naming the file for a missing or invalid database file.
AeroDatabase load_database(std::string_view spec);

}  // namespace tailsim::workflows
