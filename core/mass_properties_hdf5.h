#pragma once
/// AircraftMassProperties <-> the group /mass_properties of a database file, one attribute
/// per quantity (docs/aero-database.md "Mass properties"):
///   mass float64 kg; ixx, iyy, izz, ixz float64 kg m^2; cg_station, cg_waterline float64 m
///   (both or neither); source string.
/// Readers of files without the group get nothing: the mass properties were not recorded.

#include <optional>

#include "core/hdf5_file.h"
#include "core/mass_properties.h"

namespace tailsim {

inline constexpr const char* kMassPropertiesGroup = "mass_properties";

/// Creates /mass_properties in `root` (fails if it exists).
void write_mass_properties(const hdf5::Group& root, const AircraftMassProperties& m);

/// The group's content, checked (check_mass_properties, located in the file); nothing when
/// `root` has no such group. InputError for a missing attribute or a wrong type.
std::optional<AircraftMassProperties> read_mass_properties(const hdf5::Group& root);

}  // namespace tailsim
