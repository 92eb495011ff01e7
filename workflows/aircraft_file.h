#pragma once
/// An aircraft file (TOML; docs/aircraft.md lists every key, its unit and the Twin Otter's
/// source): everything aircraft-specific, read strictly into an AircraftDefinition. Every key
/// is required except where docs/aircraft.md says otherwise (there are no silent
/// defaults: a file says what its aircraft is); an unknown key, a number outside its range
/// (docs/aircraft.md "Allowed ranges") or an inconsistent definition (check_aircraft) is an
/// InputError naming the file, line and key. The commands take one with `--aircraft FILE`;
/// a build campaign names one with `[campaign] aircraft`.

#include <toml++/toml.h>
#include <filesystem>
#include <string>
#include <utility>

#include "aircraft/aircraft_definition.h"
#include "core/aero_database.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {

/// The shipped Twin Otter, relative to the repository root (the built-in aircraft written out).
inline constexpr const char* kTwinOtterAircraftFile = "data/aircraft/dhc6_twin_otter.toml";

aircraft::AircraftDefinition read_aircraft_file(const std::filesystem::path& path);

/// The aircraft a command flies: the file at `path`, or the built-in Twin Otter
/// (aircraft/twin_otter.h) when `path` is empty.
aircraft::AircraftDefinition load_aircraft(const std::string& path);

/// The [geometry] table (wing and tail, ft, ft^2, deg), shared by aircraft files and the
/// build campaigns that carry their own geometry: checks the aspect ratios and that the
/// elevator is part of the tail.
std::pair<WingGeometry, ::tailsim::TailGeometry> read_geometry_table(const TomlReader& r,
                                                                     const toml::table& g);

}  // namespace tailsim::workflows
